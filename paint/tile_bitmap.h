// A tiling pattern's cell as Ghostscript renders it on a raster device, which sinew copies there
// (vector output keeps the exact, resolution-free tiles of paint/tiling.h).
//
// Ghostscript does not paint each cell's fills on the page. It renders the cell once into a
// bitmap, its pattern cache, and copies that bitmap to whole-pixel positions (gsptype1.c,
// gxp1fill.c):
// - the bitmap is ceil(w) x ceil(h) pixels, w x h the device extent of the BBox, whose corner is
//   moved to the nearest pixel corner (the cell's content moves with it, by at most half a pixel);
// - when the steps are within half a pixel of the BBox extent (an axis-aligned pattern whose
//   cells abut), the steps are rounded to whole pixels, or for steps of 2 pixels or less the cell
//   is scaled to the bitmap;
// - cell (i, j) is copied at floor(i xstep + j ystep + corner), so a step of 4.15 pixels places
//   cells 4 or 5 pixels apart;
// - an uncoloured pattern's bitmap (PaintType 2, a 1-bit mask) is drawn without antialiasing, with
//   the fill adjustment of 0.5 ("any part of a pixel" paints it), and strokes thinner than a pixel
//   as one-pixel lines (gs's thin lines); a coloured one's is antialiased as the page is.
// So an uncoloured pattern's fill becomes the pixels it paints in the bitmap, kept as a path of
// whole-pixel rectangles (one per run of a row), which fills exactly those pixels at any
// whole-pixel offset; a coloured pattern's fill keeps its path, moved into the bitmap's pixel
// grid, and is painted at whole-pixel offsets, so each cell is antialiased alike.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "paint/tiling.h"

namespace sinew::paint {

// Bitmaps larger than this (pixels) are not made; such a pattern keeps its exact tiles.
inline constexpr int64_t kMaxTileBitmapPixels = int64_t{1} << 22;

struct TileBitmapItem {
  // In bitmap coordinates (pixel (x, y) is [x, x+1] x [y, y+1]): whole-pixel rectangles for an
  // uncoloured pattern, the recorded fill for a coloured one.
  Path path;
  graphics::FillRule rule = graphics::FillRule::NonZero;
  Color color;
  std::shared_ptr<const ClipChain> clip;  // the PaintProc's clips, in bitmap coordinates
};

struct TileBitmap {
  int width = 0, height = 0;
  Point corner;                 // device position of cell (0, 0)'s bitmap
  Point xStep, yStep;           // device steps between cells (rounded as gs rounds them)
  std::vector<TileBitmapItem> items;  // in painting order; empty items left out
  // A coloured pattern's cell clip in bitmap coordinates: the bitmap, and the BBox when some fill
  // reaches outside it.
  std::shared_ptr<const ClipChain> cellClip;

  // The device pixel where cell (i, j)'s bitmap starts.
  Point cellOrigin(int64_t i, int64_t j) const;
};

// The bitmap gs would make of the pattern's recorded tile; null when the pattern is too large for
// one (or its steps are degenerate).
std::shared_ptr<const TileBitmap> renderTileBitmap(const TilePattern& pattern);

// Paints `devicePath` with the bitmap's cells (clipped by the path, antialiased, over the state's
// clip), in the items' colours or, for an uncoloured pattern, the state's.
void paintTileBitmap(PagePainter& painter, const TilePattern& pattern, const TileBitmap& bitmap,
                     const DeviceGraphicsState& state, const Path& devicePath, graphics::FillRule rule);

}  // namespace sinew::paint
