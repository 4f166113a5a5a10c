#include "skeletal/apply_stroke.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "graphics/measure.h"
#include "graphics/path_ops.h"
#include "tests/test_support.h"

namespace sinew::skeletal {
namespace {

using testing::coveredArea;
using testing::polyline;
using testing::rectanglePath;
using testing::rectangleStroke;

FleshItem item(Path path, Color color = {}) {
  return FleshItem{std::move(path), FillRule::NonZero, color};
}

Application along(Path path, double width) {
  Application app;
  app.path = std::move(path);
  app.width = WidthSpec::constant(width);
  return app;
}

std::vector<FleshItem> apply(const StrokeLibrary& library, const std::string& name,
                             const Application& app, StrokeError expected = StrokeError::None) {
  Budget budget;
  std::vector<FleshItem> out;
  EXPECT_EQ(applyStroke(library, name, app, budget, out), expected);
  EXPECT_TRUE(testing::allFinite(out));
  return out;
}

bool coversPoint(const std::vector<FleshItem>& items, Point p) {
  for (const FleshItem& i : items) {
    if (testing::covers(flattenForFill(i.path, 0.01), p, i.rule)) return true;
  }
  return false;
}

void bounds(const std::vector<FleshItem>& items, Point& min, Point& max) {
  ASSERT_FALSE(items.empty());
  Path all = testing::itemsAsPath(items);
  ASSERT_TRUE(all.bounds(min, max));
}

StrokeLibrary libraryWith(const std::string& name, StrokeDefinition d) {
  StrokeLibrary library;
  EXPECT_EQ(library.define(name, std::move(d)), DefinitionError::None);
  return library;
}

// Flesh only on the left half: [0,1] x [0,1/2].
StrokeDefinition leftHalfStroke() {
  StrokeDefinition d;
  d.picture.push_back(item(rectanglePath({0, 0}, {1, 0.5})));
  return d;
}

// Regression (issue 15, D9): a round joint took the colour of the one cross-section line at the
// corner, so flesh that changes colour there painted the whole joint in the second colour. Each
// half of the joint, split at the bisector, now takes the flesh on its own side.
TEST(ApplyStroke, D9JointHalvesTakeTheFleshOnTheirSideOfTheCorner) {
  StrokeDefinition d;
  d.picture.push_back(item(rectanglePath({0, -0.5}, {0.5, 0.5}), {1, 0, 0}));
  d.picture.push_back(item(rectanglePath({0.5, -0.5}, {1, 0.5}), {0, 0, 1}));
  auto library = libraryWith("halves", d);
  Application app = along(polyline({{0, 0}, {100, 0}, {100, 100}}), 30);
  app.join = Join::Round;
  auto out = apply(library, "halves", app);
  ASSERT_EQ(out.size(), 2u);
  // The outer side is the right one; the in-half of the joint is next to the first segment.
  // Points of the round cap beyond the chord between the normals (which the flesh spans).
  Point inHalf{100 + 14 * std::cos(-67.5 * M_PI / 180), 14 * std::sin(-67.5 * M_PI / 180)};
  Point outHalf{100 + 14 * std::cos(-22.5 * M_PI / 180), 14 * std::sin(-22.5 * M_PI / 180)};
  EXPECT_TRUE(coversPoint({out[0]}, inHalf));
  EXPECT_FALSE(coversPoint({out[0]}, outHalf));
  EXPECT_TRUE(coversPoint({out[1]}, outHalf));
  EXPECT_FALSE(coversPoint({out[1]}, inHalf));
}

TEST(ApplyStroke, NegativeWidthFlipsAndASignChangeTwists) {
  auto library = libraryWith("half", leftHalfStroke());
  auto flipped = apply(library, "half", along(polyline({{0, 0}, {200, 0}}), -20));
  EXPECT_TRUE(coversPoint(flipped, {50, -4}));
  EXPECT_FALSE(coversPoint(flipped, {50, 4}));

  Application twist = along(polyline({{0, 0}, {200, 0}}), 0);
  twist.width = WidthSpec{{20, -20}};
  auto out = apply(library, "half", twist);
  EXPECT_TRUE(coversPoint(out, {50, 4}));
  EXPECT_FALSE(coversPoint(out, {50, -4}));
  EXPECT_TRUE(coversPoint(out, {150, -4}));
  EXPECT_FALSE(coversPoint(out, {150, 4}));
}

TEST(ApplyStroke, WidthProfileIsLinearAlongThePath) {
  auto library = libraryWith("rect", rectangleStroke());
  Application app = along(polyline({{0, 0}, {200, 0}}), 0);
  app.width = WidthSpec{{10, 30}};
  auto out = apply(library, "rect", app);
  EXPECT_NEAR(coveredArea(out, -50, 50, 0.05), 200 * 20, 2);
  EXPECT_TRUE(coversPoint(out, {100, 9.9}));
  EXPECT_FALSE(coversPoint(out, {100, 10.1}));
}

TEST(ApplyStroke, ShearTurnsTheLateralAxisTowardTheDirectionOfTravel) {
  auto library = libraryWith("rect", rectangleStroke());
  Application app = along(polyline({{0, 0}, {200, 0}}), 40);
  app.shearDegrees = 45;
  auto out = apply(library, "rect", app);
  double s = std::sqrt(0.5);
  EXPECT_NEAR(coveredArea(out, -50, 50, 0.05), 200 * 40 * s, 5);    // rows quantise the height
  EXPECT_TRUE(coversPoint(out, {200 + 20 * s - 1, 20 * s - 0.5}));  // the leaning top end
  EXPECT_FALSE(coversPoint(out, {1, 20 * s - 0.5}));
}

TEST(ApplyStroke, RibbonNarrowsWhereThePathRunsAlongTheNib) {
  StrokeDefinition d = rectangleStroke();
  d.style = StrokeStyle::Ribbon;
  auto library = libraryWith("nib", d);
  double l = 100 * std::sqrt(2.0);
  auto diagonal = apply(library, "nib", along(polyline({{0, 0}, {100, 100}}), 20));
  EXPECT_NEAR(coveredArea(diagonal, -50, 150, 0.05), l * 20 * std::sqrt(0.5), 2);
  auto vertical = apply(library, "nib", along(polyline({{0, 0}, {0, 100}}), 20));
  EXPECT_NEAR(coveredArea(vertical, -50, 150, 0.05), 0, 1e-9);
}

TEST(ApplyStroke, RibbonThatTurnsBackAcrossTheNibPaintsTheUnion) {
  StrokeDefinition d = rectangleStroke();
  d.style = StrokeStyle::Ribbon;
  auto library = libraryWith("nib", d);
  // Right and up, then back left and up: the second leg's nib positions fold over the first's
  // near the corner, and the layers wind opposite ways.
  auto out = apply(library, "nib", along(polyline({{0, 0}, {100, 50}, {0, 100}}), 40));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(coversPoint(out, {95, 50}));  // inside both legs' bands
  EXPECT_TRUE(coversPoint(out, {60, 50}));
  // What a flat nib paints: the union of the two legs' parallelograms.
  std::vector<FleshItem> legs;
  legs.push_back(item(polyline({{0, 20}, {100, 70}, {100, 30}, {0, -20}})));
  legs.push_back(item(polyline({{100, 70}, {0, 120}, {0, 80}, {100, 30}})));
  double union_ = coveredArea(legs, -50, 150, 0.05);
  EXPECT_NEAR(coveredArea(out, -50, 150, 0.05), union_, 2);
  EXPECT_NEAR(graphics::filledArea(out[0].path, FillRule::NonZero, 0.01), union_, 2);
  // The same flesh filled even-odd: mapped as its nonzero equivalent, it paints the union too.
  StrokeDefinition evenOdd = d;
  std::get<FleshItem>(evenOdd.picture[0]).rule = FillRule::EvenOdd;
  auto eoOut = apply(libraryWith("nib", evenOdd), "nib", along(polyline({{0, 0}, {100, 50}, {0, 100}}), 40));
  ASSERT_EQ(eoOut.size(), 1u);
  EXPECT_EQ(eoOut[0].rule, FillRule::NonZero);
  EXPECT_NEAR(coveredArea(eoOut, -50, 150, 0.05), union_, 2);
}

TEST(ApplyStroke, RibbonAlongACurveThatTurnsBackAcrossTheNibPaintsTheUnion) {
  StrokeDefinition d = rectangleStroke();
  d.style = StrokeStyle::Ribbon;
  auto library = libraryWith("nib", d);
  Path path;
  path.moveTo({0, 0});
  path.cubicTo({250, 0}, {250, 200}, {50, 200});  // its tangent turns vertical at t = 0.527864
  auto out = apply(library, "nib", along(path, 40));
  ASSERT_EQ(out.size(), 1u);
  // The nib's positions along each half, split where the tangent is vertical: the band between
  // the half moved up and down by 20.
  auto band = [](Point p0, Point p1, Point p2, Point p3) {
    Point up{0, 20};
    Path b;
    b.moveTo(p0 + up);
    b.cubicTo(p1 + up, p2 + up, p3 + up);
    b.lineTo(p3 - up);
    b.cubicTo(p2 - up, p1 - up, p0 - up);
    b.close();
    return item(b);
  };
  std::vector<FleshItem> halves;
  halves.push_back(band({0, 0}, {131.966, 0}, {194.2719, 55.7281}, {194.2719, 108.3506}));
  halves.push_back(band({194.2719, 108.3506}, {194.2719, 155.4175}, {144.4272, 200}, {50, 200}));
  double union_ = coveredArea(halves, -50, 250, 0.05);
  EXPECT_NEAR(coveredArea(out, -50, 250, 0.05), union_, 3);
}

TEST(ApplyStroke, ColorizeReadsColoursAsTints) {
  StrokeDefinition d;
  d.picture.push_back(item(rectanglePath({0, -0.5}, {1, 0}), {0, 0, 0}));
  d.picture.push_back(item(rectanglePath({0, 0}, {1, 0.5}), {0.5f, 0.5f, 0.5f}));
  d.picture.push_back(item(rectanglePath({0, 0.5}, {1, 1}), {1, 1, 1}));
  d.colorize = true;
  auto library = libraryWith("tint", d);
  Application app = along(polyline({{0, 0}, {100, 0}}), 10);
  app.currentColor = {1, 0, 0};
  auto out = apply(library, "tint", app);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].color, (Color{1, 0, 0}));
  EXPECT_EQ(out[1].color, (Color{1, 0.5f, 0.5f}));
  EXPECT_EQ(out[2].color, (Color{1, 1, 1}));
  d.colorize = false;
  auto plain = apply(libraryWith("tint", d), "tint", app);
  EXPECT_EQ(plain[0].color, (Color{0, 0, 0}));
}

