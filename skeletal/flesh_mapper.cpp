#include "skeletal/flesh_mapper.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "graphics/path_ops.h"
#include "skeletal/flatten.h"

namespace sinew::skeletal {

namespace {

using graphics::cross;
using graphics::dot;
using graphics::leftNormal;

constexpr int kMaxSubdivision = 24;  // halvings of one flesh segment
constexpr double kLineSamples[3] = {0.25, 0.5, 0.75};
// Across a change of piece, a gap under this fraction of the tolerance is bridged by starting
// the next piece where the last one ended (the bisection leaves gaps of about 1e-3).
constexpr double kChordGap = 0.05;

bool finitePoint(Point p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

Point bezier(Point p0, Point c1, Point c2, Point p3, double t) {
  double s = 1 - t;
  return p0 * (s * s * s) + c1 * (3 * s * s * t) + c2 * (3 * s * t * t) + p3 * (t * t * t);
}

}  // namespace

Point DefinitionFrame::toUV(Point p) const {
  Point d = p - origin;
  return {dot(d, direction) / backboneLength, cross(direction, d) / thickness};
}

Point DefinitionFrame::fromUV(Point uv) const {
  return origin + direction * (uv.x * backboneLength) + leftNormal(direction) * (uv.y * thickness);
}

Point Deformation::map(Point definitionPoint) const {
  Point uv = frame_.toUV(definitionPoint);
  return skeleton_.map(uv.x * skeleton_.length(), uv.y * width_.at(uv.x));
}

int Deformation::pieceAt(Point definitionPoint) const {
  Point uv = frame_.toUV(definitionPoint);
  return skeleton_.pieceAt(uv.x * skeleton_.length(), uv.y * width_.at(uv.x));
}

double Deformation::lateralScale(Point definitionPoint, bool withConvergence) const {
  Point uv = frame_.toUV(definitionPoint);
  double w = width_.at(uv.x);
  double scale = w / frame_.thickness;
  if (withConvergence) scale *= skeleton_.lateralConvergence(uv.x * skeleton_.length(), uv.y * w);
  return scale;
}

std::vector<FoldRun> Deformation::ribbonFolds() const {
  std::vector<OrientationRun> path = skeleton_.ribbonOrientation();
  const std::vector<double>& widths = width_.values;
  bool widthTurns = std::any_of(widths.begin(), widths.end(), [&](double w) {
    return (w < 0) != (widths.front() < 0);
  });
  if (path.empty() && !widthTurns) return {};
  // The places where each factor of the orientation changes, in u, and the sign after them.
  std::vector<FoldRun> pathRuns, widthRuns;
  double length = skeleton_.length();
  if (path.empty()) path.push_back({length, 1});
  for (const OrientationRun& run : path) pathRuns.push_back({run.sigmaEnd / length, run.sign});
  pathRuns.back().uEnd = INFINITY;
  double spacing = widths.size() > 1 ? 1.0 / static_cast<double>(widths.size() - 1) : 1;
  for (size_t i = 0; i + 1 < widths.size(); ++i) {
    double w0 = widths[i], w1 = widths[i + 1];
    if ((w0 < 0) == (w1 < 0)) continue;
    widthRuns.push_back({spacing * (static_cast<double>(i) + w0 / (w0 - w1)), w0 < 0 ? -1 : 1});
  }
  widthRuns.push_back({INFINITY, widths.back() < 0 ? -1 : 1});
  std::vector<FoldRun> runs;
  size_t p = 0, w = 0;
  while (p < pathRuns.size() && w < widthRuns.size()) {
    double end = std::min(pathRuns[p].uEnd, widthRuns[w].uEnd);
    int sign = pathRuns[p].sign * widthRuns[w].sign;
    if (!runs.empty() && runs.back().sign == sign) {
      runs.back().uEnd = end;
    } else {
      runs.push_back({end, sign});
    }
    if (pathRuns[p].uEnd == end) ++p;
    if (widthRuns[w].uEnd == end) ++w;
  }
  if (runs.size() < 2) runs.clear();
  return runs;
}

Point FleshFitter::Curve::at(double t) const {
  return cubic ? bezier(p[0], p[1], p[2], p[3], t) : graphics::lerp(p[0], p[3], t);
}

double FleshFitter::deviceDistance(Point a, Point b) const {
  Point d = toDevice_.applyDelta(a - b);
  return std::sqrt(d.x * d.x + d.y * d.y);  // hypot's care for overflow costs a third of the time
}

bool FleshFitter::mapPath(const Path& definitionPath, Path& out) {
  Path mappedPath;
  // The mapped current point and subpath start, kept so that no point is mapped twice.
  Point mappedCurrent = deformation_.map(Point{0, 0}), mappedStart = mappedCurrent;
  for (const graphics::Segment& s : graphics::segmentsOf(definitionPath)) {
    const Point* p = s.points;
    Curve curve;
    switch (s.verb) {
      case graphics::Verb::Move:
        mappedCurrent = mappedStart = deformation_.map(p[0]);
        mappedPath.moveTo(mappedCurrent);
        continue;
      case graphics::Verb::Line: curve = Curve{{s.start, {}, {}, p[0]}, false}; break;
      case graphics::Verb::Cubic: curve = Curve{{s.start, p[0], p[1], p[2]}, true}; break;
      case graphics::Verb::Close: {
        Curve closing{{s.start, {}, {}, s.subpathStart}, false};
        if (!(s.start == s.subpathStart) && !fit(closing, 0, 1, mappedCurrent, mappedStart, 0, mappedPath))
          return false;
        mappedPath.close();
        mappedCurrent = mappedStart;
        continue;
      }
    }
    Point end = deformation_.map(curve.p[3]);
    if (!fit(curve, 0, 1, mappedCurrent, end, 0, mappedPath)) return false;
    mappedCurrent = end;
  }
  // Coordinates that overflowed on the way (huge input) are dropped, not painted.
  if (std::all_of(mappedPath.points().begin(), mappedPath.points().end(), finitePoint)) {
    out.append(mappedPath);
  }
  return true;
}

bool FleshFitter::turnsFleshOver() {
  if (!folds_) folds_ = deformation_.ribbonFolds();
  return !folds_->empty();
}

bool FleshFitter::mapFill(const Path& definitionPath, Path& out) {
  if (!turnsFleshOver()) return mapPath(definitionPath, out);
  return mapFolds(definitionPath, 0, folds_->size(), out);
}

// The flesh of folds [first, last) is cut in two at the middle fold's start, and each half goes
// on alone: every level of the bisection reads the flesh once, so a path that turns back many
// times costs its flesh times the log of the turns, not times the turns.
bool FleshFitter::mapFolds(const Path& definitionPath, size_t first, size_t last, Path& out) {
  if (definitionPath.empty()) return true;
  if (!budget_.spend(definitionPath.verbs().size())) return false;
  const std::vector<FoldRun>& folds = *folds_;
  if (last - first == 1) {
    Path mapped;
    if (!mapPath(definitionPath, mapped)) return false;
    out.append(folds[first].sign < 0 ? graphics::reversePath(mapped) : mapped);
    return true;
  }
  size_t middle = first + (last - first) / 2;
  // u <= U is the half plane dot(direction, p) <= dot(direction, origin) + U backboneLength.
  const DefinitionFrame& frame = deformation_.frame();
  double cut = dot(frame.direction, frame.origin) + folds[middle - 1].uEnd * frame.backboneLength;
  return mapFolds(graphics::clipToHalfPlane(definitionPath, frame.direction, cut), first, middle,
                  out) &&
         mapFolds(graphics::clipToHalfPlane(definitionPath, frame.direction * -1, -cut), middle,
                  last, out);
}

// Splits the curve where the map changes smooth piece (a corner of the path, the centre line),
// so each fitted piece has its kinks only at its ends.
bool FleshFitter::fit(const Curve& curve, double t0, double t1, Point q0, Point q1, int depth,
                      Path& out) {
  while (true) {
    double margin = (t1 - t0) * 1e-7;
    int first = deformation_.pieceAt(curve.at(t0 + margin));
    int last = deformation_.pieceAt(curve.at(t1 - margin));
    if (first == last || !(t1 - t0 > 1e-12)) break;
    // Locate the change closely enough that the kink is misplaced by a small fraction of the
    // tolerance: the mapped curve is about `size` device pixels long.
    Point middle = mapped(curve, 0.5 * (t0 + t1));
    double size = deviceDistance(q0, middle) + deviceDistance(middle, q1);
    double precision =
        std::max((t1 - t0) * 1e-12, (t1 - t0) * 1e-3 * tolerance_ / std::max(size, 1e-300));
    double lo = t0 + margin, hi = t1 - margin;
    for (int i = 0; i < 64 && hi - lo > precision; ++i) {
      double mid = 0.5 * (lo + hi);
      (deformation_.pieceAt(curve.at(mid)) == first ? lo : hi) = mid;
    }
    // The piece changes between lo and hi, a gap far below the tolerance: the left part ends
    // at lo and the right one starts at hi.
    // Across a round or bevel corner the map jumps over the joint's wedge: the flesh edge
    // crosses it as a chord, and the joint adds what lies beyond the chord.
    // Only a real chord is drawn: a gap of the bisection's size would become a segment of a
    // few hundredths of a pixel, pointing anywhere, and a nested sub-stroke applied along this
    // path would turn its corners with the mitre of a U-turn.
    Point leftEnd = mapped(curve, lo);
    if (!fitSmooth(curve, t0, lo, q0, leftEnd, depth, out)) return false;
    t0 = hi;
    q0 = mapped(curve, hi);
    if (deviceDistance(leftEnd, q0) > tolerance_ * kChordGap) {
      if (!budget_.spend(1)) return false;
      out.lineTo(q0);
    }
  }
  return fitSmooth(curve, t0, t1, q0, q1, depth, out);
}

bool FleshFitter::fitSmooth(const Curve& curve, double t0, double t1, Point q0, Point q1, int depth,
                            Path& out) {
  if (!budget_.spend(1)) return false;
  double span = t1 - t0;
  Point samples[3];
  bool lineFits = true;
  for (int i = 0; i < 3; ++i) {
    samples[i] = mapped(curve, t0 + span * kLineSamples[i]);
    lineFits = lineFits &&
               deviceDistance(samples[i], graphics::lerp(q0, q1, kLineSamples[i])) <= tolerance_;
  }
  bool finite = finitePoint(q0) && finitePoint(q1);
  if (lineFits || !finite) {
    out.lineTo(q1);
    return true;
  }
  // End derivatives by one-sided second-order differences, staying inside this smooth piece.
  double h = span * 1e-4;
  Point d0 = (q0 * -3 + mapped(curve, t0 + h) * 4 - mapped(curve, t0 + 2 * h)) * (1 / (2 * h));
  Point d1 = (q1 * 3 - mapped(curve, t1 - h) * 4 + mapped(curve, t1 - 2 * h)) * (1 / (2 * h));
  Point c1 = q0 + d0 * (span / 3), c2 = q1 - d1 * (span / 3);
  bool cubicFits = true;
  for (int i = 0; i < 3 && cubicFits; ++i) {
    cubicFits = deviceDistance(bezier(q0, c1, c2, q1, kLineSamples[i]), samples[i]) <= tolerance_;
  }
  if (cubicFits) {
    out.cubicTo(c1, c2, q1);
    return true;
  }
  if (depth >= kMaxSubdivision) {
    // Halved this far, the piece is a steep stretch of the map (a lateral axis tilted almost
    // along the tangent, near a U-turn), where the difference quotients above are noise: a
    // cubic from them can reach thousands of units away. The polyline through the mapped
    // samples stays on the mapped curve.
    if (!budget_.spend(std::size(samples))) return false;
    for (const Point& sample : samples) out.lineTo(sample);
    out.lineTo(q1);
    return true;
  }
  double middle = t0 + span * 0.5;
  return fit(curve, t0, middle, q0, samples[1], depth + 1, out) &&
         fit(curve, middle, t1, samples[1], q1, depth + 1, out);
}

namespace {

struct Interval {
  double from, to;
  int winding;  // sign of the winding number inside
};

// Where the item covers the line u = uc, as v intervals, under its fill rule.
std::vector<Interval> crossSection(const std::vector<Polyline>& uvLines, double uc,
                                   graphics::FillRule rule) {
  struct Crossing {
    double v;
    int direction;
  };
  std::vector<Crossing> crossings;
  for (const Polyline& line : uvLines) {
    for (size_t i = 0; i < line.size(); ++i) {
      Point a = line[i], b = line[(i + 1) % line.size()];
      if ((a.x <= uc) == (b.x <= uc)) continue;
      double v = a.y + (uc - a.x) * (b.y - a.y) / (b.x - a.x);
      crossings.push_back({v, b.x > a.x ? 1 : -1});
    }
  }
  std::sort(crossings.begin(), crossings.end(),
            [](const Crossing& a, const Crossing& b) { return a.v < b.v; });
  auto inside = [rule](int w) { return rule == graphics::FillRule::NonZero ? w != 0 : (w & 1); };
  std::vector<Interval> intervals;
  int winding = 0;
  for (const Crossing& c : crossings) {
    bool was = inside(winding);
    winding += c.direction;
    bool is = inside(winding);
    if (!was && is) intervals.push_back({c.v, c.v, winding > 0 ? 1 : -1});
    if (was && !is && !intervals.empty()) intervals.back().to = c.v;
  }
  return intervals;
}

enum class WedgeHalf { In, Out };

// The half, on the in- or out-segment's side of the bisector, of the part of a joint at radius r
// beyond the chord between the two normals (the flesh itself already spans the chord), with the
// given orientation (+1 counter-clockwise). At the closing corner of a closed subpath, the half
// of the whole sector from the corner point. The two halves add up to the whole joint.
void appendJointCap(Path& out, const JointWedge& wedge, double r, int orientation,
                    WedgeHalf half) {
  if (wedge.shape == Join::Bevel && !wedge.closing) return;
  // The lateral axes' directions, and the radius along each: a shear turns the axis on curved
  // segments and shortens it on straight ones (Skeleton::applyShear).
  double rIn = r * graphics::length(wedge.outerIn), rOut = r * graphics::length(wedge.outerOut);
  if (!(rIn > 0 && rOut > 0)) return;
  Point nIn = wedge.outerIn * (r / rIn), nOut = wedge.outerOut * (r / rOut);
  double rMiddle = 0.5 * (rIn + rOut);
  // The outer side lies ahead of the corner: at a U-turn, straight ahead.
  Point ahead = nIn + nOut;
  if (!(graphics::length(ahead) > 1e-6)) ahead = Point{nIn.y, -nIn.x} * wedge.outerSide;  // the in-tangent, turned
  Point bisector = ahead * (1 / graphics::length(ahead));
  Point chordMiddle = wedge.at + (nIn * rIn + nOut * rOut) * 0.5;
  Point tip = wedge.at + (nIn + nOut) * (rMiddle / (1 + dot(nIn, nOut)));
  bool in = half == WedgeHalf::In;
  // Traced from nIn round the corner toward nOut, then back to the chord's middle (or the corner).
  Path piece;
  if (wedge.shape == Join::Round) {
    // The arc leaves and meets the flesh's edges along their own directions (the circle's
    // tangents unsheared; under a shear the turned normals are not perpendicular to the edges,
    // and a circle through their ends would bulge past them).
    Point edgeIn = wedge.inTangent * -wedge.outerSide, edgeOut = wedge.outTangent * -wedge.outerSide;
    Point edgeMiddle = edgeIn + edgeOut;
    edgeMiddle = graphics::length(edgeMiddle) > 1e-6 ? edgeMiddle * (1 / graphics::length(edgeMiddle))
                                                     : leftNormal(bisector);
    Point from = in ? nIn : bisector, to = in ? bisector : nOut;
    double rFrom = in ? rIn : rMiddle, rTo = in ? rMiddle : rOut;
    Point fromEdge = in ? edgeIn : edgeMiddle, toEdge = in ? edgeMiddle : edgeOut;
    piece.moveTo(wedge.at + from * rFrom);
    double sweep = std::atan2(cross(from, to), dot(from, to));
    double handle = 4.0 / 3.0 * std::tan(sweep / 4);  // a quarter turn at most: one cubic
    piece.cubicTo(wedge.at + from * rFrom + fromEdge * (handle * rFrom),
                  wedge.at + to * rTo - toEdge * (handle * rTo), wedge.at + to * rTo);
  } else {
    Point corner = wedge.shape == Join::Miter ? tip : chordMiddle;
    piece.moveTo(in ? wedge.at + nIn * rIn : corner);
    piece.lineTo(in ? corner : wedge.at + nOut * rOut);
  }
  piece.lineTo(wedge.closing ? wedge.at : chordMiddle);
  piece.close();
  bool counterClockwise = wedge.outerSide < 0;  // a left turn: the normals turn left too
  out.append(counterClockwise == (orientation > 0) ? piece : graphics::reversePath(piece));
}

// Where the inner side folds, the flesh crosses the corner on chords between the two segments'
// normals, which wind against the flesh and cancel the band between radii r1 and r2 that both
// segments' flesh covers there: this half of that band, wound like the flesh, puts it back.
void appendInnerJoint(Path& out, const JointWedge& wedge, double r1, double r2, int orientation,
                      WedgeHalf half) {
  Point nIn = wedge.outerIn * -1, nOut = wedge.outerOut * -1;
  Point middle = (nIn + nOut) * 0.5;
  Point from = half == WedgeHalf::In ? nIn : middle, to = half == WedgeHalf::In ? middle : nOut;
  Point quad[4] = {wedge.at + from * r1, wedge.at + from * r2, wedge.at + to * r2,
                   wedge.at + to * r1};
  double area = cross(quad[1] - quad[0], quad[2] - quad[0]) + cross(quad[2] - quad[0], quad[3] - quad[0]);
  if ((area > 0) != (orientation > 0)) std::swap(quad[1], quad[3]);
  out.moveTo(quad[0]);
  for (int i = 1; i < 4; ++i) out.lineTo(quad[i]);
  out.close();
}

}  // namespace

bool FleshFitter::appendJointWedges(const Path& definitionPath, graphics::FillRule rule,
                                    Path& out) {
  const auto& wedges = deformation_.skeleton().wedges();
  if (wedges.empty()) return true;
  const DefinitionFrame& frame = deformation_.frame();
  std::vector<Polyline> lines = flattenForFill(definitionPath, frame.thickness * 1e-4);
  for (Polyline& line : lines) {
    for (Point& p : line) p = frame.toUV(p);
  }
  // Each half of the joint is painted from the flesh on its side of the corner.
  constexpr double kBesideCorner = 1e-6;  // in u
  double length = deformation_.skeleton().length();
  for (const JointWedge& wedge : wedges) {
    for (WedgeHalf half : {WedgeHalf::In, WedgeHalf::Out}) {
      double side = half == WedgeHalf::In ? -kBesideCorner : kBesideCorner;
      double uc = std::clamp(wedge.sigma / length + side, 1e-9, 1 - 1e-9);
      double lateral = deformation_.widthAt(uc);
      for (Interval interval : crossSection(lines, uc, rule)) {
        if (!budget_.spend(8)) return false;
        // The mapped flesh winds like the item times the sign of the width.
        int orientation = interval.winding * (lateral < 0 ? -1 : 1);
        double n1 = interval.from * lateral * wedge.outerSide;
        double n2 = interval.to * lateral * wedge.outerSide;
        // The outer radius adds its cap, the inner one removes its own (which the chords had
        // included).
        double r1 = std::max(0.0, std::min(n1, n2)), r2 = std::max(n1, n2);
        if (wedge.outerCap && r2 > r1) {
          appendJointCap(out, wedge, r2, orientation, half);
          if (r1 > 0) appendJointCap(out, wedge, r1, -orientation, half);
        }
        double inner1 = std::max(0.0, std::min(-n1, -n2)), inner2 = std::max(-n1, -n2);
        if (wedge.innerFolds && !wedge.closing && inner2 > inner1) {
          appendInnerJoint(out, wedge, inner1, inner2, orientation, half);
        }
      }
    }
  }
  return true;
}

}  // namespace sinew::skeletal
