// How `sinew test` reports: TAP version 13 on standard output, JUnit XML into a file.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "cli/test_results.h"

namespace sinew::cli {

struct TestTotals {
  int passed = 0, failed = 0, todo = 0, erroredFiles = 0;
};

// Writes one file's test points, numbering on from `number` (which it advances).
void writeTap(std::FILE* out, const FileResult& file, int& number);
void writeTapPlan(std::FILE* out, int count);

TestTotals totalsOf(const std::vector<FileResult>& files);

// One <testsuite> per file, one <testcase> per test; a file that did not run to its end has an
// <error> testcase. False (with errno set) if the file cannot be written.
bool writeJunit(const std::string& path, const std::vector<FileResult>& files);

}  // namespace sinew::cli
