// Composite fonts (FontType 0, PLRM 5.10) and CIDFonts (FontTypes 9-11, PLRM 5.11): their
// definition, the decoding of a shown string into (descendant font, code or CID) pairs, and the
// glyphs of CIDFonts. The show family (show.cpp) shows what decodeShownString gives it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "graphics/geometry.h"
#include "graphics/path.h"
#include "interp/interpreter.h"
#include "operators/font_internal.h"

namespace sinew::operators {

inline constexpr int kMaxCompositeDepth = 5;  // nested FontType 0 fonts, as gs's font stack

bool isCidFontType(int64_t fontType);  // 9, 10, 11

// definefont's checks for FontType 0 and the CIDFonts; sets the handle's kind.
void checkCompositeFont(interp::Interpreter&, const interp::Object& font, int64_t fontType, FontHandle& handle);

// One glyph of a shown string.
struct ShownGlyph {
  interp::Object font;       // the base font or CIDFont that draws it
  graphics::Matrix matrix;   // its glyph space -> user space: FontMatrix x those of its parents
  uint32_t code = 0;         // the character code in `font`, or the CID for a CIDFont (under a
                             // FMapType other than 9 the code is taken as the CID, as in gs)
  uint32_t fullCode = 0;     // the bytes it took from the string (what widthshow compares)
  bool isCid = false;
};

// The glyphs of `bytes` shown in `font`: one per byte for a base font; through the FMapType
// of each level for a composite font (rangecheck for a string that ends inside a code or a
// font number beyond Encoding, invalidfont for malformed font data).
std::vector<ShownGlyph> decodeShownString(interp::Interpreter&, const interp::Object& font,
                                          std::span<const uint8_t> bytes);

// The glyph of `cid` in a CIDFont whose glyphs are outlines (CIDFontType 0 and 2), in the
// space of the CIDFont's FontMatrix: the FDArray font's FontMatrix is in `fdMatrix`.
struct CidOutline {
  graphics::Path path;
  graphics::Point advance;
  graphics::Matrix fdMatrix;
  // CIDFontType 2: the TrueType glyph, which FreeType scales and hints as Ghostscript has it.
  const fonts::SfntFace* sfnt = nullptr;
  unsigned glyphIndex = 0;
};
CidOutline cidFontOutline(interp::Interpreter&, const interp::Object& cidFont, uint32_t cid);
int64_t cidFontType(interp::Interpreter&, const interp::Object& cidFont);

// A CIDFont's GlyphData from bytes: one string, or an array of strings when it is too long.
interp::Object glyphDataObject(interp::Interpreter&, const std::vector<uint8_t>& data);
// `name dict /CIDFont defineresource pop`, as StartData ends a CIDFont file.
void defineCidFontResource(interp::Interpreter&, const interp::Object& name, const interp::Object& font);
// What defineresource stores in the CIDFont category: the dictionary, checked, with its FID.
interp::Object checkedCidFontResource(interp::Interpreter&, const interp::Object& instance);

void registerCompositeFontOperators(interp::Interpreter&);

}  // namespace sinew::operators