// An arrow: a shaft and a square head at the end, anchored at the tip.
StrokeDefinition squareAtTheEnd(bool anchored) {
  StrokeDefinition d;
  d.picture.push_back(item(rectanglePath({0, -0.05}, {0.7, 0.05})));
  d.picture.push_back(item(rectanglePath({0.8, -0.1}, {1, 0.1})));
  d.thickness = 1;
  if (anchored) d.anchors.push_back(Anchor::rectangle({0.75, -0.5}, {1.05, 0.5}, {1, 0}));
  return d;
}

TEST(ApplyStroke, AnchoringKeepsASquareSquareAtAspectFactorThree) {
  Application app = along(polyline({{0, 0}, {300, 0}}), 100);  // k = (300/100) / (1/1) = 3
  Point min, max;
  auto anchored = apply(libraryWith("arrow", squareAtTheEnd(true)), "arrow", app);
  ASSERT_EQ(anchored.size(), 2u);
  bounds({anchored[1]}, min, max);
  EXPECT_NEAR(max.x - min.x, 20, 1e-9);
  EXPECT_NEAR(max.y - min.y, 20, 1e-9);
  EXPECT_NEAR(max.x, 300, 1e-9);
  // The shaft is outside the region and stretches as usual.
  bounds({anchored[0]}, min, max);
  EXPECT_NEAR(max.x - min.x, 210, 1e-9);

  auto stretched = apply(libraryWith("arrow", squareAtTheEnd(false)), "arrow", app);
  bounds({stretched[1]}, min, max);
  EXPECT_NEAR(max.x - min.x, 60, 1e-9);
}

