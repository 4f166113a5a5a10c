// What the painting families share: the stroke outline and rectangle operands.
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

void registerImageOperators(interp::Interpreter&);

}  // namespace sinew::operators
