// Relational, boolean and bitwise operators (PLRM 8.1).
#include "interp/dict.h"
#include "interp/interpreter.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

std::string_view textOf(Interpreter& I, const Object& o) {
  if (o.type == Type::String) return stringView(o);
  return I.vm.names.text(o.name);
}

bool textLike(const Object& o) { return o.type == Type::String || o.type == Type::Name; }

bool psEqual(Interpreter& I, const Object& a, const Object& b) {
  if (textLike(a) && textLike(b)) {
    if (a.type == Type::String) checkReadable(a);
    if (b.type == Type::String) checkReadable(b);
    return textOf(I, a) == textOf(I, b);
  }
  return objectsEqual(a, b);
}

// any1 any2 eq bool
void opEq(Interpreter& I) {
  const Object& a = I.signatureOperand(1);
  const Object& b = I.signatureOperand(0);
  bool r = a.type == Type::Integer && b.type == Type::Integer ? a.integer == b.integer : psEqual(I, a, b);
  I.pop();
  I.operand(0) = Object::makeBool(r);
}

// any1 any2 ne bool
void opNe(Interpreter& I) {
  bool r = !psEqual(I, I.operand(1), I.operand(0));
  I.pop();
  I.operand(0) = Object::makeBool(r);
}

// Compares two numbers or two strings: <0, 0, >0.
int compareOperands(Interpreter& I) {
  Object& b = I.operand(0);
  Object& a = I.operand(1);
  if (a.isNumber() && b.isNumber()) {
    if (a.type == Type::Integer && b.type == Type::Integer)
      return a.integer < b.integer ? -1 : a.integer > b.integer ? 1 : 0;
    double x = a.number(), y = b.number();
    return x < y ? -1 : x > y ? 1 : 0;
  }
  if (a.type == Type::String && b.type == Type::String) {
    checkReadable(a);
    checkReadable(b);
    int c = stringView(a).compare(stringView(b));
    return c < 0 ? -1 : c > 0 ? 1 : 0;
  }
  throwError(ErrorCode::typecheck);
}

template <bool (*Test)(int)>
void comparisonOp(Interpreter& I) {
  Object& a = I.signatureOperand(1);
  const Object& b = I.signatureOperand(0);
  bool r = a.type == Type::Integer && b.type == Type::Integer
               ? Test(a.integer < b.integer ? -1 : a.integer > b.integer ? 1 : 0)
               : Test(compareOperands(I));
  a = Object::makeBool(r);
  I.pop();
}
bool isGe(int c) { return c >= 0; }
bool isGt(int c) { return c > 0; }
bool isLe(int c) { return c <= 0; }
bool isLt(int c) { return c < 0; }

enum class Logic { And, Or, Xor };

template <Logic L>
void logicOp(Interpreter& I) {
  Object& b = I.operand(0);
  Object& a = I.operand(1);
  Object r;
  if (a.type == Type::Boolean && b.type == Type::Boolean) {
    bool x = a.boolean, y = b.boolean;
    r = Object::makeBool(L == Logic::And ? (x && y) : L == Logic::Or ? (x || y) : (x != y));
  } else if (a.type == Type::Integer && b.type == Type::Integer) {
    int64_t x = a.integer, y = b.integer;
    r = Object::makeInt(L == Logic::And ? (x & y) : L == Logic::Or ? (x | y) : (x ^ y));
  } else {
    throwError(ErrorCode::typecheck);
  }
  I.pop();
  I.operand(0) = r;
}

// bool1|int1 not bool2|int2
void opNot(Interpreter& I) {
  Object& a = I.operand(0);
  if (a.type == Type::Boolean) a.boolean = !a.boolean;
  else if (a.type == Type::Integer) a.integer = ~a.integer;
  else throwError(ErrorCode::typecheck);
}

// int1 shift bitshift int2
void opBitshift(Interpreter& I) {
  int64_t shift = I.integerOperand(0);
  int64_t v = I.integerOperand(1);
  int64_t r;
  if (shift >= 64 || shift <= -64) r = 0;
  else if (shift >= 0) r = static_cast<int64_t>(static_cast<uint64_t>(v) << shift);
  else r = v >> (-shift);
  I.pop();
  I.operand(0) = Object::makeInt(r);
}

using namespace operand;
constexpr OperandMask kComparable = Number | String;
constexpr OperandMask kLogical = Boolean | Integer;
const OperatorDef kRelationalOperators[] = {
    {"eq", opEq, 2}, {"ne", opNe, 2},
    {"ge", comparisonOp<isGe>, 2, {kComparable, kComparable}},
    {"gt", comparisonOp<isGt>, 2, {kComparable, kComparable}, CountFirst},  // as gs: gt and le
    {"le", comparisonOp<isLe>, 2, {kComparable, kComparable}, CountFirst},  // count first

    {"lt", comparisonOp<isLt>, 2, {kComparable, kComparable}},
    {"and", logicOp<Logic::And>, 2, {kLogical, kLogical}},
    {"or", logicOp<Logic::Or>, 2, {kLogical, kLogical}},
    {"xor", logicOp<Logic::Xor>, 2, {kLogical, kLogical}},
    {"not", opNot, 1, {kLogical}}, {"bitshift", opBitshift, 2, {Integer, Integer}},
};

}  // namespace

void registerRelationalOperators(Interpreter& I) {
  I.registerOperators(kRelationalOperators);
  // true and false are values in systemdict, not operators.
  dictPut(I.vm, I.systemdict.dict, I.vm.name("true"), Object::makeBool(true));
  dictPut(I.vm, I.systemdict.dict, I.vm.name("false"), Object::makeBool(false));
}

}  // namespace sinew::operators
