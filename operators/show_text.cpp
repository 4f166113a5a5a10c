#include "operators/show_text.h"

#include "fonts/glyph_list.h"
#include "fonts/type1_pieces.h"
#include "interp/dict.h"
#include "operators/font_internal.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"

namespace sinew::operators {

using namespace interp;
using graphics::FontProgram;

namespace {

std::string fontNameOf(Interpreter& I, const Object& font) {
  const Object* name = fontEntry(I, font, "FontName");
  if (name && name->type == Type::Name) return std::string(I.vm.names.text(name->name));
  if (name && name->type == Type::String) return std::string(stringView(*name));
  return "Unnamed";
}

std::vector<uint8_t> stringCopy(const Object& s) { return {stringData(s), stringData(s) + s.size}; }

std::vector<double> numbersOf(const Object* array) {
  std::vector<double> numbers;
  if (!array || !array->isArrayLike()) return numbers;
  for (uint32_t i = 0; i < array->size; ++i)
    if (arrayData(*array)[i].isNumber()) numbers.push_back(arrayData(*array)[i].number());
  return numbers;
}

void readFontBBox(Interpreter& I, const Object& font, FontProgram& program) {
  std::vector<double> box = numbersOf(fontEntry(I, font, "FontBBox"));
  if (box.size() == 4) std::copy(box.begin(), box.end(), program.bbox);
}

// A Type 1 font the program defined: its charstrings and Subrs as they are in the dictionaries.
FontProgram embeddedType1Program(Interpreter& I, const Object& font) {
  FontProgram program;
  program.format = FontProgram::Format::Type1;
  const Object* cs = fontEntry(I, font, "CharStrings");
  const Object* priv = fontEntry(I, font, "Private");
  if (!cs || cs->type != Type::Dictionary || !priv || priv->type != Type::Dictionary) {
    program.format = FontProgram::Format::None;
    program.whyNotEmbeddable = "no CharStrings or Private";
    return program;
  }
  for (int64_t pos = dictNextLive(cs->dict, 0); pos >= 0; pos = dictNextLive(cs->dict, pos + 1)) {
    const auto& entry = cs->dict->entries[size_t(pos)];
    if (entry.key.type == Type::Name && entry.value.type == Type::String)
      program.type1.charStrings.emplace(I.vm.names.text(entry.key.name), stringCopy(entry.value));
  }
  auto privateEntry = [&](const char* key) { return dictFindName(priv->dict, I.vm.names.intern(key)); };
  if (const Object* subrs = privateEntry("Subrs"); subrs && subrs->isArrayLike()) {
    for (uint32_t i = 0; i < subrs->size; ++i) {
      const Object& subr = arrayData(*subrs)[i];
      program.type1.subrs.push_back(subr.type == Type::String ? stringCopy(subr) : std::vector<uint8_t>());
    }
  }
  if (const Object* lenIV = privateEntry("lenIV"); lenIV && lenIV->type == Type::Integer)
    program.type1.lenIV = static_cast<int>(lenIV->integer);
  program.type1.blueValues = numbersOf(privateEntry("BlueValues"));
  program.type1.otherBlues = numbersOf(privateEntry("OtherBlues"));
  readFontBBox(I, font, program);
  return program;
}

FontProgram sfntProgram(std::vector<uint8_t> bytes, double unitsPerEm) {
  FontProgram program;
  program.sfnt = std::move(bytes);
  program.unitsPerEm = unitsPerEm;
  return program;
}

FontProgram programFor(Interpreter& I, const Object& font, const FontHandle& handle) {
  FontProgram program;
  switch (handle.kind) {
    case FontKind::EmbeddedType1:
      program = embeddedType1Program(I, font);
      break;
    case FontKind::File:
      if (auto pieces = fonts::type1PiecesOfFile(handle.file->program())) {
        program.format = FontProgram::Format::Type1;
        program.type1 = std::move(*pieces);
        program.installedFont = true;
        readFontBBox(I, font, program);
        for (const fonts::StandardFont& standard : fonts::standardFonts())
          if (standard.urwName == handle.file->info().fontName) program.standardName = standard.postScriptName;
      } else {
        program.format = FontProgram::Format::None;
        program.whyNotEmbeddable = "its file's private part could not be read";
      }
      break;
    case FontKind::Type42:
      program = sfntProgram(handle.sfnt->program(), handle.sfnt->unitsPerEm());
      break;
    default:
      program.format = FontProgram::Format::None;
      program.whyNotEmbeddable = "its kind of font program is not embedded yet";
  }
  // A file's font is named as the file names it: copies may have renamed their dictionary.
  program.postscriptName = handle.kind == FontKind::File ? handle.file->info().fontName : fontNameOf(I, font);
  return program;
}

// Sinew's glyph space to the program's font units: Type 42 glyph space has the em as one unit.
double glyphSpaceToFontUnits(const FontHandle& handle, const FontProgram& program) {
  return handle.kind == FontKind::Type42 ? program.unitsPerEm : 1;
}

// One program for the copies of a Type 1 font that share its CharStrings or its file.
std::shared_ptr<const FontProgram> sharedProgramFor(Interpreter& I, const Object& font, const FontHandle& handle) {
  if (handle.kind == FontKind::File) {
    auto& program = fontsOf(I).fileTextPrograms[handle.file.get()];
    if (!program) program = std::make_shared<const FontProgram>(programFor(I, font, handle));
    return program;
  }
  const Object* cs = handle.kind == FontKind::EmbeddedType1 ? fontEntry(I, font, "CharStrings") : nullptr;
  if (!cs || cs->type != Type::Dictionary) return std::make_shared<const FontProgram>(programFor(I, font, handle));
  auto& programs = fontsOf(I).type1TextPrograms;
  auto found = programs.find(cs->dict);
  if (found != programs.end() && found->second->postscriptName == fontNameOf(I, font) &&
      found->second->type1.charStrings.size() == cs->dict->count)
    return found->second;
  auto program = std::make_shared<const FontProgram>(programFor(I, font, handle));
  programs[cs->dict] = program;
  return program;
}

}  // namespace

void recordGlyphText(Interpreter& I, const PaintedGlyph& glyph) {
  auto& g = graphicsOf(I);
  if (g.page.items.empty()) return;
  auto* fill = std::get_if<graphics::FillItem>(&g.page.items.back());
  if (!fill) return;
  std::shared_ptr<FontHandle> handle = fontHandleOf(I, glyph.font);
  if (!handle->textProgram) handle->textProgram = sharedProgramFor(I, glyph.font, *handle);
  auto text = std::make_shared<graphics::GlyphText>();
  text->font = handle->textProgram;
  std::string_view name = I.vm.names.text(glyph.glyphName.name);
  text->glyphName = name;
  text->glyphIndex = glyph.glyphIndex.value_or(0);
  text->unicode = fonts::unicodeOfGlyphName(name);
  const double scale = 1 / glyphSpaceToFontUnits(*handle, *text->font);
  text->glyphToDevice = graphics::concat(graphics::Matrix::scaling(scale, scale), glyph.glyphToDevice);
  text->advance = glyph.advance / scale;
  fill->text = std::move(text);
}

}  // namespace sinew::operators
