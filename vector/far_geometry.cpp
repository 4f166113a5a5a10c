#include "vector/far_geometry.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace sinew::vector {

using graphics::Point;
using graphics::Verb;

namespace {

// An edge of a closed polygon ending at `end`; cubic edges carry their two control points.
struct Edge {
  bool cubic = false;
  Point control1, control2, end;
};

bool inside(Point p, const Box& box) {
  return p.x >= box.minX && p.x <= box.maxX && p.y >= box.minY && p.y <= box.maxY;
}

// Midpoints and interpolation written so that no intermediate overflows near DBL_MAX.
Point midpoint(Point a, Point b) { return {a.x * 0.5 + b.x * 0.5, a.y * 0.5 + b.y * 0.5}; }
Point interpolate(Point a, Point b, double t) { return {a.x * (1 - t) + b.x * t, a.y * (1 - t) + b.y * t}; }

enum class HullPlace { Inside, Outside, Crossing };

HullPlace placeOfHull(const Point (&p)[4], const Box& box) {
  double minX = p[0].x, maxX = p[0].x, minY = p[0].y, maxY = p[0].y;
  for (const Point& q : p) {
    minX = std::min(minX, q.x);
    maxX = std::max(maxX, q.x);
    minY = std::min(minY, q.y);
    maxY = std::max(maxY, q.y);
  }
  if (minX >= box.minX && maxX <= box.maxX && minY >= box.minY && maxY <= box.maxY) return HullPlace::Inside;
  if (maxX < box.minX || minX > box.maxX || maxY < box.minY || minY > box.maxY) return HullPlace::Outside;
  return HullPlace::Crossing;
}

void appendCubic(std::vector<Edge>& edges, const Point (&p)[4], const Box& box, int depth) {
  constexpr int kMaxDepth = 40;  // pieces a trillionth of the curve; far from the page by then
  const HullPlace place = placeOfHull(p, box);
  if (place == HullPlace::Inside) {
    edges.push_back({true, p[1], p[2], p[3]});
    return;
  }
  if (place == HullPlace::Outside || depth >= kMaxDepth) {
    edges.push_back({false, {}, {}, p[3]});
    return;
  }
  // de Casteljau at t = 1/2.
  const Point ab = midpoint(p[0], p[1]), bc = midpoint(p[1], p[2]), cd = midpoint(p[2], p[3]);
  const Point abc = midpoint(ab, bc), bcd = midpoint(bc, cd), middle = midpoint(abc, bcd);
  const Point first[4] = {p[0], ab, abc, middle};
  const Point second[4] = {middle, bcd, cd, p[3]};
  appendCubic(edges, first, box, depth + 1);
  appendCubic(edges, second, box, depth + 1);
}

// One side of the box as a half-plane: coordinate `axis` (0 x, 1 y) kept >= or <= `limit`.
struct HalfPlane {
  int axis;
  double limit;
  bool keepBelow;
  bool contains(Point p) const {
    const double v = axis == 0 ? p.x : p.y;
    return keepBelow ? v <= limit : v >= limit;
  }
  Point crossing(Point a, Point b) const {
    const double va = axis == 0 ? a.x : a.y, vb = axis == 0 ? b.x : b.y;
    Point p = interpolate(a, b, (limit - va) / (vb - va));
    (axis == 0 ? p.x : p.y) = limit;  // exact on the side despite rounding
    return p;
  }
};

// Sutherland-Hodgman against one half-plane; edges[i] runs from edges[i-1].end (cyclically).
// Cubic edges are only ever wholly inside the box, so they are kept or, never, cut.
std::vector<Edge> clipToHalfPlane(const std::vector<Edge>& edges, const HalfPlane& side) {
  std::vector<Edge> out;
  if (edges.empty()) return out;
  Point start = edges.back().end;
  for (const Edge& edge : edges) {
    const bool startIn = side.contains(start), endIn = side.contains(edge.end);
    if (startIn && endIn) {
      out.push_back(edge);
    } else if (startIn) {
      out.push_back({false, {}, {}, side.crossing(start, edge.end)});
    } else if (endIn) {
      out.push_back({false, {}, {}, side.crossing(start, edge.end)});
      out.push_back({false, {}, {}, edge.end});
    }
    start = edge.end;
  }
  return out;
}

void appendClippedSubpath(graphics::Path& out, Point start, const std::vector<Edge>& edges, const Box& box) {
  std::vector<Edge> polygon = edges;
  polygon.push_back({false, {}, {}, start});  // the closing edge filling adds
  const HalfPlane sides[4] = {{0, box.minX, false}, {0, box.maxX, true}, {1, box.minY, false}, {1, box.maxY, true}};
  for (const HalfPlane& side : sides) polygon = clipToHalfPlane(polygon, side);
  if (polygon.size() < 2) return;
  out.moveTo(polygon.back().end);
  for (const Edge& edge : polygon) {
    if (edge.cubic) out.cubicTo(edge.control1, edge.control2, edge.end);
    else out.lineTo(edge.end);
  }
  out.close();
}

}  // namespace

Box farBox(const graphics::Page& page) {
  const double margin = 4.0 * std::max({page.widthPixels, page.heightPixels, 1});
  return {-margin, -margin, page.widthPixels + margin, page.heightPixels + margin};
}

bool reachesOutside(const graphics::Path& path, const Box& box) {
  return std::any_of(path.points().begin(), path.points().end(), [&](Point p) { return !inside(p, box); });
}

graphics::Path clippedToBox(const graphics::Path& path, const Box& box) {
  graphics::Path out;
  std::vector<Edge> edges;
  // The subpath's start as the writers write it: they make a segment without a current point a
  // moveto to its end, so such a subpath returns there at closepath, not to the walk's {0, 0}.
  Point start{};
  bool closed = false;  // whether the last element was a closepath
  auto flush = [&] {
    if (!edges.empty()) appendClippedSubpath(out, start, edges, box);
    edges.clear();
  };
  for (const graphics::Segment& s : graphics::segmentsOf(path)) {
    const bool afterClose = std::exchange(closed, s.verb == Verb::Close);
    switch (s.verb) {
      case Verb::Move:
        flush();
        start = s.points[0];
        break;
      case Verb::Line:
      case Verb::Cubic:
        if (!s.hasCurrentPoint) {  // a segment without a current point starts a subpath, as the writers do
          start = s.end();
        } else if (s.verb == Verb::Line) {
          edges.push_back({false, {}, {}, s.points[0]});
        } else {
          const Point control[4] = {afterClose ? start : s.start, s.points[0], s.points[1], s.points[2]};
          appendCubic(edges, control, box, 0);
        }
        break;
      case Verb::Close:
        // The subpath ends; a following segment continues from its start, as a new subpath.
        flush();
        break;
    }
  }
  flush();
  return out;
}

}  // namespace sinew::vector
