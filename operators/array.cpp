// Array and packed array operators (PLRM 8.1 "Array Operators", "Packed Array Operators").
#include <algorithm>

#include "interp/interpreter.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

size_t lengthOperand(Interpreter& I, size_t i) {
  int64_t n = I.integerOperand(i);
  if (n < 0) throwError(ErrorCode::rangecheck);
  if (n > 100000000) throwError(ErrorCode::limitcheck);
  return static_cast<size_t>(n);
}

// int array array
void opArray(Interpreter& I) {
  size_t n = lengthOperand(I, 0);
  I.chargeWork(n);
  I.operand(0) = I.vm.newArray(n);
}

}  // namespace

size_t countToMark(Interpreter& I) {
  auto& s = I.operandStack();
  for (size_t i = s.size(); i-- > 0;) {
    if (s[i].type == Type::Mark) {
      I.chargeWork(s.size() - i);
      return s.size() - 1 - i;
    }
  }
  I.chargeWork(s.size());
  throwError(ErrorCode::unmatchedmark);
}

namespace {

// Gathers the n topmost operands into a new array, replacing them and the mark beneath.
Object gatherIntoArray(Interpreter& I, size_t n, Type type) {
  I.chargeWork(n);
  Object a = I.vm.newArray(n);
  auto& s = I.operandStack();
  for (size_t i = 0; i < n; ++i) checkStoreVm(a, s[s.size() - n + i]);
  std::copy(s.end() - n, s.end(), a.array->elements.begin());
  a.type = type;
  if (type == Type::PackedArray) a.setAccess(Access::ReadOnly);
  return a;
}

// mark obj0 ... objn-1 ] array
void opArrayClose(Interpreter& I) {
  size_t n = countToMark(I);
  Object a = gatherIntoArray(I, n, Type::Array);
  I.pop(n);
  I.operand(0) = a;
}

// any0 ... anyn-1 array astore array
void opAstore(Interpreter& I) {
  Object a = I.operandOfType(0, Type::Array);
  checkWritable(a);
  if (I.count() < a.size + 1ull) throwError(ErrorCode::stackunderflow);
  I.chargeWork(a.size);
  auto& s = I.operandStack();
  for (uint32_t i = 0; i < a.size; ++i) checkStoreVm(a, s[s.size() - 1 - a.size + i]);
  I.vm.noteChange(a.array);
  std::copy(s.end() - 1 - a.size, s.end() - 1, arrayData(a));
  I.pop(a.size + 1);
  I.push(a);
}

// array aload any0 ... anyn-1 array
void opAload(Interpreter& I) {
  Object a = I.arrayOperand(0);
  checkReadable(a);
  if (I.count() + a.size > I.budgets.maxOperandStack) throwError(ErrorCode::stackoverflow);
  I.chargeWork(a.size);
  I.pop();
  auto& s = I.operandStack();
  s.append(arrayData(a), arrayData(a) + a.size);
  s.push_back(a);
}

// any0 ... anyn-1 n packedarray packedarray
void opPackedarray(Interpreter& I) {
  size_t n = lengthOperand(I, 0);
  if (I.count() < n + 1) throwError(ErrorCode::stackunderflow);
  I.pop();
  Object a = gatherIntoArray(I, n, Type::PackedArray);
  I.pop(n);
  I.push(a);
}

// bool setpacking -
void opSetpacking(Interpreter& I) {
  I.packing = I.booleanOperand(0);
  I.pop();
}

// - currentpacking bool
void opCurrentpacking(Interpreter& I) { I.push(Object::makeBool(I.packing)); }

using namespace operand;
const OperatorDef kArrayOperators[] = {
    {"array", opArray, 1, {Integer}}, {"]", opArrayClose}, {"astore", opAstore, 1},
    {"aload", opAload, 1, {Array}}, {"packedarray", opPackedarray, 1, {Integer}},
    {"setpacking", opSetpacking, 1, {Boolean}}, {"currentpacking", opCurrentpacking},
};

}  // namespace

void registerArrayOperators(Interpreter& I) {
  I.registerOperators(kArrayOperators);
  // [ is mark under another name.
  dictPut(I.vm, I.systemdict.dict, I.vm.name("["), *dictFindName(I.systemdict.dict, I.vm.names.intern("mark")));
}

}  // namespace sinew::operators
