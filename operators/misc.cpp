// Miscellaneous operators (PLRM 8.1 "Miscellaneous Operators").
#include <string>
#include <algorithm>
#include <chrono>
#include <ctime>

#include "interp/dict.h"
#include "interp/interpreter.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

// proc bind proc: replaces executable names bound to operators by the operators, in nested
// procedures too (iteratively, so deep nesting costs no C++ stack).
void opBind(Interpreter& I) {
  Object proc = I.operand(0);
  if (!proc.isArrayLike()) throwError(ErrorCode::typecheck);
  std::vector<Object> work{proc};
  std::vector<ArrayStore*> seen;
  while (!work.empty()) {
    Object p = work.back();
    work.pop_back();
    if (std::find(seen.begin(), seen.end(), p.array) != seen.end()) continue;
    seen.push_back(p.array);
    if (seen.size() > 100000) break;
    bool writable = p.access() == Access::Unlimited || p.type == Type::PackedArray;
    for (uint32_t i = 0; i < p.size; ++i) {
      Object& e = arrayData(p)[i];
      if (e.type == Type::Name && e.isExecutable()) {
        const Object* v = I.lookupName(e.name);
        if (v && v->type == Type::Operator && writable) {
          I.vm.noteChange(p.array);
          arrayData(p)[i] = *v;
        }
      } else if (e.isProcedure() && e.access() != Access::None) {
        work.push_back(e);
      }
    }
  }
}

// - version string
void opVersion(Interpreter& I) { I.push(I.vm.newString("3010")); }
// - product string
void opProduct(Interpreter& I) { I.push(I.vm.newString("sinew")); }
// - revision int
void opRevision(Interpreter& I) { I.push(Object::makeInt(100)); }
// - serialnumber int
void opSerialnumber(Interpreter& I) { I.push(Object::makeInt(0)); }
// - languagelevel int
void opLanguagelevel(Interpreter& I) { I.push(Object::makeInt(3)); }

// - realtime int (milliseconds)
void opRealtime(Interpreter& I) {
  auto now = std::chrono::steady_clock::now().time_since_epoch();
  I.push(Object::makeInt(std::chrono::duration_cast<std::chrono::milliseconds>(now).count()));
}

// - usertime int (milliseconds of processor time)
void opUsertime(Interpreter& I) {
  I.push(Object::makeInt(static_cast<int64_t>(std::clock() * 1000.0 / CLOCKS_PER_SEC)));
}

// - null null is a value in systemdict; these accept settings that have no effect here.
void opPopOne(Interpreter& I) { I.pop(); }

// ---- User objects (PLRM 3.7.6): the array UserObjects in userdict, indexed by small integers.

constexpr int64_t kMaxUserObjectIndex = 65535;

Object* userObjects(Interpreter& I) {
  return dictFind(I.userdict.dict, I.vm.name("UserObjects"));
}

// index any defineuserobject -
void opDefineuserobject(Interpreter& I) {
  int64_t index = I.integerOperand(1);
  if (index < 0) throwError(ErrorCode::rangecheck);
  if (index > kMaxUserObjectIndex) throwError(ErrorCode::limitcheck);
  Object value = I.operand(0);
  Object* existing = userObjects(I);
  Object table;
  if (existing && existing->type == Type::Array && existing->size > index) {
    table = *existing;
  } else {
    // Grow (geometrically, so defining objects one by one stays linear) into a new local array.
    size_t oldSize = existing && existing->type == Type::Array ? existing->size : 0;
    size_t size = std::max<size_t>({static_cast<size_t>(index) + 1, oldSize * 2, 10});
    Vm::GlobalScope local(I.vm, false);
    table = I.vm.newArray(size);
    if (oldSize) std::copy(arrayData(*existing), arrayData(*existing) + oldSize, arrayData(table));
    dictPut(I.vm, I.userdict.dict, I.vm.name("UserObjects"), table);
  }
  checkStoreVm(table, value);
  I.vm.noteChange(table.array);
  arrayData(table)[index] = value;
  I.pop(2);
}

// The user object at the index operand: undefined without a table, rangecheck outside it.
Object& userObject(Interpreter& I) {
  int64_t index = I.integerOperand(0);
  Object* table = userObjects(I);
  if (!table || table->type != Type::Array) throwError(ErrorCode::undefined);
  if (index < 0 || index >= table->size) throwError(ErrorCode::rangecheck);
  I.vm.noteChange(table->array);
  return arrayData(*table)[index];
}

// index execuserobject -
void opExecuseruserobject(Interpreter& I) {
  Object value = userObject(I);
  I.pop();
  I.execute(value);
}

// index undefineuserobject -
void opUndefineuserobject(Interpreter& I) {
  userObject(I) = Object::makeNull();
  I.pop();
}

