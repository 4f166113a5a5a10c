// The PostScript stroker.
//
// PostScript defines a stroke in user space: the line width, the dash lengths and the caps and
// joins are all measured there, and the CTM at the time of `stroke` maps the result to the device.
// Under a non-uniform scale or a skew a round cap becomes an ellipse and a line's device width
// depends on its direction, so stroking in device space with a single width is wrong. This file
// therefore works in four steps:
//
//  1. Back to user space. The path is kept in device space; it is mapped back through the inverse
//     CTM (a singular CTM has no user space to stroke in: the outline is empty). Curves are then
//     flattened in user space, with the tolerance divided by the CTM's largest stretch so that the
//     error, once mapped to the device, stays below the caller's tolerance. Flattening first is
//     what Ghostscript does too; offsetting the resulting polyline is robust where offsetting a
//     curve analytically is not (cusps, inner loops), and vertices that come from flattening are
//     remembered so they can be joined smoothly.
//
//  2. Dashing (dash.cpp) cuts each polyline by arc length in user space, the pattern restarting
//     for every subpath; the dashes are open polylines and a zero-length dash keeps the tangent of
//     the segment it lies on, so that round and square caps can draw it.
//
//  3. Outline pieces. Instead of tracing the two offset curves of a polyline and resolving where
//     they cross themselves, the outline is a union of small convex pieces: one per segment (the
//     area its perpendicular sweeps), one wedge per join on the outer side of the turn (the
//     triangle of a bevel, the quadrilateral of a miter, a pie slice for round) and the caps (a
//     rectangle for square, a half disc for round). Each piece is a closed subpath oriented with
//     positive area, so filling the whole with the nonzero rule paints exactly their union -
//     however the pieces overlap, and whatever the inner side of a sharp turn does. The price is
//     a longer path; the gain is that nothing can go wrong with self-intersections. Round parts
//     are polygons whose chords are within the tolerance of the circle.
//     Curves need care, because the line width magnifies direction errors: a chord of a
//     flattened curve is off the curve's direction by up to half a flattening step, which moves
//     the edge of a stroke w wide by w/2 times that angle. So the flattening keeps the turn per
//     step small enough for offsets w/2 out (flatten.cpp), every vertex of a curve carries the
//     curve's tangent (exact at the curve's ends, the chords' bisector inside), and a segment's
//     piece runs from the perpendicular at one vertex to the perpendicular at the next. Inside a
//     curve neighbouring pieces then share an edge and need no join; at a curve's end the cap or
//     join is square to the curve. Where the line is wider than the curve is tight the two
//     perpendiculars of a piece cross near the centre of curvature, and the piece becomes the two
//     triangles on either side of the crossing, the area a perpendicular turning about it sweeps.
//
//  4. To the device. Every piece is mapped through the CTM; the pieces are re-oriented there if the
//     CTM mirrors.
//
// PostScript details follow the PLRM and Ghostscript 10: a closed subpath gets a join at its start
// and no caps; a degenerate subpath (a single point) paints a disc with round caps and nothing
// with butt or square caps, while a zero-length dash paints a disc or a square turned along the
// path; the last dash of a closed subpath joins its first if both touch the start; the miter
// limit compares the miter length to the line width (1/sin(phi/2) for an angle phi between the
// segments). A line width of 0 is the thinnest line: it is stroked in device space one pixel wide
// after dashing in user space. Stroke adjustment snaps the centre line in device space so that
// horizontal and vertical edges fall on pixel boundaries, and under a CTM without skew or uneven
// scale it also rounds the device line width to whole pixels.
#include "graphics/stroke.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "graphics/dash.h"
#include "graphics/flatten.h"
#include "graphics/polyline.h"