// D7: with examples, the anchors decide inside their regions and the examples elsewhere.
TEST(ApplyStroke, AnchorsAndExamplesCombine) {
  StrokeDefinition d = squareAtTheEnd(true);
  // At k = 2 the shaft is thinner and the head stretched (in a box twice as long).
  d.examples.push_back({2,
                        {item(rectanglePath({0, -0.04}, {1.7, 0.04})),
                         item(rectanglePath({1.6, -0.1}, {2, 0.1}))}});
  Application app = along(polyline({{0, 0}, {300, 0}}), 100);  // k = 3
  auto out = apply(libraryWith("arrow", d), "arrow", app);
  ASSERT_EQ(out.size(), 2u);
  Point min, max;
  bounds({out[1]}, min, max);  // the anchored head keeps its base shape at the end
  EXPECT_NEAR(max.x - min.x, 20, 1e-6);
  EXPECT_NEAR(max.x, 300, 1e-6);
  bounds({out[0]}, min, max);  // the shaft follows the examples: 0.1 -> 0.08 -> 0.06 thick
  EXPECT_NEAR(max.y - min.y, 6, 1e-6);
  EXPECT_NEAR(max.x, 270, 1e-6);
}

TEST(ApplyStroke, ExamplesAreInterpolatedAtTheApplicationsAspectFactor) {
  StrokeDefinition d = rectangleStroke();
  // At k = 3 the rectangle is half as thick, in a box three times as long.
  d.examples.push_back({3, {item(rectanglePath({0, -0.25}, {3, 0.25}))}});
  auto library = libraryWith("thin", d);
  Point min, max;
  bounds(apply(library, "thin", along(polyline({{0, 0}, {200, 0}}), 100)), min, max);  // k = 2
  EXPECT_NEAR(max.y, 37.5, 1e-9);
  EXPECT_NEAR(max.x, 200, 1e-9);
  bounds(apply(library, "thin", along(polyline({{0, 0}, {300, 0}}), 100)), min, max);  // k = 3
  EXPECT_NEAR(max.y, 25, 1e-9);
  bounds(apply(library, "thin", along(polyline({{0, 0}, {100, 0}}), 100)), min, max);  // k = 1
  EXPECT_NEAR(max.y, 50, 1e-9);
  bounds(apply(library, "thin", along(polyline({{0, 0}, {400, 0}}), 100)), min, max);  // k = 4
  EXPECT_NEAR(max.y, 12.5, 1e-9);  // linear beyond the last example
}

// A binary tree of self applications: m = 2 halves of the backbone, each half as wide.
StrokeDefinition binaryRecursion(int maxDepth, bool withTrunk) {
  StrokeDefinition d;
  if (withTrunk) d.picture.push_back(item(rectanglePath({0, -0.1}, {1, 0.1})));
  d.picture.push_back(
      SubStrokeApplication{"tree", polyline({{0, 0.2}, {0.5, 0.2}}), WidthSpec::constant(0.5), 0});
  d.picture.push_back(SubStrokeApplication{"tree", polyline({{0.5, -0.2}, {1, -0.2}}),
                                           WidthSpec::constant(0.5), 0});
  d.maxDepth = maxDepth;
  d.minSize = 0;
  d.terminal = "leaf";
  return d;
}

