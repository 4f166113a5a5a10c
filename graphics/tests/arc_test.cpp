// Expected numbers come from Ghostscript 10.00.0 (gs -q -dNODISPLAY), printing the path with
//   /pp { {moveto-print} {lineto-print} {curveto-print} {closepath-print} pathforall } def
// after the PostScript quoted in each test; gs keeps coordinates in 1/256 units, hence the
// tolerance of 0.01.
#include "graphics/arc.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace sinew::graphics {
namespace {

constexpr double kGsTolerance = 0.01;

// The path as "m x y", "l x y", "c x1 y1 x2 y2 x3 y3", "h" elements, numbers flattened.
struct Element {
  char verb;
  std::vector<double> numbers;
};

std::vector<Element> elements(const Path& path) {
  std::vector<Element> out;
  forEachSegment(path, [&](Verb v, const Point* p) {
    switch (v) {
      case Verb::Move: out.push_back({'m', {p[0].x, p[0].y}}); break;
      case Verb::Line: out.push_back({'l', {p[0].x, p[0].y}}); break;
      case Verb::Cubic: out.push_back({'c', {p[0].x, p[0].y, p[1].x, p[1].y, p[2].x, p[2].y}}); break;
      case Verb::Close: out.push_back({'h', {}}); break;
    }
  });
  return out;
}

void expectPath(const Path& path, const std::vector<Element>& expected) {
  std::vector<Element> actual = elements(path);
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < actual.size(); ++i) {
    EXPECT_EQ(actual[i].verb, expected[i].verb) << "element " << i;
    ASSERT_EQ(actual[i].numbers.size(), expected[i].numbers.size()) << "element " << i;
    for (size_t k = 0; k < actual[i].numbers.size(); ++k)
      EXPECT_NEAR(actual[i].numbers[k], expected[i].numbers[k], kGsTolerance)
          << "element " << i << " number " << k;
  }
}

TEST(Arc, SplitsAtMultiplesOf90Degrees) {
  // newpath 0 0 10 45 135 arc
  Path path;
  ASSERT_TRUE(appendArc(path, {}, {0, 0}, 10, 45, 135, ArcDirection::CounterClockwise));
  expectPath(path, {{'m', {7.07031, 7.07031}},
                    {'c', {5.19531, 8.94531, 2.64844, 10.0, 0.0, 10.0}},
                    {'c', {-2.64844, 10.0, -5.19531, 8.94531, -7.07031, 7.07031}}});
}

TEST(Arc, NegativeStartAngle) {
  // newpath 0 0 10 -30 30 arc
  Path path;
  ASSERT_TRUE(appendArc(path, {}, {0, 0}, 10, -30, 30, ArcDirection::CounterClockwise));
  expectPath(path, {{'m', {8.66016, -5.0}},
                    {'c', {9.53516, -3.48047, 10.0, -1.75391, 10.0, 0.0}},
                    {'c', {10.0, 1.75391, 9.53516, 3.48047, 8.66016, 5.0}}});
}

TEST(Arc, SweepsBeyondOneTurnAreKept) {
  // newpath 0 0 10 0 720 arc: two full circles, eight quadrants
  Path path;
  ASSERT_TRUE(appendArc(path, {}, {0, 0}, 10, 0, 720, ArcDirection::CounterClockwise));
  std::vector<Element> e = elements(path);
  ASSERT_EQ(e.size(), 9u);
  expectPath(path, {{'m', {10, 0}},
                    {'c', {10.0, 5.51953, 5.51953, 10.0, 0.0, 10.0}},
                    {'c', {-5.51953, 10.0, -10.0, 5.51953, -10.0, 0.0}},
                    {'c', {-10.0, -5.51953, -5.51953, -10.0, 0.0, -10.0}},
                    {'c', {5.51953, -10.0, 10.0, -5.51953, 10.0, 0.0}},
                    {'c', {10.0, 5.51953, 5.51953, 10.0, 0.0, 10.0}},
                    {'c', {-5.51953, 10.0, -10.0, 5.51953, -10.0, 0.0}},
                    {'c', {-10.0, -5.51953, -5.51953, -10.0, 0.0, -10.0}},
                    {'c', {5.51953, -10.0, 10.0, -5.51953, 10.0, 0.0}}});
}

