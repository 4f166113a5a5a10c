// Operators that apply to arrays, packed arrays, dictionaries and strings alike (PLRM 8.1:
// length, get, put, getinterval, putinterval, copy) - Ghostscript's zgeneric.c.
#include <algorithm>

#include "interp/dict.h"
#include "interp/interpreter.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

const Object* namedEntry(Interpreter& I, const Object& dict, const char* key) {
  return dictFindName(dict.dict, I.vm.names.intern(key));
}

const Object& requiredEntry(Interpreter& I, const Object& dict, const char* key) {
  const Object* v = namedEntry(I, dict, key);
  if (!v) throwError(ErrorCode::undefined);
  return *v;
}

void checkReadable(const Object& o) {
  if (o.type == Type::Dictionary) {
    if (o.dict->access >= Access::ExecuteOnly) throwError(ErrorCode::invalidaccess);
  } else if (o.access() >= Access::ExecuteOnly) {
    throwError(ErrorCode::invalidaccess);
  }
}

void checkWritable(const Object& o) {
  if (o.type == Type::Dictionary) {
    if (o.dict->access != Access::Unlimited) throwError(ErrorCode::invalidaccess);
  } else if (o.access() != Access::Unlimited || o.type == Type::PackedArray) {
    throwError(ErrorCode::invalidaccess);
  }
}

// Raises invalidaccess when a local composite would be stored into global VM.
void checkStoreVm(const Object& container, const Object& value) {
  if (container.gc->global && isComposite(value.type) && value.gc && !value.gc->global)
    throwError(ErrorCode::invalidaccess);
}

