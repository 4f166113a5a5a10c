// Helpers shared by several operator families.
#pragma once

#include <string_view>

#include "graphics/geometry.h"
#include "interp/interpreter.h"

namespace sinew::operators {

using interp::Interpreter;
using interp::Object;

// The internal operators (continuations and markers) the families push on the execution stack,
// registered per interpreter in these slots of the interpreter's table.
enum class InternalOp : uint8_t {
  LoopMark, ForIntContinue, ForRealContinue, RepeatContinue, LoopContinue, ForallArrayContinue,
  ForallStringContinue, ForallDictContinue, PathforallMark, PathforallContinue, ShowContinue,
  ImageContinue, ImageColorContinue, PatternContinue, FormContinue, DefstrokeContinue, SpeedlinesContinue,
  FilenameforallMark, FilenameforallNext, ColorConverted, InitialColorDone, EexecEnd, EpsRun, EpsEnd,
  ResourceEnd,
};

// Registers the internal operator `name` (which starts with '%') in `slot`.
Object registerInternal(Interpreter& I, InternalOp slot, const char* name, interp::OperatorFn fn,
                        interp::MarkerKind marker = interp::MarkerKind::None,
                        interp::OperatorFn cleanup = nullptr);
inline const Object& internalOp(const Interpreter& I, InternalOp slot) {
  return I.internalOperator(static_cast<size_t>(slot));
}

// The state of type State that a continuation's operator left `depth` entries below the top of
// the execution stack. A continuation run out of place finds something else there (copies of
// the execution stack hold internal operators only as literals, but this is the second line of
// defence): invalidaccess, never a read of the wrong thing (docs/architecture.md).
template <typename State>
State& continuationState(Interpreter& I, size_t depth = 0) {
  auto& es = I.execStack();
  if (es.size() <= depth) interp::throwError(interp::ErrorCode::invalidaccess);
  const Object& o = es[es.size() - 1 - depth];
  State* state = o.type == interp::Type::Internal ? dynamic_cast<State*>(o.external) : nullptr;
  if (!state) interp::throwError(interp::ErrorCode::invalidaccess);
  return *state;
}

// What `save` does, without the operand: the new save object (limitcheck beyond the nesting).
Object saveVm(Interpreter& I);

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
// A dictionary's entry under the name `key` (null when absent), and one that must be there
// (undefined otherwise), as makepattern, shfill and their kin read their dictionaries.
const Object* namedEntry(Interpreter& I, const Object& dict, const char* key);
const Object& requiredEntry(Interpreter& I, const Object& dict, const char* key);
// A global composite may not hold a local one (invalidaccess).
void checkStoreVm(const Object& container, const Object& value);

using graphics::toSingle;

// A real result as PostScript stores it (single precision); overflow is undefinedresult.
Object realResult(double v);

// Pushes an integer, or a real when it does not fit 64 bits (as Ghostscript 10).
Object integerOrReal(long double exact);

}  // namespace sinew::operators
