// Polylines: a path's subpaths flattened into vertices, the form the stroker and dasher work on.
#pragma once

#include <vector>

#include "graphics/path.h"

namespace sinew::graphics {

struct PolylineVertex {
  Point point;
  // An interior point of a flattened curve: never a corner for the line join, since the corner is
  // an artefact of flattening.
  bool inCurve = false;
  // The curve's tangent arriving here and leaving from here, zero where no curve passes. At the
  // ends of a curve it is the exact tangent; inside a curve it is estimated from the neighbouring
  // chords (and left zero where they turn sharply, near a cusp). The stroker makes the stroke
  // square to these rather than to the chords, whose direction is off by up to half a flattening
  // step - an error the line width would magnify.
  Point tangentIn{}, tangentOut{};
};

// One subpath with no two consecutive vertices equal. A closed polyline does not repeat its first
// vertex at the end; its closing segment is implied. A polyline of a single vertex is a degenerate
// subpath (moveto lineto to the same point, moveto closepath) or a zero-length dash: stroked as a
// dot with round caps, or as a square along `direction` with square caps - only a dash has a
// direction, since the PLRM (and Ghostscript) paint degenerate subpaths with round caps only.
struct Polyline {
  std::vector<PolylineVertex> vertices;
  bool closed = false;
  Point direction{0, 0};
};

// Flattens every subpath that has at least one segment or a closepath (a lone moveto draws
// nothing when stroked) with the given tolerance, which also holds for offsets as far out as
// `offsetDistance` (see cubicSegmentCount). Non-finite points are skipped.
std::vector<Polyline> flattenToPolylines(const Path& path, double tolerance, double offsetDistance = 0);

// The arc length of the polyline, the closing segment included when it is closed.
double polylineLength(const Polyline& line);

}  // namespace sinew::graphics
