// Polylines from paths, and the winding number of a point: what anchor regions, joint cross
// sections and the tests need. Flesh output itself is never flattened.
#pragma once

#include <vector>

#include "graphics/path.h"

namespace sinew::skeletal {

using Polyline = std::vector<graphics::Point>;

// Every subpath as a polyline, closed implicitly (as for filling); cubics are divided into
// chords within `tolerance`.
std::vector<Polyline> flattenForFill(const graphics::Path& path, double tolerance);

// The winding number of `p` for the implicitly closed polylines.
int windingNumber(const std::vector<Polyline>& polylines, graphics::Point p);

}  // namespace sinew::skeletal
