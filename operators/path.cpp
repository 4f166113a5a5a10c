// Path construction operators (PLRM 8.1 "Path Construction Operators"). The current path is kept
// in device space, as PostScript specifies: points are transformed by the CTM as they are added.
#include <cmath>
#include <optional>

#include "graphics/arc.h"
#include "graphics/flatten.h"
#include "graphics/path_ops.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"

namespace sinew::operators {

using namespace interp;
using graphics::Verb;

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

// Device coordinates beyond this are refused (limitcheck), so paths stay far from overflow.
constexpr double kMaxDeviceCoordinate = 1e15;
constexpr size_t kMaxPathPoints = 20000000;

// Device coordinates are kept at single precision, as Ghostscript keeps them, so that
// currentpoint and friends print the same digits.
Point singlePrecision(Point p) { return {toSingle(p.x), toSingle(p.y)}; }

// A device point about to enter the path, absolute or relative: kept at single precision and
// within the coordinate limit.
Point checkedDevicePoint(Point device) {
  Point d = singlePrecision(device);
  if (!std::isfinite(d.x) || !std::isfinite(d.y)) throwError(ErrorCode::undefinedresult);
  if (std::fabs(d.x) > kMaxDeviceCoordinate || std::fabs(d.y) > kMaxDeviceCoordinate)
    throwError(ErrorCode::limitcheck);
  return d;
}

Point toDevice(Interpreter& I, Point user) { return checkedDevicePoint(G(I).gs.ctm.apply(user)); }

void checkPathSize(Interpreter& I) {
  if (G(I).gs.path.points().size() >= kMaxPathPoints) throwError(ErrorCode::limitcheck);
}

Point currentUserPoint(Interpreter& I) {
  auto& g = G(I);
  if (!g.gs.path.hasCurrentPoint()) throwError(ErrorCode::nocurrentpoint);
  auto inv = g.gs.ctm.inverted();
  if (!inv) throwError(ErrorCode::undefinedresult);
  return inv->apply(g.gs.path.currentPoint());
}

// - newpath -
void opNewpath(Interpreter& I) { G(I).gs.path.clear(); }

// - currentpoint x y
void opCurrentpoint(Interpreter& I) {
  Point p = currentUserPoint(I);
  I.push(realResult(p.x));
  I.push(realResult(p.y));
}

// x y moveto -
void opMoveto(Interpreter& I) {
  Point d = toDevice(I, pointOperand(I, 0));
  checkPathSize(I);
  G(I).gs.path.moveTo(d);
  I.pop(2);
}

// The device point `delta` (user space) away from the current point: rmoveto, rlineto.
Point relativeToCurrent(Interpreter& I, Point delta) {
  auto& g = G(I);
  if (!g.gs.path.hasCurrentPoint()) throwError(ErrorCode::nocurrentpoint);
  return checkedDevicePoint(g.gs.path.currentPoint() + g.gs.ctm.applyDelta(delta));
}

// dx dy rmoveto -
void opRmoveto(Interpreter& I) {
  Point d = relativeToCurrent(I, pointOperand(I, 0));
  G(I).gs.path.moveTo(d);
  I.pop(2);
}

// x y lineto -
void opLineto(Interpreter& I) {
  Point d = toDevice(I, pointOperand(I, 0));
  auto& g = G(I);
  if (!g.gs.path.hasCurrentPoint()) throwError(ErrorCode::nocurrentpoint);
  checkPathSize(I);
  g.gs.path.lineTo(d);
  I.pop(2);
}

// dx dy rlineto -
void opRlineto(Interpreter& I) {
  Point d = relativeToCurrent(I, pointOperand(I, 0));
  checkPathSize(I);
  G(I).gs.path.lineTo(d);
  I.pop(2);
}

// x1 y1 x2 y2 x3 y3 curveto -
void opCurveto(Interpreter& I) {
  Point p3 = pointOperand(I, 0), p2 = pointOperand(I, 2), p1 = pointOperand(I, 4);
  auto& g = G(I);
  if (!g.gs.path.hasCurrentPoint()) throwError(ErrorCode::nocurrentpoint);
  Point d1 = toDevice(I, p1), d2 = toDevice(I, p2), d3 = toDevice(I, p3);
  checkPathSize(I);
  g.gs.path.cubicTo(d1, d2, d3);
  I.pop(6);
}

// dx1 dy1 dx2 dy2 dx3 dy3 rcurveto -
void opRcurveto(Interpreter& I) {
  Point p3 = pointOperand(I, 0), p2 = pointOperand(I, 2), p1 = pointOperand(I, 4);
  auto& g = G(I);
  if (!g.gs.path.hasCurrentPoint()) throwError(ErrorCode::nocurrentpoint);
  Point c = g.gs.path.currentPoint();
  const Matrix& m = g.gs.ctm;
  Point d1 = checkedDevicePoint(c + m.applyDelta(p1)), d2 = checkedDevicePoint(c + m.applyDelta(p2)),
        d3 = checkedDevicePoint(c + m.applyDelta(p3));
  checkPathSize(I);
  g.gs.path.cubicTo(d1, d2, d3);
  I.pop(6);
}

template <graphics::ArcDirection Direction>
void arcOp(Interpreter& I) {
  double a2 = I.numberOperand(0), a1 = I.numberOperand(1), r = I.numberOperand(2);
  Point center = pointOperand(I, 3);
  auto& g = G(I);
  checkPathSize(I);
  if (!graphics::appendArc(g.gs.path, g.gs.ctm, center, r, a1, a2, Direction))
    throwError(ErrorCode::undefinedresult);
  I.pop(5);
}

// x1 y1 x2 y2 r arct -  /  arcto xt1 yt1 xt2 yt2
void arcTo(Interpreter& I, bool pushTangents) {
  double r = I.numberOperand(0);
  Point p2 = pointOperand(I, 1), p1 = pointOperand(I, 3);
  Point current = currentUserPoint(I);
  auto& g = G(I);
  auto t = graphics::appendArcTo(g.gs.path, g.gs.ctm, current, p1, p2, r);
  if (!t) throwError(ErrorCode::undefinedresult);
  I.pop(5);
  if (pushTangents) {
    I.push(realResult(t->t1.x));
    I.push(realResult(t->t1.y));
    I.push(realResult(t->t2.x));
    I.push(realResult(t->t2.y));
  }
}
void opArct(Interpreter& I) { arcTo(I, false); }
void opArcto(Interpreter& I) { arcTo(I, true); }

// - closepath -
void opClosepath(Interpreter& I) { G(I).gs.path.close(); }

// - flattenpath -
void opFlattenpath(Interpreter& I) {
  auto& g = G(I);
  g.gs.path = graphics::flattenPath(g.gs.path, g.flatnessTolerance());
}

// - reversepath -
void opReversepath(Interpreter& I) {
  auto& g = G(I);
  g.gs.path = graphics::reversePath(g.gs.path);
}

// - pathbbox llx lly urx ury
void opPathbbox(Interpreter& I) {
  auto& g = G(I);
  if (!g.gs.path.hasCurrentPoint()) throwError(ErrorCode::nocurrentpoint);
  // As Ghostscript, a trailing moveto does not count (unless it is all there is).
  const auto& verbs = g.gs.path.verbs();
  size_t n = g.gs.path.points().size();
  if (verbs.size() > 1 && verbs.back() == Verb::Move) --n;
  Point lo, hi;
  reportedUserBounds(g.gs.path, n, g.gs.ctm, lo, hi);
  I.push(realResult(lo.x));
  I.push(realResult(lo.y));
  I.push(realResult(hi.x));
  I.push(realResult(hi.y));
}

// The state of a pathforall in progress: the path's elements in user space and the procedures.
struct PathForallStore final : ExternalStore {
  std::vector<Verb> verbs;
  std::vector<Point> points;
  size_t nextVerb = 0, nextPoint = 0;
  Object procs[4];  // move line curve close
  size_t byteSize() const override { return sizeof(*this) + points.size() * sizeof(Point); }
  void forEachReference(const std::function<void(const Object&)>& visit) const override {
    for (const Object& p : procs) visit(p);
  }
};

void opPathforallMark(Interpreter&) {}

// move line curve close pathforall -
void opPathforall(Interpreter& I) {
  for (int i = 0; i < 4; ++i) I.procOperand(i);
  auto& g = G(I);
  auto* state = I.vm.newExternal<PathForallStore>();
  state->verbs = g.gs.path.verbs();
  for (Point p : g.gs.path.points()) state->points.push_back(inverseTransform(g.gs.ctm, deviceFixedPoint(p)));
  for (int i = 0; i < 4; ++i) state->procs[i] = I.operand(3 - i);
  I.pop(4);
  Object s = Object::makeInternal(state);
  I.pushExec(internalOp(I, InternalOp::PathforallMark));
  I.pushExec(s);
  I.pushExec(internalOp(I, InternalOp::PathforallContinue));
}

void opPathforallContinue(Interpreter& I) {
  auto& es = I.execStack();
  auto* state = &continuationState<PathForallStore>(I);
  if (state->nextVerb >= state->verbs.size()) {
    es.resize(es.size() - 2);
    return;
  }
  Verb v = state->verbs[state->nextVerb++];
  int count = graphics::pointCount(v);
  for (int k = 0; k < count; ++k) {
    Point p = state->points[state->nextPoint++];
    I.push(realResult(p.x));
    I.push(realResult(p.y));
  }
  int which = v == Verb::Move ? 0 : v == Verb::Line ? 1 : v == Verb::Cubic ? 2 : 3;
  I.pushExec(internalOp(I, InternalOp::PathforallContinue));
  I.pushExec(state->procs[which]);
}

// - clippath -
void opClippath(Interpreter& I) {
  auto& g = G(I);
  if (g.gs.clip) {
    g.gs.path = g.gs.clip->path;
  } else {
    g.gs.path.clear();
    Matrix identity;
    graphics::appendRect(g.gs.path, identity, 0, 0, g.page.widthPixels, g.page.heightPixels);
  }
}

// - initclip -
void opInitclip(Interpreter& I) { G(I).gs.clip.reset(); }

void clipWith(Interpreter& I, graphics::FillRule rule) { intersectClip(I, G(I).gs.path, rule); }

// The clip chain is intersected when pages are rendered, each band multiplying the masks of the
// chain, so its depth costs time per band: deeper than this is limitcheck (a clip too complex).
constexpr size_t kMaxClipDepth = 2000;

// A rectangle with whole-pixel device coordinates (as rectclip makes them at 72 dpi): its mask
// is 0 or 255 everywhere, so its intersection with another such rectangle masks exactly as the
// two masks multiplied do.
struct PixelRect {
  double x0, y0, x1, y1;
};
std::optional<PixelRect> pixelRectOf(const Path& path) {
  const auto& v = path.verbs();
  const auto& p = path.points();
  const std::vector<Verb> rectangle{Verb::Move, Verb::Line, Verb::Line, Verb::Line, Verb::Close};
  if (v != rectangle || p.size() != 4) return std::nullopt;
  for (Point a : p)
    if (a.x != std::floor(a.x) || a.y != std::floor(a.y)) return std::nullopt;
  // The corners in order, going either way round from p[0] to the opposite corner p[2].
  bool upFirst = p[1].x == p[0].x && p[1].y == p[2].y && p[3].x == p[2].x && p[3].y == p[0].y;
  bool acrossFirst = p[1].y == p[0].y && p[1].x == p[2].x && p[3].y == p[2].y && p[3].x == p[0].x;
  if (!upFirst && !acrossFirst) return std::nullopt;
  return PixelRect{std::min(p[0].x, p[2].x), std::min(p[0].y, p[2].y), std::max(p[0].x, p[2].x),
                   std::max(p[0].y, p[2].y)};
}

size_t clipNodeBytes(const Path& path) {
  return sizeof(ClipChain) + path.points().size() * sizeof(Point) + path.verbs().size();
}

}  // namespace

