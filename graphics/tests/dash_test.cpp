#include "graphics/dash.h"

#include <gtest/gtest.h>

namespace sinew::graphics {
namespace {

Polyline line(std::vector<Point> points, bool closed = false) {
  Polyline out;
  for (Point p : points) out.vertices.push_back({p, false});
  out.closed = closed;
  return out;
}

std::vector<Polyline> dash(const Polyline& l, DashPattern pattern) {
  std::vector<Polyline> dashes;
  size_t budget = 1000;
  dashPolyline(l, pattern, dashes, budget);
  return dashes;
}

void expectDash(const Polyline& d, std::vector<Point> points) {
  ASSERT_EQ(d.vertices.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(d.vertices[i].point.x, points[i].x, 1e-9) << i;
    EXPECT_NEAR(d.vertices[i].point.y, points[i].y, 1e-9) << i;
  }
  EXPECT_FALSE(d.closed);
}

TEST(Dash, ValidPatterns) {
  EXPECT_TRUE(isDashingPattern({{3, 0}, 0}));
  EXPECT_FALSE(isDashingPattern({{}, 0}));
  EXPECT_FALSE(isDashingPattern({{0, 0}, 0}));
  EXPECT_FALSE(isDashingPattern({{3, -1}, 0}));
  EXPECT_FALSE(isDashingPattern({{3, 1}, std::nan("")}));
}

TEST(Dash, InvalidPatternsLeaveTheLineSolid) {
  Polyline l = line({{0, 0}, {100, 0}});
  for (DashPattern bad : {DashPattern{{}, 0}, DashPattern{{0, 0}, 0}, DashPattern{{-1, 2}, 0}}) {
    auto dashes = dash(l, bad);
    ASSERT_EQ(dashes.size(), 1u);
    expectDash(dashes[0], {{0, 0}, {100, 0}});
  }
}

TEST(Dash, OffsetStartsInsideThePattern) {
  // Ghostscript 10: 0 0 moveto 100 0 lineto [30 20] 45 setdash strokepath -> dashes 5..35, 55..85
  auto dashes = dash(line({{0, 0}, {100, 0}}), {{30, 20}, 45});
  ASSERT_EQ(dashes.size(), 2u);
  expectDash(dashes[0], {{5, 0}, {35, 0}});
  expectDash(dashes[1], {{55, 0}, {85, 0}});
}

TEST(Dash, OddCountSwapsRoles) {
  // Ghostscript 10: [10] 5 setdash on a 100-long line -> 0..5, 15..25, ..., 95..100
  auto dashes = dash(line({{0, 0}, {100, 0}}), {{10}, 5});
  ASSERT_EQ(dashes.size(), 6u);
  expectDash(dashes[0], {{0, 0}, {5, 0}});
  expectDash(dashes[1], {{15, 0}, {25, 0}});
  expectDash(dashes[5], {{95, 0}, {100, 0}});
}

TEST(Dash, NegativeOffsetWrapsAround) {
  auto dashes = dash(line({{0, 0}, {100, 0}}), {{30, 20}, -5});  // same phase as 45
  ASSERT_EQ(dashes.size(), 2u);
  expectDash(dashes[0], {{5, 0}, {35, 0}});
}

TEST(Dash, DashesFollowCorners) {
  auto dashes = dash(line({{0, 0}, {10, 0}, {10, 10}}), {{15, 100}, 0});
  ASSERT_EQ(dashes.size(), 1u);
  expectDash(dashes[0], {{0, 0}, {10, 0}, {10, 5}});
}

TEST(Dash, ZeroLengthDashesKeepTheirDirection) {
  auto dashes = dash(line({{0, 0}, {100, 100}}), {{0, 50}, 0});
  ASSERT_EQ(dashes.size(), 3u);  // at arc length 0, 50 and 100
  expectDash(dashes[1], {{50 / std::sqrt(2.0), 50 / std::sqrt(2.0)}});
  EXPECT_NEAR(dashes[1].direction.y / dashes[1].direction.x, 1, 1e-12);
}

TEST(Dash, ClosedSubpathJoinsLastDashToFirst) {
  // Ghostscript 10: 0 0 moveto 40 0 lineto 40 40 lineto 0 40 lineto closepath [30 20] 10 setdash
  // strokepath -> dashes 40..70 and 90..120 along the perimeter, and 140..160 joined (with a
  // miter at 0 0) to 0..20.
  auto dashes = dash(line({{0, 0}, {40, 0}, {40, 40}, {0, 40}}, true), {{30, 20}, 10});
  ASSERT_EQ(dashes.size(), 3u);
  expectDash(dashes[0], {{0, 20}, {0, 0}, {20, 0}});
  expectDash(dashes[1], {{40, 0}, {40, 30}});
  expectDash(dashes[2], {{30, 40}, {0, 40}});
}

TEST(Dash, PatternLongerThanAClosedSubpathLeavesItClosed) {
  auto dashes = dash(line({{0, 0}, {40, 0}, {40, 40}}, true), {{1000, 10}, 0});
  ASSERT_EQ(dashes.size(), 1u);
  EXPECT_TRUE(dashes[0].closed);
  EXPECT_EQ(dashes[0].vertices.size(), 3u);
}

TEST(Dash, BudgetStopsRunawayPatterns) {
  std::vector<Polyline> dashes;
  size_t budget = 100;
  dashPolyline(line({{0, 0}, {1e12, 0}}), {{1e-3, 1e-3}, 0}, dashes, budget);
  EXPECT_EQ(budget, 0u);
  EXPECT_LE(dashes.size(), 51u);
}

TEST(Dash, DegenerateSubpathIsADotWhenOn) {
  Polyline dot = line({{5, 5}});
  EXPECT_EQ(dash(dot, {{10, 10}, 0}).size(), 1u);
  EXPECT_EQ(dash(dot, {{10, 10}, 15}).size(), 0u);
}

}  // namespace
}  // namespace sinew::graphics
