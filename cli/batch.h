// sinew batch [options] FILES|DIRS: renders many files, each in its own sinew process, several at
// once, with outputs named from a template, a JSON-lines report, and resumption (docs/batch.md).
#pragma once

namespace sinew::cli {

// argv[0] is "batch". Returns the exit status: 0 when every file rendered (or was complete
// already), 1 when any failed, 2 on a usage error or a report that cannot be written.
int runBatchCommand(int argc, char** argv);

}  // namespace sinew::cli
