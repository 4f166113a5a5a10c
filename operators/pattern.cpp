// Patterns and forms (PLRM 4.9 "Patterns", 4.7 "Forms"): makepattern, setpattern, setcolor and
// currentcolor in a Pattern colour space, painting with a pattern, and execform.
//
// How a pattern is painted. The display list knows nothing of patterns: it holds fills under
// clips. So a pattern becomes fills. When a pattern is made the current colour (setcolor,
// setpattern), its PaintProc runs once - through a continuation on the execution stack, never
// under C++ recursion - with a TileRecorder as the graphics context's PaintCapture. The recorder
// keeps each fill of the tile cell at the origin, in device space, with the clip chain that was
// in effect inside the PaintProc. The recording is kept in the pattern (its /Implementation), so
// every later use of the same pattern reuses it.
//
// Painting a path with the pattern (fill, eofill, stroke, rectfill, show: whatever goes through
// GraphicsContext::fillPath) then finds the tile cells, in pattern space, that overlap the
// path's bounds (within the current clip and the page), and for each cell emits the recorded
// fills translated by the cell's offset (i XStep, j YStep mapped to device space). Every emitted
// fill is clipped by the painted path itself (one clip node shared by all cells), then by the
// cell's BBox when some of the tile reaches outside it, then by the PaintProc's own clips, all
// on top of the current clip. The number of cells is bounded (kMaxCells, kMaxCellItems): a tiny
// step over a large area is a limitcheck rather than an endless loop.
//
// Limits: images painted by a PaintProc are not recorded (as in skeletal pictures); a pattern
// used inside a skeletal stroke's /Picture paints its tiles unclipped, since that recorder keeps
// no clips; TilingType 2 and 3 are painted as 1 (sinew has no device pixel grid to adjust to).
#include <cmath>
#include <unordered_map>

#include "graphics/path_ops.h"
#include "interp/dict.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"

