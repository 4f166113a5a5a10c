// Runs commands as child processes, several at once, each with a time limit, collecting what
// each writes to standard output and standard error (merged, in the order written).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sinew::cli {

struct ChildOutcome {
  std::string output;      // standard output and standard error together
  int exitStatus = -1;     // the exit status, or -1 when the process did not exit normally
  bool timedOut = false;   // killed at the time limit
  std::string startError;  // set when the command could not be started
  int signal = 0;          // the signal that ended it, when one did
  double seconds = 0;      // how long it ran
  long peakMemoryKB = 0;   // its peak resident memory (that of its largest descendant, if any)
};

struct ChildLimits {
  double timeoutSeconds = 120;  // killed beyond it
  // Of what a child writes beyond this many bytes, the middle is dropped: the first three
  // quarters and the last quarter are kept (an error report starts early in an end that can be
  // long: the operand stack).
  size_t keptOutputBytes = SIZE_MAX;
};

// Runs every command (argv vectors; the first word is the program, found on PATH) at most
// `jobs` at a time, in the current folder, and calls `done` with each command's index and
// outcome as it finishes.
void runInParallel(const std::vector<std::vector<std::string>>& commands, int jobs, const ChildLimits& limits,
                   const std::function<void(size_t, ChildOutcome&&)>& done);

}  // namespace sinew::cli
