// Dictionary operators (PLRM 8.1 "Dictionary Operators").
#include <algorithm>

#include "interp/dict.h"
#include "interp/interpreter.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

// int dict dict
void opDict(Interpreter& I) {
  int64_t n = I.integerOperand(0);
  if (n < 0) throwError(ErrorCode::rangecheck);
  if (n > 10000000) throwError(ErrorCode::limitcheck);
  I.operand(0) = I.vm.newDict(static_cast<size_t>(n));
}

// mark key1 value1 ... keyn valuen >> dict
void opDictClose(Interpreter& I) {
  auto& s = I.operandStack();
  size_t n = 0;
  for (size_t i = s.size(); i-- > 0; ++n)
    if (s[i].type == Type::Mark) break;
  if (n == s.size()) throwError(ErrorCode::unmatchedmark);
  if (n % 2) throwError(ErrorCode::rangecheck);
  for (size_t i = s.size() - n; i < s.size(); i += 2)
    if (s[i].type == Type::Null) throwError(ErrorCode::typecheck);
  Object d = I.vm.newDict(n / 2);
  for (size_t i = s.size() - n; i < s.size(); i += 2) {
    checkStoreVm(d, s[i + 1]);
    dictPut(I.vm, d.dict, normalizeKey(I.vm, s[i]), s[i + 1]);
  }
  I.pop(n);
  I.operand(0) = d;
}

// dict maxlength int
void opMaxlength(Interpreter& I) {
  Object& d = I.dictOperand(0);
  checkReadable(d);
  d = Object::makeInt(d.dict->maxLength);
}

// dict begin -
void opBegin(Interpreter& I) {
  Object d = I.dictOperand(0);
  checkReadable(d);
  I.beginDict(d);
  I.pop();
}

// - end -
void opEnd(Interpreter& I) { I.endDict(); }

// key value def -
void opDef(Interpreter& I) {
  I.define(I.operand(1), I.operand(0));
  I.pop(2);
}

// key load value
void opLoad(Interpreter& I) {
  Object& key = I.operand(0);
  const Object* v = I.lookup(key);
  if (!v) throwError(ErrorCode::undefined);
  key = *v;
}

// key value store -
void opStore(Interpreter& I) {
  Object key = I.operand(1), value = I.operand(0);
  if (key.type == Type::Null) throwError(ErrorCode::typecheck);
  DictStore* d = I.whereDefined(key);
  if (!d) {
    I.define(key, value);
  } else {
    if (d->access != Access::Unlimited) throwError(ErrorCode::invalidaccess);
    if (d->global && isComposite(value.type) && value.gc && !value.gc->global)
      throwError(ErrorCode::invalidaccess);
    dictPut(I.vm, d, normalizeKey(I.vm, key), value);
  }
  I.pop(2);
}

// dict key known bool
void opKnown(Interpreter& I) {
  Object& d = I.dictOperand(1);
  checkReadable(d);
  if (I.operand(0).type == Type::Null) throwError(ErrorCode::typecheck);  // after the access, as gs
  bool found = dictFind(d.dict, normalizeKey(I.vm, I.operand(0))) != nullptr;
  I.pop();
  I.operand(0) = Object::makeBool(found);
}

// key where dict true | false
void opWhere(Interpreter& I) {
  Object key = I.operand(0);
  Object k = normalizeKey(I.vm, key);
  auto& ds = I.dictStack();
  for (auto it = ds.rbegin(); it != ds.rend(); ++it) {
    if (dictFind(it->dict, k)) {
      I.operand(0) = *it;
      I.push(Object::makeBool(true));
      return;
    }
  }
  I.operand(0) = Object::makeBool(false);
}

// dict key undef -
void opUndef(Interpreter& I) {
  Object& d = I.dictOperand(1);
  checkWritable(d);
  if (I.operand(0).type == Type::Null) throwError(ErrorCode::typecheck);
  dictRemove(I.vm, d.dict, normalizeKey(I.vm, I.operand(0)));
  I.pop(2);
}

// - currentdict dict
void opCurrentdict(Interpreter& I) { I.push(I.dictStack().back()); }

// - countdictstack int
void opCountdictstack(Interpreter& I) { I.push(Object::makeInt(static_cast<int64_t>(I.dictStack().size()))); }

// array dictstack subarray
void opDictstack(Interpreter& I) {
  Object a = I.operandOfType(0, Type::Array);
  checkWritable(a);
  auto& ds = I.dictStack();
  if (a.size < ds.size()) throwError(ErrorCode::rangecheck);
  I.vm.noteChange(a.array);
  std::copy(ds.begin(), ds.end(), arrayData(a));
  a.size = static_cast<uint32_t>(ds.size());
  I.operand(0) = a;
}

// - cleardictstack -
void opCleardictstack(Interpreter& I) { I.clearDictStack(); }

using namespace operand;
const OperatorDef kDictOperators[] = {
    {"dict", opDict, 1, {Integer}}, {">>", opDictClose}, {"maxlength", opMaxlength, 1, {Dict}},
    {"begin", opBegin, 1, {Dict}},  {"end", opEnd},      {"def", opDef, 2},
    {"load", opLoad, 1, {Key}},            {"store", opStore, 2}, {"known", opKnown, 2, {Dict, Any}},
    {"where", opWhere, 1, {Key}},          {"undef", opUndef, 2, {Dict, Any}}, {"currentdict", opCurrentdict},
    {"countdictstack", opCountdictstack}, {"dictstack", opDictstack, 1},
    {"cleardictstack", opCleardictstack},
};

}  // namespace

void registerDictOperators(Interpreter& I) {
  I.registerOperators(kDictOperators);
  dictPut(I.vm, I.systemdict.dict, I.vm.name("<<"), *dictFindName(I.systemdict.dict, I.vm.names.intern("mark")));
}

}  // namespace sinew::operators
