#include "cli/batch.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "cli/batch_report.h"
#include "cli/child_processes.h"
#include "cli/options.h"
#include "cli/output.h"
#include "cli/resources.h"

namespace fs = std::filesystem;

namespace sinew::cli {

namespace {

struct BatchOptions {
  std::vector<std::string> inputs;  // files and folders
  std::vector<std::string> manifests;
  std::string outputTemplate = "{stem}-{page}.png";
  std::string reportPath;  // empty: sinew-batch.jsonl in the folder of the outputs
  std::vector<std::string> childArguments;  // given to every sinew run
  int jobs = 0;                              // 0: one per processor
  bool quiet = false, help = false, force = false;
};

// One file of the batch and where its pages go.
struct BatchFile {
  std::string path;
  std::string output;  // the sinew -o name: {stem} filled in, {page} as %d
  std::vector<std::string> arguments;  // what the report records: the options and the output
};

void printBatchUsage() {
  std::puts(
      "Usage: sinew batch [options] [sinew options] FILES|DIRS\n"
      "Renders each file in its own sinew process, several at once (folders: their *.ps and\n"
      "*.eps files), and writes a JSON-lines report. A rerun skips the files whose outputs are\n"
      "complete and retries the others. Exit status 0 when every file rendered, 1 otherwise.\n"
      "  -o TEMPLATE          output names: {stem} is the file's name without its extension,\n"
      "                       {page} (or %d, %03d) the page number (default {stem}-{page}.png)\n"
      "  -j N, --jobs N       render N files at once (default: one per processor)\n"
      "  --report FILE        the report (default: sinew-batch.jsonl beside the outputs)\n"
      "  --manifest FILE      also the files listed in FILE, one per line (# starts a comment;\n"
      "                       relative names are relative to FILE's folder)\n"
      "  --force              render every file, whatever an earlier report says\n"
      "  -q                   no progress line and no summary\n"
      "Other options (-r, -g, -sDEVICE=, -d..., --max-memory, --max-ops, --timeout...) are given\n"
      "to every sinew run; see sinew -h.");
}

// The sinew options that take the next argument as their value.
bool takesValue(const std::string& arg) {
  static const std::set<std::string> options = {"-r", "-I", "--blend", "--fps", "--threads",
                                                "--max-ops", "--max-memory", "--timeout"};
  return options.count(arg) > 0;
}

bool parseBatchOptions(int argc, char** argv, BatchOptions& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    auto value = [&](std::string& into) {
      if (i + 1 >= argc) return error = arg + " needs a value", false;
      into = argv[++i];
      return true;
    };
    std::string v;
    if (arg == "-h" || arg == "--help") o.help = true;
    else if (arg == "-q") o.quiet = true;
    else if (arg == "--force") o.force = true;
    else if (arg == "-o") { if (!value(o.outputTemplate)) return false; }
    else if (arg == "--report") { if (!value(o.reportPath)) return false; }
    else if (arg == "--manifest") { if (!value(v)) return false; o.manifests.push_back(v); }
    else if (arg == "-j" || arg == "--jobs" || (arg.rfind("-j", 0) == 0 && arg.size() > 2)) {
      if (arg.size() > 2 && arg[1] == 'j') v = arg.substr(2);
      else if (!value(v)) return false;
      o.jobs = std::atoi(v.c_str());
      if (o.jobs < 1) return error = "-j needs a positive number", false;
    } else if (arg == "--") {
      for (++i; i < argc; ++i) o.inputs.push_back(argv[i]);
    } else if (arg == "-" || arg == "-c" || arg.rfind("-f", 0) == 0 || arg.rfind("-sOutputFile", 0) == 0) {
      return error = arg + " has no meaning in a batch (files are named, outputs come from -o)", false;
    } else if (takesValue(arg)) {
      if (!value(v)) return false;
      o.childArguments.insert(o.childArguments.end(), {arg, v});
    } else if (arg.size() > 1 && arg[0] == '-') o.childArguments.push_back(arg);
    else o.inputs.push_back(arg);
  }
  if (!o.help && o.inputs.empty() && o.manifests.empty()) return error = "no files given", false;
  if (o.outputTemplate.empty() || o.outputTemplate == "-" || o.outputTemplate.rfind("%stdout", 0) == 0)
    return error = "a batch writes files: -o needs a file name template", false;
  return true;
}

// The sinew options of every run, checked as sinew itself would; the time limit they set.
bool checkChildArguments(const BatchOptions& o, double& timeoutSeconds, std::string& error) {
  std::vector<std::string> words = {"sinew"};
  words.insert(words.end(), o.childArguments.begin(), o.childArguments.end());
  words.push_back("file.ps");
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  auto options = parseOptions(static_cast<int>(argv.size()), argv.data(), error);
  if (!options) return false;
  timeoutSeconds = options->timeoutSeconds;
  return true;
}

// The folder's *.ps and *.eps files, sorted, or the file itself.
void addInput(const fs::path& p, std::vector<std::string>& files) {
  std::error_code ec;
  if (!fs::is_directory(p, ec)) {
    files.push_back(p.string());
    return;
  }
  std::vector<std::string> found;
  for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
    std::string extension = it->path().extension().string();
    if (it->is_regular_file(ec) && (extension == ".ps" || extension == ".eps")) found.push_back(it->path().string());
  }
  std::sort(found.begin(), found.end());
  files.insert(files.end(), found.begin(), found.end());
}

