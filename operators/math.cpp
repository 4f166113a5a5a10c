// Arithmetic and math (PLRM 8.1 "Arithmetic and Math Operators"). Reals are single precision,
// computed in double and rounded once, as Ghostscript does; integer results that overflow 64 bits
// become reals.
#include <cmath>
#include <utility>

#include "interp/interpreter.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

Object realResult(double v) {
  if (!std::isfinite(v)) throwError(ErrorCode::undefinedresult);
  float f = static_cast<float>(v);
  if (!std::isfinite(f)) throwError(ErrorCode::undefinedresult);
  return Object::makeReal(f);
}

Object integerOrReal(long double exact) {
  if (exact >= -9223372036854775808.0L && exact < 9223372036854775808.0L)
    return Object::makeInt(static_cast<int64_t>(exact));
  return realResult(static_cast<double>(exact));
}

namespace {

void replaceTwo(Interpreter& I, const Object& result) {
  I.pop();
  I.signatureOperand(0) = result;
}

// The integer result of `a op b`, or the real one when either is real or the integer overflows.
template <bool (*IntegerOp)(int64_t, int64_t, int64_t*), double (*RealOp)(double, double)>
void arithmeticOp(Interpreter& I) {
  Object& a = I.signatureOperand(1);
  const Object& b = I.signatureOperand(0);
  int64_t r;
  if (a.type == Type::Integer && b.type == Type::Integer && !IntegerOp(a.integer, b.integer, &r)) {
    a = Object::makeInt(r);
  } else {
    a = realResult(RealOp(a.number(), b.number()));
  }
  I.pop();
}
bool addOverflows(int64_t a, int64_t b, int64_t* r) { return __builtin_add_overflow(a, b, r); }
bool subOverflows(int64_t a, int64_t b, int64_t* r) { return __builtin_sub_overflow(a, b, r); }
bool mulOverflows(int64_t a, int64_t b, int64_t* r) { return __builtin_mul_overflow(a, b, r); }
double addReals(double a, double b) { return a + b; }
double subReals(double a, double b) { return a - b; }
double mulReals(double a, double b) { return a * b; }

// num1 num2 add sum
constexpr auto opAdd = arithmeticOp<addOverflows, addReals>;
// num1 num2 sub difference
constexpr auto opSub = arithmeticOp<subOverflows, subReals>;
// num1 num2 mul product
constexpr auto opMul = arithmeticOp<mulOverflows, mulReals>;

// Every operator here declares its operands (the table at the end): none checks them again.

// num1 num2 div quotient
void opDiv(Interpreter& I) {
  double d = I.signatureOperand(0).number();
  if (d == 0) throwError(ErrorCode::undefinedresult);
  replaceTwo(I, realResult(I.signatureOperand(1).number() / d));
}

// int1 int2 idiv quotient
void opIdiv(Interpreter& I) {
  int64_t b = I.signatureOperand(0).integer, a = I.signatureOperand(1).integer;
  if (b == 0 || (a == INT64_MIN && b == -1)) throwError(ErrorCode::undefinedresult);
  replaceTwo(I, Object::makeInt(a / b));
}

// int1 int2 mod remainder
void opMod(Interpreter& I) {
  int64_t b = I.signatureOperand(0).integer, a = I.signatureOperand(1).integer;
  if (b == 0) throwError(ErrorCode::undefinedresult);
  replaceTwo(I, Object::makeInt(b == -1 ? 0 : a % b));
}

// num1 abs num2
void opAbs(Interpreter& I) {
  Object& a = I.signatureOperand(0);
  if (a.type == Type::Integer) a = integerOrReal(std::fabs(static_cast<long double>(a.integer)));
  else if (a.type == Type::Real) a.real = std::fabs(a.real);
  else throwError(ErrorCode::typecheck);
}

// num1 neg num2
void opNeg(Interpreter& I) {
  Object& a = I.signatureOperand(0);
  if (a.type == Type::Integer) a = integerOrReal(-static_cast<long double>(a.integer));
  else if (a.type == Type::Real) a.real = -a.real;
  else throwError(ErrorCode::typecheck);
}

template <double (*F)(double)>
void roundingOp(Interpreter& I) {
  Object& a = I.signatureOperand(0);
  if (a.type == Type::Real) a.real = static_cast<float>(F(a.real));
  else if (a.type != Type::Integer) throwError(ErrorCode::typecheck);
}

double roundHalfUp(double v) { return std::floor(v + 0.5); }
double ceilingOf(double v) { return std::ceil(v); }
double floorOf(double v) { return std::floor(v); }
double truncateOf(double v) { return std::trunc(v); }

// num sqrt real
void opSqrt(Interpreter& I) {
  double v = I.signatureOperand(0).number();
  if (v < 0) throwError(ErrorCode::rangecheck);
  I.signatureOperand(0) = realResult(std::sqrt(v));
}

// num den atan angle
void opAtan(Interpreter& I) {
  double den = I.signatureOperand(0).number(), num = I.signatureOperand(1).number();
  if (num == 0 && den == 0) throwError(ErrorCode::undefinedresult);
  double deg = std::atan2(num, den) * 180.0 / M_PI;
  if (deg < 0) deg += 360.0;
  replaceTwo(I, realResult(deg));
}

// Sine and cosine of angles in degrees, exact at multiples of 90 as PostScript users expect.
double degreesSin(double deg) {
  double r = std::fmod(deg, 360.0);
  if (r == 0 || r == 180 || r == -180) return 0;
  if (r == 90 || r == -270) return 1;
  if (r == 270 || r == -90) return -1;
  return std::sin(deg * M_PI / 180.0);
}
double degreesCos(double deg) { return degreesSin(deg + 90.0); }

// angle cos real
void opCos(Interpreter& I) {
  Object& angle = I.signatureOperand(0);
  angle = realResult(degreesCos(angle.number()));
}
// angle sin real
void opSin(Interpreter& I) {
  Object& angle = I.signatureOperand(0);
  angle = realResult(degreesSin(angle.number()));
}

// base exponent exp real
void opExp(Interpreter& I) {
  double e = I.signatureOperand(0).number(), b = I.signatureOperand(1).number();
  if (b < 0 && e != std::floor(e)) throwError(ErrorCode::undefinedresult);
  if (b == 0 && e < 0) throwError(ErrorCode::undefinedresult);
  replaceTwo(I, realResult(std::pow(b, e)));
}

// num ln real
void opLn(Interpreter& I) {
  double v = I.signatureOperand(0).number();
  if (v <= 0) throwError(ErrorCode::rangecheck);
  I.signatureOperand(0) = realResult(std::log(v));
}

// num log real
void opLog(Interpreter& I) {
  double v = I.signatureOperand(0).number();
  if (v <= 0) throwError(ErrorCode::rangecheck);
  I.signatureOperand(0) = realResult(std::log10(v));
}

// The Park-Miller generator Ghostscript uses, so rand sequences match.


// - rand int
void opRand(Interpreter& I) {
  int64_t s = I.randomState;
  s = 16807 * (s % 127773) - 2836 * (s / 127773);
  if (s <= 0) s += 0x7fffffff;
  I.randomState = s;
  I.push(Object::makeInt(s));
}

// int srand -
void opSrand(Interpreter& I) {
  int64_t s = I.signatureOperand(0).integer;
  s = static_cast<int32_t>(s);  // Ghostscript takes the seed as a 32-bit integer
  if (s < 1) s = -(s % 0x7ffffffe) + 1;
  else if (s > 0x7ffffffe) s = 0x7ffffffe;
  I.randomState = s;
  I.pop();
}

// - rrand int
void opRrand(Interpreter& I) { I.push(Object::makeInt(I.randomState)); }

// num1 num2 .max num ; num1 num2 .min num   (Ghostscript extensions). Of two equal numbers
// max keeps the upper one and min the lower one, as gs does (2 2.0 max is 2.0, 2 2.0 min is 2).
void opMax(Interpreter& I) {
  Object& a = I.signatureOperand(1);
  Object& b = I.signatureOperand(0);
  replaceTwo(I, a.number() > b.number() ? a : b);
}
void opMin(Interpreter& I) {
  Object& a = I.signatureOperand(1);
  Object& b = I.signatureOperand(0);
  replaceTwo(I, a.number() <= b.number() ? a : b);
}

using namespace operand;
const OperatorDef kMathOperators[] = {
    {"add", opAdd, 2, {Number, Number}},     {"sub", opSub, 2, {Number, Number}},
    {"mul", opMul, 2, {Number, Number}},     {"div", opDiv, 2, {Number, Number}},
    {"idiv", opIdiv, 2, {Integer, Integer}}, {"mod", opMod, 2, {Integer, Integer}},
    {"abs", opAbs, 1, {Number}},             {"neg", opNeg, 1, {Number}},
    {"ceiling", roundingOp<ceilingOf>, 1, {Number}}, {"floor", roundingOp<floorOf>, 1, {Number}},
    {"round", roundingOp<roundHalfUp>, 1, {Number}}, {"truncate", roundingOp<truncateOf>, 1, {Number}},
    {"sqrt", opSqrt, 1, {Number}},           {"atan", opAtan, 2, {Number, Number}},
    {"cos", opCos, 1, {Number}},             {"sin", opSin, 1, {Number}},
    {"exp", opExp, 2, {Number, Number}},     {"ln", opLn, 1, {Number}},
    {"log", opLog, 1, {Number}},
    {"rand", opRand},   {"srand", opSrand, 1, {Integer}}, {"rrand", opRrand},
    {".max", opMax, 2, {Number, Number}, CountFirst},    {".min", opMin, 2, {Number, Number}, CountFirst},
};

}  // namespace

void registerMathOperators(Interpreter& I) {
  I.registerOperators(kMathOperators);
  // gs's min and max are read-only global procedures around the operators, { .min }: real files
  // use them, and their errors name --.min--.
  Vm::GlobalScope global(I.vm, true);
  for (auto [name, op] : {std::pair{"min", ".min"}, std::pair{"max", ".max"}}) {
    Object proc = I.vm.newArray(1);
    proc.array->elements[0] = I.operatorObject(op);
    proc.setExecutable(true);
    proc.setAccess(Access::ReadOnly);
    dictPut(I.vm, I.systemdict.dict, I.vm.name(name), proc);
  }
}

}  // namespace sinew::operators
