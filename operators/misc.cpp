// Miscellaneous operators (PLRM 8.1 "Miscellaneous Operators").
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
void opPopOne(Interpreter& I) { I.need(1); I.pop(); }

const OperatorDef kMiscOperators[] = {
    {"bind", opBind},         {"version", opVersion},       {"product", opProduct},
    {"revision", opRevision}, {"serialnumber", opSerialnumber}, {"languagelevel", opLanguagelevel},
    {"realtime", opRealtime}, {"usertime", opUsertime},     {"echo", opPopOne},
};

}  // namespace

void registerMiscOperators(Interpreter& I) {
  I.registerOperators(kMiscOperators);
  dictPut(I.vm, I.systemdict.dict, I.vm.name("null"), Object());
  // Ghostscript's scratch string for = and friends, which programs use too (waterfal.ps).
  dictPut(I.vm, I.userdict.dict, I.vm.name("=string"), I.vm.newString(256));
}

}  // namespace sinew::operators
