#include "fonts/font_map.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "fonts/fontmap_file.h"
#include "fonts/system_fonts.h"
#include "fonts/truetype_file.h"

namespace sinew::fonts {

namespace {

// From Ghostscript 10.00.0 Resource/Init/Fontmap.GS.
constexpr StandardFont kStandardFonts[] = {
    {"AvantGarde-BookOblique", "URWGothic-BookOblique"},
    {"AvantGarde-Book", "URWGothic-Book"},
    {"AvantGarde-DemiOblique", "URWGothic-DemiOblique"},
    {"AvantGarde-Demi", "URWGothic-Demi"},
    {"Bookman-DemiItalic", "URWBookman-DemiItalic"},
    {"Bookman-Demi", "URWBookman-Demi"},
    {"Bookman-LightItalic", "URWBookman-LightItalic"},
    {"Bookman-Light", "URWBookman-Light"},
    {"Courier-Bold", "NimbusMonoPS-Bold"},
    {"Courier-BoldOblique", "NimbusMonoPS-BoldItalic"},
    {"Courier", "NimbusMonoPS-Regular"},
    {"Courier-Oblique", "NimbusMonoPS-Italic"},
    {"Helvetica-Bold", "NimbusSans-Bold"},
    {"Helvetica-BoldOblique", "NimbusSans-BoldItalic"},
    {"Helvetica-Narrow-Bold", "NimbusSansNarrow-Bold"},
    {"Helvetica-Narrow-BoldOblique", "NimbusSansNarrow-BoldOblique"},
    {"Helvetica-Narrow", "NimbusSansNarrow-Regular"},
    {"Helvetica-Narrow-Oblique", "NimbusSansNarrow-Oblique"},
    {"Helvetica", "NimbusSans-Regular"},
    {"Helvetica-Oblique", "NimbusSans-Italic"},
    {"NewCenturySchlbk-Bold", "C059-Bold"},
    {"NewCenturySchlbk-BoldItalic", "C059-BdIta"},
    {"NewCenturySchlbk-Italic", "C059-Italic"},
    {"NewCenturySchlbk-Roman", "C059-Roman"},
    {"Palatino-BoldItalic", "P052-BoldItalic"},
    {"Palatino-Bold", "P052-Bold"},
    {"Palatino-Italic", "P052-Italic"},
    {"Palatino-Roman", "P052-Roman"},
    {"Symbol", "StandardSymbolsPS"},
    {"Times-BoldItalic", "NimbusRoman-BoldItalic"},
    {"Times-Bold", "NimbusRoman-Bold"},
    {"Times-Italic", "NimbusRoman-Italic"},
    {"Times-Roman", "NimbusRoman-Regular"},
    {"ZapfChancery-MediumItalic", "Z003-MediumItalic"},
    {"ZapfDingbats", "D050000L"},
};
static_assert(std::size(kStandardFonts) == 35);

// Ghostscript's substitution rule, transcribed from gs_fonts.ps (.substituteproperties,
// .substitutefaces, .substitutefamilies, .substitutefontname). Style bits:
enum StyleBits : int { kItalic = 1, kBold = 2, kNarrow = 4, kSerif = 8 };

struct StyleWord {
  std::string_view word;
  int bits;  // negative: clear these bits
};
constexpr StyleWord kStyleWords[] = {
    {"It", kItalic}, {"Oblique", kItalic},
    {"Black", kBold}, {"Bd", kBold}, {"Bold", kBold}, {"bold", kBold}, {"Demi", kBold},
    {"Heavy", kBold}, {"Sb", kBold},
    {"Cn", kNarrow}, {"Cond", kNarrow}, {"Narrow", kNarrow}, {"Pkg", kNarrow}, {"Compr", kNarrow},
    {"Serif", kSerif}, {"Sans", -kSerif},
};

enum class Family { AvantGarde, Bookman, Courier, Helvetica, NewCenturySchlbk, Palatino, Symbol,
                    Times, ZapfChancery };

struct FaceHint {
  std::string_view word;
  Family family;
  int bits;
};
// Later matches override earlier ones.
constexpr FaceHint kFaceHints[] = {
    {"Charter", Family::Times, 0}, {"Utopia", Family::Times, 0}, {"Antiqua", Family::Times, 0},
    {"Calligraphic", Family::Helvetica, 0}, {"Hershey", Family::Times, 0},
    {"Book", Family::NewCenturySchlbk, 0}, {"Grot", Family::Helvetica, 0},
    {"Roman", Family::Times, 0}, {"Chancery", Family::ZapfChancery, 0},
    {"Arial", Family::Helvetica, 0}, {"Avant", Family::AvantGarde, 0},
    {"Bookman", Family::Bookman, 0}, {"Century", Family::NewCenturySchlbk, 0},
    {"Cour", Family::Courier, 0}, {"Frut", Family::Helvetica, 0},
    {"Garamond", Family::Palatino, 0}, {"Geneva", Family::Helvetica, 0},
    {"Helv", Family::Helvetica, 0}, {"NewYork", Family::Bookman, 0},
    {"Pala", Family::Palatino, 0}, {"Schlbk", Family::NewCenturySchlbk, 0},
    {"Swiss", Family::Helvetica, 0}, {"Symbol", Family::Symbol, 0}, {"Times", Family::Times, 0},
    {"Minion", Family::Times, 0}, {"Myriad", Family::Helvetica, 0},
    {"Monospace", Family::Courier, 0}, {"Typewriter", Family::Courier, 0},
    {"Albertus", Family::Palatino, 0}, {"AntiqueOlive", Family::Helvetica, 0},
    {"Bodoni", Family::NewCenturySchlbk, 0}, {"Chicago", Family::Helvetica, kBold},
    {"Clarendon", Family::Bookman, 0}, {"Cooper", Family::NewCenturySchlbk, 0},
    {"Copperplate", Family::AvantGarde, 0}, {"Coronet", Family::ZapfChancery, 0},
    {"Eurostile", Family::Helvetica, 0}, {"Geneva", Family::Courier, kBold},
    {"GillSans", Family::Helvetica, kBold}, {"GillSans-Light", Family::Helvetica, 0},
    {"Goudy", Family::Palatino, 0}, {"Hoefler", Family::NewCenturySchlbk, 0},
    {"Joanna", Family::Times, 0}, {"LetterGothic", Family::Courier, 0},
    {"LubalinGraph-Book", Family::Bookman, kBold}, {"LubalinGraph-Demi", Family::Bookman, 0},
    {"Marigold", Family::ZapfChancery, 0}, {"MonaLisa-Recut", Family::Palatino, 0},
    {"Monaco", Family::Courier, kBold}, {"Optima", Family::Helvetica, 0},
    {"Oxford", Family::ZapfChancery, 0}, {"Tekton", Family::Helvetica, 0},
    {"Univers", Family::Helvetica, 0},
};

// The faces of a family, indexed by style bits modulo the list's length.
std::span<const std::string_view> familyFaces(Family family) {
  static constexpr std::string_view avantGarde[] = {"AvantGarde-Book", "AvantGarde-BookOblique",
                                                    "AvantGarde-Demi", "AvantGarde-DemiOblique"};
  static constexpr std::string_view bookman[] = {"Bookman-Demi", "Bookman-DemiItalic",
                                                 "Bookman-Light", "Bookman-LightItalic"};
  static constexpr std::string_view courier[] = {"Courier", "Courier-Oblique", "Courier-Bold",
                                                 "Courier-BoldOblique"};
  static constexpr std::string_view helvetica[] = {
      "Helvetica", "Helvetica-Oblique", "Helvetica-Bold", "Helvetica-BoldOblique",
      "Helvetica-Narrow", "Helvetica-Narrow-Oblique", "Helvetica-Narrow-Bold",
      "Helvetica-Narrow-BoldOblique"};
  static constexpr std::string_view schoolbook[] = {
      "NewCenturySchlbk-Roman", "NewCenturySchlbk-Italic", "NewCenturySchlbk-Bold",
      "NewCenturySchlbk-BoldItalic"};
  static constexpr std::string_view palatino[] = {"Palatino-Roman", "Palatino-Italic",
                                                  "Palatino-Bold", "Palatino-BoldItalic"};
  static constexpr std::string_view symbol[] = {"Symbol"};
  static constexpr std::string_view times[] = {"Times-Roman", "Times-Italic", "Times-Bold",
                                               "Times-BoldItalic"};
  static constexpr std::string_view chancery[] = {"ZapfChancery-MediumItalic"};
  switch (family) {
    case Family::AvantGarde: return avantGarde;
    case Family::Bookman: return bookman;
    case Family::Courier: return courier;
    case Family::Helvetica: return helvetica;
    case Family::NewCenturySchlbk: return schoolbook;
    case Family::Palatino: return palatino;
    case Family::Symbol: return symbol;
    case Family::Times: return times;
    case Family::ZapfChancery: return chancery;
  }
  return courier;
}

// With no family hint: Courier for a plain name, otherwise Helvetica or Times by the style bits.
constexpr std::string_view kFacesWithoutHint[] = {
    "Courier", "Helvetica-Oblique", "Helvetica-Bold", "Helvetica-BoldOblique",
    "Helvetica-Narrow", "Helvetica-Narrow-Oblique", "Helvetica-Narrow-Bold",
    "Helvetica-Narrow-BoldOblique",
    "Times-Roman", "Times-Italic", "Times-Bold", "Times-BoldItalic",
    "Helvetica-Narrow", "Helvetica-Narrow-Oblique", "Helvetica-Narrow-Bold",
    "Helvetica-Narrow-BoldOblique",
};

bool contains(std::string_view text, std::string_view word) {
  return text.find(word) != std::string_view::npos;
}

bool isSafeFileStem(std::string_view name) {
  return !name.empty() && name.front() != '.' && name.find('/') == std::string_view::npos &&
         name.find('\0') == std::string_view::npos;
}

// The /FontName of a Type 1 font file (PFA or PFB), read from its clear-text part; nullopt for
// anything else. Only the head of the file is read: the name comes before the eexec part.
std::optional<std::string> type1FontName(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::string head(8192, '\0');
  file.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(file.gcount()));
  bool pfb = head.size() >= 6 && static_cast<unsigned char>(head[0]) == 0x80 && head[1] == 1;
  if (!pfb && head.rfind("%!", 0) != 0) return std::nullopt;
  if (head.find("FontType") == std::string::npos) return std::nullopt;
  size_t key = head.find("/FontName");
  if (key == std::string::npos) return std::nullopt;
  size_t slash = head.find_first_not_of(" \t\r\n", key + 9);
  if (slash == std::string::npos || head[slash] != '/') return std::nullopt;
  size_t end = head.find_first_of(" \t\r\n/{}[]()<>%", slash + 1);
  if (end == std::string::npos) return std::nullopt;
  return head.substr(slash + 1, end - slash - 1);
}

}  // namespace

