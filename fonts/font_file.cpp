#include "fonts/font_file.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_FONT_FORMATS_H
#include FT_OUTLINE_H
#include FT_TYPE1_TABLES_H

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

#include "fonts/encodings.h"
#include "fonts/freetype_outline.h"

namespace sinew::fonts {

// Each font owns its FreeType library so fonts share no mutable state.
struct FontFile::FreeTypeHandles {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::vector<uint8_t> bytes;  // the file, which FreeType reads from for the face's lifetime

  ~FreeTypeHandles() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

namespace {

std::atomic<uint64_t> nextFontId{1};

double fixedToDouble(FT_Fixed value) { return static_cast<double>(value) / 65536.0; }

template <typename T>
bool psFontValue(FT_Face face, PS_Dict_Keys key, FT_UInt index, T& value) {
  return FT_Get_PS_Font_Value(face, key, index, &value, sizeof(T)) == static_cast<FT_Long>(sizeof(T));
}

std::string psFontString(FT_Face face, PS_Dict_Keys key, FT_UInt index) {
  FT_Long size = FT_Get_PS_Font_Value(face, key, index, nullptr, 0);
  if (size <= 0) return {};
  std::string text(static_cast<size_t>(size), '\0');
  if (FT_Get_PS_Font_Value(face, key, index, text.data(), size) != size) return {};
  text.resize(std::strlen(text.c_str()));
  return text;
}

// The text before eexec, where FontInfo and FontMatrix usually stand as literals. FreeType keeps
// ItalicAngle only as a whole number and FontMatrix without its translation, so both are read
// from here when they can be.
std::string_view clearText(const std::vector<uint8_t>& bytes) {
  std::string_view text(reinterpret_cast<const char*>(bytes.data()),
                        std::min<size_t>(bytes.size(), 64 * 1024));
  return text.substr(0, text.find("eexec"));
}

// The `count` numbers after `key` (skipping white space and an opening bracket or brace).
std::optional<std::vector<double>> clearTextNumbers(std::string_view text, std::string_view key,
                                                    size_t count) {
  size_t at = text.find(key);
  if (at == std::string_view::npos) return std::nullopt;
  const char* cursor = text.data() + at + key.size();
  const char* end = text.data() + text.size();
  std::vector<double> numbers;
  while (numbers.size() < count) {
    while (cursor < end && *cursor != '\0' && std::strchr(" \t\r\n[{", *cursor)) ++cursor;
    double value = 0;
    auto [next, error] = std::from_chars(cursor, end, value);
    if (error != std::errc() || !std::isfinite(value)) return std::nullopt;
    numbers.push_back(value);
    cursor = next;
  }
  return numbers;
}

}  // namespace

FontFile::FontFile(std::unique_ptr<FreeTypeHandles> handles)
    : handles_(std::move(handles)), id_(nextFontId++) {}

FontFile::~FontFile() = default;

const std::vector<uint8_t>& FontFile::program() const { return handles_->bytes; }

FontLoadResult FontFile::open(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return {nullptr, "cannot open " + path};
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                             std::istreambuf_iterator<char>());
  FontLoadResult result = fromMemory(std::move(bytes));
  if (!result.font) result.error += " (" + path + ")";
  return result;
}

FontLoadResult FontFile::fromMemory(std::vector<uint8_t> bytes) {
  auto handles = std::make_unique<FreeTypeHandles>();
  handles->bytes = std::move(bytes);
  if (FT_Init_FreeType(&handles->library) != 0) return {nullptr, "FreeType failed to start"};
  int error = FT_New_Memory_Face(handles->library, handles->bytes.data(),
                                 static_cast<FT_Long>(handles->bytes.size()), 0, &handles->face);
  return finishLoading(std::move(handles), error);
}

FontLoadResult FontFile::finishLoading(std::unique_ptr<FreeTypeHandles> handles, int error) {
  if (error != 0 || !handles->face) {
    return {nullptr, "not a font FreeType can read (FreeType error " + std::to_string(error) + ")"};
  }
  const char* format = FT_Get_Font_Format(handles->face);
  if (!format || std::string_view(format) != "Type 1") return {nullptr, "not a Type 1 font"};
  std::shared_ptr<FontFile> font(new FontFile(std::move(handles)));
  font->readInfo();
  font->readEncoding();
  font->readGlyphNames();
  return {std::move(font), {}};
}

void FontFile::readInfo() {
  FT_Face face = handles_->face;
  PS_FontInfoRec fontInfo;
  FT_Get_PS_Font_Info(face, &fontInfo);
  auto text = [](const FT_String* s) { return s ? std::string(s) : std::string(); };
  const char* postScriptName = FT_Get_Postscript_Name(face);
  info_.fontName = postScriptName ? postScriptName : "";
  info_.familyName = text(fontInfo.family_name);
  info_.fullName = text(fontInfo.full_name);
  info_.weight = text(fontInfo.weight);
  std::string_view clear = clearText(handles_->bytes);
  std::optional<std::vector<double>> italicAngle = clearTextNumbers(clear, "/ItalicAngle", 1);
  info_.italicAngle = italicAngle ? (*italicAngle)[0] : static_cast<double>(fontInfo.italic_angle);
  info_.isFixedPitch = fontInfo.is_fixed_pitch != 0;
  info_.underlinePosition = fontInfo.underline_position;
  info_.underlineThickness = fontInfo.underline_thickness;

  FT_Fixed box[4];
  bool haveBox = true;
  for (FT_UInt i = 0; i < 4; ++i) haveBox = haveBox && psFontValue(face, PS_DICT_FONT_BBOX, i, box[i]);
  if (haveBox) {
    info_.bboxLeft = fixedToDouble(box[0]);
    info_.bboxBottom = fixedToDouble(box[1]);
    info_.bboxRight = fixedToDouble(box[2]);
    info_.bboxTop = fixedToDouble(box[3]);
  }
  readFontMatrix(clear);
  prepareUndoingFreeTypeTransform();
}

void FontFile::readFontMatrix(std::string_view clearText) {
  if (std::optional<std::vector<double>> m = clearTextNumbers(clearText, "/FontMatrix", 6)) {
    info_.fontMatrix = {(*m)[0], (*m)[1], (*m)[2], (*m)[3], (*m)[4], (*m)[5]};
    return;
  }
  FT_Face face = handles_->face;
  // FreeType divides FontMatrix by its d entry and keeps 1/d as units_per_EM; its entries come
  // in FT_Matrix order xx xy yx yy, that is a c b d.
  FT_Fixed m[4];
  bool haveMatrix = face->units_per_EM > 0;
  for (FT_UInt i = 0; i < 4; ++i) haveMatrix = haveMatrix && psFontValue(face, PS_DICT_FONT_MATRIX, i, m[i]);
  if (haveMatrix) {
    double unitsPerEm = face->units_per_EM;
    info_.fontMatrix = {fixedToDouble(m[0]) / unitsPerEm, fixedToDouble(m[2]) / unitsPerEm,
                        fixedToDouble(m[1]) / unitsPerEm, fixedToDouble(m[3]) / unitsPerEm, 0, 0};
  }
}

// With FT_LOAD_NO_SCALE FreeType still maps outlines through FontMatrix divided by |d| (its
// translation cut to whole units), which is the identity for the usual [k 0 0 k 0 0], and gives
// as advance the x of the mapped width vector plus that translation. Glyph space is what the
// PostScript side needs, so any other such map is undone.
void FontFile::prepareUndoingFreeTypeTransform() {
  const graphics::Matrix& m = info_.fontMatrix;
  double scale = std::abs(m.d);
  if (scale == 0) return;
  graphics::Matrix applied{m.a / scale, m.b / scale, m.c / scale, m.d / scale,
                           std::trunc(m.tx / scale), std::trunc(m.ty / scale)};
  std::optional<graphics::Matrix> inverse = applied.inverted();
  if (applied.isIdentity() || !inverse || applied.a == 0) return;
  freeTypeTransform_ = applied;
  undoFreeTypeTransform_ = *inverse;
}

void FontFile::readEncoding() {
  FT_Face face = handles_->face;
  T1_EncodingType type = T1_ENCODING_TYPE_NONE;
  psFontValue(face, PS_DICT_ENCODING_TYPE, 0, type);
  for (size_t code = 0; code < 256; ++code) {
    std::string name;
    switch (type) {
      case T1_ENCODING_TYPE_ARRAY:
        name = psFontString(face, PS_DICT_ENCODING_ENTRY, static_cast<FT_UInt>(code));
        break;
      case T1_ENCODING_TYPE_STANDARD: name = standardEncoding()[code]; break;
      case T1_ENCODING_TYPE_ISOLATIN1: name = isoLatin1Encoding()[code]; break;
      default: break;
    }
    encoding_[code] = name.empty() ? ".notdef" : name;
  }
}

void FontFile::readGlyphNames() {
  FT_Face face = handles_->face;
  glyphNames_.reserve(static_cast<size_t>(face->num_glyphs));
  char buffer[256];
  for (FT_Long i = 0; i < face->num_glyphs; ++i) {
    if (FT_Get_Glyph_Name(face, static_cast<FT_UInt>(i), buffer, sizeof buffer) != 0) continue;
    glyphNames_.emplace_back(buffer);
    glyphIndexByName_.emplace(glyphNames_.back(), static_cast<unsigned>(i));
  }
}

std::optional<unsigned> FontFile::glyphIndex(std::string_view name) const {
  auto found = glyphIndexByName_.find(std::string(name));
  if (found == glyphIndexByName_.end()) return std::nullopt;
  return found->second;
}

bool FontFile::hasGlyph(std::string_view name) const { return glyphIndex(name).has_value(); }

Glyph FontFile::loadGlyph(std::string_view name) const {
  std::optional<unsigned> index = glyphIndex(name);
  if (!index) index = glyphIndex(".notdef");
  if (!index) return {};
  FT_Face face = handles_->face;
  if (FT_Load_Glyph(face, *index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) != 0 ||
      face->glyph->format != FT_GLYPH_FORMAT_OUTLINE) {
    return {};
  }
  Glyph glyph;
  glyph.outline = outlineToPath(face->glyph->outline);
  glyph.advanceX = static_cast<double>(face->glyph->advance.x);
  if (freeTypeTransform_) {
    glyph.outline = glyph.outline.transformed(undoFreeTypeTransform_);
    glyph.advanceX = (glyph.advanceX - freeTypeTransform_->tx) / freeTypeTransform_->a;
  }
  return glyph;
}

std::shared_ptr<const Glyph> GlyphCache::get(const FontFile& font, std::string_view glyphName) {
  std::pair<uint64_t, std::string> key{font.id(), std::string(glyphName)};
  auto found = glyphs_.find(key);
  if (found != glyphs_.end()) return found->second;
  if (glyphs_.size() >= capacity_) glyphs_.clear();
  auto glyph = std::make_shared<const Glyph>(font.loadGlyph(glyphName));
  glyphs_.emplace(std::move(key), glyph);
  return glyph;
}

}  // namespace sinew::fonts
