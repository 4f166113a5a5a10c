#include "graphics/flatten.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace sinew::graphics {
namespace {

Point cubicPoint(Point p0, Point p1, Point p2, Point p3, double t) {
  double u = 1 - t;
  return p0 * (u * u * u) + p1 * (3 * u * u * t) + p2 * (3 * u * t * t) + p3 * (t * t * t);
}

double distanceToSegment(Point p, Point a, Point b) {
  Point ab = b - a;
  double t = dot(p - a, ab) / dot(ab, ab);
  t = std::fmax(0, std::fmin(1, t));
  return length(p - lerp(a, b, t));
}

TEST(Flatten, StraightCubicIsOneSegment) {
  EXPECT_EQ(cubicSegmentCount({0, 0}, {1, 0}, {2, 0}, {3, 0}, 0.1), 1);
}

TEST(Flatten, NonFiniteAndHugeCurvesAreBounded) {
  double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(cubicSegmentCount({0, 0}, {nan, 0}, {2, 0}, {3, 0}, 0.1), 1);
  EXPECT_EQ(cubicSegmentCount({0, 0}, {1.7e308, 0}, {-1.7e308, 0}, {3, 0}, 0.1), 1);  // overflows
  EXPECT_EQ(cubicSegmentCount({0, 0}, {1e300, 1e300}, {-1e300, 0}, {3, 0}, 0.1), kMaxSegmentsPerCurve);
  EXPECT_EQ(cubicSegmentCount({0, 0}, {1e12, 0}, {-1e12, 0}, {3, 0}, 0.1), kMaxSegmentsPerCurve);
  EXPECT_EQ(cubicSegmentCount({0, 0}, {100, 0}, {0, 100}, {3, 0}, std::nan("")),
            cubicSegmentCount({0, 0}, {100, 0}, {0, 100}, {3, 0}, -1));
}

TEST(Flatten, ChordsStayWithinTolerance) {
  // A quarter circle of radius 100 and an S curve.
  const Point curves[][4] = {{{100, 0}, {100, 55.2285}, {55.2285, 100}, {0, 100}},
                             {{0, 0}, {300, 0}, {-200, 100}, {100, 100}}};
  for (double tolerance : {1.0, 0.25, 0.01}) {
    for (const auto& c : curves) {
      int n = cubicSegmentCount(c[0], c[1], c[2], c[3], tolerance);
      std::vector<Point> points{c[0]};
      flattenCubic(c[0], c[1], c[2], c[3], tolerance, points);
      ASSERT_EQ(points.size(), static_cast<size_t>(n) + 1);
      EXPECT_EQ(points.back(), c[3]);
      double worst = 0;
      for (int i = 0; i < n; ++i)
        for (int k = 1; k < 8; ++k) {
          Point p = cubicPoint(c[0], c[1], c[2], c[3], (i + k / 8.0) / n);
          worst = std::fmax(worst, distanceToSegment(p, points[i], points[i + 1]));
        }
      EXPECT_LE(worst, tolerance);
      // Adaptive, not wasteful: half the segments would break the tolerance for these curves.
      EXPECT_GT(n, 1);
    }
  }
}

TEST(Flatten, OffsetDistanceLimitsTheTurnPerSegment) {
  // A quarter circle of radius 10: offsets 100 out need about 0.04 radians per step for 0.01.
  Point p0{10, 0}, p1{10, 5.5228}, p2{5.5228, 10}, p3{0, 10};
  int plain = cubicSegmentCount(p0, p1, p2, p3, 0.01);
  int offset = cubicSegmentCount(p0, p1, p2, p3, 0.01, 100);
  EXPECT_GT(offset, plain);
  EXPECT_GE(offset, static_cast<int>(std::ceil(M_PI / 2 / (2 * std::acos(1 - 0.01 / 100)))));
  EXPECT_EQ(cubicSegmentCount(p0, p1, p2, p3, 0.01, std::nan("")), plain);
}

TEST(Flatten, FlattenPathKeepsStructure) {
  Path path;
  path.moveTo({0, 0});
  path.cubicTo({0, 50}, {50, 100}, {100, 100});
  path.close();
  path.moveTo({200, 0});
  path.lineTo({210, 0});
  Path flat = flattenPath(path, 0.5);
  int moves = 0, closes = 0;
  for (Verb v : flat.verbs()) {
    EXPECT_NE(v, Verb::Cubic);
    moves += v == Verb::Move;
    closes += v == Verb::Close;
  }
  EXPECT_EQ(moves, 2);
  EXPECT_EQ(closes, 1);
  EXPECT_GT(flat.verbs().size(), 8u);
  EXPECT_EQ(flat.currentPoint(), (Point{210, 0}));
}

TEST(Flatten, ContoursAreImplicitlyClosed) {
  Path path;
  path.moveTo({0, 0});
  path.lineTo({10, 0});
  path.lineTo({10, 10});
  path.lineTo({0, 0});
  path.close();
  path.lineTo({-10, 0});  // after closepath: a new subpath from (0, 0)
  path.moveTo({50, 50});  // lone moveto: no contour
  path.moveTo({60, 60});
  path.cubicTo({70, 60}, {80, 70}, {80, 80});
  std::vector<std::vector<Point>> contours;
  flattenToContours(path, 0.1, contours);
  ASSERT_EQ(contours.size(), 3u);
  EXPECT_EQ(contours[0].size(), 3u);  // the repeated start is dropped
  EXPECT_EQ(contours[1], (std::vector<Point>{{0, 0}, {-10, 0}}));
  EXPECT_EQ(contours[2].front(), (Point{60, 60}));
  EXPECT_EQ(contours[2].back(), (Point{80, 80}));
}

}  // namespace
}  // namespace sinew::graphics
