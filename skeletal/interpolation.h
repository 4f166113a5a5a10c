// Interpolation across examples (§4) and keyframes (§7). Both are linear in the values, so the
// example case returns weights and the caller blends whole pictures with them.
#pragma once

#include <vector>

#include "skeletal/stroke_definition.h"

namespace sinew::skeletal {

// Weights w_j with value(k) = sum_j w_j value_j for values given at `knots` (ascending, distinct).
// CatmullRom: piecewise cubic Hermite with Catmull-Rom tangents (finite differences over the
// neighbouring knots, one-sided at the ends); Polynomial: the Lagrange polynomial through all
// knots. Outside the knots both extrapolate linearly along the end tangent.
std::vector<double> exampleWeights(const std::vector<double>& knots, double k,
                                   ExampleInterpolation method);

// A number or an array of such trees: the keys of `catmullrom`.
struct NumericTree {
  bool isArray = false;
  double number = 0;
  std::vector<NumericTree> elements;

  static NumericTree leaf(double v) { return NumericTree{false, v, {}}; }
  static NumericTree array(std::vector<NumericTree> e) {
    return NumericTree{true, 0, std::move(e)};
  }
  friend bool operator==(const NumericTree&, const NumericTree&) = default;
};

enum class KeyframeError { None, RangeCheck };

// keys t catmullrom value: keys at times 0..n-1 (n >= 2, all of one shape), t clamped to
// [0, n-1], end keys duplicated. Fewer than two keys, shapes that differ, or t NaN: RangeCheck.
KeyframeError catmullRomKeyframes(const std::vector<NumericTree>& keys, double t, NumericTree& out);

}  // namespace sinew::skeletal
