#include "fonts/system_fonts.h"

#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <memory>
#include <tuple>

namespace sinew::fonts {

namespace {

// Lower ranks are preferred. The URW fonts are installed as .t1 (what Ghostscript's
// Resource/Font links to), as .pfb for X11 and as .otf: all three have the same PostScript name.
int formatRank(const SystemFontFile& file) {
  auto endsWith = [&](std::string_view suffix) {
    return file.path.size() >= suffix.size() &&
           file.path.compare(file.path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (file.format == "Type 1") return endsWith(".t1") ? 0 : endsWith(".pfb") ? 1 : 2;
  return 3;
}

template <typename T, void (*Destroy)(T*)>
struct FcDeleter {
  void operator()(T* p) const { Destroy(p); }
};
using PatternPtr = std::unique_ptr<FcPattern, FcDeleter<FcPattern, FcPatternDestroy>>;
using ObjectSetPtr = std::unique_ptr<FcObjectSet, FcDeleter<FcObjectSet, FcObjectSetDestroy>>;
using FontSetPtr = std::unique_ptr<FcFontSet, FcDeleter<FcFontSet, FcFontSetDestroy>>;

}  // namespace

std::vector<SystemFontFile> systemFontFiles(std::string_view postScriptName) {
  std::vector<SystemFontFile> files;
  // fontconfig's default configuration is its own, loaded once and safe to share between
  // threads; FcInit is idempotent.
  if (postScriptName.empty() || !FcInit()) return files;
  PatternPtr pattern(FcPatternCreate());
  ObjectSetPtr objects(FcObjectSetBuild(FC_FILE, FC_FONTFORMAT, FC_INDEX, nullptr));
  if (!pattern || !objects) return files;
  std::string name(postScriptName);
  FcPatternAddString(pattern.get(), FC_POSTSCRIPT_NAME, reinterpret_cast<const FcChar8*>(name.c_str()));
  FontSetPtr set(FcFontList(nullptr, pattern.get(), objects.get()));
  if (!set) return files;
  for (int i = 0; i < set->nfont; ++i) {
    FcChar8* path = nullptr;
    if (FcPatternGetString(set->fonts[i], FC_FILE, 0, &path) != FcResultMatch || !path) continue;
    SystemFontFile file;
    file.path = reinterpret_cast<const char*>(path);
    FcChar8* format = nullptr;
    if (FcPatternGetString(set->fonts[i], FC_FONTFORMAT, 0, &format) == FcResultMatch && format) {
      file.format = reinterpret_cast<const char*>(format);
    }
    FcPatternGetInteger(set->fonts[i], FC_INDEX, 0, &file.faceIndex);
    files.push_back(std::move(file));
  }
  std::sort(files.begin(), files.end(), [](const SystemFontFile& a, const SystemFontFile& b) {
    return std::tuple(formatRank(a), a.path, a.faceIndex) <
           std::tuple(formatRank(b), b.path, b.faceIndex);
  });
  return files;
}

}  // namespace sinew::fonts
