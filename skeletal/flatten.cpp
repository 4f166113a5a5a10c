#include "skeletal/flatten.h"

#include <algorithm>
#include <cmath>

namespace sinew::skeletal {

using graphics::Point;

namespace {

// Chords for a cubic: the count from the second differences of the control polygon bounds the
// chord error by `tolerance` (Wang's formula).
int chordsForCubic(Point p0, Point c1, Point c2, Point p3, double tolerance) {
  Point dd1 = p0 - c1 * 2 + c2;
  Point dd2 = c1 - c2 * 2 + p3;
  double m = std::max(graphics::length(dd1), graphics::length(dd2));
  if (!(m > 0) || !(tolerance > 0)) return 1;
  double n = std::ceil(std::sqrt(0.75 * m / tolerance));
  return static_cast<int>(std::clamp(n, 1.0, 4096.0));
}

}  // namespace

std::vector<Polyline> flattenForFill(const graphics::Path& path, double tolerance) {
  std::vector<Polyline> out;
  Point current{0, 0};
  graphics::forEachSegment(path, [&](graphics::Verb verb, const Point* p) {
    switch (verb) {
      case graphics::Verb::Move:
        out.push_back({p[0]});
        current = p[0];
        break;
      case graphics::Verb::Line:
        if (out.empty()) out.push_back({current});
        out.back().push_back(p[0]);
        current = p[0];
        break;
      case graphics::Verb::Cubic: {
        if (out.empty()) out.push_back({current});
        int n = chordsForCubic(current, p[0], p[1], p[2], tolerance);
        for (int i = 1; i <= n; ++i) {
          double t = static_cast<double>(i) / n, s = 1 - t;
          out.back().push_back(current * (s * s * s) + p[0] * (3 * s * s * t) +
                               p[1] * (3 * s * t * t) + p[2] * (t * t * t));
        }
        current = p[2];
        break;
      }
      case graphics::Verb::Close:
        if (!out.empty()) {
          current = out.back().front();
          out.push_back({current});  // a later segment starts a new subpath here
        }
        break;
    }
  });
  std::erase_if(out, [](const Polyline& l) { return l.size() < 2; });
  return out;
}

int windingNumber(const std::vector<Polyline>& polylines, Point p) {
  int winding = 0;
  for (const Polyline& line : polylines) {
    for (size_t i = 0; i < line.size(); ++i) {
      Point a = line[i], b = line[(i + 1) % line.size()];
      if ((a.y <= p.y) == (b.y <= p.y)) continue;
      double side = graphics::cross(b - a, p - a);
      if (b.y > a.y && side > 0) ++winding;
      if (b.y <= a.y && side < 0) --winding;
    }
  }
  return winding;
}

}  // namespace sinew::skeletal
