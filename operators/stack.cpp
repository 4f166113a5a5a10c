// Operand stack manipulation (PLRM 8.1 "Operand Stack Manipulation Operators").
#include "interp/interpreter.h"
#include "operators/internal.h"
#include "operators/operators.h"

#include <algorithm>

namespace sinew::operators {

using namespace interp;

namespace {

// any pop -
void opPop(Interpreter& I) { I.pop(); }  // the signatures below declare the operand counts

// any1 any2 exch any2 any1
void opExch(Interpreter& I) {
  std::swap(I.signatureOperand(0), I.signatureOperand(1));
}

// any dup any any
void opDup(Interpreter& I) { I.push(I.signatureOperand(0)); }

// any1 ... anyn n copy any1 ... anyn any1 ... anyn   (the composite form is in generic.cpp)
void copyOperands(Interpreter& I) {
  int64_t n = I.integerOperand(0);
  if (n < 0) throwError(ErrorCode::rangecheck);
  if (static_cast<uint64_t>(n) + 1 > I.count()) throwError(ErrorCode::stackunderflow);
  if (I.count() + n - 1 > I.budgets.maxOperandStack) throwError(ErrorCode::stackoverflow);
  I.chargeWork(static_cast<size_t>(n));
  I.pop();
  auto& s = I.operandStack();
  size_t start = s.size() - n;
  for (int64_t i = 0; i < n; ++i) s.push_back(s[start + i]);
}

// anyn ... any0 n index anyn ... any0 anyn
void opIndex(Interpreter& I) {
  int64_t n = I.integerOperand(0);
  if (n < 0) throwError(ErrorCode::rangecheck);
  if (static_cast<uint64_t>(n) + 2 > I.count()) throwError(ErrorCode::stackunderflow);
  Object o = I.operand(n + 1);
  I.operand(0) = o;
}

// a(n-1) ... a0 n j roll a((j-1) mod n) ... a0 a(n-1) ... a(j mod n)
void opRoll(Interpreter& I) {
  int64_t j = I.integerOperand(0);
  int64_t n = I.integerOperand(1);
  if (n < 0) throwError(ErrorCode::rangecheck);
  if (static_cast<uint64_t>(n) + 2 > I.count()) throwError(ErrorCode::stackunderflow);
  I.pop(2);
  if (n == 0) return;
  j %= n;
  if (j < 0) j += n;
  I.chargeWork(static_cast<size_t>(n));
  auto& s = I.operandStack();
  std::rotate(s.end() - n, s.end() - j, s.end());
}

// |- any1 ... anyn clear |-
void opClear(Interpreter& I) { I.operandStack().clear(); }

// |- any1 ... anyn count |- any1 ... anyn n
void opCount(Interpreter& I) { I.push(Object::makeInt(static_cast<int64_t>(I.count()))); }

// - mark mark
void opMark(Interpreter& I) { I.push(Object::makeMark()); }

// mark obj1 ... objn cleartomark -
void opClearToMark(Interpreter& I) { I.pop(countToMark(I) + 1); }

// mark obj1 ... objn counttomark mark obj1 ... objn n
void opCountToMark(Interpreter& I) { I.push(Object::makeInt(static_cast<int64_t>(countToMark(I)))); }

using namespace operand;
const OperatorDef kStackOperators[] = {
    {"pop", opPop, 1},          {"exch", opExch, 2},     {"dup", opDup, 1},
    {"index", opIndex, 1, {Integer}},   {"roll", opRoll, 2, {Integer, Integer}, CountFirst},
    {"clear", opClear},         {"count", opCount},      {"mark", opMark},
    {"cleartomark", opClearToMark},     {"counttomark", opCountToMark},
};

}  // namespace

void copyOperandsForCopy(Interpreter& I) { copyOperands(I); }

void registerStackOperators(Interpreter& I) { I.registerOperators(kStackOperators); }

}  // namespace sinew::operators
