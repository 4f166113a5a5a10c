#include "fonts/freetype_outline.h"

#include <cmath>

namespace sinew::fonts {

namespace {

struct OutlineSink {
  graphics::Path* path;
  graphics::Point current;
  bool contourOpen = false;
};

graphics::Point toPoint(const FT_Vector* v) {
  return {static_cast<double>(v->x), static_cast<double>(v->y)};
}

int sinkMoveTo(const FT_Vector* to, void* user) {
  auto* sink = static_cast<OutlineSink*>(user);
  if (sink->contourOpen) sink->path->close();
  sink->current = toPoint(to);
  sink->path->moveTo(sink->current);
  sink->contourOpen = true;
  return 0;
}

int sinkLineTo(const FT_Vector* to, void* user) {
  auto* sink = static_cast<OutlineSink*>(user);
  sink->current = toPoint(to);
  sink->path->lineTo(sink->current);
  return 0;
}

// A quadratic becomes the cubic with controls 2/3 of the way to its control point.
int sinkConicTo(const FT_Vector* control, const FT_Vector* to, void* user) {
  auto* sink = static_cast<OutlineSink*>(user);
  graphics::Point q = toPoint(control);
  graphics::Point end = toPoint(to);
  sink->path->cubicTo(lerp(sink->current, q, 2.0 / 3.0), lerp(end, q, 2.0 / 3.0), end);
  sink->current = end;
  return 0;
}

int sinkCubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  auto* sink = static_cast<OutlineSink*>(user);
  sink->current = toPoint(to);
  sink->path->cubicTo(toPoint(c1), toPoint(c2), sink->current);
  return 0;
}

// Ghostscript's decomposition callbacks (fapi_ft.c: move_to, line_to, conic_to, cubic_to). A
// contour's moveto is held until something is drawn from it: gs's path replaces a moveto that
// another moveto follows, so a contour of one point (a hinting anchor) is no part of the outline.
struct GhostscriptSink {
  graphics::Path* path;
  FT_Vector current{0, 0};  // the last point taken, in 26.6
  bool movePending = false;
  bool contourOpen = false;

  // Before a segment is drawn.
  void draw() {
    if (!movePending) return;
    path->moveTo(toPoint(&current));
    movePending = false;
    contourOpen = true;
  }
};

bool samePoint(const FT_Vector& a, const FT_Vector& b) { return a.x == b.x && a.y == b.y; }

// gs's float2fixed: a pixel coordinate cut to 1/256 towards zero; returned in 26.6 units.
double fixedCut(double pixels) { return std::trunc(pixels * 256.0) / 256.0 * 64.0; }

int gsMoveTo(const FT_Vector* to, void* user) {
  auto* sink = static_cast<GhostscriptSink*>(user);
  if (sink->contourOpen) sink->path->close();
  sink->contourOpen = false;
  sink->current = *to;
  sink->movePending = true;
  return 0;
}

int gsLineTo(const FT_Vector* to, void* user) {
  auto* sink = static_cast<GhostscriptSink*>(user);
  if (samePoint(sink->current, *to)) return 0;
  sink->draw();
  sink->current = *to;
  sink->path->lineTo(toPoint(to));
  return 0;
}

int gsConicTo(const FT_Vector* control, const FT_Vector* to, void* user) {
  auto* sink = static_cast<GhostscriptSink*>(user);
  if (samePoint(sink->current, *control) && samePoint(sink->current, *to)) return 0;
  sink->draw();
  const double startX = std::floor(sink->current.x / 64.0), startY = std::floor(sink->current.y / 64.0);
  const double cx = control->x / 64.0, cy = control->y / 64.0, x = to->x / 64.0, y = to->y / 64.0;
  sink->path->cubicTo({fixedCut((startX + cx * 2) / 3), fixedCut((startY + cy * 2) / 3)},
                      {fixedCut((x + cx * 2) / 3), fixedCut((y + cy * 2) / 3)}, toPoint(to));
  sink->current = *to;
  return 0;
}

int gsCubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  auto* sink = static_cast<GhostscriptSink*>(user);
  if (samePoint(sink->current, *c1) && samePoint(sink->current, *c2) && samePoint(sink->current, *to)) return 0;
  sink->draw();
  sink->current = *to;
  sink->path->cubicTo(toPoint(c1), toPoint(c2), toPoint(to));
  return 0;
}

}  // namespace

graphics::Path outlineToPathAsGhostscript(FT_Outline& outline) {
  graphics::Path path;
  GhostscriptSink sink{&path};
  FT_Outline_Funcs funcs{gsMoveTo, gsLineTo, gsConicTo, gsCubicTo, 0, 0};
  if (FT_Outline_Decompose(&outline, &funcs, &sink) != 0) return {};
  if (sink.contourOpen) path.close();
  return path;
}

graphics::Path outlineToPath(FT_Outline& outline) {
  graphics::Path path;
  OutlineSink sink{&path, {}, false};
  FT_Outline_Funcs funcs{sinkMoveTo, sinkLineTo, sinkConicTo, sinkCubicTo, 0, 0};
  if (FT_Outline_Decompose(&outline, &funcs, &sink) != 0) return {};
  if (sink.contourOpen) path.close();
  return path;
}

}  // namespace sinew::fonts
