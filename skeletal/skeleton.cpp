#include "skeletal/skeleton.h"

#include <algorithm>
#include <cmath>

namespace sinew::skeletal {

namespace {

using graphics::cross;
using graphics::dot;
using graphics::leftNormal;

constexpr int kArcSamples = 48;   // chords per cubic in its arc-length table
constexpr double kMaxTilt = 1e8;  // tan of a half-turn that is all but a U-turn
constexpr double kNearUTurn = 175 * M_PI / 180;  // turns sharper than this: no convergence

Point bezierPoint(Point p0, Point c1, Point c2, Point p3, double t) {
  double s = 1 - t;
  return p0 * (s * s * s) + c1 * (3 * s * s * t) + c2 * (3 * s * t * t) + p3 * (t * t * t);
}

Point bezierDerivative(Point p0, Point c1, Point c2, Point p3, double t) {
  double s = 1 - t;
  return (c1 - p0) * (3 * s * s) + (c2 - c1) * (6 * s * t) + (p3 - c2) * (3 * t * t);
}

Point bezierSecondDerivative(Point p0, Point c1, Point c2, Point p3, double t) {
  return (c2 - c1 * 2 + p0) * (6 * (1 - t)) + (p3 - c2 * 2 + c1) * (6 * t);
}

bool finitePoint(Point p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

Point unit(Point v) {
  double l = graphics::length(v);
  return l > 0 ? v * (1 / l) : Point{1, 0};
}

// The first of the candidate directions that is not negligible against the coordinates.
Point firstDirection(std::initializer_list<Point> candidates, double scale) {
  for (Point v : candidates) {
    if (graphics::length(v) > scale * 1e-12) return unit(v);
  }
  return {1, 0};
}

// How fast the map folds with the offset: its Jacobian relative to a straight application is
// 1 - n fold. For the lateral axis N + tilt T turned by the shear a, the Jacobian is
// (cos a - sin a tilt) - n (curvature (1 + tilt^2) - tiltRate). Lateral lines whose tilt
// converges never get past the point where a straight segment's would meet, however the
// curvature bends them the other way: with the tilt of a near U-turn (up to kMaxTilt) that bend
// would throw the flesh thousands of widths along the tangent.
double foldRate(double curvature, double tilt, double tiltRate, double n, Skeleton::FrameTurn turn) {
  double straight = turn.cos - turn.sin * tilt;  // 0 at a shear of 90 degrees: no width left
  if (std::fabs(straight) < 1e-12) straight = 1e-12;
  double curved = (curvature * (1 + tilt * tilt) - tiltRate) / straight;
  double tiltOnly = -tiltRate / straight;
  return n * curved >= n * tiltOnly ? curved : tiltOnly;
}

// Whether a corner's lateral lines can meet on its bisector under the shear: the bisector, turned
// by the shear, must stay as far from both segments' tangents as that of a corner just short of
// a near U-turn does unsheared (the lateral axis across a segment is (cos a - sin a tilt) of it,
// for tilt -halfTan on the in-segment and halfTan on the out-segment).
bool bisectorClearOfTangents(double halfTan, double shearDegrees) {
  double radians = shearDegrees * M_PI / 180.0;
  double c = std::cos(radians), s = std::sin(radians);
  if (s == 0) return true;  // the bisector itself: nearUTurn decides
  double least = std::cos(kNearUTurn / 2) * std::fabs(c) * std::sqrt(1 + halfTan * halfTan);
  for (double tilt : {-halfTan, halfTan}) {
    double across = c - s * tilt;
    if (!(across * (c < 0 ? -1 : 1) >= least) || c == 0) return false;
  }
  return true;
}

}  // namespace

// Accumulates the segments of one subpath, then turns them into a Skeleton.
class SkeletonBuilder {
 public:
  explicit SkeletonBuilder(const SkeletonOptions& options) : options_(options) {}

  void begin(Point start) {
    segments_.clear();
    start_ = current_ = start;
    finite_ = finitePoint(start);
  }

