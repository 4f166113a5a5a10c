// FreeType outlines as sinew paths: quadratic pieces become cubics, each contour closed.
#pragma once

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include "graphics/path.h"

namespace sinew::fonts {

// The outline in FreeType's own units (font units unscaled, 26.6 pixels scaled), y up.
graphics::Path outlineToPath(FT_Outline& outline);

// A scaled (26.6) outline as Ghostscript's FreeType bridge hands it over (base/fapi_ft.c), in
// 26.6 units: a quadratic's first cubic control is taken from the whole-pixel floor of its start
// point ((floor(start) + 2 control) / 3, as gs reads the start from its 32.32 current point
// shifted down by 32 bits), both controls cut to 1/256 pixel towards zero, and lines or curves
// that go nowhere are left out. charpath pathbbox of TrueType glyphs depends on it.
graphics::Path outlineToPathAsGhostscript(FT_Outline& outline);

}  // namespace sinew::fonts
