#include "graphics/flatten.h"

#include <cmath>
#include <limits>
#include <random>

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

// What raster/ and skeletal/ pass: the cap is the caller's.
constexpr int kFillCap = 4096;

TEST(FlattenCubic, ChordsStayWithinToleranceOnRandomCubics) {
  std::mt19937 random(20261217);
  std::uniform_real_distribution<double> coordinate(-500, 500);
  for (int trial = 0; trial < 200; ++trial) {
    Point c[4];
    for (Point& p : c) p = {coordinate(random), coordinate(random)};
    for (double tolerance : {2.0, 0.1, 0.003}) {
      std::vector<Point> points{c[0]};
      flattenCubic(c[0], c[1], c[2], c[3], tolerance, points, 0, kFillCap);
      int n = static_cast<int>(points.size()) - 1;
      ASSERT_LT(n, kFillCap) << "the cap would void the tolerance";
      double worst = 0;
      for (int i = 0; i < n; ++i)
        for (int k = 0; k <= 16; ++k) {
          Point p = cubicPoint(c[0], c[1], c[2], c[3], (i + k / 16.0) / n);
          worst = std::fmax(worst, distanceToSegment(p, points[i], points[i + 1]));
        }
      EXPECT_LE(worst, tolerance) << "trial " << trial;
    }
  }
}

TEST(FlattenCubic, PointsAreTheBernsteinPolynomialExactly) {
  // The rasterizer's renders depend on these very bits: b0 p0 + b1 p1 + b2 p2 + b3 p3, left to right.
  Point p0{0.1, 0.7}, p1{33.3, -12.9}, p2{-7.77, 101.01}, p3{50.5, 3.25};
  std::vector<Point> points;
  flattenCubic(p0, p1, p2, p3, 0.1, points, 0, kFillCap);
  int n = static_cast<int>(points.size());
  ASSERT_GT(n, 4);
  for (int i = 1; i < n; ++i) {
    double t = static_cast<double>(i) / n, s = 1 - t;
    double b0 = s * s * s, b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = t * t * t;
    EXPECT_EQ(points[i - 1].x, b0 * p0.x + b1 * p1.x + b2 * p2.x + b3 * p3.x);
    EXPECT_EQ(points[i - 1].y, b0 * p0.y + b1 * p1.y + b2 * p2.y + b3 * p3.y);
  }
  EXPECT_EQ(points.back(), p3);
}

TEST(FlattenCubic, TheCallersCapIsRespected) {
  Point p0{0, 0}, p1{1e12, 0}, p2{-1e12, 0}, p3{0, 0};
  EXPECT_EQ(cubicSegmentCount(p0, p1, p2, p3, 0.2, 0, kFillCap), kFillCap);
  EXPECT_EQ(cubicSegmentCount(p0, p1, p2, p3, 0.2), kMaxSegmentsPerCurve);
  EXPECT_EQ(cubicSegmentCount(p0, p1, p2, p3, 0.2, 0, 1), 1);
  std::vector<Point> points;
  flattenCubic(p0, p1, p2, p3, 0.2, points, 0, kFillCap);
  EXPECT_EQ(points.size(), static_cast<size_t>(kFillCap));
  EXPECT_EQ(points.back(), p3);
  // The offset criterion is capped too.
  EXPECT_EQ(cubicSegmentCount({0, 0}, {0, 1}, {1, 1}, {1, 0}, 1, 1e9, 16), 16);
  EXPECT_LE(cubicSegmentCount({0, 0}, {0, 1}, {1, 1}, {1, 0}, 1), 2);
}

TEST(FlattenCubic, NonFiniteCurvesAreOneChordAndBadTolerancesTheFinest) {
  double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Point> points;
  flattenCubic({0, 0}, {nan, 0}, {0, 0}, {5, 5}, 0.2, points, 0, kFillCap);
  EXPECT_EQ(points, (std::vector<Point>{{5, 5}}));
  EXPECT_EQ(cubicSegmentCount({0, 0}, {1e308, 0}, {-1e308, 0}, {0, 0}, 0.2, 0, kFillCap), 1);
  EXPECT_EQ(cubicSegmentCount({0, 0}, {0, 0}, {0, 0}, {0, nan}, 0.2, 0, kFillCap), 1);
  for (double tolerance : {nan, 0.0, -1.0})
    EXPECT_EQ(cubicSegmentCount({0, 0}, {0, 100}, {100, 100}, {100, 0}, tolerance, 0, kFillCap), kFillCap);
}

TEST(FlattenCubic, StraightCurveIsOneChord) {
  std::vector<Point> points;
  flattenCubic({0, 0}, {1, 1}, {2, 2}, {3, 3}, 0.2, points, 0, kFillCap);
  EXPECT_EQ(points, (std::vector<Point>{{3, 3}}));
}

TEST(Flatten, PathFlattenersRaiseTinyAndBadTolerancesToTheFloor) {
  Path path;
  path.moveTo({0, 0});
  path.cubicTo({0, 1}, {1, 1}, {1, 0});
  size_t atFloor = flattenPath(path, kMinFlatteningTolerance).verbs().size();
  EXPECT_GT(atFloor, 100u);
  EXPECT_LT(atFloor, static_cast<size_t>(kMaxSegmentsPerCurve));
  for (double tolerance : {1e-12, 0.0, -3.0, std::nan("")})
    EXPECT_EQ(flattenPath(path, tolerance).verbs().size(), atFloor);
}

}  // namespace
}  // namespace sinew::graphics