  // A segment too short to matter (shorter than options.negligibleLength, or lost in the
  // coordinates' rounding) is dropped and the next one starts where the last kept one ended:
  // its direction is noise (a moveto rounded apart from the arc it starts), and a joint
  // with it would be a near U-turn.
  void line(Point to) {
    finite_ = finite_ && finitePoint(to);
    Point from = current_;
    double length = graphics::length(to - from);
    if (finite_ && !(length > negligible(from, to))) return;
    current_ = to;
    if (!finite_ || !std::isfinite(length)) return;
    Skeleton::Segment s;
    s.p0 = from;
    s.p3 = to;
    s.length = length;
    segments_.push_back(std::move(s));
  }

  void cubic(Point c1, Point c2, Point to) {
    finite_ = finite_ && finitePoint(c1) && finitePoint(c2) && finitePoint(to);
    Skeleton::Segment s;
    s.p0 = current_;
    s.c1 = c1;
    s.c2 = c2;
    s.p3 = to;
    s.cubic = true;
    if (!finite_) {
      current_ = to;
      return;
    }
    s.arcLength.resize(kArcSamples + 1);
    Point previous = s.p0;
    for (int j = 1; j <= kArcSamples; ++j) {
      Point p = bezierPoint(s.p0, c1, c2, to, static_cast<double>(j) / kArcSamples);
      s.arcLength[j] = s.arcLength[j - 1] + graphics::length(p - previous);
      previous = p;
    }
    s.length = s.arcLength.back();
    if (!(s.length > negligible(s.p0, to))) return;
    current_ = to;
    if (!std::isfinite(s.length)) return;
    segments_.push_back(std::move(s));
  }

  void finish(bool closed, std::vector<Skeleton>& out) {
    if (closed) line(start_);
    if (segments_.empty() || !finite_) return;
    Skeleton skeleton;
    skeleton.closed_ = closed;
    double total = 0;
    for (auto& s : segments_) {
      s.start = total;
      total += s.length;
    }
    if (!std::isfinite(total)) return;
    skeleton.length_ = total;
    skeleton.segments_ = std::move(segments_);
    auto& segs = skeleton.segments_;
    std::vector<Skeleton::TiltedCorner> tilted;
    for (size_t i = 0; i + 1 < segs.size(); ++i) skeleton.addJoint(i, i + 1, false, options_, tilted);
    if (closed && segs.size() > 1) skeleton.addJoint(segs.size() - 1, 0, true, options_, tilted);
    if (options_.lateralReach > 0) skeleton.fitTiltsToSegments(tilted, options_.lateralReach);
    auto& wedges = skeleton.wedges_;
    wedges.erase(std::remove_if(wedges.begin(), wedges.end(),
                                [](const JointWedge& w) { return !w.outerCap && !w.innerFolds; }),
                 wedges.end());
    skeleton.style_ = options_.style;
    skeleton.overlap_ = options_.overlap;
    for (auto& s : segs) {
      s.slides = options_.followParallelCurves && s.length >= options_.parallelCurveMinLength;
    }
    double radians = options_.shearDegrees * M_PI / 180.0;
    skeleton.shearSin_ = std::sin(radians);
    skeleton.shearCos_ = std::cos(radians);
    skeleton.ribbonAxis_ = {skeleton.shearSin_, skeleton.shearCos_};
    for (JointWedge& wedge : wedges) {
      wedge.outerIn = skeleton.cornerLateral(wedge.inTangent, wedge.outerSide, wedge.sigma - 1e-9 * total);
      wedge.outerOut = skeleton.cornerLateral(wedge.outTangent, wedge.outerSide, wedge.closing ? 0 : wedge.sigma);
    }
    out.push_back(std::move(skeleton));
    segments_.clear();
  }

 private:
  double negligible(Point a, Point b) const {
    return std::max(options_.negligibleLength,
                    1e-12 * (std::fabs(a.x) + std::fabs(a.y) + std::fabs(b.x) + std::fabs(b.y)));
  }

