// Program files as Ghostscript's `run` takes them (Resource/Init/gs_epsf.ps): a DOS EPS file (the
// 30-byte binary header with a TIFF or WMF preview, as Illustrator and CorelDRAW write) runs its
// PostScript section; an EPS file (`%!PS-Adobe-N.N EPSF-N.N`) runs inside a save, shows its page
// if it did not, and leaves nothing on the stacks or in VM. `-dNOEPS` turns the second off.
#pragma once

#include <cstdio>
#include <string>

#include "interp/interpreter.h"

namespace sinew::operators {

// The executable object that runs the program in `file` (opened for reading, at its start; this
// takes ownership). `name` is the file name that errors and `currentfile` report.
interp::Object programFromFile(interp::Interpreter& I, FILE* file, const std::string& name);

}  // namespace sinew::operators
