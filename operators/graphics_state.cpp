// Graphics state operators (PLRM 8.1 "Graphics State Operators", device-independent and
// device-dependent), and the GraphicsContext that holds the state and the page.
#include "operators/graphics_state.h"

#include <algorithm>
#include <cmath>

#include "interp/dict.h"
#include "operators/internal.h"
#include "operators/operators.h"

namespace sinew::operators {

using namespace interp;

// ---- GraphicsContext ---------------------------------------------------------------------------

GraphicsContext::GraphicsContext(Interpreter& I)
    : PagePainter([this](size_t bytes) { vm_.checkBudget(bytes); }), vm_(I.vm) {
  gs.colorSpace = I.vm.name("DeviceGray");
  resetPage();
  initGraphics();
}

GraphicsContext& graphicsOf(Interpreter& I) { return I.extension<GraphicsContext>(); }

void GraphicsContext::initGraphics() { gs.initGraphics(defaultMatrix()); }

void GraphicsContext::checkRoomToSave() const {
  size_t saved = paint::pathBytes(gs.path);
  for (const GState& s : stack) saved += paint::pathBytes(s.path);
  checkMemory(saved);
}

void GraphicsContext::fillPath(const Path& devicePath, graphics::FillRule rule) {
  try {
    PagePainter::fillPath(gs, devicePath, rule);
  } catch (const paint::PaintLimitExceeded&) {
    throwError(ErrorCode::limitcheck);
  }
}

void GraphicsContext::fillStrokeOutline(const Path& outline, const Path& strokedPath, const Matrix& ctm) {
  try {
    PagePainter::fillStrokeOutline(gs, outline, strokedPath, ctm);
  } catch (const paint::PaintLimitExceeded&) {
    throwError(ErrorCode::limitcheck);
  }
}

void GraphicsContext::fillPathWithColor(const Path& devicePath, graphics::FillRule rule, Color color) {
  PagePainter::fillPathWithColor(gs.clip, devicePath, rule, color);
}

namespace {

void markState(const GState& s, const std::function<void(const Object&)>& mark) {
  for (const Object* o : {&s.colorSpace, &s.pattern, &s.font, &s.skeletalStroke, &s.skeletalWidth, &s.transfer,
                          &s.screenProc, &s.halftone, &s.blackGeneration, &s.undercolorRemoval, &s.dashPattern})
    mark(*o);
}

}  // namespace

void GStateStore::forEachReference(const std::function<void(const Object&)>& visit) const {
  markState(state, visit);
}

void GraphicsContext::returnToSavedState(size_t depth, PaintCapture* previousCapture,
                                         CharpathCollector* previousCharpath) {
  while (stack.size() > depth + 1) stack.pop_back();
  if (stack.size() == depth + 1) {
    gs = std::move(stack.back());
    stack.pop_back();
  }
  capture = previousCapture;
  charpath = previousCharpath;
}

void GraphicsContext::markRoots(const std::function<void(const Object&)>& mark) {
  markState(gs, mark);
  for (const GState& s : stack) markState(s, mark);
}

void GraphicsContext::onSave(SaveStore* save) {
  stack.push_back(gs);
  stack.back().savedBy = save;
}

void GraphicsContext::onRestore(SaveStore* save) {
  // restore does an implicit grestoreall back to the state save made (entries of inner saves,
  // which restore also undoes, are popped on the way).
  while (!stack.empty()) {
    bool isTarget = stack.back().savedBy == save;
    GState s = std::move(stack.back());
    stack.pop_back();
    if (isTarget) {
      gs = std::move(s);
      gs.savedBy = nullptr;
      return;
    }
  }
}

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

void setPaint(Interpreter& I, ColorSpaceFamily family, const char* spaceName, int n) {
  float v[4];
  for (int i = 0; i < n; ++i) v[i] = static_cast<float>(I.numberOperand(n - 1 - i));
  auto& g = G(I);
  g.gs.color.family = family;
  g.gs.color.count = n;
  for (int i = 0; i < n; ++i) g.gs.color.components[i] = std::clamp(v[i], 0.0f, 1.0f);
  g.gs.colorSpace = I.vm.name(spaceName);
  g.gs.setDeviceColorFromPaint();
  I.pop(n);
}

Object realObject(double v) { return Object::makeReal(static_cast<float>(v)); }

// ---- gsave family ----

// - gsave -
void opGsave(Interpreter& I) {
  auto& g = G(I);
  if (g.stack.size() >= 10000) throwError(ErrorCode::limitcheck);
  g.checkRoomToSave();
  g.stack.push_back(g.gs);
  g.stack.back().savedBy = nullptr;
  g.gs.savedClips.clear();  // cliprestore does not reach past a gsave (PLRM clipsave)
}

// - grestore -
void opGrestore(Interpreter& I) {
  auto& g = G(I);
  if (g.stack.empty()) return;
  if (g.stack.back().savedBy) {
    g.gs = g.stack.back();  // a save's entry is copied, not popped
    g.gs.savedBy = nullptr;
    return;
  }
  g.gs = std::move(g.stack.back());
  g.stack.pop_back();
}

// - grestoreall -
void opGrestoreall(Interpreter& I) {
  auto& g = G(I);
  while (!g.stack.empty() && !g.stack.back().savedBy) {
    g.gs = std::move(g.stack.back());
    g.stack.pop_back();
  }
  if (!g.stack.empty()) {
    g.gs = g.stack.back();
    g.gs.savedBy = nullptr;
  }
}

// - initgraphics -
void opInitgraphics(Interpreter& I) { G(I).initGraphics(); }

}  // namespace

