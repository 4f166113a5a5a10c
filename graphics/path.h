// A path as tiny-skia keeps it: an array of verbs and an array of points.
#pragma once

#include <cstdint>
#include <vector>

#include "graphics/geometry.h"

namespace sinew::graphics {

enum class Verb : uint8_t {
  Move,   // 1 point
  Line,   // 1 point
  Cubic,  // 3 points: two controls, then the end
  Close,  // 0 points; the current point returns to the subpath's start
};

enum class FillRule : uint8_t { NonZero, EvenOdd };

class Path {
 public:
  void moveTo(Point p);
  void lineTo(Point p);
  void cubicTo(Point c1, Point c2, Point end);
  void close();
  void clear() { verbs_.clear(); points_.clear(); }
  void append(const Path& other);

  bool empty() const { return verbs_.empty(); }
  const std::vector<Verb>& verbs() const { return verbs_; }
  const std::vector<Point>& points() const { return points_; }
  bool hasCurrentPoint() const { return !points_.empty(); }
  // The current point; after Close it is the start of the closed subpath.
  Point currentPoint() const { return current_; }
  Point subpathStart() const { return start_; }

  Path transformed(const Matrix& m) const;
  // Bounds of all points (control points included), as PostScript's pathbbox reports them.
  bool bounds(Point& min, Point& max) const;

 private:
  std::vector<Verb> verbs_;
  std::vector<Point> points_;
  Point current_{};
  Point start_{};
};

// Calls visit(verb, pointsOfVerb) for every element in order.
template <typename Visitor>
void forEachSegment(const Path& path, Visitor&& visit) {
  const Point* p = path.points().data();
  for (Verb v : path.verbs()) {
    visit(v, p);
    switch (v) {
      case Verb::Move: case Verb::Line: p += 1; break;
      case Verb::Cubic: p += 3; break;
      case Verb::Close: break;
    }
  }
}

}  // namespace sinew::graphics
