// The box of the marks a page paints, as Ghostscript's bbox device and eps2write report it for
// %%BoundingBox: the union of every drawable item's extent (fills flattened finely, so curves
// count where they go, not where their control points are; images as their transformed sample
// grid), each cut to the bounds of its clip chain and all of it to the page.
#pragma once

#include <optional>

#include "vector/drawable.h"
#include "vector/far_geometry.h"

namespace sinew::vector {

// In device pixels; nullopt when nothing is painted on the page.
std::optional<Box> paintedBounds(const DrawableItems& drawable);

}  // namespace sinew::vector
