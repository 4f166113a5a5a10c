// Type, attribute and conversion operators (PLRM 8.1).
#include <cmath>

#include "interp/dict.h"
#include "interp/format.h"
#include "interp/interpreter.h"
#include "interp/scanner.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

const char* typeName(Type t) {
  switch (t) {
    case Type::Null: return "nulltype";
    case Type::Integer: return "integertype";
    case Type::Real: return "realtype";
    case Type::Boolean: return "booleantype";
    case Type::Name: return "nametype";
    case Type::Operator: return "operatortype";
    case Type::Mark: return "marktype";
    case Type::String: return "stringtype";
    case Type::Array: return "arraytype";
    case Type::PackedArray: return "packedarraytype";
    case Type::Dictionary: return "dicttype";
    case Type::File: return "filetype";
    case Type::Save: return "savetype";
    case Type::GState: return "gstatetype";
    case Type::FontID: return "fonttype";
    case Type::Internal: return "nulltype";
  }
  return "nulltype";
}

// any type name
void opType(Interpreter& I) {
  Object& o = I.operand(0);
  o = I.vm.name(typeName(o.type), true);
}

// any cvlit any
void opCvlit(Interpreter& I) { I.operand(0).setExecutable(false); }

// any cvx any   (an internal operator copied out of the execution stack stays literal:
// rangecheck, as Ghostscript)
void opCvx(Interpreter& I) {
  Object& o = I.operand(0);
  if (I.isInternalOperator(o) && !o.isExecutable()) throwError(ErrorCode::rangecheck);
  o.setExecutable(true);
}

// any xcheck bool
void opXcheck(Interpreter& I) {
  Object& o = I.operand(0);
  o = Object::makeBool(o.isExecutable());
}

bool hasAccess(const Object& o) {
  return o.type == Type::String || o.isArrayLike() || o.type == Type::Dictionary || o.type == Type::File;
}

Access accessOf(const Object& o) { return o.type == Type::Dictionary ? o.dict->access : o.access(); }

void restrictAccess(Interpreter& I, Access a) {
  Object& o = I.operand(0);
  if (!hasAccess(o)) throwError(ErrorCode::typecheck);
  if (o.type == Type::Dictionary) {
    if (a == Access::ExecuteOnly) throwError(ErrorCode::typecheck);
    if (o.dict->access > a) throwError(ErrorCode::invalidaccess);  // access only ever shrinks
    if (o.dict->access < a) {
      I.vm.noteChange(o.dict);
      o.dict->access = a;
    }
  } else if (o.access() > a) {
    throwError(ErrorCode::invalidaccess);
  } else if (o.access() < a) {
    o.setAccess(a);
  }
}

// array|packedarray|file|string executeonly same
void opExecuteonly(Interpreter& I) { restrictAccess(I, Access::ExecuteOnly); }
// array|packedarray|dict|file|string noaccess same
void opNoaccess(Interpreter& I) { restrictAccess(I, Access::None); }
// array|packedarray|dict|file|string readonly same
void opReadonly(Interpreter& I) { restrictAccess(I, Access::ReadOnly); }

// array|packedarray|dict|file|string rcheck bool
void opRcheck(Interpreter& I) {
  Object& o = I.operand(0);
  if (!hasAccess(o)) throwError(ErrorCode::typecheck);
  o = Object::makeBool(accessOf(o) < Access::ExecuteOnly);
}

// array|packedarray|dict|file|string wcheck bool
void opWcheck(Interpreter& I) {
  Object& o = I.operand(0);
  if (!hasAccess(o)) throwError(ErrorCode::typecheck);
  o = Object::makeBool(accessOf(o) == Access::Unlimited && o.type != Type::PackedArray);
}

// Parses a string holding one number (surrounding white space allowed).
Object numberFromString(const Object& s) {
  checkReadable(s);
  std::string_view text = stringView(s);
  size_t b = 0, e = text.size();
  while (b < e && isPsWhitespace(static_cast<unsigned char>(text[b]))) ++b;
  while (e > b && isPsWhitespace(static_cast<unsigned char>(text[e - 1]))) --e;
  Object n;
  if (!parseNumber(text.substr(b, e - b), n)) throwError(ErrorCode::typecheck);
  return n;
}