Object newGStateObject(Interpreter& I, const GState& s) {
  auto* store = I.vm.newExternal<GStateStore>();
  store->state = s;
  store->state.savedBy = nullptr;
  Object o;
  o.type = Type::GState;
  o.external = store;
  return o;
}

namespace {

// - gstate gstate
void opGstate(Interpreter& I) { I.push(newGStateObject(I, G(I).gs)); }

// gstate currentgstate gstate
void opCurrentgstate(Interpreter& I) {
  Object& o = I.operandOfType(0, Type::GState);
  static_cast<GStateStore*>(o.external)->state = G(I).gs;
}

// gstate setgstate -
void opSetgstate(Interpreter& I) {
  Object& o = I.operandOfType(0, Type::GState);
  G(I).gs = static_cast<GStateStore*>(o.external)->state;
  I.pop();
}

// ---- line parameters ----

// num setlinewidth -
void opSetlinewidth(Interpreter& I) {
  G(I).gs.stroke.lineWidth = std::fabs(I.numberOperand(0));
  I.pop();
}
void opCurrentlinewidth(Interpreter& I) { I.push(realObject(G(I).gs.stroke.lineWidth)); }

// int setlinecap -
void opSetlinecap(Interpreter& I) {
  int64_t v = I.integerOperand(0);
  if (v < 0 || v > 2) throwError(ErrorCode::rangecheck);
  G(I).gs.stroke.cap = static_cast<graphics::LineCap>(v);
  I.pop();
}
void opCurrentlinecap(Interpreter& I) { I.push(Object::makeInt(static_cast<int>(G(I).gs.stroke.cap))); }

// int setlinejoin -
void opSetlinejoin(Interpreter& I) {
  int64_t v = I.integerOperand(0);
  if (v < 0 || v > 2) throwError(ErrorCode::rangecheck);
  G(I).gs.stroke.join = static_cast<graphics::LineJoin>(v);
  I.pop();
}
void opCurrentlinejoin(Interpreter& I) { I.push(Object::makeInt(static_cast<int>(G(I).gs.stroke.join))); }

// num setmiterlimit -
void opSetmiterlimit(Interpreter& I) {
  double v = I.numberOperand(0);
  if (v < 1) throwError(ErrorCode::rangecheck);
  G(I).gs.stroke.miterLimit = v;
  I.pop();
}
void opCurrentmiterlimit(Interpreter& I) { I.push(realObject(G(I).gs.stroke.miterLimit)); }

// array offset setdash -
void opSetdash(Interpreter& I) {
  double offset = I.numberOperand(0);
  Object a = I.arrayOperand(1);
  checkReadable(a);
  std::vector<double> lengths;
  bool allZero = true;
  for (uint32_t i = 0; i < a.size; ++i) {
    const Object& e = arrayData(a)[i];
    if (!e.isNumber()) throwError(ErrorCode::typecheck);
    if (e.number() < 0) throwError(ErrorCode::rangecheck);
    if (e.number() != 0) allZero = false;
    lengths.push_back(e.number());
  }
  if (!lengths.empty() && allZero) throwError(ErrorCode::rangecheck);
  auto& g = G(I);
  g.gs.stroke.dashArray = std::move(lengths);
  g.gs.dashPattern = a;
  g.gs.stroke.dashOffset = offset;
  I.pop(2);
}

// - currentdash array offset
// The array setdash was given while it still says what the dash is (initgraphics and the
// like reset the lengths only), else a new array of reals.
void opCurrentdash(Interpreter& I) {
  auto& s = G(I).gs.stroke;
  const Object& given = G(I).gs.dashPattern;
  bool current = given.isArrayLike() && given.size == s.dashArray.size();
  for (size_t i = 0; current && i < s.dashArray.size(); ++i)
    current = arrayData(given)[i].isNumber() && arrayData(given)[i].number() == s.dashArray[i];
  Object a = given;
  if (!current) {
    a = I.vm.newArray(s.dashArray.size());
    for (size_t i = 0; i < s.dashArray.size(); ++i) a.array->elements[i] = realObject(s.dashArray[i]);
  }
  I.push(a);
  I.push(realObject(s.dashOffset));
}

// num setflat -
void opSetflat(Interpreter& I) {
  G(I).gs.flatness = std::clamp(I.numberOperand(0), 0.2, 100.0);
  I.pop();
}
void opCurrentflat(Interpreter& I) { I.push(realObject(G(I).gs.flatness)); }

// bool setstrokeadjust -
void opSetstrokeadjust(Interpreter& I) {
  G(I).gs.stroke.strokeAdjust = I.booleanOperand(0);
  I.pop();
}
void opCurrentstrokeadjust(Interpreter& I) { I.push(Object::makeBool(G(I).gs.stroke.strokeAdjust)); }

// ---- colour ----

void opSetgray(Interpreter& I) { setPaint(I, ColorSpaceFamily::DeviceGray, "DeviceGray", 1); }
void opSetrgbcolor(Interpreter& I) { setPaint(I, ColorSpaceFamily::DeviceRGB, "DeviceRGB", 3); }
void opSetcmykcolor(Interpreter& I) { setPaint(I, ColorSpaceFamily::DeviceCMYK, "DeviceCMYK", 4); }

// hue saturation brightness sethsbcolor -
void opSethsbcolor(Interpreter& I) {
  double h = I.numberOperand(2), s = I.numberOperand(1), b = I.numberOperand(0);
  auto& g = G(I);
  g.gs.color.family = ColorSpaceFamily::DeviceRGB;
  g.gs.color.count = 3;
  paint::hsbToRgb(h, s, b, g.gs.color.components);
  g.gs.colorSpace = I.vm.name("DeviceRGB");
  g.gs.setDeviceColorFromPaint();
  I.pop(3);
}

// (Indexed, Separation and DeviceN colours report the colour they convert to, as gs)
void opCurrentgray(Interpreter& I) {
  auto& gs = G(I).gs;
  I.push(realObject(paint::reportedGray(gs.reportedColor(), gs.deviceColor)));
}

void opCurrentrgbcolor(Interpreter& I) {
  const PaintColor& color = G(I).gs.reportedColor();
  if (color.family == ColorSpaceFamily::DeviceRGB) {
    for (int i = 0; i < 3; ++i) I.push(realObject(color.components[i]));
    return;
  }
  if (color.family == ColorSpaceFamily::DeviceGray) {
    for (int i = 0; i < 3; ++i) I.push(realObject(color.components[0]));
    return;
  }
  Color c = paint::reportedRgb(color, G(I).gs.deviceColor);
  I.push(realObject(c.r));
  I.push(realObject(c.g));
  I.push(realObject(c.b));
}

void opCurrenthsbcolor(Interpreter& I) {
  auto& gs = G(I).gs;
  Color c = paint::reportedRgb(gs.reportedColor(), gs.deviceColor);
  double hsb[3];
  paint::rgbToHsb(c.r, c.g, c.b, hsb);
  for (double v : hsb) I.push(realObject(v));
}

void opCurrentcmykcolor(Interpreter& I) {
  auto& gs = G(I).gs;
  float cmyk[4];
  paint::reportedCmyk(gs.reportedColor(), gs.deviceColor, cmyk);
  for (float v : cmyk) I.push(realObject(v));
}

}  // namespace