namespace sinew::graphics {

namespace {

constexpr int kMaxArcSegments = 1024;
constexpr double kMinTangentChordCosine = 0.5;

Point normalized(Point v) {
  double l = length(v);
  if (!(l > 0) || !std::isfinite(l)) return {1, 0};
  return v * (1 / l);
}

Point rotated(Point v, double radians) {
  double s = std::sin(radians), c = std::cos(radians);
  return {v.x * c - v.y * s, v.x * s + v.y * c};
}

double signedArea(std::span<const Point> polygon) {
  double twice = 0;
  for (size_t i = 0; i < polygon.size(); ++i)
    twice += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return twice / 2;
}

// Writes pieces given in stroking space to the device-space outline, each with positive area.
class OutlineWriter {
 public:
  OutlineWriter(Path& out, const Matrix& toDevice) : out_(out), toDevice_(toDevice) {}

  void polygon(std::span<const Point> points) {
    mapped_.clear();
    for (Point p : points) mapped_.push_back(toDevice_.apply(p));
    double area = signedArea(mapped_);
    // Zero-area pieces (a bevel at a 180-degree turn) add nothing; non-finite ones would poison
    // the rasterizer.
    if (area == 0 || !std::isfinite(area)) return;
    if (area < 0) std::reverse(mapped_.begin(), mapped_.end());
    out_.moveTo(mapped_[0]);
    for (size_t i = 1; i < mapped_.size(); ++i) out_.lineTo(mapped_[i]);
    out_.close();
  }

 private:
  Path& out_;
  Matrix toDevice_;
  std::vector<Point> mapped_;
};

// The stroke parameters in the space the polylines are stroked in.
struct StrokeGeometry {
  double halfWidth;
  double tolerance;
  LineCap cap;
  LineJoin join;
  double miterLimit;
};

class PolylineStroker {
 public:
  PolylineStroker(const StrokeGeometry& geometry, OutlineWriter& writer) : g_(geometry), writer_(writer) {}

  void stroke(const Polyline& line) {
    const auto& v = line.vertices;
    if (v.size() == 1) {
      paintDot(v[0].point, line.direction);
      return;
    }
    size_t segmentCount = line.closed ? v.size() : v.size() - 1;
    auto vertexAt = [&](size_t i) -> const PolylineVertex& { return v[i % v.size()]; };
    for (size_t i = 0; i < segmentCount; ++i) segment(vertexAt(i), vertexAt(i + 1));
    size_t firstJoin = line.closed ? 0 : 1;
    size_t lastJoin = line.closed ? v.size() : v.size() - 1;
    for (size_t i = firstJoin; i < lastJoin; ++i) {
      const PolylineVertex& at = v[i];
      Point chordIn = normalized(at.point - vertexAt(i + v.size() - 1).point);
      Point chordOut = normalized(vertexAt(i + 1).point - at.point);
      if (at.inCurve) {
        // Smooth (the pieces meet) unless the flattening left no tangent here: a cusp.
        if (at.tangentIn.x == 0 && at.tangentIn.y == 0) curveJoin(at.point, chordIn, chordOut);
        continue;
      }
      join(at.point, arrivingTangent(at, chordIn), leavingTangent(at, chordOut), g_.join);
    }
    if (!line.closed) {
      cap(v.front().point, leavingTangent(v.front(), normalized(v[1].point - v[0].point)), true);
      cap(v.back().point, arrivingTangent(v.back(), normalized(v.back().point - v[v.size() - 2].point)),
          false);
    }
  }

 private:
  Point normal(Point unitDirection) const { return leftNormal(unitDirection) * g_.halfWidth; }

  // Where a curve arrives at or leaves a corner or an end, the join or cap is set by the curve's
  // true tangent there, not by the chord, which is off by up to half a flattening step.
  static Point arrivingTangent(const PolylineVertex& at, Point chord) {
    return at.tangentIn.x == 0 && at.tangentIn.y == 0 ? chord : normalized(at.tangentIn);
  }
  static Point leavingTangent(const PolylineVertex& at, Point chord) {
    return at.tangentOut.x == 0 && at.tangentOut.y == 0 ? chord : normalized(at.tangentOut);
  }

