#include "paint/tile_bitmap.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "graphics/flatten.h"
#include "graphics/path_ops.h"

namespace sinew::paint {

namespace {

// The pixels of a bitmap a fill or line paints, row-major, 1 where painted.
class PixelMask {
 public:
  PixelMask(int width, int height) : width_(width), height_(height), bits_(size_t(width) * size_t(height), 0) {}
  int width() const { return width_; }
  int height() const { return height_; }
  void set(int64_t x, int64_t y) {
    if (x >= 0 && y >= 0 && x < width_ && y < height_) bits_[size_t(y) * size_t(width_) + size_t(x)] = 1;
  }
  void setRun(int64_t y, int64_t x0, int64_t x1) {  // [x0, x1)
    if (y < 0 || y >= height_) return;
    x0 = std::max<int64_t>(x0, 0);
    x1 = std::min<int64_t>(x1, width_);
    for (int64_t x = x0; x < x1; ++x) bits_[size_t(y) * size_t(width_) + size_t(x)] = 1;
  }
  bool at(int x, int y) const { return bits_[size_t(y) * size_t(width_) + size_t(x)] != 0; }
  void intersect(const PixelMask& other) {
    for (size_t k = 0; k < bits_.size(); ++k) bits_[k] &= other.bits_[k];
  }
  // One rectangle per run of painted pixels in a row.
  Path runs() const {
    Path path;
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_;) {
        if (!at(x, y)) { ++x; continue; }
        int end = x;
        while (end < width_ && at(end, y)) ++end;
        path.moveTo({double(x), double(y)});
        path.lineTo({double(end), double(y)});
        path.lineTo({double(end), double(y + 1)});
        path.lineTo({double(x), double(y + 1)});
        path.close();
        x = end;
      }
    return path;
  }

