// Measuring filled areas, for tests of outlines (strokes, skeletal strokes) against expectations.
#pragma once

#include "graphics/path.h"

namespace sinew::graphics {

// The area `path` covers when filled with `rule`, after flattening with `tolerance`. Exact for the
// flattened path (overlaps counted once): the plane is cut into horizontal bands at every vertex
// and every crossing of two edges, inside which the covered width is linear in y, so its value at
// the band's middle times the band's height is the band's area. The cost grows with the square of
// the number of edges; this is a measuring tool for tests, not for rendering.
// Returns 0 for an empty path or one with non-finite points.
double filledArea(const Path& path, FillRule rule, double tolerance);

}  // namespace sinew::graphics
