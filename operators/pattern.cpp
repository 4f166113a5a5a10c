// Patterns and forms (PLRM 4.9 "Patterns", 4.7 "Forms"): makepattern (tiling patterns, and
// shading patterns whose shading operators/shading.cpp reads), setpattern, setcolor and
// currentcolor in a Pattern colour space, and execform.
//
// The tiles themselves are painted by paint/tiling.h. What is PostScript is here: when a pattern
// is made the current colour (setcolor, setpattern), its PaintProc runs once - through a
// continuation on the execution stack, never under C++ recursion - with a paint::TileRecorder as
// the page painter's capture. The recording is kept in the pattern (its /Implementation), so every
// later use of the same pattern reuses it. A pattern used inside a skeletal stroke's /Picture
// paints its tiles unclipped, since that recorder keeps no clips.
#include <cmath>

#include "graphics/path_ops.h"
#include "interp/dict.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "paint/shading.h"
#include "paint/tiling.h"

namespace sinew::operators {

using namespace interp;

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

enum class Recording : uint8_t { NotYet, Running, Done };

// The /Implementation of an instantiated pattern.
struct PatternStore final : ExternalStore {
  std::shared_ptr<paint::TilePattern> tiles = std::make_shared<paint::TilePattern>();
  Object paintProc;
  Object dict;          // the pattern dictionary (the PaintProc's operand)
  Object paintState;    // a gstate: the graphics state the PaintProc starts in
  Recording recording = Recording::NotYet;
  size_t byteSize() const override { return sizeof(*this) + tiles->byteSize(); }
  void forEachReference(const std::function<void(const Object&)>& visit) const override {
    visit(paintProc);
    visit(dict);
    visit(paintState);
  }
};

// The instance in a pattern's /Implementation. Found without the name table (painting has no
// interpreter at hand): the value that is an array holding a PatternStore.
PatternStore* patternStoreOf(const Object& pattern) {
  if (pattern.type != Type::Dictionary) return nullptr;
  for (const auto& e : pattern.dict->entries) {
    const Object& impl = e.value;
    if (!e.live || impl.type != Type::Array || impl.size < 1) continue;
    const Object& o = impl.array->elements[impl.offset];
    if (o.type == Type::Internal)
      if (auto* store = dynamic_cast<PatternStore*>(o.external)) return store;
  }
  return nullptr;
}

double finiteNumber(const Object& o) {
  if (!o.isNumber()) throwError(ErrorCode::typecheck);
  double v = o.number();
  if (!std::isfinite(v)) throwError(ErrorCode::rangecheck);
  return v;
}

int integerIn(const Object& o, int lo, int hi) {
  if (o.type != Type::Integer || o.integer < lo || o.integer > hi) throwError(ErrorCode::rangecheck);
  return static_cast<int>(o.integer);
}

// A BBox array: typecheck unless 4 numbers (rangecheck for another length when `lengthIsRange`).
void readBBox(const Object& a, double out[4], bool lengthIsRange) {
  if (!a.isArrayLike()) throwError(ErrorCode::typecheck);
  checkReadable(a);
  if (a.size != 4) throwError(lengthIsRange ? ErrorCode::rangecheck : ErrorCode::typecheck);
  for (int i = 0; i < 4; ++i) out[i] = finiteNumber(arrayData(a)[i]);
}

// ---- makepattern ----------------------------------------------------------------------------

// The tiling pattern's entries (PatternType 1) and its PaintProc's starting state.
void readTilingPattern(Interpreter& I, const Object& d, PatternStore& store) {
  paint::TilePattern& tiles = *store.tiles;
  tiles.paintType = integerIn(requiredEntry(I, d, "PaintType"), 1, 2);
  tiles.tilingType = integerIn(requiredEntry(I, d, "TilingType"), 1, 3);
  readBBox(requiredEntry(I, d, "BBox"), tiles.bbox, true);
  if (!(tiles.bbox[0] < tiles.bbox[2] && tiles.bbox[1] < tiles.bbox[3])) throwError(ErrorCode::rangecheck);
  tiles.xStep = finiteNumber(requiredEntry(I, d, "XStep"));
  tiles.yStep = finiteNumber(requiredEntry(I, d, "YStep"));
  if (tiles.xStep == 0 || tiles.yStep == 0) throwError(ErrorCode::rangecheck);
  store.paintProc = requiredEntry(I, d, "PaintProc");
  if (!store.paintProc.isProcedure()) throwError(ErrorCode::typecheck);
}

// dict matrix makepattern pattern
void opMakepattern(Interpreter& I) {
  Object d = I.dictOperand(1);
  checkReadable(d);
  auto* store = I.vm.newExternal<PatternStore>();
  paint::TilePattern& tiles = *store->tiles;
  // A shading pattern (type 2, Level 3) paints its /Shading over what it fills; it has no cells.
  bool shading = integerIn(requiredEntry(I, d, "PatternType"), 1, 2) == 2;
  if (shading) {
    tiles.shading = readShading(I, requiredEntry(I, d, "Shading"));
    store->recording = Recording::Done;
  } else {
    readTilingPattern(I, d, *store);
  }
  Matrix m = matrixFromArray(I.operand(0));  // after the dictionary, as Ghostscript

  auto& g = G(I);
  tiles.matrix = concat(m, g.gs.ctm);
  GState state = g.gs;
  state.ctm = tiles.matrix;
  state.path.clear();
  state.clip.reset();  // the cell's BBox clip is applied when tiles are emitted
  if (state.color.family == ColorSpaceFamily::Pattern) {  // a PaintProc starts in black, not in itself
    state.color = PaintColor();
    state.colorSpace = I.vm.name("DeviceGray");
    state.pattern = Object();
    state.tilePattern.reset();
    state.setDeviceColorFromPaint();
  }
  store->paintState = newGStateObject(I, state);

  // The result: a read-only copy of the dictionary with /Implementation [instance null], as gs.
  Object result = I.vm.newDict(d.dict->count + 1);
  for (const auto& e : d.dict->entries)
    if (e.live) dictPut(I.vm, result.dict, e.key, e.value);
  Object impl = I.vm.newArray(2);
  Object instance = Object::makeInternal(store);
  impl.array->elements[0] = instance;
  dictPut(I.vm, result.dict, I.vm.name("Implementation"), impl);
  result.dict->access = Access::ReadOnly;
  store->dict = result;
  I.pop(2);
  I.push(result);
}

// ---- recording a tile -----------------------------------------------------------------------

struct RecordingJob final : ExternalStore {
  Object pattern;
  PatternStore* store = nullptr;
  paint::TileRecorder recorder;
  size_t stackDepth = 0;    // graphics state stack depth before the PaintProc's gsave
  size_t operandDepth = 0;  // operand stack depth before the pattern was pushed for the PaintProc
  PaintCapture* previousCapture = nullptr;
  GraphicsContext::CharpathCollector* previousCharpath = nullptr;
  bool active = false;
  size_t byteSize() const override { return sizeof(*this); }
  void forEachReference(const std::function<void(const Object&)>& visit) const override { visit(pattern); }
};

// Ends the PaintProc's state: back to the graphics state, capture and operands from before it.
void endRecording(Interpreter& I, RecordingJob& job) {
  if (!job.active) return;
  job.active = false;
  G(I).returnToSavedState(job.stackDepth, job.previousCapture, job.previousCharpath);
  if (I.count() > job.operandDepth) I.pop(I.count() - job.operandDepth);
}

// After the PaintProc: the recording becomes the pattern's tile.
void opRecordingContinue(Interpreter& I) {
  auto& job = continuationState<RecordingJob>(I);
  I.execStack().pop_back();
  endRecording(I, job);
  job.store->tiles->setTile(std::move(job.recorder.items), !G(I).device.keepsStrokes);
  job.store->recording = Recording::Done;
}

// stop or an error inside the PaintProc: the state comes back and the pattern stays unrecorded.
void cleanupRecording(Interpreter& I) {
  auto& job = continuationState<RecordingJob>(I);
  endRecording(I, job);
  job.store->recording = Recording::NotYet;
}

// Runs the PaintProc (gsave, the state of makepattern with CTM = pattern matrix) under a recorder.
void startRecording(Interpreter& I, const Object& pattern, PatternStore& p) {
  auto& g = G(I);
  g.checkRoomToSave();
  auto* job = I.vm.newExternal<RecordingJob>();
  job->pattern = pattern;
  job->store = &p;
  job->stackDepth = g.stack.size();
  job->operandDepth = I.count();
  job->previousCapture = g.capture;
  job->previousCharpath = g.charpath;
  Object jobObject = Object::makeInternal(job);
  I.pushExec(jobObject);
  I.pushExec(internalOp(I, InternalOp::PatternContinue));
  I.pushExec(p.paintProc);
  g.stack.push_back(g.gs);  // gsave
  g.stack.back().savedBy = nullptr;
  g.gs = static_cast<GStateStore*>(p.paintState.external)->state;
  g.capture = &job->recorder;
  g.charpath = nullptr;
  job->active = true;
  p.recording = Recording::Running;
  I.push(pattern);
}

}  // namespace

