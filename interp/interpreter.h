// The PostScript machine: the three stacks, the operator table, the execution loop and the
// error protocol.
//
// The execution loop is iterative. Procedures, strings and files being executed sit on the
// execution stack; operators that need to run PostScript (for, forall, stopped, show with a Type 3
// font, defstroke...) push their state and a continuation operator there instead of calling back
// into C++, as Ghostscript does. So the depth of PostScript calls never becomes C++ recursion.
#pragma once

#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include "interp/dict.h"
#include "interp/errors.h"
#include "interp/file_policy.h"
#include "interp/object.h"
#include "interp/object_stack.h"
#include "interp/stream.h"
#include "interp/vm.h"

namespace sinew::interp {

class Interpreter;
using OperatorFn = void (*)(Interpreter&);

// What an operator is to the execution stack when it sits there as a marker.
enum class MarkerKind : uint8_t {
  None,
  Loop,     // exit stops here (popped with the loop)
  Stopped,  // stop stops here; exit may not cross it
  Barrier,  // exit may not cross it (a file being run)
};

// ---- Operand signatures ------------------------------------------------------------------
// An operator declares once, in its family's table, how many operands it needs and (where they
// are fixed) their types, as xpost's operator tables do; the dispatcher checks them before the
// operator runs. A type is a mask of accepted object types, one bit per Type.
using OperandMask = uint32_t;
namespace operand {
constexpr OperandMask of(Type t) { return OperandMask{1} << static_cast<unsigned>(t); }
constexpr OperandMask kExecutableOnly = OperandMask{1} << 31;  // the object must be executable
constexpr OperandMask Integer = of(Type::Integer);
constexpr OperandMask Number = of(Type::Integer) | of(Type::Real);
constexpr OperandMask Boolean = of(Type::Boolean);
constexpr OperandMask Name = of(Type::Name);
constexpr OperandMask String = of(Type::String);
constexpr OperandMask Array = of(Type::Array) | of(Type::PackedArray);
constexpr OperandMask Proc = Array | kExecutableOnly;
constexpr OperandMask Dict = of(Type::Dictionary);
constexpr OperandMask File = of(Type::File);
constexpr OperandMask Save = of(Type::Save);
constexpr OperandMask GState = of(Type::GState);
constexpr OperandMask Any = 0xFFFF;  // every type
constexpr OperandMask Key = Any & ~of(Type::Null);  // what may name a dictionary entry
}  // namespace operand

constexpr size_t kMaxTypedOperands = 10;  // setcachedevice2
// The declared types in the order of the stack picture: the deepest operand first.
using OperandTypes = std::array<OperandMask, kMaxTypedOperands>;

// Which error wins when operands are missing and a present one has the wrong type. Ghostscript
// has no single rule: most operators check their operands from the top down, so the first bad
// or missing one decides (`1 if` is a typecheck, `{ } if` a stackunderflow); others count their
// operands before looking at them (`(a) roll` is a stackunderflow); `for` looks at its three
// numbers from the top down, then at its procedure (`1 null for` is a stackunderflow).
enum class OperandOrder : uint8_t { TopDown, CountFirst, TopLast };
namespace operand {
constexpr OperandOrder CountFirst = OperandOrder::CountFirst;
constexpr OperandOrder TopLast = OperandOrder::TopLast;
}

struct OperatorDef {
  const char* name;
  OperatorFn fn;
  uint8_t arity = 0;        // the fewest operands the operator needs
  OperandTypes types = {};  // all zero: not declared (the operator checks them itself)
  OperandOrder order = OperandOrder::TopDown;
};

struct OperatorEntry {
  OperatorFn fn;
  uint8_t arity = 0;
  bool typed = false;  // types declared
  OperandOrder order = OperandOrder::TopDown;
  MarkerKind marker = MarkerKind::None;
  NameId nameId;
  // Called when stop or exit unwinds the execution stack past this entry (and the entries that
  // were above it have already been removed).
  OperatorFn cleanup = nullptr;
  OperandTypes types = {};
  std::string name;
  // Named with a leading '%': pushed by operators on the execution stack (continuations,
  // markers), never in systemdict, never executable in PostScript's hands.
  bool internal = false;
};

// Budgets a hostile document meets; exceeding one ends the job with its error.
struct Budgets {
  uint64_t maxOperations = 0;  // 0: unlimited
  double timeoutSeconds = 0;   // 0: unlimited
  size_t maxOperandStack = 300000;
  size_t maxExecStack = 5000;
  size_t maxDictStack = 510;
  size_t maxSaveNesting = 1000;
  size_t maxProcedureNesting = 1000;  // scanner braces
};

// State kept by the layers above (graphics, fonts, skeletal strokes) and looked after by the
// machine: it is told about save and restore, and reports the objects it holds to the collector.
class Extension {
 public:
  virtual ~Extension() = default;
  virtual void markRoots(const std::function<void(const Object&)>& mark) {}
  virtual void onSave(SaveStore* save) {}
  virtual void onRestore(SaveStore* save) {}
};

class Interpreter {
 public:
  Interpreter();
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  Vm vm;
  Budgets budgets;

