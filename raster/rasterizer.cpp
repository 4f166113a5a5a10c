// How the rasterizer works
// =========================
//
// This is the exact-area method of FreeType's ftgrays.c and of Blend2D, written down for sinew.
//
// Coverage as an integral. A pixel's coverage is the signed area of the shape inside its unit
// square, where each piece of outline is weighted by its winding: an edge going down (+y in
// device space) counts +1, going up -1. Think of every edge as sweeping the area between itself
// and the right edge of the page: a closed contour's sweeps cancel outside the shape and add up
// to the winding number inside it. So each pixel only needs the sum of the sweeps of the edge
// pieces that pass through it or through pixels to its left on the same row.
//
// Cells. Split every edge at the horizontal pixel lines (rows) and the vertical pixel lines
// (columns); each piece then lies inside one cell and runs from (fx1, fy1) to (fx2, fy2), in
// coordinates relative to the cell's top-left corner. Within its own cell the piece sweeps the
// trapezium to its right, dy * (1 - (fx1 + fx2) / 2); in every cell to its right on that row it
// sweeps the full height dy. With coordinates in units of 1/ONE pixel (ONE = 4096 here) and
// everything doubled so no division is needed, the piece adds
//       2*ONE*dy - dy*(fx1 + fx2)    to its own cell, and
//       2*ONE*dy                     to every cell to its right,
// and a fully covered pixel accumulates 2*ONE*ONE. Rather than adding to every cell to the
// right, we store differences: the piece adds  A = 2*ONE*dy - dy*(fx1+fx2)  to its cell and
// B = dy*(fx1+fx2)  to the next one, so that a running sum along the row yields, at each
// pixel, exactly the sum of all sweeps (A + B = 2*ONE*dy is what the cells further right see).
// That running sum is the "cover" and "area" of ftgrays folded into one signed 64-bit number per
// cell. All arithmetic is in integers, so the result is independent of the order edges arrive
// in and of how a page is cut into bands: a row's value depends only on the edges and the row.
//
// Fill rules. The sum at a pixel is (winding-weighted) coverage in units of 2*ONE*ONE. Nonzero
// takes min(|sum|, full); even-odd folds |sum| into a triangle wave of period 2*full, so a pixel
// half covered by a doubly-wound region and half by a singly-wound one gives 50%, as it should.
// Overlapping and self-intersecting contours need no special treatment in either rule.
//
// Precision. 12 fractional bits (1/4096 px) keep sliver triangles and long shallow edges
// accurate; 24.8 fixed point loses visible area on thin features. Coordinates are bounded by the
// page (at most 2^18 px, see kMaxPageDimension), so every product below is under 2^62.
//
// Clipping without losing cover. Bad or huge input is made harmless before it reaches fixed
// point. A contour with a NaN or infinite coordinate is dropped whole (dropping one edge would
// leave an unbalanced contour that streaks to the right edge). Each edge is then clipped to the
// page vertically, which is exact because rows do not interact. Only after that is x restricted
// to [-1, width + 1]: an edge is split where it crosses those lines and the outer parts are
// projected onto them. A piece left of the page keeps its full height at x = -1, so it still
// contributes cover to every pixel to its right; a piece right of the page can affect no pixel.
// The target rectangle (a band, a clip's bounds) must not change any pixel's value, so edges
// are never cut at it (that would move fixed-point endpoints). Edges wholly above or below it
// are dropped, and curves wholly outside it become chords, both exact; inside the sweep, cells
// left of it collapse into one slot whose value only feeds the running sum.
//
// Memory and work. Edges are kept in a vector; the sweep visits only the rows and columns the
// edges span (intersected with the target), in chunks of rows sized so the cell array stays
// small, keeps per row the range of cells touched, and clears only those. Rendering a small path
// on a large page costs nothing per page pixel.
#include "raster/rasterizer.h"

#include <cmath>

#include "graphics/flatten.h"

