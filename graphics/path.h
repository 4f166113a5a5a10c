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

// How many of the path's points belong to an element with this verb.
constexpr int pointCount(Verb verb) { return verb == Verb::Cubic ? 3 : verb == Verb::Close ? 0 : 1; }

// One element of a path with what a walk along the path knows at it, as tiny-skia's
// PathSegmentsIter hands them out: the walkers need not track the current point themselves.
struct Segment {
  Verb verb;
  // The verb's own points: Move and Line 1, Cubic 3 (two controls, then the end), Close none.
  const Point* points;
  // The current point before this element: where a Line or Cubic begins and where a Close's
  // closing line begins. After closepath it is the closed subpath's start.
  Point start;
  // The start of the subpath this element belongs to (a Move's own point): where Close returns.
  // A segment after closepath begins a new subpath at the same point.
  Point subpathStart;
  // False only for the path's first element. Paths built by hand may begin with a Line or Cubic;
  // its start is then {0, 0}, and the vector writers make it a moveto instead.
  bool hasCurrentPoint;

  // The current point after this element.
  Point end() const {
    switch (verb) {
      case Verb::Move: case Verb::Line: return points[0];
      case Verb::Cubic: return points[2];
      case Verb::Close: break;
    }
    return subpathStart;
  }
};

// The elements of a path in order, as Segments: for (const Segment& s : segmentsOf(path)).
class SegmentRange {
 public:
  class Iterator {
   public:
    Iterator(const Verb* verb, const Verb* verbsEnd, const Point* points)
        : verb_(verb), verbsEnd_(verbsEnd), segment_{Verb::Move, points, {}, {}, false} {
      load();
    }
    const Segment& operator*() const { return segment_; }
    const Segment* operator->() const { return &segment_; }
    Iterator& operator++() {
      segment_.start = segment_.end();
      segment_.points += pointCount(segment_.verb);
      segment_.hasCurrentPoint = true;
      ++verb_;
      load();
      return *this;
    }
    bool operator==(const Iterator& other) const { return verb_ == other.verb_; }

   private:
    void load() {
      if (verb_ == verbsEnd_) return;
      segment_.verb = *verb_;
      if (segment_.verb == Verb::Move) segment_.subpathStart = segment_.points[0];
    }

    const Verb* verb_;
    const Verb* verbsEnd_;
    Segment segment_;
  };

  explicit SegmentRange(const Path& path) : path_(path) {}
  Iterator begin() const { return {verbsBegin(), verbsEnd(), path_.points().data()}; }
  Iterator end() const { return {verbsEnd(), verbsEnd(), nullptr}; }

 private:
  const Verb* verbsBegin() const { return path_.verbs().data(); }
  const Verb* verbsEnd() const { return path_.verbs().data() + path_.verbs().size(); }

  const Path& path_;
};

inline SegmentRange segmentsOf(const Path& path) { return SegmentRange(path); }
// The range refers to the path, which must outlive the loop.
SegmentRange segmentsOf(const Path&& path) = delete;

// Calls visit(verb, pointsOfVerb) for every element in order: for walks that need no start points.
template <typename Visitor>
void forEachSegment(const Path& path, Visitor&& visit) {
  for (const Segment& segment : segmentsOf(path)) visit(segment.verb, segment.points);
}

}  // namespace sinew::graphics
