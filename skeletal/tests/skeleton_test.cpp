#include "skeletal/skeleton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/test_support.h"

namespace sinew::skeletal {
namespace {

using testing::polyline;

void expectNear(Point actual, Point expected, double tolerance = 1e-9) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
}

// A quarter circle of radius 100 round the origin, counter-clockwise from (100, 0), as one cubic.
Path quarterCircle() {
  constexpr double kHandle = 100 * 0.5522847498;
  Path arc;
  arc.moveTo({100, 0});
  arc.cubicTo({100, kHandle}, {kHandle, 100}, {0, 100});
  return arc;
}

TEST(Skeleton, StraightLineMapsArcLengthAndOffset) {
  auto skeletons = Skeleton::fromPath(polyline({{10, 20}, {110, 20}}), {});
  ASSERT_EQ(skeletons.size(), 1u);
  EXPECT_DOUBLE_EQ(skeletons[0].length(), 100);
  expectNear(skeletons[0].map(25, 3), {35, 23});
  expectNear(skeletons[0].map(25, -3), {35, 17});
}

TEST(Skeleton, ExtrapolatesAlongTheEndTangents) {
  auto s = Skeleton::fromPath(polyline({{0, 0}, {100, 0}, {100, 100}}), {});
  ASSERT_EQ(s.size(), 1u);
  expectNear(s[0].map(-10, 5), {-10, 5});
  expectNear(s[0].map(210, 0), {100, 110});
}

TEST(Skeleton, CubicIsParametrisedByArcLength) {
  Path arc = quarterCircle();
  auto s = Skeleton::fromPath(arc, {});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].length(), M_PI * 50, 0.05);
  // Halfway along is the symmetric point; the normal points to the centre.
  double r = 100 / std::sqrt(2.0);
  expectNear(s[0].map(s[0].length() / 2, 0), {r, r}, 1e-6);
  expectNear(s[0].map(s[0].length() / 2, 10), {r - 10 / std::sqrt(2.0), r - 10 / std::sqrt(2.0)},
             0.05);
}

// Regression (testsuite/skeletal/curves.ps): next to a corner the tilted lateral lines of a
// curved segment ran straight off the parallel curve, and rectangle flesh painted a crescent
// outside what stroke paints.
TEST(Skeleton, FollowingParallelCurvesKeepsTheOffsetNextToACorner) {
  constexpr double kHandle = 100 * 0.5522847498;
  Path path;
  path.moveTo({100, 0});
  path.cubicTo({100, kHandle}, {kHandle, 100}, {0, 100});
  path.lineTo({0, 200});  // a right turn: the right side converges, the left makes the mitre
  SkeletonOptions options;
  options.followParallelCurves = true;
  auto s = Skeleton::fromPath(path, options);
  ASSERT_EQ(s.size(), 1u);
  double nearCorner = M_PI * 50 - 20;
  EXPECT_NEAR(graphics::length(s[0].map(nearCorner, 10)), 90, 0.05);
  EXPECT_NEAR(graphics::length(s[0].map(nearCorner, -10)), 110, 0.05);
  auto straight = Skeleton::fromPath(path, {});
  EXPECT_GT(std::fabs(graphics::length(straight[0].map(nearCorner, -10)) - 110), 0.3);
}

TEST(Skeleton, CornerSidesMeetOnTheBisector) {
  auto s = Skeleton::fromPath(polyline({{0, 0}, {100, 0}, {100, 100}}), {});
  ASSERT_EQ(s.size(), 1u);
  expectNear(s[0].map(100, 10), {90, 10});     // inner side: where the inner edges cross
  expectNear(s[0].map(100, -10), {110, -10});  // outer side: the mitre point
  EXPECT_TRUE(s[0].wedges().empty());
}

