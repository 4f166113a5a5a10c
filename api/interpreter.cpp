// The library's Interpreter: one interp::Interpreter with every operator family, set up from
// Options as the command line sets up its own (cli/main.cpp), its standard streams captured and
// its pages handed to a PageOutput.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <stdexcept>

#include "api/page_output.h"
#include "interp/dict.h"
#include "interp/interpreter.h"
#include "interp/scanner.h"
#include "operators/eps.h"
#include "operators/font.h"
#include "operators/graphics_state.h"
#include "operators/operators.h"
#include "sinew/sinew.h"

namespace sinew {

const char* version() { return "0.1.0"; }

namespace {

// Standard output or error of a session: handed to a handler, or gathered for the RunResult.
class CaptureStream final : public interp::Stream {
 public:
  CaptureStream(const char* name, std::string& text, const TextHandler& handler)
      : text_(text), handler_(handler) { name_ = name; }
  bool canWrite() const override { return true; }
  bool write(const uint8_t* data, size_t n) override {
    std::string_view bytes(reinterpret_cast<const char*>(data), n);
    if (handler_) handler_(bytes);
    else text_.append(bytes);
    return true;
  }

 private:
  std::string& text_;
  const TextHandler& handler_;
};

// -d and -s switches in systemdict, and QUIET, as Ghostscript defines them.
void defineSwitches(interp::Interpreter& I, const Options& o) {
  interp::defineSwitch(I, "QUIET", o.quiet ? "true" : "false", false);
  for (const Definition& d : o.definitions) interp::defineSwitch(I, d.name, d.value, d.isString);
}

// The line (from 1) of the byte at `position` - 1 in `text`: the last byte the scanner read, a
// token's end or the white space after it. CR LF counts as one line end, as the scanner reads it.
int lineAt(std::string_view text, int64_t position) {
  size_t end = std::min<size_t>(text.size(), position > 0 ? static_cast<size_t>(position - 1) : 0);
  int line = 1;
  for (size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') ++line;
    else if (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n')) ++line;
  }
  return line;
}

// A folder of its own under the system's temporary folder, removed with what it holds: where
// encodePagesTo has the pages written before it hands their bytes over.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::error_code ec;
    std::string pattern = (std::filesystem::temp_directory_path(ec) / "sinew-pages-XXXXXX").string();
    if (ec) pattern = "/tmp/sinew-pages-XXXXXX";
    if (mkdtemp(pattern.data())) path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return path_; }  // empty when it could not be made

  // The files in the folder as (page number, bytes), pages in order: "page-N.ext" is page N,
  // a name without a number (a PDF, a GIF) page 0.
  std::vector<std::pair<int, std::string>> takeFiles() const {
    std::vector<std::pair<int, std::string>> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(path_, ec)) {
      std::string name = entry.path().filename().string();
      int page = std::atoi(name.c_str() + std::min<size_t>(name.size(), 5));
      std::ifstream in(entry.path(), std::ios::binary);
      files.emplace_back(page, std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()});
    }
    std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    return files;
  }

 private:
  std::string path_;
};

// The page file name in a folder for an encodePagesTo format: "png" gives page-%d.png; a
// device name gives no extension (the device says the format).
std::string pagePattern(const std::string& folder, const std::string& format, bool isDevice) {
  return folder + "/page-%d" + (isDevice ? "" : "." + format);
}

// Whether `format` names a device rather than an extension; throws when it is neither.
bool isDeviceName(const std::string& format) {
  std::string error;
  if (api::PageOutput::toFiles(api::PageSettings{}, pagePattern("/nonexistent", format, false), "", error)) return false;
  if (api::PageOutput::toFiles(api::PageSettings{}, pagePattern("/nonexistent", format, true), format, error)) return true;
  throw std::invalid_argument("unknown output format " + format);
}

api::PageSettings pageSettings(const Options& o) {
  return {o.firstPage, o.lastPage, o.threads, o.antialias, o.linearBlend, o.transparentBackground};
}

}  // namespace

struct Interpreter::Impl {
  Options options;
  // Where pages go: made afresh for each run from these.
  enum class Destination { Discard, Rasters, Files, Memory } destination = Destination::Discard;
  PixelFormat format = PixelFormat::RGBA8;
  RasterHandler rasterHandler;
  std::string path, device;
  FileHandler fileHandler;  // Memory: the files of `device`, a device name when deviceIsName
  bool deviceIsName = false;
  TextHandler stdoutHandler, stderrHandler;

  // Of the run in progress. Declared before the session, whose streams write into them.
  std::string stdoutText, stderrText;
  std::unique_ptr<api::PageOutput> output;
  std::unique_ptr<TemporaryFolder> pagesFolder;  // Memory: where the run's files are written
  int pagesShown = 0;
  std::unique_ptr<interp::Interpreter> machine;  // the session, made on the first run

