#include "skeletal/interpolation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sinew::skeletal {
namespace {

double blend(const std::vector<double>& weights, const std::vector<double>& values) {
  double v = 0;
  for (size_t i = 0; i < values.size(); ++i) v += weights[i] * values[i];
  return v;
}

TEST(ExampleWeights, PassThroughTheExamples) {
  std::vector<double> knots{0.5, 1, 2, 4};
  for (auto method : {ExampleInterpolation::CatmullRom, ExampleInterpolation::Polynomial}) {
    for (size_t j = 0; j < knots.size(); ++j) {
      auto w = exampleWeights(knots, knots[j], method);
      for (size_t i = 0; i < w.size(); ++i) EXPECT_NEAR(w[i], i == j ? 1 : 0, 1e-12);
    }
  }
}

TEST(ExampleWeights, ReproduceLinearValuesAndSumToOne) {
  std::vector<double> knots{1, 2, 4, 5};
  std::vector<double> linear{3, 5, 9, 11};  // 2k + 1
  for (auto method : {ExampleInterpolation::CatmullRom, ExampleInterpolation::Polynomial}) {
    for (double k : {0.0, 1.5, 3.0, 4.7, 8.0}) {
      auto w = exampleWeights(knots, k, method);
      EXPECT_NEAR(blend(w, linear), 2 * k + 1, 1e-9) << k;
      EXPECT_NEAR(blend(w, {1, 1, 1, 1}), 1, 1e-12);
    }
  }
}

TEST(ExampleWeights, PolynomialReproducesAQuadraticCatmullRomDoesNot) {
  std::vector<double> knots{1, 2, 4};
  std::vector<double> square{1, 4, 16};
  EXPECT_NEAR(blend(exampleWeights(knots, 3, ExampleInterpolation::Polynomial), square), 9, 1e-9);
  EXPECT_GT(
      std::fabs(blend(exampleWeights(knots, 3, ExampleInterpolation::CatmullRom), square) - 9),
      0.1);
}

TEST(ExampleWeights, ExtrapolateLinearlyOutsideTheExamples) {
  std::vector<double> knots{1, 2, 4};
  std::vector<double> square{1, 4, 16};
  for (auto method : {ExampleInterpolation::CatmullRom, ExampleInterpolation::Polynomial}) {
    double at5 = blend(exampleWeights(knots, 5, method), square);
    double at6 = blend(exampleWeights(knots, 6, method), square);
    double at7 = blend(exampleWeights(knots, 7, method), square);
    EXPECT_NEAR(at7 - at6, at6 - at5, 1e-9);
  }
  // The polynomial's slope at k = 4 is 8.
  EXPECT_NEAR(blend(exampleWeights(knots, 5, ExampleInterpolation::Polynomial), square), 24, 1e-9);
}

TEST(ExampleWeights, OneKnotIsConstant) {
  EXPECT_EQ(exampleWeights({1}, 7, ExampleInterpolation::CatmullRom), std::vector<double>{1});
}

NumericTree pair(double a, double b) {
  return NumericTree::array({NumericTree::leaf(a), NumericTree::leaf(b)});
}

TEST(CatmullRomKeyframes, PassesThroughKeysAndClampsTime) {
  std::vector<NumericTree> keys{NumericTree::leaf(0), NumericTree::leaf(10), NumericTree::leaf(5)};
  NumericTree out;
  ASSERT_EQ(catmullRomKeyframes(keys, 1, out), KeyframeError::None);
  EXPECT_DOUBLE_EQ(out.number, 10);
  ASSERT_EQ(catmullRomKeyframes(keys, -3, out), KeyframeError::None);
  EXPECT_DOUBLE_EQ(out.number, 0);
  ASSERT_EQ(catmullRomKeyframes(keys, 99, out), KeyframeError::None);
  EXPECT_DOUBLE_EQ(out.number, 5);
  // Halfway through the first span the keys (0 duplicated, 0, 10, 5) weigh -1/16, 9/16, 9/16,
  // -1/16.
  ASSERT_EQ(catmullRomKeyframes(keys, 0.5, out), KeyframeError::None);
  EXPECT_NEAR(out.number, 9.0 / 16 * 10 - 1.0 / 16 * 5, 1e-12);
}

TEST(CatmullRomKeyframes, TwoKeysInterpolateLinearlyAtTheMiddle) {
  NumericTree out;
  ASSERT_EQ(catmullRomKeyframes({NumericTree::leaf(2), NumericTree::leaf(4)}, 0.5, out),
            KeyframeError::None);
  EXPECT_DOUBLE_EQ(out.number, 3);
}

TEST(CatmullRomKeyframes, NestedArraysKeepTheirShape) {
  NumericTree a = NumericTree::array({pair(0, 0), NumericTree::leaf(1)});
  NumericTree b = NumericTree::array({pair(10, 20), NumericTree::leaf(3)});
  NumericTree out;
  ASSERT_EQ(catmullRomKeyframes({a, b}, 0.5, out), KeyframeError::None);
  EXPECT_EQ(out, NumericTree::array({pair(5, 10), NumericTree::leaf(2)}));
}

TEST(CatmullRomKeyframes, RangeChecks) {
  NumericTree out;
  EXPECT_EQ(catmullRomKeyframes({NumericTree::leaf(1)}, 0, out), KeyframeError::RangeCheck);
  EXPECT_EQ(catmullRomKeyframes({pair(1, 2), NumericTree::leaf(1)}, 0, out),
            KeyframeError::RangeCheck);
  EXPECT_EQ(catmullRomKeyframes({pair(1, 2), NumericTree::array({NumericTree::leaf(1)})}, 0, out),
            KeyframeError::RangeCheck);
  EXPECT_EQ(catmullRomKeyframes({NumericTree::leaf(1), NumericTree::leaf(2)}, std::nan(""), out),
            KeyframeError::RangeCheck);
}

}  // namespace
}  // namespace sinew::skeletal
