#include "graphics/dash.h"

#include <algorithm>
#include <cmath>

namespace sinew::graphics {

namespace {

// Walks the pattern: which element is current, whether it is "on", and how much of it remains.
class DashCursor {
 public:
  DashCursor(const DashPattern& pattern, double cycleLength) : lengths_(pattern.lengths) {
    // With an odd count, one pass through the array flips on/off, so a full cycle is two passes.
    period_ = lengths_.size() % 2 == 0 ? lengths_.size() : 2 * lengths_.size();
    double phase = std::fmod(pattern.offset, cycleLength);
    if (!(phase >= 0)) phase = phase < 0 ? phase + cycleLength : 0;  // negative offsets, NaN
    remaining_ = lengths_[0];
    // At most one cycle of elements is skipped, and a cycle has a positive length.
    for (size_t steps = 0; steps < period_ && phase >= remaining_ && phase > 0; ++steps) {
      phase -= remaining_;
      advance();
    }
    remaining_ = std::max(0.0, remaining_ - phase);
  }
  bool on() const { return index_ % 2 == 0; }
  double remaining() const { return remaining_; }
  void consume(double distance) { remaining_ -= distance; }
  void advance() {
    index_ = (index_ + 1) % period_;
    remaining_ = lengths_[index_ % lengths_.size()];
  }

 private:
  const std::vector<double>& lengths_;
  size_t period_ = 0;
  size_t index_ = 0;
  double remaining_ = 0;
};

class Dasher {
 public:
  Dasher(std::vector<Polyline>& dashes, size_t& budget) : dashes_(dashes), budget_(budget) {}

  // Dashes start and end at original vertices (keeping their curve tangents) or between them.
  void begin(const PolylineVertex& vertex, Point direction) {
    current_ = Polyline{};
    current_.direction = direction;
    current_.vertices.push_back(vertex);
    drawing_ = true;
  }
  void extend(const PolylineVertex& vertex) {
    if (current_.vertices.back().point == vertex.point) return;
    current_.vertices.push_back(vertex);
  }
  void end() {
    if (drawing_) {
      dashes_.push_back(std::move(current_));
      ++ended_;
    }
    drawing_ = false;
  }
  size_t endedCount() const { return ended_; }
  bool drawing() const { return drawing_; }
  // Counts one pattern element; false once the budget is spent.
  bool spend() {
    if (budget_ == 0) return false;
    --budget_;
    return true;
  }

 private:
  std::vector<Polyline>& dashes_;
  size_t& budget_;
  Polyline current_;
  bool drawing_ = false;
  size_t ended_ = 0;
};

Point unitOr(Point v, Point fallback) {
  double l = length(v);
  return l > 0 && std::isfinite(l) ? v * (1 / l) : fallback;
}

// A dash end a fraction f of the way from a to b. Inside a flattened curve its tangent is
// interpolated between the vertices' tangents, so that its cap is square to the curve.
PolylineVertex pointBetween(const PolylineVertex& a, const PolylineVertex& b, double f) {
  PolylineVertex p{lerp(a.point, b.point, f)};
  bool curved = a.tangentOut.x != 0 || a.tangentOut.y != 0 || b.tangentIn.x != 0 || b.tangentIn.y != 0;
  if (curved) {
    Point chord = unitOr(b.point - a.point, {1, 0});
    Point tangent = lerp(unitOr(a.tangentOut, chord), unitOr(b.tangentIn, chord), f);
    p.tangentIn = p.tangentOut = unitOr(tangent, chord);
  }
  return p;
}

// Walks the segment a -> b, starting and ending dashes where pattern elements end. Returns false
// once the budget is spent.
bool dashSegment(const PolylineVertex& a, const PolylineVertex& b, DashCursor& cursor, Dasher& dasher) {
  Point direction = b.point - a.point;
  double segmentLength = length(direction);
  if (!std::isfinite(segmentLength)) {  // overflowing coordinates: nothing sensible to dash
    dasher.end();
    return true;
  }
  double position = 0;
  // Each pass ends a pattern element; the segment's remainder is consumed after the loop.
  while (cursor.remaining() <= segmentLength - position) {
    if (!dasher.spend()) return false;
    if (cursor.remaining() > 0 && position + cursor.remaining() == position) {
      // The pattern is too fine to move along a segment this long (1e300): nothing to draw.
      dasher.end();
      return true;
    }
    position += cursor.remaining();
    PolylineVertex p = position >= segmentLength ? b
                       : position <= 0           ? a
                                                 : pointBetween(a, b, position / segmentLength);
    if (cursor.on()) {
      dasher.extend(p);
      dasher.end();
    } else {
      bool curved = p.tangentOut.x != 0 || p.tangentOut.y != 0;
      dasher.begin(p, curved ? p.tangentOut : direction);
    }
    cursor.advance();
  }
  cursor.consume(segmentLength - position);
  if (dasher.drawing()) dasher.extend(b);
  return true;
}

}  // namespace

bool isDashingPattern(const DashPattern& pattern) {
  if (pattern.lengths.empty()) return false;
  double sum = 0;
  for (double length : pattern.lengths) {
    if (!(length >= 0) || !std::isfinite(length)) return false;
    sum += length;
  }
  return sum > 0 && std::isfinite(sum) && std::isfinite(pattern.offset);
}

void dashPolyline(const Polyline& line, const DashPattern& pattern, std::vector<Polyline>& dashes,
                  size_t& budget) {
  if (!isDashingPattern(pattern)) {  // nothing to cut with: the line stays solid
    dashes.push_back(line);
    return;
  }
  double sum = 0;
  for (double length : pattern.lengths) sum += length;
  DashCursor cursor(pattern, pattern.lengths.size() % 2 == 0 ? sum : 2 * sum);
  const auto& v = line.vertices;
  if (v.size() == 1) {  // a degenerate subpath is one dot, if the pattern is on where it starts
    if (cursor.on()) dashes.push_back(line);
    return;
  }
  Dasher dasher(dashes, budget);
  size_t segmentCount = line.closed ? v.size() : v.size() - 1;
  size_t firstDash = dashes.size();
  bool onAtStart = cursor.on();
  if (onAtStart) dasher.begin(v[0], v[1].point - v[0].point);
  for (size_t i = 0; i < segmentCount; ++i) {
    if (!dashSegment(v[i], v[(i + 1) % v.size()], cursor, dasher)) {
      dasher.end();
      return;
    }
  }
  if (line.closed && onAtStart && dasher.drawing()) {
    // On through the start of a closed subpath: as in Ghostscript the last dash continues into
    // the first, joined at the start point, or the whole subpath stays closed if it never broke.
    if (dasher.endedCount() == 0) {
      dashes.push_back(line);
      return;
    }
    dasher.end();
    Polyline last = std::move(dashes.back());
    dashes.pop_back();
    Polyline& first = dashes[firstDash];
    last.vertices.insert(last.vertices.end(), first.vertices.begin() + 1, first.vertices.end());
    first = std::move(last);
    return;
  }
  dasher.end();
}

}  // namespace sinew::graphics