  interp::Interpreter& session();
  void showPage(const graphics::Page& page);
  std::unique_ptr<api::PageOutput> makeOutput();
  void handOverFiles(RunResult& result);
  // Runs the job `program` makes; `source` gives the program's text, read only to name the line
  // of an error in it.
  RunResult run(const std::function<interp::Object(interp::Interpreter&)>& program,
                const std::function<std::string()>& source);
};

interp::Interpreter& Interpreter::Impl::session() {
  if (machine) return *machine;
  machine = std::make_unique<interp::Interpreter>();
  interp::Interpreter& I = *machine;
  operators::registerAllOperators(I);
  I.filePolicy.setSafer(options.safer);
  for (const std::string& p : options.readablePaths) {
    if (!p.empty() && p.back() == '/') I.filePolicy.allowReadDirectory(p);
    else I.filePolicy.allowRead(p);
  }
  for (const std::string& folder : options.resourceFolders) I.filePolicy.addResourceDirectory(folder);
  I.vm.setMemoryLimit(interp::memoryLimitBytes(options.budgets.maxMemoryMB));
  I.budgets.maxOperations = options.budgets.maxOperations;
  I.budgets.timeoutSeconds = options.budgets.timeoutSeconds;
  I.stdinFile = I.newFileObject(std::make_shared<interp::MemoryStream>(std::vector<uint8_t>{}, "%stdin"));
  I.stdoutFile = I.newFileObject(std::make_shared<CaptureStream>("%stdout", stdoutText, stdoutHandler));
  I.stderrFile = I.newFileObject(std::make_shared<CaptureStream>("%stderr", stderrText, stderrHandler));
  for (interp::Object* f : {&I.stdinFile, &I.stdoutFile, &I.stderrFile}) f->gc->global = true;
  defineSwitches(I, options);
  operators::setFontMessagesQuiet(I, options.quiet);
  operators::setFontSearchPath(I, options.fontSearchPath);
  operators::setSkeletalDraft(I, options.draft);
  auto& g = operators::graphicsOf(I);
  g.device.xResolution = options.xResolution;
  g.device.yResolution = options.yResolution;
  g.device.pageWidthPoints = options.pageWidthPoints;
  g.device.pageHeightPoints = options.pageHeightPoints;
  g.device.widthPixels = options.widthPixels;
  g.device.heightPixels = options.heightPixels;
  g.resetPage();
  g.initGraphics();
  g.pageSink = [this](const graphics::Page& page) { showPage(page); };
  return I;
}

// As the command line: within the job's budgets, the deadline stops the renderer (the job ends
// with timeout) and a page that needs more memory than is left is VMerror.
void Interpreter::Impl::showPage(const graphics::Page& page) {
  interp::Interpreter& I = *machine;
  ++pagesShown;
  size_t displayList = operators::graphicsOf(I).displayListBytes();
  size_t available = I.vm.bytesAvailable();
  api::RenderBudget budget{I.deadline(), available > displayList ? available - displayList : 0};
  switch (output->pageShown(page, budget)) {
    case api::PageOutcome::OutOfTime: I.exhaustBudget(interp::ErrorCode::timeout);
    case api::PageOutcome::OutOfMemory: interp::throwError(interp::ErrorCode::VMerror);
    case api::PageOutcome::Done: case api::PageOutcome::Failed: break;
  }
}

std::unique_ptr<api::PageOutput> Interpreter::Impl::makeOutput() {
  api::PageSettings settings = pageSettings(options);
  std::string error;
  switch (destination) {
    case Destination::Rasters: return api::PageOutput::toRasters(settings, format, rasterHandler);
    case Destination::Files: {
      auto made = api::PageOutput::toFiles(settings, path, device, error);
      if (!made) throw std::invalid_argument(error);
      return made;
    }
    case Destination::Memory: {
      pagesFolder = std::make_unique<TemporaryFolder>();
      if (pagesFolder->path().empty()) return nullptr;  // the run reports it as its outputError
      return api::PageOutput::toFiles(settings, pagePattern(pagesFolder->path(), device, deviceIsName),
                                      deviceIsName ? device : "", error);
    }
    case Destination::Discard: break;
  }
  return api::PageOutput::discarding(settings);
}

void Interpreter::Impl::handOverFiles(RunResult& result) {
  if (!pagesFolder) return;
  if (result.outputError.empty())
    for (auto& [page, bytes] : pagesFolder->takeFiles()) fileHandler(page, std::move(bytes));
  pagesFolder.reset();
}