  SkeletonOptions options_;
  std::vector<Skeleton::Segment> segments_;
  Point start_, current_;
  bool finite_ = true;
};

std::vector<Skeleton> Skeleton::fromPath(const Path& path, const SkeletonOptions& options) {
  std::vector<Skeleton> out;
  SkeletonBuilder builder(options);
  bool open = false;
  for (const graphics::Segment& s : graphics::segmentsOf(path)) {
    const Point* p = s.points;
    switch (s.verb) {
      case graphics::Verb::Move:
        if (open) builder.finish(false, out);
        builder.begin(p[0]);
        open = true;
        break;
      case graphics::Verb::Line:
        if (!open) builder.begin(s.start);
        open = true;
        builder.line(p[0]);
        break;
      case graphics::Verb::Cubic:
        if (!open) builder.begin(s.start);
        open = true;
        builder.cubic(p[0], p[1], p[2]);
        break;
      case graphics::Verb::Close:
        if (!open) break;
        builder.finish(true, out);
        builder.begin(s.subpathStart);  // a segment after closepath starts at the same point
        break;
    }
  }
  if (open) builder.finish(false, out);
  return out;
}

// A corner between segments `in` and `out`. The lateral lines of both segments meet on the
// bisector of the corner; on the inner side with /Avoid, on the outer side (with /Avoid or
// /Allow) when the joint is a mitre within the limit. Otherwise the outer side keeps the plain
// normals and the wedge between them is filled by the joint.
void Skeleton::addJoint(size_t inIndex, size_t outIndex, bool closing,
                        const SkeletonOptions& options, std::vector<TiltedCorner>& tilted) {
  if (options.style == StrokeStyle::Ribbon) return;  // one fixed lateral axis needs no joints
  Segment& in = segments_[inIndex];
  Segment& out = segments_[outIndex];
  double scale = std::fabs(in.p3.x) + std::fabs(in.p3.y) + 1e-300;
  Point dIn = in.cubic ? firstDirection({in.p3 - in.c2, in.p3 - in.c1, in.p3 - in.p0}, scale)
                       : unit(in.p3 - in.p0);
  Point dOut = out.cubic
                   ? firstDirection({out.c1 - out.p0, out.c2 - out.p0, out.p3 - out.p0}, scale)
                   : unit(out.p3 - out.p0);
  double turn = std::atan2(cross(dIn, dOut), dot(dIn, dOut));
  if (std::fabs(turn) < 1e-9) return;
  double halfTan = std::clamp(std::tan(turn / 2), -kMaxTilt, kMaxTilt);
  int inner = turn > 0 ? 0 : 1;
  int outer = 1 - inner;
  JointWedge wedge;  // kept in wedges_ while the tilts may still be dropped
  wedge.at = in.p3;
  wedge.inTangent = dIn;
  wedge.outTangent = dOut;
  wedge.sigma = closing ? length_ : out.start;  // the closing corner is reached at the end
  wedge.outerSide = turn > 0 ? -1 : 1;
  wedge.closing = closing;
  // Past a near U-turn the bisectors meet within a small fraction of the segments' length
  // of the corner: converging there would squeeze the whole inner half of the flesh into a
  // point (and on a curve throw it along the tangent), so the inner side folds as with /Allow.
  bool nearUTurn = std::fabs(turn) > kNearUTurn;
  // Only curved segments turn their frames (see Skeleton::applyShear).
  bool bisectorClear = bisectorClearOfTangents(halfTan, in.cubic || out.cubic ? options.shearDegrees : 0);
  bool mitreWithinLimit =
      options.join == Join::Miter && std::cos(turn / 2) * options.miterLimit >= 1;
  wedge.shape = options.join == Join::Miter ? (mitreWithinLimit ? Join::Miter : Join::Bevel)
                                            : options.join;
  size_t index = wedges_.size();
  if (options.overlap == Overlap::Avoid && !nearUTurn && bisectorClear) {
    in.tiltEnd[inner] = -halfTan;
    out.tiltStart[inner] = halfTan;
    tilted.push_back({inIndex, outIndex, inner, false, index});
  } else {
    wedge.innerFolds = true;
  }
  // The outer side never folds, so a mitre is made by the map whatever /Overlap says; a
  // wedge swept round the corner would paint the whole mitre with whatever flesh lies on
  // the corner's lateral line, however thin it is along the path.
  if (mitreWithinLimit && bisectorClear) {
    in.tiltEnd[outer] = -halfTan;
    out.tiltStart[outer] = halfTan;
    tilted.push_back({inIndex, outIndex, outer, true, index});
  } else {
    wedge.outerCap = true;
  }
  wedges_.push_back(wedge);
}

// Along one side of a segment the lateral lines run out to s + n tilt(s), with the tilt linear
// between the corners' values: they cross (the flesh would be squeezed to a point, leaving the
// rest of what stroke paints bare) where 1 + n (tiltEnd - tiltStart) / length < 0. On a segment
// too short for its corners' tilts within the flesh's reach, the tilts on that side are dropped:
// a mitre's first (its wedge fills the mitre instead), then the inner side's convergence (which
// then folds as with /Allow: a one-colour flesh paints the union of the segments' bands, as
// stroke does). Dropping a corner's tilt changes the neighbouring segment too, so the check runs
// until nothing changes.
void Skeleton::fitTiltsToSegments(std::vector<TiltedCorner>& tilted, double reach) {
  auto fits = [&](const Segment& s, int side) {
    double n = side == 0 ? reach : -reach;
    return 1 + n * (s.tiltEnd[side] - s.tiltStart[side]) / s.length >= 0;
  };
  auto drop = [&](TiltedCorner& corner) {
    segments_[corner.in].tiltEnd[corner.side] = 0;
    segments_[corner.out].tiltStart[corner.side] = 0;
    (corner.mitre ? wedges_[corner.wedge].outerCap : wedges_[corner.wedge].innerFolds) = true;
    corner.side = -1;  // dropped
  };
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t i = 0; i < segments_.size(); ++i) {
      for (int side = 0; side < 2; ++side) {
        for (bool mitres : {true, false}) {
          if (fits(segments_[i], side)) break;
          for (TiltedCorner& corner : tilted) {
            if (corner.side == side && corner.mitre == mitres &&
                (corner.in == i || corner.out == i)) {
              drop(corner);
              changed = true;
            }
          }
        }
      }
    }
  }
}

