#include "cli/test_runner.h"

#include <algorithm>
#include <cerrno>
#include <functional>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "cli/resources.h"
#include "cli/child_processes.h"
#include "cli/test_report.h"
#include "cli/test_results.h"

namespace fs = std::filesystem;

namespace sinew::cli {

namespace {

struct TestOptions {
  std::vector<std::string> paths;
  int jobs = 0;  // 0: one per processor
  std::string junitPath;
  std::string against;  // the other interpreter (gs), or empty
  std::string harness;
  double timeoutSeconds = 120;
  bool help = false;
};

void printTestUsage() {
  std::puts(
      "Usage: sinew test [options] FILES|DIRS\n"
      "Runs PostScript test files written on sinew's harness (test, expect-equal, expect-error,\n"
      "harness-summary; see docs/testing.md), each in its own sinew process, folders searched\n"
      "for *.ps files, and prints TAP. Exit status 0 when every test passed, 1 otherwise.\n"
      "  -j N, --jobs N       run N files at once (default: one per processor)\n"
      "  --junit FILE         also write JUnit XML to FILE\n"
      "  --against gs         run each file under Ghostscript too and report where they disagree\n"
      "                       (gs, or the path of a Ghostscript executable)\n"
      "  --timeout S          seconds a file may run (default 120)\n"
      "  --harness FILE       the harness to run before each file (default: the installed one)\n"
      "Tests run with -dNOSAFER, in the current folder, as the project's own tests do.");
}

// Reads `value` of an option given as "--name value", "--name=value" or (-j) "-jN".
bool optionValue(int argc, char** argv, int& i, const std::string& name, std::string& value) {
  std::string arg = argv[i];
  if (arg == name) {
    if (i + 1 >= argc) return false;
    value = argv[++i];
    return true;
  }
  if (arg.rfind(name + "=", 0) == 0) return value = arg.substr(name.size() + 1), true;
  if (name == "-j" && arg.size() > 2 && arg.rfind("-j", 0) == 0) return value = arg.substr(2), true;
  return false;
}

bool parseTestOptions(int argc, char** argv, TestOptions& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i], value;
    if (arg == "-h" || arg == "--help") o.help = true;
    else if (optionValue(argc, argv, i, "-j", value) || optionValue(argc, argv, i, "--jobs", value)) {
      o.jobs = std::atoi(value.c_str());
      if (o.jobs < 1) return error = "-j needs a positive number", false;
    } else if (optionValue(argc, argv, i, "--junit", value)) o.junitPath = value;
    else if (optionValue(argc, argv, i, "--against", value)) o.against = value;
    else if (optionValue(argc, argv, i, "--harness", value)) o.harness = value;
    else if (optionValue(argc, argv, i, "--timeout", value)) {
      o.timeoutSeconds = std::atof(value.c_str());
      if (o.timeoutSeconds <= 0) return error = "--timeout needs a positive number of seconds", false;
    } else if (arg.size() > 1 && arg[0] == '-') return error = "unknown option " + arg, false;
    else o.paths.push_back(arg);
  }
  if (!o.help && o.paths.empty()) return error = "no test files or folders given", false;
  return true;
}

// The files to run: each file named, and the *.ps files under each folder named, sorted.
bool collectTestFiles(const std::vector<std::string>& paths, std::vector<std::string>& files, std::string& error) {
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file(ec) && it->path().extension() == ".ps") found.push_back(it->path().string());
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      return error = "no such test file or folder: " + p, false;
    }
  }
  if (files.empty()) return error = "no .ps files in the folders given", false;
  return true;
}

// The command lines for one interpreter, one per file.
std::vector<std::vector<std::string>> commandsFor(const std::string& interpreter, const std::string& harness,
                                                  const std::vector<std::string>& files) {
  std::vector<std::vector<std::string>> commands;
  for (const auto& f : files) {
    if (interpreter.empty())
      commands.push_back({selfExecutable(), "-q", "-dNOSAFER", "-dSINEW_TEST_REPORT", harness, f});
    else
      commands.push_back({interpreter, "-q", "-dNODISPLAY", "-dBATCH", "-dNOPAUSE", "-dNOSAFER",
                          "-dSINEW_TEST_REPORT", harness, f});
  }
  return commands;
}

// Runs the files under `interpreter` (empty: sinew itself); `finished` sees each in order of
// the list as soon as it and those before it are done.
void runFiles(const TestOptions& o, const std::string& interpreter, const std::vector<std::string>& files,
              std::vector<FileResult>& results, const std::function<void(size_t)>& finished) {
  auto commands = commandsFor(interpreter, o.harness, files);
  std::vector<bool> done(files.size());
  size_t nextInOrder = 0;
  results.resize(files.size());
  std::string name = interpreter.empty() ? "sinew" : fs::path(interpreter).filename().string();
  runInParallel(commands, o.jobs, ChildLimits{o.timeoutSeconds}, [&](size_t i, ChildOutcome&& outcome) {
    results[i] = readFileResult(files[i], std::move(outcome), name);
    done[i] = true;
    for (; nextInOrder < files.size() && done[nextInOrder]; ++nextInOrder)
      if (finished) finished(nextInOrder);
  });
}

}  // namespace

int runTestCommand(int argc, char** argv) {
  TestOptions o;
  std::string error;
  std::vector<std::string> files;
  if (!parseTestOptions(argc, argv, o, error) || (!o.help && !collectTestFiles(o.paths, files, error))) {
    std::fprintf(stderr, "sinew test: %s (sinew test --help lists the options)\n", error.c_str());
    return 2;
  }
  if (o.help) { printTestUsage(); return 0; }
  if (o.jobs == 0) o.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (o.harness.empty()) o.harness = findResource("harness.ps");
  if (o.harness.empty()) {
    std::fprintf(stderr, "sinew test: cannot find harness.ps among sinew's resources (give --harness FILE)\n");
    return 2;
  }
  std::vector<FileResult> results, others;
  int number = 0;
  std::printf("TAP version 13\n");
  if (!o.against.empty()) {
    // Ghostscript first, so that each sinew result can be compared and printed as it ends.
    runFiles(o, o.against, files, others, nullptr);
  }
  std::string otherName = fs::path(o.against).filename().string();
  runFiles(o, {}, files, results, [&](size_t i) {
    if (!o.against.empty()) compareWith(results[i], others[i], otherName);
    writeTap(stdout, results[i], number);
    std::fflush(stdout);
  });
  writeTapPlan(stdout, number);
  TestTotals totals = totalsOf(results);
  std::fprintf(stderr, "sinew test: %d passed, %d failed%s, %d expected failures, %d of %zu files did not finish\n",
               totals.passed, totals.failed, o.against.empty() ? "" : " or disagreed", totals.todo,
               totals.erroredFiles, files.size());
  if (!o.junitPath.empty() && !writeJunit(o.junitPath, results)) {
    std::fprintf(stderr, "sinew test: cannot write %s: %s\n", o.junitPath.c_str(), std::strerror(errno));
    return 2;
  }
  return totals.failed || totals.erroredFiles ? 1 : 0;
}

}  // namespace sinew::cli
