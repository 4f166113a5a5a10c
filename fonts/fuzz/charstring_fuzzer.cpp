// libFuzzer target: the first byte picks lenIV (-1 or 4) and how many of the following bytes
// make up four Subrs entries; the rest is the glyph program. Seac components reuse the Subrs.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fonts/type1.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  std::span<const uint8_t> input(data + 1, size - 1);
  size_t subrLength = (data[0] & 0x7f) % 32;
  std::vector<std::span<const uint8_t>> subrs;
  for (int i = 0; i < 4 && input.size() >= subrLength; ++i) {
    subrs.push_back(input.first(subrLength));
    input = input.subspan(subrLength);
  }
  sinew::fonts::CharstringContext context;
  context.lenIV = (data[0] & 0x80) ? 4 : -1;
  context.subr = [&](int index) -> std::optional<std::span<const uint8_t>> {
    if (index < 0 || static_cast<size_t>(index) >= subrs.size()) return std::nullopt;
    return subrs[static_cast<size_t>(index)];
  };
  context.glyphForStandardCode = [&](int code) { return context.subr(code % 4); };
  sinew::fonts::interpretCharstring(input, context);
  return 0;
}