namespace sinew::operators {

using namespace interp;

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

constexpr int64_t kMaxCells = 1'000'000;
constexpr int64_t kMaxCellItems = 4'000'000;

struct TileItem {
  Path path;  // device space, the cell at the origin
  graphics::FillRule rule;
  Color color;
  std::shared_ptr<const ClipChain> clip;  // clips made inside the PaintProc (null: none)
};

enum class Recording : uint8_t { NotYet, Running, Done };

// The /Implementation of an instantiated pattern.
struct PatternStore final : ExternalStore {
  int paintType = 1;
  int tilingType = 1;
  double bbox[4] = {0, 0, 0, 0};
  double xStep = 0, yStep = 0;
  Matrix matrix;        // pattern space to device space, fixed by makepattern
  Object paintProc;
  Object dict;          // the pattern dictionary (the PaintProc's operand)
  Object paintState;    // a gstate: the graphics state the PaintProc starts in
  Recording recording = Recording::NotYet;
  std::vector<TileItem> tile;
  bool tileInsideBBox = true;  // no fill reaches outside BBox: cells need no BBox clip
  size_t byteSize() const override {
    size_t bytes = sizeof(*this);
    for (const auto& item : tile) bytes += sizeof(item) + item.path.points().size() * sizeof(Point);
    return bytes;
  }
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

const Object* entry(Interpreter& I, const Object& d, const char* key) {
  return dictFindName(d.dict, I.vm.names.intern(key));
}

const Object& requiredEntry(Interpreter& I, const Object& d, const char* key) {
  const Object* v = entry(I, d, key);
  if (!v) throwError(ErrorCode::undefined);
  return *v;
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

// dict matrix makepattern pattern
void opMakepattern(Interpreter& I) {
  Matrix m = matrixFromArray(I.operand(0));
  Object d = I.dictOperand(1);
  checkReadable(d);
  auto* store = I.vm.newExternal<PatternStore>();
  integerIn(requiredEntry(I, d, "PatternType"), 1, 1);  // shading patterns (type 2) are Level 3
  store->paintType = integerIn(requiredEntry(I, d, "PaintType"), 1, 2);
  store->tilingType = integerIn(requiredEntry(I, d, "TilingType"), 1, 3);
  readBBox(requiredEntry(I, d, "BBox"), store->bbox, true);
  if (!(store->bbox[0] < store->bbox[2] && store->bbox[1] < store->bbox[3])) throwError(ErrorCode::rangecheck);
  store->xStep = finiteNumber(requiredEntry(I, d, "XStep"));
  store->yStep = finiteNumber(requiredEntry(I, d, "YStep"));
  if (store->xStep == 0 || store->yStep == 0) throwError(ErrorCode::rangecheck);
  store->paintProc = requiredEntry(I, d, "PaintProc");
  if (!store->paintProc.isProcedure()) throwError(ErrorCode::typecheck);

  auto& g = G(I);
  store->matrix = concat(m, g.gs.ctm);
  GState state = g.gs;
  state.ctm = store->matrix;
  state.path.clear();
  state.clip.reset();  // the cell's BBox clip is applied when tiles are emitted
  if (state.color.family == ColorSpaceFamily::Pattern) {  // a PaintProc starts in black, not in itself
    state.color = PaintColor();
    state.colorSpace = I.vm.name("DeviceGray");
    state.pattern = Object();
    state.deviceColor = toDeviceRgb(state.color);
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

// Keeps what a PaintProc fills, with the clip it fills under.
class TileRecorder final : public PaintCapture {
 public:
  GraphicsContext* g = nullptr;
  std::vector<TileItem> items;
  void fill(const Path& devicePath, graphics::FillRule rule, Color color) override {
    items.push_back({devicePath, rule, color, g->gs.clip});
  }
};

struct RecordingJob final : ExternalStore {
  Object pattern;
  PatternStore* store = nullptr;
  TileRecorder recorder;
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

bool insideBBox(const PatternStore& p, const TileItem& item) {
  auto inverse = p.matrix.inverted();
  if (!inverse) return false;
  const double eps = 1e-6 * std::max(p.bbox[2] - p.bbox[0], p.bbox[3] - p.bbox[1]);
  for (Point q : item.path.points()) {
    Point u = inverse->apply(q);
    if (u.x < p.bbox[0] - eps || u.x > p.bbox[2] + eps || u.y < p.bbox[1] - eps || u.y > p.bbox[3] + eps)
      return false;
  }
  return true;
}

// After the PaintProc: the recording becomes the pattern's tile.
void opRecordingContinue(Interpreter& I) {
  auto& job = continuationState<RecordingJob>(I);
  I.execStack().pop_back();
  endRecording(I, job);
  PatternStore& p = *job.store;
  p.tile = std::move(job.recorder.items);
  p.tileInsideBBox = true;
  for (const auto& item : p.tile)
    if (item.clip || !insideBBox(p, item)) p.tileInsideBBox = false;
  p.recording = Recording::Done;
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
  job->recorder.g = &g;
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

// ---- painting with a pattern ----------------------------------------------------------------

// The device-space box a fill can reach: the path's bounds within the clip (and the page).
bool paintedBox(const GraphicsContext& g, const Path& path, Point& lo, Point& hi) {
  if (!path.bounds(lo, hi)) return false;
  auto intersect = [&](Point a, Point b) {
    lo = {std::max(lo.x, a.x), std::max(lo.y, a.y)};
    hi = {std::min(hi.x, b.x), std::min(hi.y, b.y)};
  };
  for (const ClipChain* c = g.gs.clip.get(); c; c = c->parent.get()) {
    Point a, b;
    if (c->path.bounds(a, b)) intersect(a, b);
    else return false;  // an empty clip
  }
  if (!g.capture) intersect({0, 0}, {double(g.page.widthPixels), double(g.page.heightPixels)});
  return lo.x <= hi.x && lo.y <= hi.y;
}

// The cells i (in [first, last]) whose extent [b0, b1] + i step meets [u0, u1].
bool cellRange(double u0, double u1, double b0, double b1, double step, int64_t& first, int64_t& last) {
  double a = (u0 - b1) / step, b = (u1 - b0) / step;
  double lo = std::ceil(std::min(a, b)), hi = std::floor(std::max(a, b));
  if (!std::isfinite(lo) || !std::isfinite(hi) || std::fabs(lo) > 1e9 || std::fabs(hi) > 1e9)
    throwError(ErrorCode::limitcheck);
  first = static_cast<int64_t>(lo);
  last = static_cast<int64_t>(hi);
  return first <= last;
}

// A PaintProc clip chain, moved by `offset` and put on top of `base`.
std::shared_ptr<const ClipChain> translatedChain(
    const std::shared_ptr<const ClipChain>& chain, const Matrix& offset, const std::shared_ptr<const ClipChain>& base,
    std::unordered_map<const ClipChain*, std::shared_ptr<const ClipChain>>& done) {
  if (!chain) return base;
  if (auto it = done.find(chain.get()); it != done.end()) return it->second;
  std::vector<const ClipChain*> todo;  // from this node to the first one already translated
  for (const ClipChain* c = chain.get(); c && !done.count(c); c = c->parent.get()) todo.push_back(c);
  for (auto it = todo.rbegin(); it != todo.rend(); ++it) {
    const ClipChain* c = *it;
    auto node = std::make_shared<ClipChain>();
    node->parent = c->parent ? done.at(c->parent.get()) : base;
    node->path = c->path.transformed(offset);
    node->rule = c->rule;
    done[c] = node;
  }
  return done.at(chain.get());
}

}  // namespace

void paintWithPattern(GraphicsContext& g, const Path& devicePath, graphics::FillRule rule) {
  PatternStore* p = patternStoreOf(g.gs.pattern);
  if (!p || p->recording != Recording::Done || p->tile.empty() || devicePath.empty()) return;
  auto inverse = p->matrix.inverted();
  Point lo, hi;
  if (!inverse || !paintedBox(g, devicePath, lo, hi)) return;
  // The painted box in pattern space.
  Point patternLo, patternHi;
  graphics::mappedBounds(lo, hi, [&](Point d) { return inverse->apply(d); }, patternLo, patternHi);
  double u0 = patternLo.x, u1 = patternHi.x, v0 = patternLo.y, v1 = patternHi.y;
  int64_t i0, i1, j0, j1;
  if (!cellRange(u0, u1, p->bbox[0], p->bbox[2], p->xStep, i0, i1) ||
      !cellRange(v0, v1, p->bbox[1], p->bbox[3], p->yStep, j0, j1))
    return;
  int64_t cells = (i1 - i0 + 1) * (j1 - j0 + 1);
  if (cells > kMaxCells || cells * static_cast<int64_t>(p->tile.size()) > kMaxCellItems)
    throwError(ErrorCode::limitcheck);

  auto savedClip = g.gs.clip;
  struct RestoreClip {
    GraphicsContext& g;
    std::shared_ptr<const ClipChain> clip;
    ~RestoreClip() { g.gs.clip = clip; }
  } restore{g, savedClip};
  auto region = std::make_shared<ClipChain>();
  region->parent = savedClip;
  region->path = devicePath;
  region->rule = rule;
  Path cellBox;
  graphics::appendRect(cellBox, p->matrix, p->bbox[0], p->bbox[1], p->bbox[2] - p->bbox[0], p->bbox[3] - p->bbox[1]);
  Color tint = g.gs.deviceColor;
  for (int64_t j = j0; j <= j1; ++j) {
    for (int64_t i = i0; i <= i1; ++i) {
      Point d = p->matrix.applyDelta({static_cast<double>(i) * p->xStep, static_cast<double>(j) * p->yStep});
      Matrix offset = Matrix::translation(d.x, d.y);
      std::shared_ptr<const ClipChain> base = region;
      if (!p->tileInsideBBox) {
        auto box = std::make_shared<ClipChain>();
        box->parent = region;
        box->path = cellBox.transformed(offset);
        base = box;
      }
      std::unordered_map<const ClipChain*, std::shared_ptr<const ClipChain>> moved;
      for (const TileItem& item : p->tile) {
        g.gs.clip = translatedChain(item.clip, offset, base, moved);
        g.fillPathWithColor(item.path.transformed(offset), item.rule, p->paintType == 1 ? item.color : tint);
      }
    }
  }
}

// comp1 ... compn pattern setcolor -   (n components of the underlying space, for PaintType 2)
void setPatternColor(Interpreter& I) {
  auto& g = G(I);
  Object pattern = I.operand(0);
  if (pattern.type != Type::Dictionary) throwError(ErrorCode::typecheck);
  PatternStore* p = patternStoreOf(pattern);
  if (!p) throwError(ErrorCode::undefined);
  int n = 0;
  PaintColor tint;
  if (p->paintType == 2 && g.gs.colorSpace.isArrayLike() && g.gs.colorSpace.size > 1) {
    tint.family = colorSpaceFamily(I, arrayData(g.gs.colorSpace)[1], n);
    tint.count = n;
  }
  I.need(static_cast<size_t>(n) + 1);
  for (int k = 0; k < n; ++k) tint.components[k] = static_cast<float>(I.numberOperand(n - k));
  I.pop(static_cast<size_t>(n) + 1);
  for (int k = 0; k < 4; ++k) g.gs.color.components[k] = tint.components[k];
  g.gs.pattern = pattern;
  g.gs.deviceColor = n ? toDeviceRgb(tint) : Color{0, 0, 0};
  if (p->recording == Recording::NotYet) startRecording(I, pattern, *p);
}

// - currentcolor comp1 ... compn pattern   (components only for an uncoloured pattern)
void pushPatternColor(Interpreter& I) {
  auto& g = G(I);
  PatternStore* p = patternStoreOf(g.gs.pattern);
  if (p && p->paintType == 2)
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
  while (g.stack.size() > job.stackDepth + 1) g.stack.pop_back();
  if (g.stack.size() == job.stackDepth + 1) {
    g.gs = std::move(g.stack.back());
    g.stack.pop_back();
  }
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

const OperatorDef kPatternOperators[] = {
    {"makepattern", opMakepattern},
    {"setpattern", opSetpattern},
    {"execform", opExecform},
};

}  // namespace

void registerPatternOperators(Interpreter& I) {
  I.registerOperators(kPatternOperators);
  registerInternal(I, InternalOp::PatternContinue, "%pattern_continue", opRecordingContinue, MarkerKind::None,
                   cleanupRecording);
  registerInternal(I, InternalOp::FormContinue, "%execform_continue", opFormContinue, MarkerKind::None, cleanupForm);
}

}  // namespace sinew::operators