Skeleton::Frame Skeleton::frameAt(const Segment& segment, double s) const {
  Frame f;
  if (!segment.cubic) {
    f.tangent = unit(segment.p3 - segment.p0);
    f.point = segment.p0 + f.tangent * s;
    return f;
  }
  const auto& table = segment.arcLength;
  s = std::clamp(s, 0.0, segment.length);
  size_t j = std::upper_bound(table.begin(), table.end(), s) - table.begin();
  j = std::clamp<size_t>(j, 1, kArcSamples);
  double span = table[j] - table[j - 1];
  double fraction = span > 0 ? (s - table[j - 1]) / span : 0;
  double t = (static_cast<double>(j - 1) + fraction) / kArcSamples;
  f.point = bezierPoint(segment.p0, segment.c1, segment.c2, segment.p3, t);
  Point d1 = bezierDerivative(segment.p0, segment.c1, segment.c2, segment.p3, t);
  double speed = graphics::length(d1);
  if (!(speed > segment.length * 1e-9)) {  // a cusp: take the chord around it, no curvature
    constexpr double kStep = 1e-4;
    Point after =
        bezierPoint(segment.p0, segment.c1, segment.c2, segment.p3, std::min(1.0, t + kStep));
    Point before =
        bezierPoint(segment.p0, segment.c1, segment.c2, segment.p3, std::max(0.0, t - kStep));
    f.tangent = unit(after - before);
    return f;
  }
  Point d2 = bezierSecondDerivative(segment.p0, segment.c1, segment.c2, segment.p3, t);
  f.tangent = d1 * (1 / speed);
  f.curvature = cross(d1, d2) / (speed * speed * speed);
  return f;
}

size_t Skeleton::segmentAt(double sigma) const {
  auto it = std::upper_bound(segments_.begin(), segments_.end(), sigma,
                             [](double value, const Segment& s) { return value < s.start; });
  size_t index = it == segments_.begin() ? 0 : static_cast<size_t>(it - segments_.begin()) - 1;
  return std::min(index, segments_.size() - 1);
}

Point Skeleton::FrameTurn::turned(Point v) const {
  return v * cos + Point{v.y, -v.x} * sin;
}

Point Skeleton::FrameTurn::lateralAxis(Point tangent, double tilt) const {
  return turned(leftNormal(tangent) + tangent * tilt);
}

