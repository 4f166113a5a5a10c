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

DrawableItems::DrawableItems(const graphics::Page& page) : page_(page), usableClips_(page.clips.size(), false) {
  // Parents come before children, so one pass in id order sees every parent decided.
  for (ClipId id = 1; id < page.clips.size(); ++id) {
    const graphics::ClipNode& node = page.clips[id];
    const bool parentUsable = node.parent == 0 || (node.parent < id && usableClips_[node.parent]);
    usableClips_[id] = parentUsable && paintsSomething(page, node.path);
  }
}

bool DrawableItems::isUsableClip(ClipId clip) const {
  return clip == 0 || (clip < usableClips_.size() && usableClips_[clip]);
}

std::vector<ClipId> DrawableItems::clipChain(ClipId clip) const {
  std::vector<ClipId> chain;
  for (; clip != 0 && isUsableClip(clip); clip = page_.clips[clip].parent) chain.push_back(clip);
  return std::vector<ClipId>(chain.rbegin(), chain.rend());
}

bool DrawableItems::isDrawable(const graphics::FillItem& fill) const {
  return isUsableClip(fill.clip) && paintsSomething(page_, fill.path);
}

namespace {

bool isWritableStyle(const graphics::StrokeStyle& style) {
  if (!std::isfinite(style.lineWidth) || !std::isfinite(style.miterLimit) || !std::isfinite(style.dashOffset))
    return false;
  if (style.dashArray.empty()) return true;
  double period = 0;
  for (double dash : style.dashArray) {
    if (!std::isfinite(dash) || dash < 0) return false;
    period += dash;
  }
  return period > 0 && style.dashArray.size() <= kMaxWrittenDashes;
}

}  // namespace

std::optional<DrawableItems::Stroke> DrawableItems::strokeOf(const graphics::FillItem& fill) const {
  const graphics::StrokeOrigin* origin = fill.stroke.get();
  if (!origin || !isFinite(origin->ctm) || !isFinite(origin->devicePath)) return std::nullopt;
  if (!isWritableStyle(origin->style) || reachesOutside(origin->devicePath, farBox(page_))) return std::nullopt;
  const std::optional<graphics::Matrix> deviceToUser = origin->ctm.inverted();
  if (!deviceToUser || !isFinite(*deviceToUser)) return std::nullopt;
  graphics::Path userPath = origin->devicePath.transformed(*deviceToUser);
  if (!isFinite(userPath)) return std::nullopt;
  return Stroke{std::move(userPath), origin->ctm, &origin->style};
}

int imageComponents(const graphics::ImageItem& image) { return image.isMask ? 1 : image.components; }

bool DrawableItems::isDrawable(const graphics::ImageItem& image) const {
  if (!isUsableClip(image.clip)) return false;
  if (image.width <= 0 || image.height <= 0) return false;
  if (!image.isMask && image.components != 1 && image.components != 3) return false;
  const uint64_t needed = uint64_t(image.width) * uint64_t(image.height) * uint64_t(imageComponents(image));
  if (image.samples.size() < needed) return false;
  const graphics::Matrix& m = image.imageToDevice;
  if (!isFinite(m)) return false;
  const double det = m.determinant();
  return std::isfinite(det) && det != 0;
}

bool DrawableItems::isDrawable(const graphics::DisplayItem& item) const {
  return std::visit([this](const auto& x) { return isDrawable(x); }, item);
}

namespace {

// The page size asked for was rounded to whole pixels; when a whole number of points is within
// half a pixel, that was it (every standard size is whole points), and the page is that size at
// every resolution.
double wholePointsNearby(double points, double pointsPerPixel) {
  const double whole = std::round(points);
  return std::abs(points - whole) <= pointsPerPixel / 2 && whole > 0 ? whole : points;
}

}  // namespace

std::optional<PageSizePoints> pageSizePoints(const graphics::Page& page) {
  const double xres = page.xResolution, yres = page.yResolution;
  if (page.widthPixels <= 0 || page.heightPixels <= 0) return std::nullopt;
  if (!std::isfinite(xres) || !std::isfinite(yres) || xres <= 0 || yres <= 0) return std::nullopt;
  PageSizePoints size{wholePointsNearby(page.widthPixels * 72.0 / xres, 72.0 / xres),
                      wholePointsNearby(page.heightPixels * 72.0 / yres, 72.0 / yres)};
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