void intersectClip(Interpreter& I, Path devicePath, graphics::FillRule rule) {
  auto& g = G(I);
  std::shared_ptr<const ClipChain> parent = g.gs.clip;
  if (parent && rule == graphics::FillRule::NonZero && parent->rule == rule) {
    auto mine = pixelRectOf(devicePath), theirs = pixelRectOf(parent->path);
    if (mine && theirs) {
      // Both whole-pixel rectangles: one node for the two (so rectclip in a loop stays shallow).
      double x0 = std::max(mine->x0, theirs->x0), y0 = std::max(mine->y0, theirs->y0);
      double x1 = std::max(x0, std::min(mine->x1, theirs->x1)), y1 = std::max(y0, std::min(mine->y1, theirs->y1));
      devicePath.clear();
      graphics::appendRect(devicePath, Matrix(), x0, y0, x1 - x0, y1 - y0);
      parent = parent->parent;
    }
  }
  auto node = std::make_shared<ClipChain>();
  node->depth = parent ? parent->depth + 1 : 1;
  if (node->depth > kMaxClipDepth) throwError(ErrorCode::limitcheck);
  node->chainBytes = (parent ? parent->chainBytes : 0) + clipNodeBytes(devicePath);
  g.checkMemory(node->chainBytes);
  node->parent = std::move(parent);
  node->path = std::move(devicePath);
  node->rule = rule;
  g.gs.clip = std::move(node);
}