namespace sinew::raster {

using graphics::FillRule;
using graphics::Point;
using graphics::Verb;

namespace {

constexpr int64_t kOne = Rasterizer::kOne;
constexpr int64_t kFullCoverage = 2 * kOne * kOne;
// Coordinates beyond this are pulled in before clipping so that differences of two coordinates
// cannot overflow; nothing that close to the page depends on where such a point really was.
constexpr double kCoordinateLimit = 1e100;
// More chords than this per curve buy nothing on any page we can render (at 0.1 px they cover a
// curve whose control polygon bends by millions of pixels), and bound the work one absurd curve
// can cause.
constexpr int kMaxChordsPerCurve = 4096;

int64_t toFixed(double v) { return std::llround(v * static_cast<double>(kOne)); }

int64_t floorCell(int64_t fixed) { return fixed >> Rasterizer::kFractionBits; }

uint8_t coverageByte(int64_t sum, FillRule rule, bool antialias) {
  int64_t magnitude = sum < 0 ? -sum : sum;
  if (rule == FillRule::NonZero) {
    magnitude = std::min(magnitude, kFullCoverage);
  } else {
    magnitude &= 2 * kFullCoverage - 1;
    if (magnitude > kFullCoverage) magnitude = 2 * kFullCoverage - magnitude;
  }
  if (!antialias) return magnitude >= kFullCoverage / 2 ? 255 : 0;
  return static_cast<uint8_t>((magnitude * 255 + kFullCoverage / 2) / kFullCoverage);
}

}  // namespace

IntRect pathPixelBounds(const graphics::Path& path, int pageWidth, int pageHeight) {
  double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
  for (Point p : path.points()) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    minX = std::min(minX, p.x);
    minY = std::min(minY, p.y);
    maxX = std::max(maxX, p.x);
    maxY = std::max(maxY, p.y);
  }
  if (!(minX <= maxX)) return {};
  auto clampTo = [](double v, int limit) {
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(limit)));
  };
  // Only pixels inside the shape get coverage, so the box clamped to the page is enough even
  // for shapes that reach off its left side.
  return IntRect{clampTo(std::floor(minX), pageWidth), clampTo(std::floor(minY), pageHeight),
                 clampTo(std::ceil(maxX), pageWidth), clampTo(std::ceil(maxY), pageHeight)};
}

void Rasterizer::reset(int pageWidth, int pageHeight, IntRect target) {
  pageWidth_ = std::clamp(pageWidth, 0, kMaxPageDimension);
  pageHeight_ = std::clamp(pageHeight, 0, kMaxPageDimension);
  target_ = target.intersect({0, 0, pageWidth_, pageHeight_});
  contour_.clear();
  contourOpen_ = false;
  edges_.clear();
  minX_ = minY_ = INT64_MAX;
  maxX_ = maxY_ = INT64_MIN;
}

void Rasterizer::addPath(const graphics::Path& path, double tolerance) {
  for (const graphics::Segment& s : graphics::segmentsOf(path)) {
    const Point* p = s.points;
    switch (s.verb) {
      case Verb::Move: moveTo(p[0]); break;
      case Verb::Line:
        if (!contourOpen_) moveTo(s.start);
        lineTo(p[0]);
        break;
      case Verb::Cubic: {
        if (!contourOpen_) moveTo(s.start);
        double minY = std::min({s.start.y, p[0].y, p[1].y, p[2].y});
        double maxY = std::max({s.start.y, p[0].y, p[1].y, p[2].y});
        double minX = std::min({s.start.x, p[0].x, p[1].x, p[2].x});
        // A curve wholly above, below or right of the target affects none of its pixels through
        // its shape, only through where it ends; its chord, inside the same hull, does as well
        // and costs one edge. This keeps the result independent of the target.
        if (maxY <= target_.y0 || minY >= target_.y1 || minX >= target_.x1 + 1) {
          lineTo(p[2]);
        } else {
          // The contour is open, so its chords go straight onto it.
          graphics::flattenCubic(s.start, p[0], p[1], p[2], tolerance, contour_, 0, kMaxChordsPerCurve);
        }
        break;
      }
      case Verb::Close: closeContour(); break;
    }
  }
  closeContour();
}

