// The fonts of a PDF file: every font program the pages' glyph fills name (graphics/glyph_text.h)
// becomes one PDF font, written once at the end of the file and subset to the glyphs shown.
//
//  - TrueType programs (Type 42): a Type 0 font, Identity-H, two-byte codes that are the glyph
//    indexes; the CIDFontType2's FontFile2 a subset by hb-subset that keeps the indexes,
//    CIDToGIDMap /Identity.
//  - Type 1 programs (the PostScript's own, and installed files such as the standard 35): a
//    simple Type 1 font whose codes are given out in the order glyphs first appear (up to 256;
//    further glyphs stay outlines), with a Differences encoding, and a FontFile that
//    fonts/type1_subset.h writes.
// Widths come from the advances sinew used; every font has a /ToUnicode CMap from the glyphs'
// characters. A glyph whose font cannot be embedded stays an outline; stderr says so once per font.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "graphics/glyph_text.h"

namespace sinew::vector {

// How PdfFonts writes objects: PdfWriter's object numbering and file.
struct PdfObjectSink {
  std::function<int()> reserve;
  std::function<void(int number, const std::string& dictionary)> object;
  std::function<void(int number, const std::string& dictionaryEntries, const std::string& data)> stream;
};

struct ShownGlyph {
  int fontObject = 0;   // the font's object number (its resource name is /F<number>)
  std::string code;     // the bytes to show, hex
  double unitsPerEm = 1000;
};

class PdfFonts {
 public:
  // Also reference the standard 35 unembedded (by name) rather than embed them.
  explicit PdfFonts(bool embedStandardFonts = true) : embedStandardFonts_(embedStandardFonts) {}

  // The font and code that show `glyph`, the font's object reserved at its first glyph; nullopt
  // when the glyph is to stay an outline.
  std::optional<ShownGlyph> show(const graphics::GlyphText& glyph, const PdfObjectSink& sink);
  // Writes every font used (at the end of the file).
  void writeAll(const PdfObjectSink& sink);

 private:
  struct UsedGlyph {
    std::string name;
    unsigned glyphIndex = 0;
    std::u32string unicode;
    double width = 0;  // thousandths of the em
  };
  struct Font {
    std::shared_ptr<const graphics::FontProgram> program;
    int object = 0;
    std::map<unsigned, UsedGlyph> glyphs;  // by code
    std::map<std::string, unsigned> codeOfName;  // Type 1
  };
  std::optional<unsigned> codeFor(Font& font, const graphics::GlyphText& glyph);
  bool canEmbed(const graphics::FontProgram& program);
  void writeType0(const Font& font, const PdfObjectSink& sink);
  void writeType1(const Font& font, const PdfObjectSink& sink);
  int writeToUnicode(const Font& font, int codeBytes, const PdfObjectSink& sink);
  std::string descriptor(const Font& font, const std::string& name, const std::string& fileEntry);

  bool embedStandardFonts_;
  std::map<const graphics::FontProgram*, Font> fonts_;
  std::vector<const graphics::FontProgram*> order_;  // first use first, so files are reproducible
  std::set<const graphics::FontProgram*> refused_;
};

}  // namespace sinew::vector