RunResult Interpreter::Impl::run(const std::function<interp::Object(interp::Interpreter&)>& program,
                                 const std::function<std::string()>& source) {
  output = makeOutput();
  if (!output) {
    RunResult failed;
    failed.outputError = "cannot make a temporary folder for the pages";
    return failed;
  }
  interp::Interpreter& I = session();
  stdoutText.clear();
  stderrText.clear();
  pagesShown = 0;
  I.restartBudgets();
  interp::Object job = program(I);
  job.setExecutable(true);
  // Compared with where an error came from, never read after the run (the file may be gone).
  const interp::Stream* jobStream =
      job.type == interp::Type::File ? static_cast<interp::FileStore*>(job.external)->stream.get() : nullptr;
  I.runJob(job);
  I.out().flush();
  RunResult result;
  result.pages = pagesShown;
  result.outputError = output->finish();
  output.reset();
  handOverFiles(result);
  if (I.quitRequested) {
    result.quit = true;
    if (I.exitStatus != 0) {
      interp::Interpreter::ErrorReport report = I.describeError();
      result.error = Error{report.name, report.command, report.operands, report.text};
      if (jobStream && I.errorSource.stream == jobStream) result.error->line = lineAt(source(), I.errorSource.position);
    }
    machine.reset();  // the session is over, as in Ghostscript; the next run starts another
  }
  result.output = std::move(stdoutText);
  result.messages = std::move(stderrText);
  return result;
}

Interpreter::Interpreter(Options options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
}
Interpreter::~Interpreter() = default;
Interpreter::Interpreter(Interpreter&&) noexcept = default;
Interpreter& Interpreter::operator=(Interpreter&&) noexcept = default;

const Options& Interpreter::options() const { return impl_->options; }

void Interpreter::renderPagesTo(PixelFormat format, RasterHandler handler) {
  impl_->destination = Impl::Destination::Rasters;
  impl_->format = format;
  impl_->rasterHandler = std::move(handler);
}

void Interpreter::writePagesTo(const std::string& path, const std::string& device) {
  std::string error;
  if (!api::PageOutput::toFiles(api::PageSettings{}, path, device, error)) throw std::invalid_argument(error);
  impl_->destination = Impl::Destination::Files;
  impl_->path = path;
  impl_->device = device;
}

void Interpreter::encodePagesTo(const std::string& format, FileHandler handler) {
  impl_->deviceIsName = isDeviceName(format);
  impl_->destination = Impl::Destination::Memory;
  impl_->device = format;
  impl_->fileHandler = std::move(handler);
}

void Interpreter::discardPages() { impl_->destination = Impl::Destination::Discard; }

void Interpreter::setPageRange(int first, int last) {
  impl_->options.firstPage = first;
  impl_->options.lastPage = last;
}

void Interpreter::streamOutputTo(TextHandler stdoutHandler, TextHandler stderrHandler) {
  impl_->stdoutHandler = std::move(stdoutHandler);
  impl_->stderrHandler = std::move(stderrHandler);
}

RunResult Interpreter::runFile(const std::string& path) {
  return impl_->run([&](interp::Interpreter& I) {
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) {
      // (path) errordict /undefinedfilename get exec: the error Ghostscript reports for a file
      // of its command line it cannot open, with the path as the command.
      interp::Object raise = I.vm.newArray(5);
      auto& e = raise.array->elements;
      e[0] = I.vm.newString(path);
      e[1] = I.vm.name("errordict");
      e[2] = I.vm.name("undefinedfilename");
      e[3] = I.vm.name("get");
      e[4] = I.vm.name("exec");
      for (int i : {1, 3, 4}) e[i].setExecutable(true);
      return raise;
    }
    I.filePolicy.allowRead(path);
    return operators::programFromFile(I, f, path);
  }, [&] {
    std::ifstream in(path, std::ios::binary);
    return std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  });
}

RunResult Interpreter::runString(std::string_view program) {
  return impl_->run([&](interp::Interpreter& I) {
    return I.newFileObject(std::make_shared<interp::MemoryStream>(
        std::vector<uint8_t>(program.begin(), program.end()), "%string"));
  }, [&] { return std::string(program); });
}

RunResult Interpreter::runStream(std::istream& in, const std::string& name) {
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return impl_->run([&](interp::Interpreter& I) {
    // Through a FILE of its own (fmemopen copies nothing back), so that EPS and DOS EPS files
    // run as they do from disk.
    FILE* f = fmemopen(nullptr, bytes.size() + 1, "w+b");
    if (!f || std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) {
      if (f) std::fclose(f);
      return I.newFileObject(std::make_shared<interp::MemoryStream>(
          std::vector<uint8_t>(bytes.begin(), bytes.end()), name));
    }
    std::rewind(f);
    return operators::programFromFile(I, f, name);
  }, [&] { return bytes; });
}

void Interpreter::reset() { impl_->machine.reset(); }

}  // namespace sinew
