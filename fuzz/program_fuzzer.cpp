// libFuzzer target: programs of objects picked by index (program_encoding.h), so that every
// operator is reached, the internal continuations included, run as a job (fuzz_job.h) whose
// budgets end it. SINEW_FUZZ_NO_INTERNAL=1 in the environment leaves the internal operators out
// (to look for other bugs while those are known).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "fuzz/fuzz_job.h"
#include "fuzz/program_encoding.h"

using namespace sinew;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool withInternal = [] {
    const char* setting = std::getenv("SINEW_FUZZ_NO_INTERNAL");
    return !(setting && std::strcmp(setting, "1") == 0);
  }();
  fuzz::FuzzJob job;
  try {
    interp::Object program = fuzz::decodeProgram(
        job.I, fuzz::programOperators(job.I, withInternal), std::span(data, size));
    job.I.runJob(program);
  } catch (const interp::PsError&) {
    // The program did not fit the memory budget while being built: nothing to run.
  }
  return 0;
}