// comp1 ... compn pattern setcolor -   (n components of the underlying space, for PaintType 2)
void setPatternColor(Interpreter& I) {
  auto& g = G(I);
  Object pattern = I.operand(0);
  if (pattern.type != Type::Dictionary) throwError(ErrorCode::typecheck);
  PatternStore* p = patternStoreOf(pattern);
  if (!p) throwError(ErrorCode::undefined);
  int n = 0;
  PaintColor tint;
  if (p->tiles->paintType == 2 && g.gs.colorSpace.isArrayLike() && g.gs.colorSpace.size > 1) {
    tint.family = colorSpaceFamily(I, arrayData(g.gs.colorSpace)[1], n);
    tint.count = n;
  }
  I.need(static_cast<size_t>(n) + 1);
  for (int k = 0; k < n; ++k) tint.components[k] = static_cast<float>(I.numberOperand(n - k));
  I.pop(static_cast<size_t>(n) + 1);
  for (int k = 0; k < 4; ++k) g.gs.color.components[k] = tint.components[k];
  g.gs.pattern = pattern;
  g.gs.tilePattern = p->tiles;
  g.gs.deviceColor = n ? paint::toDeviceRgb(tint) : Color{0, 0, 0};
  if (p->recording == Recording::NotYet) startRecording(I, pattern, *p);
}

