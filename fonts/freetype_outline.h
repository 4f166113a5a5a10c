// FreeType outlines as sinew paths: quadratic pieces become cubics, each contour closed.
#pragma once

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include "graphics/path.h"

namespace sinew::fonts {

// The outline in FreeType's own units (font units unscaled, 26.6 pixels scaled), y up.
graphics::Path outlineToPath(FT_Outline& outline);

}  // namespace sinew::fonts
