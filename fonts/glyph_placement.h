// Where a glyph's outline lands on the device, computed as Ghostscript 10 computes it, so that
// charpath, pathbbox and painted text agree with Ghostscript to the 1/64 pixel.
//
// Ghostscript does not transform a Type 1 outline by FontMatrix x CTM. It hands the glyph to
// FreeType (base/fapi_ft.c, base/gxfapi.c) with a character size and a transform whose
// product is that matrix only approximately: the matrix without resolution is cut to 16.16
// fixed point, split into a size of about 1 pt (`transform_decompose`), and the remaining
// transform is again a 16.16 product of two rounded numbers. For a 50 pt font at 150 dpi the
// glyph comes out 0.4% smaller than the exact matrix would make it, at 200 dpi 0.2% larger.
// FreeType then returns the outline in 26.6 pixels, which Ghostscript adds to the glyph origin
// (in 24.8 fixed point). docs/fonts.md describes the steps and how they were established.
#pragma once

#include <cstdint>

#include "graphics/geometry.h"
#include "graphics/path.h"

namespace sinew::fonts {

// What Ghostscript passes to FT_Set_Char_Size and FT_Set_Transform for one glyph matrix.
struct FreeTypeScaling {
  int64_t charWidth = 64, charHeight = 64;  // 26.6 points
  unsigned xResolution = 72, yResolution = 72;
  int64_t xx = 65536, xy = 0, yx = 0, yy = 65536;  // 16.16, FreeType's y axis up
};

class GlyphPlacement {
 public:
  // glyphToDevice maps glyph units (1000 to the em for Type 1) to device pixels, y down; its
  // translation is ignored. The resolutions are the device's, in dots per inch. A TrueType
  // font (whose glyph space has the em as unit) gives the units per em of its sfnt, which bound
  // the size Ghostscript asks FreeType for.
  GlyphPlacement(const graphics::Matrix& glyphToDevice, double xResolution, double yResolution,
                 unsigned unitsPerEm = 0);

  // False where Ghostscript itself leaves FreeType's scaling (16.16 overflow for huge glyphs,
  // a degenerate matrix): place() then applies the matrix exactly.
  bool followsGhostscript() const { return followsGhostscript_; }
  const FreeTypeScaling& scaling() const { return scaling_; }

  // The outline (glyph units) on the device with the glyph origin at `origin` (device pixels).
  graphics::Path place(const graphics::Path& glyph, graphics::Point origin) const;
  // An outline FreeType has already scaled (device pixels, relative to the origin: a TrueType
  // glyph loaded at scaling()) at `origin`, added in 24.8 fixed point as Ghostscript adds it.
  static graphics::Path placeScaled(const graphics::Path& offsets, graphics::Point origin);
  // One glyph-space point, relative to the origin, in device pixels.
  graphics::Point placeOffset(graphics::Point glyphPoint) const;

 private:
  graphics::Matrix exact_;
  FreeTypeScaling scaling_;
  int64_t scaledWidth_ = 0, scaledHeight_ = 0;  // FreeType's 26.6 pixels per em
  bool followsGhostscript_ = false;
};

}  // namespace sinew::fonts
