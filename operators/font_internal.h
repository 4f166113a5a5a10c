// What font.cpp and show.cpp share.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>

#include "fonts/font_file.h"
#include "fonts/font_map.h"
#include "graphics/geometry.h"
#include "interp/interpreter.h"

namespace sinew::operators {

enum class FontKind : uint8_t {
  File,           // a font file loaded through FreeType (the standard 35 and friends)
  EmbeddedType1,  // a Type 1 font the program defined: CharStrings and Subrs are in its dictionary
  Type3,          // BuildGlyph / BuildChar procedures
};

struct FontHandle {
  FontKind kind = FontKind::File;
  std::shared_ptr<const fonts::FontFile> file;
};

// The store behind a font's FID.
struct FontIdStore final : interp::ExternalStore {
  std::shared_ptr<FontHandle> handle;
  size_t byteSize() const override { return sizeof(*this); }
};

struct FontContext final : interp::Extension {
  fonts::FontMap fontMap;
  fonts::GlyphCache glyphCache;
  std::unordered_map<std::string, std::shared_ptr<const fonts::FontFile>> filesByPath;
  // The CharStrings dictionary (glyph name -> glyph index in the file) and the Private
  // dictionary of every font findfont built from a file, with the file. A program's copy of such
  // a font (re-encoding: every entry but FID, a new Encoding, definefont) shares them, and so
  // draws from the file; a copy with its own CharStrings still shares Private. The dictionaries
  // are roots, so that their addresses stay theirs.
  struct FileFontPart {
    interp::Object dict;
    std::shared_ptr<const fonts::FontFile> file;
  };
  std::unordered_map<const interp::DictStore*, FileFontPart> fileFontParts;
  interp::Object fontDirectory, globalFontDirectory, resources, standardEncoding;
  bool quiet = false;
  int showNesting = 0;  // shows inside BuildChar procedures
  void markRoots(const std::function<void(const interp::Object&)>& mark) override;
  void onRestore(interp::SaveStore* save) override;
  interp::Vm* vm = nullptr;
};

FontContext& fontsOf(interp::Interpreter& I);
interp::Object findFont(interp::Interpreter& I, const interp::Object& key);
const interp::Object* fontEntry(interp::Interpreter& I, const interp::Object& font, const char* key);
graphics::Matrix fontMatrixOf(interp::Interpreter& I, const interp::Object& font);
std::shared_ptr<FontHandle> fontHandleOf(interp::Interpreter& I, const interp::Object& font);

void registerShowOperators(interp::Interpreter&);

}  // namespace sinew::operators
