#include <gtest/gtest.h>

#include <cmath>

#include "skeletal/stroke_definition.h"
#include "tests/test_support.h"

namespace sinew::skeletal {
namespace {

using testing::rectanglePath;
using testing::rectangleStroke;

TEST(StrokeDefinition, RectangleIsValid) {
  EXPECT_EQ(rectangleStroke().validate(), DefinitionError::None);
}

TEST(StrokeDefinition, RangecheckCases) {
  StrokeDefinition d = rectangleStroke();
  d.backbone1 = d.backbone0;
  EXPECT_EQ(d.validate(), DefinitionError::ZeroLengthBackbone);
  d = rectangleStroke();
  d.thickness = 0;
  EXPECT_EQ(d.validate(), DefinitionError::BadThickness);
  d.thickness = -1;
  EXPECT_EQ(d.validate(), DefinitionError::BadThickness);
  d = rectangleStroke();
  d.thickness = std::nan("");
  EXPECT_EQ(d.validate(), DefinitionError::NonFiniteCoordinate);
  d = rectangleStroke();
  d.maxDepth = -1;
  EXPECT_EQ(d.validate(), DefinitionError::BadMaxDepth);
  d = rectangleStroke();
  d.minSize = -0.5;
  EXPECT_EQ(d.validate(), DefinitionError::BadMinSize);
  d = rectangleStroke();
  d.picture.push_back(
      SubStrokeApplication{"x", testing::polyline({{0, 0}, {1, 0}}), WidthSpec{{}}, 0});
  EXPECT_EQ(d.validate(), DefinitionError::BadWidth);
}

TEST(StrokeDefinition, ExamplesMustMatchTheBasePicture) {
  StrokeDefinition d = rectangleStroke();
  d.examples.push_back({3, {FleshItem{rectanglePath({0, -0.5}, {3, 0.5}), FillRule::NonZero, {}}}});
  EXPECT_EQ(d.validate(), DefinitionError::None);

  StrokeDefinition extraItem = d;
  extraItem.examples[0].picture.push_back(extraItem.examples[0].picture[0]);
  EXPECT_EQ(extraItem.validate(), DefinitionError::ExampleMismatch);

  StrokeDefinition otherPoints = d;
  otherPoints.examples[0].picture[0] =
      FleshItem{testing::polyline({{0, 0}, {1, 0}, {1, 1}}, true), FillRule::NonZero, {}};
  EXPECT_EQ(otherPoints.validate(), DefinitionError::ExampleMismatch);

  StrokeDefinition duplicateOfBase = d;
  duplicateOfBase.examples[0].k = 1;
  EXPECT_EQ(duplicateOfBase.validate(), DefinitionError::BadExampleFactor);

  StrokeDefinition negative = d;
  negative.examples[0].k = -2;
  EXPECT_EQ(negative.validate(), DefinitionError::BadExampleFactor);
}

TEST(StrokeDefinition, DefaultFrameIsTheBoundingBoxCentreLine) {
  StrokeDefinition d;
  d.picture.push_back(FleshItem{rectanglePath({2, 10}, {12, 14}), FillRule::NonZero, {}});
  ASSERT_EQ(setDefaultFrame(d), DefinitionError::None);
  EXPECT_EQ(d.backbone0, (Point{2, 12}));
  EXPECT_EQ(d.backbone1, (Point{12, 12}));
  EXPECT_DOUBLE_EQ(d.thickness, 4);

  StrokeDefinition empty;
  EXPECT_EQ(setDefaultFrame(empty), DefinitionError::EmptyPicture);
  StrokeDefinition flat;
  flat.picture.push_back(FleshItem{testing::polyline({{0, 0}, {5, 0}}), FillRule::NonZero, {}});
  EXPECT_EQ(setDefaultFrame(flat), DefinitionError::BadThickness);
}

TEST(StrokeLibrary, RefusesInvalidDefinitionsAndKeepsTheOldOne) {
  StrokeLibrary library;
  ASSERT_EQ(library.define("r", rectangleStroke()), DefinitionError::None);
  auto before = library.find("r");
  StrokeDefinition bad = rectangleStroke();
  bad.thickness = 0;
  EXPECT_EQ(library.define("r", bad), DefinitionError::BadThickness);
  EXPECT_EQ(library.find("r"), before);
  EXPECT_EQ(library.find("missing"), nullptr);
}

TEST(WidthSpec, ProfileIsLinearBetweenEvenSamples) {
  WidthSpec w{{10, 30, -10}};
  EXPECT_DOUBLE_EQ(w.at(0), 10);
  EXPECT_DOUBLE_EQ(w.at(0.25), 20);
  EXPECT_DOUBLE_EQ(w.at(0.75), 10);
  EXPECT_DOUBLE_EQ(w.at(2), -10);
  EXPECT_DOUBLE_EQ(WidthSpec({{1, -1}}).meanMagnitude(), 0.5);
  EXPECT_DOUBLE_EQ(w.maxMagnitude(), 30);
}

}  // namespace
}  // namespace sinew::skeletal