  // ---- Operator table -------------------------------------------------------------------
  // Registers every operator of a family; names starting with '%' are internal (not in systemdict).
  void registerOperators(const OperatorDef* defs, size_t count);
  template <size_t N>
  void registerOperators(const OperatorDef (&defs)[N]) { registerOperators(defs, N); }
  OperatorId registerOperator(std::string_view name, OperatorFn fn, MarkerKind marker = MarkerKind::None,
                              OperatorFn cleanup = nullptr);
  OperatorId registerOperator(const OperatorDef& def);
  size_t operatorCount() const { return operators_.size(); }
  const OperatorEntry& operatorEntry(OperatorId id) const { return operators_[id]; }
  Object operatorObject(std::string_view name) const;  // an already registered operator
  bool isInternalOperator(const Object& o) const {
    return o.type == Type::Operator && operators_[o.op].internal;
  }
  // The internal operators the families push, per interpreter, in slots the families number
  // (operators/internal.h): finding one is an index, not a lookup.
  const Object& internalOperator(size_t slot) const { return internalOperators_[slot]; }
  void setInternalOperator(size_t slot, OperatorId id);
  const Object& stoppedPushOperator() const { return stoppedPush_; }  // stopped's marker
  const Object& runBarrierOperator() const { return runBarrier_; }    // a file being run

  // ---- Operand stack ----------------------------------------------------------------------
  size_t count() const { return ostack_.size(); }
  void need(size_t n) const { if (ostack_.size() < n) throwError(ErrorCode::stackunderflow); }
  // The object i places below the top (0 = top); raises stackunderflow.
  Object& operand(size_t i) {
    if (i >= ostack_.size()) throwError(ErrorCode::stackunderflow);
    return ostack_[ostack_.size() - 1 - i];
  }
  void push(const Object& o) {
    if (ostack_.size() >= budgets.maxOperandStack) throwError(ErrorCode::stackoverflow);
    ostack_.push_back(o);
  }
  void pop(size_t n = 1) { ostack_.drop(n); }  // n <= count()
  // The operand i places below the top, unchecked: for an operator whose declared signature
  // covers it (the dispatcher has checked its presence and type).
  Object& signatureOperand(size_t i) { return ostack_.end()[-1 - static_cast<ptrdiff_t>(i)]; }
  Object popObject() { Object o = operand(0); ostack_.pop_back(); return o; }
  ObjectStack& operandStack() { return ostack_; }

  // Typed operand access: raise typecheck (or stackunderflow) without popping.
  int64_t integerOperand(size_t i);
  double numberOperand(size_t i);
  bool booleanOperand(size_t i);
  Object& operandOfType(size_t i, Type t);
  Object& dictOperand(size_t i) { return operandOfType(i, Type::Dictionary); }
  Object& stringOperand(size_t i) { return operandOfType(i, Type::String); }
  Object& arrayOperand(size_t i);  // array or packed array
  Object& procOperand(size_t i);   // executable array or packed array

  // ---- Execution stack ---------------------------------------------------------------------
  ObjectStack& execStack() { return estack_; }
  void pushExec(const Object& o) {
    if (estack_.size() >= budgets.maxExecStack) throwError(ErrorCode::execstackoverflow);
    estack_.push_back(o);
  }
  // Schedules `o` to be executed as the interpreter executes objects found by name lookup.
  void execute(const Object& o);
  // Runs until the execution stack is back to `depth` entries.
  void run(size_t depth = 0);
  // The operator being executed now (for error reports).
  const Object& currentCommand() const { return command_; }

  // Unwinds for `stop` / `exit`. Return false if no target was found (and nothing was unwound).
  bool unwindToStopped();
  void unwindToLoop();  // raises invalidexit
  // Pops the execution stack down to `depth` entries, calling the cleanup of each operator popped.
  void popExecStackTo(size_t depth);

