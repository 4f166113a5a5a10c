// Smooth shadings (PLRM 3rd ed. 4.9.3): the shading dictionaries of ShadingType 1-7 read into
// paint::Shading (their functions by operators/function_reader.cpp, mesh data decoded by
// paint/mesh_decode.cpp), shfill, and the shading that a PatternType 2 pattern paints
// (operators/pattern.cpp). Shadings are in the device colour spaces (others raise rangecheck).
#include <algorithm>
#include <cmath>

#include "graphics/path_ops.h"
#include "interp/dict.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/function_reader.h"
#include "paint/mesh_decode.h"
#include "paint/shading.h"

namespace sinew::operators {

using namespace interp;

namespace {

// The most bytes a mesh's or a sampled function's file data source is read for.
constexpr size_t kMaxDataSourceBytes = size_t{1} << 26;
// The most triangles (types 4, 5) or patches (6, 7) one mesh shading is read with.
constexpr size_t kMaxMeshElements = size_t{1} << 20;

// /Function: one function of `components` outputs, or an array of `components` functions of one
// output; each of `inputs` inputs.
std::vector<paint::Function> readShadingFunctions(Interpreter& I, const Object& function, int components,
                                                  size_t inputs) {
  std::vector<paint::Function> out;
  if (function.isArrayLike()) {
    checkReadable(function);
    if (function.size != static_cast<uint32_t>(components)) throwError(ErrorCode::rangecheck);
    for (uint32_t i = 0; i < function.size; ++i) {
      out.push_back(readFunction(I, arrayData(function)[i], 0));
      if (out.back().outputs() != 1) throwError(ErrorCode::rangecheck);
    }
  } else {
    out.push_back(readFunction(I, function, 0));
    if (out.back().outputs() != static_cast<size_t>(components)) throwError(ErrorCode::rangecheck);
  }
  for (const auto& f : out)
    if (f.inputs() != inputs) throwError(ErrorCode::rangecheck);
  return out;
}

// Types 2 and 3: Coords, Domain, Extend and the function of t.
void readAxialOrRadial(Interpreter& I, const Object& d, paint::Shading& s) {
  std::vector<double> coords = numbersOf(I, d, "Coords", {}, s.type == 2 ? 4 : 6);
  std::copy(coords.begin(), coords.end(), s.coords);
  std::vector<double> domain = numbersOf(I, d, "Domain", {0, 1}, 2);
  s.domain[0] = domain[0], s.domain[1] = domain[1];
  if (const Object* extend = namedEntry(I, d, "Extend")) {
    if (!extend->isArrayLike()) throwError(ErrorCode::typecheck);
    if (extend->size != 2) throwError(ErrorCode::rangecheck);
    for (int i = 0; i < 2; ++i) {
      const Object& e = arrayData(*extend)[i];
      if (e.type != Type::Boolean) throwError(ErrorCode::typecheck);
      s.extend[i] = e.boolean;
    }
  }
  s.functions = readShadingFunctions(I, requiredEntry(I, d, "Function"), s.space.count, 1);
}

// Type 1: the (x, y) Domain, the Matrix to shading space and the function of (x, y).
void readFunctionBased(Interpreter& I, const Object& d, paint::Shading& s) {
  std::vector<double> domain = numbersOf(I, d, "Domain", {0, 1, 0, 1}, 4);
  std::copy(domain.begin(), domain.end(), s.functionDomain);
  std::vector<double> m = numbersOf(I, d, "Matrix", {1, 0, 0, 1, 0, 0}, 6);
  s.matrix = {m[0], m[1], m[2], m[3], m[4], m[5]};
  s.functions = readShadingFunctions(I, requiredEntry(I, d, "Function"), s.space.count, 2);
}

int bitsEntry(Interpreter& I, const Object& d, const char* key, std::initializer_list<int> allowed) {
  const Object& v = requiredEntry(I, d, key);
  if (v.type != Type::Integer) throwError(ErrorCode::typecheck);
  for (int a : allowed)
    if (v.integer == a) return a;
  throwError(ErrorCode::rangecheck);
}

// Types 4-7: the optional function of t, and the vertices from DataSource.
void readMesh(Interpreter& I, const Object& d, paint::Shading& s) {
  if (const Object* function = namedEntry(I, d, "Function"))
    s.functions = readShadingFunctions(I, *function, s.space.count, 1);
  int verticesPerRow = 0;
  if (s.type == 5) {
    const Object& v = requiredEntry(I, d, "VerticesPerRow");
    if (v.type != Type::Integer) throwError(ErrorCode::typecheck);
    if (v.integer < 2 || v.integer > INT32_MAX) throwError(ErrorCode::rangecheck);
    verticesPerRow = static_cast<int>(v.integer);
  }
  paint::MeshSource source;
  const Object& data = requiredEntry(I, d, "DataSource");
  if (data.isArrayLike()) {
    source.numbers = numbers(data);
  } else {
    source.packed = true;
    source.bitsPerCoordinate = bitsEntry(I, d, "BitsPerCoordinate", {1, 2, 4, 8, 12, 16, 24, 32});
    source.bitsPerComponent = bitsEntry(I, d, "BitsPerComponent", {1, 2, 4, 8, 12, 16});
    if (s.type != 5) source.bitsPerFlag = bitsEntry(I, d, "BitsPerFlag", {2, 4, 8});
    source.decode = numbersOf(I, d, "Decode", {}, 4 + 2 * static_cast<size_t>(s.vertexValues()));
    source.bytes = dataSourceBytes(data, kMaxDataSourceBytes);
  }
  // Data that makes no whole triangle or patch: gs's rangecheck (when painting on a device).
  switch (paint::decodeMesh(s, source, verticesPerRow, kMaxMeshElements)) {
    case paint::MeshDecodeResult::Complete: break;
    case paint::MeshDecodeResult::LeftOver: throwError(ErrorCode::rangecheck);
    case paint::MeshDecodeResult::TooMany: throwError(ErrorCode::limitcheck);
  }
}

}  // namespace

std::shared_ptr<const paint::Shading> readShading(Interpreter& I, const Object& d) {
  if (d.type != Type::Dictionary) throwError(ErrorCode::typecheck);
  checkReadable(d);
  auto s = std::make_shared<paint::Shading>();
  const Object& type = requiredEntry(I, d, "ShadingType");
  if (type.type != Type::Integer) throwError(ErrorCode::typecheck);
  if (type.integer < 1 || type.integer > 7) throwError(ErrorCode::rangecheck);
  s->type = static_cast<int>(type.integer);
  int components = 0;
  s->space.family = colorSpaceFamily(I, requiredEntry(I, d, "ColorSpace"), components);
  if (s->space.family != paint::ColorSpaceFamily::DeviceGray && s->space.family != paint::ColorSpaceFamily::DeviceRGB &&
      s->space.family != paint::ColorSpaceFamily::DeviceCMYK)
    throwError(ErrorCode::rangecheck);
  s->space.count = components;
  if (const Object* background = namedEntry(I, d, "Background")) {
    std::vector<double> values = numbers(*background);
    if (values.size() != static_cast<size_t>(components)) throwError(ErrorCode::rangecheck);
    paint::PaintColor c = s->space;
    for (int i = 0; i < components; ++i) c.components[i] = static_cast<float>(values[i]);
    s->hasBackground = true;
    s->background = paint::toDeviceRgb(c);
  }
  if (namedEntry(I, d, "BBox")) {
    std::vector<double> box = numbersOf(I, d, "BBox", {}, 4);
    s->hasBBox = true;
    s->bbox[0] = std::min(box[0], box[2]), s->bbox[1] = std::min(box[1], box[3]);
    s->bbox[2] = std::max(box[0], box[2]), s->bbox[3] = std::max(box[1], box[3]);
  }
  if (s->type == 1) readFunctionBased(I, d, *s);
  else if (s->type <= 3) readAxialOrRadial(I, d, *s);
  else readMesh(I, d, *s);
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
