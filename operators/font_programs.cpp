// Font programs sinew reads through FreeType from memory (fonts/memory_face.h): FontType 42
// (TrueType in an sfnts array, PLRM 5.8 and Adobe Technical Note 5012) as definefont meets
// it, and CFF FontSets (FontType 2, Technical Note 5176) as the FontSetInit ProcSet's
// StartData reads them, and TrueType files that findfont finds on the system, which become
// Type 42 fonts as in Ghostscript. Also the glyph lookups of these fonts: CharStrings name -> glyph
// index, Metrics, and the CIDMap of CIDFontType 2 fonts for composite fonts.
#include <algorithm>

#include "fonts/memory_face.h"
#include "fonts/encodings.h"
#include "fonts/sfnt.h"
#include "fonts/truetype_file.h"
#include "interp/dict.h"
#include "interp/stream.h"
#include "operators/font_internal.h"
#include "operators/internal.h"
#include "operators/resource.h"

namespace sinew::operators {

using namespace interp;

namespace {

const Object* entry(Interpreter& I, const Object& dict, const char* key) {
  return dictFindName(dict.dict, I.vm.names.intern(key));
}

std::span<const uint8_t> bytesOf(const Object& s) { return {stringData(s), s.size}; }

// The GlyphDirectory (an array, or a dictionary keyed by glyph index) as glyf data by index.
fonts::GlyphDirectoryData glyphDirectoryData(Interpreter& I, const Object& directory) {
  fonts::GlyphDirectoryData glyphs;
  auto set = [&](int64_t index, const Object& value) {
    if (index < 0 || index > 65535) throwError(ErrorCode::invalidfont);
    if (value.type == Type::Null) return;
    if (value.type != Type::String) throwError(ErrorCode::typecheck);
    if (static_cast<size_t>(index) >= glyphs.size()) glyphs.resize(static_cast<size_t>(index) + 1);
    glyphs[static_cast<size_t>(index)] = bytesOf(value);
  };
  if (directory.isArrayLike()) {
    for (uint32_t i = 0; i < directory.size; ++i) set(i, arrayData(directory)[i]);
  } else if (directory.type == Type::Dictionary) {
    for (const auto& e : directory.dict->entries) {
      if (!e.live) continue;
      if (e.key.type != Type::Integer) throwError(ErrorCode::typecheck);
      set(e.key.integer, e.value);
    }
  } else {
    throwError(ErrorCode::typecheck);
  }
  return glyphs;
}

}  // namespace

std::shared_ptr<const fonts::SfntFace> openType42Program(Interpreter& I, const Object& font) {
  const Object* sfnts = entry(I, font, "sfnts");
  if (!sfnts || !sfnts->isArrayLike()) throwError(ErrorCode::invalidfont);
  if (sfnts->size == 0) throwError(ErrorCode::rangecheck);  // gs reads element 0 first
  std::vector<std::span<const uint8_t>> strings;
  for (uint32_t i = 0; i < sfnts->size; ++i) {
    const Object& s = arrayData(*sfnts)[i];
    if (s.type != Type::String) throwError(ErrorCode::typecheck);
    strings.push_back(bytesOf(s));
  }
  std::optional<fonts::GlyphDirectoryData> glyphs;
  if (const Object* directory = entry(I, font, "GlyphDirectory")) glyphs = glyphDirectoryData(I, *directory);
  fonts::SfntAssembly sfnt = fonts::assembleType42(strings, glyphs);
  if (sfnt.bytes.empty()) throwError(ErrorCode::invalidfont);
  fonts::SfntFace::Result opened = fonts::SfntFace::fromMemory(std::move(sfnt.bytes));
  if (!opened.face) throwError(ErrorCode::invalidfont);
  I.vm.account(opened.face->programSize());  // until the next collection counts it with the FID
  return opened.face;
}

// Ghostscript's glyph_to_index (psi/zfont42.c): the CharStrings value of the name when it is
// an integer, else glyph 0 (.notdef). An integer key (glyphshow of a CID-keyed base font) is
// the glyph index itself.
unsigned glyphIndexOfName(Interpreter& I, const Object& font, const Object& glyphName) {
  const Object* charStrings = entry(I, font, "CharStrings");
  if (!charStrings || charStrings->type != Type::Dictionary) return 0;
  const Object* value = dictFind(charStrings->dict, normalizeKey(I.vm, glyphName));
  if (!value || value->type != Type::Integer || value->integer < 0 || value->integer > 0xffffffffLL) return 0;
  return static_cast<unsigned>(value->integer);
}

std::optional<GlyphMetrics> metricsOverride(Interpreter& I, const Object& font, const Object& glyphName) {
  const Object* metrics = entry(I, font, "Metrics");
  if (!metrics || metrics->type != Type::Dictionary) return std::nullopt;
  const Object* m = dictFind(metrics->dict, normalizeKey(I.vm, glyphName));
  if (!m) return std::nullopt;
  // A number is the width; [sbx wx] carries it second, [sbx sby wx wy] third and fourth.
  if (m->isNumber()) return GlyphMetrics{{m->number(), 0}, std::nullopt};
  if (!m->isArrayLike() || (m->size != 2 && m->size != 4)) throwError(ErrorCode::invalidfont);
  double v[4] = {0, 0, 0, 0};
  for (uint32_t i = 0; i < m->size; ++i) {
    if (!arrayData(*m)[i].isNumber()) throwError(ErrorCode::typecheck);
    v[i] = arrayData(*m)[i].number();
  }
  if (m->size == 2) return GlyphMetrics{{v[1], 0}, graphics::Point{v[0], 0}};
  return GlyphMetrics{{v[2], v[3]}, graphics::Point{v[0], v[1]}};
}

unsigned cidToGlyphIndex(Interpreter& I, const Object& cidFont, unsigned cid) {
  const Object* map = entry(I, cidFont, "CIDMap");
  if (!map) return cid;
  // The PLRM adds an integer CIDMap to the CID; Ghostscript 10 maps the CID to itself (checked
  // by showing through CIDMap 2 and CIDMap 0, testsuite/conformance/cid-truetype.ps), as here.
  if (map->type == Type::Integer) return cid;
  if (map->type == Type::Dictionary) {
    const Object* gid = dictFind(map->dict, Object::makeInt(cid));
    return gid && gid->type == Type::Integer && gid->integer >= 0 ? static_cast<unsigned>(gid->integer) : 0;
  }
  const Object* gdBytesObject = entry(I, cidFont, "GDBytes");
  int64_t gdBytes = gdBytesObject && gdBytesObject->type == Type::Integer ? gdBytesObject->integer : 2;
  if (gdBytes < 1 || gdBytes > 4) throwError(ErrorCode::invalidfont);
  // A string, or an array of strings read as one (each string whole: CIDMap has no padding).
  std::vector<std::span<const uint8_t>> strings;
  if (map->type == Type::String) {
    strings.push_back(bytesOf(*map));
  } else if (map->isArrayLike()) {
    for (uint32_t i = 0; i < map->size; ++i) {
      const Object& s = arrayData(*map)[i];
      if (s.type != Type::String) throwError(ErrorCode::typecheck);
      strings.push_back(bytesOf(s));
    }
  } else {
    throwError(ErrorCode::typecheck);
  }
  uint64_t at = static_cast<uint64_t>(cid) * static_cast<uint64_t>(gdBytes);
  unsigned gid = 0;
  for (int64_t n = 0; n < gdBytes; ++n, ++at) {
    uint64_t offset = at;
    size_t i = 0;
    while (i < strings.size() && offset >= strings[i].size()) offset -= strings[i++].size();
    if (i == strings.size()) return 0;  // past the map: .notdef
    gid = (gid << 8) | strings[i][offset];
  }
  return gid;
}

namespace {

void put(Interpreter& I, const Object& d, std::string_view key, const Object& value) {
  dictPut(I.vm, d.dict, I.vm.name(key), value);
}

Object realArray(Interpreter& I, std::initializer_list<double> values) {
  Object a = I.vm.newArray(values.size());
  size_t i = 0;
  for (double v : values) a.array->elements[i++] = Object::makeReal(static_cast<float>(v));
  return a;
}

// What every font dictionary of a CFF FontSet has: FontMatrix, FontBBox, and the program.
void putCffProgram(Interpreter& I, const Object& d, const std::shared_ptr<const fonts::CffFace>& face) {
  const fonts::FontInfo& info = face->info();
  const graphics::Matrix& m = info.fontMatrix;
  put(I, d, "FontMatrix", realArray(I, {m.a, m.b, m.c, m.d, m.tx, m.ty}));
  Object bbox = realArray(I, {info.bboxLeft, info.bboxBottom, info.bboxRight, info.bboxTop});
  bbox.setExecutable(true);
  put(I, d, "FontBBox", bbox);
  auto handle = std::make_shared<FontHandle>();
  handle->kind = FontKind::Cff;
  handle->cff = face;
  Object fid = fontIdObject(I, handle);
  put(I, d, "FID", fid);
  // Kept apart from FID, which a re-encoded copy drops: definefont finds the program here.
  put(I, d, ".CFFProgram", fid);
}

// The font dictionary of one name-keyed font of a CFF FontSet, as FontType 2.
Object cffFontDictionary(Interpreter& I, const std::shared_ptr<const fonts::CffFace>& face) {
  const fonts::FontInfo& info = face->info();
  Object d = I.vm.newDict(16);
  put(I, d, "FontName", I.vm.name(info.fontName));
  put(I, d, "FontType", Object::makeInt(2));
  put(I, d, "PaintType", Object::makeInt(0));
  Object encoding = I.vm.newArray(256);
  for (int i = 0; i < 256; ++i) encoding.array->elements[i] = I.vm.name(face->builtinEncoding()[i]);
  put(I, d, "Encoding", encoding);
  Object charStrings = I.vm.newDict(face->glyphNames().size());
  int64_t index = 0;
  for (const std::string& name : face->glyphNames()) dictPut(I.vm, charStrings.dict, I.vm.name(name), Object::makeInt(index++));
  put(I, d, "CharStrings", charStrings);
  put(I, d, "Private", I.vm.newDict(1));
  putCffProgram(I, d, face);
  return d;
}

// A CID-keyed font of a CFF FontSet as a CIDFontType 0 CIDFont (the CIDFont resource the
// descendant of a FontType 0 composite font finds): glyphs come by CID from the CffFace.
Object cffCidFontDictionary(Interpreter& I, const std::shared_ptr<const fonts::CffFace>& face) {
  const fonts::FontInfo& info = face->info();
  Object d = I.vm.newDict(12);
  put(I, d, "CIDFontName", I.vm.name(info.fontName));
  put(I, d, "CIDFontType", Object::makeInt(0));
  put(I, d, "FontType", Object::makeInt(9));
  fonts::CffFace::CidSystemInfo ros = face->cidSystemInfo();
  Object systemInfo = I.vm.newDict(3);
  put(I, systemInfo, "Registry", I.vm.newString(ros.registry));
  put(I, systemInfo, "Ordering", I.vm.newString(ros.ordering));
  put(I, systemInfo, "Supplement", Object::makeInt(ros.supplement));
  put(I, d, "CIDSystemInfo", systemInfo);
  put(I, d, "CIDCount", Object::makeInt(face->glyphCount()));
  putCffProgram(I, d, face);
  return d;
}

// The sfnts strings of a whole sfnt: pieces of even length under the 65535-byte string limit,
// the last one padded to even length (joinSfntStrings drops that byte again).
Object sfntsArray(Interpreter& I, const std::vector<uint8_t>& sfnt) {
  constexpr size_t kPiece = 65534;
  size_t pieces = (sfnt.size() + kPiece - 1) / kPiece;
  Object sfnts = I.vm.newArray(pieces);
  for (size_t i = 0; i < pieces; ++i) {
    size_t begin = i * kPiece, length = std::min(kPiece, sfnt.size() - begin);
    std::string piece(reinterpret_cast<const char*>(sfnt.data() + begin), length);
    if (piece.size() % 2) piece.push_back('\0');
    sfnts.array->elements[i] = I.vm.newString(piece);
  }
  return sfnts;
}

// CharStrings and Encoding as gs's .charkeys makes them: with post names, CharStrings inverts
// them and code c is the name of the glyph the cmap gives it; without, the Encoding is
// ISOLatin1Encoding (StandardEncoding for a cmap other than Microsoft Unicode, where gs takes
// a symbol encoding) and each name maps to the glyph of its code.
void putTrueTypeGlyphNames(Interpreter& I, const Object& d, const fonts::TrueTypeFileFont& tt) {
  Object encoding = I.vm.newArray(256);
  Object charStrings = I.vm.newDict(std::max<size_t>(tt.glyphNames.size(), 256) + 1);
  if (!tt.glyphNames.empty()) {
    int64_t index = 0;
    for (const std::string& name : tt.glyphNames) dictPut(I.vm, charStrings.dict, I.vm.name(name), Object::makeInt(index++));
    for (int code = 0; code < 256; ++code) {
      unsigned glyph = tt.codeGlyphs[code];
      encoding.array->elements[code] = I.vm.name(glyph < tt.glyphNames.size() ? tt.glyphNames[glyph] : ".notdef");
    }
  } else {
    const fonts::Encoding& names = tt.unicodeCmap ? fonts::isoLatin1Encoding() : fonts::standardEncoding();
    for (int code = 0; code < 256; ++code) {
      Object name = I.vm.name(names[code]);
      encoding.array->elements[code] = name;
      if (!dictFind(charStrings.dict, name)) dictPut(I.vm, charStrings.dict, name, Object::makeInt(tt.codeGlyphs[code]));
    }
  }
  Object notdef = I.vm.name(".notdef");
  if (!dictFind(charStrings.dict, notdef)) dictPut(I.vm, charStrings.dict, notdef, Object::makeInt(0));
  charStrings.dict->access = Access::ReadOnly;
  put(I, d, "CharStrings", charStrings);
  put(I, d, "Encoding", encoding);
}

// Reads `count` bytes of the current file (the binary after StartData).
std::vector<uint8_t> readCurrentFile(Interpreter& I, int64_t count) {
  Object file = I.currentFile();
  if (file.type != Type::File) throwError(ErrorCode::ioerror);
  Stream& stream = *static_cast<FileStore*>(file.external)->stream;
  std::vector<uint8_t> bytes;
  bytes.reserve(static_cast<size_t>(std::min<int64_t>(count, 1 << 20)));
  for (int64_t i = 0; i < count; ++i) {
    int c = stream.read();
    if (c < 0) throwError(ErrorCode::ioerror);
    bytes.push_back(static_cast<uint8_t>(c));
  }
  return bytes;
}

// resname count|string StartData -   (the FontSetInit ProcSet's: the binary CFF follows)
// Each name-keyed font of the FontSet is defined under its own name (a CID-keyed one as a
// CIDFont resource), and the ProcSet that the FontSet's `begin` opened is ended (as
// Ghostscript's StartData ends it).
void opStartData(Interpreter& I) {
  Object data = I.operand(0);
  if (data.type != Type::Integer && data.type != Type::String) throwError(ErrorCode::typecheck);
  if (data.type == Type::Integer && (data.integer < 0 || data.integer > (int64_t{1} << 30))) throwError(ErrorCode::rangecheck);
  std::vector<uint8_t> cff = data.type == Type::String
                                 ? std::vector<uint8_t>(stringData(data), stringData(data) + data.size)
                                 : readCurrentFile(I, data.integer);
  I.pop(2);
  long count = fonts::CffFace::fontCount(cff);
  if (count <= 0) throwError(ErrorCode::invalidfont);
  for (long i = 0; i < count; ++i) {
    fonts::CffFace::Result opened = fonts::CffFace::fromMemory(cff, i);
    if (!opened.face) throwError(ErrorCode::invalidfont);
    Object name = I.vm.name(opened.face->info().fontName);
    if (opened.face->isCidKeyed()) {
      Object cidFont = cffCidFontDictionary(I, opened.face);
      cidFont.dict->access = Access::ReadOnly;
      defineResourceInstance(I, "CIDFont", name, cidFont);
      continue;
    }
    Object font = cffFontDictionary(I, opened.face);
    font.dict->access = Access::ReadOnly;
    enterFont(I, name, font);
  }
  I.endDict();
}

const OperatorDef kFontProgramOperators[] = {{"StartData", opStartData, 2}};

}  // namespace

Object trueTypeFileFont(Interpreter& I, const std::string& path) {
  std::string error;
  std::optional<fonts::TrueTypeFileFont> tt = fonts::readTrueTypeFile(path, error);
  if (!tt) throwError(ErrorCode::invalidfont);
  Vm::GlobalScope global(I.vm, true);
  Object d = I.vm.newDict(16);
  put(I, d, "FontName", I.vm.newString(tt->postScriptName));
  put(I, d, "FontType", Object::makeInt(42));
  put(I, d, "PaintType", Object::makeInt(0));
  put(I, d, "FontMatrix", realArray(I, {1, 0, 0, 1, 0, 0}));
  put(I, d, "FontBBox", realArray(I, {tt->bbox[0], tt->bbox[1], tt->bbox[2], tt->bbox[3]}));
  Object info = I.vm.newDict(8);
  put(I, info, "FamilyName", I.vm.newString(tt->familyName));
  put(I, info, "FullName", I.vm.newString(tt->fullName));
  put(I, info, "Notice", I.vm.newString(tt->notice));
  put(I, info, "Version", I.vm.newString(tt->version));
  put(I, info, "ItalicAngle", Object::makeReal(static_cast<float>(tt->italicAngle)));
  put(I, info, "isFixedPitch", Object::makeBool(tt->isFixedPitch));
  put(I, info, "UnderlinePosition", Object::makeReal(static_cast<float>(tt->underlinePosition)));
  put(I, info, "UnderlineThickness", Object::makeReal(static_cast<float>(tt->underlineThickness)));
  put(I, d, "FontInfo", info);
  putTrueTypeGlyphNames(I, d, *tt);
  put(I, d, "sfnts", sfntsArray(I, tt->sfnt));
  put(I, d, "PathLoad", I.vm.newString(path));
  auto handle = std::make_shared<FontHandle>();
  handle->kind = FontKind::Type42;
  fonts::SfntFace::Result opened = fonts::SfntFace::fromMemory(std::move(tt->sfnt));
  if (!opened.face) throwError(ErrorCode::invalidfont);
  handle->sfnt = std::move(opened.face);
  put(I, d, "FID", fontIdObject(I, handle));
  d.dict->access = Access::ReadOnly;
  return d;
}

std::shared_ptr<const fonts::CffFace> cffProgramOf(Interpreter& I, const Object& font) {
  const Object* program = entry(I, font, ".CFFProgram");
  if (!program || program->type != Type::FontID) throwError(ErrorCode::invalidfont);
  auto handle = static_cast<FontIdStore*>(program->external)->handle;
  if (!handle->cff) throwError(ErrorCode::invalidfont);
  return handle->cff;
}

void registerFontProgramOperators(Interpreter& I) {
  I.registerOperators(kFontProgramOperators);
  Vm::GlobalScope global(I.vm, true);
  // StartData lives in the FontSetInit ProcSet only, not in systemdict (as in Ghostscript).
  Object startData = I.operatorObject("StartData");
  dictRemove(I.vm, I.systemdict.dict, I.vm.name("StartData"));
  Object fontSetInit = I.vm.newDict(4);
  put(I, fontSetInit, "StartData", startData);
  fontSetInit.dict->access = Access::ReadOnly;
  defineResourceInstance(I, "ProcSet", I.vm.name("FontSetInit"), fontSetInit);
}

}  // namespace sinew::operators