void Rasterizer::moveTo(Point p) {
  closeContour();
  contour_.push_back(p);
  contourOpen_ = true;
}

void Rasterizer::lineTo(Point p) {
  if (!contourOpen_) {
    moveTo(p);
    return;
  }
  contour_.push_back(p);
}

void Rasterizer::closeContour() {
  if (contourOpen_) emitContour();
  contour_.clear();
  contourOpen_ = false;
}

void Rasterizer::emitContour() {
  if (contour_.size() < 2) return;
  for (Point p : contour_) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
  }
  for (Point& p : contour_) {
    p.x = std::clamp(p.x, -kCoordinateLimit, kCoordinateLimit);
    p.y = std::clamp(p.y, -kCoordinateLimit, kCoordinateLimit);
  }
  for (size_t i = 0; i < contour_.size(); ++i) {
    addPageClippedSegment(contour_[i], contour_[(i + 1) % contour_.size()]);
  }
}

void Rasterizer::addPageClippedSegment(Point a, Point b) {
  const double top = 0, bottom = pageHeight_;
  if (a.y == b.y) return;  // horizontal edges sweep no area
  if ((a.y <= top && b.y <= top) || (a.y >= bottom && b.y >= bottom)) return;
  auto atY = [&](double y) {
    double t = (y - a.y) / (b.y - a.y);
    return Point{a.x + (b.x - a.x) * t, y};
  };
  Point from = a.y < top ? atY(top) : a.y > bottom ? atY(bottom) : a;
  Point to = b.y < top ? atY(top) : b.y > bottom ? atY(bottom) : b;
  // Rows outside the target are never swept. Dropping such an edge is exact, but clipping it
  // to the target would move its fixed-point endpoints, so edges that reach in stay whole.
  const double targetTop = target_.y0, targetBottom = target_.y1;
  if ((from.y <= targetTop && to.y <= targetTop) ||
      (from.y >= targetBottom && to.y >= targetBottom)) {
    return;
  }

  // Split at x = -1 and x = width + 1, then project the outer parts onto those lines.
  const double left = -1, right = pageWidth_ + 1.0;
  Point cuts[4] = {from, {}, {}, {}};
  int count = 1;
  auto cutAtX = [&](double x) {
    if ((from.x - x) * (to.x - x) >= 0) return;
    double t = (x - from.x) / (to.x - from.x);
    cuts[count++] = Point{x, from.y + (to.y - from.y) * t};
  };
  // Cut in the order the segment meets the lines, so the pieces stay in sequence.
  if (from.x <= to.x) {
    cutAtX(left);
    cutAtX(right);
  } else {
    cutAtX(right);
    cutAtX(left);
  }
  cuts[count++] = to;
  for (int i = 0; i + 1 < count; ++i) {
    Point p = cuts[i], q = cuts[i + 1];
    addFixedEdge(toFixed(std::clamp(p.x, left, right)), toFixed(p.y),
                 toFixed(std::clamp(q.x, left, right)), toFixed(q.y));
  }
}

void Rasterizer::addFixedEdge(int64_t x0, int64_t y0, int64_t x1, int64_t y1) {
  if (y0 == y1) return;
  Edge edge = y0 < y1 ? Edge{x0, y0, x1, y1, 1} : Edge{x1, y1, x0, y0, -1};
  minX_ = std::min({minX_, edge.x0, edge.x1});
  maxX_ = std::max({maxX_, edge.x0, edge.x1});
  minY_ = std::min(minY_, edge.y0);
  maxY_ = std::max(maxY_, edge.y1);
  edges_.push_back(edge);
}