std::span<const StandardFont> standardFonts() { return kStandardFonts; }

std::optional<std::string_view> urwNameFor(std::string_view fontName) {
  for (const StandardFont& font : kStandardFonts) {
    if (font.postScriptName == fontName || font.urwName == fontName) return font.urwName;
  }
  return std::nullopt;
}

FontMap::FontMap(std::vector<std::string> searchDirectories, bool useSystemFonts)
    : searchDirectories_(std::move(searchDirectories)), useSystemFonts_(useSystemFonts) {}

void FontMap::setSearchDirectories(std::vector<std::string> directories) {
  searchDirectories_ = std::move(directories);
  fontmap_.reset();
  scannedFonts_.reset();
}

const std::vector<FontMap::MappedFont>& FontMap::fontmapEntries() const {
  if (fontmap_) return *fontmap_;
  fontmap_.emplace();
  for (const std::string& directory : searchDirectories_) {
    for (const char* mapName : {"Fontmap", "Fontmap.GS"}) {
      std::filesystem::path mapPath = std::filesystem::path(directory) / mapName;
      std::error_code error;
      if (!std::filesystem::is_regular_file(mapPath, error)) continue;
      std::ifstream file(mapPath, std::ios::binary);
      std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
      for (FontmapEntry& entry : parseFontmap(text)) {
        MappedFont mapped{std::move(entry.fontName), std::move(entry.target), entry.isAlias};
        // A relative file name is the Fontmap's neighbour, or else on the search path.
        if (!mapped.isAlias && std::filesystem::path(mapped.target).is_relative()) {
          std::filesystem::path beside = std::filesystem::path(directory) / mapped.target;
          if (std::filesystem::is_regular_file(beside, error)) mapped.target = beside.string();
        }
        fontmap_->push_back(std::move(mapped));
      }
    }
  }
  return *fontmap_;
}

