#include "fonts/font_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "fonts/font_map.h"

namespace sinew::fonts {
namespace {

std::shared_ptr<const FontFile> loadStandardFont(std::string_view name) {
  std::optional<std::string> path = FontMap().findFontFile(name);
  if (!path) return nullptr;
  FontLoadResult loaded = FontFile::open(*path);
  EXPECT_TRUE(loaded.font) << loaded.error;
  return loaded.font;
}

#define LOAD_OR_SKIP(var, name)                                        \
  auto var = loadStandardFont(name);                                   \
  if (!var) GTEST_SKIP() << "fonts-urw-base35 missing: " << (name)

TEST(FontFile, HelveticaFontInfo) {
  LOAD_OR_SKIP(font, "Helvetica");
  const FontInfo& info = font->info();
  EXPECT_EQ(info.fontName, "NimbusSans-Regular");
  EXPECT_EQ(info.familyName, "Nimbus Sans");
  EXPECT_EQ(info.fullName, "Nimbus Sans");
  EXPECT_EQ(info.weight, "Regular");
  EXPECT_EQ(info.italicAngle, 0);
  EXPECT_FALSE(info.isFixedPitch);
  EXPECT_EQ(info.underlinePosition, -151);
  EXPECT_EQ(info.underlineThickness, 50);
  EXPECT_EQ(info.bboxLeft, -210);
  EXPECT_EQ(info.bboxBottom, -299);
  EXPECT_EQ(info.bboxRight, 1032);
  EXPECT_EQ(info.bboxTop, 1075);
  EXPECT_EQ(info.fontMatrix, (graphics::Matrix{0.001, 0, 0, 0.001, 0, 0}));
}

TEST(FontFile, FractionalItalicAngleAndFixedPitch) {
  LOAD_OR_SKIP(palatinoItalic, "Palatino-Italic");
  EXPECT_EQ(palatinoItalic->info().italicAngle, -9.5);
  LOAD_OR_SKIP(courier, "Courier");
  EXPECT_TRUE(courier->info().isFixedPitch);
  EXPECT_EQ(courier->info().underlinePosition, -91);
}

TEST(FontFile, GlyphNamesAndEncoding) {
  LOAD_OR_SKIP(font, "Helvetica");
  const auto& names = font->glyphNames();
  EXPECT_GT(names.size(), 300u);
  EXPECT_NE(std::find(names.begin(), names.end(), ".notdef"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "Aacute"), names.end());
  EXPECT_TRUE(font->hasGlyph("H"));
  EXPECT_FALSE(font->hasGlyph("no-such-glyph"));
  EXPECT_EQ(font->builtinEncoding()['H'], "H");
  EXPECT_EQ(font->builtinEncoding()[0], ".notdef");
}

TEST(FontFile, WidthsMatchAfm) {
  LOAD_OR_SKIP(font, "Helvetica");
  // NimbusSans-Regular.afm: H 722, e 556, l 222, o 556, space 278.
  EXPECT_EQ(font->loadGlyph("H").advanceX, 722);
  EXPECT_EQ(font->loadGlyph("e").advanceX, 556);
  EXPECT_EQ(font->loadGlyph("l").advanceX, 222);
  EXPECT_EQ(font->loadGlyph("o").advanceX, 556);
  EXPECT_EQ(font->loadGlyph("space").advanceX, 278);
}

TEST(FontFile, OutlineIsInGlyphSpaceAndMatchesAfmBox) {
  LOAD_OR_SKIP(font, "Helvetica");
  Glyph h = font->loadGlyph("H");  // AFM: B 83 0 644 729
  graphics::Point min, max;
  ASSERT_TRUE(h.outline.bounds(min, max));
  EXPECT_EQ(min.x, 83);
  EXPECT_EQ(min.y, 0);
  EXPECT_EQ(max.x, 644);
  EXPECT_EQ(max.y, 729);
  EXPECT_EQ(h.outline.verbs().front(), graphics::Verb::Move);
  EXPECT_EQ(h.outline.verbs().back(), graphics::Verb::Close);
  EXPECT_TRUE(font->loadGlyph("space").outline.empty());
  Glyph o = font->loadGlyph("o");
  EXPECT_NE(std::find(o.outline.verbs().begin(), o.outline.verbs().end(), graphics::Verb::Cubic),
            o.outline.verbs().end());
}

TEST(FontFile, MissingGlyphGivesNotdef) {
  LOAD_OR_SKIP(font, "Helvetica");
  Glyph missing = font->loadGlyph("no-such-glyph");
  Glyph notdef = font->loadGlyph(".notdef");
  EXPECT_EQ(missing.advanceX, notdef.advanceX);
  EXPECT_EQ(missing.outline.verbs(), notdef.outline.verbs());
}

TEST(FontFile, LoadsFromMemory) {
  std::optional<std::string> path = FontMap().findFontFile("Times-Roman");
  if (!path) GTEST_SKIP();
  std::ifstream file(*path, std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                             std::istreambuf_iterator<char>());
  FontLoadResult loaded = FontFile::fromMemory(std::move(bytes));
  ASSERT_TRUE(loaded.font) << loaded.error;
  EXPECT_EQ(loaded.font->info().fontName, "NimbusRoman-Regular");
  EXPECT_EQ(loaded.font->loadGlyph("A").advanceX, 722);
}

TEST(FontFile, RejectsGarbageAndMissingFiles) {
  FontLoadResult garbage = FontFile::fromMemory({'%', '!', 'n', 'o', 'p', 'e'});
  EXPECT_FALSE(garbage.font);
  EXPECT_FALSE(garbage.error.empty());
  EXPECT_FALSE(FontFile::fromMemory({}).font);
  const char* openType = "/usr/share/fonts/opentype/urw-base35/NimbusSans-Regular.otf";
  if (std::ifstream(openType)) {
    FontLoadResult cff = FontFile::open(openType);
    EXPECT_FALSE(cff.font);
    EXPECT_NE(cff.error.find("not a Type 1 font"), std::string::npos);
  }
  FontLoadResult missing = FontFile::open("/nonexistent/font.t1");
  EXPECT_FALSE(missing.font);
  EXPECT_NE(missing.error.find("/nonexistent/font.t1"), std::string::npos);
}

TEST(FontFile, IdsAreDistinct) {
  LOAD_OR_SKIP(a, "Helvetica");
  LOAD_OR_SKIP(b, "Helvetica");
  EXPECT_NE(a->id(), b->id());
}

TEST(GlyphCache, SharesOutlinesPerFontAndName) {
  LOAD_OR_SKIP(helvetica, "Helvetica");
  LOAD_OR_SKIP(times, "Times-Roman");
  GlyphCache cache;
  auto first = cache.get(*helvetica, "a");
  auto again = cache.get(*helvetica, "a");
  auto other = cache.get(*times, "a");
  EXPECT_EQ(first.get(), again.get());
  EXPECT_NE(first.get(), other.get());
  EXPECT_EQ(first->advanceX, 556);
  EXPECT_EQ(other->advanceX, 444);
  EXPECT_EQ(cache.size(), 2u);
}

TEST(GlyphCache, StartsOverWhenFull) {
  LOAD_OR_SKIP(font, "Helvetica");
  GlyphCache cache(2);
  auto a = cache.get(*font, "a");
  cache.get(*font, "b");
  EXPECT_EQ(cache.size(), 2u);
  cache.get(*font, "c");
  EXPECT_EQ(cache.size(), 1u);
  auto aAgain = cache.get(*font, "a");
  EXPECT_NE(a.get(), aAgain.get());  // reloaded, yet the old pointer stays valid
  EXPECT_EQ(a->outline.points(), aAgain->outline.points());
}

}  // namespace
}  // namespace sinew::fonts
