// The error machinery visible to PostScript (PLRM 3.11): errordict's default handlers, $error,
// handleerror.
#include <span>

#include "interp/dict.h"
#include "interp/interpreter.h"
#include "operators/internal.h"
#include "operators/operators.h"
#include "interp/stream.h"

namespace sinew::operators {

using namespace interp;

namespace {

// Recording an error must not fail for want of memory (a VMerror may be what is being handled),
// so the record may go this far past the memory budget. The overdraft does not grow with
// records a program keeps: they count like any other object, and stacks that do not fit in
// what is left are recorded by their topmost entries (or not at all).
constexpr size_t kErrorRecordReserve = size_t{8} << 20;
constexpr size_t kSmallestRecord = 4096;  // below this much room the stacks are not recorded

// The topmost entries of `stack` that fit in half the memory left (less a margin), as an array.
Object snapshot(Interpreter& I, std::span<const Object> stack) {
  size_t room = I.vm.bytesAvailable();
  size_t fits = room > kSmallestRecord ? (room - kSmallestRecord) / (2 * sizeof(Object)) : 0;
  size_t count = std::min(stack.size(), fits);
  I.chargeWork(count);
  Object a = I.vm.newArray(count);
  std::copy(stack.end() - count, stack.end(), a.array->elements.begin());
  return a;
}

Object execStackSnapshot(Interpreter& I) {
  I.chargeWork(I.execStack().size());
  Object a = I.vm.newArray(I.execStack().size());
  I.copyExecStack(a.array->elements.data());
  return a;
}

// Where the error happened, as gs_init.ps records it in $error /position: the position in the
// current file while it is open; null for standard input, filters, strings, and after a
// scanner error or a token that ended the file (gs has closed the file then).
Object errorPosition(Interpreter& I, const Object& command) {
  Object file = I.currentFile();
  if (command.type == Type::File || file.type != Type::File || file.external == I.stdinFile.external)
    return Object();
  Stream& s = *static_cast<FileStore*>(file.external)->stream;
  if (s.closed() || s.name() == "%filter") return Object();
  const int64_t position = s.position();
  int next = s.read();
  if (next >= 0) {
    s.unread(next);
    return Object::makeInt(position);
  }
  // At the end: gs closed the file if its last token ended there, not if a white-space
  // character after it did.
  if (position == 0 || !s.seek(position - 1)) return Object();
  int last = s.read();
  return last == ' ' || last == '\n' || last == '\r' || last == '\t' ? Object::makeInt(position) : Object();
}

// command errorname %errorhandler -   (the default handler behind every errordict entry)
void opErrorHandler(Interpreter& I) {
  I.need(2);
  Object name = I.operand(0), command = I.operand(1);
  I.pop(2);
  Vm::GlobalScope local(I.vm, false);
  size_t limit = I.vm.memoryLimit();
  I.vm.setMemoryLimit(limit > SIZE_MAX - kErrorRecordReserve ? SIZE_MAX : limit + kErrorRecordReserve);
  struct RestoreLimit {
    Vm& vm;
    size_t limit;
    ~RestoreLimit() { vm.setMemoryLimit(limit); }
  } restoreLimit{I.vm, limit};
  DictStore* e = I.dollarError.dict;
  auto put = [&](NameId k, const Object& v) { dictPut(I.vm, e, Object::makeName(k, false), v); };
  put(I.names.newerror, Object::makeBool(true));
  put(I.names.errorname, name);
  put(I.names.command, command);
  const Object* record = dictFindName(e, I.names.recordstacks);
  if (!record || record->type != Type::Boolean || record->boolean) {
    if (I.vm.bytesAvailable() < 3 * kSmallestRecord) {
      // No room for even a part: null, rather than the stacks of an earlier error.
      for (NameId k : {I.names.ostack, I.names.estack, I.names.dstack}) put(k, Object());
    } else {
      std::vector<Object> operands(I.operandStack().begin(), I.operandStack().end());
      // Ghostscript's restore is a procedure that begins `dup //restore`: its errors are
      // recorded with the operand twice.
      if (command.type == Type::Operator && I.operatorEntry(command.op).name == "restore" && !operands.empty())
        operands.push_back(operands.back());
      put(I.names.ostack, snapshot(I, operands));
      put(I.names.estack, execStackSnapshot(I));
      put(I.names.dstack, snapshot(I, I.dictStack()));
    }
  }
  put(I.vm.names.intern("position"), errorPosition(I, command));
  if (I.unwindToStopped()) I.push(Object::makeBool(true));
  else I.requestQuit(1);
}

// - handleerror -   prints the error recorded in $error as Ghostscript does
void opHandleerror(Interpreter& I) {
  DictStore* e = I.dollarError.dict;
  const Object* newerror = dictFindName(e, I.names.newerror);
  if (!newerror || newerror->type != Type::Boolean || !newerror->boolean) return;
  I.reportError(I.out());
  dictPut(I.vm, e, Object::makeName(I.names.newerror, false), Object::makeBool(false));
  dictPut(I.vm, e, Object::makeName(I.names.errorinfo, false), Object());
}

}  // namespace

void registerErrorOperators(Interpreter& I) {
  Object handler = Object::makeOperator(I.registerOperator("%errorhandler", opErrorHandler));
  Vm::GlobalScope global(I.vm, true);
  for (std::string_view name : kErrorNames) {
    Object proc = I.vm.newArray(2);
    proc.array->elements[0] = I.vm.name(name);
    proc.array->elements[1] = handler;
    proc.setExecutable(true);
    proc.setAccess(Access::ExecuteOnly);
    dictPut(I.vm, I.errordict.dict, I.vm.name(name), proc);
  }
  Object handle = Object::makeOperator(I.registerOperator("handleerror", opHandleerror));
  dictPut(I.vm, I.errordict.dict, I.vm.name("handleerror"), handle);
  DictStore* e = I.dollarError.dict;
  dictPut(I.vm, e, I.vm.name("newerror"), Object::makeBool(false));
  dictPut(I.vm, e, I.vm.name("recordstacks"), Object::makeBool(true));
  dictPut(I.vm, e, I.vm.name("binary"), Object::makeBool(false));
  dictPut(I.vm, e, I.vm.name("errorinfo"), Object());
}

}  // namespace sinew::operators