StrokeLibrary treeLibrary(int maxDepth, bool withTrunk) {
  StrokeLibrary library;
  EXPECT_EQ(library.define("leaf", rectangleStroke()), DefinitionError::None);
  EXPECT_EQ(library.define("tree", binaryRecursion(maxDepth, withTrunk)), DefinitionError::None);
  return library;
}

TEST(ApplyStroke, RecursionDrawsMToTheNTerminals) {
  Application app = along(polyline({{0, 0}, {800, 0}}), 100);
  for (int n = 0; n <= 5; ++n) {
    EXPECT_EQ(apply(treeLibrary(n, false), "tree", app).size(), size_t{1} << n) << n;
    // The trunk is drawn at levels 0 .. n-1: 2^n - 1 of them, plus 2^n leaves.
    EXPECT_EQ(apply(treeLibrary(n, true), "tree", app).size(), (size_t{2} << n) - 1) << n;
  }
}

TEST(ApplyStroke, FlattenedRecursionDrawsTheSameCount) {
  StrokeLibrary library = treeLibrary(3, true);
  StrokeDefinition d = binaryRecursion(3, true);
  d.subStrokes = SubStrokeMode::Flattened;
  library.define("tree", d);
  EXPECT_EQ(apply(library, "tree", along(polyline({{0, 0}, {800, 0}}), 100)).size(), 15u);
}

TEST(ApplyStroke, RecursionStopsBelowMinSize) {
  StrokeLibrary library = treeLibrary(10, false);
  StrokeDefinition d = binaryRecursion(10, false);
  d.minSize = 60;  // device pixels: 800, 400, 200, 100, 50 -> cut at the fifth level
  ASSERT_EQ(library.define("tree", d), DefinitionError::None);
  EXPECT_EQ(apply(library, "tree", along(polyline({{0, 0}, {800, 0}}), 100)).size(), 16u);
}

TEST(ApplyStroke, BudgetExceededIsLimitcheckAndOutputsNothing) {
  StrokeLibrary library = treeLibrary(40, true);
  Budget budget;
  budget.maxSegments = 10;  // not even one application
  std::vector<FleshItem> out(1);
  EXPECT_EQ(applyStroke(library, "tree", along(polyline({{0, 0}, {800, 0}}), 100), budget, out),
            StrokeError::LimitCheck);
  EXPECT_EQ(out.size(), 1u);

  // Mutual recursion through other names runs into the nesting limit.
  StrokeLibrary cycle;
  StrokeDefinition a, b;
  a.picture.push_back(
      SubStrokeApplication{"b", polyline({{0, 0}, {1, 0}}), WidthSpec::constant(1), 0});
  b.picture.push_back(
      SubStrokeApplication{"a", polyline({{0, 0}, {1, 0}}), WidthSpec::constant(1), 0});
  cycle.define("a", a);
  cycle.define("b", b);
  Budget fresh;
  EXPECT_EQ(applyStroke(cycle, "a", along(polyline({{0, 0}, {100, 0}}), 10), fresh, out),
            StrokeError::LimitCheck);
}

// D10: a recursion whose full expansion does not fit is drawn as deep as fits, uniformly.
TEST(ApplyStroke, RecursionBeyondTheBudgetIsDrawnAtTheDeepestDepthThatFits) {
  Application app = along(polyline({{0, 0}, {800, 0}}), 100);
  Budget budget;
  budget.maxSegments = 100000;
  std::vector<FleshItem> out;
  ASSERT_EQ(applyStroke(treeLibrary(40, true), "tree", app, budget, out), StrokeError::None);
  int n = budget.recursionCutTo;
  ASSERT_GT(n, 2);
  EXPECT_EQ(out.size(), (size_t{2} << n) - 1);  // every branch to depth n, the leaves there
  // Depth n fits whole (no cut), depth n + 1 does not (cut to n).
  Budget exact;
  exact.maxSegments = 100000;
  out.clear();
  ASSERT_EQ(applyStroke(treeLibrary(n, true), "tree", app, exact, out), StrokeError::None);
  EXPECT_EQ(exact.recursionCutTo, -1);
  Budget deeper;
  deeper.maxSegments = 100000;
  out.clear();
  ASSERT_EQ(applyStroke(treeLibrary(n + 1, true), "tree", app, deeper, out), StrokeError::None);
  EXPECT_EQ(deeper.recursionCutTo, n);
}

// /Random: the trunk (the condensation set) appears at every level, dots in its colour.
TEST(ApplyStroke, RandomMethodDrawsTheCondensationSetAtEveryLevel) {
  StrokeDefinition d = binaryRecursion(6, true);
  d.method = RecursionMethod::Random;
  d.randomPoints = 2000;
  Color brown{0.5, 0.3, 0.1};
  std::get<FleshItem>(d.picture[0]).color = brown;
  StrokeLibrary library = treeLibrary(6, true);
  library.define("tree", d);
  auto items = apply(library, "tree", along(polyline({{0, 0}, {800, 0}}), 100));
  ASSERT_EQ(items.size(), 2u);  // the trunk as flesh, then its copies as dots
  EXPECT_EQ(items[1].color.r, brown.r);
  EXPECT_LE(items[1].path.verbs().size(), d.randomPoints * 5);
  EXPECT_GT(items[1].path.verbs().size(), d.randomPoints * 5 / 2);
  // Copies lie on the branches, beyond the trunk's own band (|y| <= 10).
  Point min, max;
  bounds({items[1]}, min, max);
  EXPECT_GT(max.y, 15);
  EXPECT_LT(min.y, -15);
}

