#include "vector/far_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vector/tests/test_pages.h"

namespace sinew::vector {
namespace {

using graphics::Path;
using graphics::Point;
using graphics::Verb;

// Winding number of `p` for a path of lines (subpaths closed implicitly).
int winding(const Path& path, Point p) {
  int total = 0;
  Point start{}, current{};
  auto edge = [&](Point a, Point b) {
    if (a.y <= p.y && b.y > p.y && graphics::cross(b - a, p - a) > 0) ++total;
    if (a.y > p.y && b.y <= p.y && graphics::cross(b - a, p - a) < 0) --total;
  };
  graphics::forEachSegment(path, [&](Verb verb, const Point* q) {
    switch (verb) {
      case Verb::Move: edge(current, start); start = current = q[0]; break;
      case Verb::Line: edge(current, q[0]); current = q[0]; break;
      case Verb::Cubic: edge(current, q[2]); current = q[2]; break;
      case Verb::Close: edge(current, start); current = start; break;
    }
  });
  edge(current, start);
  return total;
}

const Box kBox{-100, -100, 200, 200};

TEST(FarGeometry, FarBoxIsThePageGrownByFourPages) {
  const Box box = farBox(testing::blankPage(100, 80));
  EXPECT_EQ(box.minX, -400);
  EXPECT_EQ(box.maxX, 500);
  EXPECT_EQ(box.maxY, 480);
}

TEST(FarGeometry, PathsInsideAreLeftAlone) {
  const Path path = testing::circle({50, 50}, 40);
  EXPECT_FALSE(reachesOutside(path, kBox));
  bool sawOriginal = false;
  withPathInBox(path, kBox, [&](const Path& p) { sawOriginal = &p == &path; });
  EXPECT_TRUE(sawOriginal);
}

TEST(FarGeometry, ClippingKeepsWindingInsideTheBoxForBothDirections) {
  // Two overlapping far-reaching triangles, one of them reversed, and a small square.
  Path path;
  path.moveTo({0, 0});
  path.lineTo({1e300, 0});
  path.lineTo({0, 1e300});
  path.close();
  path.moveTo({50, 50});
  path.lineTo({50, -1e12});
  path.lineTo({-1e12, 50});
  path.close();
  path.append(testing::rectangle(10, 10, 20, 20));
  ASSERT_TRUE(reachesOutside(path, kBox));
  const Path clipped = clippedToBox(path, kBox);
  EXPECT_FALSE(reachesOutside(clipped, kBox));
  for (Point p : {Point{5, 5}, Point{15, 15}, Point{40, 40}, Point{60, 60}, Point{-50, 20}, Point{150, 150},
                  Point{190, 1}, Point{1, 190}, Point{-90, -90}, Point{30, -90}}) {
    EXPECT_EQ(winding(clipped, p), winding(path, p)) << p.x << "," << p.y;
  }
}

TEST(FarGeometry, CurvesInsideStayCurvesAndFarOnesAreResolved) {
  Path path = testing::circle({50, 50}, 30);
  path.moveTo({0, 0});
  path.cubicTo({1e9, 0}, {1e9, 1e9}, {0, 150});
  path.close();
  const Path clipped = clippedToBox(path, kBox);
  size_t cubics = 0;
  for (Verb v : clipped.verbs()) cubics += v == Verb::Cubic;
  EXPECT_GE(cubics, 4u);
  EXPECT_LT(clipped.verbs().size(), 2000u);
  EXPECT_FALSE(reachesOutside(clipped, kBox));
  // The far curve's region includes the whole strip right of x = 0 between y = 0 and 150.
  EXPECT_EQ(winding(clipped, {190, 100}), 1);
  EXPECT_EQ(winding(clipped, {-10, 100}), 0);
}

TEST(FarGeometry, PathsEntirelyOutsideVanish) {
  const Path far = testing::rectangle(1e7, 1e7, 2e7, 2e7);
  const Path clipped = clippedToBox(far, kBox);
  for (Verb v : clipped.verbs()) EXPECT_NE(v, Verb::Cubic);
  EXPECT_EQ(winding(clipped, {0, 0}), 0);
}

}  // namespace
}  // namespace sinew::vector