Point Skeleton::cornerLateral(Point tangent, double outerSide, double sigma) const {
  Point normal = leftNormal(tangent) * outerSide;
  double n = 1;
  FrameTurn turn = applyShear(sigma, n);
  return turn.turned(normal) * n;
}

Skeleton::FrameTurn Skeleton::applyShear(double& sigma, double& n) const {
  if (style_ == StrokeStyle::Ribbon) return {};
  const Segment& s = segments_[segmentAt(std::clamp(sigma, 0.0, length_))];
  if (s.cubic) return {shearSin_, shearCos_};
  sigma += n * shearSin_;
  n *= shearCos_;
  return {};
}

Point Skeleton::map(double sigma, double n) const {
  if (style_ == StrokeStyle::Ribbon) {
    double clamped = std::clamp(sigma, 0.0, length_);
    const Segment& s = segments_[segmentAt(clamped)];
    Frame f = frameAt(s, clamped - s.start);
    return f.point + f.tangent * (sigma - clamped) + ribbonAxis_ * n;
  }
  FrameTurn turn = applyShear(sigma, n);
  int side = n >= 0 ? 0 : 1;
  if (sigma <= 0 || sigma >= length_) {
    bool atStart = sigma <= 0;
    const Segment& s = atStart ? segments_.front() : segments_.back();
    Frame f = frameAt(s, atStart ? 0 : s.length);
    double tilt = atStart ? s.tiltStart[side] : s.tiltEnd[side];
    double beyond = atStart ? sigma : sigma - length_;
    return f.point + f.tangent * beyond + turn.lateralAxis(f.tangent, tilt) * n;
  }
  const Segment& s = segments_[segmentAt(sigma)];
  double local = sigma - s.start;
  if (s.slides) return slidLateralPoint(s, local, n, turn);
  Frame f = frameAt(s, local);
  double r = local / s.length;
  double tilt = s.tiltStart[side] + (s.tiltEnd[side] - s.tiltStart[side]) * r;
  double tiltRate = (s.tiltEnd[side] - s.tiltStart[side]) / s.length;
  // Where the Jacobian would turn negative the flesh would fold, so the offset stops at the
  // centre of curvature (under a shear, where the lateral lines touch the circle of radius
  // sin a / curvature round it). With /Allow the offset is the naive one, folds and all.
  double fold = foldRate(f.curvature, tilt, tiltRate, n, turn);
  if (overlap_ == Overlap::Avoid && n * fold > 1) n = 1 / fold;
  return f.point + turn.lateralAxis(f.tangent, tilt) * n;
}

double Skeleton::lateralConvergence(double sigma, double n) const {
  if (style_ == StrokeStyle::Ribbon) return 1;
  FrameTurn turn = applyShear(sigma, n);
  if (sigma <= 0 || sigma >= length_) return 1;
  int side = n >= 0 ? 0 : 1;
  const Segment& s = segments_[segmentAt(sigma)];
  double local = sigma - s.start;
  double r = local / s.length;
  double tilt = s.tiltStart[side] + (s.tiltEnd[side] - s.tiltStart[side]) * r;
  double tiltRate = (s.tiltEnd[side] - s.tiltStart[side]) / s.length;
  double fold = foldRate(frameAt(s, local).curvature, tilt, tiltRate, n, turn);
  return std::max(0.0, 1 - n * fold);
}

Skeleton::Frame Skeleton::frameAlong(const Segment& segment, double s) const {
  double clamped = std::clamp(s, 0.0, segment.length);
  Frame f = frameAt(segment, clamped);
  if (clamped != s) {
    f.point = f.point + f.tangent * (s - clamped);
    f.curvature = 0;
  }
  return f;
}

