// Runs commands as child processes, several at once, each with a time limit, collecting what
// each writes to standard output and standard error (merged, in the order written).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace sinew::cli {

struct ChildOutcome {
  std::string output;      // standard output and standard error together
  int exitStatus = -1;     // the exit status, or -1 when the process did not exit normally
  bool timedOut = false;   // killed at the time limit
  std::string startError;  // set when the command could not be started
  double seconds = 0;      // how long it ran
};

// Runs every command (argv vectors; the first word is the program, found on PATH) at most
// `jobs` at a time, in the given working directory's current folder, and calls `done` with each
// command's index and outcome as it finishes.
void runInParallel(const std::vector<std::vector<std::string>>& commands, int jobs, double timeoutSeconds,
                   const std::function<void(size_t, ChildOutcome&&)>& done);

}  // namespace sinew::cli