Rasterizer::SweepRegion Rasterizer::beginSweep() {
  closeContour();
  region_ = {};
  if (edges_.empty() || target_.empty()) return region_;
  // Cells are inclusive of the one holding maxX_; rows end at the first row below maxY_.
  region_.cellBegin = static_cast<int>(std::max<int64_t>(target_.x0, floorCell(minX_)));
  region_.cellEnd = static_cast<int>(std::min<int64_t>(target_.x1, floorCell(maxX_) + 1));
  region_.rowBegin = static_cast<int>(std::max<int64_t>(target_.y0, floorCell(minY_)));
  region_.rowEnd = static_cast<int>(std::min<int64_t>(target_.y1, floorCell(maxY_ + kOne - 1)));
  if (region_.empty()) return region_;
  // Slot 0 collects every cell left of cellBegin; slot s holds cell cellBegin - 1 + s.
  slotCount_ = static_cast<size_t>(region_.cellEnd - region_.cellBegin) + 1;
  // resolveRow zeroes every cell it reads, so a finished sweep leaves cells_ all zero and the
  // next one need not clear it (clearing per path cost as much as the sweep for large paths).
  // Only a sweep cut short by an exception leaves it dirty.
  const size_t cellCount = slotCount_ * static_cast<size_t>(chunkRows());
  if (!cellsClean_) {
    cells_.assign(cellCount, 0);
  } else if (cells_.size() < cellCount) {
    cells_.resize(cellCount, 0);
  }
  cellsClean_ = false;
  if (coverage_.size() < slotCount_ - 1) coverage_.resize(slotCount_ - 1);  // written before read
  std::sort(edges_.begin(), edges_.end(), [](const Edge& a, const Edge& b) { return a.y0 < b.y0; });
  activeEdges_.clear();
  nextEdge_ = 0;
  return region_;
}

int Rasterizer::chunkRows() const {
  size_t rows = std::max<size_t>(1, kChunkCells / slotCount_);
  return static_cast<int>(std::min<size_t>(rows, region_.rowEnd - region_.rowBegin));
}

void Rasterizer::accumulateChunk(int rowBegin, int rowEnd) {
  chunkBegin_ = rowBegin;
  int rows = rowEnd - rowBegin;
  int lastSlot = region_.cellEnd - region_.cellBegin;
  rowExtents_.assign(rows, RowExtent{lastSlot + 1, -1});
  const int64_t chunkTop = rowBegin * kOne, chunkBottom = rowEnd * kOne;
  std::erase_if(activeEdges_, [&](size_t i) { return edges_[i].y1 <= chunkTop; });
  while (nextEdge_ < edges_.size() && edges_[nextEdge_].y0 < chunkBottom) {
    if (edges_[nextEdge_].y1 > chunkTop) activeEdges_.push_back(nextEdge_);
    ++nextEdge_;
  }
  for (size_t i : activeEdges_) accumulateEdge(edges_[i], rowBegin, rowEnd);
}

void Rasterizer::accumulateEdge(const Edge& e, int rowBegin, int rowEnd) {
  int64_t firstRow = std::max<int64_t>(rowBegin, floorCell(e.y0));
  int64_t endRow = std::min<int64_t>(rowEnd, floorCell(e.y1 + kOne - 1));
  // x where the edge meets height y, always from the edge's own endpoints: a band boundary
  // must not change where a row's piece begins.
  auto xAt = [&](int64_t y) {
    if (y == e.y1) return e.x1;
    return e.x0 + (e.x1 - e.x0) * (y - e.y0) / (e.y1 - e.y0);
  };
  int64_t ya = std::max(e.y0, firstRow * kOne);
  int64_t xa = xAt(ya);
  for (int64_t row = firstRow; row < endRow; ++row) {
    int64_t rowTop = row * kOne;
    int64_t yb = std::min(e.y1, rowTop + kOne);
    int64_t xb = xAt(yb);
    accumulateRowPiece(static_cast<int>(row - rowBegin), xa, ya - rowTop, xb, yb - rowTop,
                       e.winding);
    xa = xb;
    ya = yb;
  }
}