TEST(Skeleton, RoundJointKeepsNormalsOnTheOuterSideAndLeavesAWedge) {
  SkeletonOptions options;
  options.join = Join::Round;
  auto s = Skeleton::fromPath(polyline({{0, 0}, {100, 0}, {100, 100}}), options);
  ASSERT_EQ(s.size(), 1u);
  expectNear(s[0].map(100 - 1e-9, -10), {100, -10}, 1e-6);
  expectNear(s[0].map(100 + 1e-9, -10), {110, 0}, 1e-6);
  ASSERT_EQ(s[0].wedges().size(), 1u);
  EXPECT_EQ(s[0].wedges()[0].outerSide, -1);
  EXPECT_EQ(s[0].wedges()[0].shape, Join::Round);
  EXPECT_DOUBLE_EQ(s[0].wedges()[0].sigma, 100);
}

TEST(Skeleton, InnerSideOfAShortSegmentConvergesInsteadOfFolding) {
  // Two left turns 20 apart: the middle segment's end bisectors meet 10 inside.
  auto s = Skeleton::fromPath(polyline({{0, 0}, {100, 0}, {100, 20}, {0, 20}}), {});
  ASSERT_EQ(s.size(), 1u);
  expectNear(s[0].map(110, 50), {90, 10});
  expectNear(s[0].map(103, 30), {90, 10});
  EXPECT_NEAR(s[0].lateralConvergence(110, 5), 0.5, 1e-12);
  EXPECT_NEAR(s[0].lateralConvergence(110, -5), 1.5, 1e-12);

  SkeletonOptions allow;
  allow.overlap = Overlap::Allow;
  auto naive = Skeleton::fromPath(polyline({{0, 0}, {100, 0}, {100, 20}, {0, 20}}), allow);
  expectNear(naive[0].map(110, 50), {50, 10});
}

// Regression (issue 15, D3): along a zig-zag of segments shorter than the width the inner
// side's convergence squeezed the flesh to a point and left slits where stroke paints. Where the
// tilts do not fit the segment within the flesh's reach they are dropped: the side folds, and
// the corner's joint says so.
TEST(Skeleton, D3ShortSegmentsDropTheTiltsThatWouldCross) {
  Path zigzag = polyline({{0, 0}, {10, 17}, {20, 0}, {30, 17}});
  SkeletonOptions options;
  options.join = Join::Round;
  options.lateralReach = 15;
  auto s = Skeleton::fromPath(zigzag, options);
  ASSERT_EQ(s.size(), 1u);
  double first = std::hypot(10.0, 17.0);
  // Just after the first corner (a right turn) the inner, right side is the naive normal.
  Point normal = Point{17, 10} * (1 / first);
  expectNear(s[0].map(first + 1e-9, -15), Point{10, 17} - normal * 15, 1e-6);
  ASSERT_EQ(s[0].wedges().size(), 2u);
  EXPECT_TRUE(s[0].wedges()[0].innerFolds);
  EXPECT_TRUE(s[0].wedges()[0].outerCap);
  // Without a reach to fit (or with segments long enough) the inner side converges.
  options.lateralReach = 0;
  EXPECT_FALSE(Skeleton::fromPath(zigzag, options)[0].wedges()[0].innerFolds);
}

// Regression (issue 15, D4): /Allow clamped the offset at the centre of curvature as /Avoid
// does; it is the naive normal offset everywhere, past the centre too.
TEST(Skeleton, D4AllowFoldsOnCurves) {
  Path arc = quarterCircle();
  SkeletonOptions allow;
  allow.overlap = Overlap::Allow;
  auto s = Skeleton::fromPath(arc, allow);
  double beyond = -50 / std::sqrt(2.0);  // 150 toward the centre from radius 100
  expectNear(s[0].map(s[0].length() / 2, 150), {beyond, beyond}, 0.1);
  auto avoid = Skeleton::fromPath(arc, {});
  expectNear(avoid[0].map(avoid[0].length() / 2, 150), {0, 0}, 0.5);
}

TEST(Skeleton, ShearSlidesTheLateralAxisTowardTheDirectionOfTravel) {
  SkeletonOptions options;
  options.shearDegrees = 30;
  auto s = Skeleton::fromPath(polyline({{0, 0}, {100, 0}}), options);
  expectNear(s[0].map(50, 10), {55, 10 * std::cos(M_PI / 6)});
}

