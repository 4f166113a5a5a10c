// A complete interpreter for tests: every operator family, small budgets, SAFER off, pages
// rendered at a low resolution into `pages`.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "interp/interpreter.h"
#include "raster/image.h"

namespace sinew::testing {

struct TestInterpreter {
  TestInterpreter();
  // Runs `program` as a job; returns the name of the error that ended it, or "" if none did.
  std::string runJob(const std::string& program);
  // The value of `key` in userdict (a null object if there is none).
  interp::Object userValue(const std::string& key);

  std::string output;  // what the programs wrote to standard output
  std::vector<raster::Image> pages;
  std::unique_ptr<interp::Interpreter> I;
};

}  // namespace sinew::testing
