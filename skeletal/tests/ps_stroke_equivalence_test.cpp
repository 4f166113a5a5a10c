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

Path applyRectangle(const Path& path, Join join, double miterLimit) {
  StrokeLibrary library;
  EXPECT_EQ(library.define("rect", testing::rectangleStroke()), DefinitionError::None);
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

// Rows 0.05 units apart, exact along each row. The outlines are about 1500 units long; Ghostscript's
// are rounded to 0.01 and its round joins flattened, so a few square units of difference remain.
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
  EXPECT_GT(differenceArea(ours, pathFromOutline(testing::kZigzagMiter), 0, 400, kStep), 10 * kAllowed);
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