std::optional<std::string> FontMap::findMapped(std::string_view fontName) const {
  const std::vector<MappedFont>& entries = fontmapEntries();
  std::string name(fontName);
  // Aliases may chain; a cycle or a chain this long is a broken Fontmap.
  for (int hops = 0; hops < 16; ++hops) {
    auto entry = std::find_if(entries.begin(), entries.end(),
                              [&](const MappedFont& e) { return e.fontName == name; });
    if (entry == entries.end()) return hops == 0 ? std::nullopt : findByFileName(name);
    if (!entry->isAlias) {
      std::error_code error;
      if (std::filesystem::path(entry->target).is_absolute()) {
        if (std::filesystem::is_regular_file(entry->target, error)) return entry->target;
        return std::nullopt;
      }
      for (const std::string& directory : searchDirectories_) {
        std::filesystem::path candidate = std::filesystem::path(directory) / entry->target;
        if (std::filesystem::is_regular_file(candidate, error)) return candidate.string();
      }
      return std::nullopt;
    }
    name = entry->target;
  }
  return std::nullopt;
}

std::optional<std::string> FontMap::findByFileName(std::string_view fontName) const {
  std::string_view stem = urwNameFor(fontName).value_or(fontName);
  if (isSafeFileStem(stem)) {
    for (const std::string& directory : searchDirectories_) {
      for (std::string_view extension : {".t1", ".pfb", ".pfa"}) {
        std::filesystem::path candidate =
            std::filesystem::path(directory) / (std::string(stem) + std::string(extension));
        std::error_code error;
        if (std::filesystem::is_regular_file(candidate, error)) return candidate.string();
      }
    }
  }
  if (auto scanned = findByFontName(stem)) return scanned;
  if (!useSystemFonts_ || stem.find('\0') != std::string_view::npos) return std::nullopt;
  // Type 1 files sort first; a TrueType file (not one face of a collection) loads as Type 42.
  for (const SystemFontFile& file : systemFontFiles(stem)) {
    if (file.format == "Type 1" || (file.format == "TrueType" && file.faceIndex == 0 && looksLikeTrueTypeFile(file.path)))
      return file.path;
  }
  return std::nullopt;
}