  // The piece of one segment: the area swept by its perpendicular, which turns from square to the
  // curve's tangent at a to square to it at b (the chord's normal on straight segments, so then a
  // rectangle). Neighbouring pieces inside a curve share their perpendicular, so they meet without
  // gaps or joins. Where the line is wider than the curve is tight, the two perpendiculars cross
  // (near the centre of curvature) and the piece is the two triangles on either side of the
  // crossing, as a perpendicular turning about that point sweeps them.
  void segment(const PolylineVertex& a, const PolylineVertex& b) {
    Point chord = normalized(b.point - a.point);
    Point start = leavingTangent(a, chord), end = arrivingTangent(b, chord);
    // A tangent far from its chord (a curve that starts or ends in a cusp, flattened coarsely
    // because the line is thin) would twist the piece: there the perpendicular turns about the
    // vertex from the tangent to the chord instead.
    if (dot(start, chord) < kMinTangentChordCosine) {
      curveJoin(a.point, start, chord);
      start = chord;
    }
    if (dot(end, chord) < kMinTangentChordCosine) {
      curveJoin(b.point, chord, end);
      end = chord;
    }
    Point na = normal(start), nb = normal(end);
    double denominator = cross(na, nb);
    if (denominator != 0) {
      // a + t na = b + s nb; the perpendiculars cross within the stroke if |t|, |s| < 1.
      double t = cross(b.point - a.point, nb) / denominator;
      double s = cross(b.point - a.point, na) / denominator;
      if (std::fabs(t) < 1 && std::fabs(s) < 1) {
        Point crossing = a.point + na * t;
        Point near[3] = {crossing, a.point + na, b.point + nb};
        Point far[3] = {crossing, a.point - na, b.point - nb};
        writer_.polygon(near);
        writer_.polygon(far);
        return;
      }
    }
    Point quad[4] = {a.point - na, b.point - nb, b.point + nb, a.point + na};
    writer_.polygon(quad);
  }

  // Where the perpendicular that sweeps out the stroke has to turn about a vertex (a cusp, or a
  // tangent far from its chord): round wedges on both sides.
  void curveJoin(Point at, Point in, Point out) {
    double turn = cross(in, out), along = dot(in, out);
    if (turn == 0 && along > 0) return;
    double sweep = std::atan2(turn, along);
    for (Point side : {normal(in), normal(in) * -1}) {
      scratch_.assign(1, at);
      appendArcPoints(at, side, sweep);
      writer_.polygon(scratch_);
    }
  }

  void join(Point at, Point in, Point out, LineJoin style) {
    double turn = cross(in, out), along = dot(in, out);
    if (turn == 0 && along > 0) return;  // straight on: the rectangles already meet
    // The outer side of the turn is the right side for a left turn; a reversal counts as a left
    // turn, so that a round join's half disc comes out ahead of the reversal point.
    bool left = turn >= 0;
    Point outerIn = left ? normal(in) * -1 : normal(in);
    Point outerOut = left ? normal(out) * -1 : normal(out);
    if (style == LineJoin::Round) {
      scratch_.assign(1, at);
      appendArcPoints(at, outerIn, std::atan2(turn, along));
      writer_.polygon(scratch_);
      return;
    }
    // Miter length / line width = 1 / sin(phi/2) = sqrt(2 / (1 + cos(turn))).
    bool miter = style == LineJoin::Miter && 1 + along > 0 &&
                 2 / (1 + along) <= g_.miterLimit * g_.miterLimit;
    if (miter) {
      Point tip = at + (outerIn + outerOut) * (1 / (1 + along));
      Point wedge[4] = {at, at + outerIn, tip, at + outerOut};
      writer_.polygon(wedge);
    } else {
      Point wedge[3] = {at, at + outerIn, at + outerOut};
      writer_.polygon(wedge);
    }
  }

