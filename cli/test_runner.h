// sinew test [options] FILES|DIRS: runs PostScript test files written on the harness
// (testsuite/harness.ps, installed as sinew's resource) and reports TAP or JUnit XML.
#pragma once

namespace sinew::cli {

// argv[0] is "test". Returns the exit status: 0 when every test passed, 1 on a failure, an error
// or a disagreement, 2 on a usage error.
int runTestCommand(int argc, char** argv);

}  // namespace sinew::cli
