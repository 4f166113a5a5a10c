// Composite fonts and CIDFonts (operators/composite_font.h). The decoding of shown strings
// follows PLRM 5.10.1 for each FMapType; the CMap of FMapType 9 is fonts/cmap.h's. CIDFontType 0
// glyphs are Type 1 charstrings found through the CIDMap (PLRM 5.11.3) and run by
// fonts/type1_charstring.cpp; CIDFontType 1 glyphs are BuildGlyph procedures, which show.cpp runs
// as it runs Type 3 glyphs.
#include "operators/composite_font.h"

#include <algorithm>
#include <unordered_map>

#include "fonts/type1.h"
#include "interp/dict.h"
#include "operators/cmap.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/resource.h"

namespace sinew::operators {

using namespace interp;

namespace {

const Object* entry(Interpreter& I, const Object& dict, const char* key) {
  return dictFindName(dict.dict, I.vm.names.intern(key));
}

int64_t integerEntry(Interpreter& I, const Object& dict, const char* key, int64_t fallback) {
  const Object* v = entry(I, dict, key);
  if (!v) return fallback;
  if (v->type != Type::Integer) throwError(ErrorCode::invalidfont);
  return v->integer;
}

int64_t fontTypeOf(Interpreter& I, const Object& font) {
  if (font.type != Type::Dictionary) throwError(ErrorCode::invalidfont);
  const Object* t = entry(I, font, "FontType");
  if (!t || t->type != Type::Integer) throwError(ErrorCode::invalidfont);
  return t->integer;
}

const Object& arrayEntry(Interpreter& I, const Object& dict, const char* key) {
  const Object* v = entry(I, dict, key);
  if (!v || !v->isArrayLike()) throwError(ErrorCode::invalidfont);
  return *v;
}

// ---- definition ----

void checkFontType0(Interpreter& I, const Object& font, int depth) {
  if (depth > kMaxCompositeDepth) throwError(ErrorCode::invalidfont);
  int64_t fmap = integerEntry(I, font, "FMapType", -1);
  if (fmap < 2 || fmap > 9) throwError(ErrorCode::invalidfont);
  const Object& fdep = arrayEntry(I, font, "FDepVector");
  if (fdep.size == 0) throwError(ErrorCode::invalidfont);
  if (fmap == 9) {
    const Object* cmap = entry(I, font, "CMap");
    if (!cmap) throwError(ErrorCode::invalidfont);
    cmapOf(I, *cmap);
  }
  const Object& encoding = arrayEntry(I, font, "Encoding");  // gs wants it for FMapType 9 too
  for (uint32_t i = 0; i < encoding.size; ++i)
    if (arrayData(encoding)[i].type != Type::Integer) throwError(ErrorCode::typecheck);
  if (fmap == 6) {
    const Object* subs = entry(I, font, "SubsVector");
    if (!subs || subs->type != Type::String || subs->size < 1) throwError(ErrorCode::invalidfont);
    uint32_t width = stringData(*subs)[0] + 1u;
    if (width > 4 || (subs->size - 1) % width != 0) throwError(ErrorCode::invalidfont);
  }
  for (uint32_t i = 0; i < fdep.size; ++i) {
    const Object& d = arrayData(fdep)[i];
    int64_t type = fontTypeOf(I, d);
    if (!entry(I, d, "FID")) throwError(ErrorCode::invalidfont);
    if (type == 0) {
      if (fmap == 9) throwError(ErrorCode::invalidfont);
      checkFontType0(I, d, depth + 1);
    }
  }
}

void checkCidFont(Interpreter& I, const Object& font, int64_t fontType) {
  int64_t cidType = integerEntry(I, font, "CIDFontType", fontType - 9);
  if (cidType != fontType - 9) throwError(ErrorCode::invalidfont);
  const Object* info = entry(I, font, "CIDSystemInfo");
  if (!info || info->type != Type::Dictionary) throwError(ErrorCode::rangecheck);  // as gs
  if (fontType == 10) {
    const Object* build = entry(I, font, "BuildGlyph");
    if (!build || !build->isProcedure()) throwError(ErrorCode::invalidfont);
  } else if (fontType == 9) {
    const Object& fdArray = arrayEntry(I, font, "FDArray");
    if (fdArray.size == 0) throwError(ErrorCode::invalidfont);
    for (uint32_t i = 0; i < fdArray.size; ++i)
      if (arrayData(fdArray)[i].type != Type::Dictionary) throwError(ErrorCode::invalidfont);
    int64_t fdBytes = integerEntry(I, font, "FDBytes", 1), gdBytes = integerEntry(I, font, "GDBytes", 2);
    if (fdBytes < 0 || fdBytes > 4 || gdBytes < 0 || gdBytes > 4) throwError(ErrorCode::invalidfont);
    if (!entry(I, font, "GlyphDirectory") && (gdBytes < 1 || !entry(I, font, "GlyphData")))
      throwError(ErrorCode::invalidfont);
  }
}

// ---- decoding ----

struct StringDecoder {
  Interpreter& I;
  std::span<const uint8_t> bytes;
  size_t pos = 0;
  std::unordered_map<const DictStore*, int> selected;  // escape and shift selections

