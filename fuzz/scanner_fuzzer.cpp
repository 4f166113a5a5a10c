// libFuzzer target: scanToken over arbitrary bytes, token after token, until the end of the input
// or the first error. //name lookups succeed for names starting with 'k', so both paths run.
#include <cstddef>
#include <cstdint>

#include "interp/errors.h"
#include "interp/scanner.h"

using namespace sinew::interp;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Vm vm;
  vm.setMemoryLimit(64u << 20);
  ScannerContext ctx{vm, [&vm](NameId id) -> std::optional<Object> {
                       std::string_view text = vm.names.text(id);
                       if (!text.empty() && text[0] == 'k') return Object::makeInt(1);
                       return std::nullopt;
                     }};
  ctx.packing = size > 0 && (data[0] & 1);
  StringSource in(data, size);
  Object token;
  try {
    while (scanToken(ctx, in, token)) {
    }
  } catch (const PsError&) {
  }
  return 0;
}
