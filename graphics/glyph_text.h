// What a glyph fill is, for writers that keep text as text (vector/pdf_fonts.h): the font
// program the glyph comes from, which glyph, the characters it stands for and where it stands.
// The rasterizer ignores all of this and fills the outline the FillItem carries.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "graphics/geometry.h"

namespace sinew::graphics {

// A font program a writer can embed. One object per font: writers key on its address.
struct FontProgram {
  enum class Format {
    Sfnt,   // `sfnt` holds a whole TrueType file; glyphs by index
    Type1,  // the `type1` pieces; glyphs by name
    None,   // nothing a writer can embed (`whyNotEmbeddable` says why): its glyphs stay outlines
  };
  struct Type1Pieces {
    int lenIV = 4;  // leading random bytes of each (encrypted) charstring
    // The charstrings and Subrs as the font holds them: charstring-encrypted with key 4330.
    std::map<std::string, std::vector<uint8_t>> charStrings;
    std::vector<std::vector<uint8_t>> subrs;
    std::vector<double> blueValues, otherBlues;  // hints a reader may use
  };
  Format format = Format::Sfnt;
  std::string postscriptName;  // FontName, without any subset prefix
  std::string whyNotEmbeddable;
  // A font loaded from an installed file (the standard 35 and the like), which a writer may
  // reference by name instead of embedding.
  bool installedFont = false;
  std::string standardName;  // an installed standard font's name a reader knows ("Times-Roman")
  std::vector<uint8_t> sfnt;
  Type1Pieces type1;
  // Glyph units to the em: 1000 for Type 1, unitsPerEm for an sfnt.
  double unitsPerEm = 1000;
  // FontBBox in glyph units: llx lly urx ury.
  double bbox[4] = {0, 0, 0, 0};
};

// One shown glyph of a font program.
struct GlyphText {
  std::shared_ptr<const FontProgram> font;
  unsigned glyphIndex = 0;  // Sfnt
  std::string glyphName;    // Type1 (and the name the glyph had, when known)
  std::u32string unicode;   // the characters it stands for; empty when unknown
  // Font units (the program's own: unitsPerEm to the em) to device space, origin at the glyph's
  // origin on the page.
  Matrix glyphToDevice;
  double advance = 0;  // font units along the baseline, as sinew advanced
};

}  // namespace sinew::graphics
