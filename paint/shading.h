// Smooth shadings (PLRM 3rd ed. 4.9.3): axial (ShadingType 2) and radial (ShadingType 3), with
// their colours from exponential (FunctionType 2) and stitching (FunctionType 3) functions, as
// shfill and shading patterns (PatternType 2) paint them. The shading is painted as bands of
// constant colour one device pixel wide or less (or one 1/255 step of colour), each band reaching into the next so that
// antialiased edges leave no seams; radial shadings as rings from the largest circle to the
// smallest, likewise.
#pragma once

#include <memory>
#include <vector>

#include "paint/color.h"
#include "paint/page_painter.h"

namespace sinew::paint {

// A function of one input (the shading's t) with `outputs` results.
struct ShadingFunction {
  int type = 2;                  // 2 exponential, 3 stitching
  double domain[2] = {0, 1};
  std::vector<double> range;     // pairs of output bounds; empty when unbounded
  // Type 2: C0 + t^N (C1 - C0).
  std::vector<double> c0, c1;
  double exponent = 1;
  // Type 3: the functions, the bounds between them and each one's [e0 e1] input interval.
  std::vector<ShadingFunction> functions;
  std::vector<double> bounds, encode;

  size_t outputs() const;
  // Writes outputs() values for input t (clipped to the domain).
  void evaluate(double t, double* out) const;
};

struct Shading {
  int type = 2;                   // 2 axial, 3 radial
  double coords[6] = {0, 0, 0, 0, 0, 0};  // x0 y0 x1 y1, or x0 y0 r0 x1 y1 r1 (shading space)
  double domain[2] = {0, 1};      // t at the start and at the end
  bool extend[2] = {false, false};
  PaintColor space;               // family and count of the colour space (components unused)
  // One function of `space.count` outputs, or `space.count` functions of one output each.
  std::vector<ShadingFunction> functions;

  // The colour at parameter t (in the domain).
  Color colorAt(double t) const;
};

// The most bands one shading is painted with.
inline constexpr int kMaxShadingBands = 4096;

// Paints `shading` (whose space maps to the device by `toDevice`) over `devicePath` filled by
// `rule`, under `state`'s clip; shfill passes the page's rectangle.
void paintShading(PagePainter& painter, const Shading& shading, const Matrix& toDevice,
                  const DeviceGraphicsState& state, const Path& devicePath, graphics::FillRule rule);

}  // namespace sinew::paint
