// Exact-area scanline rasterizer for filled device-space paths (the essay is in rasterizer.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "graphics/path.h"

namespace sinew::raster {

// Pages larger than this in either direction are refused: it keeps every fixed-point product in
// the rasterizer inside 64 bits.
inline constexpr int kMaxPageDimension = 1 << 18;
// Cells in one chunk of the sweep (8 bytes each, about 2 MB), or one row of cells when a row is
// wider: the rasterizer's working memory besides the edges of the path it holds.
inline constexpr size_t kChunkCells = size_t{1} << 18;
// Cubics are flattened to chords within this many device pixels of the curve.
inline constexpr double kCurveTolerance = 0.1;

// Half-open rectangle of pixels [x0, x1) x [y0, y1).
struct IntRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  IntRect intersect(const IntRect& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  }
  friend bool operator==(const IntRect&, const IntRect&) = default;
};

// The pixels a path can touch, within a page of the given size (control points included, so the
// box may be larger than the shape). Non-finite points are ignored.
IntRect pathPixelBounds(const graphics::Path& path, int pageWidth, int pageHeight);

class Rasterizer {
 public:
  // Coordinates are held in units of 1/kOne pixel.
  static constexpr int kFractionBits = 12;
  static constexpr int64_t kOne = int64_t{1} << kFractionBits;

  // Starts a new shape on a page of the given size; sweep() reports only pixels inside `target`.
  // The result for a pixel does not depend on `target`, so bands of a page agree at their seams.
  void reset(int pageWidth, int pageHeight, IntRect target);

  // Adds every subpath of `path`, each implicitly closed, curves flattened within `tolerance`.
  void addPath(const graphics::Path& path, double tolerance = kCurveTolerance);
  void moveTo(graphics::Point p);
  void lineTo(graphics::Point p);
  void closeContour();

  // Calls sink(y, x, count, coverage) for each row, top to bottom, that has coverage inside the
  // target: coverage[i] (0..255) belongs to pixel (x + i, y). Zeros may occur inside a row.
  template <typename RowSink>
  void sweep(graphics::FillRule rule, bool antialias, RowSink&& sink);

 private:
  struct Edge {
    int64_t x0, y0, x1, y1;  // y0 < y1
    int winding;             // +1 if the path went down (increasing y), -1 if up
  };
  struct RowExtent {
    int minSlot, maxSlot;
  };
  struct SweepRegion {
    int cellBegin = 0, cellEnd = 0, rowBegin = 0, rowEnd = 0;
    bool empty() const { return cellEnd <= cellBegin || rowEnd <= rowBegin; }
  };

  void emitContour();
  void addPageClippedSegment(graphics::Point a, graphics::Point b);
  void addFixedEdge(int64_t x0, int64_t y0, int64_t x1, int64_t y1);
  SweepRegion beginSweep();
  int chunkRows() const;
  void accumulateChunk(int rowBegin, int rowEnd);
  void accumulateEdge(const Edge& edge, int rowBegin, int rowEnd);
  void accumulateRowPiece(int row, int64_t xa, int64_t fya, int64_t xb, int64_t fyb, int winding);
  void deposit(int row, int64_t cell, int64_t coverDelta, int64_t fractionSum);
  void touch(int row, int64_t slot);
  // Turns one accumulated row into coverage_; returns the first pixel and count (0: none).
  std::pair<int, int> resolveRow(int row, graphics::FillRule rule, bool antialias);

  int pageWidth_ = 0, pageHeight_ = 0;
  IntRect target_;
  std::vector<graphics::Point> contour_;
  bool contourOpen_ = false;
  std::vector<Edge> edges_;
  int64_t minX_ = 0, maxX_ = 0, minY_ = 0, maxY_ = 0;  // bounds of edges_, fixed point

  SweepRegion region_;
  size_t slotCount_ =
      0;  // cells per chunk row: one for everything left of the region, then one per pixel
  int chunkBegin_ = 0;
  std::vector<int64_t> cells_;  // chunk rows x slots: signed area/cover deltas
  bool cellsClean_ = false;     // every cell is zero (true between completed sweeps)
  std::vector<RowExtent> rowExtents_;
  std::vector<size_t> activeEdges_;
  size_t nextEdge_ = 0;
  std::vector<uint8_t> coverage_;
};

template <typename RowSink>
void Rasterizer::sweep(graphics::FillRule rule, bool antialias, RowSink&& sink) {
  SweepRegion region = beginSweep();
  if (region.empty()) return;
  int step = chunkRows();
  for (int top = region.rowBegin; top < region.rowEnd; top += step) {
    int bottom = std::min(region.rowEnd, top + step);
    accumulateChunk(top, bottom);
    for (int y = top; y < bottom; ++y) {
      auto [x, count] = resolveRow(y - top, rule, antialias);
      if (count > 0) sink(y, x, count, coverage_.data() + (x - region.cellBegin));
    }
  }
  cellsClean_ = true;
}

}  // namespace sinew::raster