  // What PostScript sees of the execution stack (execstack, $error /estack): each entry as it
  // is, except internal operators, which become literal (non-executable) operators, and operator
  // states, which become the name --nostringval--. Writes size() objects to `out`.
  void copyExecStack(Object* out);
  // The offending object of an error as PostScript sees it: an internal operator becomes the
  // literal name /--%name-- (as Ghostscript names it).
  Object visibleCommand(const Object& command);

  // ---- Dictionary stack --------------------------------------------------------------------
  const std::vector<Object>& dictStack() const { return dstack_; }
  void clearDictStack();  // back to the permanent dictionaries
  void beginDict(const Object& d);
  void endDict();
  // Looks a key up through the dictionary stack, top first.
  const Object* lookup(const Object& key) const;
  const Object* lookupName(NameId name) const {
    const CachedLookup& cached = lookupCache_[name & (kLookupCacheSize - 1)];
    if (cached.name == name && cached.epoch == vm.dictionaryEpoch()) [[likely]] return cached.value;
    return lookupNameUncached(name);
  }
  // The dictionary on the stack that holds key, or nullptr.
  DictStore* whereDefined(const Object& key) const;
  void define(const Object& key, const Object& value);  // def: in the current dictionary
  Object systemdict, globaldict, userdict, errordict, dollarError, statusdict;
  size_t permanentDicts() const { return permanentDicts_; }

  // ---- Errors ------------------------------------------------------------------------------
  // Starts the error protocol for `code` with `command` as the offending object.
  void signalError(ErrorCode code, const Object& command);
  // The error recorded in $error, as Ghostscript's report writes it.
  struct ErrorReport {
    std::string name;                   // "undefined" (no slash)
    std::string command;                // "foo", "--add--"
    std::vector<std::string> operands;  // bottom first
    std::string text;                   // the whole report
  };
  ErrorReport describeError();
  // Where the latest error was signalled (a budget run out included): the file being run nearest
  // the top of the execution stack (the file itself for a scanner error) and how far it had been
  // read, so that an embedding program can name the line; a null stream when no file was running.
  // The stream is compared, never read: it may be gone.
  struct ErrorSource {
    const Stream* stream = nullptr;
    int64_t position = 0;
  } errorSource;
  // Writes Ghostscript's report of the error recorded in $error.
  void reportError(Stream& out);

  // ---- Files and output --------------------------------------------------------------------
  Object stdinFile, stdoutFile, stderrFile;
  FilePolicy filePolicy;
  Stream& out() { return *static_cast<FileStore*>(stdoutFile.external)->stream; }
  // Standard error, where notes for the user go (font substitutions...), written at once.
  Stream& err() { return *static_cast<FileStore*>(stderrFile.external)->stream; }
  void writeNote(const std::string& line);  // a line on err(), flushed
  Object newFileObject(std::shared_ptr<Stream> stream, bool executable = false);
  // The file being executed nearest the top of the execution stack, or a null object.
  Object currentFile() const;

  // ---- Save ---------------------------------------------------------------------------------
  void addExtension(std::type_index type, std::unique_ptr<Extension> ext);
  // Found by the address of the type's name first: hashing a type_index hashes the whole name,
  // and graphics operators ask for their extension on every call.
  template <typename T> T& extension() {
    const char* name = typeid(T).name();
    for (const auto& [n, ext] : extensionsByName_)
      if (n == name) return static_cast<T&>(*ext);
    return static_cast<T&>(*extensions_.at(typeid(T)));
  }
  template <typename T> bool hasExtension() const { return extensions_.count(typeid(T)) != 0; }
  void forEachExtension(const std::function<void(Extension&)>& f);
  void collectGarbage();

