#include "interp/interpreter.h"

#include <algorithm>
#include <stdexcept>

#include "interp/format.h"
#include "interp/scanner.h"

namespace sinew::interp {

namespace {

// Executed when a procedure run by `stopped` ends normally: pushes false.
void opStoppedPush(Interpreter& I) { I.push(Object::makeBool(false)); }
// Marks a file run by `run` or the job: exit may not cross it.
void opRunBarrier(Interpreter&) {}

}  // namespace

Interpreter::Interpreter() {
  start_ = std::chrono::steady_clock::now();
  auto n = [&](const char* s) { return vm.names.intern(s); };
  names.newerror = n("newerror");
  names.errorname = n("errorname");
  names.command = n("command");
  names.errorinfo = n("errorinfo");
  names.ostack = n("ostack");
  names.estack = n("estack");
  names.dstack = n("dstack");
  names.recordstacks = n("recordstacks");
  names.binary = n("binary");
  names.mark_open = n("[");
  names.mark_close = n("]");
  names.dict_open = n("<<");
  names.dict_close = n(">>");
  names.self = n("self");

  vm.setGlobalMode(true);
  systemdict = vm.newDict(1000);
  globaldict = vm.newDict(100);
  vm.setGlobalMode(false);
  // As in Ghostscript, errordict, $error and statusdict are in local VM: a program may put local
  // procedures into errordict, and save/restore covers them.
  errordict = vm.newDict(40);
  dollarError = vm.newDict(20);
  statusdict = vm.newDict(50);
  userdict = vm.newDict(200);
  dstack_ = {systemdict, globaldict, userdict};

  auto def = [&](const char* key, const Object& v) { dictPut(vm, systemdict.dict, vm.name(key), v); };
  def("systemdict", systemdict);
  def("globaldict", globaldict);
  def("userdict", userdict);
  def("errordict", errordict);
  def("$error", dollarError);
  def("statusdict", statusdict);
  // PostScript programs cannot change systemdict (the C++ side still fills it with dictPut).
  systemdict.dict->access = Access::ReadOnly;

  stoppedPush_ = Object::makeOperator(registerOperator("%stopped_push", opStoppedPush, MarkerKind::Stopped));
  runBarrier_ = Object::makeOperator(registerOperator("%run_barrier", opRunBarrier, MarkerKind::Barrier));

  auto std = [&](FILE* f, const char* name, bool r, bool w) {
    Object o = newFileObject(std::make_shared<StdioStream>(f, name, r, w, false));
    o.gc->global = true;
    return o;
  };
  stdinFile = std(stdin, "%stdin", true, false);
  stdoutFile = std(stdout, "%stdout", false, true);
  stderrFile = std(stderr, "%stderr", false, true);
}

void Interpreter::writeNote(const std::string& line) {
  err().write(line + "\n");
  err().flush();
}

Interpreter::~Interpreter() {
  out().flush();
}

// ---- Operators ------------------------------------------------------------------------------

OperatorId Interpreter::registerOperator(std::string_view name, OperatorFn fn, MarkerKind marker,
                                         OperatorFn cleanup) {
  OperatorId id = static_cast<OperatorId>(operators_.size());
  NameId nameId = vm.names.intern(name);
  OperatorEntry entry;
  entry.fn = fn;
  entry.marker = marker;
  entry.nameId = nameId;
  entry.cleanup = cleanup;
  entry.name = std::string(name);
  entry.internal = !name.empty() && name[0] == '%';
  operators_.push_back(std::move(entry));
  dispatch_.push_back({fn});
  if (!operators_.back().internal)
    dictPut(vm, systemdict.dict, Object::makeName(nameId, false), Object::makeOperator(id));
  return id;
}

OperatorId Interpreter::registerOperator(const OperatorDef& def) {
  OperatorId id = registerOperator(def.name, def.fn);
  OperatorEntry& e = operators_[id];
  e.arity = def.arity;
  e.order = def.order;
  e.types = def.types;
  for (size_t i = 0; i < kMaxTypedOperands; ++i) e.typed = e.typed || def.types[i] != 0;
  // A signature declares a type for each of its operands, and no more.
  bool complete = !e.typed || def.arity <= kMaxTypedOperands;
  for (size_t i = 0; e.typed && i < kMaxTypedOperands; ++i)
    complete = complete && (def.types[i] != 0) == (i < def.arity);
  if (!complete) throw std::logic_error(std::string("bad operand signature for ") + def.name);
  OperatorDispatch& d = dispatch_[id];
  d.arity = e.arity;
  d.typed = e.typed;
  for (size_t i = 0; e.typed && i < e.arity; ++i) {  // i places below the top
    OperandMask mask = def.types[e.arity - 1 - i];
    d.masks[i] = static_cast<uint16_t>(mask & operand::Any);
    if (mask & operand::kExecutableOnly) d.executableOnly |= static_cast<uint16_t>(1u << i);
  }
  return id;
}

void Interpreter::setInternalOperator(size_t slot, OperatorId id) {
  if (internalOperators_.size() <= slot) internalOperators_.resize(slot + 1);
  internalOperators_[slot] = Object::makeOperator(id);
}

void Interpreter::registerOperators(const OperatorDef* defs, size_t count) {
  for (size_t i = 0; i < count; ++i) registerOperator(defs[i]);
}

Object Interpreter::operatorObject(std::string_view name) const {
  for (OperatorId id = 0; id < operators_.size(); ++id)
    if (operators_[id].name == name) return Object::makeOperator(id);
  return Object();
}

// ---- Typed operands -------------------------------------------------------------------------

int64_t Interpreter::integerOperand(size_t i) {
  Object& o = operand(i);
  if (o.type != Type::Integer) throwError(ErrorCode::typecheck);
  return o.integer;
}

double Interpreter::numberOperand(size_t i) {
  Object& o = operand(i);
  if (!o.isNumber()) throwError(ErrorCode::typecheck);
  return o.number();
}

bool Interpreter::booleanOperand(size_t i) {
  Object& o = operand(i);
  if (o.type != Type::Boolean) throwError(ErrorCode::typecheck);
  return o.boolean;
}

Object& Interpreter::operandOfType(size_t i, Type t) {
  Object& o = operand(i);
  if (o.type != t) throwError(ErrorCode::typecheck);
  return o;
}

Object& Interpreter::arrayOperand(size_t i) {
  Object& o = operand(i);
  if (!o.isArrayLike()) throwError(ErrorCode::typecheck);
  return o;
}

Object& Interpreter::procOperand(size_t i) {
  Object& o = operand(i);
  if (!o.isProcedure()) throwError(ErrorCode::typecheck);
  return o;
}

// ---- Dictionary stack -----------------------------------------------------------------------

void Interpreter::beginDict(const Object& d) {
  if (dstack_.size() >= budgets.maxDictStack) throwError(ErrorCode::dictstackoverflow);
  dstack_.push_back(d);
  vm.dictionariesChanged();
}

void Interpreter::endDict() {
  if (dstack_.size() <= permanentDicts_) throwError(ErrorCode::dictstackunderflow);
  dstack_.pop_back();
  vm.dictionariesChanged();
}

void Interpreter::clearDictStack() {
  dstack_.resize(permanentDicts_);
  vm.dictionariesChanged();
}

const Object* Interpreter::lookupNameUncached(NameId name) const {
  CachedLookup& cached = lookupCache_[name & (kLookupCacheSize - 1)];
  uint64_t epoch = vm.dictionaryEpoch();
  for (auto it = dstack_.rbegin(); it != dstack_.rend(); ++it) {
    if (const Object* v = dictFindName(it->dict, name)) {
      cached = {name, epoch, v};
      return v;
    }
  }
  return nullptr;
}

const Object* Interpreter::lookup(const Object& key) const {
  if (key.type == Type::Name) return lookupName(key.name);
  Object k = normalizeKey(const_cast<Vm&>(vm), key);
  for (auto it = dstack_.rbegin(); it != dstack_.rend(); ++it)
    if (const Object* v = dictFind(it->dict, k)) return v;
  return nullptr;
}

DictStore* Interpreter::whereDefined(const Object& key) const {
  Object k = normalizeKey(const_cast<Vm&>(vm), key);
  for (auto it = dstack_.rbegin(); it != dstack_.rend(); ++it)
    if (dictFind(it->dict, k)) return it->dict;
  return nullptr;
}

void Interpreter::define(const Object& key, const Object& value) {
  DictStore* d = dstack_.back().dict;
  if (d->access != Access::Unlimited) throwError(ErrorCode::invalidaccess);
  if (key.type == Type::Null) throwError(ErrorCode::typecheck);
  if (d->global && isComposite(value.type) && value.gc && !value.gc->global)
    throwError(ErrorCode::invalidaccess);
  dictPut(vm, d, normalizeKey(vm, key), value);
}

// ---- Files ----------------------------------------------------------------------------------

Object Interpreter::newFileObject(std::shared_ptr<Stream> stream, bool executable) {
  auto* store = vm.newExternal<FileStore>(std::move(stream));
  Object o;
  o.type = Type::File;
  o.external = store;
  o.setExecutable(executable);
  return o;
}

Object Interpreter::currentFile() const {
  for (auto it = estack_.rbegin(); it != estack_.rend(); ++it)
    if (it->type == Type::File) {
      Object f = *it;
      f.setExecutable(false);
      return f;
    }
  return Object();
}

// ---- Extensions and collection ---------------------------------------------------------------

void Interpreter::addExtension(std::type_index type, std::unique_ptr<Extension> ext) {
  if (!extensions_.count(type)) extensionOrder_.push_back(type);
  extensions_[type] = std::move(ext);
  extensionsByName_.clear();
  for (auto& t : extensionOrder_) extensionsByName_.emplace_back(t.name(), extensions_.at(t).get());
}

void Interpreter::forEachExtension(const std::function<void(Extension&)>& f) {
  for (auto& t : extensionOrder_) f(*extensions_.at(t));
}

void Interpreter::collectGarbage() {
  vm.collect([&](const std::function<void(const Object&)>& mark) {
    for (auto& o : ostack_) mark(o);
    for (auto& o : estack_) mark(o);
    for (auto& o : dstack_) mark(o);
    for (const Object* o : {&systemdict, &globaldict, &userdict, &errordict, &dollarError,
                            &statusdict, &stdinFile, &stdoutFile, &stderrFile, &command_})
      mark(*o);
    for (auto& t : extensionOrder_) extensions_.at(t)->markRoots(mark);
  });
}

// ---- Execution ------------------------------------------------------------------------------

// Do the operands match the operator's declared types? (the count is checked already)
inline bool Interpreter::operandsMatch(const OperatorDispatch& d) const {
  const Object* top = ostack_.end() - 1;
  auto fits = [&](unsigned i) { return (d.masks[i] >> static_cast<unsigned>(top[-int(i)].type)) & 1u; };
  unsigned ok;
  switch (d.arity) {  // unrolled for the usual arities
    case 1: ok = fits(0); break;
    case 2: ok = fits(0) & fits(1); break;
    case 3: ok = fits(0) & fits(1) & fits(2); break;
    default:
      ok = 1;
      for (unsigned i = 0; i < d.arity; ++i) ok &= fits(i);
  }
  if (d.executableOnly) [[unlikely]] {
    for (unsigned bits = d.executableOnly, i = 0; bits; bits >>= 1, ++i)
      if (bits & 1) ok &= top[-int(i)].isExecutable();
  }
  return ok;
}

// The one place operators are called: the operand count, then (where declared) the types, are
// checked here, so the operator itself may assume its signature.
[[gnu::always_inline]] inline void Interpreter::executeOperator(const Object& op) {
  command_ = op;
  const OperatorDispatch& d = dispatch_[op.op];
  if (ostack_.size() < d.arity) [[unlikely]] raiseOperandError(operators_[op.op]);
  if (d.typed && !operandsMatch(d)) [[unlikely]] raiseOperandError(operators_[op.op]);
  d.fn(*this);
}

void Interpreter::execute(const Object& o) {
  if (!o.isExecutable()) {
    push(o);
    return;
  }
  switch (o.type) {
    case Type::Operator:
      executeOperator(o);
      return;
    case Type::Array: case Type::PackedArray: case Type::Name: case Type::String: case Type::File:
      if (o.access() >= Access::None && o.type != Type::Name) throwError(ErrorCode::invalidaccess);
      pushExec(o);
      return;
    case Type::Null:
      return;
    default:
      push(o);
      return;
  }
}

static bool operandMatches(const Object& o, OperandMask mask) {
  if (!(mask & operand::of(o.type))) return false;
  return !(mask & operand::kExecutableOnly) || o.isExecutable();
}

// Too few operands, or one of the wrong type: the error Ghostscript gives (see OperandOrder).
void Interpreter::raiseOperandError(const OperatorEntry& e) const {
  size_t present = std::min<size_t>(ostack_.size(), e.arity);
  if (!e.typed || (e.order == OperandOrder::CountFirst && present < e.arity))
    throwError(ErrorCode::stackunderflow);
  // The operands in the order they are looked at, by their places below the top.
  size_t first = e.order == OperandOrder::TopLast ? 1 : 0;
  for (size_t n = 0; n < e.arity; ++n) {
    size_t i = (first + n) % e.arity;
    if (i >= present) throwError(ErrorCode::stackunderflow);
    if (!operandMatches(ostack_[ostack_.size() - 1 - i], e.types[e.arity - 1 - i]))
      throwError(ErrorCode::typecheck);
  }
  throwError(ErrorCode::stackunderflow);  // not reached: called only when something is wrong
}

// An executable name met in a procedure: its value is called (a procedure), run (an operator)
// or pushed.
[[gnu::always_inline]] inline void Interpreter::executeName(const Object& name) {
  const Object* value = lookupName(name.name);
  if (!value) [[unlikely]] {
    signalError(ErrorCode::undefined, name);
  } else if (!value->isExecutable()) {
    command_ = name;  // what a stackoverflow names
    push(*value);
  } else if (value->isProcedure()) {
    pushExec(*value);
  } else if (value->type == Type::Operator) {
    executeOperator(*value);
  } else {
    Object v = *value;
    command_ = name;
    execute(v);
  }
}

// Executes the procedure on top of the execution stack element by element, and goes on with
// whatever is on top next while that is a procedure (one it called, one an operator pushed, the
// caller) or an operator (a loop's continuation), until the top is something else or the loop
// in run() has work to do: run()'s own loop, without its dispatch per step. The caller has
// counted the first step.
void Interpreter::runProcedures(size_t depth) {
  for (;;) {
    Object& top = estack_.back();
    if (top.type == Type::Operator) {
      Object op = top;
      estack_.pop_back();
      executeOperator(op);
    } else if (top.size == 0) {
      estack_.pop_back();
    } else {
      Object element = top.array->elements[top.offset];
      ++top.offset;
      if (--top.size == 0) estack_.pop_back();  // tail position: the procedure's frame is gone
      if (!element.isExecutable()) {
        push(element);
      } else if (element.type == Type::Operator) {
        executeOperator(element);
      } else if (element.type == Type::Name) {
        executeName(element);
      } else if (element.isArrayLike()) {
        push(element);  // a procedure met inside a procedure is data
      } else {
        execute(element);
      }
    }
    if (estack_.size() <= depth || quitRequested) return;
    const Object& next = estack_.back();
    if (!next.isExecutable() || !(next.isArrayLike() || next.type == Type::Operator)) return;
    if (++operations_ >= nextCheck_) [[unlikely]] {
      --operations_;  // run() counts this step after its checks
      return;
    }
  }
}

// Reads and executes the next token of the file or string on top of the execution stack.
bool Interpreter::stepFileOrString(Object& top) {
  Object token;
  ScannerContext ctx{vm, [this](NameId id) -> std::optional<Object> {
                       const Object* v = lookupName(id);
                       if (!v) command_ = Object::makeName(id, true);  // reported as the name, as gs
                       return v ? std::optional<Object>(*v) : std::nullopt;
                     }, budgets.maxProcedureNesting, packing, &userNames};
  Object source = top;
  bool got;
  if (source.type == Type::File) {
    auto& stream = static_cast<FileStore*>(source.external)->stream;
    StreamSource in(*stream);
    command_ = source;
    got = scanToken(ctx, in, token);
    if (!got) {
      estack_.pop_back();
      return true;
    }
  } else {
    StringSource in(source.string->bytes.data() + source.offset, source.size);
    command_ = source;
    got = scanToken(ctx, in, token);
    size_t used = in.position();
    Object& t = estack_.back();
    t.offset += static_cast<uint32_t>(used);
    t.size -= static_cast<uint32_t>(used);
    if (!got || t.size == 0) estack_.pop_back();
    if (!got) return true;
  }
  if (token.type == Type::Name && token.isExecutable()) {
    const Object* value = lookupName(token.name);
    if (!value) {
      signalError(ErrorCode::undefined, token);
      return true;
    }
    Object v = *value;
    command_ = token;
    execute(v);
  } else if (token.isProcedure() && !ctx.scannedSequence) {
    push(token);
  } else {
    execute(token);
  }
  return true;
}

std::chrono::steady_clock::time_point Interpreter::deadline() const {
  // Beyond about 290 years the time point would overflow: that is no deadline.
  if (!(budgets.timeoutSeconds > 0) || budgets.timeoutSeconds > 9e9) return kNoDeadline;
  return start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(budgets.timeoutSeconds));
}

