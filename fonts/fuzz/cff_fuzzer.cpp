// libFuzzer target: CFF FontSets opened and their glyphs loaded (fonts/fuzz/font_program_fuzz.h).
#include "fonts/fuzz/font_program_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sinew::fonts::fuzzCff(data, size);
  return 0;
}
