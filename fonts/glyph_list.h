// Glyph names to Unicode, as the Adobe Glyph List specification maps them: a name is cut at its
// first period, split into components at underscores, and each component is looked up in the
// Adobe Glyph List or read as uniXXXX(XXXX...) or uXXXX[XX].
#pragma once

#include <string>
#include <string_view>

namespace sinew::fonts {

// The characters a glyph name stands for; empty when the name says none (.notdef, "g123").
std::u32string unicodeOfGlyphName(std::string_view name);

}  // namespace sinew::fonts