void Interpreter::restartBudgets() {
  start_ = std::chrono::steady_clock::now();
  operations_ = 0;
  nextCheck_ = kStepsBetweenChecks;
  work_ = 0;
}

void Interpreter::exhaustBudget(ErrorCode code) {
  handleBudgetExhausted(code);
  throwError(code);  // the loop sees budgetExhausted() and ends the job
}

void Interpreter::checkBudgets() {
  if (budgets.maxOperations && operations_ > budgets.maxOperations) {
    handleBudgetExhausted(ErrorCode::limitcheck);
  } else if (pastDeadline()) {
    handleBudgetExhausted(ErrorCode::timeout);
  }
}

void Interpreter::run(size_t depth) {
  while (estack_.size() > depth && !quitRequested) {
    if (++operations_ >= nextCheck_) {
      nextCheck_ = operations_ + kStepsBetweenChecks;
      checkBudgets();
      if (budgetError_) return;
      if (vm.collectionDue()) collectGarbage();
    }
    Object& top = estack_.back();
    try {
      if (!top.isExecutable()) {
        Object o = top;
        estack_.pop_back();
        // An operator's state whose continuation is gone (cut off by execstackoverflow) is
        // dropped: states never reach the operand stack.
        if (o.type != Type::Internal) push(o);
        continue;
      }
      switch (top.type) {
        case Type::Array: case Type::PackedArray: case Type::Operator:
          runProcedures(depth);
          break;
        case Type::File: case Type::String:
          stepFileOrString(top);
          break;
        case Type::Name: {
          Object name = top;
          estack_.pop_back();
          const Object* value = lookupName(name.name);
          if (!value) {
            signalError(ErrorCode::undefined, name);
            break;
          }
          command_ = name;
          execute(*value);
          break;
        }
        default: {
          Object o = estack_.back();
          estack_.pop_back();
          if (o.type != Type::Null) push(o);
          break;
        }
      }
    } catch (const PsError& e) {
      if (budgetError_) return;  // an operator ran out of a budget (exhaustBudget): the job is over
      try {
        signalError(e.code, command_);
      } catch (const PsError&) {
        // The error machinery itself failed (no room left at all): end the job.
        handleBudgetExhausted(e.code);
        return;
      }
    }
  }
}

