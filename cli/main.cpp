// The sinew program: runs PostScript files in one interpreter and writes the pages they show.
// The command line is the contract in ../shared/spec/command-line.md (docs/command-line.md).
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <unistd.h>

#include "cli/options.h"
#include "cli/output.h"
#include "interp/dict.h"
#include "cli/batch.h"
#include "cli/executive.h"
#include "cli/resources.h"
#include "cli/serve.h"
#include "cli/test_runner.h"
#include "interp/interpreter.h"
#include "interp/scanner.h"
#include "interp/stream.h"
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

// The bounding box of an EPS file, as gs_epsf.ps reads it for -dEPSFitPage: the file must
// say it is EPS on its first line (after a DOS EPS header, in the PostScript section), and
// %%HiResBoundingBox wins over %%BoundingBox, and gs fits the page when it reaches
// %%EndComments (a file without one is not fitted).
bool readEpsBoundingBox(const std::string& path, double box[4]) {
  std::ifstream in(path, std::ios::binary);
  unsigned char dos[12] = {};
  in.read(reinterpret_cast<char*>(dos), sizeof dos);
  std::streamoff start = 0;
  if (dos[0] == 0xC5 && dos[1] == 0xD0 && dos[2] == 0xD3 && dos[3] == 0xC6)
    start = dos[4] | dos[5] << 8 | dos[6] << 16 | static_cast<std::streamoff>(dos[7]) << 24;
  in.clear();
  in.seekg(start);
  std::string line;
  if (!std::getline(in, line) || line.rfind("%!PS-Adobe-", 0) != 0 || line.find("EPSF") == std::string::npos)
    return false;
  bool found = false, hiResFound = false;
  for (int n = 0; n < 2000 && std::getline(in, line); ++n) {
    if (line.rfind("%%EndComments", 0) == 0) return found;
    bool hiRes = line.rfind("%%HiResBoundingBox:", 0) == 0;
    if (hiResFound || (!hiRes && line.rfind("%%BoundingBox:", 0) != 0)) continue;
    std::istringstream s(line.substr(hiRes ? 19 : 14));
    double b[4];
    if (s >> b[0] >> b[1] >> b[2] >> b[3] && b[2] > b[0] && b[3] > b[1]) {
      std::copy_n(b, 4, box);
      found = true;
      hiResFound = hiRes;
    }
  }
  return false;
}

// -dEPSFitPage as gs_epsf.ps does it: the box's centre to the page's, turned a quarter when the
// two differ in orientation, scaled to fit the tighter direction.
void fitBoxToPage(operators::GraphicsContext& g, const double box[4]) {
  double pageWidth = g.page.widthPixels * 72.0 / g.device.xResolution;
  double pageHeight = g.page.heightPixels * 72.0 / g.device.yResolution;
  double boxWidth = box[2] - box[0], boxHeight = box[3] - box[1];
  graphics::Matrix m = graphics::Matrix::translation(pageWidth / 2, pageHeight / 2);
  if ((pageWidth - pageHeight) * (boxWidth - boxHeight) < 0) {
    m = graphics::concat(graphics::Matrix::rotation(90), m);
    std::swap(pageWidth, pageHeight);
  }
  double scale = std::min(pageWidth / boxWidth, pageHeight / boxHeight);
  m = graphics::concat(graphics::Matrix::scaling(scale, scale), m);
  m = graphics::concat(graphics::Matrix::translation(-(box[0] + box[2]) / 2, -(box[1] + box[3]) / 2), m);
  g.gs.ctm = graphics::concat(m, g.gs.ctm);
}

// A PDF file (which sinew does not read) is named for what it is, not left to fail as PostScript.
bool isPdfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[5] = {};
  in.read(head, sizeof head);
  return std::string_view(head, sizeof head) == "%PDF-";
}

