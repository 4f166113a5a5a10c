#include "skeletal/flatten.h"

#include <algorithm>

#include "graphics/flatten.h"

namespace sinew::skeletal {

using graphics::Point;

namespace {

// Anchor regions and cross sections need no finer chords than the rasterizer's.
constexpr int kMaxChordsPerCurve = 4096;

}  // namespace

std::vector<Polyline> flattenForFill(const graphics::Path& path, double tolerance) {
  std::vector<Polyline> out;
  for (const graphics::Segment& s : graphics::segmentsOf(path)) {
    const Point* p = s.points;
    switch (s.verb) {
      case graphics::Verb::Move: out.push_back({p[0]}); break;
      case graphics::Verb::Line:
        if (out.empty()) out.push_back({s.start});
        out.back().push_back(p[0]);
        break;
      case graphics::Verb::Cubic:
        if (out.empty()) out.push_back({s.start});
        graphics::flattenCubic(s.start, p[0], p[1], p[2], tolerance, out.back(), 0, kMaxChordsPerCurve);
        break;
      case graphics::Verb::Close:
        if (!out.empty()) out.push_back({s.subpathStart});  // a later segment starts a new subpath here
        break;
    }
  }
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