// Number of components and family of a colour space operand (name or array). For a Pattern
// space, the components are those of its underlying space (0 without one).
ColorSpaceFamily colorSpaceFamily(Interpreter& I, const Object& space, int& components) {
  Object name = space;
  if (space.isArrayLike()) {
    if (space.size == 0) throwError(ErrorCode::rangecheck);
    name = arrayData(space)[0];
  }
  if (name.type != Type::Name) throwError(ErrorCode::typecheck);
  std::string_view n = I.vm.names.text(name.name);
  components = 1;
  if (n == "DeviceGray" || n == "CalGray" || n == "G") return ColorSpaceFamily::DeviceGray;
  if (n == "DeviceRGB" || n == "CalRGB" || n == "RGB") { components = 3; return ColorSpaceFamily::DeviceRGB; }
  if (n == "DeviceCMYK" || n == "CMYK") { components = 4; return ColorSpaceFamily::DeviceCMYK; }
  if (n == "Indexed" || n == "I") return ColorSpaceFamily::Indexed;
  if (n == "Separation" || n == "DeviceN") return ColorSpaceFamily::Separation;
  if (n == "Pattern") {
    components = 0;
    if (space.isArrayLike() && space.size > 1) {
      const Object& base = arrayData(space)[1];
      if (base.type != Type::Name && !base.isArrayLike()) throwError(ErrorCode::typecheck);
      if (colorSpaceFamily(I, base, components) == ColorSpaceFamily::Pattern) throwError(ErrorCode::rangecheck);
    }
    return ColorSpaceFamily::Pattern;
  }
  if (n == "CIEBasedABC" || n == "Lab") { components = 3; return ColorSpaceFamily::DeviceRGB; }
  if (n == "CIEBasedA") return ColorSpaceFamily::DeviceGray;
  if (n == "ICCBased" && space.isArrayLike() && space.size > 1) {
    const Object& stream = arrayData(space)[1];
    if (stream.type == Type::Dictionary) {
      const Object* nv = dictFindName(stream.dict, I.vm.names.intern("N"));
      if (nv && nv->type == Type::Integer) {
        components = static_cast<int>(nv->integer);
        return components == 4 ? ColorSpaceFamily::DeviceCMYK
               : components == 3 ? ColorSpaceFamily::DeviceRGB : ColorSpaceFamily::DeviceGray;
      }
    }
  }
  throwError(ErrorCode::undefined);
}

