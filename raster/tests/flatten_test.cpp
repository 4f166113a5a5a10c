#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "raster/internal_flatten.h"

namespace sinew::raster::internal {
namespace {

using graphics::Point;

// Distance from p to the segment ab.
double distanceToSegment(Point p, Point a, Point b) {
  Point ab = b - a;
  double len2 = graphics::dot(ab, ab);
  double t = len2 > 0 ? std::clamp(graphics::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return graphics::length(p - (a + ab * t));
}

TEST(FlattenCubic, ChordsStayWithinToleranceOfTheCurve) {
  Point p0{0, 0}, p1{0, 100}, p2{100, 100}, p3{100, 0};
  std::vector<Point> points{p0};
  flattenCubic(p0, p1, p2, p3, 0.2, [&](Point q) { points.push_back(q); });
  ASSERT_GT(points.size(), 4u);
  EXPECT_EQ(points.back(), p3);
  for (int i = 0; i <= 1000; ++i) {
    double t = i / 1000.0, s = 1 - t;
    Point c = p0 * (s * s * s) + p1 * (3 * s * s * t) + p2 * (3 * s * t * t) + p3 * (t * t * t);
    double best = 1e9;
    for (size_t k = 0; k + 1 < points.size(); ++k) {
      best = std::min(best, distanceToSegment(c, points[k], points[k + 1]));
    }
    EXPECT_LE(best, 0.2) << "t = " << t;
  }
}

TEST(FlattenCubic, StraightCurveIsOneChord) {
  int calls = 0;
  flattenCubic({0, 0}, {1, 1}, {2, 2}, {3, 3}, 0.2, [&](Point) { ++calls; });
  EXPECT_EQ(calls, 1);
}

TEST(FlattenCubic, HugeOrNonFiniteCurvesAreBounded) {
  EXPECT_EQ(cubicFlatteningSteps({0, 0}, {1e308, 0}, {-1e308, 0}, {0, 0}, 0.2), 1);
  EXPECT_EQ(cubicFlatteningSteps({0, 0}, {NAN, 0}, {0, 0}, {0, 0}, 0.2), 1);
  EXPECT_EQ(cubicFlatteningSteps({0, 0}, {1e12, 0}, {-1e12, 0}, {0, 0}, 0.2), kMaxCubicSteps);
}

}  // namespace
}  // namespace sinew::raster::internal
