// TrueType font programs as Type 42 fonts carry them (Adobe Technical Note 5012): the sfnt
// split into the strings of an `sfnts` array, and for incremental fonts the glyph data kept
// apart in a GlyphDirectory. This file puts the sfnt back together as one block of bytes that
// FreeType can open from memory; it knows nothing of PostScript objects.
//
// Every offset read from the font is checked against the bytes there are: a malformed sfnt
// gives an error, never a read out of bounds.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sinew::fonts {

// The strings of `sfnts` joined. As the Type 42 spec says (and Ghostscript does, in
// string_array_access_proc), a string of odd length ends in a padding byte, which is dropped.
std::vector<uint8_t> joinSfntStrings(std::span<const std::span<const uint8_t>> strings);

struct SfntTable {
  uint32_t tag = 0;  // four characters, big-endian: 'glyf' is 0x676c7966
  uint32_t offset = 0, length = 0;
};

constexpr uint32_t sfntTag(const char (&name)[5]) {
  return (uint32_t(uint8_t(name[0])) << 24) | (uint32_t(uint8_t(name[1])) << 16) |
         (uint32_t(uint8_t(name[2])) << 8) | uint32_t(uint8_t(name[3]));
}

struct SfntDirectory {
  uint32_t version = 0;  // 0x00010000 or 'true' for TrueType outlines, 'OTTO' for CFF ones
  std::vector<SfntTable> tables;
  const SfntTable* find(uint32_t tag) const;
};

// The table directory, each table's extent checked against the sfnt's size; a table that
// runs past the end is cut to what there is (producers split fonts loosely), one that starts
// past it is an error.
std::optional<SfntDirectory> readSfntDirectory(std::span<const uint8_t> sfnt, std::string* error = nullptr);

// An incremental Type 42 font's glyphs: the glyf data of glyph index i, or nullopt for a
// glyph the directory lacks (an empty glyph).
using GlyphDirectoryData = std::vector<std::optional<std::span<const uint8_t>>>;

// The sfnt with its glyf and loca tables rebuilt from the GlyphDirectory (long loca offsets,
// head's indexToLocFormat set to match, maxp's numGlyphs raised to cover every entry). The
// other tables are copied as they are. Errors when head or maxp is missing or short.
std::optional<std::vector<uint8_t>> sfntWithGlyphDirectory(std::span<const uint8_t> sfnt,
                                                           const GlyphDirectoryData& glyphs,
                                                           std::string* error = nullptr);

// What a Type 42 font program becomes: the joined sfnts, rebuilt from the GlyphDirectory when
// there is one (a font whose GlyphDirectory is empty still gets empty glyf and loca tables).
struct SfntAssembly {
  std::vector<uint8_t> bytes;  // empty on failure
  std::string error;
};
SfntAssembly assembleType42(std::span<const std::span<const uint8_t>> sfntsStrings,
                            const std::optional<GlyphDirectoryData>& glyphDirectory);

}  // namespace sinew::fonts