namespace {

// An Indexed space's hival (0 when it has none).
int indexedHival(const Object& space) {
  if (!space.isArrayLike() || space.size < 3) return 0;
  const Object& hival = arrayData(space)[2];
  return hival.type == Type::Integer ? static_cast<int>(std::clamp<int64_t>(hival.integer, 0, INT32_MAX)) : 0;
}

}  // namespace

paint::IndexedLookup indexedLookup(Interpreter& I, const Object& space) {
  if (!space.isArrayLike() || space.size < 4) throwError(ErrorCode::rangecheck);
  paint::IndexedLookup lookup;
  lookup.baseFamily = colorSpaceFamily(I, arrayData(space)[1], lookup.baseComponents);
  const Object& hival = arrayData(space)[2];
  const Object& table = arrayData(space)[3];
  if (hival.type != Type::Integer || table.type != Type::String) throwError(ErrorCode::typecheck);
  if (hival.integer < 0 ||
      table.size < static_cast<uint64_t>(hival.integer + 1) * lookup.baseComponents)
    throwError(ErrorCode::rangecheck);  // as gs
  lookup.hival = indexedHival(space);
  lookup.table = {stringData(table), table.size};
  return lookup;
}

Object colorProcedure(const Object& space, ColorSpaceFamily family) {
  if (!space.isArrayLike()) return Object();
  const Object* e = arrayData(space);
  if (family == ColorSpaceFamily::Separation) {
    if (space.size < 4) throwError(ErrorCode::rangecheck);
    if (!e[3].isProcedure()) throwError(ErrorCode::typecheck);
    return e[3];
  }
  if (family == ColorSpaceFamily::Indexed && space.size >= 4 && e[3].isProcedure()) return e[3];
  return Object();
}

Color popProcedureColor(Interpreter& I, const Object& space, bool indexed) {
  return paint::toDeviceRgb(popProcedureResult(I, space, indexed));
}

PaintColor popProcedureResult(Interpreter& I, const Object& space, bool indexed) {
  if (!space.isArrayLike() || space.size < 3) throwError(ErrorCode::rangecheck);
  int m;
  ColorSpaceFamily target = colorSpaceFamily(I, arrayData(space)[indexed ? 1 : 2], m);
  if (target == ColorSpaceFamily::Indexed || target == ColorSpaceFamily::Separation ||
      target == ColorSpaceFamily::Pattern)
    throwError(ErrorCode::rangecheck);
  PaintColor converted;
  converted.family = target;
  converted.count = m;
  for (int i = 0; i < m; ++i) converted.components[i] = static_cast<float>(I.numberOperand(m - 1 - i));
  I.pop(m);
  return converted;
}