  // ---- Job -------------------------------------------------------------------------------------
  // Runs `program` (an executable file or string) inside a stopped context, as Ghostscript runs
  // each file of its command line. An uncaught error is reported on standard output and ends the
  // job with exit status 1; returns false once the job has ended.
  bool runJob(const Object& program);
  int64_t randomState = 1;  // rand, srand, rrand
  bool packing = false;     // setpacking: procedures scanned become packed arrays
  int objectFormat = 2;     // setobjectformat; Ghostscript starts at 2 (IEEE, low byte first)
  // defineusername: the names binary tokens refer to by index. Not undone by restore.
  std::vector<std::optional<NameId>> userNames;
  bool quitRequested = false;
  int exitStatus = 0;
  void requestQuit(int status) { quitRequested = true; exitStatus = status; }
  uint64_t operationCount() const { return operations_; }
  // The operation and time budgets count from now (an embedding program that runs many jobs in
  // one interpreter gives each its own budgets; the command line's count from the start).
  void restartBudgets();
  // Operators whose work grows with their operands (copying or scanning n objects, allocating
  // n elements) charge it here. The loop checks the budgets every 4096 steps, which heavy steps
  // would stretch to minutes; after about a million units the check comes at the next step.
  void chargeWork(size_t units) {
    work_ += units;
    if (work_ >= kWorkBetweenChecks) {
      work_ = 0;
      nextCheck_ = operations_ + 1;
    }
  }
  // Raised once when a budget runs out; the job then ends.
  bool budgetExhausted() const { return budgetError_.has_value(); }
  // When the time budget runs out (steady_clock's maximum when there is none). The loop checks
  // it between operators; operators whose own work is long, and the renderer, poll it too.
  std::chrono::steady_clock::time_point deadline() const;
  bool pastDeadline() const { return std::chrono::steady_clock::now() > deadline(); }
  // Ends the job with timeout, as the loop does, if the time budget has run out.
  void checkDeadline() {
    if (pastDeadline()) exhaustBudget(ErrorCode::timeout);
  }
  // Ends the job with `code` as the loop does when a budget runs out (the error is recorded and
  // cannot be caught by the program), and unwinds the operator that found it.
  [[noreturn]] void exhaustBudget(ErrorCode code);
  static constexpr std::chrono::steady_clock::time_point kNoDeadline =
      std::chrono::steady_clock::time_point::max();

  // Names used everywhere, interned once.
  struct CommonNames {
    NameId newerror, errorname, command, errorinfo, ostack, estack, dstack, recordstacks, binary;
    NameId mark_open, mark_close, dict_open, dict_close, self;
  } names{};

 private:
  void executeOperator(const Object& op);
  [[noreturn]] void raiseOperandError(const OperatorEntry& e) const;
  void runProcedures(size_t depth);
  void executeName(const Object& name);
  const Object* lookupNameUncached(NameId name) const;
  bool stepFileOrString(Object& top);
  void checkBudgets();
  void handleBudgetExhausted(ErrorCode code);
  void recordErrorSource(const Object& command);

  ObjectStack ostack_, estack_;
  std::vector<Object> dstack_;
  // Name lookups through the dictionary stack, direct-mapped by name: a hit under the current
  // dictionary epoch points at the value where the full lookup found it (values replaced in
  // place stay seen; anything that can move entries or change the stack starts a new epoch).
  struct CachedLookup {
    NameId name = 0;
    uint64_t epoch = UINT64_MAX;
    const Object* value = nullptr;
  };
  static constexpr size_t kLookupCacheSize = 1024;
  mutable std::array<CachedLookup, kLookupCacheSize> lookupCache_{};
  std::vector<OperatorEntry> operators_;
  // What the dispatcher reads on every call, by operator id, packed in 32 bytes: the masks are
  // top first, one bit per Type; bit i of executableOnly asks operand i for the executable flag.
  struct OperatorDispatch {
    OperatorFn fn;
    uint8_t arity = 0;
    bool typed = false;
    uint16_t executableOnly = 0;
    std::array<uint16_t, kMaxTypedOperands> masks{};
  };
  bool operandsMatch(const OperatorDispatch& d) const;
  std::vector<OperatorDispatch> dispatch_;
  std::vector<Object> internalOperators_;
  Object stoppedPush_, runBarrier_;
  std::unordered_map<std::type_index, std::unique_ptr<Extension>> extensions_;
  std::vector<std::type_index> extensionOrder_;
  std::vector<std::pair<const char*, Extension*>> extensionsByName_;  // type_index::name()
  Object command_;
  size_t permanentDicts_ = 3;
  uint64_t operations_ = 0;
  static constexpr uint64_t kStepsBetweenChecks = 4096;
  static constexpr size_t kWorkBetweenChecks = size_t{1} << 20;
  uint64_t nextCheck_ = kStepsBetweenChecks;  // the step at which the budgets are checked next
  size_t work_ = 0;                           // units charged since the last forced check
  std::chrono::steady_clock::time_point start_;
  std::optional<ErrorCode> budgetError_;
};

// A -d or -s command-line switch, defined in systemdict as Ghostscript defines it: -s a string;
// -d true or false a boolean, a number a number, anything else a name.
void defineSwitch(Interpreter& I, const std::string& name, const std::string& value, bool isString);

// A memory budget of `megabytes` in bytes: saturated at SIZE_MAX beyond what size_t holds, and
// for a budget that is not positive (no limit).
size_t memoryLimitBytes(double megabytes);

}  // namespace sinew::interp
