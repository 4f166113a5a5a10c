// The interactive executive: what `sinew` runs with no file and a terminal on standard input.
#pragma once

#include "interp/interpreter.h"

namespace sinew::cli {

struct ExecutiveOptions {
  bool quiet = false;
  // Line editing and history with libedit (a terminal); otherwise plain lines from stdin, the
  // prompts still written to stdout (the --interactive test mode).
  bool lineEditing = true;
};

// Reads statements with Ghostscript's prompts (PS>, PS<n> with n operands), runs each one,
// reports errors as Ghostscript does and goes on, until quit or the end of input. Returns the
// exit status.
int runExecutive(interp::Interpreter& I, const ExecutiveOptions& options);

}  // namespace sinew::cli
