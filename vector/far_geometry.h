// Readers keep device coordinates in narrow formats: cairo (librsvg, and poppler's cairo
// back end) uses 24.8 fixed point, so a fill reaching a few million pixels away wraps around and
// covers the wrong area. Paths that reach far outside the page are therefore clipped to a box
// around it before they are written.
//
// How: the box is the page grown by four times its larger side on every side. Each subpath,
// closed as filling closes it, is clipped to the box one side at a time (Sutherland-Hodgman).
// Clipping a closed curve to a convex region leaves the winding number of every point inside
// the region unchanged, so both fill rules fill the same pixels on the page. Curves entirely
// inside the box stay curves; curves entirely outside become their chords (the curve and the
// chord lie in the curve's control hull, outside the box, so windings inside do not change);
// curves crossing the box edge are halved until the pieces are inside or outside, and at a
// depth limit taken as chords, far from the page anyway.
#pragma once

#include "graphics/display_list.h"

namespace sinew::vector {

struct Box {
  double minX = 0, minY = 0, maxX = 0, maxY = 0;
};

Box farBox(const graphics::Page& page);
// True if some point of `path` lies outside `box`. Paths must be finite.
bool reachesOutside(const graphics::Path& path, const Box& box);
// `path` clipped to `box` as described above.
graphics::Path clippedToBox(const graphics::Path& path, const Box& box);

// Calls use(p) with `path` itself when it stays inside `box`, else with its clipped copy;
// the common case copies nothing.
template <typename Use>
auto withPathInBox(const graphics::Path& path, const Box& box, Use&& use) {
  if (!reachesOutside(path, box)) return use(path);
  const graphics::Path clipped = clippedToBox(path, box);
  return use(clipped);
}

}  // namespace sinew::vector
