// Telling whether typed input is a complete PostScript statement: the interactive executive and
// (%statementedit) keep reading lines while a procedure, string or dictionary is still open.
#pragma once

#include <string_view>

namespace sinew::interp {

// True when `text` closes every ( ), <hex>, <~ASCII85~> and { } it opens (comments and escapes
// taken into account). Unbalanced closers are complete: the scanner reports the syntax error.
bool isCompleteStatement(std::string_view text);

}  // namespace sinew::interp