namespace {

int64_t indexOperand(Interpreter& I, size_t i, uint32_t size) {
  int64_t index = I.integerOperand(i);
  if (index < 0 || index >= size) throwError(ErrorCode::rangecheck);
  return index;
}

// array|packedarray|dict|string|name length int
void opLength(Interpreter& I) {
  Object& o = I.operand(0);
  int64_t n;
  switch (o.type) {
    case Type::Array: case Type::PackedArray: case Type::String:
      checkReadable(o);
      n = o.size;
      break;
    case Type::Dictionary:
      checkReadable(o);
      n = o.dict->count;
      break;
    case Type::Name:
      n = static_cast<int64_t>(I.vm.names.text(o.name).size());
      break;
    default:
      throwError(ErrorCode::typecheck);
  }
  o = Object::makeInt(n);
}

// array index get any ; dict key get any ; string index get int
void opGet(Interpreter& I) {
  Object& c = I.operand(1);
  Object result;
  switch (c.type) {
    case Type::Array: case Type::PackedArray:
      checkReadable(c);
      result = arrayData(c)[indexOperand(I, 0, c.size)];
      break;
    case Type::String:
      checkReadable(c);
      result = Object::makeInt(stringData(c)[indexOperand(I, 0, c.size)]);
      break;
    case Type::Dictionary: {
      checkReadable(c);
      const Object* v = dictFind(c.dict, normalizeKey(I.vm, I.operand(0)));
      if (!v) throwError(ErrorCode::undefined);
      result = *v;
      break;
    }
    default:
      throwError(ErrorCode::typecheck);
  }
  I.pop();
  I.operand(0) = result;
}

// array index any put - ; dict key any put - ; string index int put -
void opPut(Interpreter& I) {
  Object& c = I.operand(2);
  Object value = I.operand(0);
  switch (c.type) {
    case Type::Array: {
      int64_t i = indexOperand(I, 1, c.size);
      checkWritable(c);
      checkStoreVm(c, value);
      I.vm.noteChange(c.array);
      arrayData(c)[i] = value;
      break;
    }
    case Type::PackedArray:
      throwError(ErrorCode::invalidaccess);
    case Type::String: {
      int64_t i = indexOperand(I, 1, c.size);
      if (value.type != Type::Integer) throwError(ErrorCode::typecheck);
      checkWritable(c);
      if (value.integer < 0 || value.integer > 255) throwError(ErrorCode::rangecheck);
      stringData(c)[i] = static_cast<uint8_t>(value.integer);
      break;
    }
    case Type::Dictionary: {
      checkWritable(c);
      Object& key = I.operand(1);
      if (key.type == Type::Null) throwError(ErrorCode::typecheck);
      checkStoreVm(c, value);
      dictPut(I.vm, c.dict, normalizeKey(I.vm, key), value);
      break;
    }
    default:
      throwError(ErrorCode::typecheck);
  }
  I.pop(3);
}

// array|packedarray|string index count getinterval subarray|substring
void opGetinterval(Interpreter& I) {
  // In Ghostscript's order: the source's type and access, then the index, then the count.
  Object& c = I.operand(2);
  if (c.type != Type::String && !c.isArrayLike()) throwError(ErrorCode::typecheck);
  checkReadable(c);
  int64_t index = I.integerOperand(1);
  if (index < 0 || index > c.size) throwError(ErrorCode::rangecheck);
  int64_t n = I.integerOperand(0);
  if (n < 0 || n > c.size - index) throwError(ErrorCode::rangecheck);
  Object sub = c;
  sub.offset += static_cast<uint32_t>(index);
  sub.size = static_cast<uint32_t>(n);
  I.pop(2);
  I.operand(0) = sub;
}

// array1 index array2|packedarray2 putinterval - ; string1 index string2 putinterval -
void opPutinterval(Interpreter& I) {
  // With operands missing, Ghostscript looks at the source's type before it counts.
  if (I.count() < 3 && I.operand(0).type != Type::String && !I.operand(0).isArrayLike())
    throwError(ErrorCode::typecheck);
  I.need(3);
  Object& src = I.operand(0);
  int64_t index = I.integerOperand(1);
  Object& dst = I.operand(2);
  // Ghostscript checks the index against the destination before it looks at the source.
  if ((dst.type == Type::String || dst.isArrayLike()) && (index < 0 || index > dst.size))
    throwError(ErrorCode::rangecheck);
  if (dst.type == Type::String) {
    if (src.type != Type::String) throwError(ErrorCode::typecheck);
  } else if (dst.type == Type::Array) {
    if (!src.isArrayLike()) throwError(ErrorCode::typecheck);
  } else if (dst.type == Type::PackedArray) {
    throwError(ErrorCode::invalidaccess);
  } else {
    throwError(ErrorCode::typecheck);
  }
  checkWritable(dst);
  checkReadable(src);
  if (index < 0 || index > dst.size || src.size > dst.size - index) throwError(ErrorCode::rangecheck);
  I.chargeWork(dst.type == Type::String ? src.size / 16 : src.size);
  if (dst.type == Type::String) {
    if (src.size > 0) std::memmove(stringData(dst) + index, stringData(src), src.size);
  } else {
    for (uint32_t i = 0; i < src.size; ++i) checkStoreVm(dst, arrayData(src)[i]);
    I.vm.noteChange(dst.array);
    std::vector<Object> tmp(arrayData(src), arrayData(src) + src.size);  // src may overlap dst
    std::copy(tmp.begin(), tmp.end(), arrayData(dst) + index);
  }
  I.pop(3);
}

// any1..anyn n copy ; array1 array2 copy subarray2 ; dict1 dict2 copy dict2 ; string1 string2 copy substring2
void opCopy(Interpreter& I) {
  Object& top = I.operand(0);
  if (top.type == Type::Integer) {
    copyOperandsForCopy(I);
    return;
  }
  Object& src = I.operand(1);
  Object dst = top;
  switch (dst.type) {
    case Type::String: {
      if (src.type != Type::String) throwError(ErrorCode::typecheck);
      checkReadable(src);
      checkWritable(dst);
      if (src.size > dst.size) throwError(ErrorCode::rangecheck);
      I.chargeWork(src.size / 16);
      if (src.size > 0) std::memmove(stringData(dst), stringData(src), src.size);  // () has no data
      dst.size = src.size;
      break;
    }
    case Type::Array: {
      if (!src.isArrayLike()) throwError(ErrorCode::typecheck);
      checkReadable(src);
      checkWritable(dst);
      if (src.size > dst.size) throwError(ErrorCode::rangecheck);
      for (uint32_t i = 0; i < src.size; ++i) checkStoreVm(dst, arrayData(src)[i]);
      I.vm.noteChange(dst.array);
      std::vector<Object> tmp(arrayData(src), arrayData(src) + src.size);
      I.chargeWork(src.size);
      std::copy(tmp.begin(), tmp.end(), arrayData(dst));
      dst.size = src.size;
      break;
    }
    case Type::Dictionary: {
      if (src.type != Type::Dictionary) throwError(ErrorCode::typecheck);
      checkReadable(src);
      checkWritable(dst);
      for (const auto& e : src.dict->entries) {
        if (!e.live) continue;
        checkStoreVm(dst, e.value);
        dictPut(I.vm, dst.dict, e.key, e.value);
      }
      break;
    }
    default:
      throwError(ErrorCode::typecheck);
  }
  I.pop();
  I.operand(0) = dst;
}

// getinterval and putinterval check access and ranges between their operands' types, so they
// declare no types; putinterval counts its operands itself (see there).
const OperatorDef kGenericOperators[] = {
    {"length", opLength, 1}, {"get", opGet, 2}, {"put", opPut, 3},
    {"getinterval", opGetinterval, 3}, {"putinterval", opPutinterval, 1}, {"copy", opCopy, 1},
};

}  // namespace

void registerGenericOperators(Interpreter& I) { I.registerOperators(kGenericOperators); }

}  // namespace sinew::operators
