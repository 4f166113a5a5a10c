// Insideness testing (PLRM 8.1 "Insideness-Testing Operators"): whether painting a path would
// touch a region. Device-independent; the region is usually the device pixel holding a point.
#pragma once

#include "graphics/path.h"

namespace sinew::graphics {

// True when the area `fill` paints under `rule` and the interior of `aperture` (nonzero)
// overlap; regions that only touch along an edge or at a corner do not overlap.
// Curves are flattened to within `tolerance`.
bool fillOverlaps(const Path& fill, FillRule rule, const Path& aperture, double tolerance);

// The device pixel that holds `devicePoint`, as a closed square path.
Path pixelAperture(Point devicePoint);

}  // namespace sinew::graphics
