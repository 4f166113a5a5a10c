// Text forms of objects exactly as Ghostscript prints them: `=`/`cvs` (the "string value") and
// `==` (the syntactic form, which truncates long strings and names at 200 characters).
#pragma once

#include <string>

#include "interp/object.h"
#include "interp/vm.h"

namespace sinew::interp {

class Interpreter;

// %.{precision}g as Ghostscript formats it (see format.cpp).
std::string formatLikeGhostscript(double v, int precision);
// %g, as Ghostscript's cvs formats reals ("1.0" keeps its point).
std::string formatRealForCvs(float v);
// The shortest of %g and %.9g that reads back as the same single-precision value.
std::string formatRealForPrint(float v);

// The `cvs` / `=` text; `--nostringval--` for types without one.
std::string cvsText(const Interpreter& interp, const Object& o);
// The `==` text of a simple object or string (arrays are printed element by element by writeSyntax).
std::string syntaxText(const Interpreter& interp, const Object& o);
// The whole `==` form, arrays included.
std::string syntaxForm(const Interpreter& interp, const Object& o);

}  // namespace sinew::interp