bool Interpreter::runJob(const Object& program) {
  if (quitRequested) return false;
  size_t depth = estack_.size();
  pushExec(stoppedPush_);
  pushExec(runBarrier_);
  pushExec(program);
  run(depth);
  if (budgetError_) {
    reportError(out());
    return false;
  }
  if (quitRequested) return false;
  if (ostack_.empty() || ostack_.back().type != Type::Boolean) return true;
  bool stopped = ostack_.back().boolean;
  ostack_.pop_back();
  if (!stopped) return true;
  const Object* newerror = dictFindName(dollarError.dict, names.newerror);
  if (newerror && newerror->type == Type::Boolean && newerror->boolean) {
    // As Ghostscript's job server: run handleerror (which a program may have redefined).
    const Object* handler = dictFindName(errordict.dict, vm.names.intern("handleerror"));
    if (handler) {
      estack_.push_back(*handler);
      run(depth);
    }
    exitStatus = 1;
    quitRequested = true;
    return false;
  }
  return true;
}

bool Interpreter::unwindToStopped() {
  for (size_t i = estack_.size(); i-- > 0;) {
    const Object& e = estack_[i];
    if (e.type == Type::Operator && operators_[e.op].marker == MarkerKind::Stopped) {
      popExecStackTo(i + 1);
      estack_.pop_back();
      return true;
    }
  }
  return false;
}

