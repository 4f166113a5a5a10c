// The sinew command line: see ../shared/spec/command-line.md (docs/command-line.md).
#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

#include "cli/executive.h"
#include "interp/interpreter.h"
#include "operators/operators.h"

using namespace sinew;

namespace {

struct Options {
  std::vector<std::string> files;
  bool quiet = false;
  bool safer = true;
  bool interactive = false;  // --interactive: the executive even without a terminal
};

void usage(FILE* f) {
  std::fputs("usage: sinew [options] [FILE ...]\n"
             "  -q             quiet\n"
             "  -dSAFER        restrict file access (default); -dNOSAFER opens the file system\n"
             "  --interactive  the interactive executive even when stdin is not a terminal\n"
             "  -h, --help     this text; --version\n", f);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-q" || a == "-dQUIET") opt.quiet = true;
    else if (a == "-dSAFER") opt.safer = true;
    else if (a == "-dNOSAFER") opt.safer = false;
    else if (a == "-dBATCH" || a == "-dNOPAUSE") {}
    else if (a == "--interactive") opt.interactive = true;
    else if (a == "-h" || a == "--help") { usage(stdout); return 0; }
    else if (a == "--version") { std::puts("sinew 0.1.0"); return 0; }
    else if (a == "-") opt.files.push_back(a);
    else if (a.size() > 1 && a[0] == '-') {
      std::fprintf(stderr, "sinew: unknown option %s\n", a.c_str());
      return 2;
    } else opt.files.push_back(a);
  }

  // As Ghostscript: standard output is buffered even on a terminal (it is flushed by flush,
  // at the end and before each prompt), while standard error is written at once.
  std::setvbuf(stdout, nullptr, _IOFBF, 1 << 16);
  interp::Interpreter I;
  operators::registerAllOperators(I);
  I.filePolicy.setSafer(opt.safer);
  for (const auto& f : opt.files)
    if (f != "-") I.filePolicy.allowRead(f);

  if (opt.files.empty() && (opt.interactive || isatty(STDIN_FILENO)))
    return cli::runExecutive(I, {opt.quiet, isatty(STDIN_FILENO) != 0});
  if (opt.files.empty()) opt.files.push_back("-");
  for (const auto& name : opt.files) {
    interp::Object program;
    if (name == "-") {
      program = I.stdinFile;
    } else {
      FILE* f = std::fopen(name.c_str(), "rb");
      if (!f) {
        std::fprintf(stderr, "sinew: cannot open %s: %s\n", name.c_str(), std::strerror(errno));
        return 2;
      }
      program = I.newFileObject(std::make_shared<interp::StdioStream>(f, name, true, false, true));
    }
    program.setExecutable(true);
    if (!I.runJob(program)) break;
  }
  I.out().flush();
  if (I.exitStatus == 1) std::fprintf(stderr, "sinew: unrecoverable error, exit code 1\n");
  return I.exitStatus;
}
