#include "fonts/memory_face.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_CID_H
#include FT_DRIVER_H
#include FT_MODULE_H
#include FT_FONT_FORMATS_H
#include FT_TYPE1_TABLES_H

#include <atomic>
#include <cmath>

#include "fonts/freetype_outline.h"

namespace sinew::fonts {

struct MemoryFace::Handles {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::vector<uint8_t> bytes;  // FreeType reads from them for the face's lifetime

  ~Handles() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

namespace {

std::atomic<uint64_t> nextFaceId{1u << 30};  // apart from FontFile's ids, which share caches

// Ghostscript's FreeType bridge (base/fapi_ft.c) loads TrueType glyphs with these flags: no
// FT_LOAD_NO_HINTING, so the font's instructions run (seen by interposing FT_Load_Glyph).
constexpr FT_Int32 kGhostscriptTrueTypeLoad = FT_LOAD_NO_BITMAP | FT_LOAD_MONOCHROME | FT_LOAD_LINEAR_DESIGN;

std::string_view formatOf(FT_Face face) {
  const char* format = FT_Get_Font_Format(face);
  return format ? format : "";
}

}  // namespace

MemoryFace::MemoryFace(std::unique_ptr<Handles> handles) : handles_(std::move(handles)), id_(nextFaceId++) {}
MemoryFace::~MemoryFace() = default;

std::unique_ptr<MemoryFace> MemoryFace::open(std::vector<uint8_t> bytes, long faceIndex, std::string& error) {
  auto handles = std::make_unique<Handles>();
  handles->bytes = std::move(bytes);
  if (FT_Init_FreeType(&handles->library) != 0) {
    error = "FreeType failed to start";
    return nullptr;
  }
  // Ghostscript's TrueType glyphs are hinted as by FreeType's classic (version 35) interpreter,
  // which grid-fits both axes (p0 of DejaVu's C lands on a whole pixel in x under gs, not so
  // with the default version 40).
  FT_UInt interpreterVersion = TT_INTERPRETER_VERSION_35;
  FT_Property_Set(handles->library, "truetype", "interpreter-version", &interpreterVersion);
  int status = FT_New_Memory_Face(handles->library, handles->bytes.data(),
                                  static_cast<FT_Long>(handles->bytes.size()), faceIndex, &handles->face);
  if (status != 0 || !handles->face) {
    error = "not a font FreeType can read (FreeType error " + std::to_string(status) + ")";
    return nullptr;
  }
  // Face -1 only counts the faces.
  if (faceIndex >= 0 && (handles->face->units_per_EM == 0 || !FT_IS_SCALABLE(handles->face))) {
    error = "font without outlines or units per em";
    return nullptr;
  }
  return std::unique_ptr<MemoryFace>(new MemoryFace(std::move(handles)));
}

unsigned MemoryFace::glyphCount() const { return static_cast<unsigned>(std::max<FT_Long>(handles_->face->num_glyphs, 0)); }
size_t MemoryFace::programSize() const { return handles_->bytes.size(); }
const std::vector<uint8_t>& MemoryFace::program() const { return handles_->bytes; }
unsigned MemoryFace::unitsPerEm() const { return handles_->face->units_per_EM; }

std::optional<Glyph> MemoryFace::loadUnscaled(unsigned glyphIndex) const {
  FT_Face face = handles_->face;
  if (glyphIndex >= glyphCount()) return std::nullopt;
  if (FT_Load_Glyph(face, glyphIndex, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) != 0 ||
      face->glyph->format != FT_GLYPH_FORMAT_OUTLINE) {
    return std::nullopt;
  }
  Glyph glyph;
  glyph.outline = outlineToPath(face->glyph->outline);
  glyph.advanceX = static_cast<double>(face->glyph->advance.x);
  return glyph;
}

// ---- SfntFace ----

SfntFace::Result SfntFace::fromMemory(std::vector<uint8_t> sfnt) {
  std::string error;
  std::unique_ptr<MemoryFace> face = MemoryFace::open(std::move(sfnt), 0, error);
  if (!face) return {nullptr, error};
  if (formatOf(face->handles().face) != "TrueType") return {nullptr, "not a TrueType font"};
  return {std::shared_ptr<const SfntFace>(new SfntFace(std::move(face))), {}};
}

Glyph SfntFace::loadGlyph(unsigned glyphIndex) const {
  std::optional<Glyph> glyph = face_->loadUnscaled(checkedIndex(glyphIndex));
  if (!glyph) return {};
  double em = 1.0 / unitsPerEm();
  glyph->outline = glyph->outline.transformed(graphics::Matrix{em, 0, 0, em, 0, 0});
  glyph->advanceX *= em;
  return *glyph;
}

bool SfntFace::ScaledKey::operator==(const ScaledKey& o) const {
  const FreeTypeScaling& a = scaling;
  const FreeTypeScaling& b = o.scaling;
  return glyphIndex == o.glyphIndex && a.charWidth == b.charWidth && a.charHeight == b.charHeight &&
         a.xResolution == b.xResolution && a.yResolution == b.yResolution && a.xx == b.xx && a.xy == b.xy &&
         a.yx == b.yx && a.yy == b.yy;
}

size_t SfntFace::ScaledKeyHash::operator()(const ScaledKey& k) const {
  const FreeTypeScaling& s = k.scaling;
  size_t h = k.glyphIndex;
  for (int64_t v : {s.charWidth, s.charHeight, int64_t(s.xResolution), int64_t(s.yResolution), s.xx, s.xy, s.yx, s.yy})
    h = h * 1000003u ^ std::hash<int64_t>{}(v);
  return h;
}

const graphics::Path& SfntFace::loadScaledGlyph(unsigned glyphIndex, const FreeTypeScaling& scaling) const {
  ScaledKey key{checkedIndex(glyphIndex), scaling};
  auto found = scaledGlyphs_.find(key);
  if (found != scaledGlyphs_.end()) return found->second;
  if (scaledGlyphs_.size() >= kScaledGlyphsKept) scaledGlyphs_.clear();
  return scaledGlyphs_.emplace(key, hintedGlyph(key.glyphIndex, scaling)).first->second;
}

graphics::Path SfntFace::hintedGlyph(unsigned glyphIndex, const FreeTypeScaling& scaling) const {
  FT_Face face = face_->handles().face;
  FT_Matrix transform{static_cast<FT_Fixed>(scaling.xx), static_cast<FT_Fixed>(scaling.xy),
                      static_cast<FT_Fixed>(scaling.yx), static_cast<FT_Fixed>(scaling.yy)};
  if (FT_Set_Char_Size(face, static_cast<FT_F26Dot6>(scaling.charWidth), static_cast<FT_F26Dot6>(scaling.charHeight),
                       scaling.xResolution, scaling.yResolution) != 0) {
    return {};
  }
  FT_Set_Transform(face, &transform, nullptr);
  FT_Error status = FT_Load_Glyph(face, glyphIndex, kGhostscriptTrueTypeLoad);
  FT_Set_Transform(face, nullptr, nullptr);
  if (status != 0 || face->glyph->format != FT_GLYPH_FORMAT_OUTLINE) return {};
  // 26.6 pixels, y up -> pixels, y down.
  return outlineToPathAsGhostscript(face->glyph->outline)
      .transformed(graphics::Matrix{1.0 / 64, 0, 0, -1.0 / 64, 0, 0});
}

// ---- CffFace ----

long CffFace::fontCount(const std::vector<uint8_t>& cff) {
  std::string error;
  std::unique_ptr<MemoryFace> face = MemoryFace::open(cff, -1, error);
  return face ? face->handles().face->num_faces : 0;
}

CffFace::Result CffFace::fromMemory(std::vector<uint8_t> cff, long fontIndex) {
  std::string error;
  std::unique_ptr<MemoryFace> face = MemoryFace::open(std::move(cff), fontIndex, error);
  if (!face) return {nullptr, error};
  std::string_view format = formatOf(face->handles().face);
  if (format != "CFF") return {nullptr, "not a CFF font"};
  std::shared_ptr<CffFace> result(new CffFace(std::move(face)));
  result->readInfo();
  if (result->cidKeyed_) {
    result->readCidMap();
  } else {
    result->readGlyphNamesAndEncoding();
  }
  return {std::move(result), {}};
}

void CffFace::readInfo() {
  FT_Face face = face_->handles().face;
  const char* name = FT_Get_Postscript_Name(face);
  info_.fontName = name ? name : "";
  PS_FontInfoRec fontInfo;
  if (FT_Get_PS_Font_Info(face, &fontInfo) == 0) {
    auto text = [](const FT_String* s) { return s ? std::string(s) : std::string(); };
    info_.familyName = text(fontInfo.family_name);
    info_.fullName = text(fontInfo.full_name);
    info_.weight = text(fontInfo.weight);
    info_.italicAngle = fontInfo.italic_angle;
    info_.isFixedPitch = fontInfo.is_fixed_pitch != 0;
    info_.underlinePosition = fontInfo.underline_position;
    info_.underlineThickness = fontInfo.underline_thickness;
  }
  info_.bboxLeft = static_cast<double>(face->bbox.xMin);
  info_.bboxBottom = static_cast<double>(face->bbox.yMin);
  info_.bboxRight = static_cast<double>(face->bbox.xMax);
  info_.bboxTop = static_cast<double>(face->bbox.yMax);
  double scale = 1.0 / face->units_per_EM;
  info_.fontMatrix = {scale, 0, 0, scale, 0, 0};
  FT_Bool isCid = 0;
  cidKeyed_ = FT_Get_CID_Is_Internally_CID_Keyed(face, &isCid) == 0 && isCid;
}

void CffFace::readGlyphNamesAndEncoding() {
  FT_Face face = face_->handles().face;
  char buffer[256];
  glyphNames_.resize(glyphCount());
  for (unsigned i = 0; i < glyphCount(); ++i) {
    if (FT_Get_Glyph_Name(face, i, buffer, sizeof buffer) == 0) glyphNames_[i] = buffer;
    if (glyphNames_[i].empty()) glyphNames_[i] = i == 0 ? ".notdef" : "gid" + std::to_string(i);
  }
  encoding_.fill(".notdef");
  // FreeType offers the CFF's own encoding as one of Adobe's charmaps.
  for (FT_Encoding encoding : {FT_ENCODING_ADOBE_CUSTOM, FT_ENCODING_ADOBE_STANDARD, FT_ENCODING_ADOBE_EXPERT}) {
    if (FT_Select_Charmap(face, encoding) != 0) continue;
    for (unsigned code = 0; code < 256; ++code) {
      FT_UInt index = FT_Get_Char_Index(face, code);
      if (index != 0 && index < glyphNames_.size()) encoding_[code] = glyphNames_[index];
    }
    break;
  }
}

// FreeType's CFF driver takes the glyph "index" of a CID-keyed font as a CID and maps it through
// the charset itself (cff_slot_load); the charset read here answers which CIDs are present.
void CffFace::readCidMap() {
  FT_Face face = face_->handles().face;
  for (unsigned i = 0; i < glyphCount(); ++i) {
    FT_UInt cid = 0;
    if (FT_Get_CID_From_Glyph_Index(face, i, &cid) == 0 && (cid != 0 || i == 0)) {
      glyphIndexByCid_.emplace(cid, i);
      cidByGlyphIndex_.emplace(i, cid);
    }
  }
}

Glyph CffFace::loadGlyph(unsigned glyphIndex) const {
  unsigned index = glyphIndex;
  if (cidKeyed_) {
    auto found = cidByGlyphIndex_.find(glyphIndex);
    if (found == cidByGlyphIndex_.end()) return {};
    index = found->second;
  }
  std::optional<Glyph> glyph = face_->loadUnscaled(index);
  return glyph ? *glyph : Glyph{};
}

CffFace::CidSystemInfo CffFace::cidSystemInfo() const {
  const char* registry = nullptr;
  const char* ordering = nullptr;
  FT_Int supplement = 0;
  CidSystemInfo info;
  if (FT_Get_CID_Registry_Ordering_Supplement(face_->handles().face, &registry, &ordering, &supplement) == 0) {
    info = {registry ? registry : "", ordering ? ordering : "", supplement};
  }
  return info;
}

std::optional<unsigned> CffFace::glyphIndexOfCid(unsigned cid) const {
  auto found = glyphIndexByCid_.find(cid);
  if (found == glyphIndexByCid_.end()) return std::nullopt;
  return found->second;
}

Glyph CffFace::loadGlyphByCid(unsigned cid) const {
  if (!cidKeyed_) return loadGlyph(cid);
  std::optional<Glyph> glyph = face_->loadUnscaled(glyphIndexOfCid(cid) ? cid : 0);
  return glyph ? *glyph : Glyph{};
}

}  // namespace sinew::fonts
