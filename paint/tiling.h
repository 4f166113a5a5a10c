// Tiling patterns on the device (PLRM 4.9). The display list knows nothing of patterns: it holds
// fills under clips, so a pattern becomes fills.
//
// A pattern's PaintProc runs once (the interpreter runs it; see operators/pattern.cpp) with a
// TileRecorder as the page painter's capture. The recorder keeps each fill of the tile cell at the
// origin, in device space, with the clip chain that was in effect inside the PaintProc.
//
// Painting a path with the pattern then finds the tile cells, in pattern space, that overlap the
// path's bounds (within the current clip and the page), and for each cell emits the recorded
// fills translated by the cell's offset (i XStep, j YStep mapped to device space). Every emitted
// fill is clipped by the painted path itself (one clip node shared by all cells), then by the
// cell's BBox when some of the tile reaches outside it, then by the PaintProc's own clips, all
// on top of the current clip. The number of cells is bounded (kMaxTileCells, kMaxTileCellItems):
// a tiny step over a large area raises PaintLimitExceeded rather than looping without end.
//
// On a raster device the cells are painted as Ghostscript paints them, from a bitmap of the cell
// copied at whole pixels (paint/tile_bitmap.h); vector output gets the exact fills described here.
//
// Limits: images painted by a PaintProc are not recorded (as in skeletal pictures); TilingType 2
// and 3 are painted as 1 in vector output.
#pragma once

#include <memory>
#include <unordered_map>
#include <vector>

#include "paint/page_painter.h"

namespace sinew::paint {

inline constexpr int64_t kMaxTileCells = 1'000'000;
inline constexpr int64_t kMaxTileCellItems = 4'000'000;

struct TileItem {
  Path path;  // device space, the cell at the origin
  graphics::FillRule rule = graphics::FillRule::NonZero;
  Color color;
  std::shared_ptr<const ClipChain> clip;  // clips made inside the PaintProc (null: none)
  // Set when the fill is the outline of a stroke: its centre line, for gs's thin lines in a
  // TileBitmap.
  std::shared_ptr<const graphics::StrokeOrigin> stroke;
};

struct Shading;     // paint/shading.h
struct TileBitmap;  // paint/tile_bitmap.h

struct TilePattern {
  // A shading pattern (PatternType 2) paints this shading instead of tiles; `matrix` maps its
  // space to the device.
  std::shared_ptr<const Shading> shading;
  int paintType = 1;   // 1 coloured, 2 uncoloured (painted in the tint setcolor gave)
  int tilingType = 1;
  double bbox[4] = {0, 0, 0, 0};  // pattern space
  double xStep = 0, yStep = 0;
  Matrix matrix;                  // pattern space to device space, fixed by makepattern
  std::vector<TileItem> tile;     // empty until the PaintProc has been recorded
  bool tileInsideBBox = true;     // no fill reaches outside BBox: cells need no BBox clip
  // On a raster device, the tile as gs's pattern cache holds it (null: the exact tiles are painted).
  std::shared_ptr<const TileBitmap> bitmap;

  size_t byteSize() const;
  // Takes the recorded fills as the tile; `onPixels` (a raster device) also makes its bitmap.
  void setTile(std::vector<TileItem> items, bool onPixels = false);
};

// Records what a PaintProc fills, with the clip it fills under.
class TileRecorder final : public PaintCapture {
 public:
  std::vector<TileItem> items;
  void fill(const Path& devicePath, graphics::FillRule rule, Color color,
            const std::shared_ptr<const ClipChain>& clip) override {
    items.push_back({devicePath, rule, color, clip, nullptr});
  }
  void fillStroke(const Path& outline, const Path& strokedPath, const Matrix& ctm,
                  const graphics::StrokeStyle& style, Color color,
                  const std::shared_ptr<const ClipChain>& clip) override {
    items.push_back({outline, graphics::FillRule::NonZero, color, clip,
                     std::make_shared<const graphics::StrokeOrigin>(graphics::StrokeOrigin{strokedPath, ctm, style})});
  }
};

// The cells i (in [first, last]) whose extent [b0, b1] + i step meets [u0, u1]; false when none.
// Throws PaintLimitExceeded when the range is beyond any page.
bool tileCellRange(double u0, double u1, double b0, double b1, double step, int64_t& first, int64_t& last);

// The cells, in pattern space, that painting `devicePath` meets (within the clip and page); false
// when none. Throws PaintLimitExceeded beyond kMaxTileCells (or kMaxTileCellItems fills): a
// budget on the pattern's own cells, whatever the device makes of them.
struct PatternCells {
  int64_t i0 = 0, i1 = -1, j0 = 0, j1 = -1;
};
bool patternCells(const PagePainter& painter, const TilePattern& pattern, const DeviceGraphicsState& state,
                  const Path& devicePath, PatternCells& cells);

// The clip of a pattern's fills: the painted path, over the state's clip.
std::shared_ptr<const ClipChain> paintedRegion(const DeviceGraphicsState& state, const Path& devicePath,
                                               graphics::FillRule rule);

// Paints `devicePath` with the pattern's tiles, under the state's clip (uncoloured patterns in the
// state's device colour).
void paintTiled(PagePainter& painter, const TilePattern& pattern, const DeviceGraphicsState& state,
                const Path& devicePath, graphics::FillRule rule);

// A PaintProc's clip chain mapped by `m` and put on top of `base`; `done` keeps the nodes already
// mapped, so that chains sharing nodes keep sharing them.
std::shared_ptr<const ClipChain> transformedClipChain(
    const std::shared_ptr<const ClipChain>& chain, const Matrix& m, const std::shared_ptr<const ClipChain>& base,
    std::unordered_map<const ClipChain*, std::shared_ptr<const ClipChain>>& done);

// The device-space box a fill can reach: the path's bounds within the clip (and the page);
// false when it is empty.
bool paintedBox(const PagePainter& painter, const DeviceGraphicsState& state, const Path& path, Point& lo,
                Point& hi);

}  // namespace sinew::paint
