// libFuzzer target: the whole interpreter runs the input as a PostScript job (fuzz_job.h).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "fuzz/fuzz_job.h"
#include "interp/stream.h"

using namespace sinew;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzJob job;
  interp::Object program = job.I.newFileObject(
      std::make_shared<interp::MemoryStream>(std::vector<uint8_t>(data, data + size), "%fuzz"));
  program.setExecutable(true);
  job.I.runJob(program);
  return 0;
}