TEST(ApplyStroke, FirstFleshColorIsWhatTheFirstItemPaints) {
  StrokeLibrary library;
  StrokeDefinition plain = rectangleStroke();
  std::get<FleshItem>(plain.picture[0]).color = Color{1, 0, 0};
  library.define("plain", plain);
  StrokeDefinition tinted = rectangleStroke();
  tinted.colorize = true;
  library.define("tinted", tinted);
  StrokeDefinition outer;
  outer.picture.push_back(
      SubStrokeApplication{"plain", polyline({{0, 0}, {1, 0}}), WidthSpec::constant(1), 0});
  library.define("outer", outer);
  Color blue{0, 0, 1};
  EXPECT_EQ(firstFleshColor(library, "plain", blue).r, 1);
  EXPECT_EQ(firstFleshColor(library, "tinted", blue).b, 1);  // black tinted to the current
  EXPECT_EQ(firstFleshColor(library, "outer", blue).r, 1);   // through the sub-stroke
  EXPECT_EQ(firstFleshColor(library, "missing", blue).b, 1);
}

TEST(ApplyStroke, UndefinedNamesAndBadWidths) {
  StrokeLibrary library = libraryWith("rect", rectangleStroke());
  Application app = along(polyline({{0, 0}, {100, 0}}), 10);
  apply(library, "nothing", app, StrokeError::Undefined);
  StrokeDefinition outer;
  outer.picture.push_back(item(rectanglePath({0, 0}, {1, 1})));
  outer.picture.push_back(
      SubStrokeApplication{"gone", polyline({{0, 0}, {1, 0}}), WidthSpec::constant(1), 0});
  library.define("outer", outer);
  EXPECT_TRUE(apply(library, "outer", app, StrokeError::Undefined).empty());
  app.width = WidthSpec{{}};
  apply(library, "rect", app, StrokeError::RangeCheck);
  app.width = WidthSpec::constant(std::numeric_limits<double>::quiet_NaN());
  apply(library, "rect", app, StrokeError::RangeCheck);
}

TEST(ApplyStroke, SubStrokesAreLookedUpAtApplicationTime) {
  StrokeLibrary library = libraryWith("inner", rectangleStroke());
  StrokeDefinition outer;
  outer.picture.push_back(
      SubStrokeApplication{"inner", polyline({{0, 0}, {1, 0}}), WidthSpec::constant(0.5), 0});
  library.define("outer", outer);
  Application app = along(polyline({{0, 0}, {100, 0}}), 40);
  EXPECT_NEAR(coveredArea(apply(library, "outer", app), -50, 50, 0.05), 100 * 20, 1);
  library.define("inner", leftHalfStroke());
  EXPECT_NEAR(coveredArea(apply(library, "outer", app), -50, 50, 0.05), 100 * 10, 1);
}

StrokeLibrary nested(SubStrokeMode mode, SubStrokeWidth width) {
  StrokeLibrary library = libraryWith("inner", rectangleStroke());
  StrokeDefinition outer;
  outer.picture.push_back(
      SubStrokeApplication{"inner", polyline({{0, 0.25}, {1, 0.25}}), WidthSpec::constant(0.5), 0});
  outer.subStrokes = mode;
  outer.subStrokeWidth = width;
  library.define("outer", outer);
  return library;
}

TEST(ApplyStroke, DeferredAndFlattenedAgreeAlongAStraightPath) {
  Application app = along(polyline({{0, 0}, {100, 0}}), 40);
  for (auto mode : {SubStrokeMode::Deferred, SubStrokeMode::Flattened}) {
    auto out = apply(nested(mode, SubStrokeWidth::Proportional), "outer", app);
    EXPECT_NEAR(coveredArea(out, -50, 50, 0.05), 100 * 20, 1);
    EXPECT_TRUE(coversPoint(out, {50, 19}));
    EXPECT_FALSE(coversPoint(out, {50, -1}));
  }
}

TEST(ApplyStroke, ProportionalWidthFollowsTheConvergenceOnTheInnerSide) {
  // A left turn: the sub-stroke lies on the inner side, where lateral lines converge.
  Application app = along(polyline({{0, 0}, {100, 0}, {100, 100}}), 40);
  double proportional = coveredArea(
      apply(nested(SubStrokeMode::Deferred, SubStrokeWidth::Proportional), "outer", app), -50, 150,
      0.05);
  double invariant =
      coveredArea(apply(nested(SubStrokeMode::Deferred, SubStrokeWidth::Invariant), "outer", app),
                  -50, 150, 0.05);
  EXPECT_LT(proportional, invariant - 50);
}