namespace {

// - clip -  /  - eoclip -
void opClip(Interpreter& I) { clipWith(I, graphics::FillRule::NonZero); }
void opEoclip(Interpreter& I) { clipWith(I, graphics::FillRule::EvenOdd); }

using namespace operand;
constexpr OperandTypes kPoint = {Number, Number};
constexpr OperandTypes kThreePoints = {Number, Number, Number, Number, Number, Number};
constexpr OperandTypes kFiveNumbers = {Number, Number, Number, Number, Number};
const OperatorDef kPathOperators[] = {
    {"newpath", opNewpath}, {"currentpoint", opCurrentpoint}, {"moveto", opMoveto, 2, kPoint},
    {"rmoveto", opRmoveto, 2, kPoint}, {"lineto", opLineto, 2, kPoint},
    {"rlineto", opRlineto, 2, kPoint}, {"curveto", opCurveto, 6, kThreePoints},
    {"rcurveto", opRcurveto, 6, kThreePoints},
    {"arc", arcOp<graphics::ArcDirection::CounterClockwise>, 5, kFiveNumbers},
    {"arcn", arcOp<graphics::ArcDirection::Clockwise>, 5, kFiveNumbers},
    {"arct", opArct, 5, kFiveNumbers}, {"arcto", opArcto, 5, kFiveNumbers},
    {"closepath", opClosepath}, {"flattenpath", opFlattenpath}, {"reversepath", opReversepath},
    {"pathbbox", opPathbbox}, {"pathforall", opPathforall, 4, {Proc, Proc, Proc, Proc}, CountFirst},
    {"clippath", opClippath}, {"initclip", opInitclip}, {"clip", opClip}, {"eoclip", opEoclip},
};

}  // namespace

Point deviceFixedPoint(Point d) {
  return {std::floor(d.x * 256.0 + 0.5) / 256.0, std::floor(d.y * 256.0 + 0.5) / 256.0};
}

void reportedUserBounds(const Path& path, size_t pointCount, const Matrix& ctm, Point& lo, Point& hi) {
  const auto& points = path.points();
  Point dlo = deviceFixedPoint(points[0]), dhi = dlo;
  for (size_t i = 0; i < pointCount; ++i) {
    Point p = deviceFixedPoint(points[i]);
    dlo = {std::min(dlo.x, p.x), std::min(dlo.y, p.y)};
    dhi = {std::max(dhi.x, p.x), std::max(dhi.y, p.y)};
  }
  graphics::mappedBounds(dlo, dhi, [&](Point d) { return inverseTransform(ctm, d); }, lo, hi);
}

void registerPathOperators(Interpreter& I) {
  I.registerOperators(kPathOperators);
  registerInternal(I, InternalOp::PathforallMark, "%pathforall_mark", opPathforallMark, MarkerKind::Loop);
  registerInternal(I, InternalOp::PathforallContinue, "%pathforall_continue", opPathforallContinue);
}

}  // namespace sinew::operators
