#include <gtest/gtest.h>

#include <vector>

#include "graphics/path.h"

namespace sinew::graphics {
namespace {

std::vector<Segment> segments(const Path& path) {
  std::vector<Segment> out;
  for (const Segment& s : segmentsOf(path)) out.push_back(s);
  return out;
}

TEST(SegmentWalk, EverySegmentStartsWhereThePreviousEnded) {
  Path path;
  path.moveTo({1, 2});
  path.lineTo({3, 4});
  path.cubicTo({5, 6}, {7, 8}, {9, 10});
  path.lineTo({11, 12});
  std::vector<Segment> s = segments(path);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].verb, Verb::Move);
  EXPECT_EQ(s[0].end(), (Point{1, 2}));
  EXPECT_EQ(s[1].start, (Point{1, 2}));
  EXPECT_EQ(s[1].end(), (Point{3, 4}));
  EXPECT_EQ(s[2].verb, Verb::Cubic);
  EXPECT_EQ(s[2].start, (Point{3, 4}));
  EXPECT_EQ(s[2].points[0], (Point{5, 6}));
  EXPECT_EQ(s[2].points[1], (Point{7, 8}));
  EXPECT_EQ(s[2].end(), (Point{9, 10}));
  EXPECT_EQ(s[3].start, (Point{9, 10}));
  for (const Segment& segment : s) EXPECT_EQ(segment.subpathStart, (Point{1, 2}));
}

TEST(SegmentWalk, ClosepathReturnsToTheSubpathStartAndLaterSegmentsBeginThere) {
  Path path;
  path.moveTo({0, 0});
  path.lineTo({10, 0});
  path.lineTo({10, 10});
  path.close();
  path.lineTo({-5, 5});  // a new subpath from (0, 0)
  path.close();
  std::vector<Segment> s = segments(path);
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[3].verb, Verb::Close);
  EXPECT_EQ(s[3].start, (Point{10, 10}));
  EXPECT_EQ(s[3].end(), (Point{0, 0}));
  EXPECT_EQ(s[4].start, (Point{0, 0}));
  EXPECT_EQ(s[4].subpathStart, (Point{0, 0}));
  EXPECT_EQ(s[5].start, (Point{-5, 5}));
  EXPECT_EQ(s[5].end(), (Point{0, 0}));
}

TEST(SegmentWalk, AMovetoStartsTheNextSubpathAtItsOwnPoint) {
  Path path;
  path.moveTo({0, 0});
  path.lineTo({1, 0});
  path.moveTo({5, 5});  // lone: nothing follows it
  std::vector<Segment> s = segments(path);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[2].start, (Point{1, 0}));
  EXPECT_EQ(s[2].subpathStart, (Point{5, 5}));
  EXPECT_EQ(s[2].end(), (Point{5, 5}));

  Path closedMove;  // m A h: the close goes from A back to A
  closedMove.moveTo({3, 3});
  closedMove.close();
  s = segments(closedMove);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].start, (Point{3, 3}));
  EXPECT_EQ(s[1].end(), (Point{3, 3}));
}

TEST(SegmentWalk, OnlyTheFirstElementHasNoCurrentPoint) {
  Path path;  // built by hand: it begins with a segment, which then starts at the origin
  path.lineTo({4, 0});
  path.lineTo({4, 4});
  path.close();
  std::vector<Segment> s = segments(path);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_FALSE(s[0].hasCurrentPoint);
  EXPECT_EQ(s[0].start, (Point{0, 0}));
  EXPECT_EQ(s[0].subpathStart, (Point{0, 0}));
  EXPECT_TRUE(s[1].hasCurrentPoint);
  EXPECT_TRUE(s[2].hasCurrentPoint);
  EXPECT_EQ(s[2].end(), (Point{0, 0}));
}

TEST(SegmentWalk, EmptyPathHasNoSegments) {
  Path path;
  EXPECT_TRUE(segments(path).empty());
}

TEST(SegmentWalk, ForEachSegmentVisitsTheSameElements) {
  Path path;
  path.moveTo({0, 0});
  path.cubicTo({1, 1}, {2, 1}, {3, 0});
  path.close();
  path.moveTo({7, 7});
  path.lineTo({8, 8});
  std::vector<Segment> expected = segments(path);
  size_t i = 0;
  forEachSegment(path, [&](Verb verb, const Point* points) {
    ASSERT_LT(i, expected.size());
    EXPECT_EQ(verb, expected[i].verb);
    EXPECT_EQ(points, expected[i].points);
    ++i;
  });
  EXPECT_EQ(i, expected.size());
  EXPECT_EQ(expected.back().points + pointCount(Verb::Line), path.points().data() + path.points().size());
}

}  // namespace
}  // namespace sinew::graphics