int indexedIndex(const Object& space, double value) {
  paint::IndexedLookup lookup;
  lookup.hival = indexedHival(space);
  return lookup.indexOf(value);
}

namespace {

// Separation and DeviceN colours, and Indexed colours whose lookup is a procedure, come from a
// PostScript procedure. It runs on the execution stack with the components as operands;
// %color_converted then takes its results in the alternate (or base) space.

// The number of components of a Separation (1) or DeviceN (one per colorant name) space.
int separationComponents(const Object& space) {
  if (!space.isArrayLike() || space.size < 2) return 1;
  const Object& names = arrayData(space)[1];
  if (!names.isArrayLike()) return 1;  // Separation: a single colorant name
  if (names.size < 1) throwError(ErrorCode::rangecheck);
  // PaintColor holds four components; DeviceN pages with more colorants are beyond this device.
  if (names.size > 4) throwError(ErrorCode::limitcheck);
  return static_cast<int>(names.size);
}

// (an Indexed lookup procedure gets its index as an integer)
void startColorProcedure(Interpreter& I, const Object& proc, const float* components, int n, bool index = false) {
  for (int i = 0; i < n; ++i)
    I.push(index ? Object::makeInt(static_cast<int64_t>(components[i])) : realObject(components[i]));
  I.pushExec(internalOp(I, InternalOp::ColorConverted));
  I.pushExec(proc);
}

// bool %initial_color_done -   (the exec stack holds the operand count to return to)
void opInitialColorDone(Interpreter& I) {
  auto& es = I.execStack();
  if (es.empty() || es.back().type != Type::Integer) throwError(ErrorCode::invalidaccess);  // out of place
  bool failed = I.booleanOperand(0);
  I.pop();
  size_t depth = static_cast<size_t>(es.back().integer);
  es.pop_back();
  if (!failed) return;
  if (I.count() > depth) I.pop(I.count() - depth);
  G(I).gs.deviceColor = {0, 0, 0};
  G(I).gs.alternateColor = PaintColor();
}

// alt1 ... altm %color_converted -   (the procedure's results become the device colour)
void opColorConverted(Interpreter& I) {
  auto& g = G(I);
  g.gs.alternateColor = popProcedureResult(I, g.gs.colorSpace, g.gs.color.family == ColorSpaceFamily::Indexed);
  g.gs.deviceColor = paint::toDeviceRgb(g.gs.alternateColor);
}

// array|name setcolorspace -
void opSetcolorspace(Interpreter& I) {
  Object space = I.operand(0);
  int n;
  ColorSpaceFamily family = colorSpaceFamily(I, space, n);
  auto& g = G(I);
  Object tintProc = colorProcedure(space, family);
  if (family == ColorSpaceFamily::Separation) n = separationComponents(space);
  g.gs.colorSpace = space;
  g.gs.pattern = Object();
  g.gs.tilePattern.reset();
  g.gs.color = PaintColor();
  g.gs.color.family = family;
  g.gs.color.count = n;
  if (family == ColorSpaceFamily::DeviceCMYK) g.gs.color.components[3] = 1;  // initial: black
  if (family == ColorSpaceFamily::Separation)
    for (int i = 0; i < n; ++i) g.gs.color.components[i] = 1;  // initial: full tint
  g.gs.setDeviceColorFromPaint();
  g.gs.alternateColor = PaintColor();
  if (family == ColorSpaceFamily::Indexed && tintProc.type == Type::Null) {
    paint::IndexedLookup lookup = indexedLookup(I, space);
    g.gs.alternateColor = lookup.entry(lookup.indexOf(0));
    g.gs.deviceColor = paint::toDeviceRgb(g.gs.alternateColor);
  }
  I.pop();
  if (tintProc.type != Type::Null) {
    // The initial colour's procedure runs as if under stopped: a procedure that fails here
    // leaves black and a clean operand stack, and the error shows when the page sets a colour.
    I.pushExec(Object::makeInt(static_cast<int64_t>(I.count())));
    I.pushExec(internalOp(I, InternalOp::InitialColorDone));
    I.pushExec(I.stoppedPushOperator());
    startColorProcedure(I, tintProc, g.gs.color.components, n, family == ColorSpaceFamily::Indexed);
  }
}

void opCurrentcolorspace(Interpreter& I) {
  Object space = G(I).gs.colorSpace;
  if (!space.isArrayLike()) {
    Object a = I.vm.newArray(1);
    a.array->elements[0] = space;
    space = a;
  }
  I.push(space);
}

// comp1 ... compn setcolor -
void opSetcolor(Interpreter& I) {
  auto& g = G(I);
  int n = g.gs.color.family == ColorSpaceFamily::Indexed ? 1 : g.gs.color.count;
  if (g.gs.color.family == ColorSpaceFamily::Pattern) {
    setPatternColor(I);
    return;
  }
  float v[4];
  for (int i = 0; i < n; ++i) v[i] = static_cast<float>(I.numberOperand(n - 1 - i));
  I.pop(n);
  if (Object proc = colorProcedure(g.gs.colorSpace, g.gs.color.family); proc.type != Type::Null) {
    for (int i = 0; i < n; ++i) g.gs.color.components[i] = v[i];
    if (g.gs.color.family == ColorSpaceFamily::Indexed)
      v[0] = static_cast<float>(indexedIndex(g.gs.colorSpace, v[0]));
    startColorProcedure(I, proc, v, n, g.gs.color.family == ColorSpaceFamily::Indexed);
    return;
  }
  if (g.gs.color.family == ColorSpaceFamily::Indexed) {
    paint::IndexedLookup lookup = indexedLookup(I, g.gs.colorSpace);
    g.gs.alternateColor = lookup.entry(lookup.indexOf(v[0]));
    g.gs.deviceColor = paint::toDeviceRgb(g.gs.alternateColor);
    g.gs.color.components[0] = v[0];
    return;
  }
  for (int i = 0; i < n; ++i) g.gs.color.components[i] = v[i];
  g.gs.setDeviceColorFromPaint();
}

void opCurrentcolor(Interpreter& I) {
  auto& g = G(I);
  if (g.gs.color.family == ColorSpaceFamily::Pattern) {
    pushPatternColor(I);
    return;
  }
  if (g.gs.color.family == ColorSpaceFamily::Indexed) {  // the index, rounded into range, as gs
    I.push(Object::makeInt(indexedIndex(g.gs.colorSpace, g.gs.color.components[0])));
    return;
  }
  for (int i = 0; i < g.gs.color.count; ++i) I.push(realObject(g.gs.color.components[i]));
}

// ---- custom colours: Adobe TN 5044's pseudo-operators, as Ghostscript defines them ----

// c m y k key findcmykcustomcolor array ; r g b key findrgbcustomcolor array
// (the operands in an array, unchecked, as gs: `5 array astore`)
template <int N>
void opFindCustomColor(Interpreter& I) {
  Object color = I.vm.newArray(N);
  for (int i = 0; i < N; ++i) color.array->elements[i] = I.operand(N - 1 - i);
  I.pop(N);
  I.push(color);
}

// The tint transform of a custom colour: { dup c mul exch dup m mul exch ... k mul }.
Object customTintTransform(Interpreter& I, const Object& color, uint32_t components) {
  Object dup = I.operatorObject("dup"), mul = I.operatorObject("mul"), exch = I.operatorObject("exch");
  std::vector<Object> body;
  for (uint32_t i = 0; i < components; ++i) {
    bool last = i + 1 == components;
    if (!last) body.push_back(dup);
    body.push_back(arrayData(color)[i]);
    body.push_back(mul);
    if (!last) body.push_back(exch);
  }
  Object proc = I.vm.newArray(body.size());
  std::copy(body.begin(), body.end(), proc.array->elements.begin());
  proc.setExecutable(true);
  return proc;
}

// customcolor tint setcustomcolor -   (customcolor from findcmykcustomcolor or
// findrgbcustomcolor: a Separation space named by its key with a DeviceCMYK or DeviceRGB
// alternate, then the tint, clamped to 0..1, as its colour; a null tint sets nothing)
void opSetcustomcolor(Interpreter& I) {
  Object tint = I.operand(0);
  if (tint.type == Type::Null) {
    I.pop(2);
    return;
  }
  if (!tint.isNumber()) throwError(ErrorCode::typecheck);
  if (tint.number() > 1) tint = Object::makeInt(1);
  if (tint.number() < 0) tint = Object::makeInt(0);
  Object color = I.operand(1);
  if (!color.isArrayLike() || (color.size != 4 && color.size != 5)) throwError(ErrorCode::typecheck);
  uint32_t components = color.size - 1;
  for (uint32_t i = 0; i < components; ++i) {
    const Object& c = arrayData(color)[i];
    if (!c.isNumber()) throwError(ErrorCode::typecheck);
    if (!(c.number() >= 0 && c.number() <= 1)) throwError(ErrorCode::rangecheck);
  }
  const Object& key = arrayData(color)[components];
  if (key.type != Type::String) throwError(ErrorCode::typecheck);
  Object space = I.vm.newArray(4);
  space.array->elements[0] = I.vm.name("Separation");
  space.array->elements[1] = key;
  space.array->elements[2] = I.vm.name(components == 4 ? "DeviceCMYK" : "DeviceRGB");
  space.array->elements[3] = customTintTransform(I, color, components);
  I.pop(2);
  // space setcolorspace tint setcolor, on the execution stack (setcolorspace may run the
  // tint transform for the initial colour first).
  I.push(space);
  I.pushExec(I.operatorObject("setcolor"));
  I.pushExec(tint);
  I.pushExec(I.operatorObject("setcolorspace"));
}

// ---- device-dependent parameters: accepted, no effect on continuous-tone output ----

// proc settransfer -
void opSettransfer(Interpreter& I) {
  I.procOperand(0);
  G(I).gs.transfer = I.operand(0);
  I.pop();
}
void opCurrenttransfer(Interpreter& I) {
  Object t = G(I).gs.transfer;
  if (t.type == Type::Null) { t = I.vm.newArray(0); t.setExecutable(true); }
  I.push(t);
}

// redproc greenproc blueproc grayproc setcolortransfer -
void opSetcolortransfer(Interpreter& I) {
  for (int i = 0; i < 4; ++i) I.procOperand(i);
  G(I).gs.transfer = I.operand(0);
  I.pop(4);
}
void opCurrentcolortransfer(Interpreter& I) {
  for (int i = 0; i < 4; ++i) opCurrenttransfer(I);
}

// frequency angle proc setscreen -
void opSetscreen(Interpreter& I) {
  double angle = I.numberOperand(1), freq = I.numberOperand(2);
  auto& g = G(I);
  g.gs.screenProc = I.operand(0);
  g.gs.screenAngle = angle;
  g.gs.screenFrequency = freq;
  I.pop(3);
}
void opCurrentscreen(Interpreter& I) {
  auto& g = G(I);
  I.push(realObject(g.gs.screenFrequency));
  I.push(realObject(g.gs.screenAngle));
  Object p = g.gs.screenProc;
  if (p.type == Type::Null) { p = I.vm.newArray(0); p.setExecutable(true); }
  I.push(p);
}

// 12 numbers setcolorscreen -
void opSetcolorscreen(Interpreter& I) {
  G(I).gs.screenProc = I.operand(0);
  I.pop(12);
}

// dict sethalftone -
void opSethalftone(Interpreter& I) {
  I.dictOperand(0);
  G(I).gs.halftone = I.operand(0);
  I.pop();
}
void opCurrenthalftone(Interpreter& I) {
  Object h = G(I).gs.halftone;
  if (h.type == Type::Null) h = I.vm.newDict(4);
  I.push(h);
}

// proc setblackgeneration - ; proc setundercolorremoval -
void opSetblackgeneration(Interpreter& I) { I.procOperand(0); G(I).gs.blackGeneration = I.operand(0); I.pop(); }
void opCurrentblackgeneration(Interpreter& I) {
  Object p = G(I).gs.blackGeneration;
  if (p.type == Type::Null) { p = I.vm.newArray(0); p.setExecutable(true); }
  I.push(p);
}
void opSetundercolorremoval(Interpreter& I) { I.procOperand(0); G(I).gs.undercolorRemoval = I.operand(0); I.pop(); }
void opCurrentundercolorremoval(Interpreter& I) {
  Object p = G(I).gs.undercolorRemoval;
  if (p.type == Type::Null) { p = I.vm.newArray(0); p.setExecutable(true); }
  I.push(p);
}

// bool setoverprint -
void opSetoverprint(Interpreter& I) { G(I).gs.overprint = I.booleanOperand(0); I.pop(); }
void opCurrentoverprint(Interpreter& I) { I.push(Object::makeBool(G(I).gs.overprint)); }

// num setsmoothness -  /  - currentsmoothness num  (Level 3, kept; sinew draws no shadings by it)
void opSetsmoothness(Interpreter& I) {
  G(I).gs.smoothness = std::clamp(I.numberOperand(0), 0.0, 1.0);
  I.pop();
}
void opCurrentsmoothness(Interpreter& I) { I.push(realObject(G(I).gs.smoothness)); }

// - clipsave -  /  - cliprestore -  (Level 3): a stack of clipping paths within the graphics
// state; cliprestore with nothing saved changes nothing, as in gs.
void opClipsave(Interpreter& I) { G(I).gs.savedClips.push_back(G(I).gs.clip); }
void opCliprestore(Interpreter& I) {
  auto& gs = G(I).gs;
  if (gs.savedClips.empty()) return;
  gs.clip = gs.savedClips.back();
  gs.savedClips.pop_back();
}

using namespace operand;
const OperatorDef kGraphicsStateOperators[] = {
    {"gsave", opGsave}, {"grestore", opGrestore}, {"grestoreall", opGrestoreall},
    {"initgraphics", opInitgraphics}, {"gstate", opGstate},
    {"currentgstate", opCurrentgstate, 1, {operand::GState}},
    {"setgstate", opSetgstate, 1, {operand::GState}},
    {"setlinewidth", opSetlinewidth, 1, {Number}}, {"currentlinewidth", opCurrentlinewidth},
    {"setlinecap", opSetlinecap, 1, {Integer}}, {"currentlinecap", opCurrentlinecap},
    {"setlinejoin", opSetlinejoin, 1, {Integer}}, {"currentlinejoin", opCurrentlinejoin},
    {"setmiterlimit", opSetmiterlimit, 1, {Number}}, {"currentmiterlimit", opCurrentmiterlimit},
    {"setdash", opSetdash, 2, {Array, Number}}, {"currentdash", opCurrentdash},
    {"setflat", opSetflat, 1, {Number}}, {"currentflat", opCurrentflat},
    {"setstrokeadjust", opSetstrokeadjust, 1, {Boolean}}, {"currentstrokeadjust", opCurrentstrokeadjust},
    {"setgray", opSetgray, 1, {Number}}, {"currentgray", opCurrentgray},
    {"setrgbcolor", opSetrgbcolor, 3, {Number, Number, Number}}, {"currentrgbcolor", opCurrentrgbcolor},
    {"sethsbcolor", opSethsbcolor, 3, {Number, Number, Number}}, {"currenthsbcolor", opCurrenthsbcolor},
    {"setcmykcolor", opSetcmykcolor, 4, {Number, Number, Number, Number}},
    {"currentcmykcolor", opCurrentcmykcolor},
    {"setcolorspace", opSetcolorspace, 1}, {"currentcolorspace", opCurrentcolorspace},
    {"setcolor", opSetcolor, 1}, {"currentcolor", opCurrentcolor},
    {"settransfer", opSettransfer, 1, {Proc}}, {"currenttransfer", opCurrenttransfer},
    {"setcolortransfer", opSetcolortransfer, 4, {Proc, Proc, Proc, Proc}, CountFirst},
    {"currentcolortransfer", opCurrentcolortransfer},
    {"setscreen", opSetscreen, 3, {Number, Number, Proc | Dict}, TopLast}, {"currentscreen", opCurrentscreen},
    {"setcolorscreen", opSetcolorscreen, 12},
    {"sethalftone", opSethalftone, 1, {Dict}}, {"currenthalftone", opCurrenthalftone},
    {"setblackgeneration", opSetblackgeneration, 1, {Proc}},
    {"currentblackgeneration", opCurrentblackgeneration},
    {"setundercolorremoval", opSetundercolorremoval, 1, {Proc}},
    {"currentundercolorremoval", opCurrentundercolorremoval},
    {"setoverprint", opSetoverprint, 1, {Boolean}}, {"currentoverprint", opCurrentoverprint},
    {"setsmoothness", opSetsmoothness, 1, {Number}}, {"currentsmoothness", opCurrentsmoothness},
    {"clipsave", opClipsave}, {"cliprestore", opCliprestore},
    {"findcmykcustomcolor", opFindCustomColor<5>, 5}, {"findrgbcustomcolor", opFindCustomColor<4>, 4},
    {"setcustomcolor", opSetcustomcolor, 2},
};

}  // namespace

void registerGraphicsStateOperators(Interpreter& I) {
  I.addExtension(typeid(GraphicsContext), std::make_unique<GraphicsContext>(I));
  I.registerOperators(kGraphicsStateOperators);
  registerInternal(I, InternalOp::ColorConverted, "%color_converted", opColorConverted);
  registerInternal(I, InternalOp::InitialColorDone, "%initial_color_done", opInitialColorDone);
}

}  // namespace sinew::operators
