// A private flattening of cubic Béziers for the rasterizer, kept under `internal` so it can be
// replaced by graphics/flatten.h once that exists.
//
// A cubic split into n equal steps of t deviates from its chords by at most max|B''| / (8 n²),
// and |B''| <= 6 max(|p0 - 2p1 + p2|, |p1 - 2p2 + p3|), so n = ceil(sqrt(0.75 M / tolerance))
// keeps every chord within `tolerance` of the curve. Points are evaluated directly from the
// polynomial (not by forward differences) so no error accumulates along long curves.
#pragma once

#include <algorithm>
#include <cmath>

#include "graphics/geometry.h"

namespace sinew::raster::internal {

// More steps than this buy nothing on any page we can render, and bound the work a single
// absurd curve can cause.
inline constexpr int kMaxCubicSteps = 4096;

inline int cubicFlatteningSteps(graphics::Point p0, graphics::Point p1, graphics::Point p2,
                                graphics::Point p3, double tolerance) {
  graphics::Point d1 = p0 - p1 * 2 + p2;
  graphics::Point d2 = p1 - p2 * 2 + p3;
  double m = std::max(graphics::length(d1), graphics::length(d2));
  // A non-finite curve is dropped by the rasterizer anyway; do no work for it.
  if (!std::isfinite(m)) return 1;
  if (!(tolerance > 0)) return kMaxCubicSteps;
  double n = std::ceil(std::sqrt(0.75 * m / tolerance));
  if (!(n >= 1)) return 1;
  return n > kMaxCubicSteps ? kMaxCubicSteps : static_cast<int>(n);
}

// Calls lineTo(point) for each chord end after p0, the last one being exactly p3.
template <typename LineTo>
void flattenCubic(graphics::Point p0, graphics::Point p1, graphics::Point p2, graphics::Point p3,
                  double tolerance, LineTo&& lineTo) {
  int steps = cubicFlatteningSteps(p0, p1, p2, p3, tolerance);
  for (int i = 1; i < steps; ++i) {
    double t = static_cast<double>(i) / steps;
    double s = 1 - t;
    double b0 = s * s * s, b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = t * t * t;
    lineTo(graphics::Point{b0 * p0.x + b1 * p1.x + b2 * p2.x + b3 * p3.x,
                           b0 * p0.y + b1 * p1.y + b2 * p2.y + b3 * p3.y});
  }
  lineTo(p3);
}

}  // namespace sinew::raster::internal
