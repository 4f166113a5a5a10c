// Font files installed on the system, found through fontconfig by PostScript name: how
// Ghostscript finds a font that no Fontmap and no search directory has.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sinew::fonts {

struct SystemFontFile {
  std::string path;
  std::string format;  // fontconfig's FC_FONTFORMAT: "Type 1", "TrueType", "CFF", ...
  int faceIndex = 0;   // the face in a collection
};

// Every installed file whose face has `postScriptName`, in a fixed order (Type 1 files first,
// .t1 before .pfb before .pfa, then by path), so that the same machine always picks the same
// file. Empty when fontconfig is unavailable or knows no such face.
std::vector<SystemFontFile> systemFontFiles(std::string_view postScriptName);

}  // namespace sinew::fonts
