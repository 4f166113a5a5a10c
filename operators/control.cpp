// Control operators (PLRM 8.1 "Control Operators"). Loops never recurse in C++: each pushes a
// marker, its state and a continuation operator on the execution stack; the continuation runs
// when the body has finished and schedules the next iteration (Ghostscript's
// %for_pos_int_continue and friends).
#include <algorithm>
#include <cmath>

#include "interp/dict.h"
#include "interp/interpreter.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

// Marks the bottom of a loop's frame; it is popped by the loop itself (or by exit), never run.
void opLoopMark(Interpreter&) {}

// The frame of the loop whose continuation runs: the `n` entries above its mark. A continuation
// run out of place finds no mark n entries down: invalidaccess (each continuation then checks
// the types of its entries, so a frame of another loop is refused too).
Object* frame(Interpreter& I, size_t n) {
  auto& es = I.execStack();
  if (es.size() <= n) throwError(ErrorCode::invalidaccess);
  Object* f = es.data() + es.size() - n;
  if (f[-1].type != Type::Operator || f[-1].op != internalOp(I, InternalOp::LoopMark).op)
    throwError(ErrorCode::invalidaccess);
  return f;
}

void checkFrame(bool valid) {
  if (!valid) throwError(ErrorCode::invalidaccess);
}

// Pushes the running continuation back above its frame, then the loop's procedure (taken by
// value: it is read from the frame, which the push may move).
void nextIteration(Interpreter& I, InternalOp continuation, Object proc) {
  I.execStack().push_back(internalOp(I, continuation));
  I.pushExec(proc);
}

void popFrame(Interpreter& I, size_t n) { I.execStack().resize(I.execStack().size() - n - 1); }

// any exec -
void opExec(Interpreter& I) {
  Object o = I.operand(0);
  if (o.isExecutable() && isComposite(o.type) && o.access() == Access::None)
    throwError(ErrorCode::invalidaccess);
  I.pop();
  I.execute(o);
}

// bool proc if -
void opIf(Interpreter& I) {
  bool cond = I.signatureOperand(1).boolean;
  Object proc = I.signatureOperand(0);
  I.pop(2);
  if (cond) I.pushExec(proc);
}

// bool proc1 proc2 ifelse -
void opIfelse(Interpreter& I) {
  Object proc = I.signatureOperand(2).boolean ? I.signatureOperand(1) : I.signatureOperand(0);
  I.pop(3);
  I.pushExec(proc);
}

void pushLoop(Interpreter& I, std::initializer_list<Object> state, InternalOp continuation) {
  if (I.execStack().size() + state.size() + 2 >= I.budgets.maxExecStack)
    throwError(ErrorCode::execstackoverflow);
  auto& e = I.execStack();
  e.push_back(internalOp(I, InternalOp::LoopMark));
  for (const Object& s : state) e.push_back(s);
  e.push_back(internalOp(I, continuation));
}

// initial increment limit proc for -
void opFor(Interpreter& I) {
  Object proc = I.procOperand(0);
  Object limit = I.operand(1), incr = I.operand(2), init = I.operand(3);
  if (!limit.isNumber() || !incr.isNumber() || !init.isNumber()) throwError(ErrorCode::typecheck);
  I.pop(4);
  // Ghostscript runs no iterations at all with a zero increment.
  if (incr.number() == 0) return;
  // The control variable is an integer when the initial value and the increment are (PLRM);
  // a real limit then bounds it as the nearest integer inside the range.
  if (init.type == Type::Integer && incr.type == Type::Integer) {
    if (limit.type == Type::Real) {
      double bound = incr.integer > 0 ? std::floor(limit.real) : std::ceil(limit.real);
      bound = std::clamp(bound, -9.2e18, 9.2e18);
      limit = Object::makeInt(static_cast<int64_t>(bound));
    }
    pushLoop(I, {init, incr, limit, proc}, InternalOp::ForIntContinue);
  } else {
    pushLoop(I, {Object::makeReal(static_cast<float>(init.number())),
                 Object::makeReal(static_cast<float>(incr.number())),
                 Object::makeReal(static_cast<float>(limit.number())), proc},
             InternalOp::ForRealContinue);
  }
}

