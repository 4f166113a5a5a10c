// TrueType and OpenType subsets through HarfBuzz's hb-subset (libharfbuzz-subset): the glyphs
// asked for keep their indexes (the others become empty), so a PDF can name glyphs by their
// index in the original font (CIDToGIDMap /Identity).
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <vector>

namespace sinew::fonts {

// nullopt when HarfBuzz cannot read or subset the font.
std::optional<std::vector<uint8_t>> subsetSfnt(const std::vector<uint8_t>& sfnt, const std::set<unsigned>& glyphs);

}  // namespace sinew::fonts
