// The interpreter the whole-program fuzzers run their input in: every operator registered,
// SAFER, tight budgets (200k operations, 64 MB, 2 s), every page shown rendered at 9 dpi on one
// thread and thrown away.
#pragma once

#include "interp/interpreter.h"
#include "raster/render.h"

namespace sinew::fuzz {

class FuzzJob {
 public:
  FuzzJob();
  FuzzJob(const FuzzJob&) = delete;
  FuzzJob& operator=(const FuzzJob&) = delete;

  interp::Interpreter I;

 private:
  raster::RenderOptions render_;
};

}  // namespace sinew::fuzz
