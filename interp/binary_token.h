// Binary tokens and binary object sequences (PLRM 3.14): the scanner's reading of the token
// bytes 128-159, the system name table of PLRM Appendix F, and the writing of an object as a
// binary object sequence (printobject, writeobject).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "interp/object.h"
#include "interp/scanner.h"
#include "interp/vm.h"

namespace sinew::interp {

// The first byte of a binary token (151-159 are unassigned: a syntaxerror when met).
inline bool isBinaryTokenByte(int c) { return c >= 128 && c <= 159; }

// Reads the binary token whose first byte `first` has been read. A binary object sequence
// (128-131) comes back as an executable array and sets ctx.scannedSequence. Malformed or
// truncated input is a syntaxerror; an undefined system or user name is undefined; an IEEE
// infinity or NaN is undefinedresult (as Ghostscript).
Object scanBinaryToken(ScannerContext& ctx, ByteSource& in, int first);

// The name at `index` of the system name table, or nullopt where the table has none.
std::optional<std::string_view> systemName(uint32_t index);

// Binary object formats (setobjectformat): 1 and 3 write numbers high byte first, 2 and 4 low
// byte first; reals are IEEE in all four (sinew's native reals are IEEE). 0 writes nothing.
constexpr int kMaxObjectFormat = 4;

// `obj` as a binary object sequence of one top-level object carrying `tag`, in `format` (1-4),
// laid out as Ghostscript lays it out: the objects breadth first, then the text of the strings
// and names in the same order. Raises typecheck for a dictionary, undefined for the other
// objects that have no binary form (operators, files, ...), limitcheck beyond 65536 objects
// (which also ends arrays that contain themselves) or for a string longer than 65535 bytes.
// The output is counted against `vm`'s memory budget (VMerror).
std::string encodeObjectSequence(Vm& vm, const Object& obj, uint8_t tag, int format);

}  // namespace sinew::interp
