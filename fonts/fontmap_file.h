// Ghostscript's Fontmap files: `/FontName (file) ;` maps a font name to a font file,
// `/FontName /OtherName ;` makes it an alias, and `/FontName << /Path (file) /SubfontID n >> ;`
// names one face of a TrueType collection. `%` starts a comment.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sinew::fonts {

struct FontmapEntry {
  std::string fontName;
  std::string target;  // a file name (relative to the search path or absolute) or, for an alias, a font name
  bool isAlias = false;
  int subfontIndex = 0;  // the face in a collection (/SubfontID)
};

// The entries of a Fontmap file, in file order. Records that do not parse are skipped up to the
// next `;`, as Ghostscript's .loadFontmap does with a warning, so one bad line loses only itself.
std::vector<FontmapEntry> parseFontmap(std::string_view text);

}  // namespace sinew::fonts
