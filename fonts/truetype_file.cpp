#include "fonts/truetype_file.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_SFNT_NAMES_H
#include FT_TRUETYPE_IDS_H
#include FT_TRUETYPE_TABLES_H

#include <fstream>
#include <iterator>
#include <memory>
#include <unordered_set>

namespace sinew::fonts {

namespace {

struct FreeTypeFace {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~FreeTypeFace() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

// Name table strings: the Macintosh Roman record (bytes as they are) when there is one, else
// the Microsoft Unicode record, UTF-16BE, with characters past Latin-1 as '?'.
std::string sfntName(FT_Face face, FT_UShort nameId) {
  std::string fromMicrosoft;
  bool haveMicrosoft = false;
  FT_UInt count = FT_Get_Sfnt_Name_Count(face);
  for (FT_UInt i = 0; i < count; ++i) {
    FT_SfntName name;
    if (FT_Get_Sfnt_Name(face, i, &name) != 0 || name.name_id != nameId) continue;
    if (name.platform_id == TT_PLATFORM_MACINTOSH && name.encoding_id == TT_MAC_ID_ROMAN &&
        name.language_id == TT_MAC_LANGID_ENGLISH) {
      return std::string(reinterpret_cast<const char*>(name.string), name.string_len);
    }
    if (!haveMicrosoft && name.platform_id == TT_PLATFORM_MICROSOFT && name.encoding_id == TT_MS_ID_UNICODE_CS) {
      haveMicrosoft = true;
      for (FT_UInt at = 0; at + 1 < name.string_len; at += 2) {
        unsigned unit = (unsigned(name.string[at]) << 8) | name.string[at + 1];
        fromMicrosoft.push_back(unit < 256 ? static_cast<char>(unit) : '?');
      }
    }
  }
  return fromMicrosoft;
}

// The post table's names by glyph index, each one used once (gs's .charkeys renames a name met
// again, and fabricates names for glyphs the table does not reach, as "_<index>").
std::vector<std::string> uniqueGlyphNames(FT_Face face) {
  std::vector<std::string> names;
  if (!FT_HAS_GLYPH_NAMES(face)) return names;
  std::unordered_set<std::string> used;
  for (FT_Long index = 0; index < face->num_glyphs; ++index) {
    char buffer[128];
    std::string name;
    if (FT_Get_Glyph_Name(face, static_cast<FT_UInt>(index), buffer, sizeof buffer) == 0) name = buffer;
    if (name.empty() || used.count(name)) name = "_" + std::to_string(index);
    used.insert(name);
    names.push_back(std::move(name));
  }
  return names;
}

// gs's .pickcmap: the first Microsoft subtable, or else the first subtable of all. A symbol
// subtable (3, 0) puts its codes at U+F000 and up; code c is looked for there too.
void mapCharacterCodes(FT_Face face, TrueTypeFileFont& font) {
  if (face->num_charmaps <= 0) return;
  FT_CharMap picked = face->charmaps[0];
  for (FT_Int i = 0; i < face->num_charmaps; ++i) {
    if (face->charmaps[i]->platform_id == TT_PLATFORM_MICROSOFT) {
      picked = face->charmaps[i];
      break;
    }
  }
  if (FT_Set_Charmap(face, picked) != 0) return;
  bool symbol = picked->platform_id == TT_PLATFORM_MICROSOFT && picked->encoding_id == TT_MS_ID_SYMBOL_CS;
  font.unicodeCmap = picked->platform_id == TT_PLATFORM_MICROSOFT && picked->encoding_id == TT_MS_ID_UNICODE_CS;
  for (FT_ULong code = 0; code < 256; ++code) {
    FT_UInt glyph = FT_Get_Char_Index(face, code);
    if (glyph == 0 && symbol) glyph = FT_Get_Char_Index(face, 0xF000 + code);
    font.codeGlyphs[code] = glyph;
  }
}

// The sfnt version of a file of TrueType outlines: 1.0, or Apple's 'true'.
bool hasTrueTypeMagic(std::string_view start) {
  return start.substr(0, 4) == std::string_view("\0\1\0\0", 4) || start.substr(0, 4) == "true";
}

}  // namespace

bool looksLikeTrueTypeFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  char magic[4] = {};
  return file.read(magic, 4) && hasTrueTypeMagic(std::string_view(magic, 4));
}

std::optional<TrueTypeFileFont> readTrueTypeFile(const std::string& path, std::string& error) {
  TrueTypeFileFont font;
  std::ifstream file(path, std::ios::binary);
  font.sfnt.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  if (!hasTrueTypeMagic(std::string_view(reinterpret_cast<const char*>(font.sfnt.data()), font.sfnt.size()))) {
    error = "not a TrueType file";
    return std::nullopt;
  }
  FreeTypeFace ft;
  if (FT_Init_FreeType(&ft.library) != 0 ||
      FT_New_Memory_Face(ft.library, font.sfnt.data(), static_cast<FT_Long>(font.sfnt.size()), 0, &ft.face) != 0) {
    error = "FreeType cannot open the font";
    return std::nullopt;
  }
  FT_Face face = ft.face;
  const auto* head = static_cast<const TT_Header*>(FT_Get_Sfnt_Table(face, FT_SFNT_HEAD));
  if (!head || head->Units_Per_EM == 0) {
    error = "no head table";
    return std::nullopt;
  }
  double em = head->Units_Per_EM;
  font.bbox[0] = head->xMin / em;
  font.bbox[1] = head->yMin / em;
  font.bbox[2] = head->xMax / em;
  font.bbox[3] = head->yMax / em;
  if (const auto* post = static_cast<const TT_Postscript*>(FT_Get_Sfnt_Table(face, FT_SFNT_POST))) {
    font.italicAngle = post->italicAngle / 65536.0;
    font.underlinePosition = post->underlinePosition / em;
    font.underlineThickness = post->underlineThickness / em;
    font.isFixedPitch = post->isFixedPitch != 0;
  }
  font.notice = sfntName(face, TT_NAME_ID_COPYRIGHT);
  font.familyName = sfntName(face, TT_NAME_ID_FONT_FAMILY);
  font.fullName = sfntName(face, TT_NAME_ID_FULL_NAME);
  font.version = sfntName(face, TT_NAME_ID_VERSION_STRING);
  font.postScriptName = sfntName(face, TT_NAME_ID_PS_NAME);
  font.glyphNames = uniqueGlyphNames(face);
  mapCharacterCodes(face, font);
  return font;
}

}  // namespace sinew::fonts