TEST(ApplyStroke, CurvedPathsGiveCubicsWithinTolerance) {
  // Rectangle flesh along a quarter circle of radius 100: an annulus sector.
  constexpr double kHandle = 100 * 0.5522847498;
  Path arc;
  arc.moveTo({100, 0});
  arc.cubicTo({100, kHandle}, {kHandle, 100}, {0, 100});
  auto out = apply(libraryWith("rect", rectangleStroke()), "rect", along(arc, 20));
  ASSERT_EQ(out.size(), 1u);
  size_t cubics = 0;
  for (auto v : out[0].path.verbs()) cubics += v == graphics::Verb::Cubic;
  EXPECT_GE(cubics, 2u);
  EXPECT_LT(testing::segmentCount(out[0].path), 40u);
  EXPECT_NEAR(coveredArea(out, -10, 120, 0.02), (110 * 110 - 90 * 90) * M_PI / 4, 5);
}

TEST(ApplyStroke, FleshCurvesAreSubdividedNotJustTheirControlPoints) {
  // A flesh edge across the path, bent by a turn in the middle of it: mapping only its end
  // points would give a straight chord.
  StrokeDefinition d;
  d.picture.push_back(item(polyline({{0, 0.4}, {1, 0.4}, {1, 0.5}, {0, 0.5}}, true)));
  auto out =
      apply(libraryWith("band", d), "band", along(polyline({{0, 0}, {100, 0}, {100, 100}}), 100));
  EXPECT_TRUE(
      coversPoint(out, {55, 45}));  // the band turns the inner corner near (60, 40)-(50, 50)
  EXPECT_FALSE(coversPoint(out, {30, 70}));  // and does not cut across it
}

TEST(ApplyStroke, DegenerateApplicationsPaintNothingAndStayFinite) {
  auto library = libraryWith("rect", rectangleStroke());
  EXPECT_TRUE(apply(library, "rect", along(Path{}, 10)).empty());
  EXPECT_TRUE(apply(library, "rect", along(polyline({{5, 5}, {5, 5}}), 10)).empty());
  EXPECT_TRUE(apply(library, "rect", along(polyline({{0, 0}, {100, 0}}), 0)).empty());
  Path cusp;
  cusp.moveTo({0, 0});
  cusp.cubicTo({100, 100}, {0, 100}, {100, 0});
  apply(library, "rect", along(cusp, 10));
  apply(library, "rect", along(polyline({{0, 0}, {50, 0}, {50, 0}, {0, 0}}), 10));
  apply(library, "rect", along(polyline({{0, 0}, {50, 0}}, true), 10));
  apply(library, "rect", along(polyline({{0, 0}, {1e150, 1e150}}), 1e-150));
  apply(library, "rect", along(polyline({{0, 0}, {1e-150, 0}}), 1e150));
  apply(library, "rect",
        along(polyline({{0, 0}, {std::numeric_limits<double>::infinity(), 0}}), 1));
}

TEST(ApplyStroke, RandomMethodPlotsTheAttractorDeterministically) {
  StrokeDefinition d = binaryRecursion(6, false);
  d.method = RecursionMethod::Random;
  StrokeLibrary library = treeLibrary(6, false);
  library.define("tree", d);
  Application app = along(polyline({{0, 0}, {800, 0}}), 100);
  auto first = apply(library, "tree", app);
  auto second = apply(library, "tree", app);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].path.verbs().size(), d.randomPoints * 5);
  EXPECT_EQ(first[0].path.points(), second[0].path.points());
  // The attractor of two half-length maps lies on the path's span.
  Point min, max;
  bounds(first, min, max);
  EXPECT_GE(min.x, -1);
  EXPECT_LE(max.x, 801);
}

// The bench's workload (bench/skeletal_bench.cpp times it): every flesh vertex is mapped.
TEST(ApplyStroke, FiftyThousandVertexFleshAlongACubicIsMappedWhole) {
  StrokeDefinition d;
  Path zigzag;
  zigzag.moveTo({0, 0});
  for (int i = 1; i < 50000; ++i) zigzag.lineTo({i / 50000.0, (i % 2) ? 0.4 : -0.4});
  zigzag.close();
  d.picture.push_back(item(zigzag));
  auto library = libraryWith("dense", d);
  Path s;
  s.moveTo({0, 0});
  s.cubicTo({300, 400}, {600, -400}, {900, 0});
  auto out = apply(library, "dense", along(s, 30));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_GE(testing::segmentCount(out[0].path), 50000u);
}

TEST(StrokeOutline, ItemsWoundEitherWayAddUpToTheirUnion) {
  // The same band twice, once drawn clockwise: as drawn, nonzero would cancel the overlap.
  StrokeDefinition d;
  d.picture.push_back(item(rectanglePath({0, -0.5}, {0.6, 0.5})));
  d.picture.push_back(item(graphics::reversePath(rectanglePath({0.4, -0.5}, {1, 0.5}))));
  auto library = libraryWith("two", d);
  Budget budget;
  Path outline;
  ASSERT_EQ(strokeOutline(library, "two", along(polyline({{0, 0}, {100, 0}}), 10), budget, outline),
            StrokeError::None);
  EXPECT_NEAR(graphics::filledArea(outline, FillRule::NonZero, 0.01), 100 * 10, 1e-6);
}

