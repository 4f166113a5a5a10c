// Steps 1-3 of the skeletal map: one subpath of the application path, parametrised by arc
// length, with a frame (tangent, lateral axis) at every arc length, and the map
// (arc length sigma, lateral offset n) -> user space. See apply_stroke.cpp for the method.
#pragma once

#include <vector>

#include "graphics/path.h"
#include "skeletal/stroke_definition.h"

namespace sinew::skeletal {

enum class Join { Miter, Round, Bevel };

struct SkeletonOptions {
  Join join = Join::Miter;
  double miterLimit = 10;
  Overlap overlap = Overlap::Avoid;
  StrokeStyle style = StrokeStyle::Normal;
  double shearDegrees = 0;
  double negligibleLength = 0;  // segments no longer than this (user space) are dropped
  // How far the flesh reaches on either side (user space; half the width for a band): the
  // corner tilts of a segment too short for their lateral lines not to cross within this reach
  // are dropped (see Skeleton::fitTiltsToSegments). 0: no tilt is dropped.
  double lateralReach = 0;
  // A joint's tilt slides the flesh along the parallel curve rather than out on a straight
  // lateral line (see Skeleton::slidLateralPoint), on segments at least this long.
  bool followParallelCurves = false;
  double parallelCurveMinLength = 0;
};

// A corner of the subpath where the map jumps from one segment's lateral axis to the other's, on
// one side or both, so the flesh leaves something to fill. The outer side runs from outerIn to
// outerOut around `at`; the inner side is the opposite one.
struct JointWedge {
  Point at;
  Point inTangent, outTangent;  // unit
  double sigma = 0;             // arc length of the corner
  double outerSide = 1;         // +1: the outer side is the left (n > 0), -1: the right
  // The outer side's lateral axis at the corner on the in- and out-segment, per unit of offset:
  // the normal outerSide * leftNormal(tangent), turned by the shear on a curved segment, cos a
  // times it on a straight one (see Skeleton::applyShear).
  Point outerIn, outerOut;
  Join shape = Join::Round;     // Miter only when the mitre is within the limit
  // The closing corner of a closed subpath: the flesh ends there and starts again, so no flesh
  // spans the chord between the two normals and the joint fills the whole sector.
  bool closing = false;
  bool outerCap = false;    // the outer side is filled with `shape` (no mitre made by the map)
  // The inner side does not converge (/Allow, a near U-turn, a segment too short for the
  // convergence): the flesh's chord across it cancels what it crosses, so the joint paints it.
  bool innerFolds = false;
};

// A stretch of the path along which a /Ribbon map keeps one orientation: it ends at arc length
// `sigmaEnd` (the last one runs on for ever, as the first runs from minus infinity), and `sign`
// is that of cross(tangent, ribbon axis).
struct OrientationRun {
  double sigmaEnd = 0;
  int sign = 1;
};

class Skeleton {
 public:
  // A turn of the lateral axis by the angle whose sine and cosine these are (the shear's on a
  // curved segment, none on a straight one).
  struct FrameTurn {
    double sin = 0, cos = 1;
    Point turned(Point v) const;  // toward the tangent when v is the left normal
    // (N + tilt T) turned: every point of the map is P(sigma) + n lateralAxis.
    Point lateralAxis(Point tangent, double tilt) const;
  };

  // One skeleton per subpath with positive length; degenerate and non-finite subpaths are skipped.
  static std::vector<Skeleton> fromPath(const Path& path, const SkeletonOptions& options);

  double length() const { return length_; }
  bool closed() const { return closed_; }
  // The point at arc length sigma (extrapolated along the end tangents), offset n laterally.
  Point map(double sigma, double n) const;
  // The lateral scale of the map at (sigma, n) relative to a straight application: 1 on the
  // centre line, falling to 0 at the centre of curvature on the inner side.
  double lateralConvergence(double sigma, double n) const;
  // Which smooth piece of the map (sigma, n) is in: the map is smooth within one piece, so
  // refitting splits flesh curves where the piece changes.
  int pieceAt(double sigma, double n) const;
  const std::vector<JointWedge>& wedges() const { return wedges_; }
  // /Ribbon: where the path turns back across the nib the map's orientation changes and the
  // flesh folds over itself; these are the stretches between such turns. Empty for /Normal.
  std::vector<OrientationRun> ribbonOrientation() const;

 private:
  friend class SkeletonBuilder;
  struct Segment {
    Point p0, c1, c2, p3;
    bool cubic = false;
    bool slides = false;  // followParallelCurves on this segment
    double start = 0, length = 0;
    std::vector<double> arcLength;  // cubic: arc length at t = j / kArcSamples
    // Tilt of the lateral axis along the tangent, D = N + tilt T, per side ([0] left, [1] right),
    // at the segment's start and end; linear in between so lateral lines meet where the end
    // bisectors meet.
    double tiltStart[2] = {0, 0}, tiltEnd[2] = {0, 0};
  };
  struct Frame {
    Point point, tangent;
    double curvature = 0;
  };

  Frame frameAt(const Segment& segment, double s) const;
  // frameAt, extended along the end tangents beyond the segment.
  Frame frameAlong(const Segment& segment, double s) const;
  // map() with followParallelCurves, on a segment.
  Point slidLateralPoint(const Segment& segment, double local, double n, FrameTurn turn) const;
  // A corner whose tilts put one side's lateral lines of both segments on the bisector; a mitre
  // keeps the wedge that fills it should its tilt be dropped.
  struct TiltedCorner {
    size_t in, out;
    int side;
    bool mitre;
    size_t wedge;  // the corner's entry in wedges_
  };
  size_t segmentAt(double sigma) const;
  void addJoint(size_t in, size_t out, bool closing, const SkeletonOptions& options,
                std::vector<TiltedCorner>& tilted);
  void fitTiltsToSegments(std::vector<TiltedCorner>& tilted, double reach);
  // A shear turns the lateral axis in the frame on curved segments, as the contract says, and
  // slides the flesh along straight ones, (sigma, n) -> (sigma + n sin a, n cos a) in the
  // unsheared map. The two are the same along a line; the slide keeps the flesh whole through a
  // corner between lines (it crosses on the bisector) where turned frames leave notches and
  // spurs, and the choice per segment keeps the map continuous in the path: a kink that comes
  // and goes changes the flesh near it only. Returns the turn left for the frame.
  FrameTurn applyShear(double& sigma, double& n) const;
  // JointWedge::outerIn/outerOut of the segment whose tangent at the corner this is.
  Point cornerLateral(Point tangent, double outerSide, double sigma) const;

  std::vector<Segment> segments_;
  std::vector<JointWedge> wedges_;
  double length_ = 0;
  bool closed_ = false;
  StrokeStyle style_ = StrokeStyle::Normal;
  Overlap overlap_ = Overlap::Avoid;
  double shearSin_ = 0, shearCos_ = 1;
  Point ribbonAxis_{0, 1};
};

}  // namespace sinew::skeletal
