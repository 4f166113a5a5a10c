#include "graphics/polyline.h"

#include <cmath>

#include "graphics/flatten.h"

namespace sinew::graphics {

namespace {

// Below this cosine of the turn between two chords a curve is treated as having a corner (a cusp).
constexpr double kSmoothTurnCosine = 0.5;

Point unit(Point v) { return v * (1 / length(v)); }

// The tangent at an interior vertex of a flattened curve: the bisector of its two chords.
void estimateTangent(std::vector<PolylineVertex>& vertices, size_t i) {
  Point in = unit(vertices[i].point - vertices[i - 1].point);
  Point out = unit(vertices[i + 1].point - vertices[i].point);
  Point tangent = in + out;
  if (!(dot(in, out) >= kSmoothTurnCosine) || !std::isfinite(tangent.x) || !std::isfinite(tangent.y)) return;
  vertices[i].tangentIn = vertices[i].tangentOut = unit(tangent);
}

// The direction a cubic leaves p0 in: towards the first control point distinct from p0.
Point startTangent(Point p0, Point p1, Point p2, Point p3) {
  for (Point q : {p1, p2, p3}) {
    Point d = q - p0;
    if (d.x != 0 || d.y != 0) return std::isfinite(d.x) && std::isfinite(d.y) ? d : Point{};
  }
  return {};
}

class PolylineBuilder {
 public:
  explicit PolylineBuilder(std::vector<Polyline>& out) : out_(out) {}

  void start(Point p) {
    finish();
    current_ = Polyline{};
    active_ = false;
    add(p, false);
  }
  // A segment (or closepath) makes the subpath strokeable even if it has no extent.
  void markDrawn() { active_ = true; }
  // Returns whether a new vertex was added (false for a repeat or a non-finite point).
  bool add(Point p, bool inCurve) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    auto& vertices = current_.vertices;
    if (!vertices.empty() && vertices.back().point == p) {
      vertices.back().inCurve = vertices.back().inCurve && inCurve;
      return false;
    }
    vertices.push_back({p, inCurve});
    return true;
  }
  bool empty() const { return current_.vertices.empty(); }
  PolylineVertex& last() { return current_.vertices.back(); }
  void close() {
    current_.closed = true;
    active_ = true;
    auto& vertices = current_.vertices;
    if (vertices.size() > 1 && vertices.back().point == vertices.front().point) {
      vertices.front().tangentIn = vertices.back().tangentIn;
      vertices.pop_back();
    }
    finish();
  }
  // A curve that ends up with extent gets its end tangents on its end vertices.
  void addCurve(const std::vector<Point>& points, Point tangentOut, Point tangentIn) {
    if (empty()) return;
    size_t startIndex = current_.vertices.size() - 1;
    bool added = false;
    for (size_t i = 0; i < points.size(); ++i) added = add(points[i], i + 1 < points.size()) || added;
    if (!added) return;
    auto& vertices = current_.vertices;
    vertices[startIndex].tangentOut = tangentOut;
    last().inCurve = false;
    last().tangentIn = tangentIn;
    for (size_t i = startIndex + 1; i + 1 < vertices.size(); ++i) estimateTangent(vertices, i);
  }
  void finish() {
    if (active_ && !current_.vertices.empty()) out_.push_back(std::move(current_));
    current_ = Polyline{};
    active_ = false;
  }

 private:
  std::vector<Polyline>& out_;
  Polyline current_;
  bool active_ = false;
};

}  // namespace

std::vector<Polyline> flattenToPolylines(const Path& path, double tolerance, double offsetDistance) {
  tolerance = usableFlatteningTolerance(tolerance);
  std::vector<Polyline> lines;
  PolylineBuilder builder(lines);
  std::vector<Point> curvePoints;
  bool open = false;  // whether the builder holds the subpath the walk is in
  auto ensureOpen = [&](Point start) {
    if (!open) builder.start(start);
    open = true;
  };
  for (const Segment& s : segmentsOf(path)) {
    const Point* p = s.points;
    switch (s.verb) {
      case Verb::Move:
        builder.start(p[0]);
        open = true;
        break;
      case Verb::Line:
        ensureOpen(s.start);
        builder.markDrawn();
        builder.add(p[0], false);
        break;
      case Verb::Cubic:
        ensureOpen(s.start);
        builder.markDrawn();
        curvePoints.clear();
        flattenCubic(s.start, p[0], p[1], p[2], tolerance, curvePoints, offsetDistance);
        builder.addCurve(curvePoints, startTangent(s.start, p[0], p[1], p[2]),
                         startTangent(p[2], p[1], p[0], s.start) * -1);
        break;
      case Verb::Close:
        if (!open) break;
        builder.close();
        open = false;
        break;
    }
  }
  builder.finish();
  return lines;
}

double polylineLength(const Polyline& line) {
  const auto& v = line.vertices;
  double total = 0;
  for (size_t i = 1; i < v.size(); ++i) total += length(v[i].point - v[i - 1].point);
  if (line.closed && v.size() > 1) total += length(v.front().point - v.back().point);
  return total;
}

}  // namespace sinew::graphics