  bool atEnd() const { return pos >= bytes.size(); }
  uint8_t next() {
    if (atEnd()) throwError(ErrorCode::rangecheck);
    return bytes[pos++];
  }
  uint32_t nextCode(uint32_t width) {
    uint32_t v = 0;
    for (uint32_t i = 0; i < width; ++i) v = v << 8 | next();
    return v;
  }
};

struct Selection {
  int64_t fontNumber = 0;
  uint32_t code = 0;
  bool viaEncoding = true;  // font numbers index Encoding (all but FMapType 9)
  bool isCid = false;
};

Object descendantFont(Interpreter& I, const Object& font, const Selection& s) {
  int64_t index = s.fontNumber;
  if (s.viaEncoding) {
    const Object& encoding = arrayEntry(I, font, "Encoding");
    if (index < 0 || index >= encoding.size) throwError(ErrorCode::rangecheck);
    const Object& e = arrayData(encoding)[index];
    if (e.type != Type::Integer) throwError(ErrorCode::invalidfont);
    index = e.integer;
  }
  const Object& fdep = arrayEntry(I, font, "FDepVector");
  if (index < 0 || index >= fdep.size) throwError(ErrorCode::rangecheck);
  const Object& d = arrayData(fdep)[index];
  if (d.type != Type::Dictionary) throwError(ErrorCode::invalidfont);
  return d;
}

// Escape (3), double escape (7) and shift (8) mappings: selection bytes, then a code byte for a
// base font. A composite font selected takes the bytes after its selection, its own escapes
// among them: as gs reads them, escapes belong to the innermost escape-mapped font of the
// current selections, and never return to its parents. False when the string ends after a
// selection of a base font.
bool selectModal(Interpreter& I, const Object& font, int64_t fmap, StringDecoder& in, Selection& s) {
  int& current = in.selected[font.dict];
  int64_t esc = integerEntry(I, font, "EscChar", 255);
  int64_t shiftIn = integerEntry(I, font, "ShiftIn", 15), shiftOut = integerEntry(I, font, "ShiftOut", 14);
  // 0: a base font is selected, 1: a composite font, 2: an escape-mapped composite font.
  auto selectedKind = [&] {
    // A selection beyond Encoding is refused when it is made, as gs does.
    if (current >= static_cast<int64_t>(arrayEntry(I, font, "Encoding").size)) throwError(ErrorCode::rangecheck);
    s.fontNumber = current;
    Object child = descendantFont(I, font, s);
    if (fontTypeOf(I, child) != 0) return 0;
    int64_t childMap = integerEntry(I, child, "FMapType", -1);
    return childMap == 3 || childMap == 7 || childMap == 8 ? 2 : 1;
  };
  if (selectedKind() == 2) return true;  // escapes are the innermost escape-mapped font's
  while (!in.atEnd()) {
    uint8_t b = in.bytes[in.pos];
    if (fmap == 8 && (b == shiftIn || b == shiftOut)) {
      ++in.pos;
      current = b == shiftOut ? 1 : 0;
    } else if (fmap != 8 && b == esc) {
      ++in.pos;
      int n = in.next();
      current = fmap == 7 && n == esc ? 256 + in.next() : n;
    } else {
      break;
    }
    if (selectedKind() == 2) return true;
  }
  if (in.atEnd()) return false;
  if (selectedKind() == 1) return true;
  s.code = in.next();
  return true;
}

// SubsVector (6): the code is split into consecutive ranges, one per font number.
void selectSubsVector(Interpreter& I, const Object& font, StringDecoder& in, Selection& s) {
  const Object* subs = entry(I, font, "SubsVector");
  if (!subs || subs->type != Type::String || subs->size < 1) throwError(ErrorCode::invalidfont);
  const uint8_t* v = stringData(*subs);
  uint32_t width = v[0] + 1u;
  if (width > 4 || (subs->size - 1) % width != 0) throwError(ErrorCode::invalidfont);
  uint64_t code = in.nextCode(width), start = 0;
  uint32_t ranges = (subs->size - 1) / width;
  s.fontNumber = ranges;  // the last range is implicit: what is above the listed ones
  for (uint32_t r = 0; r < ranges; ++r) {
    uint64_t size = 0;
    for (uint32_t i = 0; i < width; ++i) size = size << 8 | v[1 + r * width + i];
    if (code < start + size) {
      s.fontNumber = r;
      break;
    }
    start += size;
  }
  s.code = static_cast<uint32_t>(code - start);
}

// Reads the font number and code of one level; false when the string ends in a selection.
bool selectDescendant(Interpreter& I, const Object& font, StringDecoder& in, Selection& s) {
  int64_t fmap = integerEntry(I, font, "FMapType", -1);
  switch (fmap) {
    case 2: s.fontNumber = in.next(); s.code = in.next(); return true;
    case 4: { uint8_t b = in.next(); s.fontNumber = b >> 7; s.code = b & 0x7F; return true; }
    case 5: { uint32_t v = in.nextCode(2); s.fontNumber = v >> 7; s.code = v & 0x7F; return true; }
    case 3: case 7: case 8: return selectModal(I, font, fmap, in, s);
    case 6: selectSubsVector(I, font, in, s); return true;
    case 9: {
      const Object* cmapDict = entry(I, font, "CMap");
      if (!cmapDict) throwError(ErrorCode::invalidfont);
      fonts::DecodedCode d = cmapOf(I, *cmapDict)->decode(in.bytes.subspan(in.pos));
      in.pos += static_cast<size_t>(d.length);
      s.fontNumber = d.font;
      s.code = d.cid;
      s.viaEncoding = false;
      s.isCid = true;
      return true;
    }
    default: throwError(ErrorCode::invalidfont);
  }
}

// The next glyph of the string from the root composite font `root`; false at the end.
bool decodeGlyph(Interpreter& I, const Object& root, StringDecoder& in, ShownGlyph& glyph) {
  Object font = root;
  Matrix m = fontMatrixOf(I, root);
  size_t start = in.pos;
  for (int depth = 0;; ++depth) {
    if (depth > kMaxCompositeDepth) throwError(ErrorCode::invalidfont);
    Selection s;
    if (!selectDescendant(I, font, in, s)) return false;
    Object child = descendantFont(I, font, s);
    m = concat(fontMatrixOf(I, child), m);
    int64_t type = fontTypeOf(I, child);
    if (type == 0) {
      if (s.isCid) throwError(ErrorCode::invalidfont);
      font = child;
      continue;
    }
    glyph.font = child;
    glyph.matrix = m;
    glyph.code = s.code;
    glyph.isCid = isCidFontType(type);
    glyph.fullCode = 0;
    for (size_t i = start; i < in.pos; ++i) glyph.fullCode = glyph.fullCode << 8 | in.bytes[i];
    return true;
  }
}

// ---- CIDFontType 0 with Type 1 charstrings ----

// Bytes of GlyphData (a string, or an array of strings read as one).
class GlyphData {
 public:
  GlyphData(Interpreter& I, const Object& font) : data_(entry(I, font, "GlyphData")) {}
  bool read(uint64_t offset, uint64_t length, std::vector<uint8_t>& out) const {
    out.clear();
    if (!data_) return false;
    if (data_->type == Type::String) return copyFrom(*data_, offset, length, out) && out.size() == length;
    if (!data_->isArrayLike()) return false;
    for (uint32_t i = 0; i < data_->size && out.size() < length; ++i) {
      const Object& s = arrayData(*data_)[i];
      if (s.type != Type::String) return false;
      if (offset >= s.size) { offset -= s.size; continue; }
      copyFrom(s, offset, length - out.size(), out);
      offset = 0;
    }
    return out.size() == length;
  }
  uint64_t integerAt(uint64_t offset, int64_t width) const {
    std::vector<uint8_t> b;
    if (!read(offset, static_cast<uint64_t>(width), b)) throwError(ErrorCode::invalidfont);
    uint64_t v = 0;
    for (uint8_t x : b) v = v << 8 | x;
    return v;
  }