TEST(StrokeOutline, EvenOddItemsKeepTheirHolesUnderNonzero) {
  // A ring as two squares wound the same way, filled even-odd; and a dot inside its hole.
  StrokeDefinition d;
  Path ring = rectanglePath({0, -0.5}, {1, 0.5});
  ring.append(rectanglePath({0.25, -0.25}, {0.75, 0.25}));
  d.picture.push_back(FleshItem{ring, FillRule::EvenOdd, {}});
  d.picture.push_back(item(rectanglePath({0.45, -0.05}, {0.55, 0.05})));
  auto library = libraryWith("ring", d);
  Budget budget;
  Path outline;
  ASSERT_EQ(strokeOutline(library, "ring", along(polyline({{0, 0}, {100, 0}}), 100), budget, outline),
            StrokeError::None);
  double ringArea = 100 * 100 - 50 * 50, dot = 10 * 10;
  EXPECT_NEAR(graphics::filledArea(outline, FillRule::NonZero, 0.01), ringArea + dot, 1e-6);
}

TEST(StrokeOutline, CollectsAllItemsIntoOnePath) {
  StrokeDefinition d;
  d.picture.push_back(item(rectanglePath({0, -0.5}, {0.5, 0.5})));
  d.picture.push_back(item(rectanglePath({0.5, -0.5}, {1, 0.5})));
  auto library = libraryWith("two", d);
  Budget budget;
  Path outline;
  ASSERT_EQ(strokeOutline(library, "two", along(polyline({{0, 0}, {100, 0}}), 10), budget, outline),
            StrokeError::None);
  size_t moves = 0;
  for (auto v : outline.verbs()) moves += v == graphics::Verb::Move;
  EXPECT_EQ(moves, 2u);
}

}  // namespace
}  // namespace sinew::skeletal

namespace sinew::skeletal {
namespace {

double distanceToPolylines(Point p, const std::vector<Polyline>& lines) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polyline& l : lines) {
    for (size_t i = 0; i + 1 < l.size(); ++i) {
      Point d = l[i + 1] - l[i];
      double len2 = graphics::dot(d, d);
      double t = len2 > 0 ? std::clamp(graphics::dot(p - l[i], d) / len2, 0.0, 1.0) : 0;
      best = std::min(best, graphics::length(p - (l[i] + d * t)));
    }
  }
  return best;
}

TEST(ApplyStroke, OutputIsWithinTheToleranceInDevicePixels) {
  // The flesh's top edge, mapped point by point, must lie within 0.1 device pixel of the
  // output, with a CTM that scales by 4 (so 0.025 in user space), along an S curve.
  auto library = testing::rectangleStroke();
  StrokeLibrary lib;
  lib.define("rect", library);
  Path s;
  s.moveTo({0, 0});
  s.cubicTo({100, 150}, {200, -150}, {300, 0});
  Application app;
  app.path = s;
  app.width = WidthSpec::constant(40);
  app.ctm = graphics::Matrix::scaling(4, 4);
  Budget budget;
  std::vector<FleshItem> out;
  ASSERT_EQ(applyStroke(lib, "rect", app, budget, out), StrokeError::None);
  ASSERT_EQ(out.size(), 1u);
  auto lines = flattenForFill(out[0].path, 1e-4);
  auto skeleton = Skeleton::fromPath(s, {});
  double worst = 0;
  for (int i = 1; i < 1000; ++i) {
    double sigma = skeleton[0].length() * i / 1000.0;
    for (double n : {20.0, -20.0}) {
      worst = std::max(worst, distanceToPolylines(skeleton[0].map(sigma, n), lines));
    }
  }
  EXPECT_LT(worst * 4, 0.1);
  EXPECT_GT(worst, 0);  // the fit is not a dense polyline through every sample
  EXPECT_LT(testing::segmentCount(out[0].path), 200u);
}

}  // namespace
}  // namespace sinew::skeletal

