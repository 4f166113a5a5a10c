// The skeletal-stroke operators (../shared/spec/skeletal-operators.md; docs/skeletal.md):
// defstroke, setstroke, setstrokewidth, setstrokeshear and their current... forms, stroke and
// strokepath with a skeletal stroke selected, speedlines and catmullrom. They check operands and
// translate between PostScript objects and the engine in skeletal/, which knows nothing of
// PostScript. /Picture procedures run through continuations on the execution stack while a
// PaintCapture records what they paint.
#include <cmath>
#include <cstdio>

#include "interp/dict.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/operators.h"
#include "operators/paint.h"
#include "skeletal/apply_stroke.h"
#include "skeletal/interpolation.h"
#include "skeletal/speed_lines.h"
#include "skeletal/stroke_definition.h"

namespace sinew::operators {

using namespace interp;
namespace sk = sinew::skeletal;

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

// Records a picture: fills as flesh items, skeletal strokes as sub-stroke applications (or, for
// the object of speedlines, which is painted rather than applied, as the flesh they paint).
class PictureRecorder final : public PaintCapture {
 public:
  sk::Picture picture;
  bool keepsSubStrokes = true;
  void fill(const Path& devicePath, graphics::FillRule rule, Color color,
            const std::shared_ptr<const ClipChain>&) override {
    picture.emplace_back(sk::FleshItem{devicePath, rule, color});
  }
};

struct SkeletalContext final : Extension {
  sk::StrokeLibrary library;
  bool draft = false;
  bool toldOfRecursionCut = false;  // the stderr note of a cut recursion is given once a job
  std::vector<std::string> definitionsInProgress;  // names whose /Picture is running
};

SkeletalContext& S(Interpreter& I) { return I.extension<SkeletalContext>(); }

std::string nameText(Interpreter& I, const Object& o) {
  if (o.type == Type::Name) return std::string(I.vm.names.text(o.name));
  if (o.type == Type::String) return std::string(stringView(o));
  throwError(ErrorCode::typecheck);
}

const Object* dictKey(Interpreter& I, const Object& d, const char* key) {
  return dictFindName(d.dict, I.vm.names.intern(key));
}

double numberValue(const Object& o) {
  if (!o.isNumber()) throwError(ErrorCode::typecheck);
  double v = o.number();
  if (!std::isfinite(v)) throwError(ErrorCode::rangecheck);
  return v;
}

// A name-valued option: returns the index of the value in `choices`, rangecheck otherwise.
int choiceOption(Interpreter& I, const Object& d, const char* key, std::initializer_list<const char*> choices) {
  const Object* v = dictKey(I, d, key);
  if (!v) return 0;
  if (v->type != Type::Name) throwError(ErrorCode::typecheck);
  std::string_view text = I.vm.names.text(v->name);
  int i = 0;
  for (const char* c : choices) {
    if (text == c) return i;
    ++i;
  }
  throwError(ErrorCode::rangecheck);
}

sk::WidthSpec widthFromObject(Interpreter& I, const Object& w) {
  if (w.type == Type::Null) return sk::WidthSpec::constant(G(I).gs.stroke.lineWidth);
  if (w.isNumber()) return sk::WidthSpec::constant(numberValue(w));
  if (!w.isArrayLike()) throwError(ErrorCode::typecheck);
  if (w.size == 0) throwError(ErrorCode::rangecheck);
  sk::WidthSpec spec;
  spec.values.clear();
  for (uint32_t i = 0; i < w.size; ++i) spec.values.push_back(numberValue(arrayData(w)[i]));
  return spec;
}

// ---- defstroke -------------------------------------------------------------------------------

// The definition being built while its procedures run. Phases: the /Picture, each /Examples
// procedure, then each /Anchors region given as a path procedure.
struct DefinitionJob final : ExternalStore {
  std::string name;
  Object nameOperand;  // the operands and the operator, given back if the definition is refused
  Object dict;
  Object command;
  sk::StrokeDefinition definition;
  std::vector<std::pair<double, Object>> examples;        // k, procedure
  std::vector<std::pair<Object, Point>> anchorProcedures;  // region procedure, origin
  size_t phase = 0;
  PictureRecorder recorder;
  GState savedState;
  PaintCapture* previousCapture = nullptr;
  bool capturing = false;
  size_t byteSize() const override { return sizeof(*this); }
  void forEachReference(const std::function<void(const Object&)>& visit) const override {
    visit(dict);
    visit(nameOperand);
    visit(command);
    for (auto& e : examples) visit(e.second);
    for (auto& a : anchorProcedures) visit(a.first);
  }
};

void beginCapture(Interpreter& I, DefinitionJob& job) {
  auto& g = G(I);
  job.savedState = g.gs;
  job.previousCapture = g.capture;
  Object font = g.gs.font;
  g.gs = GState();
  g.gs.colorSpace = I.vm.name("DeviceGray");
  g.gs.font = font;
  g.gs.setDeviceColorFromPaint();
  job.recorder.picture.clear();
  g.capture = &job.recorder;
  job.capturing = true;
}

void endCapture(Interpreter& I, DefinitionJob& job) {
  if (!job.capturing) return;
  auto& g = G(I);
  Path path = g.gs.path;
  g.gs = job.savedState;
  g.capture = job.previousCapture;
  job.capturing = false;
  job.savedState.path = path;  // the region path of an anchor phase
}

void runPhase(Interpreter& I, Object jobObject) {
  auto& job = *static_cast<DefinitionJob*>(jobObject.external);
  size_t examplePhases = job.examples.size();
  Object proc;
  if (job.phase == 0) {
    proc = *dictKey(I, job.dict, "Picture");
  } else if (job.phase <= examplePhases) {
    proc = job.examples[job.phase - 1].second;
  } else {
    proc = job.anchorProcedures[job.phase - 1 - examplePhases].first;
  }
  beginCapture(I, job);
  I.pushExec(jobObject);
  I.pushExec(internalOp(I, InternalOp::DefstrokeContinue));
  I.pushExec(proc);
}

ErrorCode definitionErrorCode(sk::DefinitionError e) {
  return e == sk::DefinitionError::None ? ErrorCode::rangecheck : ErrorCode::rangecheck;
}

void finishDefinition(Interpreter& I, DefinitionJob& job) {
  // The name stops being "in progress" before any check can fail: after a refused definition,
  // setstroke of a name that was never defined must be undefined.
  auto& names = S(I).definitionsInProgress;
  if (!names.empty()) names.pop_back();
  auto& def = job.definition;
  const Object& d = job.dict;
  bool hasBackbone = dictKey(I, d, "Backbone") != nullptr;
  bool hasThickness = dictKey(I, d, "Thickness") != nullptr;
  if (!hasBackbone || !hasThickness) {
    sk::StrokeDefinition defaults = def;
    sk::DefinitionError e = sk::setDefaultFrame(defaults);
    if (e != sk::DefinitionError::None) throwError(definitionErrorCode(e));
    if (!hasBackbone) { def.backbone0 = defaults.backbone0; def.backbone1 = defaults.backbone1; }
    if (!hasThickness) def.thickness = defaults.thickness;
  }
  sk::DefinitionError e = def.validate();
  if (e != sk::DefinitionError::None) throwError(definitionErrorCode(e));
  e = S(I).library.define(job.name, std::move(def));
  if (e != sk::DefinitionError::None) throwError(definitionErrorCode(e));
}

// Runs after each phase's procedure: keeps what it painted, then starts the next phase.
void opDefinitionContinue(Interpreter& I) {
  auto& job = continuationState<DefinitionJob>(I);
  Object jobObject = I.execStack().back();
  I.execStack().pop_back();
  endCapture(I, job);
  size_t examplePhases = job.examples.size();
  if (job.phase == 0) {
    job.definition.picture = std::move(job.recorder.picture);
  } else if (job.phase <= examplePhases) {
    job.definition.examples.push_back({job.examples[job.phase - 1].first, std::move(job.recorder.picture)});
  } else {
    auto& anchor = job.anchorProcedures[job.phase - 1 - examplePhases];
    job.definition.anchors.push_back({job.savedState.path, anchor.second});
  }
  ++job.phase;
  if (job.phase <= examplePhases + job.anchorProcedures.size()) {
    runPhase(I, jobObject);
    return;
  }
  try {
    finishDefinition(I, job);
  } catch (const PsError& e) {
    // Refused once the procedures have run: as for any operator, the error finds the operands
    // back on the stack and names defstroke, not this continuation.
    I.push(job.nameOperand);
    I.push(job.dict);
    I.signalError(e.code, job.command);
  }
}

// When stop unwinds through a definition: the capture ends and the outer state comes back.
void cleanupDefinition(Interpreter& I) {
  auto& job = continuationState<DefinitionJob>(I);
  endCapture(I, job);
  auto& names = S(I).definitionsInProgress;
  if (!names.empty()) names.pop_back();
}

Point pointFromArray(const Object& a) {
  if (!a.isArrayLike()) throwError(ErrorCode::typecheck);
  if (a.size != 2) throwError(ErrorCode::rangecheck);
  return {numberValue(arrayData(a)[0]), numberValue(arrayData(a)[1])};
}

// Reads every option that needs no procedure run, raising typecheck/rangecheck up front.
void readOptions(Interpreter& I, DefinitionJob& job) {
  const Object& d = job.dict;
  auto& def = job.definition;
  if (const Object* b = dictKey(I, d, "Backbone")) {
    if (!b->isArrayLike()) throwError(ErrorCode::typecheck);
    if (b->size != 4) throwError(ErrorCode::rangecheck);
    def.backbone0 = {numberValue(arrayData(*b)[0]), numberValue(arrayData(*b)[1])};
    def.backbone1 = {numberValue(arrayData(*b)[2]), numberValue(arrayData(*b)[3])};
    if (def.backbone0 == def.backbone1) throwError(ErrorCode::rangecheck);
  }
  if (const Object* t = dictKey(I, d, "Thickness")) {
    def.thickness = numberValue(*t);
    if (!(def.thickness > 0)) throwError(ErrorCode::rangecheck);
  }
  if (const Object* a = dictKey(I, d, "Anchors")) {
    if (!a->isArrayLike()) throwError(ErrorCode::typecheck);
    for (uint32_t i = 0; i < a->size; ++i) {
      const Object& ad = arrayData(*a)[i];
      if (ad.type != Type::Dictionary) throwError(ErrorCode::typecheck);
      const Object* region = dictKey(I, ad, "Region");
      const Object* origin = dictKey(I, ad, "Origin");
      if (!region || !origin) throwError(ErrorCode::rangecheck);
      Point o = pointFromArray(*origin);
      if (region->isProcedure()) {
        job.anchorProcedures.push_back({*region, o});
      } else if (region->isArrayLike()) {
        if (region->size != 4) throwError(ErrorCode::rangecheck);
        Point lo{numberValue(arrayData(*region)[0]), numberValue(arrayData(*region)[1])};
        Point hi{numberValue(arrayData(*region)[2]), numberValue(arrayData(*region)[3])};
        def.anchors.push_back(sk::Anchor::rectangle(lo, hi, o));
      } else {
        throwError(ErrorCode::typecheck);
      }
    }
  }
  if (const Object* ex = dictKey(I, d, "Examples")) {
    if (!ex->isArrayLike()) throwError(ErrorCode::typecheck);
    if (ex->size % 2) throwError(ErrorCode::rangecheck);
    for (uint32_t i = 0; i < ex->size; i += 2) {
      double k = numberValue(arrayData(*ex)[i]);
      const Object& proc = arrayData(*ex)[i + 1];
      if (!proc.isProcedure()) throwError(ErrorCode::typecheck);
      if (!(k > 0)) throwError(ErrorCode::rangecheck);
      job.examples.push_back({k, proc});
    }
  }
  def.interpolation = static_cast<sk::ExampleInterpolation>(
      choiceOption(I, d, "ExampleInterpolation", {"CatmullRom", "Polynomial"}));
  def.subStrokes = static_cast<sk::SubStrokeMode>(choiceOption(I, d, "SubStrokes", {"Deferred", "Flattened"}));
  def.subStrokeWidth = static_cast<sk::SubStrokeWidth>(
      choiceOption(I, d, "SubStrokeWidth", {"Proportional", "Invariant"}));
  def.overlap = static_cast<sk::Overlap>(choiceOption(I, d, "Overlap", {"Avoid", "Allow"}));
  def.style = static_cast<sk::StrokeStyle>(choiceOption(I, d, "Style", {"Normal", "Ribbon"}));
  def.method = static_cast<sk::RecursionMethod>(choiceOption(I, d, "Method", {"Recurse", "Random"}));
  if (const Object* c = dictKey(I, d, "Colorize")) {
    if (c->type != Type::Boolean) throwError(ErrorCode::typecheck);
    def.colorize = c->boolean;
  }
  if (const Object* m = dictKey(I, d, "MaxDepth")) {
    if (m->type != Type::Integer) throwError(ErrorCode::typecheck);
    if (m->integer < 0) throwError(ErrorCode::rangecheck);
    def.maxDepth = static_cast<int>(std::min<int64_t>(m->integer, 64));
  }
  if (const Object* m = dictKey(I, d, "MinSize")) {
    def.minSize = numberValue(*m);
    if (def.minSize < 0) throwError(ErrorCode::rangecheck);
  }
  if (const Object* n = dictKey(I, d, "Points")) {
    if (n->type != Type::Integer) throwError(ErrorCode::typecheck);
    if (n->integer <= 0) throwError(ErrorCode::rangecheck);
    def.randomPoints = static_cast<size_t>(n->integer);
  }
  if (const Object* t = dictKey(I, d, "Terminal")) {
    if (t->type == Type::Null) def.terminal.clear();
    else def.terminal = nameText(I, *t);
  }
}

// name dict defstroke -
void opDefstroke(Interpreter& I) {
  Object d = I.dictOperand(0);
  std::string name = nameText(I, I.operand(1));
  checkReadable(d);
  const Object* picture = dictKey(I, d, "Picture");
  if (!picture) throwError(ErrorCode::rangecheck);
  if (!picture->isProcedure()) throwError(ErrorCode::typecheck);
  auto* job = I.vm.newExternal<DefinitionJob>();
  job->name = name;
  job->nameOperand = I.operand(1);
  job->dict = d;
  job->command = I.currentCommand();
  readOptions(I, *job);
  I.pop(2);
  S(I).definitionsInProgress.push_back(name);
  Object o = Object::makeInternal(job);
  runPhase(I, o);
}

// ---- application state --------------------------------------------------------------------

bool strokeIsKnown(Interpreter& I, const std::string& name) {
  auto& s = S(I);
  if (s.library.find(name)) return true;
  for (const auto& n : s.definitionsInProgress)
    if (n == name) return true;
  return name == "self" && !s.definitionsInProgress.empty();
}

// name setstroke - ; null setstroke -
void opSetstroke(Interpreter& I) {
  Object& o = I.operand(0);
  if (o.type != Type::Null) {
    std::string name = nameText(I, o);
    if (!strokeIsKnown(I, name)) throwError(ErrorCode::undefined);
    o = Object::makeName(I.vm.names.intern(name), false);
  }
  G(I).gs.skeletalStroke = o;
  I.pop();
}

// - currentstroke name|null
void opCurrentstroke(Interpreter& I) { I.push(G(I).gs.skeletalStroke); }

// num|array|null setstrokewidth -
void opSetstrokewidth(Interpreter& I) {
  Object w = I.operand(0);
  if (w.type != Type::Null) {
    if (w.isArrayLike()) checkReadable(w);
    widthFromObject(I, w);  // checks the operand
  }
  G(I).gs.skeletalWidth = w;
  I.pop();
}

// - currentstrokewidth num|array|null
void opCurrentstrokewidth(Interpreter& I) { I.push(G(I).gs.skeletalWidth); }

// degrees setstrokeshear -
void opSetstrokeshear(Interpreter& I) {
  double v = I.numberOperand(0);
  if (!std::isfinite(v)) throwError(ErrorCode::rangecheck);
  G(I).gs.skeletalShear = v;
  I.pop();
}

// - currentstrokeshear num
void opCurrentstrokeshear(Interpreter& I) {
  I.push(Object::makeReal(static_cast<float>(G(I).gs.skeletalShear)));
}

// ---- stroke and strokepath -------------------------------------------------------------------

ErrorCode strokeErrorCode(sk::StrokeError e) {
  switch (e) {
    case sk::StrokeError::Undefined: return ErrorCode::undefined;
    case sk::StrokeError::LimitCheck: return ErrorCode::limitcheck;
    default: return ErrorCode::rangecheck;
  }
}

// A skeletal budget inside the job's budgets: it stops at the time budget's deadline, and
// outputs no more segments than the memory budget has room for (besides the display list).
sk::Budget jobBudget(Interpreter& I) {
  sk::Budget budget;
  budget.deadline = I.deadline();
  size_t available = I.vm.bytesAvailable(), held = G(I).displayListBytes();
  size_t room = available > held ? available - held : 0;
  budget.maxSegments = std::min(budget.maxSegments, room / sk::Budget::kBytesPerSegment);
  return budget;
}

// Raises the error of an expansion that failed: past the deadline the job ends with timeout;
// a budget that the memory left had cut is VMerror; otherwise the stroke's own error.
void raiseStrokeError(Interpreter& I, const sk::Budget& budget, sk::StrokeError e) {
  if (e == sk::StrokeError::None && !budget.spent()) return;
  if (budget.outOfTime) I.exhaustBudget(ErrorCode::timeout);
  if (budget.spent() && budget.maxSegments < sk::Budget::kDefaultMaxSegments)
    throwError(ErrorCode::VMerror);
  throwError(e == sk::StrokeError::None ? ErrorCode::limitcheck : strokeErrorCode(e));
}

// A recursive stroke drawn less deep than it asks, to fit the budget: said once on stderr.
void noteRecursionCut(Interpreter& I, const sk::Budget& budget, const std::string& name) {
  auto& s = S(I);
  if (budget.recursionCutTo < 0 || s.toldOfRecursionCut) return;
  s.toldOfRecursionCut = true;
  I.writeNote("sinew: the expansion of the recursive stroke /" + name +
              " exceeds the budget; drawn " + std::to_string(budget.recursionCutTo) +
              " levels deep instead");
}

// The stroke name in effect: self inside a picture is the stroke being defined.
std::string appliedStrokeName(Interpreter& I) {
  std::string name(I.vm.names.text(G(I).gs.skeletalStroke.name));
  auto& s = S(I);
  if (name == "self" && !s.definitionsInProgress.empty()) return s.definitionsInProgress.back();
  return name;
}

// The built-in stroke of --draft: the deformed reference rectangle, colourised with the colour of
// the replaced stroke's first flesh item (skeletalStroke sets it as the current colour).
const std::string kDraftStrokeName = "%draft";

void defineDraftStroke(SkeletalContext& s) {
  sk::StrokeDefinition def;
  Path rect;
  rect.moveTo({0, -0.5});
  rect.lineTo({1, -0.5});
  rect.lineTo({1, 0.5});
  rect.lineTo({0, 0.5});
  rect.close();
  def.picture.emplace_back(sk::FleshItem{rect, graphics::FillRule::NonZero, Color{0, 0, 0}});
  def.colorize = true;
  s.library.define(kDraftStrokeName, std::move(def));
}

sk::Join joinOf(graphics::LineJoin j) {
  switch (j) {
    case graphics::LineJoin::Round: return sk::Join::Round;
    case graphics::LineJoin::Bevel: return sk::Join::Bevel;
    default: return sk::Join::Miter;
  }
}

void skeletalStroke(Interpreter& I, bool strokepath) {
  auto& g = G(I);
  auto& s = S(I);
  std::string name = appliedStrokeName(I);
  sk::WidthSpec width = widthFromObject(I, g.gs.skeletalWidth);
  auto inverse = g.gs.ctm.inverted();
  if (auto* recorder = dynamic_cast<PictureRecorder*>(g.capture);
      recorder && recorder->keepsSubStrokes && !strokepath) {
    // Inside a picture: a sub-stroke application, kept by name (definition space = device space
    // of the capture; the width is scaled by the capture's CTM).
    double scale = std::sqrt(std::fabs(g.gs.ctm.determinant()));
    recorder->picture.emplace_back(
        sk::SubStrokeApplication{name, g.gs.path, width.scaled(scale), g.gs.skeletalShear});
    g.gs.path.clear();
    return;
  }
  if (!inverse) {
    if (!strokepath) g.gs.path.clear();
    return;
  }
  sk::Application app;
  app.path = g.gs.path.transformed(*inverse);
  app.width = width;
  app.shearDegrees = g.gs.skeletalShear;
  app.join = joinOf(g.gs.stroke.join);
  app.miterLimit = g.gs.stroke.miterLimit;
  app.ctm = g.gs.ctm;
  app.tolerance = std::min(0.1, g.flatnessTolerance());
  app.currentColor = g.gs.deviceColor;
  sk::Budget budget = jobBudget(I);
  if (s.draft) {
    app.currentColor = sk::firstFleshColor(s.library, name, app.currentColor);
    name = kDraftStrokeName;
  }
  if (strokepath) {
    Path outline;
    raiseStrokeError(I, budget, sk::strokeOutline(s.library, name, app, budget, outline));
    noteRecursionCut(I, budget, name);
    g.gs.path = outline.transformed(g.gs.ctm);
    return;
  }
  std::vector<sk::FleshItem> items;
  raiseStrokeError(I, budget, sk::applyStroke(s.library, name, app, budget, items));
  noteRecursionCut(I, budget, name);
  for (const auto& item : items) g.fillPathWithColor(item.path.transformed(g.gs.ctm), item.rule, item.color);
  g.gs.path.clear();
}

// ---- catmullrom ------------------------------------------------------------------------------

constexpr int kMaxKeyNesting = 32;

sk::NumericTree treeFromObject(const Object& o, int depth) {
  if (o.isNumber()) return sk::NumericTree::leaf(o.number());
  if (!o.isArrayLike()) throwError(ErrorCode::typecheck);
  if (depth > kMaxKeyNesting) throwError(ErrorCode::limitcheck);
  checkReadable(o);
  std::vector<sk::NumericTree> elements;
  for (uint32_t i = 0; i < o.size; ++i) elements.push_back(treeFromObject(arrayData(o)[i], depth + 1));
  return sk::NumericTree::array(std::move(elements));
}

Object objectFromTree(Interpreter& I, const sk::NumericTree& t) {
  if (!t.isArray) return realResult(t.number);
  Object a = I.vm.newArray(t.elements.size());
  for (size_t i = 0; i < t.elements.size(); ++i) a.array->elements[i] = objectFromTree(I, t.elements[i]);
  return a;
}

// keys t catmullrom value
void opCatmullrom(Interpreter& I) {
  double t = I.numberOperand(0);
  Object keys = I.arrayOperand(1);
  checkReadable(keys);
  std::vector<sk::NumericTree> trees;
  for (uint32_t i = 0; i < keys.size; ++i) trees.push_back(treeFromObject(arrayData(keys)[i], 1));
  sk::NumericTree out;
  if (sk::catmullRomKeyframes(trees, t, out) != sk::KeyframeError::None) throwError(ErrorCode::rangecheck);
  Object result = objectFromTree(I, out);
  I.pop(2);
  I.push(result);
}

// ---- speedlines ------------------------------------------------------------------------------

struct SpeedLinesJob final : ExternalStore {
  std::vector<Matrix> configurations;
  sk::SpeedLineOptions options;
  std::string strokeName;  // empty: triangles
  PictureRecorder recorder;
  GState savedState;
  PaintCapture* previousCapture = nullptr;
  bool capturing = false;
  size_t byteSize() const override { return sizeof(*this); }
};

void endSpeedCapture(Interpreter& I, SpeedLinesJob& job) {
  if (!job.capturing) return;
  auto& g = G(I);
  g.gs = job.savedState;
  g.capture = job.previousCapture;
  job.capturing = false;
}

void cleanupSpeedLines(Interpreter& I) {
  endSpeedCapture(I, continuationState<SpeedLinesJob>(I));
}

// Each line in the colour of the object's part (the flesh item) whose edge it starts from.
void paintSpeedLines(Interpreter& I, SpeedLinesJob& job) {
  auto& g = G(I);
  std::vector<Path> parts;
  std::vector<Color> colors;
  for (const auto& e : job.recorder.picture) {
    if (const auto* item = std::get_if<sk::FleshItem>(&e)) {
      parts.push_back(item->path);
      colors.push_back(item->color);
    }
  }
  // One budget for every line of the call, as for the expansion of one application.
  sk::Budget budget = jobBudget(I);
  auto lines = sk::speedLines(parts, job.configurations, job.options, budget);
  raiseStrokeError(I, budget, sk::StrokeError::None);
  Matrix newest = concat(job.configurations.back(), g.gs.ctm);
  for (const auto& line : lines) {
    Color lineColor = colors[line.part];
    if (job.strokeName.empty()) {
      g.fillPathWithColor(line.triangle.transformed(g.gs.ctm), graphics::FillRule::NonZero, lineColor);
      continue;
    }
    sk::Application app;
    app.path = line.trail;
    app.width = widthFromObject(I, g.gs.skeletalWidth);
    app.ctm = g.gs.ctm;
    app.currentColor = lineColor;
    std::vector<sk::FleshItem> items;
    raiseStrokeError(I, budget, sk::applyStroke(S(I).library, job.strokeName, app, budget, items));
    noteRecursionCut(I, budget, job.strokeName);
    for (const auto& item : items) g.fillPathWithColor(item.path.transformed(g.gs.ctm), item.rule, item.color);
  }
  for (const auto& e : job.recorder.picture)
    if (const auto* item = std::get_if<sk::FleshItem>(&e))
      g.fillPathWithColor(item->path.transformed(newest), item->rule, item->color);
}

void opSpeedLinesContinue(Interpreter& I) {
  auto& job = continuationState<SpeedLinesJob>(I);
  I.execStack().pop_back();
  endSpeedCapture(I, job);
  paintSpeedLines(I, job);
}

// proc configs dict speedlines -
void opSpeedlines(Interpreter& I) {
  Object d = I.dictOperand(0);
  Object configs = I.arrayOperand(1);
  Object proc = I.procOperand(2);
  checkReadable(d);
  checkReadable(configs);
  if (configs.size < 2) throwError(ErrorCode::rangecheck);
  auto* job = I.vm.newExternal<SpeedLinesJob>();
  job->recorder.keepsSubStrokes = false;
  for (uint32_t i = 0; i < configs.size; ++i) job->configurations.push_back(matrixFromArray(arrayData(configs)[i]));
  auto number = [&](const char* key, double& out) {
    if (const Object* v = dictKey(I, d, key)) out = numberValue(*v);
  };
  number("Spacing", job->options.spacing);
  number("Length", job->options.length);
  number("Width", job->options.width);
  number("Jitter", job->options.jitter);
  if (!(job->options.spacing > 0) || job->options.length < 0 || job->options.width < 0 ||
      job->options.jitter < 0 || job->options.jitter > 1)
    throwError(ErrorCode::rangecheck);
  if (const Object* seed = dictKey(I, d, "Seed")) {
    if (seed->type != Type::Integer) throwError(ErrorCode::typecheck);
    job->options.seed = static_cast<uint32_t>(seed->integer);
  }
  if (const Object* s = dictKey(I, d, "Stroke"); s && s->type != Type::Null) {
    job->strokeName = nameText(I, *s);
    if (!strokeIsKnown(I, job->strokeName)) throwError(ErrorCode::undefined);
  }
  I.pop(3);
  auto& g = G(I);
  job->savedState = g.gs;
  job->previousCapture = g.capture;
  g.gs.ctm = Matrix();
  g.gs.path.clear();
  g.capture = &job->recorder;
  job->capturing = true;
  Object o = Object::makeInternal(job);
  I.pushExec(o);
  I.pushExec(internalOp(I, InternalOp::SpeedlinesContinue));
  I.pushExec(proc);
}

using namespace operand;
const OperatorDef kSkeletalOperators[] = {
    {"defstroke", opDefstroke, 2, {Name | String, Dict}}, {"setstroke", opSetstroke, 1},
    {"currentstroke", opCurrentstroke},   {"setstrokewidth", opSetstrokewidth, 1},
    {"currentstrokewidth", opCurrentstrokewidth}, {"setstrokeshear", opSetstrokeshear, 1, {Number}},
    {"currentstrokeshear", opCurrentstrokeshear}, {"catmullrom", opCatmullrom, 2, {Array, Number}},
    {"speedlines", opSpeedlines, 3, {Proc, Array, Dict}},
};

}  // namespace

void setSkeletalDraft(Interpreter& I, bool draft) { S(I).draft = draft; }

void registerSkeletalOperators(Interpreter& I) {
  auto context = std::make_unique<SkeletalContext>();
  defineDraftStroke(*context);
  I.addExtension(typeid(SkeletalContext), std::move(context));
  I.registerOperators(kSkeletalOperators);
  registerInternal(I, InternalOp::DefstrokeContinue, "%defstroke_continue", opDefinitionContinue,
                   MarkerKind::None, cleanupDefinition);
  registerInternal(I, InternalOp::SpeedlinesContinue, "%speedlines_continue", opSpeedLinesContinue,
                   MarkerKind::None, cleanupSpeedLines);
  G(I).skeletalStrokeHook = skeletalStroke;
}

}  // namespace sinew::operators