std::optional<std::string> FontMap::findByFontName(std::string_view fontName) const {
  if (!scannedFonts_) {
    scannedFonts_.emplace();
    for (const std::string& directory : searchDirectories_) {
      std::error_code error;
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
        if (entry.is_regular_file(error)) files.push_back(entry.path());
      }
      std::sort(files.begin(), files.end());  // the same choice whatever the folder's order
      for (const std::filesystem::path& file : files) {
        if (auto name = type1FontName(file.string())) scannedFonts_->emplace_back(*name, file.string());
      }
    }
  }
  for (const auto& [name, path] : *scannedFonts_) {
    if (name == fontName) return path;
  }
  return std::nullopt;
}

std::optional<std::string> FontMap::findFontFile(std::string_view fontName) const {
  if (fontName.empty()) return std::nullopt;
  if (auto mapped = findMapped(fontName)) return mapped;
  return findByFileName(fontName);
}

std::string substituteFontName(std::string_view requested) {
  int style = 0;
  for (const StyleWord& styleWord : kStyleWords) {
    if (!contains(requested, styleWord.word)) continue;
    style = styleWord.bits >= 0 ? (style | styleWord.bits) : (style & ~(-styleWord.bits));
  }
  std::span<const std::string_view> faces = kFacesWithoutHint;
  for (const FaceHint& hint : kFaceHints) {
    if (!contains(requested, hint.word)) continue;
    style |= hint.bits;
    faces = familyFaces(hint.family);
  }
  std::string_view substitute = faces[static_cast<size_t>(style) % faces.size()];
  if (substitute == requested) substitute = "Courier";
  return std::string(substitute);
}

std::string substitutionMessage(std::string_view requested, std::string_view substitute) {
  return "Substituting font " + std::string(substitute) + " for " + std::string(requested) + ".";
}

}  // namespace sinew::fonts
