// libFuzzer target for the CMap form: the input is a list of commands, each a tag byte and its
// operands, that build a CMap (and a usecmap parent from the first part), then the rest of the
// input is decoded through it as a shown string. The PostScript side is fuzzed through the
// whole-job fuzzers; this one reaches the range arithmetic and the decoding directly.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "fonts/cmap.h"

namespace {

using sinew::fonts::CMap;

// Takes `n` bytes from the front of `input` (fewer when it is shorter).
std::span<const uint8_t> take(std::span<const uint8_t>& input, size_t n) {
  n = n < input.size() ? n : input.size();
  std::span<const uint8_t> r = input.first(n);
  input = input.subspan(n);
  return r;
}

// Runs commands until a 0xFF tag or the end: each tag's low bits give a code length (0-5, so
// that bad lengths come too) and its high bits the command.
void build(CMap& m, std::span<const uint8_t>& input) {
  while (!input.empty()) {
    uint8_t tag = input[0];
    input = input.subspan(1);
    if (tag == 0xFF) return;
    size_t lowLength = tag & 7, highLength = (tag & 0x40) ? lowLength + 1 : lowLength;
    std::span<const uint8_t> low = take(input, lowLength % 6), high = take(input, highLength % 6);
    std::span<const uint8_t> cidBytes = take(input, 3);
    int64_t cid = 0;
    for (uint8_t b : cidBytes) cid = (cid << 8) | b;
    if (tag & 0x80) cid = -cid;
    switch ((tag >> 3) & 3) {
      case 0: m.addCodespaceRange(low, high); break;
      case 1: m.addCidRange(low, high, cid); break;
      case 2: m.addNotdefRange(low, high, cid); break;
      case 3: m.setCurrentFont(cid); break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::span<const uint8_t> input(data, size);
  auto parent = std::make_shared<CMap>();
  build(*parent, input);
  parent->seal();
  CMap child;
  child.setParent(parent);
  build(child, input);
  child.seal();
  while (!input.empty()) {
    sinew::fonts::DecodedCode d = child.decode(input);
    if (d.length < 1 || static_cast<size_t>(d.length) > input.size()) __builtin_trap();
    input = input.subspan(static_cast<size_t>(d.length));
  }
  return 0;
}
