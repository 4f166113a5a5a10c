// Smooth shadings (PLRM 3rd ed. 4.9.3): the shading and function dictionaries read into
// paint::Shading, shfill, and the shading that a PatternType 2 pattern paints (operators/
// pattern.cpp). Axial and radial shadings (ShadingType 2, 3) in the device colour spaces, with
// exponential and stitching functions (FunctionType 2, 3): what TikZ/pgf and cairo write. The
// other shading and function types raise rangecheck.
#include <cmath>

#include "graphics/path_ops.h"
#include "interp/dict.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "paint/shading.h"

namespace sinew::operators {

using namespace interp;

namespace {

// Stitching functions nest; deeper than this is a malformed (or hostile) dictionary.
constexpr int kMaxFunctionDepth = 8;

std::vector<double> numbers(const Object& a) {
  if (!a.isArrayLike()) throwError(ErrorCode::typecheck);
  checkReadable(a);
  std::vector<double> out;
  out.reserve(a.size);
  for (uint32_t i = 0; i < a.size; ++i) {
    const Object& e = arrayData(a)[i];
    if (!e.isNumber()) throwError(ErrorCode::typecheck);
    double v = e.number();
    if (!std::isfinite(v)) throwError(ErrorCode::rangecheck);
    out.push_back(v);
  }
  return out;
}

std::vector<double> numbersOf(Interpreter& I, const Object& d, const char* key, std::vector<double> absent,
                              size_t size = 0) {
  const Object* v = namedEntry(I, d, key);
  std::vector<double> out = v ? numbers(*v) : std::move(absent);
  if (size && out.size() != size) throwError(ErrorCode::rangecheck);
  return out;
}

paint::ShadingFunction readFunction(Interpreter& I, const Object& d, int depth) {
  if (d.type != Type::Dictionary) throwError(ErrorCode::typecheck);
  checkReadable(d);
  if (depth > kMaxFunctionDepth) throwError(ErrorCode::limitcheck);
  paint::ShadingFunction f;
  const Object& type = requiredEntry(I, d, "FunctionType");
  if (type.type != Type::Integer) throwError(ErrorCode::typecheck);
  requiredEntry(I, d, "Domain");
  std::vector<double> domain = numbersOf(I, d, "Domain", {}, 2);
  f.domain[0] = domain[0], f.domain[1] = domain[1];
  f.range = numbersOf(I, d, "Range", {});
  if (f.range.size() % 2) throwError(ErrorCode::rangecheck);
  if (type.integer == 2) {
    f.type = 2;
    f.c0 = numbersOf(I, d, "C0", {0});
    f.c1 = numbersOf(I, d, "C1", {1});
    if (f.c0.size() != f.c1.size() || f.c0.empty() || f.c0.size() > 4) throwError(ErrorCode::rangecheck);
    const Object& n = requiredEntry(I, d, "N");
    if (!n.isNumber()) throwError(ErrorCode::typecheck);
    f.exponent = n.number();
    if (!std::isfinite(f.exponent)) throwError(ErrorCode::rangecheck);
  } else if (type.integer == 3) {
    f.type = 3;
    const Object& functions = requiredEntry(I, d, "Functions");
    if (!functions.isArrayLike()) throwError(ErrorCode::typecheck);
    if (functions.size == 0) throwError(ErrorCode::rangecheck);
    checkReadable(functions);
    for (uint32_t i = 0; i < functions.size; ++i) f.functions.push_back(readFunction(I, arrayData(functions)[i], depth + 1));
    for (const auto& g : f.functions)
      if (g.outputs() != f.functions.front().outputs()) throwError(ErrorCode::rangecheck);
    f.bounds = numbersOf(I, d, "Bounds", {}, 0);
    f.encode = numbersOf(I, d, "Encode", {}, 0);
    if (f.bounds.size() + 1 != f.functions.size() || f.encode.size() != 2 * f.functions.size())
      throwError(ErrorCode::rangecheck);
  } else {
    throwError(ErrorCode::rangecheck);  // sampled (0) and calculator (4) functions: not yet
  }
  return f;
}

}  // namespace

std::shared_ptr<const paint::Shading> readShading(Interpreter& I, const Object& d) {
  if (d.type != Type::Dictionary) throwError(ErrorCode::typecheck);
  checkReadable(d);
  auto s = std::make_shared<paint::Shading>();
  const Object& type = requiredEntry(I, d, "ShadingType");
  if (type.type != Type::Integer) throwError(ErrorCode::typecheck);
  if (type.integer != 2 && type.integer != 3) throwError(ErrorCode::rangecheck);
  s->type = static_cast<int>(type.integer);
  int components = 0;
  s->space.family = colorSpaceFamily(I, requiredEntry(I, d, "ColorSpace"), components);
  if (s->space.family != paint::ColorSpaceFamily::DeviceGray && s->space.family != paint::ColorSpaceFamily::DeviceRGB &&
      s->space.family != paint::ColorSpaceFamily::DeviceCMYK)
    throwError(ErrorCode::rangecheck);
  s->space.count = components;
  std::vector<double> coords = numbersOf(I, d, "Coords", {}, s->type == 2 ? 4 : 6);
  std::copy(coords.begin(), coords.end(), s->coords);
  std::vector<double> domain = numbersOf(I, d, "Domain", {0, 1}, 2);
  s->domain[0] = domain[0], s->domain[1] = domain[1];
  if (const Object* extend = namedEntry(I, d, "Extend")) {
    if (!extend->isArrayLike()) throwError(ErrorCode::typecheck);
    if (extend->size != 2) throwError(ErrorCode::rangecheck);
    for (int i = 0; i < 2; ++i) {
      const Object& e = arrayData(*extend)[i];
      if (e.type != Type::Boolean) throwError(ErrorCode::typecheck);
      s->extend[i] = e.boolean;
    }
  }
  const Object& function = requiredEntry(I, d, "Function");
  if (function.isArrayLike()) {
    checkReadable(function);
    if (function.size != static_cast<uint32_t>(components)) throwError(ErrorCode::rangecheck);
    for (uint32_t i = 0; i < function.size; ++i) {
      s->functions.push_back(readFunction(I, arrayData(function)[i], 0));
      if (s->functions.back().outputs() != 1) throwError(ErrorCode::rangecheck);
    }
  } else {
    s->functions.push_back(readFunction(I, function, 0));
    if (s->functions.back().outputs() != static_cast<size_t>(components)) throwError(ErrorCode::rangecheck);
  }
  return s;
}

namespace {

// shading shfill -   (paints the shading, in user space, over the whole clip)
void opShfill(Interpreter& I) {
  auto shading = readShading(I, I.dictOperand(0));
  auto& g = graphicsOf(I);
  Path page;
  graphics::appendRect(page, Matrix(), 0, 0, g.page.widthPixels, g.page.heightPixels);
  try {
    paint::paintShading(g, *shading, g.gs.ctm, g.gs, page, graphics::FillRule::NonZero);
  } catch (const paint::PaintLimitExceeded&) {
    throwError(ErrorCode::limitcheck);
  }
  I.pop();
}

const OperatorDef kShadingOperators[] = {
    {"shfill", opShfill, 1, {operand::Dict}},
};

}  // namespace

void registerShadingOperators(Interpreter& I) { I.registerOperators(kShadingOperators); }

}  // namespace sinew::operators