TEST(Arc, ArcnWithLinetoFromCurrentPoint) {
  // newpath 5 5 moveto 0 0 10 30 -30 arcn
  Path path;
  path.moveTo({5, 5});
  ASSERT_TRUE(appendArc(path, {}, {0, 0}, 10, 30, -30, ArcDirection::Clockwise));
  expectPath(path, {{'m', {5, 5}},
                    {'l', {8.66016, 5.0}},
                    {'c', {9.53516, 3.48047, 10.0, 1.75391, 10.0, 0.0}},
                    {'c', {10.0, -1.75391, 9.53516, -3.48047, 8.66016, -5.0}}});
}

TEST(Arc, ArcnRaisesNothingWhenAlreadyDecreasing) {
  // arcn from 90 to 0 is a quarter clockwise; from 0 to 90 it is three quarters.
  Path quarter, threeQuarters;
  appendArc(quarter, {}, {0, 0}, 10, 90, 0, ArcDirection::Clockwise);
  appendArc(threeQuarters, {}, {0, 0}, 10, 0, 90, ArcDirection::Clockwise);
  EXPECT_EQ(quarter.verbs().size(), 2u);
  EXPECT_EQ(threeQuarters.verbs().size(), 4u);
  EXPECT_NEAR(threeQuarters.currentPoint().y, 10, 1e-12);
}

TEST(Arc, NegativeRadiusTurnsBy180) {
  // newpath 0 0 -10 0 90 arc
  Path path;
  ASSERT_TRUE(appendArc(path, {}, {0, 0}, -10, 0, 90, ArcDirection::CounterClockwise));
  expectPath(path, {{'m', {-10, 0}}, {'c', {-10.0, -5.51953, -5.51953, -10.0, 0.0, -10.0}}});
}

TEST(Arc, EqualAnglesGiveADegenerateCurve) {
  // newpath 0 0 10 0 0 arc
  Path path;
  ASSERT_TRUE(appendArc(path, {}, {0, 0}, 10, 0, 0, ArcDirection::CounterClockwise));
  expectPath(path, {{'m', {10, 0}}, {'c', {10, 0, 10, 0, 10, 0}}});
}

TEST(Arc, MapsThroughASkewedCtm) {
  // newpath gsave [2 0.5 0.3 1 100 50] concat 0 0 10 30 200 arc initmatrix pp
  Path path;
  ASSERT_TRUE(
      appendArc(path, {2, 0.5, 0.3, 1, 100, 50}, {0, 0}, 10, 30, 200, ArcDirection::CounterClockwise));
  expectPath(path, {{'m', {118.82, 59.332}},
                    {'c', {116.18, 61.5313, 110.145, 61.7852, 103.0, 60.0}},
                    {'c', {91.957, 57.2422, 81.6563, 50.5195, 80.0, 45.0}},
                    {'c', {79.6523, 43.8359, 79.7148, 42.7773, 80.1797, 41.8828}}});
}

TEST(Arc, BadOperandsAppendNothingAndHugeSweepsAreBounded) {
  Path path;
  double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(appendArc(path, {}, {0, 0}, nan, 0, 90, ArcDirection::CounterClockwise));
  EXPECT_FALSE(appendArc(path, {}, {0, 0}, 10, 0, std::numeric_limits<double>::infinity(),
                         ArcDirection::CounterClockwise));
  EXPECT_TRUE(path.empty());
  EXPECT_TRUE(appendArc(path, {}, {0, 0}, 10, 0, 1e300, ArcDirection::CounterClockwise));
  EXPECT_LE(path.verbs().size(), (1u << 16) + 2);
  Path far;
  EXPECT_TRUE(appendArc(far, {}, {0, 0}, 10, 1e20, -1e20, ArcDirection::Clockwise));
  EXPECT_LE(far.verbs().size(), (1u << 16) + 2);
}