void Interpreter::unwindToLoop() {
  for (size_t i = estack_.size(); i-- > 0;) {
    const Object& e = estack_[i];
    if (e.type != Type::Operator) continue;
    MarkerKind kind = operators_[e.op].marker;
    if (kind == MarkerKind::Stopped || kind == MarkerKind::Barrier) throwError(ErrorCode::invalidexit);
    if (kind == MarkerKind::Loop) {
      popExecStackTo(i);
      return;
    }
  }
  throwError(ErrorCode::invalidexit);
}

void Interpreter::popExecStackTo(size_t depth) {
  while (estack_.size() > depth) {
    Object popped = estack_.back();
    estack_.pop_back();
    if (popped.type == Type::Operator && operators_[popped.op].cleanup) operators_[popped.op].cleanup(*this);
  }
}

void Interpreter::copyExecStack(Object* out) {
  std::optional<Object> stateName;
  for (const Object& e : estack_) {
    Object o = e;
    if (isInternalOperator(o)) {
      o.setExecutable(false);
    } else if (o.type == Type::Internal) {
      if (!stateName) stateName = vm.name("--nostringval--");
      o = *stateName;
    }
    *out++ = o;
  }
}

Object Interpreter::visibleCommand(const Object& command) {
  if (!isInternalOperator(command)) return command;
  return vm.name("--" + operators_[command.op].name + "--");
}

