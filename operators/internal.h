// Helpers shared by several operator families.
#pragma once

#include <string_view>

#include "graphics/geometry.h"
#include "interp/interpreter.h"

namespace sinew::operators {

using interp::Interpreter;
using interp::Object;

// The number of operands above the topmost mark (unmatchedmark when there is none).
size_t countToMark(Interpreter& I);

// n copy on operands (the stack form of the polymorphic copy).
void copyOperandsForCopy(Interpreter& I);

// The bytes a string object views.
inline std::string_view stringView(const Object& s) {
  return {reinterpret_cast<const char*>(s.string->bytes.data()) + s.offset, s.size};
}
inline uint8_t* stringData(const Object& s) { return s.string->bytes.data() + s.offset; }
inline Object* arrayData(const Object& a) { return a.array->elements.data() + a.offset; }

// Access checks, as every operator reading or writing a composite makes them.
void checkReadable(const Object& o);
void checkWritable(const Object& o);
// A global composite may not hold a local one (invalidaccess).
void checkStoreVm(const Object& container, const Object& value);

using graphics::toSingle;

// A real result as PostScript stores it (single precision); overflow is undefinedresult.
Object realResult(double v);

// Pushes an integer, or a real when it does not fit 64 bits (as Ghostscript 10).
Object integerOrReal(long double exact);

}  // namespace sinew::operators
