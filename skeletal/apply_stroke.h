// Applying a skeletal stroke along a path: the engine behind `stroke` and `strokepath` when a
// skeletal stroke is selected. Output is filled flesh in user space (the caller maps it to the
// device with the CTM), with curves where the flesh is curved.
#pragma once

#include <string>
#include <vector>

#include "graphics/geometry.h"
#include "skeletal/flesh_mapper.h"
#include "skeletal/skeleton.h"
#include "skeletal/stroke_definition.h"

namespace sinew::skeletal {

struct Application {
  Path path;        // user space; every subpath is applied separately
  WidthSpec width;  // user space; a profile is sampled along each subpath
  double shearDegrees = 0;
  Join join = Join::Miter;
  double miterLimit = 10;
  graphics::Matrix ctm;    // user -> device; only for the tolerance and /MinSize
  double tolerance = 0.1;  // device pixels
  Color currentColor;      // what black becomes under /Colorize
};

enum class StrokeError {
  None,
  Undefined,   // a stroke name (the applied one or a sub-stroke's) has no definition
  RangeCheck,  // a bad application: empty width profile, NaN width or shear
  LimitCheck,  // the budget (segments, nesting) ran out
};

// Appends the application's flesh items to `out`, in painting order. On error nothing is
// appended.
StrokeError applyStroke(const StrokeLibrary& library, const std::string& name,
                        const Application& application, Budget& budget,
                        std::vector<FleshItem>& out);

// strokepath: all the application's items together as one path (to be filled nonzero),
// appended to `out`.
StrokeError strokeOutline(const StrokeLibrary& library, const std::string& name,
                          const Application& application, Budget& budget, Path& out);

// /Colorize: the item colour read as a tint, black -> current, white -> white.
Color colorizeTint(Color tint, Color current);

// The colour the stroke's first flesh item paints when applied in `current` (after /Colorize),
// looking into sub-strokes when the picture starts with one; `current` when it paints nothing.
// The colour of the --draft band.
Color firstFleshColor(const StrokeLibrary& library, const std::string& name, Color current);

}  // namespace sinew::skeletal
