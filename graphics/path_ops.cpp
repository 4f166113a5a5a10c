#include "graphics/path_ops.h"

#include <span>
#include <vector>

namespace sinew::graphics {

namespace {

// One subpath as a start point and its segments, each segment holding its points in order.
struct Subpath {
  Point start;
  std::vector<Verb> verbs;    // Line or Cubic
  std::vector<Point> points;  // 1 per Line, 3 per Cubic
  bool closed = false;
};

std::vector<Subpath> splitSubpaths(const Path& path) {
  std::vector<Subpath> subpaths;
  Point current{};
  forEachSegment(path, [&](Verb verb, const Point* p) {
    switch (verb) {
      case Verb::Move:
        subpaths.push_back(Subpath{p[0], {}, {}, false});
        current = p[0];
        break;
      case Verb::Line:
      case Verb::Cubic: {
        // A segment after closepath starts a new subpath at the closed one's start.
        if (subpaths.empty() || subpaths.back().closed) subpaths.push_back(Subpath{current, {}, {}, false});
        int count = verb == Verb::Line ? 1 : 3;
        subpaths.back().verbs.push_back(verb);
        subpaths.back().points.insert(subpaths.back().points.end(), p, p + count);
        current = p[count - 1];
        break;
      }
      case Verb::Close:
        if (!subpaths.empty()) {
          subpaths.back().closed = true;
          current = subpaths.back().start;
        }
        break;
    }
  });
  return subpaths;
}

void appendReversed(Path& out, const Subpath& subpath) {
  if (subpath.verbs.empty()) {  // a closed lone moveto: m A h
    out.moveTo(subpath.start);
    out.close();
    return;
  }
  std::span<const Point> points(subpath.points);
  out.moveTo(points.back());
  size_t end = points.size();  // points[0, end) are still to be walked backwards
  for (size_t i = subpath.verbs.size(); i-- > 0;) {
    if (subpath.verbs[i] == Verb::Line) {
      end -= 1;
      out.lineTo(end == 0 ? subpath.start : points[end - 1]);
    } else {
      end -= 3;
      out.cubicTo(points[end + 1], points[end], end == 0 ? subpath.start : points[end - 1]);
    }
  }
  if (subpath.closed) out.close();
}

}  // namespace

Path reversePath(const Path& path) {
  Path out;
  std::vector<Subpath> subpaths = splitSubpaths(path);
  for (size_t i = subpaths.size(); i-- > 0;)
    if (!subpaths[i].verbs.empty() || subpaths[i].closed) appendReversed(out, subpaths[i]);
  if (out.empty() && path.hasCurrentPoint()) out.moveTo(path.currentPoint());
  return out;
}

void appendRect(Path& path, const Matrix& ctm, double x, double y, double width, double height) {
  path.moveTo(ctm.apply({x, y}));
  path.lineTo(ctm.apply({x + width, y}));
  path.lineTo(ctm.apply({x + width, y + height}));
  path.lineTo(ctm.apply({x, y + height}));
  path.close();
}

}  // namespace sinew::graphics
