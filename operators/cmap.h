// The CMap resource category and the CIDInit procedure set (operators/cmap.cpp).
#pragma once

#include <memory>

#include "fonts/cmap.h"
#include "interp/interpreter.h"

namespace sinew::operators {

// The parsed CMap of a CMap dictionary (invalidfont when it has none).
std::shared_ptr<const fonts::CMap> cmapOf(interp::Interpreter&, const interp::Object& cmapDict);
// What defineresource stores in the CMap category: the dictionary, its CodeMap sealed.
interp::Object checkedCMapResource(interp::Interpreter&, const interp::Object& instance);
// The CIDInit procedure set, Identity-H and Identity-V.
void registerCMapOperators(interp::Interpreter&);

}  // namespace sinew::operators
