// libFuzzer target: scanToken over arbitrary bytes, token after token, until the end of the input
// or the first error. //name lookups succeed for names starting with 'k', so both paths run.
// Binary tokens have their own seeds (fuzz/seeds/scanner/).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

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
  // User names 0-3 are defined (binary tokens 147/148 and sequences reach them), 4 and up not.
  std::vector<std::optional<NameId>> userNames{vm.names.intern("u0"), vm.names.intern("u1"),
                                               std::nullopt, vm.names.intern("u3")};
  ctx.userNames = &userNames;
  StringSource in(data, size);
  Object token;
  try {
    while (scanToken(ctx, in, token)) {
    }
  } catch (const PsError&) {
  }
  return 0;
}
