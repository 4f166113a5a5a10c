#include "graphics/path_ops.h"

#include <gtest/gtest.h>

#include <cmath>

#include "graphics/measure.h"

namespace sinew::graphics {
namespace {

std::string describe(const Path& path) {
  std::string out;
  forEachSegment(path, [&](Verb v, const Point* p) {
    auto point = [&](Point q) { out += " " + std::to_string(int(q.x)) + "," + std::to_string(int(q.y)); };
    switch (v) {
      case Verb::Move: out += " m"; point(p[0]); break;
      case Verb::Line: out += " l"; point(p[0]); break;
      case Verb::Cubic: out += " c"; point(p[0]); point(p[1]); point(p[2]); break;
      case Verb::Close: out += " h"; break;
    }
  });
  return out;
}

// Expectations from Ghostscript 10.00.0: the PostScript in each comment, then reversepath and a
// pathforall that prints every element.
TEST(ReversePath, ReversesSubpathsAndTheirOrder) {
  // 0 0 moveto 10 0 lineto 10 10 lineto closepath 20 20 moveto 30 20 lineto
  // 30 30 40 40 50 30 curveto 60 60 moveto
  Path path;
  path.moveTo({0, 0});
  path.lineTo({10, 0});
  path.lineTo({10, 10});
  path.close();
  path.moveTo({20, 20});
  path.lineTo({30, 20});
  path.cubicTo({30, 30}, {40, 40}, {50, 30});
  path.moveTo({60, 60});
  EXPECT_EQ(describe(reversePath(path)), " m 50,30 c 40,40 30,30 30,20 l 20,20 m 10,10 l 10,0 l 0,0 h");
}

TEST(ReversePath, ClosedSubpathWithExplicitReturn) {
  // 0 0 moveto 10 0 lineto 10 10 lineto 0 0 lineto closepath
  Path path;
  path.moveTo({0, 0});
  path.lineTo({10, 0});
  path.lineTo({10, 10});
  path.lineTo({0, 0});
  path.close();
  Path reversed = reversePath(path);
  EXPECT_EQ(describe(reversed), " m 0,0 l 10,10 l 10,0 l 0,0 h");
  EXPECT_EQ(reversed.currentPoint(), (Point{0, 0}));
}

TEST(ReversePath, SegmentAfterClosepathAndLoneMoveto) {
  // 0 0 moveto 10 0 lineto closepath 5 5 lineto -> m 5 5 l 0 0 m 10 0 l 0 0 h, currentpoint 10 0
  Path path;
  path.moveTo({0, 0});
  path.lineTo({10, 0});
  path.close();
  path.lineTo({5, 5});
  Path reversed = reversePath(path);
  EXPECT_EQ(describe(reversed), " m 5,5 l 0,0 m 10,0 l 0,0 h");
  EXPECT_EQ(reversed.currentPoint(), (Point{10, 0}));
  // 5 5 moveto reversepath -> m 5 5
  Path lone;
  lone.moveTo({5, 5});
  EXPECT_EQ(describe(reversePath(lone)), " m 5,5");
  EXPECT_TRUE(reversePath(Path{}).empty());
}

TEST(ReversePath, TwiceIsTheOriginalForOneOpenSubpath) {
  Path path;
  path.moveTo({1, 2});
  path.cubicTo({3, 4}, {5, 6}, {7, 8});
  path.lineTo({9, 1});
  EXPECT_EQ(describe(reversePath(reversePath(path))), describe(path));
}

TEST(AppendRect, FollowsRectfillOrderThroughTheCtm) {
  Path path;
  appendRect(path, Matrix::translation(100, 200), 1, 2, 30, 40);
  EXPECT_EQ(describe(path), " m 101,202 l 131,202 l 131,242 l 101,242 h");
  Path negative;
  appendRect(negative, {}, 10, 10, -5, -5);
  EXPECT_EQ(describe(negative), " m 10,10 l 5,10 l 5,5 l 10,5 h");
}

// Keeps what lies left of x = c (normal +x, offset c) or beyond, as asked.
Path clipX(const Path& path, double c, bool keepLeft) {
  return keepLeft ? clipToHalfPlane(path, {1, 0}, c) : clipToHalfPlane(path, {-1, 0}, -c);
}

TEST(SubpathsOf, SplitsAtMovetoAndAfterClosepath) {
  // m 0,0 l 10,0 l 10,10 h l 5,5 m 20,20 c ...: the segment after h starts at 0,0.
  Path path;
  path.moveTo({0, 0});
  path.lineTo({10, 0});
  path.lineTo({10, 10});
  path.close();
  path.lineTo({5, 5});
  path.moveTo({20, 20});
  path.cubicTo({30, 30}, {40, 40}, {50, 30});
  std::vector<Path> parts = subpathsOf(path);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(describe(parts[0]), " m 0,0 l 10,0 l 10,10 h");
  EXPECT_EQ(describe(parts[1]), " m 0,0 l 5,5");
  EXPECT_EQ(describe(parts[2]), " m 20,20 c 30,30 40,40 50,30");
}

TEST(SignedArea, CountsOrientationAndCurvesExactly) {
  Path square;
  appendRect(square, Matrix{}, 0, 0, 10, 10);
  EXPECT_DOUBLE_EQ(signedArea(square), 100);
  EXPECT_DOUBLE_EQ(signedArea(reversePath(square)), -100);
  // The "D" from (0,0) over (0,30) and (30,30) to (30,0): x = 30 (3t^2 - 2t^3), y = 90 t (1-t),
  // so its area is the integral of y dx = 16200 t^2 (1-t)^2 dt = 540, wound clockwise.
  Path d;
  d.moveTo({0, 0});
  d.cubicTo({0, 30}, {30, 30}, {30, 0});
  EXPECT_NEAR(signedArea(d), -540, 1e-9);
  d.close();
  EXPECT_NEAR(signedArea(d), -540, 1e-9);
}

TEST(ClipToHalfPlane, SquareCutInTwoKeepsEachSidesArea) {
  Path square;
  appendRect(square, Matrix{}, 0, 0, 10, 10);
  EXPECT_NEAR(filledArea(clipX(square, 3, true), FillRule::NonZero, 1e-3), 30, 1e-9);
  EXPECT_NEAR(filledArea(clipX(square, 3, false), FillRule::NonZero, 1e-3), 70, 1e-9);
  EXPECT_NEAR(filledArea(clipX(square, 20, true), FillRule::NonZero, 1e-3), 100, 1e-9);
  EXPECT_TRUE(clipX(square, -1, true).empty());
}

TEST(ClipToHalfPlane, ConcaveOutlineThatLeavesAndComesBack) {
  // A U open to the top, cut below its arms' tops: both arms keep their lower parts.
  Path u;
  u.moveTo({0, 0});
  u.lineTo({30, 0});
  u.lineTo({30, 30});
  u.lineTo({20, 30});
  u.lineTo({20, 10});
  u.lineTo({10, 10});
  u.lineTo({10, 30});
  u.lineTo({0, 30});
  u.close();
  Path lower = clipToHalfPlane(u, {0, 1}, 20);
  EXPECT_NEAR(filledArea(lower, FillRule::NonZero, 1e-3), 30 * 10 + 2 * 10 * 10, 1e-9);
  EXPECT_NEAR(filledArea(lower, FillRule::EvenOdd, 1e-3), 30 * 10 + 2 * 10 * 10, 1e-9);
}

TEST(ClipToHalfPlane, CurvesAreSplitWhereTheyCross) {
  // A circle of radius 10 as four cubics, cut through its centre and at x = 5.
  Path circle;
  constexpr double k = 0.5522847498 * 10;
  circle.moveTo({10, 0});
  circle.cubicTo({10, k}, {k, 10}, {0, 10});
  circle.cubicTo({-k, 10}, {-10, k}, {-10, 0});
  circle.cubicTo({-10, -k}, {-k, -10}, {0, -10});
  circle.cubicTo({k, -10}, {10, -k}, {10, 0});
  circle.close();
  double whole = filledArea(circle, FillRule::NonZero, 1e-4);
  double left = filledArea(clipX(circle, 0, true), FillRule::NonZero, 1e-4);
  double right = filledArea(clipX(circle, 0, false), FillRule::NonZero, 1e-4);
  EXPECT_NEAR(left, whole / 2, 1e-3);
  EXPECT_NEAR(right, whole / 2, 1e-3);
  // The circular segment beyond x = 5: r^2 (theta - sin theta) / 2 with theta = 2 acos(1/2).
  double theta = 2 * std::acos(0.5);
  EXPECT_NEAR(filledArea(clipX(circle, 5, false), FillRule::NonZero, 1e-4),
              100 * (theta - std::sin(theta)) / 2, 0.05);
  Path cap = clipX(circle, 5, false);
  int cubics = 0;
  for (Verb v : cap.verbs()) cubics += v == Verb::Cubic;
  EXPECT_EQ(cubics, 2);  // the two quarter arcs that cross, each cut once; no polyline
}

TEST(ClipToHalfPlane, OpenSubpathsAreClippedAsFilled) {
  Path triangle;  // open: a fill closes it
  triangle.moveTo({0, 0});
  triangle.lineTo({10, 0});
  triangle.lineTo({0, 10});
  Path clipped = clipX(triangle, 5, true);
  EXPECT_NEAR(filledArea(clipped, FillRule::NonZero, 1e-3), 50 - 12.5, 1e-9);
  EXPECT_EQ(clipped.verbs().back(), Verb::Close);
}

}  // namespace
}  // namespace sinew::graphics
