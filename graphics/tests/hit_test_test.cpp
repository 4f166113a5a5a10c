#include "graphics/hit_test.h"

#include <gtest/gtest.h>

namespace sinew::graphics {
namespace {

Path square(double x0, double y0, double x1, double y1) {
  Path p;
  p.moveTo({x0, y0});
  p.lineTo({x1, y0});
  p.lineTo({x1, y1});
  p.lineTo({x0, y1});
  p.close();
  return p;
}

TEST(HitTest, PixelInsideOverlapsAndPixelSharingOnlyAnEdgeDoesNot) {
  Path fill = square(100, 100, 110, 110);
  EXPECT_TRUE(fillOverlaps(fill, FillRule::NonZero, pixelAperture({105.5, 105.5}), 0.1));
  EXPECT_TRUE(fillOverlaps(fill, FillRule::NonZero, pixelAperture({109.9, 105}), 0.1));
  EXPECT_FALSE(fillOverlaps(fill, FillRule::NonZero, pixelAperture({110, 105}), 0.1));
  EXPECT_FALSE(fillOverlaps(fill, FillRule::NonZero, pixelAperture({99.8, 105}), 0.1));
  EXPECT_FALSE(fillOverlaps(fill, FillRule::NonZero, pixelAperture({110, 110}), 0.1));  // a corner only
}

TEST(HitTest, EdgeCrossingThePixelOverlaps) {
  Path fill = square(100.3, 100, 100.6, 200);  // a sliver with no vertex in the pixel
  EXPECT_TRUE(fillOverlaps(fill, FillRule::NonZero, pixelAperture({100.9, 150.5}), 0.1));
  EXPECT_FALSE(fillOverlaps(fill, FillRule::NonZero, pixelAperture({101.5, 150.5}), 0.1));
}

TEST(HitTest, FillRuleDecidesTheHole) {
  Path fill = square(0, 0, 20, 20);
  fill.append(square(5, 5, 15, 15));  // same direction: a hole only under even-odd
  EXPECT_TRUE(fillOverlaps(fill, FillRule::NonZero, pixelAperture({10.5, 10.5}), 0.1));
  EXPECT_FALSE(fillOverlaps(fill, FillRule::EvenOdd, pixelAperture({10.5, 10.5}), 0.1));
  EXPECT_TRUE(fillOverlaps(fill, FillRule::EvenOdd, pixelAperture({2.5, 2.5}), 0.1));
}

TEST(HitTest, ApertureHoldingTheWholeFillOverlaps) {
  Path fill = square(10, 10, 11, 11);
  EXPECT_TRUE(fillOverlaps(fill, FillRule::NonZero, square(0, 0, 100, 100), 0.1));
  EXPECT_FALSE(fillOverlaps(Path(), FillRule::NonZero, square(0, 0, 100, 100), 0.1));
}

}  // namespace
}  // namespace sinew::graphics
