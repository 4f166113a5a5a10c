#include "fonts/glyph_placement.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sinew::fonts {
namespace {

// A font scaled to `size` points on a y-down page at `dpi`.
graphics::Matrix pageGlyphMatrix(double size, double dpi) {
  double s = 0.001 * size * dpi / 72.0;
  return {s, 0, 0, -s, 0, 0};
}

// The values Ghostscript 10.0 passes to FreeType, read by interposing FT_Set_Char_Size and
// FT_Set_Transform under gs (docs/fonts.md).
TEST(GlyphPlacement, FreeTypeArgumentsAreGhostscripts) {
  for (double dpi : {100.0, 150.0, 200.0, 300.0}) {
    GlyphPlacement placement(pageGlyphMatrix(50, dpi), dpi, dpi);
    ASSERT_TRUE(placement.followsGhostscript());
    const FreeTypeScaling& s = placement.scaling();
    EXPECT_EQ(s.charWidth, 65);
    EXPECT_EQ(s.charHeight, 65);
    EXPECT_EQ(s.xResolution, static_cast<unsigned>(dpi));
    EXPECT_EQ(s.xx, 3225);
    EXPECT_EQ(s.yy, 3224);  // the negative yy is truncated toward zero before the flip
    EXPECT_EQ(s.xy, 0);
    EXPECT_EQ(s.yx, 0);
  }
}

// The first point of Palatino-Italic's Q (151, -172) where gs's charpath puts it at 150 dpi.
TEST(GlyphPlacement, PointsComeOutInFreeTypesSixtyFourths) {
  GlyphPlacement placement(pageGlyphMatrix(50, 150), 150, 150);
  graphics::Point p = placement.placeOffset({151, -172});
  EXPECT_EQ(p.x, 1003.0 / 64);
  EXPECT_EQ(p.y, 1142.0 / 64);
}

TEST(GlyphPlacement, OriginIsCutTo256thsOfAPixel) {
  GlyphPlacement placement(pageGlyphMatrix(10, 72), 72, 72);
  graphics::Path glyph;
  glyph.moveTo({0, 0});
  graphics::Path placed = placement.place(glyph, {10.3, 20.001});
  ASSERT_EQ(placed.points().size(), 1u);
  EXPECT_EQ(placed.points()[0].x, std::round(10.3 * 256) / 256);
  EXPECT_EQ(placed.points()[0].y, std::round(20.001 * 256) / 256);
}

TEST(GlyphPlacement, DegenerateAndHugeMatricesUseTheExactMatrix) {
  GlyphPlacement flat({0.1, 0, 0, 0, 0, 0}, 72, 72);
  EXPECT_FALSE(flat.followsGhostscript());
  EXPECT_EQ(flat.placeOffset({10, 10}).x, 1.0);
  GlyphPlacement huge({1e5, 0, 0, -1e5, 0, 0}, 72, 72);
  EXPECT_FALSE(huge.followsGhostscript());
  EXPECT_EQ(huge.placeOffset({1, 1}).y, -1e5);
}

TEST(GlyphPlacement, StaysCloseToTheExactMatrix) {
  for (double size : {4.0, 9.5, 12.0, 50.0, 144.0, 800.0}) {
    for (double dpi : {72.0, 150.0, 300.0, 600.0}) {
      graphics::Matrix m = pageGlyphMatrix(size, dpi);
      m.c = 0.2 * m.a;  // oblique
      GlyphPlacement placement(m, dpi, dpi);
      graphics::Point exact = m.applyDelta({700, 650});
      graphics::Point placed = placement.placeOffset({700, 650});
      EXPECT_NEAR(placed.x, exact.x, 0.01 * std::abs(exact.x) + 0.05) << size << " pt at " << dpi;
      EXPECT_NEAR(placed.y, exact.y, 0.01 * std::abs(exact.y) + 0.05) << size << " pt at " << dpi;
    }
  }
}

}  // namespace
}  // namespace sinew::fonts
