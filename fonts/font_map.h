// Where the fonts are: PostScript font names -> Type 1 (or TrueType) files on disk.
//
// The 35 standard PostScript fonts are served by the URW clones (fonts-urw-base35),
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

// Finds font files by name, in the order Ghostscript looks:
//  1. the Fontmap files (`Fontmap`, then `Fontmap.GS`) of each search directory, in order, the
//     earlier directory winning, aliases followed;
//  2. a file named after the font (a standard name by its URW stem) with .t1, .pfb or .pfa
//     in each search directory, or else any Type 1 file there whose /FontName is the font's
//     (Ghostscript scans FONTPATH folders for FontNames, so a file's own name does not matter);
//  3. the fonts installed on the system, through fontconfig, by PostScript name (unless turned
//     off): that is where the URW standard fonts are found on an ordinary install. Type 1
//     files are preferred; a TrueType file is returned too (findfont makes it a Type 42 font,
//     as gs does); other formats (CFF OpenType, collections) are not.
class FontMap {
 public:
  FontMap() = default;
  explicit FontMap(std::vector<std::string> searchDirectories, bool useSystemFonts = true);

  const std::vector<std::string>& searchDirectories() const { return searchDirectories_; }
  void setSearchDirectories(std::vector<std::string> directories);
  void setUseSystemFonts(bool use) { useSystemFonts_ = use; }

  // The path of the font file for `fontName`. Names that could escape a directory (empty,
  // containing '/', starting with '.') are looked up only in the Fontmaps and fontconfig.
  std::optional<std::string> findFontFile(std::string_view fontName) const;

 private:
  struct MappedFont {
    std::string fontName, target;
    bool isAlias = false;
  };
  const std::vector<MappedFont>& fontmapEntries() const;
  std::optional<std::string> findMapped(std::string_view fontName) const;
  std::optional<std::string> findByFileName(std::string_view fontName) const;
  std::optional<std::string> findByFontName(std::string_view fontName) const;

  std::vector<std::string> searchDirectories_;
  bool useSystemFonts_ = true;
  // The Fontmap records of the search directories, read on the first lookup; targets that are
  // files have been resolved to paths.
  mutable std::optional<std::vector<MappedFont>> fontmap_;
  // FontName -> path of the Type 1 files in the search directories, read on the first miss.
  mutable std::optional<std::vector<std::pair<std::string, std::string>>> scannedFonts_;
};

// The standard font Ghostscript substitutes for a font it cannot find: it reads style words
// (Bold, Italic, Narrow, Serif, Sans...) and family hints (Arial -> Helvetica, Garamond ->
// Palatino...) from the name and falls back to Courier, which it also returns when the rule
// would give `requested` itself.
std::string substituteFontName(std::string_view requested);

// Ghostscript's console message for a substitution: "Substituting font Courier for Foo."
std::string substitutionMessage(std::string_view requested, std::string_view substitute);

}  // namespace sinew::fonts