  // A cap at an end of an open polyline; `direction` is the unit direction of travel there.
  void cap(Point at, Point direction, bool atStart) {
    Point n = normal(direction);
    Point outward = (atStart ? direction * -1 : direction) * g_.halfWidth;
    if (g_.cap == LineCap::Square) {
      Point box[4] = {at - n, at + n, at + n + outward, at - n + outward};
      writer_.polygon(box);
    } else if (g_.cap == LineCap::Round) {
      // A half disc from one side through the outward direction to the other.
      scratch_.clear();
      Point side = atStart ? n : n * -1;
      appendArcPoints(at, side, M_PI);
      writer_.polygon(scratch_);
    }
  }

  // A degenerate polyline; `direction` is a zero-length dash's tangent, or zero for a subpath.
  void paintDot(Point at, Point direction) {
    direction = length(direction) > 0 ? normalized(direction) : Point{};
    if (g_.cap == LineCap::Round) {
      scratch_.clear();
      appendArcPoints(at, {g_.halfWidth, 0}, 2 * M_PI);
      scratch_.pop_back();  // the full turn ends where it started
      writer_.polygon(scratch_);
    } else if (g_.cap == LineCap::Square && (direction.x != 0 || direction.y != 0)) {
      Point n = normal(direction), along = direction * g_.halfWidth;
      Point box[4] = {at - n - along, at - n + along, at + n + along, at + n - along};
      writer_.polygon(box);
    }
  }

  // Appends points of the arc around `center` from center + `from`, turning by `sweep` radians,
  // both ends included, with chords within the tolerance of the circle.
  void appendArcPoints(Point center, Point from, double sweep) {
    double radius = length(from);
    double ratio = std::clamp(1 - g_.tolerance / radius, -1.0, 1.0);
    double step = std::min(2 * std::acos(ratio), M_PI / 2);
    double count = std::ceil(std::fabs(sweep) / step);
    int segments =
        std::isfinite(count) ? static_cast<int>(std::clamp(count, 1.0, double(kMaxArcSegments))) : 1;
    for (int i = 0; i <= segments; ++i) scratch_.push_back(center + rotated(from, sweep * i / segments));
  }

