// The spec's key property: a stroke whose flesh is one uniform rectangle, applied along a
// polyline, paints what PostScript's `stroke` paints with butt caps and the same join and miter
// limit. The references are Ghostscript's own stroke outlines (ghostscript_outlines.h).
#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace sinew::skeletal {
namespace {

using testing::differenceArea;
using testing::itemsAsPath;
using testing::pathFromOutline;
using testing::polyline;

Path applyRectangle(const Path& path, Join join, double miterLimit,
                    Overlap overlap = Overlap::Avoid) {
  StrokeLibrary library;
  StrokeDefinition rectangle = testing::rectangleStroke();
  rectangle.overlap = overlap;
  EXPECT_EQ(library.define("rect", rectangle), DefinitionError::None);
  Application app;
  app.path = path;
  app.width = WidthSpec::constant(30);
  app.join = join;
  app.miterLimit = miterLimit;
  Budget budget;
  Path out;
  EXPECT_EQ(strokeOutline(library, "rect", app, budget, out), StrokeError::None);
  return out;
}

Path zigzag(bool closed = false) {
  return polyline({{50, 50}, {250, 80}, {300, 250}, {150, 300}, {120, 180}}, closed);
}

// Rows 0.05 units apart, exact along each row. The outlines are about 1500 units long;
// Ghostscript's are rounded to 0.01 and its round joins flattened, so a few square units of
// difference remain.
constexpr double kStep = 0.05;
constexpr double kAllowed = 6;

void expectSameArea(const Path& ours, const Path& reference) {
  double difference = differenceArea(ours, reference, 0, 400, kStep);
  EXPECT_LT(difference, kAllowed);
  // And the comparison is sensitive: the reference against itself shifted by one unit differs.
  Path shifted = reference.transformed(graphics::Matrix::translation(1, 0));
  EXPECT_GT(differenceArea(shifted, reference, 0, 400, kStep), 10 * kAllowed);
}

TEST(RectangleFleshMatchesPostScriptStroke, MitreJoins) {
  expectSameArea(applyRectangle(zigzag(), Join::Miter, 10), pathFromOutline(testing::kZigzagMiter));
}

TEST(RectangleFleshMatchesPostScriptStroke, RoundJoins) {
  expectSameArea(applyRectangle(zigzag(), Join::Round, 10), pathFromOutline(testing::kZigzagRound));
}

TEST(RectangleFleshMatchesPostScriptStroke, BevelJoins) {
  expectSameArea(applyRectangle(zigzag(), Join::Bevel, 10), pathFromOutline(testing::kZigzagBevel));
}

TEST(RectangleFleshMatchesPostScriptStroke, MitresBeyondTheLimitBecomeBevels) {
  Path ours = applyRectangle(zigzag(), Join::Miter, 1.3);
  expectSameArea(ours, pathFromOutline(testing::kZigzagMiterLimit13));
  EXPECT_GT(differenceArea(ours, pathFromOutline(testing::kZigzagMiter), 0, 400, kStep),
            10 * kAllowed);
}

// With naive normals the segments' rectangles overlap on the inner side, but their union is
// still what `stroke` paints.
TEST(RectangleFleshMatchesPostScriptStroke, AllowOverlapPaintsTheSameUnion) {
  expectSameArea(applyRectangle(zigzag(), Join::Miter, 10, Overlap::Allow),
                 pathFromOutline(testing::kZigzagMiter));
  expectSameArea(applyRectangle(zigzag(), Join::Round, 10, Overlap::Allow),
                 pathFromOutline(testing::kZigzagRound));
  expectSameArea(applyRectangle(zigzag(), Join::Bevel, 10, Overlap::Allow),
                 pathFromOutline(testing::kZigzagBevel));
}

TEST(RectangleFleshMatchesPostScriptStroke, ClosedSubpathHasAJointAtTheClosingPoint) {
  expectSameArea(applyRectangle(zigzag(true), Join::Miter, 10),
                 pathFromOutline(testing::kClosedMiter));
}

TEST(RectangleFleshMatchesPostScriptStroke, SharpTurnDoesNotFoldOnTheInnerSide) {
  Path path = polyline({{50, 50}, {300, 60}, {60, 110}});
  expectSameArea(applyRectangle(path, Join::Round, 10), pathFromOutline(testing::kSharpTurnRound));
}

}  // namespace
}  // namespace sinew::skeletal

namespace sinew::skeletal {
namespace {

// A band (the rectangle with its middle half cut out) must paint the full stroke minus the
// half-width stroke, whatever the joint, fill rule, orientation or width sign: the joint caps
// at the inner radius are subtracted, not painted twice.
double bandArea(FillRule rule, Join join, double width) {
  StrokeDefinition d;
  Path band = testing::rectanglePath({0, -0.5}, {1, 0.5});
  band.append(rule == FillRule::EvenOdd
                  ? testing::rectanglePath({0, -0.25}, {1, 0.25})
                  : testing::polyline({{0, -0.25}, {0, 0.25}, {1, 0.25}, {1, -0.25}}, true));
  d.picture.push_back(FleshItem{band, rule, {}});
  StrokeLibrary library;
  library.define("band", d);
  Application app;
  app.path = zigzag();
  app.width = WidthSpec::constant(width);
  app.join = join;
  Budget budget;
  std::vector<FleshItem> out;
  EXPECT_EQ(applyStroke(library, "band", app, budget, out), StrokeError::None);
  return testing::coveredArea(out, 0, 400, kStep);
}

double rectangleArea(Join join, double width) {
  StrokeLibrary library;
  library.define("rect", testing::rectangleStroke());
  Application app;
  app.path = zigzag();
  app.width = WidthSpec::constant(width);
  app.join = join;
  Budget budget;
  std::vector<FleshItem> out;
  EXPECT_EQ(applyStroke(library, "rect", app, budget, out), StrokeError::None);
  return testing::coveredArea(out, 0, 400, kStep);
}

TEST(RectangleFleshMatchesPostScriptStroke, BandsSubtractTheirInnerJointCaps) {
  for (Join join : {Join::Round, Join::Miter, Join::Bevel}) {
    double expected = rectangleArea(join, 30) - rectangleArea(join, 15);
    for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
      for (double width : {30.0, -30.0}) {
        EXPECT_NEAR(bandArea(rule, join, width), expected, 3)
            << static_cast<int>(join) << " " << static_cast<int>(rule) << " " << width;
      }
    }
  }
}

}  // namespace
}  // namespace sinew::skeletal