// With followParallelCurves the tilt slides the point along the segment's parallel curve at
// offset n (extended along its end tangents) instead of running it out on a straight tilted
// line: a flesh line at constant n stays on the offset that stroke draws, on a curve as on a
// line (where the two are the same), and lateral lines still meet where the end bisectors meet.
// The Jacobian is (1 - n curvature)(1 + n tiltRate): where either factor would turn negative
// the flesh would fold, so the offset stops there (at the centre of curvature, or the meeting
// point of the tilted lines).
Point Skeleton::slidLateralPoint(const Segment& s, double local, double n, FrameTurn turn) const {
  int side = n >= 0 ? 0 : 1;
  double tilt = s.tiltStart[side] + (s.tiltEnd[side] - s.tiltStart[side]) * (local / s.length);
  double tiltRate = (s.tiltEnd[side] - s.tiltStart[side]) / s.length;
  // Under a shear the lateral axis N + tilt T turns to (cos a - sin a tilt) N + (cos a tilt +
  // sin a) T: the point slides cos a tilt n along the path, then stands (cos a - sin a tilt) n
  // off it and sin a n along its tangent there, which is the turned frame where the tilt is 0.
  double across = turn.cos - turn.sin * tilt, slide = turn.cos * tilt;
  auto point = [&](const Frame& f) {
    return f.point + leftNormal(f.tangent) * (n * across) + f.tangent * (n * turn.sin);
  };
  if (overlap_ == Overlap::Allow) return point(frameAlong(s, local + n * slide));  // folds and all
  if (n * turn.cos * tiltRate < -1) n = -1 / (turn.cos * tiltRate);
  // The centre of curvature where the lateral line starts bounds it too: slid off the end of
  // the segment, the frame is straight and would not.
  double startCurvature = s.cubic ? frameAt(s, local).curvature : 0;
  if (n * across * startCurvature > 1) n = 1 / (across * startCurvature);
  Frame f = frameAlong(s, local + n * slide);
  if (n * across * f.curvature > 1) {
    n = 1 / (across * f.curvature);
    f = frameAlong(s, local + n * slide);
  }
  return point(f);
}

std::vector<OrientationRun> Skeleton::ribbonOrientation() const {
  std::vector<OrientationRun> runs;
  if (style_ != StrokeStyle::Ribbon) return runs;
  auto add = [&](double sigmaEnd, double orientation) {
    int sign = orientation > 0 ? 1 : orientation < 0 ? -1 : 0;
    if (sign == 0 || (!runs.empty() && runs.back().sign == sign)) {
      if (!runs.empty()) runs.back().sigmaEnd = sigmaEnd;
      return;
    }
    runs.push_back({sigmaEnd, sign});
  };
  for (const Segment& s : segments_) {
    if (!s.cubic) {
      add(s.start + s.length, cross(s.p3 - s.p0, ribbonAxis_));
      continue;
    }
    // cross(B'(t), axis) / 3 = a (1-t)^2 + 2 b (1-t) t + c t^2: its roots are where the
    // tangent runs along the axis.
    double a = cross(s.c1 - s.p0, ribbonAxis_), b = cross(s.c2 - s.c1, ribbonAxis_),
           c = cross(s.p3 - s.c2, ribbonAxis_);
    auto at = [&](double t) { return a * (1 - t) * (1 - t) + 2 * b * (1 - t) * t + c * t * t; };
    std::vector<double> cuts = graphics::quadraticRootsInUnitInterval(a - 2 * b + c, 2 * (b - a), a);
    cuts.push_back(1);
    double previous = 0;
    for (double t : cuts) {
      double position = t * kArcSamples;
      size_t j = std::min<size_t>(static_cast<size_t>(position), kArcSamples - 1);
      double sigma = s.arcLength[j] + (s.arcLength[j + 1] - s.arcLength[j]) * (position - j);
      add(s.start + sigma, at(0.5 * (previous + t)));
      previous = t;
    }
  }
  if (runs.size() == 1) runs.clear();  // one orientation all along: nothing folds
  return runs;
}

int Skeleton::pieceAt(double sigma, double n) const {
  applyShear(sigma, n);
  int segment = sigma < 0         ? -1
                : sigma > length_ ? static_cast<int>(segments_.size())
                                  : static_cast<int>(segmentAt(sigma));
  if (style_ == StrokeStyle::Ribbon) return segment;
  // The two sides of the centre line are different pieces only where their tilts differ.
  bool sidesDiffer = false;
  if (segment >= 0 && segment < static_cast<int>(segments_.size())) {
    const Segment& s = segments_[segment];
    sidesDiffer = s.tiltStart[0] != s.tiltStart[1] || s.tiltEnd[0] != s.tiltEnd[1];
  }
  return 2 * (segment + 1) + (sidesDiffer && n < 0 ? 1 : 0);
}

}  // namespace sinew::skeletal
