#include "cli/test_results.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

namespace sinew::cli {

namespace {

constexpr std::string_view kRecord = "%sinew-test\t";

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  for (size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
    fields.push_back(line.substr(start, tab - start));
  fields.push_back(line.substr(start));
  return fields;
}

// The 1-based line holding byte `offset` of the file's text (the harness reports the position
// just after a test's call, which is on the call's line), or 0 when unknown.
int lineOf(const std::string& text, long offset) {
  if (offset <= 0 || static_cast<size_t>(offset) > text.size()) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset - 1, '\n'));
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TestStatus statusNamed(const std::string& word) {
  if (word == "pass") return TestStatus::Pass;
  if (word == "todo") return TestStatus::Todo;
  return TestStatus::Fail;
}

// The last lines of what a file printed, where an error report is.
std::string lastLines(const std::string& output, int count) {
  size_t start = output.size();
  for (int n = 0; n <= count && start > 0; ) {
    start = output.rfind('\n', start - 1);
    if (start == std::string::npos) return output;
    if (start + 1 < output.size()) ++n;
  }
  return output.substr(start + 1);
}

}  // namespace

FileResult readFileResult(const std::string& path, ChildOutcome&& outcome, const std::string& interpreter) {
  FileResult result;
  result.path = path;
  result.seconds = outcome.seconds;
  std::string text = readText(path);
  bool ended = false;
  std::istringstream lines(outcome.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.compare(0, kRecord.size(), kRecord) != 0) {
      result.output += line + "\n";
      continue;
    }
    auto fields = splitTabs(line.substr(kRecord.size()));
    if (fields[0] == "end") {
      ended = true;
    } else if (fields.size() >= 5) {
      TestCase t{fields[2], statusNamed(fields[0]), lineOf(text, std::atol(fields[1].c_str())), fields[3], fields[4], {}};
      result.tests.push_back(std::move(t));
    }
  }
  if (!outcome.startError.empty()) result.error = "cannot run " + outcome.startError;
  else if (outcome.timedOut) result.error = interpreter + " timed out";
  else if (!ended) result.error = interpreter + " stopped before harness-summary (exit status " +
                                  std::to_string(outcome.exitStatus) + "):\n" + lastLines(result.output, 12);
  return result;
}

void compareWith(FileResult& result, const FileResult& other, const std::string& otherName) {
  if (result.error.empty() && !other.error.empty()) {
    result.error = "sinew ran the file to its end but " + other.error;
    return;
  }
  // Tests are matched in order, by name and line (a name may repeat).
  std::vector<bool> matched(other.tests.size());
  for (auto& t : result.tests) {
    auto same = [&](const TestCase& o) { return o.name == t.name && o.line == t.line; };
    size_t i = 0;
    while (i < other.tests.size() && (matched[i] || !same(other.tests[i]))) ++i;
    if (i == other.tests.size()) {
      if (other.error.empty()) t.status = TestStatus::Disagree, t.note = otherName + " did not run this test";
      continue;
    }
    matched[i] = true;
    const TestCase& o = other.tests[i];
    bool passes = t.status != TestStatus::Fail, otherPasses = o.status != TestStatus::Fail;
    if (passes != otherPasses) {
      t.note = otherName + (otherPasses ? " passes" : " fails: actual " + o.actual);
      if (passes) t.expected = o.expected, t.actual = "passes";
      t.status = TestStatus::Disagree;
    } else if (!passes) {
      t.note = otherName + " fails too: actual " + o.actual;
    }
  }
  for (size_t i = 0; i < other.tests.size(); ++i)
    if (!matched[i] && result.error.empty()) {
      TestCase t = other.tests[i];
      t.note = "only " + otherName + " ran this test (" + (t.status == TestStatus::Fail ? "failing" : "passing") + ")";
      t.status = TestStatus::Disagree;
      result.tests.push_back(std::move(t));
    }
}

}  // namespace sinew::cli
