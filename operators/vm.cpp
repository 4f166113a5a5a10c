// VM operators (PLRM 8.1 "Virtual Memory Operators"): save and restore, allocation mode.
#include <span>

#include "interp/dict.h"
#include "interp/interpreter.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

Object saveVm(Interpreter& I) {
  if (I.vm.saveLevel() >= I.budgets.maxSaveNesting) throwError(ErrorCode::limitcheck);
  graphicsOf(I).checkRoomToSave();
  SaveStore* s = I.vm.save();
  I.forEachExtension([&](Extension& e) { e.onSave(s); });
  Object o;
  o.type = Type::Save;
  o.save = s;
  return o;
}

namespace {

// - save save
void opSave(Interpreter& I) { I.push(saveVm(I)); }

bool stackHoldsNewer(Interpreter& I, std::span<const Object> stack, const SaveStore* s) {
  for (const Object& o : stack)
    if (I.vm.createdAfter(o, s)) return true;
  return false;
}

// save restore -
void opRestore(Interpreter& I) {
  Object& so = I.operandOfType(0, Type::Save);
  SaveStore* s = so.save;
  if (!s->valid) throwError(ErrorCode::invalidrestore);
  auto& os = I.operandStack();
  for (size_t i = 0; i + 1 < os.size(); ++i)
    if (I.vm.createdAfter(os[i], s)) throwError(ErrorCode::invalidrestore);
  if (stackHoldsNewer(I, I.dictStack(), s) ||
      stackHoldsNewer(I, {I.execStack().begin(), I.execStack().end()}, s))
    throwError(ErrorCode::invalidrestore);
  I.pop();
  I.vm.restore(s);
  I.forEachExtension([&](Extension& e) { e.onRestore(s); });
}

// - vmstatus level used maximum
void opVmstatus(Interpreter& I) {
  I.push(Object::makeInt(I.vm.saveLevel()));
  I.push(Object::makeInt(static_cast<int64_t>(I.vm.bytesInUse())));
  I.push(Object::makeInt(static_cast<int64_t>(I.vm.memoryLimit())));
}

// bool setglobal -
void opSetglobal(Interpreter& I) {
  I.vm.setGlobalMode(I.booleanOperand(0));
  I.pop();
}

// - currentglobal bool
void opCurrentglobal(Interpreter& I) { I.push(Object::makeBool(I.vm.globalMode())); }

// any gcheck bool
void opGcheck(Interpreter& I) {
  Object& o = I.operand(0);
  bool global = !isComposite(o.type) || (o.gc && o.gc->global);
  o = Object::makeBool(global);
}

// int vmreclaim -
// -2 and -1 turn collection off and on in gs, 0 to 2 collect; others are a rangecheck.
void opVmreclaim(Interpreter& I) {
  int64_t level = I.integerOperand(0);
  if (level < -2 || level > 2) throwError(ErrorCode::rangecheck);
  I.pop();
  I.collectGarbage();
}

// int setvmthreshold -
// -1 is gs's default threshold; below it is a rangecheck.
void opSetvmthreshold(Interpreter& I) {
  if (I.integerOperand(0) < -1) throwError(ErrorCode::rangecheck);
  I.pop();
}

// The Display PostScript names for global VM: setshared, currentshared, scheck and shareddict
// are setglobal, currentglobal, gcheck and globaldict, as in Ghostscript.
using namespace operand;
const OperatorDef kVmOperators[] = {
    {"save", opSave},           {"restore", opRestore, 1, {Save}}, {"vmstatus", opVmstatus},
    {"setglobal", opSetglobal, 1, {Boolean}}, {"currentglobal", opCurrentglobal},
    {"gcheck", opGcheck, 1},    {"vmreclaim", opVmreclaim, 1, {Integer}},
    {"setvmthreshold", opSetvmthreshold, 1, {Integer}},
    {"setshared", opSetglobal, 1, {Boolean}}, {"currentshared", opCurrentglobal},
    {"scheck", opGcheck, 1},
};

}  // namespace

void registerVmOperators(Interpreter& I) {
  I.registerOperators(kVmOperators);
  dictPut(I.vm, I.systemdict.dict, I.vm.name("shareddict"), I.globaldict);
}

}  // namespace sinew::operators
