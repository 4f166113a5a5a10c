// Flattening: curves become line segments that stay within a tolerance of the true curve.
#pragma once

#include <vector>

#include "graphics/path.h"

namespace sinew::graphics {

// No curve is ever split into more segments than this, whatever its coordinates.
inline constexpr int kMaxSegmentsPerCurve = 1 << 16;

// The number of equal-parameter segments that keeps the chords of the cubic p0..p3 within
// `tolerance` of it (Wang's formula). Always in [1, kMaxSegmentsPerCurve]; 1 for non-finite input.
// With an `offsetDistance` (a stroke's half width) the count also keeps the turn per segment small
// enough that an offset that far out is within the tolerance too: there chords err by
// offsetDistance * (1 - cos(turn / 2)), and a curve turns no more than its control polygon.
int cubicSegmentCount(Point p0, Point p1, Point p2, Point p3, double tolerance, double offsetDistance = 0);

// Appends the flattened cubic to `out`: the interior points, then p3 (p0 is not repeated).
void flattenCubic(Point p0, Point p1, Point p2, Point p3, double tolerance, std::vector<Point>& out,
                  double offsetDistance = 0);

// PostScript flattenpath: the same path with every curve replaced by line segments.
// Tolerances that are not positive and finite are raised to a small positive value.
Path flattenPath(const Path& path, double tolerance);

// The polylines a rasterizer fills: one contour per subpath, implicitly closed (the start point is
// not repeated at the end), open subpaths included. A subpath that is a lone moveto is skipped.
void flattenToContours(const Path& path, double tolerance, std::vector<std::vector<Point>>& contours);

}  // namespace sinew::graphics