// ---- User names (PLRM 3.14.3): the names binary tokens and sequences refer to by index.

constexpr int64_t kMaxUserNameIndex = 65535;

// index name defineusername -
void opDefineusername(Interpreter& I) {
  int64_t index = I.integerOperand(1);
  if (index < 0 || index > kMaxUserNameIndex) throwError(ErrorCode::rangecheck);
  NameId name = I.operand(0).name;
  if (I.userNames.size() <= static_cast<size_t>(index)) I.userNames.resize(index + 1);
  I.userNames[index] = name;
  I.pop(2);
}

// ---- User parameters: the interpreter's stack limits.

// - currentuserparams dict
void opCurrentuserparams(Interpreter& I) {
  Object d = I.vm.newDict(4);
  auto put = [&](const char* key, size_t v) {
    dictPut(I.vm, d.dict, I.vm.name(key), Object::makeInt(static_cast<int64_t>(v)));
  };
  put("MaxOpStack", I.budgets.maxOperandStack);
  put("MaxExecStack", I.budgets.maxExecStack);
  put("MaxDictStack", I.budgets.maxDictStack);
  I.push(d);
}

// dict setuserparams -   a limit may be lowered (not below what is in use), never raised past the
// budget sinew was started with; unknown keys are ignored, as PLRM allows.
void opSetuserparams(Interpreter& I) {
  Object d = I.dictOperand(0);
  checkReadable(d);
  auto apply = [&](const char* key, size_t& limit, size_t inUse) {
    const Object* v = dictFindName(d.dict, I.vm.names.intern(key));
    if (!v) return;
    if (v->type != Type::Integer) throwError(ErrorCode::typecheck);
    if (v->integer < 1) throwError(ErrorCode::rangecheck);
    limit = std::clamp(static_cast<size_t>(v->integer), std::min(limit, inUse + 1), limit);
  };
  I.pop();
  apply("MaxOpStack", I.budgets.maxOperandStack, I.count());
  apply("MaxExecStack", I.budgets.maxExecStack, I.execStack().size());
  apply("MaxDictStack", I.budgets.maxDictStack, I.dictStack().size());
}

// ---- System parameters (PLRM C.3): what a program may read; there are no caches to size.

// - currentsystemparams dict
void opCurrentsystemparams(Interpreter& I) {
  Object d = I.vm.newDict(16);
  auto put = [&](const char* key, Object v) { dictPut(I.vm, d.dict, I.vm.name(key), v); };
  put("ByteOrder", Object::makeBool(true));  // little-endian, as on the machines sinew runs on
  put("RealFormat", I.vm.newString("IEEE"));
  put("Revision", Object::makeInt(100));
  put("BuildTime", Object::makeInt(0));
  put("PrinterName", I.vm.newString("sinew"));
  for (const char* cache : {"FontCache", "FormCache", "PatternCache", "UPathCache", "OutlineCache",
                            "ScreenStorage", "DisplayList", "SourceList"}) {
    put(("Max" + std::string(cache)).c_str(), Object::makeInt(0));
    put(("Cur" + std::string(cache)).c_str(), Object::makeInt(0));
  }
  I.push(d);
}

// dict setsystemparams -   nothing can be changed from a document: the dictionary is checked
// and its entries ignored (PLRM lets an interpreter ignore parameters it does not have).
void opSetsystemparams(Interpreter& I) {
  checkReadable(I.dictOperand(0));
  I.pop();
}

using namespace operand;
const OperatorDef kMiscOperators[] = {
    {"defineuserobject", opDefineuserobject, 2, {Integer, Any}},
    {"execuserobject", opExecuseruserobject, 1, {Integer}},
    {"undefineuserobject", opUndefineuserobject, 1, {Integer}},
    {"defineusername", opDefineusername, 2, {Integer, Name}},
    {"currentuserparams", opCurrentuserparams}, {"setuserparams", opSetuserparams, 1, {Dict}},
    {"currentsystemparams", opCurrentsystemparams}, {"setsystemparams", opSetsystemparams, 1, {Dict}},
    {"bind", opBind, 1},      {"version", opVersion},       {"product", opProduct},
    {"revision", opRevision}, {"serialnumber", opSerialnumber}, {"languagelevel", opLanguagelevel},
    {"realtime", opRealtime}, {"usertime", opUsertime},     {"echo", opPopOne, 1, {Boolean}},
};

}  // namespace

void registerMiscOperators(Interpreter& I) {
  I.registerOperators(kMiscOperators);
  dictPut(I.vm, I.systemdict.dict, I.vm.name("null"), Object());
  // Used by many programs although no standard defines it; Ghostscript puts it in userdict.
  dictPut(I.vm, I.userdict.dict, I.vm.name("=string"), I.vm.newString(256));
}

}  // namespace sinew::operators