 private:
  static bool copyFrom(const Object& s, uint64_t offset, uint64_t length, std::vector<uint8_t>& out) {
    if (offset > s.size) return false;
    uint64_t n = std::min<uint64_t>(length, s.size - offset);
    out.insert(out.end(), stringData(s) + offset, stringData(s) + offset + n);
    return true;
  }
  const Object* data_;
};

struct CharstringLocation {
  std::vector<uint8_t> bytes;
  int64_t fd = 0;
};

// The charstring and FDArray index of `cid`, from GlyphDirectory or the CIDMap; empty bytes for
// a CID without a glyph.
CharstringLocation locateCharstring(Interpreter& I, const Object& font, uint32_t cid) {
  CharstringLocation loc;
  int64_t fdBytes = integerEntry(I, font, "FDBytes", 1), gdBytes = integerEntry(I, font, "GDBytes", 2);
  if (const Object* dir = entry(I, font, "GlyphDirectory")) {
    const Object* s = nullptr;
    if (dir->type == Type::Dictionary) s = dictFind(dir->dict, Object::makeInt(cid));
    else if (dir->isArrayLike() && cid < dir->size) s = &arrayData(*dir)[cid];
    if (!s || s->type != Type::String || s->size < fdBytes) return loc;
    for (int64_t i = 0; i < fdBytes; ++i) loc.fd = loc.fd << 8 | stringData(*s)[i];
    loc.bytes.assign(stringData(*s) + fdBytes, stringData(*s) + s->size);
    return loc;
  }
  if (static_cast<int64_t>(cid) >= integerEntry(I, font, "CIDCount", 0)) return loc;
  GlyphData data(I, font);
  uint64_t entryWidth = static_cast<uint64_t>(fdBytes + gdBytes);
  uint64_t at = static_cast<uint64_t>(integerEntry(I, font, "CIDMapOffset", 0)) + cid * entryWidth;
  loc.fd = fdBytes ? static_cast<int64_t>(data.integerAt(at, fdBytes)) : 0;
  uint64_t start = data.integerAt(at + fdBytes, gdBytes), end = data.integerAt(at + entryWidth + fdBytes, gdBytes);
  if (end <= start) return loc;
  if (!data.read(start, end - start, loc.bytes)) throwError(ErrorCode::invalidfont);
  return loc;
}

// Subrs of an FDArray font: its Private /Subrs, or SubrMapOffset/SubrCount/SDBytes in GlyphData.
std::optional<std::vector<uint8_t>> cidSubr(Interpreter& I, const Object& font, const Object* priv, int index) {
  if (!priv || priv->type != Type::Dictionary || index < 0) return std::nullopt;
  if (const Object* subrs = entry(I, *priv, "Subrs")) {
    if (!subrs->isArrayLike() || static_cast<uint32_t>(index) >= subrs->size) return std::nullopt;
    const Object& s = arrayData(*subrs)[index];
    if (s.type != Type::String) return std::nullopt;
    return std::vector<uint8_t>(stringData(s), stringData(s) + s.size);
  }
  int64_t count = integerEntry(I, *priv, "SubrCount", 0), width = integerEntry(I, *priv, "SDBytes", 0);
  if (index >= count || width < 1 || width > 4) return std::nullopt;
  GlyphData data(I, font);
  uint64_t at = static_cast<uint64_t>(integerEntry(I, *priv, "SubrMapOffset", 0)) + static_cast<uint64_t>(index * width);
  uint64_t start = data.integerAt(at, width), end = data.integerAt(at + width, width);
  std::vector<uint8_t> bytes;
  if (end < start || !data.read(start, end - start, bytes)) return std::nullopt;
  return bytes;
}

CidOutline type1CidOutline(Interpreter& I, const Object& font, uint32_t cid) {
  CharstringLocation loc = locateCharstring(I, font, cid);
  if (loc.bytes.empty() && cid != 0) loc = locateCharstring(I, font, 0);
  const Object& fdArray = arrayEntry(I, font, "FDArray");
  if (loc.fd < 0 || loc.fd >= fdArray.size) throwError(ErrorCode::invalidfont);
  const Object& fd = arrayData(fdArray)[loc.fd];
  if (fd.type != Type::Dictionary) throwError(ErrorCode::invalidfont);
  CidOutline out;
  out.fdMatrix = entry(I, fd, "FontMatrix") ? fontMatrixOf(I, fd) : Matrix::scaling(0.001, 0.001);
  if (loc.bytes.empty()) return out;
  // CFF-form CIDFonts carry their program (see cidFontOutline), not FontType 2 FDArray entries.
  if (integerEntry(I, fd, "FontType", 1) != 1) throwError(ErrorCode::invalidfont);
  const Object* priv = entry(I, fd, "Private");
  fonts::CharstringContext ctx;
  if (priv && priv->type == Type::Dictionary) ctx.lenIV = static_cast<int>(integerEntry(I, *priv, "lenIV", fonts::kDefaultLenIV));
  std::vector<std::vector<uint8_t>> subrs;  // kept alive while the program runs
  ctx.subr = [&](int index) -> std::optional<std::span<const uint8_t>> {
    auto s = cidSubr(I, font, priv, index);
    if (!s) return std::nullopt;
    subrs.push_back(std::move(*s));
    return std::span<const uint8_t>(subrs.back());
  };
  ctx.glyphForStandardCode = [](int) -> std::optional<std::span<const uint8_t>> { return std::nullopt; };
  fonts::Type1GlyphResult r = fonts::interpretCharstring(loc.bytes, ctx);
  if (r.status != fonts::Type1Status::Ok) throwError(ErrorCode::invalidfont);
  out.path = std::move(r.path);
  out.advance = r.advance;
  return out;
}

}  // namespace

bool isCidFontType(int64_t fontType) { return fontType >= 9 && fontType <= 11; }

void checkCompositeFont(Interpreter& I, const Object& font, int64_t fontType, FontHandle& handle) {
  if (fontType == 0) {
    checkFontType0(I, font, 0);
    handle.kind = FontKind::Composite;
  } else {
    checkCidFont(I, font, fontType);
    handle.kind = FontKind::CidFont;
    if (fontType == 11) handle.sfnt = openType42Program(I, font);  // CIDFontType 2: TrueType
  }
}

std::vector<ShownGlyph> decodeShownString(Interpreter& I, const Object& font, std::span<const uint8_t> bytes) {
  std::vector<ShownGlyph> glyphs;
  int64_t type = fontTypeOf(I, font);
  if (isCidFontType(type)) throwError(ErrorCode::typecheck);  // as gs: shown only by glyphshow
  if (type != 0) {
    Matrix m = fontMatrixOf(I, font);
    glyphs.reserve(bytes.size());
    for (uint8_t b : bytes) glyphs.push_back({font, m, b, b, false});
    return glyphs;
  }
  StringDecoder in{I, bytes, 0, {}};
  ShownGlyph g;
  while (!in.atEnd() && decodeGlyph(I, font, in, g)) glyphs.push_back(g);
  return glyphs;
}

int64_t cidFontType(Interpreter& I, const Object& cidFont) { return fontTypeOf(I, cidFont) - 9; }

CidOutline cidFontOutline(Interpreter& I, const Object& cidFont, uint32_t cid) {
  switch (cidFontType(I, cidFont)) {
    case 0: {
      if (!entry(I, cidFont, ".CFFProgram")) return type1CidOutline(I, cidFont, cid);
      // A CID-keyed CFF (StartData): its FontMatrix already maps CFF units to glyph space.
      fonts::Glyph glyph = cffProgramOf(I, cidFont)->loadGlyphByCid(cid);
      return {std::move(glyph.outline), {glyph.advanceX, 0}, Matrix()};
    }
    case 2: {
      auto handle = fontHandleOf(I, cidFont);
      if (!handle->sfnt) throwError(ErrorCode::invalidfont);
      unsigned index = cidToGlyphIndex(I, cidFont, cid);
      fonts::Glyph glyph = handle->sfnt->loadGlyph(index);
      return {std::move(glyph.outline), {glyph.advanceX, 0}, Matrix(), handle->sfnt.get(), index};
    }
    default: throwError(ErrorCode::invalidfont);
  }
}

Object glyphDataObject(Interpreter& I, const std::vector<uint8_t>& data) {
  constexpr size_t kChunk = 65535;
  auto chunk = [&](size_t at) {
    size_t n = std::min(kChunk, data.size() - at);
    Object s = I.vm.newString(n);
    std::copy_n(data.begin() + static_cast<std::ptrdiff_t>(at), n, stringData(s));
    return s;
  };
  if (data.size() <= kChunk) return chunk(0);
  Object a = I.vm.newArray((data.size() + kChunk - 1) / kChunk);
  for (size_t i = 0; i < a.size; ++i) arrayData(a)[i] = chunk(i * kChunk);
  return a;
}

Object checkedCidFontResource(Interpreter& I, const Object& instance) {
  if (instance.type != Type::Dictionary) throwError(ErrorCode::typecheck);
  // CIDFont files give CIDFontType only; defineresource adds the FontType (PLRM 5.11.1).
  const Object* cidType = entry(I, instance, "CIDFontType");
  if (!entry(I, instance, "FontType") && cidType && cidType->type == Type::Integer && cidType->integer >= 0 &&
      cidType->integer <= 2) {
    checkWritable(instance);
    dictPut(I.vm, instance.dict, I.vm.name("FontType"), Object::makeInt(9 + cidType->integer));
  }
  int64_t type = fontTypeOf(I, instance);
  if (!isCidFontType(type)) throwError(ErrorCode::invalidfont);
  if (!entry(I, instance, "FID")) {
    fontMatrixOf(I, instance);
    auto handle = std::make_shared<FontHandle>();
    checkCompositeFont(I, instance, type, *handle);
    checkWritable(instance);
    dictPut(I.vm, instance.dict, I.vm.name("FID"), fontIdObject(I, std::move(handle)));
  }
  instance.dict->access = Access::ReadOnly;
  return instance;
}

void defineCidFontResource(Interpreter& I, const Object& name, const Object& font) {
  defineResourceInstance(I, "CIDFont", name, checkedCidFontResource(I, font));
}

namespace {

// key findencoding array
void opFindencoding(Interpreter& I) {
  Object e = findResourceInstance(I, I.operand(0), "Encoding");
  I.operand(0) = e;
}

// A descendant of composefont: a CIDFont or a font, by name or dictionary.
Object composedDescendant(Interpreter& I, const Object& o) {
  if (o.type == Type::Dictionary) return o;
  if (o.type != Type::Name && o.type != Type::String) throwError(ErrorCode::typecheck);
  Object key = normalizeKey(I.vm, o);
  if (const Object* cidFont = resourceInstance(I, key, "CIDFont")) return *cidFont;
  return findFont(I, key);
}

// key cmap array composefont font
// A FontType 0 font of FMapType 9 over the CMap (a name or a CMap dictionary) and the array's
// descendants, defined as a font under `key` (what definefont leaves on the stack).
void opComposefont(Interpreter& I) {
  Object descendants = I.arrayOperand(0);
  Object cmap = I.operand(1);
  if (cmap.type != Type::Dictionary) cmap = findResourceInstance(I, cmap, "CMap");
  Object fdep = I.vm.newArray(descendants.size);
  for (uint32_t i = 0; i < descendants.size; ++i) arrayData(fdep)[i] = composedDescendant(I, arrayData(descendants)[i]);
  Object font = I.vm.newDict(10);
  auto put = [&](const char* k, const Object& v) { dictPut(I.vm, font.dict, I.vm.name(k), v); };
  put("FontType", Object::makeInt(0));
  put("FMapType", Object::makeInt(9));
  Object matrix = I.vm.newArray(6);
  storeMatrix(I, matrix, Matrix());
  put("FontMatrix", matrix);
  put("CMap", cmap);
  if (const Object* name = entry(I, cmap, "CMapName")) put("CMapName", *name);
  put("WMode", Object::makeInt(integerEntry(I, cmap, "WMode", 0)));
  put("FDepVector", fdep);
  Object encoding = I.vm.newArray(descendants.size);
  for (uint32_t i = 0; i < descendants.size; ++i) arrayData(encoding)[i] = Object::makeInt(i);
  put("Encoding", encoding);
  I.pop(2);
  I.push(font);
  I.pushExec(I.operatorObject("definefont"));  // key font definefont font
}

const OperatorDef kCompositeFontOperators[] = {
    {"findencoding", opFindencoding, 1},
    {"composefont", opComposefont, 3},
};

}  // namespace

void registerCompositeFontOperators(Interpreter& I) {
  I.registerOperators(kCompositeFontOperators);
  setResourceCheck(I, "CIDFont", checkedCidFontResource);
  registerCMapOperators(I);
}

}  // namespace sinew::operators
