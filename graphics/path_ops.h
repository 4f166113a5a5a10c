// Whole-path transformations and builders that PostScript operators need.
#pragma once

#include <vector>

#include "graphics/path.h"

namespace sinew::graphics {

// PostScript reversepath, as Ghostscript 10 does it: every subpath is traversed backwards (a
// closed subpath stays closed: m A l B l C h becomes m C l B l A h), curves with their control
// points swapped, and the subpaths come out in reverse order. Subpaths that are a lone moveto are
// dropped (a closed one, m A h, is kept), unless nothing else is left, in which case the current
// point is kept as a moveto.
Path reversePath(const Path& path);

// The part of `path` where dot(normal, p) <= offset, every subpath taken as closed, as a fill
// takes it. Segments are split where they cross the line; where a subpath runs beyond it, the
// clipped subpath runs along the line instead, from where it left to where it came back. Filled
// with either rule, the result covers the part of what `path` covered on the kept side.
Path clipToHalfPlane(const Path& path, Point normal, double offset);

// Every subpath as a path of its own, in order (a segment after closepath starts a new one at
// the closed one's start).
std::vector<Path> subpathsOf(const Path& path);

// The area enclosed by `path`, every subpath taken as closed, positive where it winds
// counter-clockwise (in a y-up frame): exact for lines and cubics.
double signedArea(const Path& path);

// x y width height rectfill / rectstroke, PDF re: moveto x y, lineto x+w y, lineto x+w y+h,
// lineto x y+h, closepath, each point mapped through `ctm`.
void appendRect(Path& path, const Matrix& ctm, double x, double y, double width, double height);

}  // namespace sinew::graphics
