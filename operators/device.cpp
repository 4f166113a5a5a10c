// Device setup and output operators (PLRM 8.1 "Device Setup and Output Operators").
#include <algorithm>
#include <cmath>

#include "interp/dict.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"

namespace sinew::operators {

using namespace interp;

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

void emitPage(Interpreter& I) {
  auto& g = G(I);
  ++g.pagesShown;
  if (g.pageSink) g.pageSink(g.page);
}

// - showpage -
void opShowpage(Interpreter& I) {
  auto& g = G(I);
  emitPage(I);
  g.page.items.clear();
  g.resetPage();
  g.initGraphics();
}

// - copypage -
void opCopypage(Interpreter& I) { emitPage(I); }

bool numberPair(const Object* v, double& a, double& b, bool (&integers)[2]) {
  if (!v || !v->isArrayLike() || v->size != 2) return false;
  const Object* e = arrayData(*v);
  if (!e[0].isNumber() || !e[1].isNumber()) return false;
  a = e[0].number();
  b = e[1].number();
  integers[0] = e[0].type == Type::Integer;
  integers[1] = e[1].type == Type::Integer;
  return true;
}

// dict setpagedevice -
void opSetpagedevice(Interpreter& I) {
  Object d = I.dictOperand(0);
  checkReadable(d);
  auto& g = G(I);
  double w, h;
  bool integers[2];
  const Object* size = dictFindName(d.dict, I.vm.names.intern("PageSize"));
  if (size) {
    if (!numberPair(size, w, h, integers)) throwError(ErrorCode::typecheck);
    if (!(w > 0 && h > 0 && w < 1e6 && h < 1e6)) throwError(ErrorCode::rangecheck);
  }
  if (size && !g.fixedMedia) {
    std::copy_n(integers, 2, g.pageSizeIntegers);
    g.device.pageWidthPoints = w;
    g.device.pageHeightPoints = h;
    g.device.widthPixels = g.device.heightPixels = 0;
  }
  const Object* res = dictFindName(d.dict, I.vm.names.intern("HWResolution"));
  if (res) {
    if (!numberPair(res, w, h, integers)) throwError(ErrorCode::typecheck);
    if (!(w > 0 && h > 0 && w <= 10000 && h <= 10000)) throwError(ErrorCode::rangecheck);
    std::copy_n(integers, 2, g.resolutionIntegers);
    g.device.xResolution = w;
    g.device.yResolution = h;
  }
  I.pop();
  // As in PostScript: setpagedevice erases the page and initialises the graphics state.
  g.resetPage();
  g.initGraphics();
}

// [a b], each an integer where it was given as one and still is one.
Object numberArray(Interpreter& I, double a, double b, const bool (&integers)[2]) {
  Object arr = I.vm.newArray(2);
  double values[2] = {a, b};
  for (int i = 0; i < 2; ++i)
    arr.array->elements[i] = integers[i] && values[i] == std::round(values[i])
                                 ? Object::makeInt(static_cast<int64_t>(values[i]))
                                 : Object::makeReal(static_cast<float>(values[i]));
  return arr;
}

// - currentpagedevice dict
void opCurrentpagedevice(Interpreter& I) {
  auto& g = G(I);
  Object d = I.vm.newDict(8);
  auto put = [&](const char* k, const Object& v) { dictPut(I.vm, d.dict, I.vm.name(k), v); };
  put("PageSize", numberArray(I, g.page.widthPixels * 72.0 / g.device.xResolution,
                              g.page.heightPixels * 72.0 / g.device.yResolution, g.pageSizeIntegers));
  put("HWResolution", numberArray(I, g.device.xResolution, g.device.yResolution, g.resolutionIntegers));
  Object size = I.vm.newArray(2);
  size.array->elements[0] = Object::makeInt(g.page.widthPixels);
  size.array->elements[1] = Object::makeInt(g.page.heightPixels);
  put("HWSize", size);
  put("PageCount", Object::makeInt(g.pagesShown));
  put("NumCopies", Object());
  put("Install", [&] { Object p = I.vm.newArray(0); p.setExecutable(true); return p; }());
  put("BeginPage", [&] { Object p = I.vm.newArray(0); p.setExecutable(true); return p; }());
  put("EndPage", [&] { Object p = I.vm.newArray(0); p.setExecutable(true); return p; }());
  I.push(d);
}

// - nulldevice -: painting continues into a page that is never output (as Ghostscript's)
void opNulldevice(Interpreter& I) { G(I).initGraphics(); }

using namespace operand;
const OperatorDef kDeviceOperators[] = {
    {"showpage", opShowpage}, {"copypage", opCopypage}, {"setpagedevice", opSetpagedevice, 1, {Dict}},
    {"currentpagedevice", opCurrentpagedevice}, {"nulldevice", opNulldevice},
};

}  // namespace

void registerDeviceOperators(Interpreter& I) { I.registerOperators(kDeviceOperators); }

}  // namespace sinew::operators