// One piece of an edge inside one row, from (xa, fya) to (xb, fyb), fy relative to the row top.
void Rasterizer::accumulateRowPiece(int row, int64_t xa, int64_t fya, int64_t xb, int64_t fyb,
                                    int winding) {
  int64_t dy = fyb - fya;
  if (dy == 0) return;
  const int64_t targetLeft = region_.cellBegin * kOne, targetRight = region_.cellEnd * kOne;
  if (std::max(xa, xb) < targetLeft) {
    // Wholly left of the target: only its full sweep matters.
    touch(row, 0);
    cells_[static_cast<size_t>(row) * slotCount_] += winding * 2 * kOne * dy;
    return;
  }
  if (std::min(xa, xb) >= targetRight) {
    touch(row, region_.cellEnd - region_.cellBegin + 1);
    return;
  }
  int64_t cell = floorCell(xa), lastCell = floorCell(xb);
  if (cell == lastCell) {
    deposit(row, cell, winding * dy, (xa - cell * kOne) + (xb - cell * kOne));
    return;
  }
  int64_t x = xa, y = fya;
  const int64_t dx = xb - xa;
  int step = dx > 0 ? 1 : -1;
  while (cell != lastCell) {
    int64_t boundary = (step > 0 ? cell + 1 : cell) * kOne;
    int64_t yAtBoundary = fya + (boundary - xa) * dy / dx;
    deposit(row, cell, winding * (yAtBoundary - y), (x - cell * kOne) + (boundary - cell * kOne));
    x = boundary;
    y = yAtBoundary;
    cell += step;
  }
  deposit(row, cell, winding * (fyb - y), (x - cell * kOne) + (xb - cell * kOne));
}

void Rasterizer::deposit(int row, int64_t cell, int64_t coverDelta, int64_t fractionSum) {
  if (coverDelta == 0) return;
  int64_t area = coverDelta * fractionSum;
  int64_t slot = cell - (region_.cellBegin - 1);
  int64_t lastSlot = region_.cellEnd - region_.cellBegin;
  int64_t* rowCells = cells_.data() + static_cast<size_t>(row) * slotCount_;
  int64_t ownSlot = std::max<int64_t>(slot, 0), nextSlot = std::max<int64_t>(slot + 1, 0);
  if (ownSlot <= lastSlot) rowCells[ownSlot] += 2 * kOne * coverDelta - area;
  if (nextSlot <= lastSlot) rowCells[nextSlot] += area;
  touch(row, ownSlot);
  touch(row, nextSlot);
}

void Rasterizer::touch(int row, int64_t slot) {
  // A slot past the last one means coverage was dropped to the right of the target, so the
  // running sum may stay nonzero up to the target's right side.
  int lastSlot = region_.cellEnd - region_.cellBegin;
  int s = static_cast<int>(std::min<int64_t>(slot, lastSlot));
  RowExtent& extent = rowExtents_[row];
  extent.minSlot = std::min(extent.minSlot, s);
  extent.maxSlot = std::max(extent.maxSlot, s);
}

std::pair<int, int> Rasterizer::resolveRow(int row, FillRule rule, bool antialias) {
  RowExtent extent = rowExtents_[row];
  if (extent.maxSlot < extent.minSlot) return {0, 0};
  int64_t* rowCells = cells_.data() + static_cast<size_t>(row) * slotCount_;
  int64_t sum = 0;
  for (int s = extent.minSlot; s <= extent.maxSlot; ++s) {
    sum += rowCells[s];
    rowCells[s] = 0;
    if (s > 0) coverage_[s - 1] = coverageByte(sum, rule, antialias);
  }
  // Slot s is pixel cellBegin - 1 + s, stored at coverage_[s - 1].
  int firstSlot = std::max(extent.minSlot, 1);
  int lastSlot = extent.maxSlot;
  if (lastSlot < firstSlot) return {0, 0};
  return {region_.cellBegin + firstSlot - 1, lastSlot - firstSlot + 1};
}

}  // namespace sinew::raster
