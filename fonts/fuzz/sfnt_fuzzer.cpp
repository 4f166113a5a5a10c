// libFuzzer target: Type 42 reassembly and TrueType loading (fonts/fuzz/font_program_fuzz.h).
#include "fonts/fuzz/font_program_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sinew::fonts::fuzzSfnt(data, size);
  return 0;
}
