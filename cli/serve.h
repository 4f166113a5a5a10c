// sinew serve: the browser editor's files and its API over HTTP (docs/serve.md).
#pragma once

namespace sinew::cli {

// `sinew serve [options]`, argv[0] being "serve"; returns the exit status.
int runServeCommand(int argc, char** argv);

}  // namespace sinew::cli