// ---- Errors ---------------------------------------------------------------------------------

void Interpreter::recordErrorSource(const Object& command) {
  Object file = command.type == Type::File ? command : currentFile();
  errorSource = {};
  if (file.type != Type::File || !file.external) return;
  const Stream* stream = static_cast<FileStore*>(file.external)->stream.get();
  if (stream) errorSource = {stream, stream->position()};
}

void Interpreter::signalError(ErrorCode code, const Object& command) {
  recordErrorSource(command);
  if (code == ErrorCode::stackoverflow) {
    // As Ghostscript: the operand stack is gathered into one array so the handler has room.
    Object saved = vm.newArray(ostack_.size());
    std::copy(ostack_.begin(), ostack_.end(), saved.array->elements.begin());
    ostack_.clear();
    ostack_.push_back(saved);
  } else if (code == ErrorCode::execstackoverflow) {
    // As Ghostscript, the handler finds a copy of the execution stack on the operand stack.
    Object copy = vm.newArray(estack_.size());
    copyExecStack(copy.array->elements.data());
    if (ostack_.size() >= budgets.maxOperandStack) ostack_.resize(budgets.maxOperandStack - 1);
    ostack_.push_back(copy);
    // Give the handler room: drop the most recent half of the execution stack above the last
    // stopped context, as the handler will unwind to it anyway.
    size_t keep = estack_.size() / 2;
    for (size_t i = estack_.size(); i-- > keep;) {
      const Object& e = estack_[i];
      if (e.type == Type::Operator && operators_[e.op].marker == MarkerKind::Stopped) { keep = i + 1; break; }
    }
    popExecStackTo(keep);
  } else if (code == ErrorCode::dictstackoverflow) {
    // As Ghostscript: the dictionary stack goes back to its permanent entries.
    clearDictStack();
  }
  NameId errorNameId = vm.names.intern(errorName(code));
  const Object* handler = dictFindName(errordict.dict, errorNameId);
  if (ostack_.size() >= budgets.maxOperandStack) ostack_.resize(budgets.maxOperandStack - 1);
  ostack_.push_back(visibleCommand(command));
  if (!handler) {
    handleBudgetExhausted(code);
    return;
  }
  Object h = *handler;
  if (estack_.size() >= budgets.maxExecStack + 100) estack_.resize(budgets.maxExecStack);
  if (h.isProcedure() || h.type == Type::Name) estack_.push_back(h);
  else execute(h);
}

