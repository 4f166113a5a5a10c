#include "fonts/freetype_outline.h"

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

}  // namespace

graphics::Path outlineToPath(FT_Outline& outline) {
  graphics::Path path;
  OutlineSink sink{&path, {}, false};
  FT_Outline_Funcs funcs{sinkMoveTo, sinkLineTo, sinkConicTo, sinkCubicTo, 0, 0};
  if (FT_Outline_Decompose(&outline, &funcs, &sink) != 0) return {};
  if (sink.contourOpen) path.close();
  return path;
}


}  // namespace sinew::fonts
