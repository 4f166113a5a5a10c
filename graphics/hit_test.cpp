#include "graphics/hit_test.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "graphics/flatten.h"

namespace sinew::graphics {

namespace {

using Contours = std::vector<std::vector<Point>>;

// The winding number of the contours around p (each contour implicitly closed).
int windingNumber(const Contours& contours, Point p) {
  int winding = 0;
  for (const auto& c : contours) {
    for (size_t i = 0, n = c.size(); i < n; ++i) {
      Point a = c[i], b = c[(i + 1) % n];
      double side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
      if (a.y <= p.y) {
        if (b.y > p.y && side > 0) ++winding;
      } else if (b.y <= p.y && side < 0) {
        --winding;
      }
    }
  }
  return winding;
}

bool inside(const Contours& contours, FillRule rule, Point p) {
  int w = windingNumber(contours, p);
  return rule == FillRule::EvenOdd ? (w & 1) != 0 : w != 0;
}

double cross(Point o, Point a, Point b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Segments ab and cd cross at a point interior to both (touching and collinear overlap do not count).
bool properlyCross(Point a, Point b, Point c, Point d) {
  double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Only edges of p within q's bounding box are tried against q's edges, so that a pixel aperture
// costs one pass over the fill.
bool anyEdgesCross(const Contours& p, const Contours& q) {
  Point lo = q[0][0], hi = q[0][0];
  for (const auto& e : q)
    for (Point v : e) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
    }
  for (const auto& c : p)
    for (size_t i = 0, n = c.size(); i < n; ++i) {
      Point a = c[i], b = c[(i + 1) % n];
      if (std::max(a.x, b.x) < lo.x || std::min(a.x, b.x) > hi.x || std::max(a.y, b.y) < lo.y ||
          std::min(a.y, b.y) > hi.y)
        continue;
      for (const auto& e : q)
        for (size_t j = 0, m = e.size(); j < m; ++j)
          if (properlyCross(a, b, e[j], e[(j + 1) % m])) return true;
    }
  return false;
}

// A point just inside the aperture near each of its vertices, so that an aperture whose edge lies
// on the fill's boundary is not taken as overlapping it.
std::vector<Point> probePoints(const Contours& contours) {
  std::vector<Point> probes;
  for (const auto& c : contours) {
    if (c.size() < 3) continue;
    Point centroid{0, 0};
    for (Point p : c) centroid = centroid + p;
    centroid = centroid * (1.0 / static_cast<double>(c.size()));
    probes.push_back(centroid);
    for (Point p : c) probes.push_back(lerp(p, centroid, 1e-6));
  }
  return probes;
}

}  // namespace

bool fillOverlaps(const Path& fill, FillRule rule, const Path& aperture, double tolerance) {
  Contours fillContours, apertureContours;
  flattenToContours(fill, tolerance, fillContours);
  flattenToContours(aperture, tolerance, apertureContours);
  if (fillContours.empty() || apertureContours.empty()) return false;
  if (anyEdgesCross(fillContours, apertureContours)) return true;
  for (Point p : probePoints(apertureContours))
    if (inside(fillContours, rule, p) && inside(apertureContours, FillRule::NonZero, p)) return true;
  for (Point p : probePoints(fillContours))
    if (inside(apertureContours, FillRule::NonZero, p) && inside(fillContours, rule, p)) return true;
  return false;
}

Path pixelAperture(Point devicePoint) {
  double x = std::floor(devicePoint.x), y = std::floor(devicePoint.y);
  Path p;
  p.moveTo({x, y});
  p.lineTo({x + 1, y});
  p.lineTo({x + 1, y + 1});
  p.lineTo({x, y + 1});
  p.close();
  return p;
}

}  // namespace sinew::graphics
