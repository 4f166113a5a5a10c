// CIDFontType 2's CID -> glyph index map (operators::cidToGlyphIndex), the entry point composite
// fonts call: CIDMap as a string, strings split anywhere, a dictionary, an integer (which gs
// ignores), or absent; GDBytes 1 to 4.
#include <gtest/gtest.h>

#include "operators/font_internal.h"
#include "support.h"

namespace sinew::testing {
namespace {

unsigned glyphOf(TestInterpreter& t, const char* font, unsigned cid) {
  return operators::cidToGlyphIndex(*t.I, t.userValue(font), cid);
}

TEST(CidToGlyphIndex, EveryFormOfCIDMap) {
  TestInterpreter t;
  ASSERT_EQ(t.runJob("/S << /CIDMap <0000000500070102> /GDBytes 2 >> def "
                     "/Split << /CIDMap [<000000> <0500> <0701> <02>] /GDBytes 2 >> def "
                     "/One << /CIDMap <00090a> /GDBytes 1 >> def "
                     "/Three << /CIDMap <000000010203> /GDBytes 3 >> def "
                     "/D << /CIDMap << 1 40 2 (x) >> >> def "
                     "/Integer << /CIDMap 10 >> def /None << >> def "
                     "/Bad << /CIDMap <00> /GDBytes 5 >> def"),
            "");
  EXPECT_EQ(glyphOf(t, "S", 0), 0u);
  EXPECT_EQ(glyphOf(t, "S", 1), 5u);
  EXPECT_EQ(glyphOf(t, "S", 3), 0x102u);
  EXPECT_EQ(glyphOf(t, "S", 4), 0u);  // past the map
  EXPECT_EQ(glyphOf(t, "S", 1u << 31), 0u);
  for (unsigned cid = 0; cid < 5; ++cid) EXPECT_EQ(glyphOf(t, "Split", cid), glyphOf(t, "S", cid)) << cid;
  EXPECT_EQ(glyphOf(t, "One", 2), 10u);
  EXPECT_EQ(glyphOf(t, "Three", 1), 0x010203u);
  EXPECT_EQ(glyphOf(t, "D", 1), 40u);
  EXPECT_EQ(glyphOf(t, "D", 2), 0u);  // not an integer
  EXPECT_EQ(glyphOf(t, "D", 3), 0u);
  EXPECT_EQ(glyphOf(t, "Integer", 5), 5u);  // as gs 10 maps it (conformance/cid-truetype.ps)
  EXPECT_EQ(glyphOf(t, "None", 77), 77u);
  EXPECT_THROW(glyphOf(t, "Bad", 0), interp::PsError);
}

}  // namespace
}  // namespace sinew::testing