TEST(ArcTo, TangentPointsAndCurve) {
  // newpath 0 0 moveto 10 0 10 10 3 arct
  Path path;
  path.moveTo({0, 0});
  auto tangents = appendArcTo(path, {}, {0, 0}, {10, 0}, {10, 10}, 3);
  ASSERT_TRUE(tangents);
  EXPECT_NEAR(tangents->t1.x, 7, 1e-12);
  EXPECT_NEAR(tangents->t2.y, 3, 1e-12);
  expectPath(path, {{'m', {0, 0}}, {'l', {7.0, 0.0}}, {'c', {8.65625, 0.0, 10.0, 1.34375, 10.0, 3.0}}});
}

TEST(ArcTo, NegativeRadiusAndObtuseAngle) {
  // newpath 0 0 moveto 10 0 10 10 -3 arct
  Path negative;
  negative.moveTo({0, 0});
  ASSERT_TRUE(appendArcTo(negative, {}, {0, 0}, {10, 0}, {10, 10}, -3));
  expectPath(negative,
             {{'m', {0, 0}}, {'l', {13.0, 0.0}}, {'c', {11.3438, 0.0, 10.0, -1.34375, 10.0, -3.0}}});
  // newpath 0 0 moveto 10 0 0 1 3 arct
  Path sharp;
  sharp.moveTo({0, 0});
  ASSERT_TRUE(appendArcTo(sharp, {}, {0, 0}, {10, 0}, {0, 1}, 3));
  expectPath(sharp, {{'m', {0, 0}},
                     {'l', {-50.1484, 0.0}},
                     {'c', {-46.3438, 0.0, -46.0664, 5.60938, -49.8516, 5.98438}}});
}

TEST(ArcTo, CollinearPointsGiveALineto) {
  // newpath 0 0 moveto 10 0 20 0 3 arcto  -> 10 0 10 0, path m 0 0 l 10 0 (also for 10 0 5 0)
  for (Point p2 : {Point{20, 0}, Point{5, 0}}) {
    Path path;
    path.moveTo({0, 0});
    auto tangents = appendArcTo(path, {}, {0, 0}, {10, 0}, p2, 3);
    ASSERT_TRUE(tangents);
    EXPECT_EQ(tangents->t1, (Point{10, 0}));
    EXPECT_EQ(tangents->t2, (Point{10, 0}));
    expectPath(path, {{'m', {0, 0}}, {'l', {10, 0}}});
  }
}

TEST(ArcTo, ZeroLengthLegsAreUndefined) {
  // newpath 0 0 moveto 0 0 10 10 3 arct -> undefinedresult; so is 10 0 10 0 3 arct
  Path path;
  path.moveTo({0, 0});
  EXPECT_FALSE(appendArcTo(path, {}, {0, 0}, {0, 0}, {10, 10}, 3));
  EXPECT_FALSE(appendArcTo(path, {}, {0, 0}, {10, 0}, {10, 0}, 3));
  EXPECT_FALSE(appendArcTo(path, {}, {0, 0}, {10, 0}, {10, std::nan("")}, 3));
  EXPECT_EQ(path.verbs().size(), 1u);
}

TEST(ArcTo, ZeroRadiusIsADegenerateCurveAtTheCorner) {
  // newpath 0 0 moveto 10 0 10 10 0 arct -> m 0 0 l 10 0 c 10 0 10 0 10 0
  Path path;
  path.moveTo({0, 0});
  ASSERT_TRUE(appendArcTo(path, {}, {0, 0}, {10, 0}, {10, 10}, 0));
  expectPath(path, {{'m', {0, 0}}, {'l', {10, 0}}, {'c', {10, 0, 10, 0, 10, 0}}});
}

}  // namespace
}  // namespace sinew::graphics
