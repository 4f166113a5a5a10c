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

struct LoopOps {
  Object stoppedPush, mark, forInt, forReal, repeat, loop, forallArray, forallString, forallDict;
} loopOps;

// Marks the bottom of a loop's frame; it is popped by the loop itself (or by exit), never run.
void opLoopMark(Interpreter&) {}

// The frame of the loop on top: the `n` entries above its mark.
Object* frame(Interpreter& I, size_t n) { return I.execStack().data() + I.execStack().size() - n; }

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
  I.procOperand(0);
  bool cond = I.booleanOperand(1);
  Object proc = I.operand(0);
  I.pop(2);
  if (cond) I.pushExec(proc);
}

// bool proc1 proc2 ifelse -
void opIfelse(Interpreter& I) {
  I.procOperand(0);
  I.procOperand(1);
  bool cond = I.booleanOperand(2);
  Object proc = cond ? I.operand(1) : I.operand(0);
  I.pop(3);
  I.pushExec(proc);
}

void pushLoop(Interpreter& I, std::initializer_list<Object> state, const Object& continuation) {
  if (I.execStack().size() + state.size() + 2 >= I.budgets.maxExecStack)
    throwError(ErrorCode::execstackoverflow);
  auto& e = I.execStack();
  e.push_back(loopOps.mark);
  for (const Object& s : state) e.push_back(s);
  e.push_back(continuation);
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
    pushLoop(I, {init, incr, limit, proc}, loopOps.forInt);
  } else {
    pushLoop(I, {Object::makeReal(static_cast<float>(init.number())),
                 Object::makeReal(static_cast<float>(incr.number())),
                 Object::makeReal(static_cast<float>(limit.number())), proc},
             loopOps.forReal);
  }
}

// Frame: counter increment limit proc
void opForIntContinue(Interpreter& I) {
  Object* f = frame(I, 4);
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
  Object proc = f[3];
  I.execStack().push_back(loopOps.forInt);
  I.pushExec(proc);
}

void opForRealContinue(Interpreter& I) {
  Object* f = frame(I, 4);
  float counter = f[0].real, incr = f[1].real, limit = f[2].real;
  if ((incr >= 0 && counter > limit) || (incr < 0 && counter < limit)) {
    popFrame(I, 4);
    return;
  }
  I.push(f[0]);
  f[0].real = static_cast<float>(static_cast<double>(counter) + incr);
  Object proc = f[3];
  I.execStack().push_back(loopOps.forReal);
  I.pushExec(proc);
}

// int proc repeat -
void opRepeat(Interpreter& I) {
  Object proc = I.procOperand(0);
  int64_t n = I.integerOperand(1);
  if (n < 0) throwError(ErrorCode::rangecheck);
  I.pop(2);
  pushLoop(I, {Object::makeInt(n), proc}, loopOps.repeat);
}

// Frame: count proc
void opRepeatContinue(Interpreter& I) {
  Object* f = frame(I, 2);
  if (f[0].integer <= 0) {
    popFrame(I, 2);
    return;
  }
  --f[0].integer;
  Object proc = f[1];
  I.execStack().push_back(loopOps.repeat);
  I.pushExec(proc);
}

// proc loop -
void opLoop(Interpreter& I) {
  Object proc = I.procOperand(0);
  I.pop();
  pushLoop(I, {proc}, loopOps.loop);
}

// Frame: proc
void opLoopContinue(Interpreter& I) {
  Object proc = frame(I, 1)[0];
  I.execStack().push_back(loopOps.loop);
  I.pushExec(proc);
}

// array|packedarray|dict|string proc forall -
void opForall(Interpreter& I) {
  Object proc = I.procOperand(0);
  Object c = I.operand(1);
  switch (c.type) {
    case Type::Array: case Type::PackedArray:
      checkReadable(c);
      I.pop(2);
      pushLoop(I, {c, proc}, loopOps.forallArray);
      return;
    case Type::String:
      checkReadable(c);
      I.pop(2);
      pushLoop(I, {c, proc}, loopOps.forallString);
      return;
    case Type::Dictionary:
      checkReadable(c);
      I.pop(2);
      pushLoop(I, {c, Object::makeInt(0), proc}, loopOps.forallDict);
      return;
    default:
      throwError(ErrorCode::typecheck);
  }
}

// Frame: remaining-array proc
void opForallArrayContinue(Interpreter& I) {
  Object* f = frame(I, 2);
  if (f[0].size == 0) {
    popFrame(I, 2);
    return;
  }
  I.push(arrayData(f[0])[0]);
  ++f[0].offset;
  --f[0].size;
  Object proc = f[1];
  I.execStack().push_back(loopOps.forallArray);
  I.pushExec(proc);
}

// Frame: remaining-string proc
void opForallStringContinue(Interpreter& I) {
  Object* f = frame(I, 2);
  if (f[0].size == 0) {
    popFrame(I, 2);
    return;
  }
  I.push(Object::makeInt(stringData(f[0])[0]));
  ++f[0].offset;
  --f[0].size;
  Object proc = f[1];
  I.execStack().push_back(loopOps.forallString);
  I.pushExec(proc);
}

// Frame: dict position proc
void opForallDictContinue(Interpreter& I) {
  Object* f = frame(I, 3);
  int64_t pos = dictNextLive(f[0].dict, f[1].integer);
  if (pos < 0) {
    popFrame(I, 3);
    return;
  }
  const auto& entry = f[0].dict->entries[pos];
  Object key = entry.key, value = entry.value;
  f[1].integer = pos + 1;
  Object proc = f[2];
  I.need(0);
  I.push(key);
  I.push(value);
  I.execStack().push_back(loopOps.forallDict);
  I.pushExec(proc);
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
  I.pushExec(loopOps.stoppedPush);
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
  I.vm.noteChange(a.array);
  std::copy(es.begin(), es.end(), arrayData(a));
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
  auto internal = [&](const char* name, OperatorFn fn, MarkerKind kind = MarkerKind::None) {
    return Object::makeOperator(I.registerOperator(name, fn, kind));
  };
  loopOps.stoppedPush = I.operatorObject("%stopped_push");
  loopOps.mark = internal("%loop_mark", opLoopMark, MarkerKind::Loop);
  loopOps.forInt = internal("%for_int_continue", opForIntContinue);
  loopOps.forReal = internal("%for_real_continue", opForRealContinue);
  loopOps.repeat = internal("%repeat_continue", opRepeatContinue);
  loopOps.loop = internal("%loop_continue", opLoopContinue);
  loopOps.forallArray = internal("%array_continue", opForallArrayContinue);
  loopOps.forallString = internal("%string_continue", opForallStringContinue);
  loopOps.forallDict = internal("%dict_continue", opForallDictContinue);
}

}  // namespace sinew::operators
