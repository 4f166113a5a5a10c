// What font.cpp and show.cpp share.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <unordered_map>

#include "fonts/font_file.h"
#include "fonts/font_map.h"
#include "fonts/memory_face.h"
#include "graphics/geometry.h"
#include "graphics/glyph_text.h"
#include "interp/interpreter.h"

namespace sinew::operators {

enum class FontKind : uint8_t {
  File,           // a font file loaded through FreeType (the standard 35 and friends)
  EmbeddedType1,  // a Type 1 font the program defined: CharStrings and Subrs are in its dictionary
  Type3,          // BuildGlyph / BuildChar procedures
  Type42,         // TrueType from the font's sfnts (font_programs.cpp)
  Cff,            // FontType 2: one font of a CFF FontSet read by StartData (font_programs.cpp)
  Composite,      // FontType 0: descendants in FDepVector (operators/composite_font.h)
  CidFont,        // FontTypes 9-11, shown through a FontType 0 font or by glyphshow of a CID
};

struct FontHandle {
  FontKind kind = FontKind::File;
  std::shared_ptr<const fonts::FontFile> file;
  std::shared_ptr<const fonts::SfntFace> sfnt;  // Type42
  std::shared_ptr<const fonts::CffFace> cff;    // Cff
  bool loadedByFindfont = false;  // the font dictionary findfont built from a file
  // What a writer may embed for the font's glyphs (operators/show_text.h), made at its first show.
  std::shared_ptr<const graphics::FontProgram> textProgram;
  // The font program held outside VM, counted against the memory budget with the FID.
  size_t programBytes() const { return (sfnt ? sfnt->programSize() : 0) + (cff ? cff->programSize() : 0); }
};

// The store behind a font's FID.
struct FontIdStore final : interp::ExternalStore {
  std::shared_ptr<FontHandle> handle;
  size_t byteSize() const override { return sizeof(*this) + (handle ? handle->programBytes() : 0); }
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
  // The text programs (operators/show_text.h) of Type 1 fonts the program defined, by their
  // CharStrings dictionary: the re-encoded copies dvips makes share one program. Not a root: a
  // program is taken again only for a dictionary of its FontName and number of glyphs.
  std::unordered_map<const interp::DictStore*, std::shared_ptr<const graphics::FontProgram>> type1TextPrograms;
  // The same for the fonts of a file (held in filesByPath, so the address stays the file's).
  std::unordered_map<const fonts::FontFile*, std::shared_ptr<const graphics::FontProgram>> fileTextPrograms;
  interp::Object fontDirectory, globalFontDirectory, standardEncoding;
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

interp::Object fontIdObject(interp::Interpreter& I, std::shared_ptr<FontHandle> handle);
// Enters a font under a (normalized) key, as definefont does: in FontDirectory, and in
// GlobalFontDirectory too when the font is in global VM.
void enterFont(interp::Interpreter& I, const interp::Object& key, const interp::Object& font);

void registerShowOperators(interp::Interpreter&);
// True while a Type 3 font's BuildGlyph or BuildChar paints a glyph (image.cpp marks such an
// imagemask so that the rasterizer antialiases it as text).
bool insideType3Glyph(interp::Interpreter& I);

// ---- font programs read through FreeType (font_programs.cpp) ----
// The TrueType program of a Type 42 font dictionary (sfnts, GlyphDirectory); invalidfont when
// it is missing or malformed.
std::shared_ptr<const fonts::SfntFace> openType42Program(interp::Interpreter& I, const interp::Object& font);
// The Type 42 font dictionary of a TrueType file, as gs's findfont builds one (gs_ttf.ps):
// sfnts, CharStrings and Encoding from the post and cmap tables, FontInfo from the name table.
interp::Object trueTypeFileFont(interp::Interpreter& I, const std::string& path);
// The CFF program a FontType 2 dictionary made by StartData carries (also in copies without FID).
std::shared_ptr<const fonts::CffFace> cffProgramOf(interp::Interpreter& I, const interp::Object& font);
// CharStrings name -> glyph index of a Type 42 or FontType 2 font; 0 (.notdef) when absent.
unsigned glyphIndexOfName(interp::Interpreter& I, const interp::Object& font, const interp::Object& glyphName);
// What the font's /Metrics dictionary says of a glyph (glyph space): its advance, and for the
// array forms ([sbx wx], [sbx sby wx wy]) its side bearing; nullopt when it says nothing.
struct GlyphMetrics {
  graphics::Point advance;
  std::optional<graphics::Point> sideBearing;
};
std::optional<GlyphMetrics> metricsOverride(interp::Interpreter& I, const interp::Object& font,
                                            const interp::Object& glyphName);
// CIDFontType 2: the glyph index of `cid` through the CIDFont's CIDMap (a dictionary, or a
// string / array of strings of GDBytes-byte big-endian entries); no CIDMap, or an integer one
// (as in gs, whatever the integer), maps a CID to itself, and a CID past the map gives 0.
unsigned cidToGlyphIndex(interp::Interpreter& I, const interp::Object& cidFont, unsigned cid);
// StartData in the FontSetInit ProcSet, and the FontType resource instances.
void registerFontProgramOperators(interp::Interpreter&);

}  // namespace sinew::operators
