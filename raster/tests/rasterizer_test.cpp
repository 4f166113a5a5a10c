#include "raster/rasterizer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "raster/tests/raster_test_util.h"

namespace sinew::raster {
namespace {

using graphics::FillRule;
using graphics::Path;
using graphics::Point;
using testing::polygonPath;
using testing::rasterize;
using testing::rectanglePath;
using testing::totalCoverage;

int at(const std::vector<int>& coverage, int width, int x, int y) {
  return coverage[static_cast<size_t>(y) * width + x];
}

TEST(Rasterizer, PixelAlignedUnitSquareCoversExactlyOnePixel) {
  auto coverage = rasterize(rectanglePath(3, 2, 4, 3), 8, 8);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) EXPECT_EQ(at(coverage, 8, x, y), x == 3 && y == 2 ? 255 : 0);
  }
}

TEST(Rasterizer, HalfPixelOffsetSquareHalfCoversTwoPixels) {
  auto coverage = rasterize(rectanglePath(2.5, 1, 3.5, 2), 8, 4);
  EXPECT_EQ(at(coverage, 8, 2, 1), 128);
  EXPECT_EQ(at(coverage, 8, 3, 1), 128);
  EXPECT_NEAR(totalCoverage(coverage), 1.0, 0.01);
}

TEST(Rasterizer, TriangleCoverageSumsToItsArea) {
  Path triangle = polygonPath({{1.3, 0.7}, {17.9, 5.2}, {6.1, 13.35}});
  double area =
      std::abs(graphics::cross(Point{17.9 - 1.3, 5.2 - 0.7}, Point{6.1 - 1.3, 13.35 - 0.7})) / 2;
  // Each pixel rounds to 1/255; average rounding error is far below that.
  auto coverage = rasterize(triangle, 20, 16);
  EXPECT_NEAR(totalCoverage(coverage) / area, 1.0, 1e-3);
}

TEST(Rasterizer, OrientationDoesNotMatterForNonZero) {
  Path clockwise = polygonPath({{1, 1}, {9, 2}, {5, 9}});
  Path counter = polygonPath({{5, 9}, {9, 2}, {1, 1}});
  EXPECT_EQ(rasterize(clockwise, 10, 10), rasterize(counter, 10, 10));
}

// A pentagram: the inner pentagon is wound twice.
Path star() {
  Path path;
  for (int i = 0; i < 5; ++i) {
    double angle = M_PI / 2 + i * 4 * M_PI / 5;
    Point p{20 + 15 * std::cos(angle), 20 - 15 * std::sin(angle)};
    if (i == 0)
      path.moveTo(p);
    else
      path.lineTo(p);
  }
  path.close();
  return path;
}

TEST(Rasterizer, StarCentreFilledForNonZeroEmptyForEvenOdd) {
  auto nonzero = rasterize(star(), 40, 40, FillRule::NonZero);
  auto evenodd = rasterize(star(), 40, 40, FillRule::EvenOdd);
  EXPECT_EQ(at(nonzero, 40, 20, 20), 255);
  EXPECT_EQ(at(evenodd, 40, 20, 20), 0);
  // A point inside one of the arms is covered once under both rules.
  EXPECT_EQ(at(nonzero, 40, 20, 11), 255);
  EXPECT_EQ(at(evenodd, 40, 20, 11), 255);
  EXPECT_GT(totalCoverage(nonzero), totalCoverage(evenodd) + 50);
}

TEST(Rasterizer, OverlappingSquaresUnderBothRules) {
  Path path = rectanglePath(0, 0, 4, 4);
  path.append(rectanglePath(2, 0, 6, 4));
  auto nonzero = rasterize(path, 8, 4, FillRule::NonZero);
  auto evenodd = rasterize(path, 8, 4, FillRule::EvenOdd);
  EXPECT_EQ(at(nonzero, 8, 3, 1), 255);
  EXPECT_EQ(at(evenodd, 8, 3, 1), 0);
  EXPECT_EQ(at(evenodd, 8, 1, 1), 255);
  EXPECT_EQ(at(evenodd, 8, 5, 1), 255);
  // A half pixel wound twice next to a half pixel wound once: 50% even-odd, 100% nonzero.
  Path partial = rectanglePath(0, 0, 4, 1);
  partial.append(rectanglePath(2.5, 0, 6, 1));
  EXPECT_EQ(at(rasterize(partial, 8, 1, FillRule::EvenOdd), 8, 2, 0), 128);
  EXPECT_EQ(at(rasterize(partial, 8, 1, FillRule::NonZero), 8, 2, 0), 255);
}

TEST(Rasterizer, HoleWoundOppositelyIsEmptyUnderNonZero) {
  Path path = rectanglePath(0, 0, 10, 10);
  path.append(polygonPath({{3, 3}, {3, 7}, {7, 7}, {7, 3}}));
  auto coverage = rasterize(path, 10, 10);
  EXPECT_EQ(at(coverage, 10, 5, 5), 0);
  EXPECT_EQ(at(coverage, 10, 1, 5), 255);
}

