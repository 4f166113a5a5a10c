// Function dictionaries (PLRM 3rd ed. 3.10, FunctionType 0, 2, 3, 4) read into paint::Function, as
// shading dictionaries use them, and the reading helpers the shading reader shares.
#pragma once

#include <cstdint>
#include <vector>

#include "interp/interpreter.h"
#include "paint/function.h"

namespace sinew::operators {

// The function dictionary `d` (typecheck, rangecheck, undefined as Ghostscript reports them).
paint::Function readFunction(interp::Interpreter& I, const interp::Object& d, int depth = 0);

// The array of numbers `a` (typecheck unless numbers).
std::vector<double> numbers(const interp::Object& a);
// The numbers in `d`'s entry `key` (`absent` when missing); rangecheck unless `size` of them
// (when size is not 0).
std::vector<double> numbersOf(interp::Interpreter& I, const interp::Object& d, const char* key,
                              std::vector<double> absent, size_t size = 0);
// The bytes of a string or (read to its end, at most `limit`) a file; typecheck otherwise.
std::vector<uint8_t> dataSourceBytes(const interp::Object& source, size_t limit);

}  // namespace sinew::operators
