// resourceforall over the resource categories (operators/resource_forall.cpp).
#pragma once

#include "interp/interpreter.h"

namespace sinew::operators {

void registerResourceForall(interp::Interpreter&);

}  // namespace sinew::operators
