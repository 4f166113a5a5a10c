// Font operators (PLRM 8.1 "Font and Character Operators"): findfont through the font map of the
// standard 35 fonts, definefont for fonts that programs build (Type 1 with eexec-encrypted
// CharStrings, Type 3 with BuildGlyph/BuildChar), scalefont/makefont/setfont, and the
// resource operators. The show family is in show.cpp.
#include "operators/font.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "fonts/encodings.h"
#include "fonts/font_file.h"
#include "fonts/font_map.h"
#include "fonts/truetype_file.h"
#include "interp/dict.h"
#include "operators/cmap.h"
#include "operators/composite_font.h"
#include "operators/font_internal.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/resource.h"

namespace sinew::operators {

using namespace interp;

FontContext& fontsOf(Interpreter& I) { return I.extension<FontContext>(); }

namespace {

Object nameObject(Interpreter& I, std::string_view s) { return I.vm.name(s); }

Object encodingArray(Interpreter& I, const fonts::Encoding& e) {
  Object a = I.vm.newArray(256);
  for (int i = 0; i < 256; ++i) a.array->elements[i] = nameObject(I, e[i]);
  return a;
}

Object numberArray(Interpreter& I, std::initializer_list<double> values, bool executable, bool integers) {
  Object a = I.vm.newArray(values.size());
  size_t i = 0;
  for (double v : values)
    a.array->elements[i++] = integers ? Object::makeInt(static_cast<int64_t>(std::lround(v)))
                                      : Object::makeReal(static_cast<float>(v));
  a.setExecutable(executable);
  return a;
}

void put(Interpreter& I, const Object& d, std::string_view key, const Object& value) {
  dictPut(I.vm, d.dict, nameObject(I, key), value);
}

// The font dictionary of a font file, as Ghostscript's findfont builds it.
Object dictionaryForFile(Interpreter& I, const std::string& fontName,
                         const std::shared_ptr<const fonts::FontFile>& file) {
  auto& fc = fontsOf(I);
  const fonts::FontInfo& info = file->info();
  Vm::GlobalScope global(I.vm, true);
  Object d = I.vm.newDict(20);
  put(I, d, "FontName", nameObject(I, fontName));
  put(I, d, "FontType", Object::makeInt(1));
  put(I, d, "PaintType", Object::makeInt(0));
  const Matrix& m = info.fontMatrix;
  put(I, d, "FontMatrix", numberArray(I, {m.a, m.b, m.c, m.d, m.tx, m.ty}, false, false));
  put(I, d, "FontBBox", numberArray(I, {info.bboxLeft, info.bboxBottom, info.bboxRight, info.bboxTop}, true, true));
  bool standard = true;
  const auto& builtin = file->builtinEncoding();
  const fonts::Encoding& se = fonts::standardEncoding();
  for (int i = 0; i < 256 && standard; ++i) standard = builtin[i] == se[i];
  if (standard) {
    put(I, d, "Encoding", fc.standardEncoding);
  } else {
    Object e = I.vm.newArray(256);
    for (int i = 0; i < 256; ++i) e.array->elements[i] = nameObject(I, builtin[i]);
    put(I, d, "Encoding", e);
  }
  Object fi = I.vm.newDict(10);
  put(I, fi, "FamilyName", I.vm.newString(info.familyName));
  put(I, fi, "FullName", I.vm.newString(info.fullName));
  put(I, fi, "Weight", I.vm.newString(info.weight));
  put(I, fi, "ItalicAngle", Object::makeReal(static_cast<float>(info.italicAngle)));
  put(I, fi, "isFixedPitch", Object::makeBool(info.isFixedPitch));
  put(I, fi, "UnderlinePosition", Object::makeInt(static_cast<int64_t>(std::lround(info.underlinePosition))));
  put(I, fi, "UnderlineThickness", Object::makeInt(static_cast<int64_t>(std::lround(info.underlineThickness))));
  put(I, d, "FontInfo", fi);
  Object cs = I.vm.newDict(file->glyphNames().size());
  int64_t index = 0;
  for (const auto& g : file->glyphNames()) dictPut(I.vm, cs.dict, nameObject(I, g), Object::makeInt(index++));
  put(I, d, "CharStrings", cs);
  Object priv = I.vm.newDict(4);
  put(I, d, "Private", priv);
  fc.fileFontParts[cs.dict] = {cs, file};
  fc.fileFontParts[priv.dict] = {priv, file};
  auto handle = std::make_shared<FontHandle>();
  handle->kind = FontKind::File;
  handle->file = file;
  handle->loadedByFindfont = true;
  put(I, d, "FID", fontIdObject(I, handle));
  d.dict->access = Access::ReadOnly;
  return d;
}

std::shared_ptr<const fonts::FontFile> loadFontFile(Interpreter& I, const std::string& path) {
  auto& fc = fontsOf(I);
  auto it = fc.filesByPath.find(path);
  if (it != fc.filesByPath.end()) return it->second;
  fonts::FontLoadResult r = fonts::FontFile::open(path);
  if (!r.font) return nullptr;
  fc.filesByPath[path] = r.font;
  return r.font;
}

std::string keyText(Interpreter& I, const Object& key) {
  if (key.type == Type::Name) return std::string(I.vm.names.text(key.name));
  if (key.type == Type::String) return std::string(stringView(key));
  throwError(ErrorCode::typecheck);
}

// A defined font by (normalized) key: FontDirectory, which a restore takes back to what it held
// at the save, then GlobalFontDirectory, which no restore touches.
const Object* definedFont(FontContext& fc, const Object& key) {
  if (const Object* f = dictFind(fc.fontDirectory.dict, key)) return f;
  return dictFind(fc.globalFontDirectory.dict, key);
}


}  // namespace

// Enters a font under a (normalized) key, as Ghostscript's definefont: in FontDirectory, and in
// GlobalFontDirectory too when the font is in global VM.
void enterFont(Interpreter& I, const Object& key, const Object& font) {
  auto& fc = fontsOf(I);
  dictPut(I.vm, fc.fontDirectory.dict, key, font);
  if (font.dict->global) dictPut(I.vm, fc.globalFontDirectory.dict, key, font);
}

Object fontIdObject(Interpreter& I, std::shared_ptr<FontHandle> handle) {
  auto* store = I.vm.newExternal<FontIdStore>();
  store->handle = std::move(handle);
  // A TrueType or CFF program counts against the memory budget with its FID (byteSize).
  I.vm.account(store->handle->programBytes());
  Object o;
  o.type = Type::FontID;
  o.external = store;
  return o;
}

Object findFont(Interpreter& I, const Object& key) {
  auto& fc = fontsOf(I);
  Object k = normalizeKey(I.vm, key);
  if (const Object* f = definedFont(fc, k)) return *f;
  std::string name = keyText(I, key);
  auto path = fc.fontMap.findFontFile(name);
  std::string loadedName = name;
  if (!path) {
    std::string substitute = fonts::substituteFontName(name);
    if (!fc.quiet) I.writeNote(fonts::substitutionMessage(name, substitute));
    loadedName = substitute;
    path = fc.fontMap.findFontFile(substitute);
    if (!path) throwError(ErrorCode::invalidfont);
    Object known = Object::makeName(I.vm.names.intern(substitute), false);
    if (const Object* f = definedFont(fc, known)) {
      Object font = *f;
      enterFont(I, k, font);
      return font;
    }
  }
  Object d;
  if (fonts::looksLikeTrueTypeFile(*path)) {
    d = trueTypeFileFont(I, *path);
  } else {
    auto file = loadFontFile(I, *path);
    if (!file) throwError(ErrorCode::invalidfont);
    d = dictionaryForFile(I, loadedName, file);
  }
  enterFont(I, Object::makeName(I.vm.names.intern(loadedName), false), d);
  enterFont(I, k, d);
  return d;
}

const Object* fontEntry(Interpreter& I, const Object& font, const char* key) {
  return dictFindName(font.dict, I.vm.names.intern(key));
}

Matrix fontMatrixOf(Interpreter& I, const Object& font) {
  const Object* m = fontEntry(I, font, "FontMatrix");
  if (!m) throwError(ErrorCode::invalidfont);
  return matrixFromArray(*m);
}

std::shared_ptr<FontHandle> fontHandleOf(Interpreter& I, const Object& font) {
  const Object* fid = fontEntry(I, font, "FID");
  auto* store = fid && fid->type == Type::FontID ? dynamic_cast<FontIdStore*>(fid->external) : nullptr;
  if (!store) throwError(ErrorCode::invalidfont);
  return store->handle;
}

namespace {

// key findfont font
void opFindfont(Interpreter& I) {
  Object key = I.operand(0);
  I.operand(0) = findFont(I, key);
}

// The file of the font a Type 1 dictionary was copied from, when it shares that font's
// CharStrings or Private dictionary; null for a font of the program's own.
std::shared_ptr<const fonts::FontFile> fileOfCopiedFont(Interpreter& I, const Object& charStrings,
                                                        const Object* priv) {
  const auto& parts = fontsOf(I).fileFontParts;
  for (const Object* d : {&charStrings, priv}) {
    if (!d || d->type != Type::Dictionary) continue;
    auto it = parts.find(d->dict);
    if (it != parts.end()) return it->second.file;
  }
  return nullptr;
}

// key font definefont font
void opDefinefont(Interpreter& I) {
  Object font = I.dictOperand(0);
  Object key = I.operand(1);
  checkReadable(font);
  const Object* type = fontEntry(I, font, "FontType");
  if (!type || type->type != Type::Integer) throwError(ErrorCode::invalidfont);
  if (!fontEntry(I, font, "FontMatrix")) throwError(ErrorCode::invalidfont);
  fontMatrixOf(I, font);
  bool composite = type->integer == 0 || isCidFontType(type->integer);
  const Object* encoding = fontEntry(I, font, "Encoding");
  if (!composite && (!encoding || !encoding->isArrayLike())) throwError(ErrorCode::invalidfont);
  const Object* fid = fontEntry(I, font, "FID");
  if (!fid) {
    auto handle = std::make_shared<FontHandle>();
    if (type->integer == 3) {
      if (!fontEntry(I, font, "BuildChar") && !fontEntry(I, font, "BuildGlyph")) throwError(ErrorCode::invalidfont);
      handle->kind = FontKind::Type3;
    } else if (type->integer == 1) {
      const Object* cs = fontEntry(I, font, "CharStrings");
      if (!cs || cs->type != Type::Dictionary) throwError(ErrorCode::invalidfont);
      if (auto file = fileOfCopiedFont(I, *cs, fontEntry(I, font, "Private"))) {
        handle->kind = FontKind::File;
        handle->file = std::move(file);
      } else {
        handle->kind = FontKind::EmbeddedType1;
      }
    } else if (type->integer == 42) {
      handle->kind = FontKind::Type42;
      handle->sfnt = openType42Program(I, font);
    } else if (type->integer == 2) {
      handle->kind = FontKind::Cff;
      handle->cff = cffProgramOf(I, font);
    } else if (composite) {
      checkCompositeFont(I, font, type->integer, *handle);
    } else {
      throwError(ErrorCode::invalidfont);
    }
    checkWritable(font);
    dictPut(I.vm, font.dict, nameObject(I, "FID"), fontIdObject(I, handle));
  }
  enterFont(I, normalizeKey(I.vm, key), font);
  font.dict->access = Access::ReadOnly;
  I.pop(2);
  I.push(font);
}

// key undefinefont -
void opUndefinefont(Interpreter& I) {
  Object key = I.operand(0);
  auto& fc = fontsOf(I);
  Object k = normalizeKey(I.vm, key);
  dictRemove(I.vm, fc.fontDirectory.dict, k);
  dictRemove(I.vm, fc.globalFontDirectory.dict, k);
  I.pop();
}

Object transformedFont(Interpreter& I, const Object& font, const Matrix& m) {
  checkReadable(font);
  Matrix fm = concat(fontMatrixOf(I, font), m);
  Object copy = I.vm.newDict(font.dict->count + 2);
  for (const auto& e : font.dict->entries)
    if (e.live) dictPut(I.vm, copy.dict, e.key, e.value);
  Object fmArray = I.vm.newArray(6);
  storeMatrix(I, fmArray, fm);
  put(I, copy, "FontMatrix", fmArray);
  copy.dict->access = Access::ReadOnly;
  return copy;
}

// font scale scalefont font'
void opScalefont(Interpreter& I) {
  double s = I.numberOperand(0);
  Object font = I.dictOperand(1);
  Object r = transformedFont(I, font, Matrix::scaling(s, s));
  I.pop(2);
  I.push(r);
}

// font matrix makefont font'
void opMakefont(Interpreter& I) {
  Matrix m = matrixFromArray(I.operand(0));
  Object font = I.dictOperand(1);
  Object r = transformedFont(I, font, m);
  I.pop(2);
  I.push(r);
}

// font setfont -
void opSetfont(Interpreter& I) {
  Object font = I.dictOperand(0);
  fontHandleOf(I, font);
  graphicsOf(I).gs.font = font;
  I.pop();
}

// key scale|matrix selectfont -
void opSelectfont(Interpreter& I) {
  Object scale = I.operand(0);
  Object font = findFont(I, I.operand(1));
  Matrix m = scale.isNumber() ? Matrix::scaling(scale.number(), scale.number()) : matrixFromArray(scale);
  graphicsOf(I).gs.font = transformedFont(I, font, m);
  I.pop(2);
}

// - currentfont font
void opCurrentfont(Interpreter& I) {
  Object f = graphicsOf(I).gs.font;
  if (f.type == Type::Null) f = findFont(I, I.vm.name("Courier"));
  I.push(f);
}

// ---- the Font resource category (PLRM 3.9): FontDirectory and the font map ----

// key FindResource font  (the Font category's procedures, run with it as current dictionary)
void opFontFind(Interpreter& I) { opFindfont(I); }

// key ResourceStatus status size true | false
// A font defined by definefont has status 0, one findfont loaded from a file 1, one the font
// map knows of but nobody has loaded 2 (as gs); nobody measures their size (-1).
void opFontStatus(Interpreter& I) {
  auto& fc = fontsOf(I);
  Object key = I.operand(0);
  int64_t status = -1;
  if (const Object* font = definedFont(fc, normalizeKey(I.vm, key))) {
    const Object* fid = fontEntry(I, *font, "FID");
    auto* store = fid && fid->type == Type::FontID ? dynamic_cast<FontIdStore*>(fid->external) : nullptr;
    status = store && store->handle->loadedByFindfont ? 1 : 0;
  } else if (key.type == Type::Name && fc.fontMap.findFontFile(I.vm.names.text(key.name))) {
    status = 2;
  }
  I.pop();
  if (status >= 0) {
    I.push(Object::makeInt(status));
    I.push(Object::makeInt(-1));
  }
  I.push(Object::makeBool(status >= 0));
}

// template proc scratch ResourceForAll -
void opFontForall(Interpreter& I) {
  auto& fc = fontsOf(I);
  std::vector<Object> keys;
  for (const auto& e : fc.fontDirectory.dict->entries)
    if (e.live) keys.push_back(e.key);
  for (const auto& e : fc.globalFontDirectory.dict->entries)
    if (e.live && !dictFind(fc.fontDirectory.dict, e.key)) keys.push_back(e.key);
  forallMatchingKeys(I, keys);
}

using namespace operand;
// makefont looks at its matrix (a rangecheck for a wrong size) before it counts.
const OperatorDef kFontOperators[] = {
    {"findfont", opFindfont, 1},      {"definefont", opDefinefont, 2},
    {"undefinefont", opUndefinefont, 1}, {"scalefont", opScalefont, 2, {Dict, Number}},
    {"makefont", opMakefont, 1}, {"setfont", opSetfont, 1, {Dict}},
    {"selectfont", opSelectfont, 2},  {"currentfont", opCurrentfont},
};

}  // namespace

void FontContext::markRoots(const std::function<void(const Object&)>& mark) {
  mark(fontDirectory);
  mark(globalFontDirectory);
  mark(standardEncoding);
  for (const auto& [store, part] : fileFontParts) mark(part.dict);
}

// A restore has taken FontDirectory back to the save; the fonts in global VM defined since are
// still defined, and FontDirectory lists them again (as Ghostscript's: a page that finds a
// standard font inside its save leaves it in FontDirectory).
void FontContext::onRestore(SaveStore*) {
  for (const auto& e : globalFontDirectory.dict->entries)
    if (e.live && !dictFind(fontDirectory.dict, e.key)) dictPut(*vm, fontDirectory.dict, e.key, e.value);
}

void setFontMessagesQuiet(Interpreter& I, bool quiet) { fontsOf(I).quiet = quiet; }

void setFontSearchPath(Interpreter& I, std::vector<std::string> directories) {
  fontsOf(I).fontMap.setSearchDirectories(std::move(directories));
}

void registerFontOperators(Interpreter& I) {
  auto context = std::make_unique<FontContext>();
  context->vm = &I.vm;
  {
    Vm::GlobalScope global(I.vm, true);
    context->globalFontDirectory = I.vm.newDict(64);
    {
      Vm::GlobalScope local(I.vm, false);
      context->fontDirectory = I.vm.newDict(64);
    }
    context->standardEncoding = encodingArray(I, fonts::standardEncoding());
    Object isoLatin1 = encodingArray(I, fonts::isoLatin1Encoding());
    dictPut(I.vm, I.systemdict.dict, I.vm.name("StandardEncoding"), context->standardEncoding);
    dictPut(I.vm, I.systemdict.dict, I.vm.name("ISOLatin1Encoding"), isoLatin1);
    // The Encoding resource category holds the two (PLRM 3.9.2): /ISOLatin1Encoding /Encoding
    // findresource, as ps2write's prologue asks.
    defineResourceInstance(I, "Encoding", I.vm.name("StandardEncoding"), context->standardEncoding);
    defineResourceInstance(I, "Encoding", I.vm.name("ISOLatin1Encoding"), isoLatin1);
    dictPut(I.vm, I.systemdict.dict, I.vm.name("FontDirectory"), context->fontDirectory);
    dictPut(I.vm, I.systemdict.dict, I.vm.name("GlobalFontDirectory"), context->globalFontDirectory);
  }
  I.addExtension(typeid(FontContext), std::move(context));
  I.registerOperators(kFontOperators);
  defineSpecialCategory(I, "Font", {opDefinefont, opFontFind, opUndefinefont, opFontStatus, opFontForall});
  registerShowOperators(I);
  registerFontProgramOperators(I);
  registerCompositeFontOperators(I);
}

}  // namespace sinew::operators