 private:
  int width_, height_;
  std::vector<uint8_t> bits_;
};

// Fills `path` with gs's fill adjustment of 0.5: every pixel some part of the shape reaches is
// painted. Each row is sampled on eight lines across it; on each, the spans inside the shape (by
// its rule) paint the pixels they overlap.
void fillAnyPartOfPixel(const Path& path, graphics::FillRule rule, PixelMask& mask) {
  std::vector<std::vector<Point>> contours;
  graphics::flattenToContours(path, 0.05, contours);
  struct Crossing {
    double x;
    int winding;
  };
  std::vector<Crossing> crossings;
  constexpr int kSamplesPerRow = 8;
  for (int y = 0; y < mask.height(); ++y) {
    for (int s = 0; s < kSamplesPerRow; ++s) {
      const double line = y + (s + 0.5) / kSamplesPerRow;
      crossings.clear();
      for (const auto& contour : contours)
        for (size_t k = 0; k < contour.size(); ++k) {
          Point p = contour[k], q = contour[(k + 1) % contour.size()];
          if (p.y == q.y) continue;
          const int winding = p.y < q.y ? 1 : -1;
          if (p.y > q.y) std::swap(p, q);
          if (line < p.y || line >= q.y) continue;
          crossings.push_back({p.x + (line - p.y) * (q.x - p.x) / (q.y - p.y), winding});
        }
      std::sort(crossings.begin(), crossings.end(), [](const Crossing& a, const Crossing& b) { return a.x < b.x; });
      int winding = 0;
      for (size_t k = 0; k + 1 < crossings.size(); ++k) {
        winding += crossings[k].winding;
        const bool inside = rule == graphics::FillRule::EvenOdd ? (winding & 1) != 0 : winding != 0;
        const double x0 = crossings[k].x, x1 = crossings[k + 1].x;
        if (inside && x1 > x0 && std::isfinite(x0) && std::isfinite(x1))
          mask.setRun(y, static_cast<int64_t>(std::floor(std::max(x0, -1.0))),
                      static_cast<int64_t>(std::ceil(std::min(x1, mask.width() + 1.0))));
      }
    }
  }
}

int pixelOf(double v) { return static_cast<int>(std::floor(std::clamp(v, -1e6, 1e6))); }

// gs's one-pixel line from a to b (gx_default_draw_thin_line with a fill adjustment): along the
// major axis, every pixel whose centre lies within the segment gets the one pixel the line crosses
// there; an end pixel whose centre lies just beyond the segment, within half a pixel diagonally
// of the end, is painted too.
void drawThinLine(Point a, Point b, PixelMask& mask) {
  const bool vertical = std::fabs(b.x - a.x) <= std::fabs(b.y - a.y);
  // Work in (major, minor) coordinates; set() swaps back.
  auto major = [&](Point p) { return vertical ? p.y : p.x; };
  auto minor = [&](Point p) { return vertical ? p.x : p.y; };
  auto set = [&](int majorPixel, int minorPixel) {
    if (vertical) mask.set(minorPixel, majorPixel);
    else mask.set(majorPixel, minorPixel);
  };
  if (major(a) > major(b)) std::swap(a, b);
  const double m0 = major(a), m1 = major(b), n0 = minor(a), n1 = minor(b);
  if (!std::isfinite(m0) || !std::isfinite(m1) || !std::isfinite(n0) || !std::isfinite(n1)) return;
  auto endPixel = [&](double m, double n, bool atEnd) {
    const double dm = std::floor(m) + 0.5 - m;  // > 0: the pixel's centre lies beyond m
    const double dn = std::fabs(std::floor(n) + 0.5 - n);
    const double beyond = atEnd ? dm : -dm;
    if (beyond > 0 && beyond <= 0.5 && (n0 == n1 || beyond + dn <= 0.5)) set(pixelOf(m), pixelOf(n));
  };
  endPixel(m1, n1, true);
  endPixel(m0, n0, false);
  const int first = pixelOf(m0 + 0.5), last = pixelOf(m1 + 0.5);  // centres in [m0, m1)
  for (int k = first; k < last; ++k) {
    const double centre = k + 0.5;
    const double n = m1 > m0 ? n0 + (centre - m0) * (n1 - n0) / (m1 - m0) : n0;
    set(k, pixelOf(n));
  }
}

// The largest factor by which `m` stretches a length: a stroke is thin when its half width so
// stretched is under half a pixel (gs's always_thin).
double maxStretch(const Matrix& m) {
  const double sum = m.a * m.a + m.b * m.b + m.c * m.c + m.d * m.d;
  const double root = std::sqrt(((m.b + m.c) * (m.b + m.c) + (m.a - m.d) * (m.a - m.d)) *
                                ((m.b - m.c) * (m.b - m.c) + (m.a + m.d) * (m.a + m.d)));
  return std::sqrt((sum + root) / 2);
}

bool isThinStroke(const graphics::StrokeOrigin& stroke) {
  return stroke.style.dashArray.empty() && maxStretch(stroke.ctm) * stroke.style.lineWidth / 2 < 0.5;
}

// A stroke's centre line as gs's thin lines: each segment of it (curves flattened), and a subpath
// of one point as the pixel holding it.
void drawThinPath(const Path& path, PixelMask& mask) {
  std::vector<Point> points;
  for (const graphics::Segment& s : graphics::segmentsOf(path)) {
    switch (s.verb) {
      case graphics::Verb::Move: break;
      case graphics::Verb::Line: drawThinLine(s.start, s.points[0], mask); break;
      case graphics::Verb::Cubic:
        points.clear();
        graphics::flattenCubic(s.start, s.points[0], s.points[1], s.points[2], 0.05, points, 0, 1024);
        for (size_t k = 0; k < points.size(); ++k) drawThinLine(k ? points[k - 1] : s.start, points[k], mask);
        break;
      case graphics::Verb::Close: drawThinLine(s.start, s.subpathStart, mask); break;
    }
  }
}

// An uncoloured pattern's fills as the pixels gs's 1-bit tile gets of them.
void drawUncolouredMasks(const TilePattern& p, const Matrix& toBitmap, const Path& bboxPath, TileBitmap& bitmap) {
  PixelMask bboxMask(bitmap.width, bitmap.height);
  fillAnyPartOfPixel(bboxPath, graphics::FillRule::NonZero, bboxMask);
  for (const TileItem& item : p.tile) {
    PixelMask mask(bitmap.width, bitmap.height);
    if (item.stroke && isThinStroke(*item.stroke)) drawThinPath(item.stroke->devicePath.transformed(toBitmap), mask);
    else fillAnyPartOfPixel(item.path.transformed(toBitmap), item.rule, mask);
    mask.intersect(bboxMask);
    for (const ClipChain* c = item.clip.get(); c; c = c->parent.get()) {
      PixelMask clip(bitmap.width, bitmap.height);
      fillAnyPartOfPixel(c->path.transformed(toBitmap), c->rule, clip);
      mask.intersect(clip);
    }
    Path pixels = mask.runs();
    if (!pixels.empty()) bitmap.items.push_back({std::move(pixels), graphics::FillRule::NonZero, item.color, nullptr});
  }
}

// A coloured pattern's fills moved into the bitmap's pixel grid, with the cell's clip.
void keepColouredFills(const TilePattern& p, const Matrix& toBitmap, const Path& bboxPath, TileBitmap& bitmap) {
  auto box = std::make_shared<ClipChain>();
  graphics::appendRect(box->path, Matrix(), 0, 0, bitmap.width, bitmap.height);
  if (!p.tileInsideBBox) {
    auto inner = std::make_shared<ClipChain>();
    inner->parent = box;
    inner->path = bboxPath;
    box = inner;
  }
  bitmap.cellClip = box;
  std::unordered_map<const ClipChain*, std::shared_ptr<const ClipChain>> moved;
  for (const TileItem& item : p.tile)
    bitmap.items.push_back({item.path.transformed(toBitmap), item.rule, item.color,
                            transformedClipChain(item.clip, toBitmap, nullptr, moved)});
}

}  // namespace