// - currentcolor comp1 ... compn pattern   (components only for an uncoloured pattern)
void pushPatternColor(Interpreter& I) {
  auto& g = G(I);
  PatternStore* p = patternStoreOf(g.gs.pattern);
  if (p && p->tiles->paintType == 2)
    for (int k = 0; k < g.gs.color.count; ++k) I.push(Object::makeReal(g.gs.color.components[k]));
  I.push(g.gs.pattern);
}

namespace {

// pattern setpattern -  ;  comp1 ... compn pattern setpattern -
// Outside a Pattern space, the space first becomes [/Pattern current-space], as Ghostscript does.
void opSetpattern(Interpreter& I) {
  if (I.operand(0).type != Type::Dictionary) throwError(ErrorCode::typecheck);
  auto& g = G(I);
  if (g.gs.color.family != ColorSpaceFamily::Pattern) {
    Object base = g.gs.colorSpace;
    if (!base.isArrayLike()) {
      Object a = I.vm.newArray(1);
      a.array->elements[0] = base;
      base = a;
    }
    Object space = I.vm.newArray(2);
    space.array->elements[0] = I.vm.name("Pattern");
    space.array->elements[1] = base;
    int n;
    colorSpaceFamily(I, space, n);
    g.gs.colorSpace = space;
    g.gs.pattern = Object();
    g.gs.tilePattern.reset();
    g.gs.color = PaintColor();
    g.gs.color.family = ColorSpaceFamily::Pattern;
    g.gs.color.count = n;
  }
  setPatternColor(I);
}

// ---- execform -------------------------------------------------------------------------------

struct FormJob final : ExternalStore {
  size_t stackDepth = 0;    // graphics state stack depth before execform's gsave
  size_t operandDepth = 0;  // operand stack depth without the form
  bool active = false;
  size_t byteSize() const override { return sizeof(*this); }
};

void endForm(Interpreter& I, FormJob& job) {
  if (!job.active) return;
  job.active = false;
  auto& g = G(I);
  g.returnToSavedState(job.stackDepth, g.capture, g.charpath);  // a form keeps the capture it ran under
  if (I.count() > job.operandDepth) I.pop(I.count() - job.operandDepth);  // as gs: leftovers go
}

void opFormContinue(Interpreter& I) {
  auto& job = continuationState<FormJob>(I);
  I.execStack().pop_back();
  endForm(I, job);
}

void cleanupForm(Interpreter& I) { endForm(I, continuationState<FormJob>(I)); }

// form execform -
void opExecform(Interpreter& I) {
  Object form = I.dictOperand(0);
  checkReadable(form);
  const Object& formType = requiredEntry(I, form, "FormType");
  if (formType.type != Type::Integer || formType.integer != 1) throwError(ErrorCode::undefined);
  double bbox[4];
  readBBox(requiredEntry(I, form, "BBox"), bbox, false);
  Matrix m = matrixFromArray(requiredEntry(I, form, "Matrix"));
  Object proc = requiredEntry(I, form, "PaintProc");
  if (!proc.isProcedure()) throwError(ErrorCode::typecheck);
  auto& g = G(I);
  if (g.stack.size() >= 10000) throwError(ErrorCode::limitcheck);
  g.checkRoomToSave();
  auto* job = I.vm.newExternal<FormJob>();
  job->stackDepth = g.stack.size();
  job->operandDepth = I.count() - 1;
  Object jobObject = Object::makeInternal(job);
  I.pushExec(jobObject);
  I.pushExec(internalOp(I, InternalOp::FormContinue));
  I.pushExec(proc);
  g.stack.push_back(g.gs);  // gsave
  g.stack.back().savedBy = nullptr;
  job->active = true;
  g.gs.ctm = concat(m, g.gs.ctm);
  auto clip = std::make_shared<ClipChain>();
  clip->parent = g.gs.clip;
  double x0 = std::min(bbox[0], bbox[2]), y0 = std::min(bbox[1], bbox[3]);
  graphics::appendRect(clip->path, g.gs.ctm, x0, y0, std::fabs(bbox[2] - bbox[0]), std::fabs(bbox[3] - bbox[1]));
  g.gs.clip = std::move(clip);
  g.gs.path.clear();
  // The form stays on the operand stack: it is the PaintProc's operand.
}

using namespace operand;
const OperatorDef kPatternOperators[] = {
    {"makepattern", opMakepattern, 2, {Dict, Any}, CountFirst},
    {"setpattern", opSetpattern, 1},
    {"execform", opExecform, 1, {Dict}},
};

}  // namespace

void registerPatternOperators(Interpreter& I) {
  I.registerOperators(kPatternOperators);
  registerInternal(I, InternalOp::PatternContinue, "%pattern_continue", opRecordingContinue, MarkerKind::None,
                   cleanupRecording);
  registerInternal(I, InternalOp::FormContinue, "%execform_continue", opFormContinue, MarkerKind::None, cleanupForm);
}

}  // namespace sinew::operators
