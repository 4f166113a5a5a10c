// What gs's bbox device prints for a page: the bounds of everything painted in a colour other
// than white (gs ignores white paint), clipped to the clip (not to the page, as gs), on the
// device's pixel grid (lower edges rounded down, upper edges up), in points. Rectangles and
// strokes give gs's numbers; curved outlines and text can differ in the last pixel.
#pragma once

#include <string>

#include "graphics/display_list.h"

namespace sinew::cli {

// "%%BoundingBox: llx lly urx ury\n%%HiResBoundingBox: ...\n", zeros for a page with no marks.
std::string boundingBoxComments(const graphics::Page& page);

}  // namespace sinew::cli