void Interpreter::handleBudgetExhausted(ErrorCode code) {
  if (budgetError_) return;
  budgetError_ = code;
  recordErrorSource(command_);
  // Record the error as the default handler would, then end the job: the stacks are cleared so
  // nothing of the program runs any more. The record needs a little memory even when the budget
  // is spent (a timeout can come with the VM full), so the limit is lifted while it is written.
  Vm::GlobalScope g(vm, true);
  size_t memoryLimit = vm.memoryLimit();
  vm.setMemoryLimit(SIZE_MAX);
  auto put = [&](NameId k, const Object& v) { dictPut(vm, dollarError.dict, Object::makeName(k, false), v); };
  put(names.newerror, Object::makeBool(true));
  put(names.errorname, Object::makeName(vm.names.intern(errorName(code)), false));
  put(names.command, visibleCommand(command_));
  Object saved = vm.newArray(std::min<size_t>(ostack_.size(), 10000));
  std::copy(ostack_.end() - saved.size, ostack_.end(), saved.array->elements.begin());
  put(names.ostack, saved);
  vm.setMemoryLimit(memoryLimit);
  // The continuations' cleanups give back what their operators borrowed (a graphics state, a
  // paint capture); one that fails cannot stop the job from ending.
  try {
    popExecStackTo(0);
  } catch (const PsError&) {
    estack_.clear();
  }
  quitRequested = true;
  exitStatus = 1;
}

