#include "graphics/path_ops.h"

#include <algorithm>
#include <cmath>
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
  for (const Segment& s : segmentsOf(path)) {
    switch (s.verb) {
      case Verb::Move: subpaths.push_back(Subpath{s.points[0], {}, {}, false}); break;
      case Verb::Line:
      case Verb::Cubic:
        // A segment after closepath starts a new subpath at the closed one's start.
        if (subpaths.empty() || subpaths.back().closed) subpaths.push_back(Subpath{s.start, {}, {}, false});
        subpaths.back().verbs.push_back(s.verb);
        subpaths.back().points.insert(subpaths.back().points.end(), s.points, s.points + pointCount(s.verb));
        break;
      case Verb::Close:
        if (!subpaths.empty()) subpaths.back().closed = true;
        break;
    }
  }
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

// A segment of a subpath being clipped: a line (p[0] -> p[3]) or a cubic.
struct Piece {
  Point p[4];
  bool cubic = false;
};

Point cubicPoint(const Point* p, double t) {
  double s = 1 - t;
  return p[0] * (s * s * s) + p[1] * (3 * s * s * t) + p[2] * (3 * s * t * t) + p[3] * (t * t * t);
}

// The cubic's points before (head) and after (tail) parameter t, by de Casteljau.
void splitCubic(const Point* p, double t, Point* head, Point* tail) {
  Point ab = lerp(p[0], p[1], t), bc = lerp(p[1], p[2], t), cd = lerp(p[2], p[3], t);
  Point abc = lerp(ab, bc, t), bcd = lerp(bc, cd, t), mid = lerp(abc, bcd, t);
  head[0] = p[0], head[1] = ab, head[2] = abc, head[3] = mid;
  tail[0] = mid, tail[1] = bcd, tail[2] = cd, tail[3] = p[3];
}

// The cubic between parameters 0 <= t0 < t1 <= 1.
Piece subCubic(const Piece& c, double t0, double t1) {
  Point head[4], tail[4], unused[4];
  Piece out{{}, true};
  if (t1 < 1) {
    splitCubic(c.p, t1, head, unused);
  } else {
    std::copy(c.p, c.p + 4, head);
  }
  if (t0 > 0) {
    splitCubic(head, t0 / t1, unused, tail);
  } else {
    std::copy(head, head + 4, tail);
  }
  std::copy(tail, tail + 4, out.p);
  return out;
}

// The parameters in (0, 1) where a + b t + c t^2 + d t^3 changes sign: the cubic is split at
// the roots of its derivative into monotone runs, each bisected.
std::vector<double> signChanges(double a, double b, double c, double d) {
  auto value = [&](double t) { return a + t * (b + t * (c + t * d)); };
  std::vector<double> ends = quadraticRootsInUnitInterval(3 * d, 2 * c, b);  // the derivative's
  ends.insert(ends.begin(), 0);
  ends.push_back(1);
  std::vector<double> roots;
  for (size_t i = 0; i + 1 < ends.size(); ++i) {
    double lo = ends[i], hi = ends[i + 1], vlo = value(lo), vhi = value(hi);
    if ((vlo < 0) == (vhi < 0) || vlo == 0 || vhi == 0) continue;
    for (int step = 0; step < 60 && hi - lo > 1e-15; ++step) {
      double mid = 0.5 * (lo + hi), v = value(mid);
      ((v < 0) == (vlo < 0) ? lo : hi) = mid;
    }
    roots.push_back(0.5 * (lo + hi));
  }
  return roots;
}

