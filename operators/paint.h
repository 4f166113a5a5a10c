// What the painting families share: the stroke outline, rectangle operands, and the hook through
// which the skeletal family takes over stroke and strokepath.
#pragma once

#include <array>
#include <vector>

#include "graphics/path.h"
#include "interp/interpreter.h"

namespace sinew::operators {

// The outline PostScript's stroke would paint for the current path (device space).
graphics::Path strokeOutlineOfCurrentPath(interp::Interpreter& I);

// x y w h, or a numeric array: the rectangles of rectfill/rectstroke/rectclip.
std::vector<std::array<double, 4>> rectangleOperands(interp::Interpreter& I, size_t& consumed);

// Installed by the skeletal family: called by stroke (strokepath = false) and strokepath when a
// skeletal stroke is selected.
using StrokeHook = void (*)(interp::Interpreter&, bool strokepath);
extern StrokeHook skeletalStrokeHook;

void registerImageOperators(interp::Interpreter&);

}  // namespace sinew::operators