  StrokeGeometry g_;
  OutlineWriter& writer_;
  std::vector<Point> scratch_;
};

void removeRepeatedVertices(Polyline& line) {
  auto& v = line.vertices;
  auto last = std::unique(v.begin(), v.end(), [](const PolylineVertex& a, const PolylineVertex& b) {
    return a.point == b.point;
  });
  v.erase(last, v.end());
  if (line.closed && v.size() > 1 && v.back().point == v.front().point) v.pop_back();
}

Polyline mappedPolyline(const Polyline& line, const Matrix& m) {
  Polyline out = line;
  for (auto& vertex : out.vertices) {
    vertex.point = m.apply(vertex.point);
    vertex.tangentIn = m.applyDelta(vertex.tangentIn);
    vertex.tangentOut = m.applyDelta(vertex.tangentOut);
  }
  out.direction = m.applyDelta(line.direction);
  removeRepeatedVertices(out);
  return out;
}

bool isConformal(const Matrix& m) {
  double scale = std::fabs(m.a) + std::fabs(m.b) + std::fabs(m.c) + std::fabs(m.d);
  double slack = scale * 1e-9;
  bool rotationScale = std::fabs(m.a - m.d) <= slack && std::fabs(m.b + m.c) <= slack;
  bool mirrored = std::fabs(m.a + m.d) <= slack && std::fabs(m.b - m.c) <= slack;
  return rotationScale || mirrored;
}

// The device-space extent, across a line running along device axis `axis`, of a stroke `width` wide.
double deviceWidthAcross(Point axis, double width, const Matrix& ctm, const Matrix& inverse) {
  Point userNormal = leftNormal(normalized(inverse.applyDelta(axis))) * width;
  Point offset = ctm.applyDelta(userNormal);
  return std::fabs(axis.x != 0 ? offset.y : offset.x);
}

double snapToPixels(double coordinate, double widthPixels) {
  bool odd = std::fmod(widthPixels, 2.0) == 1;
  return odd ? std::floor(coordinate) + 0.5 : std::round(coordinate);
}

// Stroke adjustment: moves corner vertices in device space so that the edges of horizontal and
// vertical lines land on pixel boundaries; flattened-curve vertices stay put to keep curves smooth.
void adjustStrokes(std::vector<Polyline>& lines, const Matrix& ctm, const Matrix& inverse,
                   double& lineWidth) {
  bool hairline = lineWidth == 0;
  if (!hairline && isConformal(ctm)) {
    double scale = std::sqrt(std::fabs(ctm.determinant()));
    lineWidth = std::max(1.0, std::round(lineWidth * scale)) / scale;
  }
  double pixelsX =
      hairline ? 1 : std::max(1.0, std::round(deviceWidthAcross({0, 1}, lineWidth, ctm, inverse)));
  double pixelsY =
      hairline ? 1 : std::max(1.0, std::round(deviceWidthAcross({1, 0}, lineWidth, ctm, inverse)));
  for (Polyline& line : lines) {
    for (auto& vertex : line.vertices) {
      if (vertex.inCurve) continue;
      Point device = ctm.apply(vertex.point);
      if (!std::isfinite(device.x) || !std::isfinite(device.y)) continue;
      vertex.point = inverse.apply({snapToPixels(device.x, pixelsX), snapToPixels(device.y, pixelsY)});
    }
    removeRepeatedVertices(line);
  }
}

}  // namespace

double maxScale(const Matrix& m) {
  double sumOfSquares = m.a * m.a + m.b * m.b + m.c * m.c + m.d * m.d;
  double det = m.determinant();
  double discriminant = std::max(0.0, sumOfSquares * sumOfSquares - 4 * det * det);
  return std::sqrt((sumOfSquares + std::sqrt(discriminant)) / 2);
}

Path strokeOutline(const Path& devicePath, const StrokeStyle& style, const Matrix& ctm, double tolerance) {
  Path outline;
  std::optional<Matrix> inverse = ctm.inverted();
  if (!inverse) return outline;
  tolerance = usableFlatteningTolerance(tolerance);
  double userTolerance = tolerance / maxScale(ctm);
  if (!(userTolerance > 0) || !std::isfinite(userTolerance)) return outline;

  double lineWidth = std::fabs(style.lineWidth);
  if (!std::isfinite(lineWidth)) return outline;
  std::vector<Polyline> lines =
      flattenToPolylines(devicePath.transformed(*inverse), userTolerance, lineWidth / 2);
  if (style.strokeAdjust) adjustStrokes(lines, ctm, *inverse, lineWidth);

  DashPattern pattern{style.dashArray, style.dashOffset};
  if (isDashingPattern(pattern)) {
    std::vector<Polyline> dashes;
    size_t budget = kMaxDashesPerStroke;
    for (const Polyline& line : lines) dashPolyline(line, pattern, dashes, budget);
    lines = std::move(dashes);
  }

  bool hairline = lineWidth == 0;
  // A hairline is stroked in device space, so its width is one pixel whatever the CTM.
  OutlineWriter writer(outline, hairline ? Matrix{} : ctm);
  StrokeGeometry geometry{hairline ? 0.5 : lineWidth / 2, hairline ? tolerance : userTolerance, style.cap,
                          style.join, style.miterLimit};
  PolylineStroker stroker(geometry, writer);
  for (const Polyline& line : lines) {
    if (hairline) stroker.stroke(mappedPolyline(line, ctm));
    else stroker.stroke(line);
  }
  return outline;
}

}  // namespace sinew::graphics
