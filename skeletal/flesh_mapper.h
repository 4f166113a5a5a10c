// Step 4 of the skeletal map: definition-space flesh -> user-space curves. Deformation composes
// the definition frame (backbone, thickness) with a Skeleton; FleshFitter refits every mapped
// flesh segment with lines and cubics by adaptive subdivision until it is within tolerance.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <vector>

#include "graphics/geometry.h"
#include "graphics/path.h"
#include "skeletal/skeleton.h"
#include "skeletal/stroke_definition.h"

namespace sinew::skeletal {

// Caps on the work of one application, shared by everything it expands into.
struct Budget {
  // Work units: output path segments (2M is about 100 MB of path), and kApplicationCost for
  // each application, so expansions that output little still end (a `self` stroke whose
  // picture paints nothing recurses until this runs out).
  static constexpr size_t kDefaultMaxSegments = 2'000'000;
  static constexpr size_t kBytesPerSegment = 50;  // of output path, about
  size_t maxSegments = kDefaultMaxSegments;
  static constexpr size_t kApplicationCost = 32;
  int maxNesting = 64;              // sub-stroke applications inside one another
  size_t maxRandomPoints = 10'000'000;  // dots of one /Random attractor, whatever its /Points
  size_t segments = 0;              // used so far
  // The caller's time budget: polled every few thousand units; once it has passed, spending
  // fails and `outOfTime` says why.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  bool outOfTime = false;
  // Set by applyStroke when a recursive stroke's full expansion did not fit and it was drawn
  // to a lesser depth instead: that depth (-1: no cut).
  int recursionCutTo = -1;

  bool spend(size_t n) {
    size_t before = segments;
    segments += n;
    if (segments > maxSegments || outOfTime) return false;
    if ((before >> 12) != (segments >> 12) && deadline != std::chrono::steady_clock::time_point::max() &&
        std::chrono::steady_clock::now() > deadline) {
      outOfTime = true;
      return false;
    }
    return true;
  }
  bool spent() const { return segments > maxSegments || outOfTime; }
};

// The definition box: backbone start, unit direction, length, and thickness.
struct DefinitionFrame {
  Point origin;
  Point direction{1, 0};
  double backboneLength = 1;
  double thickness = 1;

  // u along the backbone (0..1), v across it in thicknesses (positive on the left).
  Point toUV(Point p) const;
  Point fromUV(Point uv) const;
};

// A stretch of the definition's u along which the map keeps one orientation: it ends at `uEnd`
// (the last one runs on for ever, as the first starts at minus infinity).
struct FoldRun {
  double uEnd = 0;
  int sign = 1;
};

class Deformation {
 public:
  Deformation(const DefinitionFrame& frame, const Skeleton& skeleton, const WidthSpec& width)
      : frame_(frame), skeleton_(skeleton), width_(width) {}

  Point map(Point definitionPoint) const;
  int pieceAt(Point definitionPoint) const;
  // Lateral scale of the map at the point, in user units per definition unit (signed by width).
  double lateralScale(Point definitionPoint, bool withConvergence) const;
  double widthAt(double u) const { return width_.at(u); }
  // /Ribbon: the stretches of u between the places where the flesh turns over, because the path
  // turns back across the nib or the width changes sign; empty where it never does.
  std::vector<FoldRun> ribbonFolds() const;
  const DefinitionFrame& frame() const { return frame_; }
  const Skeleton& skeleton() const { return skeleton_; }

 private:
  DefinitionFrame frame_;
  const Skeleton& skeleton_;
  const WidthSpec& width_;
};

class FleshFitter {
 public:
  // `toDevice` (only its linear part is used) measures errors in device pixels.
  FleshFitter(const Deformation& deformation, const graphics::Matrix& toDevice, double tolerance,
              Budget& budget)
      : deformation_(deformation), toDevice_(toDevice), tolerance_(tolerance), budget_(budget) {}

  // Appends the mapped path to `out`; false when the budget ran out.
  bool mapPath(const Path& definitionPath, Path& out);
  // mapPath for a path that is to be filled nonzero: where a /Ribbon map turns the flesh over,
  // each stretch between the turns is mapped alone and those turned over are reversed, so the
  // layers that fold over one another wind the same way and paint their union, as a nib would.
  bool mapFill(const Path& definitionPath, Path& out);
  // Whether the map turns the flesh over somewhere (see Deformation::ribbonFolds).
  bool turnsFleshOver();
  // Appends the joint wedges the item needs at the skeleton's corners (its cross section at the
  // corner, swept round the outer side); false when the budget ran out.
  bool appendJointWedges(const Path& definitionPath, graphics::FillRule rule, Path& out);

 private:
  struct Curve {
    Point p[4];
    bool cubic = false;
    Point at(double t) const;
  };
  bool mapFolds(const Path& definitionPath, size_t first, size_t last, Path& out);
  bool fit(const Curve& curve, double t0, double t1, Point q0, Point q1, int depth, Path& out);
  bool fitSmooth(const Curve& curve, double t0, double t1, Point q0, Point q1, int depth,
                 Path& out);
  double deviceDistance(Point a, Point b) const;
  Point mapped(const Curve& curve, double t) const { return deformation_.map(curve.at(t)); }

  const Deformation& deformation_;
  graphics::Matrix toDevice_;
  double tolerance_;
  Budget& budget_;
  std::optional<std::vector<FoldRun>> folds_;  // the deformation's ribbonFolds, once needed
};

}  // namespace sinew::skeletal