TEST(Skeleton, ShearOnACurveTurnsTheLateralAxisInTheFrame) {
  // A quarter circle of radius 100 round the origin, counter-clockwise: the left normal points
  // to the centre. The point at offset n lies R - n cos a along the radius from the centre and
  // n sin a along the tangent: at a fixed distance from the centre, whatever the arc length.
  Path arc = quarterCircle();
  SkeletonOptions options;
  options.shearDegrees = 30;
  auto s = Skeleton::fromPath(arc, options);
  ASSERT_EQ(s.size(), 1u);
  double c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  for (double n : {-20.0, 20.0}) {
    double radius = std::hypot(100 - n * c, n * sn);
    for (double sigma : {10.0, 40.0, 70.0}) {
      EXPECT_NEAR(graphics::length(s[0].map(sigma, n)), radius, 0.05) << sigma << " " << n;
    }
  }
  // At the start the path point is (100, 0), the normal (-1, 0), the tangent (0, 1).
  expectNear(s[0].map(0, 20), {100 - 20 * c, 20 * sn}, 1e-6);
  // The lateral lines touch the circle of radius R sin a: no offset goes past where they do.
  Point deep = s[0].map(40, 500);
  EXPECT_NEAR(graphics::length(deep), 100 * sn, 0.5);
}

TEST(Skeleton, ShearOnAPathWithCornersSlidesTheFleshAlongIt) {
  // Turning the axis in each segment's frame would tear the flesh apart at the corner; sliding
  // it along the path keeps both segments' flesh meeting on the corner's bisector.
  SkeletonOptions options;
  options.shearDegrees = 30;
  auto s = Skeleton::fromPath(polyline({{0, 0}, {100, 0}, {100, 100}}), options);
  ASSERT_EQ(s.size(), 1u);
  for (double n : {-10.0, 10.0}) {
    expectNear(s[0].map(100 - 1e-9, n), s[0].map(100 + 1e-9, n), 1e-6);
    double lead = n * std::sin(M_PI / 6);  // where the flesh reaches the corner's bisector
    expectNear(s[0].map(100 - lead - 1e-9, n), s[0].map(100 - lead + 1e-9, n), 1e-6);
  }
}

// D5: a sheared stroke along a smooth S of two cubics, and along the same S with a 1 degree kink
// where they meet. Along the first cubic, up to the corner (where the outer side jumps to the
// next normal and the joint fills the gap), the kink may move the flesh by the tilt it brings,
// n tan(0.5 degrees) at the most, not switch the whole stroke to another map (as a slide would).
TEST(Skeleton, D5ShearIsContinuousInThePath) {
  auto sCurve = [](Point secondControl) {
    Path path;
    path.moveTo({0, 0});
    path.cubicTo({50, 100}, {100, 100}, {120, 40});
    path.cubicTo(secondControl, {190, -20}, {240, 80});
    return path;
  };
  SkeletonOptions options;
  options.shearDegrees = 30;
  options.join = Join::Round;  // keeps a wedge at a corner, so the test can see it is one
  auto smooth = Skeleton::fromPath(sCurve({140, -20}), options);
  // Turned by 1 degree round the joint.
  double angle = M_PI / 180, dx = 20, dy = -60;
  Point turned{120 + dx * std::cos(angle) - dy * std::sin(angle), 40 + dx * std::sin(angle) + dy * std::cos(angle)};
  auto kinked = Skeleton::fromPath(sCurve(turned), options);
  ASSERT_EQ(smooth.size(), 1u);
  ASSERT_EQ(kinked.size(), 1u);
  ASSERT_FALSE(kinked[0].wedges().empty());  // the kink is a corner
  // The first cubic is the same in both: compare there, at the same arc lengths.
  double corner = kinked[0].wedges()[0].sigma;
  double worst = 0;
  for (double sigma = 0; sigma < corner - 0.5; sigma += 1) {
    for (double n : {-20.0, -10.0, 10.0, 20.0}) {
      worst = std::max(worst, graphics::length(smooth[0].map(sigma, n) - kinked[0].map(sigma, n)));
    }
  }
  EXPECT_LT(worst, 20 * std::tan(M_PI / 360) + 0.05);
}