void clipSubpath(const Subpath& subpath, Point normal, double offset, Path& out) {
  auto beyond = [&](Point p) { return dot(normal, p) - offset; };
  bool started = false;
  Point pen{};
  auto emit = [&](const Piece& piece) {
    if (!started) {
      out.moveTo(piece.p[0]);
      started = true;
    } else if (!(pen == piece.p[0])) {
      out.lineTo(piece.p[0]);  // back from beyond the line: along it
    }
    if (piece.cubic) {
      out.cubicTo(piece.p[1], piece.p[2], piece.p[3]);
    } else {
      out.lineTo(piece.p[3]);
    }
    pen = piece.p[3];
  };
  Point current = subpath.start;
  size_t next = 0;
  auto clipSegment = [&](const Piece& segment) {
    std::vector<double> cuts;
    if (segment.cubic) {
      double d0 = beyond(segment.p[0]), d1 = beyond(segment.p[1]), d2 = beyond(segment.p[2]),
             d3 = beyond(segment.p[3]);
      cuts = signChanges(d0, 3 * (d1 - d0), 3 * (d2 - 2 * d1 + d0), d3 - 3 * d2 + 3 * d1 - d0);
    } else {
      double d0 = beyond(segment.p[0]), d3 = beyond(segment.p[3]);
      if ((d0 < 0 && d3 > 0) || (d0 > 0 && d3 < 0)) cuts.push_back(d0 / (d0 - d3));
    }
    cuts.insert(cuts.begin(), 0);
    cuts.push_back(1);
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
      double t0 = cuts[i], t1 = cuts[i + 1], mid = 0.5 * (t0 + t1);
      bool kept = segment.cubic ? beyond(cubicPoint(segment.p, mid)) <= 0
                                : beyond(lerp(segment.p[0], segment.p[3], mid)) <= 0;
      if (!kept) continue;
      if (segment.cubic) {
        emit(subCubic(segment, t0, t1));
      } else {
        auto at = [&](double t) { return t == 1 ? segment.p[3] : lerp(segment.p[0], segment.p[3], t); };
        emit(Piece{{at(t0), {}, {}, at(t1)}});
      }
    }
  };
  for (Verb verb : subpath.verbs) {
    Piece segment;
    segment.p[0] = current;
    if (verb == Verb::Line) {
      segment.p[3] = subpath.points[next++];
    } else {
      segment.cubic = true;
      for (int i = 1; i <= 3; ++i) segment.p[i] = subpath.points[next++];
    }
    clipSegment(segment);
    current = segment.p[3];
  }
  if (!(current == subpath.start)) clipSegment(Piece{{current, {}, {}, subpath.start}});
  if (started) out.close();
}

}  // namespace

Path clipToHalfPlane(const Path& path, Point normal, double offset) {
  Path out;
  for (const Subpath& subpath : splitSubpaths(path)) clipSubpath(subpath, normal, offset, out);
  return out;
}

std::vector<Path> subpathsOf(const Path& path) {
  std::vector<Path> out;
  for (const Subpath& subpath : splitSubpaths(path)) {
    Path& p = out.emplace_back();
    p.moveTo(subpath.start);
    size_t next = 0;
    for (Verb verb : subpath.verbs) {
      if (verb == Verb::Line) {
        p.lineTo(subpath.points[next++]);
      } else {
        p.cubicTo(subpath.points[next], subpath.points[next + 1], subpath.points[next + 2]);
        next += 3;
      }
    }
    if (subpath.closed) p.close();
  }
  return out;
}

double signedArea(const Path& path) {
  // Green: the area is half the integral of cross(B, B') round each subpath; for a cubic the
  // integrand has degree 5, so three-point Gauss-Legendre is exact.
  constexpr double kNodes[3] = {0.5 - 0.3872983346207417, 0.5, 0.5 + 0.3872983346207417};
  constexpr double kWeights[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  double twice = 0;
  for (const Subpath& subpath : splitSubpaths(path)) {
    Point current = subpath.start;
    size_t next = 0;
    for (Verb verb : subpath.verbs) {
      if (verb == Verb::Line) {
        Point to = subpath.points[next++];
        twice += cross(current, to);
        current = to;
        continue;
      }
      const Point p[4] = {current, subpath.points[next], subpath.points[next + 1],
                          subpath.points[next + 2]};
      next += 3;
      for (int i = 0; i < 3; ++i) {
        double t = kNodes[i], u = 1 - t;
        Point d = (p[1] - p[0]) * (3 * u * u) + (p[2] - p[1]) * (6 * u * t) + (p[3] - p[2]) * (3 * t * t);
        twice += kWeights[i] * cross(cubicPoint(p, t), d);
      }
      current = p[3];
    }
    twice += cross(current, subpath.start);
  }
  return twice / 2;
}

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
