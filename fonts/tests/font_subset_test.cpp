// The pieces fonts/ gives PDF's text: glyph names to Unicode (Adobe Glyph List), a Type 1 file's
// charstrings, and the Type 1 subset, which FreeType must read back with the same outlines.
#include <gtest/gtest.h>

#include "fonts/font_file.h"
#include "fonts/font_map.h"
#include "fonts/glyph_list.h"
#include "fonts/type1_pieces.h"
#include "fonts/type1_subset.h"

namespace sinew::fonts {
namespace {

TEST(GlyphList, NamesToUnicode) {
  EXPECT_EQ(unicodeOfGlyphName("A"), U"A");
  EXPECT_EQ(unicodeOfGlyphName("quoteright"), U"\u2019");
  EXPECT_EQ(unicodeOfGlyphName("fi"), U"\uFB01");
  EXPECT_EQ(unicodeOfGlyphName("uni0041"), U"A");
  EXPECT_EQ(unicodeOfGlyphName("u1F600"), U"\U0001F600");
  EXPECT_EQ(unicodeOfGlyphName("f_i.alt"), U"fi");
  EXPECT_EQ(unicodeOfGlyphName("a.sc"), U"a");
  EXPECT_TRUE(unicodeOfGlyphName(".notdef").empty());
  EXPECT_TRUE(unicodeOfGlyphName("g123").empty());
  EXPECT_TRUE(unicodeOfGlyphName("uniD800").empty());  // a surrogate is no character
}

std::shared_ptr<const FontFile> standardFont(std::string_view name) {
  std::optional<std::string> path = FontMap().findFontFile(name);
  if (!path) return nullptr;
  return FontFile::open(*path).font;
}

TEST(Type1Subset, KeepsTheGlyphsAskedForWithTheirOutlines) {
  auto font = standardFont("Times-Roman");
  if (!font) GTEST_SKIP() << "Times-Roman not installed";
  std::optional<graphics::FontProgram::Type1Pieces> pieces = type1PiecesOfFile(font->program());
  ASSERT_TRUE(pieces);
  EXPECT_GT(pieces->charStrings.size(), 200u);
  EXPECT_GT(pieces->subrs.size(), 4u);
  Type1SubsetRequest request;
  request.fontName = "ABCDEF+NimbusRoman-Regular";
  request.glyphs = {"A", "g", "Aacute"};  // Aacute may be a seac of A and acute
  request.encoding = {{0, "A"}, {1, "g"}, {2, "Aacute"}};
  const Type1File subset = writeType1Subset(*pieces, request);
  EXPECT_EQ(subset.clearLength + subset.encryptedLength + subset.trailerLength, subset.bytes.size());
  FontLoadResult reread = FontFile::fromMemory(std::vector<uint8_t>(subset.bytes.begin(), subset.bytes.end()));
  ASSERT_TRUE(reread.font) << reread.error;
  EXPECT_FALSE(reread.font->hasGlyph("B"));
  EXPECT_LT(reread.font->glyphNames().size(), 10u);
  for (const char* name : {"A", "g", "Aacute"}) {
    Glyph original = font->loadGlyph(name), copy = reread.font->loadGlyph(name);
    EXPECT_EQ(original.advanceX, copy.advanceX) << name;
    ASSERT_EQ(original.outline.points().size(), copy.outline.points().size()) << name;
    for (size_t i = 0; i < original.outline.points().size(); ++i) {
      EXPECT_EQ(original.outline.points()[i].x, copy.outline.points()[i].x) << name;
      EXPECT_EQ(original.outline.points()[i].y, copy.outline.points()[i].y) << name;
    }
  }
  EXPECT_LT(subset.bytes.size(), font->program().size() / 4);
}

TEST(Type1Pieces, RefusesAFileWithoutEexec) {
  const std::string text = "%!PS-AdobeFont-1.0: X\n/FontName /X def\n";
  EXPECT_FALSE(type1PiecesOfFile(std::vector<uint8_t>(text.begin(), text.end())));
}

}  // namespace
}  // namespace sinew::fonts
