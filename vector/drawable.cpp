#include "vector/drawable.h"

#include <cmath>

#include "vector/far_geometry.h"
#include "vector/number_format.h"

namespace sinew::vector {

using graphics::ClipId;
using graphics::Verb;

bool isFinite(const graphics::Path& path) {
  for (graphics::Point p : path.points()) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  }
  return true;
}

bool isFinite(const graphics::Matrix& m) {
  return std::isfinite(m.a) && std::isfinite(m.b) && std::isfinite(m.c) && std::isfinite(m.d) &&
         std::isfinite(m.tx) && std::isfinite(m.ty);
}

bool hasSegments(const graphics::Path& path) {
  for (Verb v : path.verbs()) {
    if (v == Verb::Line || v == Verb::Cubic) return true;
  }
  return false;
}

bool paintsSomething(const graphics::Page& page, const graphics::Path& path) {
  if (!isFinite(path)) return false;
  return withPathInBox(path, farBox(page), [](const graphics::Path& p) { return hasSegments(p); });
}

std::optional<std::vector<ClipId>> clipChain(const graphics::Page& page, ClipId clip) {
  std::vector<ClipId> chain;
  while (clip != 0) {
    if (clip >= page.clips.size()) return std::nullopt;
    const graphics::ClipNode& node = page.clips[clip];
    // Parents are always created first; insisting on it also rules out cycles.
    if (node.parent >= clip) return std::nullopt;
    if (!paintsSomething(page, node.path)) return std::nullopt;
    chain.push_back(clip);
    clip = node.parent;
  }
  return std::vector<ClipId>(chain.rbegin(), chain.rend());
}

bool isDrawable(const graphics::Page& page, const graphics::FillItem& fill) {
  return paintsSomething(page, fill.path) && clipChain(page, fill.clip).has_value();
}

int imageComponents(const graphics::ImageItem& image) { return image.isMask ? 1 : image.components; }

bool isDrawable(const graphics::Page& page, const graphics::ImageItem& image) {
  if (image.width <= 0 || image.height <= 0) return false;
  if (!image.isMask && image.components != 1 && image.components != 3) return false;
  const uint64_t needed = uint64_t(image.width) * uint64_t(image.height) * uint64_t(imageComponents(image));
  if (image.samples.size() < needed) return false;
  const graphics::Matrix& m = image.imageToDevice;
  if (!isFinite(m)) return false;
  const double det = m.determinant();
  if (!std::isfinite(det) || det == 0) return false;
  return clipChain(page, image.clip).has_value();
}

std::optional<PageSizePoints> pageSizePoints(const graphics::Page& page) {
  const double xres = page.xResolution, yres = page.yResolution;
  if (page.widthPixels <= 0 || page.heightPixels <= 0) return std::nullopt;
  if (!std::isfinite(xres) || !std::isfinite(yres) || xres <= 0 || yres <= 0) return std::nullopt;
  PageSizePoints size{page.widthPixels * 72.0 / xres, page.heightPixels * 72.0 / yres};
  // Below a thousandth of a point the printed size would be zero.
  if (!(size.width >= 1e-3 && size.height >= 1e-3)) return std::nullopt;
  if (size.width > kLargestCoordinate || size.height > kLargestCoordinate) return std::nullopt;
  return size;
}

graphics::Matrix deviceToPoints(const graphics::Page& page) {
  const double sx = 72.0 / page.xResolution, sy = 72.0 / page.yResolution;
  return {sx, 0, 0, -sy, 0, page.heightPixels * sy};
}

}  // namespace sinew::vector