// Frame: counter increment limit proc
void opForIntContinue(Interpreter& I) {
  Object* f = frame(I, 4);
  checkFrame(f[0].type == Type::Integer && f[1].type == Type::Integer && f[2].type == Type::Integer &&
             f[3].isProcedure());
  int64_t counter = f[0].integer, incr = f[1].integer, limit = f[2].integer;
  if ((incr >= 0 && counter > limit) || (incr < 0 && counter < limit)) {
    popFrame(I, 4);
    return;
  }
  I.push(f[0]);
  if (__builtin_add_overflow(counter, incr, &f[0].integer)) {
    // The next value is not representable: make this the last iteration.
    f[0].integer = incr > 0 ? INT64_MAX : INT64_MIN;
    f[2].integer = incr > 0 ? INT64_MAX - 1 : INT64_MIN + 1;
  }
  nextIteration(I, InternalOp::ForIntContinue, f[3]);
}

void opForRealContinue(Interpreter& I) {
  Object* f = frame(I, 4);
  checkFrame(f[0].type == Type::Real && f[1].type == Type::Real && f[2].type == Type::Real && f[3].isProcedure());
  float counter = f[0].real, incr = f[1].real, limit = f[2].real;
  if ((incr >= 0 && counter > limit) || (incr < 0 && counter < limit)) {
    popFrame(I, 4);
    return;
  }
  I.push(f[0]);
  f[0].real = static_cast<float>(static_cast<double>(counter) + incr);
  nextIteration(I, InternalOp::ForRealContinue, f[3]);
}

// int proc repeat -
void opRepeat(Interpreter& I) {
  Object proc = I.procOperand(0);
  int64_t n = I.integerOperand(1);
  if (n < 0) throwError(ErrorCode::rangecheck);
  I.pop(2);
  pushLoop(I, {Object::makeInt(n), proc}, InternalOp::RepeatContinue);
}

// Frame: count proc
void opRepeatContinue(Interpreter& I) {
  Object* f = frame(I, 2);
  checkFrame(f[0].type == Type::Integer && f[1].isProcedure());
  if (f[0].integer <= 0) {
    popFrame(I, 2);
    return;
  }
  --f[0].integer;
  nextIteration(I, InternalOp::RepeatContinue, f[1]);
}

// proc loop -
void opLoop(Interpreter& I) {
  Object proc = I.procOperand(0);
  I.pop();
  pushLoop(I, {proc}, InternalOp::LoopContinue);
}

// Frame: proc
void opLoopContinue(Interpreter& I) {
  Object* f = frame(I, 1);
  checkFrame(f[0].isProcedure());
  nextIteration(I, InternalOp::LoopContinue, f[0]);
}

// array|packedarray|dict|string proc forall -
void opForall(Interpreter& I) {
  Object proc = I.procOperand(0);
  Object c = I.operand(1);
  switch (c.type) {
    case Type::Array: case Type::PackedArray:
      checkReadable(c);
      I.pop(2);
      pushLoop(I, {c, proc}, InternalOp::ForallArrayContinue);
      return;
    case Type::String:
      checkReadable(c);
      I.pop(2);
      pushLoop(I, {c, proc}, InternalOp::ForallStringContinue);
      return;
    case Type::Dictionary:
      checkReadable(c);
      I.pop(2);
      pushLoop(I, {c, Object::makeInt(0), proc}, InternalOp::ForallDictContinue);
      return;
    default:
      throwError(ErrorCode::typecheck);
  }
}

// Frame: remaining-array proc
void opForallArrayContinue(Interpreter& I) {
  Object* f = frame(I, 2);
  checkFrame(f[0].isArrayLike() && f[1].isProcedure());
  if (f[0].size == 0) {
    popFrame(I, 2);
    return;
  }
  I.push(arrayData(f[0])[0]);
  ++f[0].offset;
  --f[0].size;
  nextIteration(I, InternalOp::ForallArrayContinue, f[1]);
}

