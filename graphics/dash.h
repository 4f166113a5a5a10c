// Dashing: cutting polylines into the "on" pieces of a PostScript dash pattern.
#pragma once

#include <cstddef>
#include <vector>

#include "graphics/polyline.h"

namespace sinew::graphics {

// setdash's array and offset. Lengths alternate on, off, on, ...; an odd count repeats with the
// roles swapped, as PostScript specifies. Measured in the space of the polylines given to dashing.
struct DashPattern {
  std::vector<double> lengths;
  double offset = 0;
};

// Whether dashing applies: a non-empty pattern of finite non-negative lengths with a positive,
// finite sum. The operator layer rejects the others (setdash: rangecheck, or limitcheck at stroke
// time for an all-zero array); the stroker treats them as solid lines rather than hang.
bool isDashingPattern(const DashPattern& pattern);

// Appends the dashes of `line` to `dashes`, the pattern starting afresh at the offset for each
// call (PostScript restarts it at every subpath). Dashes are open polylines, except that a closed
// line that is "on" where it starts and ends has its last dash joined to its first, as Ghostscript
// does. A dash of zero length is a single vertex whose direction is the tangent of the segment it
// lies on. Every pattern element that ends costs one unit of `budget`; once it is spent the rest
// of the line is dropped, so a tiny pattern on a huge path cannot run away. A pattern that is not
// isDashingPattern leaves the line solid.
void dashPolyline(const Polyline& line, const DashPattern& pattern, std::vector<Polyline>& dashes,
                  size_t& budget);

}  // namespace sinew::graphics
