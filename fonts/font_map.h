// Where the fonts are: PostScript font names -> Type 1 files on disk.
//
// The 35 standard PostScript fonts are served by the URW clones of Debian's fonts-urw-base35,
// mapped exactly as Ghostscript 10's Resource/Init/Fontmap.GS maps them (Courier ->
// NimbusMonoPS-Regular, ...). The URW names themselves resolve too. Unknown names get a
// substitute chosen by Ghostscript's own rule (gs_fonts.ps, .substitutefont), so the caller can
// print gs's "Substituting font X for Y." and load X.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sinew::fonts {

struct StandardFont {
  std::string_view postScriptName;  // e.g. "Courier"
  std::string_view urwName;         // e.g. "NimbusMonoPS-Regular": the file stem and its FontName
};

// The 35 standard fonts, in Fontmap.GS order.
std::span<const StandardFont> standardFonts();

// The URW name for a standard PostScript name or a URW name; nullopt for anything else.
std::optional<std::string_view> urwNameFor(std::string_view fontName);

inline constexpr std::string_view kDebianUrwDirectory = "/usr/share/fonts/type1/urw-base35";

class FontMap {
 public:
  // Searches Debian's URW directory.
  FontMap();
  explicit FontMap(std::vector<std::string> searchDirectories);

  const std::vector<std::string>& searchDirectories() const { return searchDirectories_; }
  void setSearchDirectories(std::vector<std::string> directories) {
    searchDirectories_ = std::move(directories);
  }

  // The path of the font file for `fontName`: a standard or URW name is looked up by its URW stem,
  // any other name by itself; each directory in order is tried with .t1, .pfb and .pfa.
  // Names that could escape the directory (empty, containing '/', starting with '.') give nullopt.
  std::optional<std::string> findFontFile(std::string_view fontName) const;

 private:
  std::vector<std::string> searchDirectories_;
};

// The standard font Ghostscript substitutes for a font it cannot find: it reads style words
// (Bold, Italic, Narrow, Serif, Sans...) and family hints (Arial -> Helvetica, Garamond ->
// Palatino...) from the name and falls back to Courier, which it also returns when the rule
// would give `requested` itself.
std::string substituteFontName(std::string_view requested);

// Ghostscript's console message for a substitution: "Substituting font Courier for Foo."
std::string substitutionMessage(std::string_view requested, std::string_view substitute);

}  // namespace sinew::fonts
