// The CIDInit procedure set (Adobe Technical Notes 5014 and 5099): the operators a CMap or
// CIDFont resource file runs inside `/CIDInit /ProcSet findresource begin`, over the parsed CMap
// of fonts/cmap.h. A CMap dictionary holds its parsed form under /CodeMap (as Ghostscript's
// does), made by `begincmap` and sealed by `endcmap`; the range operators add to the CodeMap of
// the current dictionary. bfchar and bfrange mappings to codes are kept as mappings (for a
// CIDFont the code is the CID, as in gs); to glyph names they are accepted and not kept. `StartData` reads a CIDFont's binary GlyphData from the current file.
// The predefined CMaps Identity-H and Identity-V, and the Encoding resources, are made here.
#include "operators/cmap.h"

#include "fonts/encodings.h"
#include "interp/dict.h"
#include "interp/stream.h"
#include "operators/composite_font.h"
#include "operators/font_internal.h"
#include "operators/internal.h"
#include "operators/resource.h"

namespace sinew::operators {

using namespace interp;

namespace {

// The store behind a CMap's /CodeMap.
struct CMapStore final : ExternalStore {
  explicit CMapStore(std::shared_ptr<fonts::CMap> m) : cmap(std::move(m)) {}
  std::shared_ptr<fonts::CMap> cmap;
  size_t byteSize() const override { return sizeof(*this) + cmap->rangeCount() * 16; }
};

Object codeMapObject(Interpreter& I, std::shared_ptr<fonts::CMap> cmap) {
  auto* store = I.vm.newExternal<CMapStore>(std::move(cmap));
  Object o;
  o.type = Type::FontID;
  o.external = store;
  return o;
}

CMapStore* codeMapStore(Interpreter& I, const Object& dict) {
  if (dict.type != Type::Dictionary) return nullptr;
  const Object* m = dictFindName(dict.dict, I.vm.names.intern("CodeMap"));
  if (!m || m->type != Type::FontID) return nullptr;
  return dynamic_cast<CMapStore*>(m->external);
}

// Malformed entries (ends of different lengths, a low end above its high end) are dropped
// without an error, as Ghostscript accepts them; running out of room is limitcheck.
void raiseFor(fonts::CMapStatus status) {
  switch (status) {
    case fonts::CMapStatus::Ok: return;
    case fonts::CMapStatus::RangeCheck: return;
    case fonts::CMapStatus::LimitCheck: throwError(ErrorCode::limitcheck);
    case fonts::CMapStatus::Sealed: throwError(ErrorCode::undefined);  // as gs, whose CMap has no builder then
  }
}

// The CMap being built: the CodeMap of the current dictionary.
fonts::CMap& cmapBeingBuilt(Interpreter& I) {
  CMapStore* store = codeMapStore(I, I.dictStack().back());
  if (!store) throwError(ErrorCode::undefined);
  return *store->cmap;
}

std::span<const uint8_t> codeOperand(const Object& o) {
  if (o.type != Type::String) throwError(ErrorCode::typecheck);
  checkReadable(o);
  return {stringData(o), o.size};
}

int64_t cidOperand(const Object& o) {
  if (o.type != Type::Integer) throwError(ErrorCode::typecheck);
  return o.integer;
}

// The operands above the mark, in whole groups of `width` (a last incomplete group is dropped,
// as gs drops it).
std::span<Object> groupsToMark(Interpreter& I, size_t width) {
  size_t n = countToMark(I);
  if (n < width) return {};
  return {&I.operand(n - 1), n - n % width};
}

// n begin...range mark   (every begin... operator of the procedure set)
void opBeginGroup(Interpreter& I) {
  I.integerOperand(0);
  I.pop();
  I.push(Object::makeMark());
}

void popToMark(Interpreter& I) { I.pop(countToMark(I) + 1); }

// mark <low> <high> ... endcodespacerange -
void opEndcodespacerange(Interpreter& I) {
  fonts::CMap& m = cmapBeingBuilt(I);
  auto items = groupsToMark(I, 2);
  for (size_t i = 0; i < items.size(); i += 2)
    raiseFor(m.addCodespaceRange(codeOperand(items[i]), codeOperand(items[i + 1])));
  popToMark(I);
}

// The code a bfchar or bfrange destination string names, shown as a CID by a CIDFont (as gs
// does); false for a destination that is not a code of 1-4 bytes (a glyph name, a ligature's
// Unicode text), which is accepted and not kept.
bool destinationCode(const Object& o, int64_t& code) {
  if (o.type != Type::String || o.size < 1 || o.size > fonts::kMaxCodeLength) return false;
  checkReadable(o);
  code = 0;
  for (uint32_t i = 0; i < o.size; ++i) code = code << 8 | stringData(o)[i];
  return true;
}

enum class Mapping { Cid, Notdef, Code };

// mark <low> <high> cid ... endcidrange -     (endnotdefrange likewise)
// mark <code> cid ... endcidchar -             (endnotdefchar likewise: a range of one code)
// mark <low> <high> dst ... endbfrange -       (endbfchar likewise; dst a code, or not kept)
template <Mapping Kind, bool OneCode>
void opEndMappings(Interpreter& I) {
  fonts::CMap& m = cmapBeingBuilt(I);
  constexpr size_t width = OneCode ? 2 : 3;
  auto items = groupsToMark(I, width);
  for (size_t i = 0; i < items.size(); i += width) {
    auto low = codeOperand(items[i]), high = codeOperand(items[i + width - 2]);
    const Object& destination = items[i + width - 1];
    int64_t cid;
    if (Kind != Mapping::Code) cid = cidOperand(destination);
    else if (!destinationCode(destination, cid)) continue;
    raiseFor(Kind == Mapping::Notdef ? m.addNotdefRange(low, high, cid) : m.addCidRange(low, high, cid));
  }
  popToMark(I);
}

// mark ... endusematrix -
void opEndIgnored(Interpreter& I) { popToMark(I); }

// - begincmap -
void opBegincmap(Interpreter& I) {
  const Object& d = I.dictStack().back();
  checkWritable(d);
  dictPut(I.vm, d.dict, I.vm.name("CodeMap"), codeMapObject(I, std::make_shared<fonts::CMap>()));
}

// - endcmap -
void opEndcmap(Interpreter& I) { cmapBeingBuilt(I).seal(); }

// name usecmap -
void opUsecmap(Interpreter& I) {
  fonts::CMap& m = cmapBeingBuilt(I);
  Object parent = findResourceInstance(I, I.operand(0), "CMap");
  raiseFor(m.setParent(cmapOf(I, parent)));
  I.pop();
}

// n usefont -
void opUsefont(Interpreter& I) {
  raiseFor(cmapBeingBuilt(I).setCurrentFont(I.integerOperand(0)));
  I.pop();
}

// Reads `length` bytes of binary data, or hex digits for `length` bytes, from `in`.
std::vector<uint8_t> readStartData(Stream& in, bool hex, int64_t length) {
  std::vector<uint8_t> data;
  int high = -1;
  while (static_cast<int64_t>(data.size()) < length) {
    int c = in.read();
    if (c < 0) throwError(ErrorCode::invalidfont);
    if (!hex) { data.push_back(static_cast<uint8_t>(c)); continue; }
    int v = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
    if (c == '>') break;
    if (v < 0) continue;
    if (high < 0) { high = v; continue; }
    data.push_back(static_cast<uint8_t>(high << 4 | v));
    high = -1;
  }
  // Hex data ends with the '>' of its ASCIIHexDecode form (as pdftops writes it).
  for (int c; hex && static_cast<int64_t>(data.size()) == length && (c = in.read()) >= 0;) {
    if (c == '>') break;
    if (c != ' ' && c != '\n' && c != '\r' && c != '\t') {
      in.unread(c);
      break;
    }
  }
  return data;
}

// (Binary)|(Hex) length StartData -
// Reads the CIDFont's GlyphData from the current file, defines the current dictionary as the
// CIDFont resource named by its CIDFontName, and ends it (and the procedure set, as in gs).
void opStartData(Interpreter& I) {
  int64_t length = I.integerOperand(0);
  Object form = I.stringOperand(1);
  if (length < 0 || length > int64_t{1} << 30) throwError(ErrorCode::rangecheck);
  Object file = I.currentFile();
  if (file.type != Type::File) throwError(ErrorCode::invalidfont);
  Object fontDict = I.dictStack().back();
  const Object* name = dictFindName(fontDict.dict, I.vm.names.intern("CIDFontName"));
  if (!name) throwError(ErrorCode::invalidfont);
  Object fontName = *name;
  auto data = readStartData(*file.file->stream, stringView(form) == "Hex", length);
  I.pop(2);
  dictPut(I.vm, fontDict.dict, I.vm.name("GlyphData"), glyphDataObject(I, data));
  defineCidFontResource(I, fontName, fontDict);
  I.endDict();
  if (I.dictStack().back().type == Type::Dictionary &&
      dictFindName(I.dictStack().back().dict, I.vm.names.intern("StartData")))
    I.endDict();
}

using namespace operand;
const OperatorDef kCIDInitOperators[] = {
    {"begincmap", opBegincmap},
    {"endcmap", opEndcmap},
    {"usecmap", opUsecmap, 1},
    {"usefont", opUsefont, 1, {Integer}},
    {"begincodespacerange", opBeginGroup, 1, {Integer}},
    {"endcodespacerange", opEndcodespacerange},
    {"begincidrange", opBeginGroup, 1, {Integer}},
    {"endcidrange", opEndMappings<Mapping::Cid, false>},
    {"begincidchar", opBeginGroup, 1, {Integer}},
    {"endcidchar", opEndMappings<Mapping::Cid, true>},
    {"beginnotdefrange", opBeginGroup, 1, {Integer}},
    {"endnotdefrange", opEndMappings<Mapping::Notdef, false>},
    {"beginnotdefchar", opBeginGroup, 1, {Integer}},
    {"endnotdefchar", opEndMappings<Mapping::Notdef, true>},
    {"beginbfchar", opBeginGroup, 1, {Integer}},
    {"endbfchar", opEndMappings<Mapping::Code, true>},
    {"beginbfrange", opBeginGroup, 1, {Integer}},
    {"endbfrange", opEndMappings<Mapping::Code, false>},
    {"beginusematrix", opBeginGroup, 1, {Integer}},
    {"endusematrix", opEndIgnored},
    {"StartData", opStartData, 2, {String, Integer}},
};

// The dictionary of a predefined identity CMap.
Object identityCMapDict(Interpreter& I, const char* name, int wmode) {
  Object d = I.vm.newDict(8);
  auto put = [&](const char* key, const Object& v) { dictPut(I.vm, d.dict, I.vm.name(key), v); };
  Object info = I.vm.newDict(3);
  dictPut(I.vm, info.dict, I.vm.name("Registry"), I.vm.newString("Adobe"));
  dictPut(I.vm, info.dict, I.vm.name("Ordering"), I.vm.newString("Identity"));
  dictPut(I.vm, info.dict, I.vm.name("Supplement"), Object::makeInt(0));
  put("CIDSystemInfo", info);
  put("CMapName", I.vm.name(name));
  put("CMapType", Object::makeInt(1));
  put("WMode", Object::makeInt(wmode));
  auto identity = std::const_pointer_cast<fonts::CMap>(fonts::identityCMap());
  put("CodeMap", codeMapObject(I, identity));
  d.dict->access = Access::ReadOnly;
  return d;
}

}  // namespace

std::shared_ptr<const fonts::CMap> cmapOf(Interpreter& I, const Object& cmapDict) {
  CMapStore* store = codeMapStore(I, cmapDict);
  if (!store) throwError(ErrorCode::invalidfont);
  return store->cmap;
}

Object checkedCMapResource(Interpreter& I, const Object& instance) {
  if (instance.type != Type::Dictionary) throwError(ErrorCode::typecheck);
  // As gs, a dictionary without a CodeMap is accepted here; a font that uses it is not.
  if (CMapStore* store = codeMapStore(I, instance)) store->cmap->seal();
  return instance;
}

void registerCMapOperators(Interpreter& I) {
  Vm::GlobalScope global(I.vm, true);
  Object procSet = I.vm.newDict(32);
  for (const OperatorDef& def : kCIDInitOperators) {
    // Registered as every operator is, then moved from systemdict into the procedure set.
    I.registerOperator(def);
    Object key = I.vm.name(def.name);
    dictPut(I.vm, procSet.dict, key, *dictFind(I.systemdict.dict, key));
    dictRemove(I.vm, I.systemdict.dict, key);
  }
  procSet.dict->access = Access::ReadOnly;
  setResourceCheck(I, "CMap", checkedCMapResource);
  defineResourceInstance(I, "ProcSet", I.vm.name("CIDInit"), procSet);
  defineResourceInstance(I, "CMap", I.vm.name("Identity-H"), identityCMapDict(I, "Identity-H", 0));
  defineResourceInstance(I, "CMap", I.vm.name("Identity-V"), identityCMapDict(I, "Identity-V", 1));
}

}  // namespace sinew::operators
