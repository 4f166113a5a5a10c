// sinew's own resource folder: the harness and the stroke library (strokes/), installed under
// DATADIR/sinew and placed in the build tree at the same place relative to the executable.
#pragma once

#include <string>
#include <vector>

namespace sinew::cli {

// The existing resource folders, first the one beside the running executable (so that a moved
// installation or the build tree finds its own), then the configured install folder.
std::vector<std::string> resourceDirectories();

// The path of a file in the first resource folder that holds it, or empty.
std::string findResource(const std::string& name);

// The running sinew executable, to start more of itself ("sinew" from PATH if unknown).
std::string selfExecutable();
// The folder of the running executable, or empty when it cannot be known.
std::string executableFolder();

}  // namespace sinew::cli
