// The PostScript stroker: the outline that `stroke` fills and `strokepath` returns.
#pragma once

#include <cstdint>
#include <vector>

#include "graphics/path.h"

namespace sinew::graphics {

enum class LineCap : uint8_t { Butt, Round, Square };      // setlinecap 0 1 2
enum class LineJoin : uint8_t { Miter, Round, Bevel };     // setlinejoin 0 1 2

// The stroke parameters of the graphics state; lengths are in user space.
struct StrokeStyle {
  double lineWidth = 1;  // 0: the thinnest line the device can draw (here 1 device pixel)
  LineCap cap = LineCap::Butt;
  LineJoin join = LineJoin::Miter;
  double miterLimit = 10;
  std::vector<double> dashArray;  // empty: solid
  double dashOffset = 0;
  bool strokeAdjust = false;
};

// Never more pattern elements than this in one stroke; beyond it the rest of the path is dropped.
inline constexpr size_t kMaxDashesPerStroke = 1000000;

// The outline of stroking `devicePath` (device space, as the path is kept) with `style` under
// `ctm`, as a device-space path to fill with the nonzero rule: a union of closed pieces, each
// oriented with positive area. Curves and round parts are flattened so that the outline is within
// `tolerance` device units of the exact one. A singular CTM gives an empty outline.
Path strokeOutline(const Path& devicePath, const StrokeStyle& style, const Matrix& ctm, double tolerance);

// The largest factor by which `m` stretches a vector (its largest singular value).
double maxScale(const Matrix& m);

}  // namespace sinew::graphics
