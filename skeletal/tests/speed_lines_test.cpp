#include "skeletal/speed_lines.h"

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace sinew::skeletal {
namespace {

using graphics::Matrix;

std::vector<Matrix> movingRight() {
  return {Matrix::translation(0, 0), Matrix::translation(50, 0), Matrix::translation(100, 0)};
}

TEST(SpeedLines, StartOnTheTrailingEdgeAndRunBackToTheOldestPosition) {
  Path square = testing::rectanglePath({0, 0}, {10, 10});
  SpeedLineOptions options;
  options.spacing = 2;
  auto lines = speedLines(square, movingRight(), options);
  ASSERT_EQ(lines.size(), 5u);
  std::vector<double> ys;
  for (const SpeedLine& l : lines) {
    EXPECT_NEAR(l.base.x, 100, 1e-9);  // the left edge, at the newest configuration
    ys.push_back(l.base.y);
    EXPECT_NEAR(l.trail.currentPoint().x, 0, 1e-6);
    EXPECT_NEAR(l.trail.currentPoint().y, l.base.y, 1e-6);
    EXPECT_FALSE(l.triangle.empty());
  }
  std::sort(ys.begin(), ys.end());
  EXPECT_EQ(ys, (std::vector<double>{1, 3, 5, 7, 9}));
}

TEST(SpeedLines, LengthIsAFractionOfTheWayBack) {
  SpeedLineOptions options;
  options.spacing = 5;
  options.length = 0.5;
  auto lines = speedLines(testing::rectanglePath({0, 0}, {10, 10}), movingRight(), options);
  ASSERT_FALSE(lines.empty());
  EXPECT_NEAR(lines[0].trail.currentPoint().x, 50, 0.5);
}

TEST(SpeedLines, BasesAreSpacedAcrossTheMotionOnASlantedEdge) {
  // A trapezoid whose trailing edge runs at 45 degrees from (10,10) to (0,0).
  Path trapezoid = testing::polyline({{0, 0}, {20, 0}, {20, 10}, {10, 10}}, true);
  SpeedLineOptions options;
  options.spacing = 2;
  auto lines = speedLines(trapezoid, movingRight(), options);  // 10 across the motion
  ASSERT_EQ(lines.size(), 5u);
  for (const SpeedLine& l : lines) EXPECT_NEAR(l.base.x - 100, l.base.y, 1e-9);
}

TEST(SpeedLines, SeedMakesJitterRepeatable) {
  SpeedLineOptions options;
  options.spacing = 1;
  options.jitter = 1;
  options.seed = 7;
  Path square = testing::rectanglePath({0, 0}, {10, 10});
  auto a = speedLines(square, movingRight(), options);
  auto b = speedLines(square, movingRight(), options);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].trail.points(), b[i].trail.points());
  options.seed = 8;
  auto c = speedLines(square, movingRight(), options);
  bool different = c.size() != a.size();
  for (size_t i = 0; !different && i < a.size(); ++i) different = !(a[i].base == c[i].base);
  EXPECT_TRUE(different);
}

TEST(SpeedLines, NoMotionOrOneConfigurationGivesNothing) {
  Path square = testing::rectanglePath({0, 0}, {10, 10});
  EXPECT_TRUE(speedLines(square, {Matrix{}}, {}).empty());
  EXPECT_TRUE(speedLines(square, {Matrix{}, Matrix{}}, {}).empty());
  SpeedLineOptions zero;
  zero.spacing = 0;
  EXPECT_TRUE(speedLines(square, movingRight(), zero).empty());
}

TEST(SpeedLines, StopWhenTheBudgetRunsOut) {
  Path square = testing::rectanglePath({0, 0}, {10, 10});
  SpeedLineOptions options;
  options.spacing = 0.01;  // a thousand lines wanted
  Budget budget;
  // Room for three: each two cubics of trail, 5 more, and two tapered sides of 16 per cubic.
  budget.maxSegments = 3 * (2 + 5 + 2 * 16 * 2);
  auto lines = speedLines({square}, movingRight(), options, budget);
  EXPECT_EQ(lines.size(), 3u);
  EXPECT_TRUE(budget.spent());
}

TEST(SpeedLines, StopAtTheDeadline) {
  Path square = testing::rectanglePath({0, 0}, {10, 10});
  SpeedLineOptions options;
  options.spacing = 1e-4;
  Budget budget;
  budget.deadline = std::chrono::steady_clock::now();  // already past
  auto lines = speedLines({square}, movingRight(), options, budget);
  EXPECT_TRUE(budget.outOfTime);
  EXPECT_LT(lines.size(), 4096u);  // the deadline is polled every 4096 units
}

// D6: each line knows the part it starts from, and bends with the trajectory.
TEST(SpeedLines, EachLineStartsFromOnePartAndFollowsTheTrajectory) {
  std::vector<Path> parts{testing::rectanglePath({0, 5}, {10, 10}),
                          testing::rectanglePath({0, 0}, {10, 5})};
  std::vector<Matrix> bend{Matrix::translation(0, 0), Matrix::translation(50, -50),
                           Matrix::translation(100, 0)};
  SpeedLineOptions options;
  options.spacing = 1;
  Budget budget;
  auto lines = speedLines(parts, bend, options, budget);
  ASSERT_FALSE(lines.empty());
  bool seen[2] = {false, false};
  for (const SpeedLine& l : lines) {
    ASSERT_LT(l.part, 2u);
    seen[l.part] = true;
    Point min, max;
    ASSERT_TRUE(l.triangle.bounds(min, max));
    EXPECT_LT(min.y, l.base.y - 40);  // dips through the middle position, 50 below
  }
  EXPECT_TRUE(seen[0] && seen[1]);
}

TEST(CatmullRomPath, PassesThroughItsPoints) {
  Path p = catmullRomPath({{0, 0}, {10, 5}, {20, 0}});
  ASSERT_EQ(p.points().size(), 7u);
  EXPECT_EQ(p.points()[3], (Point{10, 5}));
  EXPECT_EQ(p.points()[6], (Point{20, 0}));
  // The tangent at the middle point is parallel to the chord of its neighbours.
  EXPECT_NEAR(p.points()[4].y, 5, 1e-12);
}

}  // namespace
}  // namespace sinew::skeletal
