// The sinew program: runs PostScript files in one interpreter and writes the pages they show.
// The command line is the contract in ../shared/spec/command-line.md (docs/command-line.md).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "cli/options.h"
#include "cli/output.h"
#include "interp/dict.h"
#include "cli/executive.h"
#include "interp/interpreter.h"
#include "interp/scanner.h"
#include "operators/eps.h"
#include "operators/font.h"
#include "operators/graphics_state.h"
#include "operators/operators.h"

using namespace sinew;

namespace {

// %%BoundingBox of an EPS file (the first one that is not "(atend)").
bool readBoundingBox(const std::string& path, double box[4]) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int n = 0; n < 2000 && std::getline(in, line); ++n) {
    if (line.rfind("%%BoundingBox:", 0) != 0) continue;
    std::istringstream s(line.substr(14));
    if (s >> box[0] >> box[1] >> box[2] >> box[3] && box[2] > box[0] && box[3] > box[1]) return true;
  }
  return false;
}

void configureDevice(operators::GraphicsContext& g, const cli::Options& o) {
  g.device.xResolution = o.xResolution;
  g.device.yResolution = o.yResolution;
  g.device.pageWidthPoints = o.pageWidthPoints;
  g.device.pageHeightPoints = o.pageHeightPoints;
  g.device.widthPixels = o.widthPixels;
  g.device.heightPixels = o.heightPixels;
  double box[4];
  if (o.epsCrop && !o.files.empty() && o.files[0] != "-" && readBoundingBox(o.files[0], box)) {
    g.device.pageWidthPoints = box[2] - box[0];
    g.device.pageHeightPoints = box[3] - box[1];
    g.device.originOffset = {-box[0], -box[1]};
    g.device.widthPixels = g.device.heightPixels = 0;
  }
  g.resetPage();
  g.initGraphics();
}

// Ghostscript defines every -d and -s switch in systemdict (and QUIET always), and programs test
// them (waterfal.ps reads QUIET).
void defineSwitches(interp::Interpreter& I, const cli::Options& o) {
  auto define = [&](const std::string& name, const interp::Object& value) {
    interp::dictPut(I.vm, I.systemdict.dict, I.vm.name(name), value);
  };
  interp::Vm::GlobalScope global(I.vm, true);
  define("QUIET", interp::Object::makeBool(o.quiet));
  for (const auto& d : o.definitions) {
    interp::Object value;
    if (d.isString) {
      value = I.vm.newString(d.value);
    } else if (d.value == "true" || d.value == "false") {
      value = interp::Object::makeBool(d.value == "true");
    } else if (!interp::parseNumber(d.value, value)) {
      value = I.vm.name(d.value);
    }
    define(d.name, value);
  }
}

// Renders or writes a page within the job's budgets: the time budget's deadline stops the
// renderer (the job then ends with timeout, as when the loop finds it spent), and a page whose
// rendering needs more memory than the budget has left is VMerror.
void showPage(interp::Interpreter& I, cli::PageOutput& output, const graphics::Page& page) {
  size_t displayList = operators::graphicsOf(I).displayListBytes();
  size_t available = I.vm.bytesAvailable();
  cli::RenderBudget budget{I.deadline(), available > displayList ? available - displayList : 0};
  switch (output.pageShown(page, budget)) {
    case cli::PageOutcome::OutOfTime: I.exhaustBudget(interp::ErrorCode::timeout);
    case cli::PageOutcome::OutOfMemory: interp::throwError(interp::ErrorCode::VMerror);
    case cli::PageOutcome::Done: case cli::PageOutcome::Failed: break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string error;
  auto parsed = cli::parseOptions(argc, argv, error);
  if (!parsed) {
    std::fprintf(stderr, "sinew: %s (sinew --help lists the options)\n", error.c_str());
    return 2;
  }
  cli::Options opt = *parsed;
  if (opt.help) { cli::printUsage(); return 0; }
  if (opt.version) { std::puts("sinew 0.1.0"); return 0; }

  auto output = cli::PageOutput::create(opt, error);
  if (!output) {
    std::fprintf(stderr, "sinew: %s\n", error.c_str());
    return 2;
  }

  // As Ghostscript: standard output is buffered even on a terminal (it is flushed by flush,
  // at the end and before each prompt), while standard error is written at once.
  std::setvbuf(stdout, nullptr, _IOFBF, 1 << 16);
  interp::Interpreter I;
  operators::registerAllOperators(I);
  I.filePolicy.setSafer(opt.safer);
  I.vm.setMemoryLimit(cli::memoryLimitBytes(opt));
  I.budgets.maxOperations = opt.maxOperations;
  I.budgets.timeoutSeconds = opt.timeoutSeconds;
  for (const auto& f : opt.files)
    if (f != "-") I.filePolicy.allowRead(f);

  defineSwitches(I, opt);
  operators::setFontMessagesQuiet(I, opt.quiet);
  operators::setFontSearchPath(I, opt.fontSearchPath);
  operators::setSkeletalDraft(I, opt.draft);

  auto& graphics = operators::graphicsOf(I);
  configureDevice(graphics, opt);
  graphics.pageSink = [&](const graphics::Page& page) { showPage(I, *output, page); };

  if (opt.files.empty() && (opt.interactive || isatty(STDIN_FILENO))) {
    int status = cli::runExecutive(I, {opt.quiet, isatty(STDIN_FILENO) != 0});
    std::string writeError = output->finish();
    if (!writeError.empty()) {
      std::fprintf(stderr, "sinew: %s\n", writeError.c_str());
      return 2;
    }
    return status;
  }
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
      program = operators::programFromFile(I, f, name);
    }
    program.setExecutable(true);
    if (!I.runJob(program)) break;
  }
  I.out().flush();
  std::string writeError = output->finish();
  if (!writeError.empty()) {
    std::fprintf(stderr, "sinew: %s\n", writeError.c_str());
    return 2;
  }
  if (I.exitStatus == 1) std::fprintf(stderr, "sinew: unrecoverable error, exit code 1\n");
  return I.exitStatus;
}