// In single precision, as gs computes it: with steps like 12 x 150/72 = 24.999999 in double but
// 25 in float, the cells fall on the pixels gs's do.
Point TileBitmap::cellOrigin(int64_t i, int64_t j) const {
  const float fi = static_cast<float>(i), fj = static_cast<float>(j);
  return {std::floor(static_cast<float>(xStep.x) * fi + static_cast<float>(yStep.x) * fj + static_cast<float>(corner.x)),
          std::floor(static_cast<float>(xStep.y) * fi + static_cast<float>(yStep.y) * fj + static_cast<float>(corner.y))};
}

std::shared_ptr<const TileBitmap> renderTileBitmap(const TilePattern& p) {
  auto inverse = p.matrix.inverted();
  if (!inverse) return nullptr;
  auto deviceBox = [&](const Matrix& m, Point& lo, Point& hi) {
    graphics::mappedBounds({p.bbox[0], p.bbox[1]}, {p.bbox[2], p.bbox[3]}, [&](Point u) { return m.apply(u); },
                           lo, hi);
  };
  // The BBox's corner to the nearest pixel corner.
  Matrix cell = p.matrix;
  Point lo, hi;
  deviceBox(cell, lo, hi);
  cell.tx -= lo.x - std::floor(lo.x + 0.5);
  cell.ty -= lo.y - std::floor(lo.y + 0.5);
  deviceBox(cell, lo, hi);
  const double boxWidth = hi.x - lo.x, boxHeight = hi.y - lo.y;
  if (!(boxWidth * boxHeight <= double(kMaxTileBitmapPixels))) return nullptr;
  auto bitmap = std::make_shared<TileBitmap>();
  bitmap->width = static_cast<int>(std::ceil(boxWidth));
  bitmap->height = static_cast<int>(std::ceil(boxHeight));
  auto product = [](double step, double coefficient) {
    return double(static_cast<float>(step) * static_cast<float>(coefficient));  // gs's float step matrix
  };
  bitmap->xStep = {product(p.xStep, p.matrix.a), product(p.xStep, p.matrix.b)};
  bitmap->yStep = {product(p.yStep, p.matrix.c), product(p.yStep, p.matrix.d)};
  // Abutting axis-aligned cells: whole-pixel steps (gs's ADJUST_AS_ADOBE).
  const double stepX = std::fabs(bitmap->xStep.x), stepY = std::fabs(bitmap->yStep.y);
  if (p.tilingType != 2 && p.matrix.b == 0 && p.matrix.c == 0 && std::fabs(stepX - boxWidth) < 0.5 &&
      std::fabs(stepY - boxHeight) < 0.5) {
    double scaleX = 1, scaleY = 1;
    auto rounded = [](double step, int size, double& scale) {
      if (step > 2) return std::floor(step + 0.5);
      scale = size / step;
      return double(size);
    };
    bitmap->xStep.x = std::copysign(rounded(stepX, bitmap->width, scaleX), bitmap->xStep.x);
    bitmap->yStep.y = std::copysign(rounded(stepY, bitmap->height, scaleY), bitmap->yStep.y);
    cell = graphics::concat(Matrix::scaling(scaleX, scaleY), cell);
    deviceBox(cell, lo, hi);
  }
  bitmap->corner = lo;
  if (bitmap->width <= 0 || bitmap->height <= 0) return bitmap;  // an empty pattern paints nothing

  // Recorded device space (under p.matrix) to bitmap pixels.
  Matrix toBitmap = graphics::concat(*inverse, cell);
  toBitmap.tx -= lo.x;
  toBitmap.ty -= lo.y;
  Path bboxPath;
  graphics::appendRect(bboxPath, p.matrix, p.bbox[0], p.bbox[1], p.bbox[2] - p.bbox[0], p.bbox[3] - p.bbox[1]);
  bboxPath = bboxPath.transformed(toBitmap);
  if (p.paintType == 1) keepColouredFills(p, toBitmap, bboxPath, *bitmap);
  else drawUncolouredMasks(p, toBitmap, bboxPath, *bitmap);
  return bitmap;
}

