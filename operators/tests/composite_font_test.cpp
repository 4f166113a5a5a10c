// CIDFonts whose glyphs come from other font programs, through cidFontOutline
// (operators/composite_font.cpp): what is malformed is invalidfont, never a crash. The glyphs
// themselves are compared with gs in testsuite/conformance/cid-truetype.ps.
#include <gtest/gtest.h>

#include <string>

#include "interp/interpreter.h"
#include "operators/operators.h"

namespace sinew::operators {
namespace {

// Runs `program`, which leaves its answer in /result, and returns that name's text.
std::string resultOf(const std::string& program) {
  interp::Interpreter I;
  registerAllOperators(I);
  interp::Object source = I.vm.newString(program);
  source.setExecutable(true);
  I.runJob(source);
  const interp::Object* r = I.lookup(I.vm.name("result"));
  if (!r || r->type != interp::Type::Name) return "(no result)";
  return std::string(I.vm.names.text(r->name));
}

// A CIDFont dictionary of the given CIDFontType, with a placeholder for its glyph data.
std::string cidFont(int cidFontType, const std::string& glyphs) {
  return "/Hooked << /CIDFontType " + std::to_string(cidFontType) + " /FontType " +
         std::to_string(9 + cidFontType) +
         " /FontMatrix [1 0 0 1 0 0] /CIDSystemInfo << /Registry (T) /Ordering (T) /Supplement 0 >>"
         " /CIDCount 2 " + glyphs + " >> /CIDFont defineresource pop "
         "/Hooked /CIDFont findresource 10 scalefont setfont 0 0 moveto ";
}

std::string errorOf(const std::string& body) {
  return resultOf("{ " + body + " } stopped { $error /errorname get } { /none } ifelse /result exch def");
}

// A malformed sfnt is refused when the CIDFont is defined, as for FontType 42.
TEST(CidFontHook, CidFontType2WithABadSfntIsInvalidfont) {
  EXPECT_EQ(errorOf(cidFont(2, "/CIDMap <0000 0001> /GDBytes 2 /sfnts [<00010000>]") + "1 glyphshow"),
            "invalidfont");
}

// FDArray fonts of another FontType than 1 carry no Type 1 charstrings: CFF-form CIDFonts come
// from StartData with their program instead.
TEST(CidFontHook, NonType1FdArrayIsInvalidfont) {
  EXPECT_EQ(errorOf(cidFont(0, "/FDArray [<< /FontType 2 /FontMatrix [0.001 0 0 0.001 0 0] >>] "
                               "/FDBytes 1 /GDBytes 2 /CIDMapOffset 0 /GlyphData <00000900000A00000B 0E 0E>") +
                    "1 glyphshow"),
            "invalidfont");
}

TEST(CidFontHook, Type1FdArrayGlyphsAreShown) {
  // hsbw 0 500, endchar: an empty glyph 500 units wide.
  EXPECT_EQ(errorOf(cidFont(0, "/FDArray [<< /FontType 1 /FontMatrix [0.001 0 0 0.001 0 0] "
                               "/Private << /lenIV -1 >> >>] /FDBytes 1 /GDBytes 2 /CIDMapOffset 0 "
                               "/GlyphData <00000900000A00000F 0E 8BF8880D0E>") +
                    "1 glyphshow currentpoint pop 5 ne { stop } if"),
            "none");
}

}  // namespace
}  // namespace sinew::operators
