// TileBitmap: a pattern cell as Ghostscript's pattern cache holds it on a raster device - the
// bitmap's size and corner, whole-pixel cell positions computed in single precision, whole-pixel
// steps for abutting cells, "any part of a pixel" fills and one-pixel thin lines for uncoloured
// patterns, and antialiased fills moved onto the pixel grid for coloured ones.
#include <gtest/gtest.h>

#include <set>

#include "graphics/path_ops.h"
#include "paint/tile_bitmap.h"

namespace sinew::paint {
namespace {

// Device pixels (x, y) that a path of whole-pixel rectangles covers, moved by (dx, dy).
std::set<std::pair<int, int>> pixelsOf(const Path& rects, int dx = 0, int dy = 0) {
  std::set<std::pair<int, int>> pixels;
  const auto& pts = rects.points();
  for (size_t k = 0; k + 3 < pts.size(); k += 4)
    for (int y = int(pts[k].y); y < int(pts[k + 2].y); ++y)
      for (int x = int(pts[k].x); x < int(pts[k + 1].x); ++x) pixels.insert({x + dx, y + dy});
  return pixels;
}

TilePattern uncoloured(const Matrix& matrix, double bbox, double step) {
  TilePattern p;
  p.paintType = 2;
  p.bbox[2] = p.bbox[3] = bbox;
  p.xStep = p.yStep = step;
  p.matrix = matrix;
  return p;
}

// latex-tikz-patterns at 100 dpi rendered 20 dB against gs while sinew placed each cell at its
// exact 4.15-pixel step: gs copies its cell bitmap at floor(i step + corner).
TEST(TileBitmap, CellsLandOnWholePixelsAsGsPlacesThem) {
  const float scale = 100.0f / 72;
  TilePattern p = uncoloured(Matrix{scale, 0, 0, -scale, 0, 1100}, 3.9851, 2.98883);
  p.bbox[0] = p.bbox[1] = -0.99628;
  TileItem item;
  graphics::appendRect(item.path, p.matrix, 0, 0, 1, 1);
  p.setTile({item}, true);
  ASSERT_TRUE(p.bitmap);
  EXPECT_EQ(p.bitmap->width, 7);  // ceil(4.98 x 100/72 = 6.92)
  std::vector<double> xs;
  for (int i = 0; i < 5; ++i) xs.push_back(p.bitmap->cellOrigin(i, 0).x);
  EXPECT_EQ(xs, (std::vector<double>{-1, 3, 7, 11, 15}));  // 4.15-pixel steps, floored
  EXPECT_EQ(p.bitmap->cellOrigin(5, 0).x, 19);
  EXPECT_EQ(p.bitmap->cellOrigin(10, 0).x, 40);  // -1 + floor(41.5)
}

// 12 x 150/72 is 24.999999 in double and 25 in float: gs's cells are 25 pixels apart.
TEST(TileBitmap, StepsAreComputedInSinglePrecision) {
  const float scale = 150.0f / 72;
  TilePattern p = uncoloured(Matrix{scale, 0, 0, scale, 0, 0}, 16, 12);
  p.bbox[0] = p.bbox[1] = -4;
  TileItem item;
  graphics::appendRect(item.path, p.matrix, 0, 0, 1, 1);
  p.setTile({item}, true);
  ASSERT_TRUE(p.bitmap);
  EXPECT_EQ(p.bitmap->cellOrigin(0, 0).x, -8);
  EXPECT_EQ(p.bitmap->cellOrigin(1, 0).x, 17);
  EXPECT_EQ(p.bitmap->cellOrigin(4, 0).x, 92);
}

// Cells that abut (step within half a pixel of the BBox) get whole-pixel steps.
TEST(TileBitmap, AbuttingCellsStepWholePixels) {
  TilePattern p = uncoloured(Matrix::scaling(100.0 / 72, 100.0 / 72), 20, 20);  // 27.78 pixels
  TileItem item;
  graphics::appendRect(item.path, p.matrix, 0, 0, 10, 10);
  p.setTile({item}, true);
  ASSERT_TRUE(p.bitmap);
  EXPECT_EQ(p.bitmap->xStep.x, 28);
  EXPECT_EQ(p.bitmap->cellOrigin(3, 0).x, 84);
}

// An uncoloured fill paints every pixel it reaches; a stroke under a pixel wide is gs's one-pixel
// line, one pixel per row of a steep line.
TEST(TileBitmap, UncolouredFillsAndThinLinesAreAliased) {
  TilePattern p = uncoloured(Matrix(), 10, 10);
  TileItem square;
  graphics::appendRect(square.path, Matrix(), 1.2, 1.2, 1.6, 0.6);  // reaches pixels 1-2 x 1
  TileItem line;
  auto centre = std::make_shared<graphics::StrokeOrigin>();
  centre->devicePath.moveTo({5.5, 0});
  centre->devicePath.lineTo({5.5, 10});
  centre->style.lineWidth = 0.5;
  line.stroke = centre;
  graphics::appendRect(line.path, Matrix(), 5.25, 0, 0.5, 10);  // the outline, which the bitmap ignores
  p.setTile({square, line}, true);
  ASSERT_TRUE(p.bitmap);
  ASSERT_EQ(p.bitmap->items.size(), 2u);
  EXPECT_EQ(pixelsOf(p.bitmap->items[0].path), (std::set<std::pair<int, int>>{{1, 1}, {2, 1}}));
  std::set<std::pair<int, int>> column;
  for (int y = 0; y < 10; ++y) column.insert({5, y});
  EXPECT_EQ(pixelsOf(p.bitmap->items[1].path), column);
}

// A coloured pattern's fills keep their antialiased paths, moved by the BBox corner's rounding
// (here 0.3 pixel to the left), and each cell is clipped to the bitmap.
TEST(TileBitmap, ColouredFillsKeepTheirPathsOnThePixelGrid) {
  TilePattern p = uncoloured(Matrix::translation(0.3, 0), 10, 10);
  p.paintType = 1;
  TileItem item;
  graphics::appendRect(item.path, p.matrix, 2, 2, 3, 3);
  p.setTile({item}, true);
  ASSERT_TRUE(p.bitmap);
  ASSERT_EQ(p.bitmap->items.size(), 1u);
  Point lo, hi;
  p.bitmap->items[0].path.bounds(lo, hi);
  EXPECT_DOUBLE_EQ(lo.x, 2);
  EXPECT_DOUBLE_EQ(hi.x, 5);
  EXPECT_EQ(p.bitmap->cellOrigin(1, 0).x, 10);
  ASSERT_TRUE(p.bitmap->cellClip);
}

TEST(TileBitmap, VectorOutputKeepsExactTiles) {
  TilePattern p = uncoloured(Matrix(), 10, 10);
  TileItem item;
  graphics::appendRect(item.path, Matrix(), 0, 0, 5, 5);
  p.setTile({item});
  EXPECT_FALSE(p.bitmap);
}

}  // namespace
}  // namespace sinew::paint
