#include "skeletal/interpolation.h"

#include <algorithm>
#include <cmath>

namespace sinew::skeletal {

namespace {

// Weights of the tangent at knot j (the Catmull-Rom finite difference).
std::vector<double> tangentWeights(const std::vector<double>& knots, size_t j) {
  size_t n = knots.size();
  std::vector<double> w(n, 0.0);
  size_t before = j == 0 ? 0 : j - 1;
  size_t after = j + 1 == n ? j : j + 1;
  double span = knots[after] - knots[before];
  w[after] += 1 / span;
  w[before] -= 1 / span;
  return w;
}

std::vector<double> catmullRomWeights(const std::vector<double>& knots, double k) {
  size_t n = knots.size();
  std::vector<double> w(n, 0.0);
  if (k <= knots.front() || k >= knots.back()) {
    size_t end = k <= knots.front() ? 0 : n - 1;
    std::vector<double> tangent = tangentWeights(knots, end);
    for (size_t j = 0; j < n; ++j) w[j] = tangent[j] * (k - knots[end]);
    w[end] += 1;
    return w;
  }
  size_t i =
      static_cast<size_t>(std::upper_bound(knots.begin(), knots.end(), k) - knots.begin()) - 1;
  i = std::min(i, n - 2);
  double h = knots[i + 1] - knots[i];
  double t = (k - knots[i]) / h, t2 = t * t, t3 = t2 * t;
  double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  std::vector<double> m0 = tangentWeights(knots, i), m1 = tangentWeights(knots, i + 1);
  for (size_t j = 0; j < n; ++j) w[j] = h * (h10 * m0[j] + h11 * m1[j]);
  w[i] += h00;
  w[i + 1] += h01;
  return w;
}

double lagrangeBasis(const std::vector<double>& knots, size_t j, double x) {
  double value = 1;
  for (size_t m = 0; m < knots.size(); ++m) {
    if (m != j) value *= (x - knots[m]) / (knots[j] - knots[m]);
  }
  return value;
}

// d/dx of basis j at the knot `a` itself (where the usual product-rule form divides by zero).
double lagrangeBasisSlopeAtKnot(const std::vector<double>& knots, size_t j, size_t a) {
  if (j == a) {
    double sum = 0;
    for (size_t m = 0; m < knots.size(); ++m) {
      if (m != a) sum += 1 / (knots[a] - knots[m]);
    }
    return sum;
  }
  double value = 1 / (knots[j] - knots[a]);
  for (size_t m = 0; m < knots.size(); ++m) {
    if (m != j && m != a) value *= (knots[a] - knots[m]) / (knots[j] - knots[m]);
  }
  return value;
}

std::vector<double> polynomialWeights(const std::vector<double>& knots, double k) {
  size_t n = knots.size();
  std::vector<double> w(n, 0.0);
  if (k < knots.front() || k > knots.back()) {
    size_t end = k < knots.front() ? 0 : n - 1;
    for (size_t j = 0; j < n; ++j) {
      w[j] = (j == end ? 1.0 : 0.0) + lagrangeBasisSlopeAtKnot(knots, j, end) * (k - knots[end]);
    }
    return w;
  }
  for (size_t j = 0; j < n; ++j) w[j] = lagrangeBasis(knots, j, k);
  return w;
}

bool sameShape(const NumericTree& a, const NumericTree& b) {
  if (a.isArray != b.isArray) return false;
  if (!a.isArray) return true;
  if (a.elements.size() != b.elements.size()) return false;
  for (size_t i = 0; i < a.elements.size(); ++i) {
    if (!sameShape(a.elements[i], b.elements[i])) return false;
  }
  return true;
}

NumericTree blend(const NumericTree* keys[4], const double weights[4]) {
  if (!keys[0]->isArray) {
    double v = 0;
    for (int i = 0; i < 4; ++i) v += weights[i] * keys[i]->number;
    return NumericTree::leaf(v);
  }
  NumericTree out = NumericTree::array({});
  out.elements.reserve(keys[0]->elements.size());
  for (size_t e = 0; e < keys[0]->elements.size(); ++e) {
    const NumericTree* children[4];
    for (int i = 0; i < 4; ++i) children[i] = &keys[i]->elements[e];
    out.elements.push_back(blend(children, weights));
  }
  return out;
}

}  // namespace

std::vector<double> exampleWeights(const std::vector<double>& knots, double k,
                                   ExampleInterpolation method) {
  if (knots.size() == 1) return {1.0};
  return method == ExampleInterpolation::Polynomial ? polynomialWeights(knots, k)
                                                    : catmullRomWeights(knots, k);
}

KeyframeError catmullRomKeyframes(const std::vector<NumericTree>& keys, double t,
                                  NumericTree& out) {
  if (keys.size() < 2 || std::isnan(t)) return KeyframeError::RangeCheck;
  for (const NumericTree& key : keys) {
    if (!sameShape(key, keys.front())) return KeyframeError::RangeCheck;
  }
  double last = static_cast<double>(keys.size() - 1);
  t = std::clamp(t, 0.0, last);
  size_t i = std::min(static_cast<size_t>(t), keys.size() - 2);
  double s = t - static_cast<double>(i), s2 = s * s, s3 = s2 * s;
  const NumericTree* four[4] = {&keys[i == 0 ? 0 : i - 1], &keys[i], &keys[i + 1],
                                &keys[std::min(i + 2, keys.size() - 1)]};
  const double weights[4] = {0.5 * (-s + 2 * s2 - s3), 0.5 * (2 - 5 * s2 + 3 * s3),
                             0.5 * (s + 4 * s2 - 3 * s3), 0.5 * (-s2 + s3)};
  out = blend(four, weights);
  return KeyframeError::None;
}

}  // namespace sinew::skeletal
