// What one test file's run said: the records the harness prints under -dSINEW_TEST_REPORT
// (testsuite/harness.ps), read into tests with their lines, and compared with another
// interpreter's run of the same file (sinew test --against gs).
#pragma once

#include <string>
#include <vector>

#include "cli/child_processes.h"

namespace sinew::cli {

enum class TestStatus { Pass, Fail, Todo, Disagree };

struct TestCase {
  std::string name;
  TestStatus status = TestStatus::Pass;
  int line = 0;  // 0 when the harness could not tell where the test is
  std::string expected, actual;
  std::string note;  // what the other interpreter said (--against)
};

struct FileResult {
  std::string path;
  std::vector<TestCase> tests;
  std::string error;   // set when the file did not run to harness-summary: what went wrong
  std::string output;  // what the file printed besides the harness's records
  double seconds = 0;
};

// Reads a child's outcome for `path` (whose text gives the records' byte offsets their lines).
FileResult readFileResult(const std::string& path, ChildOutcome&& outcome, const std::string& interpreter);

// Marks where `other` (the same file under another interpreter, called `otherName`) disagrees
// with `result`: a test that passes in one and not in the other, a test only one ran, a file
// that only one finished.
void compareWith(FileResult& result, const FileResult& other, const std::string& otherName);

}  // namespace sinew::cli
