// Painting operators (PLRM 8.1 "Painting Operators"): fill, stroke, rectangles, erasepage, and
// the sampled images (image, imagemask, colorimage). Image data from procedures is gathered by a
// continuation on the execution stack, so a data procedure never runs under C++ recursion.
#include <cmath>

#include "graphics/path_ops.h"
#include "graphics/stroke.h"
#include "interp/dict.h"
#include "operators/graphics_state.h"
#include "operators/internal.h"
#include "operators/paint.h"

namespace sinew::operators {

using namespace interp;

namespace {

GraphicsContext& G(Interpreter& I) { return graphicsOf(I); }

void fillCurrent(Interpreter& I, graphics::FillRule rule) {
  auto& g = G(I);
  if (g.charpath) g.charpath->path.append(g.gs.path);
  else g.fillPath(g.gs.path, rule);
  g.gs.path.clear();
}

// - fill -  /  - eofill -
void opFill(Interpreter& I) { fillCurrent(I, graphics::FillRule::NonZero); }
void opEofill(Interpreter& I) { fillCurrent(I, graphics::FillRule::EvenOdd); }

}  // namespace

Path strokeOutlineOfCurrentPath(Interpreter& I) {
  auto& g = G(I);
  // The outline is made outside the VM, and it has up to 8 segments for each of the path's (a
  // strokepath of a strokepath grows 8 times): room for it must be there before it is made.
  I.checkDeadline();
  constexpr size_t kOutlineGrowth = 8;
  g.checkMemory(kOutlineGrowth * (g.gs.path.points().size() * sizeof(Point) + g.gs.path.verbs().size()));
  return graphics::strokeOutline(g.gs.path, g.gs.stroke, g.gs.ctm, g.flatnessTolerance());
}

namespace {

// - stroke -
void opStroke(Interpreter& I) {
  auto& g = G(I);
  if (g.gs.skeletalStroke.type != Type::Null && g.skeletalStrokeHook) {
    g.skeletalStrokeHook(I, false);
    return;
  }
  if (g.charpath) g.charpath->path.append(g.charpath->strokeOutlines ? strokeOutlineOfCurrentPath(I) : g.gs.path);
  else g.fillStrokeOutline(strokeOutlineOfCurrentPath(I), g.gs.path, g.gs.ctm);
  g.gs.path.clear();
}

// - strokepath -
void opStrokepath(Interpreter& I) {
  auto& g = G(I);
  if (g.gs.skeletalStroke.type != Type::Null && g.skeletalStrokeHook) {
    g.skeletalStrokeHook(I, true);
    return;
  }
  g.gs.path = strokeOutlineOfCurrentPath(I);
}

}  // namespace

// Rectangle operands: x y w h, or a numeric array of 4n numbers, or an encoded number string.
std::vector<std::array<double, 4>> rectangleOperands(Interpreter& I, size_t& consumed) {
  std::vector<std::array<double, 4>> rects;
  Object& top = I.operand(0);
  if (top.isArrayLike()) {
    checkReadable(top);
    if (top.size % 4) throwError(ErrorCode::rangecheck);
    for (uint32_t i = 0; i < top.size; i += 4) {
      std::array<double, 4> r;
      for (int k = 0; k < 4; ++k) {
        const Object& e = arrayData(top)[i + k];
        if (!e.isNumber()) throwError(ErrorCode::typecheck);
        r[k] = e.number();
      }
      rects.push_back(r);
    }
    consumed = 1;
  } else {
    // Checked from the top down, as Ghostscript does: `null rectfill` is a typecheck.
    double h = I.numberOperand(0), w = I.numberOperand(1), y = I.numberOperand(2), x = I.numberOperand(3);
    rects.push_back({x, y, w, h});
    consumed = 4;
  }
  return rects;
}

namespace {

// x y width height rectfill -  ;  numarray rectfill -
void opRectfill(Interpreter& I) {
  size_t n;
  auto rects = rectangleOperands(I, n);
  auto& g = G(I);
  Path p;
  for (auto& r : rects) graphics::appendRect(p, g.gs.ctm, r[0], r[1], r[2], r[3]);
  g.fillPath(p, graphics::FillRule::NonZero);
  I.pop(n);
}

// x y width height rectstroke -  ;  ... matrix rectstroke -
void opRectstroke(Interpreter& I) {
  auto& g = G(I);
  Matrix extra;
  // A six-element array on top is the matrix form (rectangle arrays hold 4n numbers).
  if (I.count() > 1 && I.operand(0).isArrayLike() && I.operand(0).size == 6) {
    extra = matrixFromArray(I.operand(0));
    I.pop();
  }
  size_t n;
  auto rects = rectangleOperands(I, n);
  Matrix ctm = concat(extra, g.gs.ctm);
  Path p;
  for (auto& r : rects) graphics::appendRect(p, g.gs.ctm, r[0], r[1], r[2], r[3]);
  g.fillStrokeOutline(graphics::strokeOutline(p, g.gs.stroke, ctm, g.flatnessTolerance()), p, ctm);
  I.pop(n);
}

// x y width height rectclip -  ;  numarray rectclip -
void opRectclip(Interpreter& I) {
  size_t n;
  auto rects = rectangleOperands(I, n);
  auto& g = G(I);
  Path clip;
  for (auto& r : rects) graphics::appendRect(clip, g.gs.ctm, r[0], r[1], r[2], r[3]);
  intersectClip(I, std::move(clip), graphics::FillRule::NonZero);
  g.gs.path.clear();
  I.pop(n);
}

// - erasepage -
void opErasepage(Interpreter& I) {
  auto& g = G(I);
  g.page.items.clear();
}

// The rectangle operators take four numbers or one array (or encoded string).
const OperatorDef kPaintOperators[] = {
    {"fill", opFill}, {"eofill", opEofill}, {"stroke", opStroke}, {"strokepath", opStrokepath},
    {"rectfill", opRectfill, 1}, {"rectstroke", opRectstroke, 1}, {"rectclip", opRectclip, 1},
    {"erasepage", opErasepage},
};

}  // namespace

void registerPaintOperators(Interpreter& I) {
  I.registerOperators(kPaintOperators);
  registerImageOperators(I);
}

}  // namespace sinew::operators
