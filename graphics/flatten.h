// Flattening: curves become line segments that stay within a tolerance of the true curve.
#pragma once

#include <vector>

#include "graphics/path.h"

namespace sinew::graphics {

// The one flattener of cubics: raster/, skeletal/ and graphics/ itself all divide curves here.
// A curve is cut into n equal steps of t, with n from Wang's formula, and every point is evaluated
// directly from the Bernstein polynomial, b0 p0 + b1 p1 + b2 p2 + b3 p3 (not by forward
// differences, so no error accumulates over many steps). The rasterizer's private copy this
// replaced computed the same n and the same points bit for bit, and skeletal's the same for finite
// curves and positive tolerances; their caps differed (4096 against 65536), so the cap is a
// parameter and every caller keeps its own, which keeps renders byte-identical.

// The cap of geometry that stays geometry (flattenpath, stroke outlines, measurements): no curve
// is ever split into more segments than this, whatever its coordinates.
inline constexpr int kMaxSegmentsPerCurve = 1 << 16;

// Below this a tolerance would only produce the segment cap. graphics' own path-level
// flatteners (flattenPath, flattenToContours, flattenToPolylines, strokeOutline) raise smaller,
// negative and NaN tolerances to it; the curve-level functions below take the tolerance as given.
inline constexpr double kMinFlatteningTolerance = 1e-6;
inline double usableFlatteningTolerance(double tolerance) {
  return tolerance >= kMinFlatteningTolerance ? tolerance : kMinFlatteningTolerance;  // NaN too
}

// The number of equal-parameter segments that keeps the chords of the cubic p0..p3 within
// `tolerance` of it (Wang's formula): always in [1, maxSegments] (maxSegments >= 1); 1 for
// non-finite input, maxSegments for a tolerance that is not positive.
// With an `offsetDistance` (a stroke's half width) the count also keeps the turn per segment small
// enough that an offset that far out is within the tolerance too: there chords err by
// offsetDistance * (1 - cos(turn / 2)), and a curve turns no more than its control polygon.
int cubicSegmentCount(Point p0, Point p1, Point p2, Point p3, double tolerance, double offsetDistance = 0,
                      int maxSegments = kMaxSegmentsPerCurve);

// Appends the flattened cubic to `out`: the interior points, then exactly p3 (p0 is not repeated).
void flattenCubic(Point p0, Point p1, Point p2, Point p3, double tolerance, std::vector<Point>& out,
                  double offsetDistance = 0, int maxSegments = kMaxSegmentsPerCurve);

// PostScript flattenpath: the same path with every curve replaced by line segments.
// Tolerances that are not positive and finite are raised to a small positive value.
Path flattenPath(const Path& path, double tolerance);

// The polylines a rasterizer fills: one contour per subpath, implicitly closed (the start point is
// not repeated at the end), open subpaths included. A subpath that is a lone moveto is skipped.
void flattenToContours(const Path& path, double tolerance, std::vector<std::vector<Point>>& contours);

}  // namespace sinew::graphics