void configureDevice(operators::GraphicsContext& g, const cli::Options& o) {
  g.device.xResolution = o.xResolution;
  g.device.yResolution = o.yResolution;
  g.device.pageWidthPoints = o.pageWidthPoints;
  g.device.pageHeightPoints = o.pageHeightPoints;
  g.device.widthPixels = o.widthPixels;
  g.device.heightPixels = o.heightPixels;
  // gs's bbox device measures at 4000 dpi unless told otherwise; -dDownScaleFactor renders at
  // the resolution the file will have (sinew's antialiasing is what gs's downscaling gives).
  if (o.device == "bbox" && !o.resolutionGiven) g.device.xResolution = g.device.yResolution = 4000;
  g.device.xResolution /= o.downScaleFactor;
  g.device.yResolution /= o.downScaleFactor;
  g.fixedMedia = o.fixedMedia;
  double box[4];
  std::vector<std::string> files = cli::inputFiles(o);
  if (o.epsCrop && !files.empty() && readBoundingBox(files[0], box)) {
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
  interp::defineSwitch(I, "QUIET", o.quiet ? "true" : "false", false);
  for (const auto& d : o.definitions) interp::defineSwitch(I, d.name, d.value, d.isString);
}

// -- FILE ARGS: ARGUMENTS in userdict, an array of strings, as gs defines it.
void defineArguments(interp::Interpreter& I, const std::vector<std::string>& arguments) {
  interp::Object array = I.vm.newArray(arguments.size());
  for (size_t i = 0; i < arguments.size(); ++i) array.array->elements[i] = I.vm.newString(arguments[i]);
  interp::dictPut(I.vm, I.userdict.dict, I.vm.name("ARGUMENTS"), array);
}

// The file policy of the command line: SAFER reads the files named, -I folders and the
// --permit-file- paths.
void configureFilePolicy(interp::FilePolicy& policy, const cli::Options& o) {
  policy.setSafer(o.safer);
  for (const auto& f : cli::inputFiles(o)) policy.allowRead(f);
  for (const auto& d : o.librarySearchPath) policy.addSearchDirectory(d);
  for (const auto& p : o.permitRead) {
    if (p.back() == '/') policy.allowReadDirectory(p);
    else policy.allowRead(p);
  }
  for (const auto& p : o.permitWrite) policy.allowWrite(p);
  for (const auto& folder : cli::resourceDirectories()) policy.addResourceDirectory(folder);
}

// The program's own output (print, =) to standard error: -sstdout=%stderr, and whenever the
// pages go to standard output.
void sendProgramOutputToStderr(interp::Interpreter& I) {
  static_cast<interp::FileStore*>(I.stdoutFile.external)->stream =
      std::make_shared<interp::StdioStream>(stderr, "%stdout", false, true, false);
}

// Runs one file of the command line; false when the run must end (an error, a file refused),
// with `status` set to 2 where it is a command-line failure.
bool runFile(interp::Interpreter& I, const cli::Options& opt, const std::string& name, int& status) {
  interp::Object program;
  if (name == "-") {
    program = I.stdinFile;
  } else {
    FILE* f = std::fopen(name.c_str(), "rb");
    if (!f) {
      std::fprintf(stderr, "sinew: cannot open %s: %s\n", name.c_str(), std::strerror(errno));
      status = 2;
      return false;
    }
    if (isPdfFile(name)) {
      std::fclose(f);
      std::fprintf(stderr, "sinew: %s: PDF files are not supported (sinew reads PostScript and EPS)\n", name.c_str());
      status = 2;
      return false;
    }
    double box[4];
    if (opt.epsFitPage && readEpsBoundingBox(name, box)) fitBoxToPage(operators::graphicsOf(I), box);
    program = operators::programFromFile(I, f, name);
  }
  program.setExecutable(true);
  return I.runJob(program);
}

// Standard output failed (closed by the reader, a full disk): one line, and status 2.
bool standardOutputFailed() {
  if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return false;
  std::fprintf(stderr, "sinew: cannot write standard output: %s\n",
               errno != 0 ? std::strerror(errno) : "write error");
  return true;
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
  if (argc > 1 && std::string_view(argv[1]) == "test") return cli::runTestCommand(argc - 1, argv + 1);
  if (argc > 1 && std::string_view(argv[1]) == "batch") return cli::runBatchCommand(argc - 1, argv + 1);
  if (argc > 1 && std::string_view(argv[1]) == "serve") return cli::runServeCommand(argc - 1, argv + 1);
  std::string error;
  auto parsed = cli::parseOptions(argc, argv, error);
  if (!parsed) {
    std::fprintf(stderr, "sinew: %s (sinew --help lists the options)\n", error.c_str());
    return 2;
  }
  cli::Options opt = *parsed;
  if (opt.help) { cli::printUsage(); return 0; }
  if (opt.version) { std::puts("sinew 0.1.0"); return 0; }
  for (const auto& warning : opt.warnings) std::fprintf(stderr, "sinew: warning: %s\n", warning.c_str());
  // A reader that goes away (| head) is a write error reported once, not a silent death.
  std::signal(SIGPIPE, SIG_IGN);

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
  if (opt.programOutputToStderr) sendProgramOutputToStderr(I);
  configureFilePolicy(I.filePolicy, opt);
  I.vm.setMemoryLimit(interp::memoryLimitBytes(opt.maxMemoryMB));
  I.budgets.maxOperations = opt.maxOperations;
  I.budgets.timeoutSeconds = opt.timeoutSeconds;

  defineSwitches(I, opt);
  if (!opt.arguments.empty()) defineArguments(I, opt.arguments);
  operators::setFontMessagesQuiet(I, opt.quiet);
  operators::setFontSearchPath(I, opt.fontSearchPath);
  operators::setSkeletalDraft(I, opt.draft);

  auto& graphics = operators::graphicsOf(I);
  configureDevice(graphics, opt);
  graphics.device.keepsStrokes = output->keepsStrokes();
  graphics.pageSink = [&](const graphics::Page& page) { showPage(I, *output, page); };

  int status = 0;
  if (opt.inputs.empty() && (opt.interactive || isatty(STDIN_FILENO))) {
    status = cli::runExecutive(I, {opt.quiet, isatty(STDIN_FILENO) != 0});
  } else {
    if (opt.inputs.empty()) opt.inputs.push_back({cli::Input::Kind::File, "-"});
    for (const auto& input : opt.inputs) {
      if (input.kind == cli::Input::Kind::Code) {
        interp::Object code = I.vm.newString(input.text);
        code.setExecutable(true);
        if (!I.runJob(code)) break;
      } else if (!runFile(I, opt, input.text, status)) {
        break;
      }
    }
    if (status == 0) status = I.exitStatus;
  }
  I.out().flush();
  std::string writeError = output->finish();
  if (!writeError.empty()) {
    std::fprintf(stderr, "sinew: %s\n", writeError.c_str());
    return 2;
  }
  if (standardOutputFailed()) return 2;
  if (status == 1) std::fprintf(stderr, "sinew: unrecoverable error, exit code 1\n");
  return status;
}