Interpreter::ErrorReport Interpreter::describeError() {
  DictStore* e = dollarError.dict;
  auto get = [&](NameId k) -> Object {
    const Object* v = dictFindName(e, k);
    return v ? *v : Object();
  };
  ErrorReport report;
  Object name = get(names.errorname);
  report.name = name.type == Type::Name ? std::string(vm.names.text(name.name)) : cvsText(*this, name);
  Object command = get(names.command);
  // A scanner error in a file being run: Ghostscript's report names no command but this.
  report.command = command.type == Type::File ? "/----nostringval----" : syntaxForm(*this, command);
  std::string& text = report.text;
  text = "Error: " + syntaxText(*this, name) + " in " + report.command;
  Object info = get(names.errorinfo);
  if (info.type != Type::Null) text += "\nAdditional information: " + syntaxForm(*this, info);
  text += "\nOperand stack:\n";
  Object ostack = get(names.ostack);
  if (ostack.isArrayLike()) {
    for (uint32_t i = 0; i < ostack.size; ++i) {
      const Object& o = ostack.array->elements[ostack.offset + i];
      std::string entry;
      if (o.type == Type::Dictionary) {
        // As gs_init.ps prints a dictionary: no sizes when it cannot be read.
        entry = "--dict:";
        if (o.dict->access < Access::ExecuteOnly)
          entry += std::to_string(o.dict->count) + "/" + std::to_string(o.dict->maxLength) +
                   (o.dict->access != Access::Unlimited ? "(ro)" : "");
        entry += o.dict->global ? "(G)--" : "(L)--";
      } else if (o.type == Type::String) {
        entry = syntaxForm(*this, o);
      } else {
        entry = cvsText(*this, o);
      }
      text += "   " + entry;
      report.operands.push_back(std::move(entry));
    }
  }
  text += "\nExecution stack:\n   %interp_exit   .runexec2   --nostringval--   --nostringval--\n";
  text += "Dictionary stack:\n  ";
  for (const Object& d : dstack_)
    text += " --dict:" + std::to_string(d.dict->count) + "/" + std::to_string(d.dict->maxLength) +
            (d.dict->access != Access::Unlimited ? "(ro)" : "") + (d.dict->global ? "(G)" : "(L)") + "--  ";
  while (!text.empty() && text.back() == ' ') text.pop_back();
  text += "\nCurrent allocation mode is ";
  text += vm.globalMode() ? "global\n" : "local\n";
  Object position = get(vm.names.intern("position"));
  if (position.type == Type::Integer) text += "Current file position is " + std::to_string(position.integer) + "\n";
  return report;
}

void Interpreter::reportError(Stream& out) {
  std::string text = describeError().text;
  out.write(text);
  out.flush();
}

void defineSwitch(Interpreter& I, const std::string& name, const std::string& value, bool isString) {
  Vm::GlobalScope global(I.vm, true);  // systemdict is in global VM, and so its values
  Object object;
  if (isString) object = I.vm.newString(value);
  else if (value == "true" || value == "false") object = Object::makeBool(value == "true");
  else if (!parseNumber(value, object)) object = I.vm.name(value);
  dictPut(I.vm, I.systemdict.dict, I.vm.name(name), object);
}

size_t memoryLimitBytes(double megabytes) {
  const double bytes = megabytes * 1024 * 1024;
  // The largest double below 2^64 converts exactly; anything from 2^64 up would wrap.
  constexpr double kSaturated = 18446744073709549568.0;
  return bytes >= kSaturated || !(bytes > 0) ? SIZE_MAX : static_cast<size_t>(bytes);
}

}  // namespace sinew::interp
