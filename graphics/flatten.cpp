#include "graphics/flatten.h"

#include <algorithm>
#include <cmath>

namespace sinew::graphics {

namespace {

Point cubicAt(Point p0, Point p1, Point p2, Point p3, double t) {
  double u = 1 - t;
  double b0 = u * u * u, b1 = 3 * u * u * t, b2 = 3 * u * t * t, b3 = t * t * t;
  return {b0 * p0.x + b1 * p1.x + b2 * p2.x + b3 * p3.x, b0 * p0.y + b1 * p1.y + b2 * p2.y + b3 * p3.y};
}

// The total turn of the control polygon, in radians: an upper bound for the curve's.
double controlPolygonTurn(Point p0, Point p1, Point p2, Point p3) {
  double turn = 0;
  Point previous{};
  for (Point leg : {p1 - p0, p2 - p1, p3 - p2}) {
    if (leg.x == 0 && leg.y == 0) continue;
    if (previous.x != 0 || previous.y != 0)
      turn += std::fabs(std::atan2(cross(previous, leg), dot(previous, leg)));
    previous = leg;
  }
  return turn;
}

}  // namespace

int cubicSegmentCount(Point p0, Point p1, Point p2, Point p3, double tolerance, double offsetDistance,
                      int maxSegments) {
  // Wang: n uniform steps keep the chord within (3/4) * max|second difference| / n^2 of a cubic.
  Point d1 = p0 - p1 * 2 + p2;
  Point d2 = p1 - p2 * 2 + p3;
  double m = std::max(length(d1), length(d2));
  if (!std::isfinite(m)) return 1;
  if (!(tolerance > 0)) return maxSegments;
  double n = std::ceil(std::sqrt(0.75 * m / tolerance));
  if (offsetDistance > tolerance && std::isfinite(offsetDistance)) {
    double maxTurn = 2 * std::acos(1 - tolerance / offsetDistance);
    n = std::max(n, std::ceil(controlPolygonTurn(p0, p1, p2, p3) / maxTurn));
  }
  if (!(n >= 1)) return 1;
  if (n >= maxSegments) return maxSegments;
  return static_cast<int>(n);
}

void flattenCubic(Point p0, Point p1, Point p2, Point p3, double tolerance, std::vector<Point>& out,
                  double offsetDistance, int maxSegments) {
  int n = cubicSegmentCount(p0, p1, p2, p3, tolerance, offsetDistance, maxSegments);
  for (int i = 1; i < n; ++i) out.push_back(cubicAt(p0, p1, p2, p3, static_cast<double>(i) / n));
  out.push_back(p3);
}

Path flattenPath(const Path& path, double tolerance) {
  tolerance = usableFlatteningTolerance(tolerance);
  Path out;
  std::vector<Point> points;
  for (const Segment& s : segmentsOf(path)) {
    switch (s.verb) {
      case Verb::Move: out.moveTo(s.points[0]); break;
      case Verb::Line: out.lineTo(s.points[0]); break;
      case Verb::Cubic:
        points.clear();
        flattenCubic(s.start, s.points[0], s.points[1], s.points[2], tolerance, points);
        for (Point q : points) out.lineTo(q);
        break;
      case Verb::Close: out.close(); break;
    }
  }
  return out;
}

void flattenToContours(const Path& path, double tolerance, std::vector<std::vector<Point>>& contours) {
  tolerance = usableFlatteningTolerance(tolerance);
  contours.clear();
  std::vector<Point> contour;
  auto finish = [&] {
    // The closing point duplicates the start once a closepath has brought it back.
    if (contour.size() > 1 && contour.back() == contour.front()) contour.pop_back();
    if (contour.size() > 1) contours.push_back(contour);
    contour.clear();
  };
  for (const Segment& s : segmentsOf(path)) {
    switch (s.verb) {
      case Verb::Move:
        finish();
        contour.push_back(s.points[0]);
        break;
      case Verb::Line:
        if (contour.empty()) contour.push_back(s.start);
        contour.push_back(s.points[0]);
        break;
      case Verb::Cubic:
        if (contour.empty()) contour.push_back(s.start);
        flattenCubic(s.start, s.points[0], s.points[1], s.points[2], tolerance, contour);
        break;
      case Verb::Close: finish(); break;
    }
  }
  finish();
}

}  // namespace sinew::graphics