bool collectFiles(const BatchOptions& o, std::vector<std::string>& files, std::string& error) {
  for (const auto& input : o.inputs) addInput(input, files);
  for (const auto& manifest : o.manifests) {
    std::ifstream in(manifest);
    if (!in) return error = "cannot read the manifest " + manifest + ": " + std::strerror(errno), false;
    fs::path folder = fs::path(manifest).parent_path();
    std::string line;
    while (std::getline(in, line)) {
      line.erase(0, line.find_first_not_of(" \t"));
      line.erase(line.find_last_not_of(" \t\r") + 1);
      if (line.empty() || line[0] == '#') continue;
      fs::path p(line);
      addInput(p.is_absolute() ? p : folder / p, files);
    }
  }
  if (files.empty()) return error = "no .ps or .eps files in the folders given", false;
  return true;
}

// The -o name for one file: {stem} filled in (a % in it doubled, so sinew keeps it), {page} as %d.
std::string outputFor(const std::string& outputTemplate, const std::string& file) {
  std::string stem;
  for (char c : fs::path(file).stem().string()) stem += c == '%' ? std::string("%%") : std::string(1, c);
  std::string name = outputTemplate;
  for (size_t at; (at = name.find("{stem}")) != std::string::npos;) name.replace(at, 6, stem);
  for (size_t at; (at = name.find("{page}")) != std::string::npos;) name.replace(at, 6, "%d");
  return name;
}

bool planFiles(const BatchOptions& o, const std::vector<std::string>& paths, std::vector<BatchFile>& files,
               std::string& error) {
  std::map<std::string, std::string> writerOf;
  for (const auto& path : paths) {
    BatchFile f{path, outputFor(o.outputTemplate, path), o.childArguments};
    f.arguments.insert(f.arguments.end(), {"-o", f.output});
    auto [it, fresh] = writerOf.emplace(f.output, path);
    if (!fresh)
      return error = it->second + " and " + path + " would both write " + f.output +
                     ": give -o a template that tells them apart", false;
    files.push_back(std::move(f));
  }
  return true;
}

using FileTime = fs::file_time_type;

bool existsSince(const std::string& path, FileTime since) {
  std::error_code ec;
  FileTime written = fs::last_write_time(path, ec);
  return !ec && fs::is_regular_file(path, ec) && written >= since;
}

// The outputs one run wrote: the numbered pages (or the one file) written since `since`.
std::vector<std::string> outputsWritten(const std::string& output, FileTime since) {
  std::vector<std::string> outputs;
  if (!namesPages(output)) {
    std::string name = expandPageName(output, 1);
    if (existsSince(name, since)) outputs.push_back(name);
    return outputs;
  }
  // Page files are numbered from 1, also with -dFirstPage (as in gs).
  for (int page = 1;; ++page) {
    std::string name = expandPageName(output, page);
    if (!existsSince(name, since)) return outputs;
    outputs.push_back(name);
  }
}

// Whether an earlier run's entry says the file is done: rendered with the same arguments, and
// every output it wrote still there and no older than the file.
bool stillComplete(const BatchEntry& earlier, const BatchFile& f) {
  if (!earlier.complete() || earlier.arguments != f.arguments || earlier.outputs.empty()) return false;
  std::error_code ec;
  FileTime input = fs::last_write_time(f.path, ec);
  if (ec) return false;
  return std::all_of(earlier.outputs.begin(), earlier.outputs.end(),
                     [&](const std::string& output) { return existsSince(output, input); });
}