void paintTileBitmap(PagePainter& painter, const TilePattern& p, const TileBitmap& bitmap,
                     const DeviceGraphicsState& state, const Path& devicePath, graphics::FillRule rule) {
  Point lo, hi;
  PatternCells budget;  // the pattern's own cells: a 0.001-point cell stays a limitcheck
  if (bitmap.items.empty() || !patternCells(painter, p, state, devicePath, budget) ||
      !paintedBox(painter, state, devicePath, lo, hi))
    return;
  // The cells whose bitmap can meet the box: solve for (i, j) over the box widened by a bitmap
  // and a pixel (the floor of each cell's position).
  const double det = bitmap.xStep.x * bitmap.yStep.y - bitmap.xStep.y * bitmap.yStep.x;
  if (!(std::fabs(det) > 1e-9)) return;
  const Matrix toCell = *Matrix{bitmap.xStep.x, bitmap.xStep.y, bitmap.yStep.x, bitmap.yStep.y, bitmap.corner.x,
                                bitmap.corner.y}
                             .inverted();
  Point cellLo, cellHi;
  graphics::mappedBounds({lo.x - bitmap.width - 1, lo.y - bitmap.height - 1}, {hi.x + 1, hi.y + 1},
                         [&](Point d) { return toCell.apply(d); }, cellLo, cellHi);
  int64_t i0, i1, j0, j1;
  if (!tileCellRange(cellLo.x, cellHi.x, -1, 1, 1, i0, i1) || !tileCellRange(cellLo.y, cellHi.y, -1, 1, 1, j0, j1))
    return;
  const int64_t cells = (i1 - i0 + 1) * (j1 - j0 + 1);
  if (cells > kMaxTileCells || cells * static_cast<int64_t>(bitmap.items.size()) > kMaxTileCellItems)
    throw PaintLimitExceeded("too many pattern cells");

  const auto region = paintedRegion(state, devicePath, rule);
  // gs copies cells in this order: i outer, j inner.
  for (int64_t i = i0; i <= i1; ++i)
    for (int64_t j = j0; j <= j1; ++j) {
      const Point origin = bitmap.cellOrigin(i, j);
      if (origin.x >= hi.x || origin.y >= hi.y || origin.x + bitmap.width <= lo.x ||
          origin.y + bitmap.height <= lo.y)
        continue;
      const Matrix offset = Matrix::translation(origin.x, origin.y);
      std::unordered_map<const ClipChain*, std::shared_ptr<const ClipChain>> moved;
      const auto base = transformedClipChain(bitmap.cellClip, offset, region, moved);
      for (const TileBitmapItem& item : bitmap.items)
        painter.fillPathWithColor(transformedClipChain(item.clip, offset, base, moved), item.path.transformed(offset),
                                  item.rule, p.paintType == 1 ? item.color : state.deviceColor);
    }
}

}  // namespace sinew::paint
