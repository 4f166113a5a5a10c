#include "paint/tiling.h"

#include <cmath>
#include <unordered_map>

#include "graphics/path_ops.h"
#include "paint/tile_bitmap.h"

namespace sinew::paint {

size_t TilePattern::byteSize() const {
  size_t bytes = sizeof(*this);
  for (const auto& item : tile) {
    bytes += sizeof(item) + item.path.points().size() * sizeof(Point);
    if (item.stroke) bytes += sizeof(*item.stroke) + item.stroke->devicePath.points().size() * sizeof(Point);
  }
  if (bitmap)
    for (const auto& item : bitmap->items) bytes += sizeof(item) + item.path.points().size() * sizeof(Point);
  return bytes;
}

namespace {

bool insideBBox(const TilePattern& p, const TileItem& item) {
  auto inverse = p.matrix.inverted();
  if (!inverse) return false;
  const double eps = 1e-6 * std::max(p.bbox[2] - p.bbox[0], p.bbox[3] - p.bbox[1]);
  for (Point q : item.path.points()) {
    Point u = inverse->apply(q);
    if (u.x < p.bbox[0] - eps || u.x > p.bbox[2] + eps || u.y < p.bbox[1] - eps || u.y > p.bbox[3] + eps)
      return false;
  }
  return true;
}

}  // namespace

std::shared_ptr<const ClipChain> transformedClipChain(
    const std::shared_ptr<const ClipChain>& chain, const Matrix& offset, const std::shared_ptr<const ClipChain>& base,
    std::unordered_map<const ClipChain*, std::shared_ptr<const ClipChain>>& done) {
  if (!chain) return base;
  if (auto it = done.find(chain.get()); it != done.end()) return it->second;
  std::vector<const ClipChain*> todo;  // from this node to the first one already translated
  for (const ClipChain* c = chain.get(); c && !done.count(c); c = c->parent.get()) todo.push_back(c);
  for (auto it = todo.rbegin(); it != todo.rend(); ++it) {
    const ClipChain* c = *it;
    auto node = std::make_shared<ClipChain>();
    node->parent = c->parent ? done.at(c->parent.get()) : base;
    node->path = c->path.transformed(offset);
    node->rule = c->rule;
    done[c] = node;
  }
  return done.at(chain.get());
}

bool paintedBox(const PagePainter& painter, const DeviceGraphicsState& state, const Path& path, Point& lo,
                Point& hi) {
  if (!path.bounds(lo, hi)) return false;
  auto intersect = [&](Point a, Point b) {
    lo = {std::max(lo.x, a.x), std::max(lo.y, a.y)};
    hi = {std::min(hi.x, b.x), std::min(hi.y, b.y)};
  };
  for (const ClipChain* c = state.clip.get(); c; c = c->parent.get()) {
    Point a, b;
    if (c->path.bounds(a, b)) intersect(a, b);
    else return false;  // an empty clip
  }
  if (!painter.capture)
    intersect({0, 0}, {double(painter.page.widthPixels), double(painter.page.heightPixels)});
  return lo.x <= hi.x && lo.y <= hi.y;
}

void TilePattern::setTile(std::vector<TileItem> items, bool onPixels) {
  tile = std::move(items);
  tileInsideBBox = true;
  for (const auto& item : tile)
    if (item.clip || !insideBBox(*this, item)) tileInsideBBox = false;
  bitmap = onPixels ? renderTileBitmap(*this) : nullptr;
}

bool tileCellRange(double u0, double u1, double b0, double b1, double step, int64_t& first, int64_t& last) {
  double a = (u0 - b1) / step, b = (u1 - b0) / step;
  double lo = std::ceil(std::min(a, b)), hi = std::floor(std::max(a, b));
  if (!std::isfinite(lo) || !std::isfinite(hi) || std::fabs(lo) > 1e9 || std::fabs(hi) > 1e9)
    throw PaintLimitExceeded("pattern cells beyond any page");
  first = static_cast<int64_t>(lo);
  last = static_cast<int64_t>(hi);
  return first <= last;
}

bool patternCells(const PagePainter& painter, const TilePattern& p, const DeviceGraphicsState& state,
                  const Path& devicePath, PatternCells& cells) {
  if (p.tile.empty() || devicePath.empty()) return false;
  auto inverse = p.matrix.inverted();
  Point lo, hi;
  if (!inverse || !paintedBox(painter, state, devicePath, lo, hi)) return false;
  // The painted box in pattern space.
  Point patternLo, patternHi;
  graphics::mappedBounds(lo, hi, [&](Point d) { return inverse->apply(d); }, patternLo, patternHi);
  if (!tileCellRange(patternLo.x, patternHi.x, p.bbox[0], p.bbox[2], p.xStep, cells.i0, cells.i1) ||
      !tileCellRange(patternLo.y, patternHi.y, p.bbox[1], p.bbox[3], p.yStep, cells.j0, cells.j1))
    return false;
  int64_t count = (cells.i1 - cells.i0 + 1) * (cells.j1 - cells.j0 + 1);
  if (count > kMaxTileCells || count * static_cast<int64_t>(p.tile.size()) > kMaxTileCellItems)
    throw PaintLimitExceeded("too many pattern cells");
  return true;
}

std::shared_ptr<const ClipChain> paintedRegion(const DeviceGraphicsState& state, const Path& devicePath,
                                               graphics::FillRule rule) {
  auto region = std::make_shared<ClipChain>();
  region->parent = state.clip;
  region->path = devicePath;
  region->rule = rule;
  return region;
}

void paintTiled(PagePainter& painter, const TilePattern& p, const DeviceGraphicsState& state, const Path& devicePath,
                graphics::FillRule rule) {
  PatternCells cells;
  if (!patternCells(painter, p, state, devicePath, cells)) return;
  const auto region = paintedRegion(state, devicePath, rule);
  Path cellBox;
  graphics::appendRect(cellBox, p.matrix, p.bbox[0], p.bbox[1], p.bbox[2] - p.bbox[0], p.bbox[3] - p.bbox[1]);
  for (int64_t j = cells.j0; j <= cells.j1; ++j) {
    for (int64_t i = cells.i0; i <= cells.i1; ++i) {
      Point d = p.matrix.applyDelta({static_cast<double>(i) * p.xStep, static_cast<double>(j) * p.yStep});
      Matrix offset = Matrix::translation(d.x, d.y);
      std::shared_ptr<const ClipChain> base = region;
      if (!p.tileInsideBBox) {
        auto box = std::make_shared<ClipChain>();
        box->parent = region;
        box->path = cellBox.transformed(offset);
        base = box;
      }
      std::unordered_map<const ClipChain*, std::shared_ptr<const ClipChain>> moved;
      for (const TileItem& item : p.tile)
        painter.fillPathWithColor(transformedClipChain(item.clip, offset, base, moved), item.path.transformed(offset),
                                  item.rule, p.paintType == 1 ? item.color : state.deviceColor);
    }
  }
}

}  // namespace sinew::paint