// Frame: remaining-string proc
void opForallStringContinue(Interpreter& I) {
  Object* f = frame(I, 2);
  checkFrame(f[0].type == Type::String && f[1].isProcedure());
  if (f[0].size == 0) {
    popFrame(I, 2);
    return;
  }
  I.push(Object::makeInt(stringData(f[0])[0]));
  ++f[0].offset;
  --f[0].size;
  nextIteration(I, InternalOp::ForallStringContinue, f[1]);
}

// Frame: dict position proc
void opForallDictContinue(Interpreter& I) {
  Object* f = frame(I, 3);
  checkFrame(f[0].type == Type::Dictionary && f[1].type == Type::Integer && f[2].isProcedure());
  int64_t pos = dictNextLive(f[0].dict, f[1].integer);
  if (pos < 0) {
    popFrame(I, 3);
    return;
  }
  const auto& entry = f[0].dict->entries[pos];
  Object key = entry.key, value = entry.value;
  f[1].integer = pos + 1;
  Object proc = f[2];
  I.push(key);
  I.push(value);
  nextIteration(I, InternalOp::ForallDictContinue, proc);
}

// - exit -
void opExit(Interpreter& I) { I.unwindToLoop(); }

// - stop -
void opStop(Interpreter& I) {
  if (I.unwindToStopped()) I.push(Object::makeBool(true));
  else I.requestQuit(I.exitStatus);
}

// any stopped bool
void opStopped(Interpreter& I) {
  Object o = I.popObject();
  I.pushExec(I.stoppedPushOperator());
  I.execute(o);
}

// - countexecstack int
void opCountexecstack(Interpreter& I) { I.push(Object::makeInt(static_cast<int64_t>(I.execStack().size()))); }

// array execstack subarray
void opExecstack(Interpreter& I) {
  Object a = I.operandOfType(0, Type::Array);
  checkWritable(a);
  auto& es = I.execStack();
  if (a.size < es.size()) throwError(ErrorCode::rangecheck);
  I.chargeWork(es.size());
  I.vm.noteChange(a.array);
  I.copyExecStack(arrayData(a));
  a.size = static_cast<uint32_t>(es.size());
  I.operand(0) = a;
}

// - quit -
void opQuit(Interpreter& I) { I.requestQuit(0); }

// - start -   the job's entry point; sinew always runs in batch mode, where it ends the job as
// Ghostscript's does.
void opStart(Interpreter& I) { I.requestQuit(0); }

using namespace operand;
const OperatorDef kControlOperators[] = {
    {"exec", opExec, 1},              {"if", opIf, 2, {Boolean, Proc}},
    {"ifelse", opIfelse, 3, {Boolean, Proc, Proc}},
    {"for", opFor, 4, {Number, Number, Number, Proc}, TopLast},
    {"repeat", opRepeat, 2, {Integer, Proc}}, {"loop", opLoop, 1, {Proc}},
    {"forall", opForall, 2, {Array | String | Dict, Proc}},
    {"exit", opExit},                 {"stop", opStop},   {"stopped", opStopped, 1},
    {"countexecstack", opCountexecstack}, {"execstack", opExecstack, 1},
    {"quit", opQuit},                 {"start", opStart},
};

}  // namespace

void registerControlOperators(Interpreter& I) {
  I.registerOperators(kControlOperators);
  registerInternal(I, InternalOp::LoopMark, "%loop_mark", opLoopMark, MarkerKind::Loop);
  registerInternal(I, InternalOp::ForIntContinue, "%for_int_continue", opForIntContinue);
  registerInternal(I, InternalOp::ForRealContinue, "%for_real_continue", opForRealContinue);
  registerInternal(I, InternalOp::RepeatContinue, "%repeat_continue", opRepeatContinue);
  registerInternal(I, InternalOp::LoopContinue, "%loop_continue", opLoopContinue);
  registerInternal(I, InternalOp::ForallArrayContinue, "%array_continue", opForallArrayContinue);
  registerInternal(I, InternalOp::ForallStringContinue, "%string_continue", opForallStringContinue);
  registerInternal(I, InternalOp::ForallDictContinue, "%dict_continue", opForallDictContinue);
}

}  // namespace sinew::operators