// num|string cvi int
void opCvi(Interpreter& I) {
  Object& o = I.operand(0);
  Object n = o.type == Type::String ? numberFromString(o) : o;
  if (n.type == Type::Integer) {
    o = n;
  } else if (n.type == Type::Real) {
    double t = std::trunc(n.real);
    if (!(t >= -9223372036854775808.0 && t < 9223372036854775808.0)) throwError(ErrorCode::rangecheck);
    o = Object::makeInt(static_cast<int64_t>(t));
  } else {
    throwError(ErrorCode::typecheck);
  }
}

// num|string cvr real
void opCvr(Interpreter& I) {
  Object& o = I.operand(0);
  Object n = o.type == Type::String ? numberFromString(o) : o;
  if (!n.isNumber()) throwError(ErrorCode::typecheck);
  o = Object::makeReal(static_cast<float>(n.number()));
}

// string cvn name
void opCvn(Interpreter& I) {
  Object& s = I.stringOperand(0);
  checkReadable(s);
  bool exec = s.isExecutable();
  s = Object::makeName(I.vm.names.intern(stringView(s)), exec);
}

void storeText(Interpreter& I, Object& dest, const std::string& text) {
  checkWritable(dest);
  if (text.size() > dest.size) throwError(ErrorCode::rangecheck);
  std::memcpy(stringData(dest), text.data(), text.size());
  dest.size = static_cast<uint32_t>(text.size());
}

// any string cvs substring
void opCvs(Interpreter& I) {
  Object dest = I.stringOperand(0);
  Object& o = I.operand(1);
  if (o.type == Type::String) checkReadable(o);
  storeText(I, dest, cvsText(I, o));
  I.pop();
  I.operand(0) = dest;
}

// num radix string cvrs substring
void opCvrs(Interpreter& I) {
  int64_t radix = I.integerOperand(1);  // the radix first, as Ghostscript
  if (radix < 2 || radix > 36) throwError(ErrorCode::rangecheck);
  Object dest = I.stringOperand(0);
  // Ghostscript reports a value that is not a number as out of range, not as the wrong type.
  if (!I.operand(2).isNumber()) throwError(ErrorCode::rangecheck);
  double value = I.numberOperand(2);
  Object& num = I.operand(2);
  std::string text;
  if (radix == 10) {
    text = cvsText(I, num);
  } else {
    uint64_t v;
    if (num.type == Type::Integer) {
      v = static_cast<uint64_t>(num.integer);
    } else {
      double t = std::trunc(value);
      if (!(t >= -9223372036854775808.0 && t < 9223372036854775808.0)) throwError(ErrorCode::rangecheck);
      v = static_cast<uint64_t>(static_cast<int64_t>(t));
    }
    do {
      int d = static_cast<int>(v % radix);
      text.insert(text.begin(), static_cast<char>(d < 10 ? '0' + d : 'A' + d - 10));
      v /= radix;
    } while (v);
  }
  storeText(I, dest, text);
  I.pop(2);
  I.operand(0) = dest;
}

using namespace operand;
// cvrs looks at its radix (type and range), then its string, before it counts its number.
const OperatorDef kTypeOperators[] = {
    {"type", opType, 1},    {"cvlit", opCvlit, 1},   {"cvx", opCvx, 1},   {"xcheck", opXcheck, 1},
    {"executeonly", opExecuteonly, 1}, {"noaccess", opNoaccess, 1}, {"readonly", opReadonly, 1},
    {"rcheck", opRcheck, 1}, {"wcheck", opWcheck, 1},
    {"cvi", opCvi, 1, {Number | String}}, {"cvr", opCvr, 1, {Number | String}},
    {"cvn", opCvn, 1, {String}}, {"cvs", opCvs, 2, {Any, String}},
    {"cvrs", opCvrs, 2, {Integer, Any}, CountFirst},
};

}  // namespace

void registerTypeOperators(Interpreter& I) { I.registerOperators(kTypeOperators); }

}  // namespace sinew::operators
