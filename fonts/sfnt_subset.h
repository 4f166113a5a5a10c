// TrueType and OpenType subsets through HarfBuzz's hb-subset (libharfbuzz-subset): the glyphs
// asked for keep their indexes (the others become empty), so a PDF can name glyphs by their
// index in the original font (CIDToGIDMap /Identity).
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace sinew::fonts {

// nullopt when HarfBuzz cannot read or subset the font.
std::optional<std::vector<uint8_t>> subsetSfnt(const std::vector<uint8_t>& sfnt, const std::set<unsigned>& glyphs);

// Glyph index by glyph name (from the post or CFF table); empty when the font names none.
std::unordered_map<std::string, unsigned> sfntGlyphIndexesByName(const std::vector<uint8_t>& sfnt);

}  // namespace sinew::fonts