TEST(Rasterizer, ShapeReachingOffTheLeftStillCoversThePage) {
  auto coverage = rasterize(rectanglePath(-1e6, 1, 2.5, 2), 6, 3);
  EXPECT_EQ(at(coverage, 6, 0, 1), 255);
  EXPECT_EQ(at(coverage, 6, 1, 1), 255);
  EXPECT_EQ(at(coverage, 6, 2, 1), 128);
  EXPECT_EQ(at(coverage, 6, 3, 1), 0);
  // A slanted edge crossing x = -1 keeps its cover on the visible side.
  auto slanted = rasterize(polygonPath({{-50, 0}, {4, 0}, {4, 4}, {-10, 4}}), 6, 4);
  for (int y = 0; y < 4; ++y) EXPECT_EQ(at(slanted, 6, 2, y), 255);
}

TEST(Rasterizer, ShapeOffThePageCoversNothing) {
  EXPECT_EQ(totalCoverage(rasterize(rectanglePath(-20, 1, -10, 3), 6, 4)), 0);
  EXPECT_EQ(totalCoverage(rasterize(rectanglePath(10, 1, 20, 3), 6, 4)), 0);
  EXPECT_EQ(totalCoverage(rasterize(rectanglePath(1, -9, 3, -1), 6, 4)), 0);
}

TEST(Rasterizer, HugeCoordinatesAreClipped) {
  auto coverage = rasterize(rectanglePath(-1e30, -1e300, 1e30, 1e300), 5, 5);
  EXPECT_EQ(totalCoverage(coverage), 25);
  auto sliver = rasterize(polygonPath({{-1e20, 2}, {1e20, 2}, {1e20, 3}, {-1e20, 3}}), 5, 5);
  EXPECT_EQ(totalCoverage(sliver), 5);
}

TEST(Rasterizer, NonFiniteContoursAreDroppedWhole) {
  Path path = polygonPath({{0, 0}, {NAN, 3}, {4, 4}});
  path.append(polygonPath({{1, 1}, {INFINITY, 1}, {2, 2}}));
  path.append(rectanglePath(1, 1, 2, 2));
  auto coverage = rasterize(path, 5, 5);
  EXPECT_EQ(totalCoverage(coverage), 1);
  EXPECT_EQ(at(coverage, 5, 1, 1), 255);
}

TEST(Rasterizer, DegenerateShapesCoverNothing) {
  EXPECT_EQ(totalCoverage(rasterize(polygonPath({{1, 1}, {4, 4}}), 5, 5)), 0);
  EXPECT_EQ(totalCoverage(rasterize(rectanglePath(2, 2, 2, 4), 5, 5)), 0);
  Path single;
  single.moveTo({1, 1});
  EXPECT_EQ(totalCoverage(rasterize(single, 5, 5)), 0);
  EXPECT_EQ(totalCoverage(rasterize(rectanglePath(0, 0, 5, 5), 0, 0)), 0);
}

TEST(Rasterizer, TargetRectangleDoesNotChangeCoverage) {
  Path path = star();
  path.append(polygonPath({{-30, 3}, {37.3, 11.1}, {12, 39.5}}));
  auto whole = rasterize(path, 40, 40, FillRule::EvenOdd);
  for (IntRect target : {IntRect{0, 0, 40, 7}, IntRect{13, 5, 29, 33}, IntRect{31, 0, 40, 40},
                         IntRect{0, 17, 1, 18}}) {
    auto part = rasterize(path, 40, 40, FillRule::EvenOdd, true, target);
    for (int y = 0; y < 40; ++y) {
      for (int x = 0; x < 40; ++x) {
        bool inside = x >= target.x0 && x < target.x1 && y >= target.y0 && y < target.y1;
        ASSERT_EQ(at(part, 40, x, y), inside ? at(whole, 40, x, y) : 0) << x << "," << y;
      }
    }
  }
}

TEST(Rasterizer, CurvesAreFlattened) {
  // A circle of radius 10 from four cubics. Inscribed chords lose at most 2/3 of the tolerance
  // times the perimeter.
  const double k = 0.5522847498 * 10;
  Path circle;
  circle.moveTo({30, 20});
  circle.cubicTo({30, 20 + k}, {20 + k, 30}, {20, 30});
  circle.cubicTo({20 - k, 30}, {10, 20 + k}, {10, 20});
  circle.cubicTo({10, 20 - k}, {20 - k, 10}, {20, 10});
  circle.cubicTo({20 + k, 10}, {30, 20 - k}, {30, 20});
  circle.close();
  double area = totalCoverage(rasterize(circle, 40, 40));
  EXPECT_LE(area, M_PI * 100 + 0.1);
  EXPECT_GE(area, M_PI * 100 - 2 * M_PI * 10 * kCurveTolerance * 2 / 3);
}

TEST(Rasterizer, AliasedCoverageIsAllOrNothing) {
  auto coverage = rasterize(star(), 40, 40, FillRule::NonZero, false);
  for (int c : coverage) EXPECT_TRUE(c == 0 || c == 255);
  EXPECT_NEAR(totalCoverage(coverage), totalCoverage(rasterize(star(), 40, 40)), 15);
}

TEST(Rasterizer, LargeShapeSpansSeveralChunks) {
  // 3000 px wide, so a chunk holds fewer rows than the shape.
  Path path = polygonPath({{0, 0}, {3000, 100}, {0, 200}});
  auto coverage = rasterize(path, 3000, 200);
  EXPECT_NEAR(totalCoverage(coverage), 3000.0 * 200 / 2, 1.0);
}

}  // namespace
}  // namespace sinew::raster