namespace sinew::skeletal {
namespace {

TEST(ApplyStroke, ExamplesBlendSubStrokeWidths) {
  StrokeLibrary library;
  library.define("rect", rectangleStroke());
  StrokeDefinition d;
  d.picture.push_back(
      SubStrokeApplication{"rect", polyline({{0, 0}, {1, 0}}), WidthSpec::constant(0.5), 0});
  d.examples.push_back(
      {3, {SubStrokeApplication{"rect", polyline({{0, 0}, {3, 0}}), WidthSpec::constant(0.25), 0}}});
  library.define("outer", d);
  // k = (200 / 100) / 1 = 2: the sub-stroke is 0.375 thicknesses wide, 37.5 user units.
  auto out = apply(library, "outer", along(polyline({{0, 0}, {200, 0}}), 100));
  EXPECT_NEAR(coveredArea(out, -60, 60, 0.05), 200 * 37.5, 2);
}

// With /Allow too, a mitre within the limit is made by the map: the flesh flows round the
// corner, so a thin white stripe that straddles the corner stays thin instead of painting the
// whole mitre wedge over the black flesh.
TEST(ApplyStroke, AllowedOverlapMitreFlowsRoundTheCorner) {
  StrokeDefinition d = rectangleStroke();
  d.overlap = Overlap::Allow;
  double corner = 100 / (100 + std::hypot(50.0, 40.0));  // u of the corner
  d.picture.push_back(
      item(rectanglePath({corner - 0.005, -0.5}, {corner + 0.005, 0.5}), {1, 1, 1}));
  StrokeLibrary library = libraryWith("striped", d);
  std::vector<FleshItem> out =
      apply(library, "striped", along(polyline({{0, 0}, {100, 0}, {50, 40}}), 50));
  ASSERT_EQ(out.size(), 2u);
  Point inWedge{120, -20};  // beyond the chord of the outer corner, off the bisector
  EXPECT_TRUE(coversPoint({out[0]}, inWedge));
  EXPECT_FALSE(coversPoint({out[1]}, inWedge));
  EXPECT_TRUE(coversPoint({out[0]}, {165, -24}));  // near the mitre tip (171.3, -25)
}

// The fern of samples/strokes/fern.ps with a rectangle as its leaf: a stem piece and three
// `self` applications (the rest of the fern, two leaflets), widths in proportion to length.
StrokeLibrary fernLibrary(int maxDepth) {
  auto curve = [](Point p0, Point c1, Point c2, Point p3) {
    Path path;
    path.moveTo(p0);
    path.cubicTo(c1, c2, p3);
    return path;
  };
  StrokeDefinition fern;
  fern.picture.push_back(item(polyline({{0, -1.2}, {24, -0.8}, {24, 0.8}, {0, 1.2}}, true)));
  fern.picture.push_back(SubStrokeApplication{
      "fern", curve({22, 0}, {50, 4}, {78, 12}, {96, 22}), WidthSpec::constant(22), 0});
  fern.picture.push_back(SubStrokeApplication{
      "fern", curve({22, 0}, {30, 14}, {36, 22}, {40, 26}), WidthSpec::constant(9), 0});
  fern.picture.push_back(SubStrokeApplication{
      "fern", curve({22, 0}, {32, -12}, {40, -20}, {46, -24}), WidthSpec::constant(9), 0});
  fern.backbone1 = {100, 0};
  fern.thickness = 30;
  fern.maxDepth = maxDepth;
  fern.minSize = 1;
  fern.terminal = "leaf";
  StrokeDefinition leaf;
  leaf.picture.push_back(item(rectanglePath({0, -10}, {100, 10})));
  leaf.backbone1 = {100, 0};
  leaf.thickness = 40;
  StrokeLibrary library = libraryWith("fern", fern);
  EXPECT_EQ(library.define("leaf", leaf), DefinitionError::None);
  return library;
}

// The fern (MaxDepth 6) along one cubic, once per CTM scale (sx, sy).
std::vector<std::vector<FleshItem>> fernAtScales(Point p0, Point c1, Point c2, Point p3, double width,
                                                 const std::vector<std::pair<double, double>>& scales) {
  Path path;
  path.moveTo(p0);
  path.cubicTo(c1, c2, p3);
  Application app = along(path, width);
  std::vector<std::vector<FleshItem>> results;
  for (auto [sx, sy] : scales) {
    app.ctm = graphics::Matrix::scaling(sx, sy);
    results.push_back(apply(fernLibrary(6), "fern", app));
  }
  return results;
}

// Every result's bounding box within `margin` of the first one's.
void expectSameBounds(const std::vector<std::vector<FleshItem>>& results, double margin) {
  Point min0, max0;
  bounds(results[0], min0, max0);
  for (size_t r = 1; r < results.size(); ++r) {
    Point min, max;
    bounds(results[r], min, max);
    EXPECT_NEAR(min.x, min0.x, margin) << r;
    EXPECT_NEAR(min.y, min0.y, margin) << r;
    EXPECT_NEAR(max.x, max0.x, margin) << r;
    EXPECT_NEAR(max.y, max0.y, margin) << r;
  }
}

// Deep expansion shrinks the applications to a few device pixels; what they draw must still be
// where the outer maps put it, whatever the resolution.
TEST(ApplyStroke, DeepRecursionIsTheSameAtEveryResolution) {
  auto results = fernAtScales({195, 60}, {175, 260}, {215, 480}, {335, 680}, 150,
                              {{1, 1}, {2, 2}, {4, 4}});
  Point min0, max0;
  bounds(results[0], min0, max0);
  EXPECT_GT(min0.x, 30);  // the fern's own box: the stem starts at y = 60
  EXPECT_GT(min0.y, 55);
  EXPECT_LT(max0.x, 290);
  EXPECT_LT(max0.y, 620);
  expectSameBounds(results, 2);
}

// Regression: with the stem at x = 245 and width 135, at CTM scales 4 4 and 1 4 a flesh edge
// at the start of a steep piece of the map (a sub-stroke's lateral axis tilted almost along its
// tangent) was halved down to the subdivision cap, and the cubic made there from noisy
// difference quotients reached 2000 units off the fern. Higher resolutions expand a few more
// levels before /MinSize stops them, hence the 3-unit margin.
TEST(ApplyStroke, DeepRecursionAtFourTimesTheCtmScaleStaysOnTheFern) {
  auto results = fernAtScales({245, 60}, {235, 250}, {275, 460}, {375, 650}, 135,
                              {{1, 1}, {4, 1}, {4, 4}, {1, 4}, {2, 2}});
  expectSameBounds(results, 3);
}

}  // namespace
}  // namespace sinew::skeletal