// What a PostScript error report names ("/undefined in foo"), else the last line written.
std::string errorOf(const std::string& output) {
  size_t at = output.rfind("Error: ");
  if (at != std::string::npos) {
    size_t end = output.find('\n', at);
    return output.substr(at + 7, end == std::string::npos ? std::string::npos : end - at - 7);
  }
  std::string text = output;
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text.substr(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
}

BatchEntry entryFor(const BatchFile& f, ChildOutcome&& outcome, FileTime started, double timeLimit) {
  BatchEntry e{f.path, "ok", "", 0, {}, outcome.seconds, outcome.peakMemoryKB, f.arguments};
  e.outputs = outputsWritten(f.output, started);
  e.pages = static_cast<int>(e.outputs.size());
  if (!outcome.startError.empty()) {
    e.status = "failed";
    e.error = outcome.startError;
  } else if (outcome.timedOut) {
    e.status = "timeout";
    e.error = "killed after " + std::to_string(static_cast<int>(timeLimit)) + " s";
  } else if (outcome.signal) {
    e.status = "crashed";
    e.error = std::string("ended by signal ") + std::to_string(outcome.signal) + " (" + strsignal(outcome.signal) + ")";
  } else if (outcome.exitStatus != 0) {
    e.error = errorOf(outcome.output);
    // sinew's own time budget (--timeout) ends the job with the PostScript error timeout.
    bool outOfTime = e.error.rfind("/timeout ", 0) == 0;
    e.status = outcome.exitStatus == 1 ? (outOfTime ? "timeout" : "error") : "failed";
  }
  return e;
}

struct Progress {
  size_t total = 0, finished = 0, failed = 0, skipped = 0, pages = 0;
  bool onTerminal = false;

  void count(const BatchEntry& e) {
    ++finished;
    pages += static_cast<size_t>(e.pages);
    if (e.status == "skipped") ++skipped;
    else if (!e.complete()) ++failed;
    if (onTerminal)
      std::fprintf(stderr, "\rsinew batch: %zu of %zu files, %zu failed ", finished, total, failed);
  }
};

// The command line of one sinew run.
std::vector<std::string> commandFor(const BatchFile& f) {
  std::vector<std::string> command = {selfExecutable(), "-q"};
  command.insert(command.end(), f.arguments.begin(), f.arguments.end());
  // A file whose name starts with - would read as an option.
  command.push_back(f.path.rfind('-', 0) == 0 ? "./" + f.path : f.path);
  return command;
}

void createOutputFolder(const std::string& output) {
  fs::path folder = fs::path(output).parent_path();
  std::error_code ec;
  if (!folder.empty()) fs::create_directories(folder, ec);
}

// Runs the files not complete already, recording each entry as it ends.
void runBatch(const BatchOptions& o, const std::vector<BatchFile>& files,
              const std::map<std::string, BatchEntry>& earlier, double timeLimit, ReportWriter& report,
              Progress& progress) {
  std::vector<const BatchFile*> toRun;
  for (const auto& f : files) {
    auto it = earlier.find(f.path);
    if (!o.force && it != earlier.end() && stillComplete(it->second, f)) {
      BatchEntry e = it->second;
      e.status = "skipped";
      report.write(e);
      progress.count(e);
    } else {
      createOutputFolder(f.output);
      toRun.push_back(&f);
    }
  }
  std::vector<std::vector<std::string>> commands;
  for (const auto* f : toRun) commands.push_back(commandFor(*f));
  ChildLimits limits{timeLimit, 64 * 1024};
  runInParallel(commands, o.jobs, limits, [&](size_t i, ChildOutcome&& outcome) {
    auto elapsed = std::chrono::duration_cast<FileTime::duration>(std::chrono::duration<double>(outcome.seconds));
    // A little before the start, for file systems whose times are coarser than the clock's.
    FileTime started = FileTime::clock::now() - elapsed - std::chrono::milliseconds(20);
    BatchEntry e = entryFor(*toRun[i], std::move(outcome), started, timeLimit);
    report.write(e);
    progress.count(e);
  });
}

std::string defaultReportPath(const std::string& outputTemplate) {
  fs::path folder = fs::path(outputTemplate).parent_path();
  return (folder / "sinew-batch.jsonl").string();
}

}  // namespace

int runBatchCommand(int argc, char** argv) {
  BatchOptions o;
  std::string error;
  std::vector<std::string> paths;
  std::vector<BatchFile> files;
  double timeoutSeconds = 0;
  if (!parseBatchOptions(argc, argv, o, error) ||
      (!o.help && (!checkChildArguments(o, timeoutSeconds, error) || !collectFiles(o, paths, error) ||
                   !planFiles(o, paths, files, error)))) {
    std::fprintf(stderr, "sinew batch: %s (sinew batch --help lists the options)\n", error.c_str());
    return 2;
  }
  if (o.help) { printBatchUsage(); return 0; }
  if (o.jobs == 0) o.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (o.reportPath.empty()) o.reportPath = defaultReportPath(o.outputTemplate);
  createOutputFolder(o.reportPath);
  auto earlier = readReport(o.reportPath);
  ReportWriter report;
  if (!report.open(o.reportPath)) {
    std::fprintf(stderr, "sinew batch: cannot write the report %s: %s\n", o.reportPath.c_str(), std::strerror(errno));
    return 2;
  }
  // sinew's own budget ends a run that takes too long; the batch kills it only if that fails.
  constexpr double kGraceSeconds = 10, kNoTimeoutLimit = 24 * 3600;
  double timeLimit = timeoutSeconds > 0 ? timeoutSeconds + kGraceSeconds : kNoTimeoutLimit;
  Progress progress{files.size()};
  progress.onTerminal = !o.quiet && isatty(STDERR_FILENO);
  auto start = std::chrono::steady_clock::now();
  runBatch(o, files, earlier, timeLimit, report, progress);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress.onTerminal) std::fputc('\n', stderr);
  if (!o.quiet)
    std::fprintf(stderr, "sinew batch: %zu files: %zu rendered, %zu complete already, %zu failed; %zu pages in %.1f s; report %s\n",
                 progress.total, progress.total - progress.skipped - progress.failed, progress.skipped,
                 progress.failed, progress.pages, seconds, o.reportPath.c_str());
  return progress.failed ? 1 : 0;
}

}  // namespace sinew::cli