// Where a corner between curves converges (its inner side), both segments' lateral lines are its
// bisector turned by the shear: the flesh is whole across the corner.
TEST(Skeleton, ShearedCornerBetweenCurvesMeetsOnTheTurnedBisector) {
  Path path;
  path.moveTo({0, 0});
  path.cubicTo({30, 40}, {70, 40}, {100, 0});
  path.cubicTo({130, 40}, {170, 40}, {200, 0});
  SkeletonOptions options;
  options.shearDegrees = 25;
  options.join = Join::Round;
  auto s = Skeleton::fromPath(path, options);
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(s[0].wedges().size(), 1u);
  double corner = s[0].wedges()[0].sigma;
  EXPECT_EQ(s[0].wedges()[0].outerSide, -1);  // a left turn: the inner side is n > 0
  for (double n : {4.0, 8.0}) {
    expectNear(s[0].map(corner - 1e-7, n), s[0].map(corner + 1e-7, n), 1e-4);
  }
}

TEST(Skeleton, RibbonKeepsOneLateralDirection) {
  SkeletonOptions options;
  options.style = StrokeStyle::Ribbon;
  auto s = Skeleton::fromPath(polyline({{0, 0}, {0, 100}, {100, 100}}), options);
  expectNear(s[0].map(50, 10), {0, 60});
  expectNear(s[0].map(150, 10), {50, 110});
  EXPECT_TRUE(s[0].wedges().empty());
}

TEST(Skeleton, ClosedSubpathGetsAJointAtTheClosingPoint) {
  Path square = polyline({{0, 0}, {100, 0}, {100, 100}, {0, 100}}, true);
  auto s = Skeleton::fromPath(square, {});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].closed());
  EXPECT_DOUBLE_EQ(s[0].length(), 400);
  expectNear(s[0].map(0, -10), {-10, -10});
  expectNear(s[0].map(400, -10), {-10, -10});
  SkeletonOptions round;
  round.join = Join::Round;
  EXPECT_EQ(Skeleton::fromPath(square, round)[0].wedges().size(), 4u);
}

TEST(Skeleton, DegenerateSubpathsAreSkipped) {
  Path p;
  EXPECT_TRUE(Skeleton::fromPath(p, {}).empty());
  p.moveTo({1, 1});
  EXPECT_TRUE(Skeleton::fromPath(p, {}).empty());
  p.lineTo({1, 1});
  p.cubicTo({1, 1}, {1, 1}, {1, 1});
  EXPECT_TRUE(Skeleton::fromPath(p, {}).empty());
  Path bad = polyline({{0, 0}, {std::numeric_limits<double>::quiet_NaN(), 0}, {5, 5}});
  EXPECT_TRUE(Skeleton::fromPath(bad, {}).empty());
  Path huge = polyline({{-1e308, 0}, {1e308, 0}});
  EXPECT_TRUE(Skeleton::fromPath(huge, {}).empty());  // its length overflows
}

TEST(Skeleton, CoincidentPointsAndUTurnsStayFinite) {
  auto s = Skeleton::fromPath(polyline({{0, 0}, {50, 0}, {50, 0}, {0, 0}, {0, 0}}), {});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].length(), 100);
  for (double sigma = -10; sigma <= 110; sigma += 0.5) {
    for (double n : {-10.0, -1.0, 0.0, 1.0, 10.0}) {
      Point p = s[0].map(sigma, n);
      EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << sigma << " " << n;
    }
  }
}

TEST(Skeleton, CuspInACubicStaysFinite) {
  Path cusp;
  cusp.moveTo({0, 0});
  cusp.cubicTo({100, 100}, {0, 100}, {100, 0});
  auto s = Skeleton::fromPath(cusp, {});
  ASSERT_EQ(s.size(), 1u);
  for (double f = 0; f <= 1; f += 0.01) {
    Point p = s[0].map(f * s[0].length(), 7);
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
  }
}

}  // namespace
}  // namespace sinew::skeletal
