// Ghostscript's systemdict names beyond the PLRM's that real files use, and the Level 1 and 2
// cache operators: the font cache parameters (sinew's glyph cache sizes itself, so these are
// kept and reported, as gs reports its own), internaldict, arcsin and arccos.
#include <cmath>

#include "interp/dict.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

namespace {

// What the cache operators report, starting from gs's defaults.
struct CacheParams final : Extension {
  int64_t size = 1000000;  // bytes of the font cache (bmax)
  int64_t lower = 1000;    // compress glyphs bigger than this (setcacheparams' lower)
  int64_t upper = 10000;   // cache no glyph bigger than this (blimit)
  Object internal;         // the dictionary internaldict gives
  void markRoots(const std::function<void(const Object&)>& mark) override { mark(internal); }
};

CacheParams& cacheOf(Interpreter& I) { return I.extension<CacheParams>(); }

// - cachestatus bsize bmax msize mmax csize cmax blimit
void opCachestatus(Interpreter& I) {
  const CacheParams& c = cacheOf(I);
  for (int64_t v : {int64_t{0}, c.size, int64_t{0}, int64_t{200}, int64_t{0}, int64_t{5000}, c.upper})
    I.push(Object::makeInt(v));
}

// int setcachelimit -
void opSetcachelimit(Interpreter& I) {
  cacheOf(I).upper = I.integerOperand(0);
  I.pop();
}

// mark size lower upper setcacheparams -   (as gs: the top three integers, fewer allowed)
void opSetcacheparams(Interpreter& I) {
  size_t n = countToMark(I);
  for (size_t i = 0; i < n; ++i) I.integerOperand(i);
  CacheParams& c = cacheOf(I);
  int64_t* fields[] = {&c.upper, &c.lower, &c.size};
  for (size_t i = 0; i < n && i < 3; ++i) *fields[i] = I.operand(i).integer;
  I.pop(n + 1);
}

// - currentcacheparams mark size lower upper
void opCurrentcacheparams(Interpreter& I) {
  const CacheParams& c = cacheOf(I);
  I.push(Object::makeMark());
  for (int64_t v : {c.size, c.lower, c.upper}) I.push(Object::makeInt(v));
}

// int internaldict dict   (Adobe Type 1 Font Format, 5.7: the password is 1183615869)
void opInternaldict(Interpreter& I) {
  const Object& password = I.operand(0);
  if (password.type != Type::Integer || password.integer != 1183615869) throwError(ErrorCode::invalidaccess);
  I.operand(0) = cacheOf(I).internal;
}

// num arcsin degrees ; num arccos degrees   (gs's; outside [-1, 1] an undefinedresult)
template <double (*Inverse)(double)>
void opInverseTrig(Interpreter& I) {
  double x = I.numberOperand(0);
  if (!(x >= -1 && x <= 1)) throwError(ErrorCode::undefinedresult);
  I.operand(0) = realResult(Inverse(x) * 180.0 / M_PI);
}

double asinOf(double x) { return std::asin(x); }
double acosOf(double x) { return std::acos(x); }

using namespace operand;
const OperatorDef kGsSystemdictOperators[] = {
    {"cachestatus", opCachestatus},
    {"setcachelimit", opSetcachelimit, 1, {Integer}},
    {"setcacheparams", opSetcacheparams},
    {"currentcacheparams", opCurrentcacheparams},
    {"internaldict", opInternaldict, 1},
    {"arcsin", opInverseTrig<asinOf>, 1, {Number}},
    {"arccos", opInverseTrig<acosOf>, 1, {Number}},
};

}  // namespace

void registerGsSystemdictOperators(Interpreter& I) {
  auto context = std::make_unique<CacheParams>();
  {
    // In local VM, as gs's: Type 1 fonts' OtherSubrs put procedures there (FlxProc).
    Vm::GlobalScope local(I.vm, false);
    context->internal = I.vm.newDict(16);
  }
  I.addExtension(typeid(CacheParams), std::move(context));
  I.registerOperators(kGsSystemdictOperators);
}

}  // namespace sinew::operators
