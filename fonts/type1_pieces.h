// The charstrings and Subrs of a Type 1 font file (PFA or PFB), read from its decrypted
// private part as fonts/type1_subset.h wants them, so an installed font can be embedded subset.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "graphics/glyph_text.h"

namespace sinew::fonts {

// nullopt when the file has no eexec part or no CharStrings this reader finds.
std::optional<graphics::FontProgram::Type1Pieces> type1PiecesOfFile(const std::vector<uint8_t>& file);

}  // namespace sinew::fonts
