// PostScript errors. The list is written once (as in xpost's ERRORS(_)) and yields both the
// enumeration and the names that errordict and the error report use.
#pragma once

#include <cstdint>
#include <string_view>

namespace sinew::interp {

#define SINEW_PS_ERRORS(X)                                                                 \
  X(configurationerror) X(dictfull) X(dictstackoverflow) X(dictstackunderflow)             \
  X(execstackoverflow) X(interrupt) X(invalidaccess) X(invalidexit) X(invalidfileaccess)   \
  X(invalidcontext) X(invalidfont) X(invalidid) X(invalidrestore) X(ioerror) X(limitcheck) X(nocurrentpoint) X(rangecheck) \
  X(stackoverflow) X(stackunderflow) X(syntaxerror) X(timeout) X(typecheck) X(undefined)    \
  X(undefinedfilename) X(undefinedresource) X(undefinedresult) X(unmatchedmark)            \
  X(unregistered) X(VMerror)

enum class ErrorCode : uint8_t {
#define SINEW_ERROR_ENUM(name) name,
  SINEW_PS_ERRORS(SINEW_ERROR_ENUM)
#undef SINEW_ERROR_ENUM
};

inline constexpr std::string_view kErrorNames[] = {
#define SINEW_ERROR_NAME(name) #name,
    SINEW_PS_ERRORS(SINEW_ERROR_NAME)
#undef SINEW_ERROR_NAME
};

inline std::string_view errorName(ErrorCode e) { return kErrorNames[static_cast<int>(e)]; }

// Every PostScript error raised from C++ goes through this one exception type; the execution
// loop catches it and runs the error protocol (errordict, $error, stop).
struct PsError {
  ErrorCode code;
};

[[noreturn]] inline void throwError(ErrorCode code) { throw PsError{code}; }

}  // namespace sinew::interp
