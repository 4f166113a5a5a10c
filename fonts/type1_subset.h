// A Type 1 font file holding only some glyphs of a font (for PDF's FontFile): the charstrings
// asked for, the ones their seac accents build on and .notdef, and the Subrs those call; the
// other Subrs stay as one-byte "return" programs so that numbers keep their meaning. The
// private part is eexec-encrypted again (binary), as Adobe's Type 1 format has it.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "graphics/glyph_text.h"

namespace sinew::fonts {

struct Type1File {
  std::string bytes;
  // The PDF FontFile stream's /Length1 /Length2 /Length3: clear text, eexec part, trailer.
  size_t clearLength = 0, encryptedLength = 0, trailerLength = 0;
};

struct Type1SubsetRequest {
  std::string fontName;  // the name written, with its subset tag
  std::set<std::string> glyphs;
  std::vector<std::pair<int, std::string>> encoding;  // code, glyph name
  double bbox[4] = {0, 0, 0, 0};
};

Type1File writeType1Subset(const graphics::FontProgram::Type1Pieces& font, const Type1SubsetRequest& request);

// The glyphs a set of glyphs needs: the set itself, .notdef and the StandardEncoding glyphs of
// their seac accents (those present in the font).
std::set<std::string> type1GlyphClosure(const graphics::FontProgram::Type1Pieces& font,
                                        const std::set<std::string>& glyphs);

}  // namespace sinew::fonts
