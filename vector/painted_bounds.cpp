#include "vector/painted_bounds.h"

#include <algorithm>
#include <vector>

#include "graphics/flatten.h"

namespace sinew::vector {

namespace {

// A tenth of a device pixel: far below the point the box is rounded to at any resolution.
constexpr double kBoundsTolerance = 0.1;

std::optional<Box> pathBounds(const graphics::Path& path) {
  graphics::Point lo, hi;
  if (!graphics::flattenPath(path, kBoundsTolerance).bounds(lo, hi)) return std::nullopt;
  return Box{lo.x, lo.y, hi.x, hi.y};
}

std::optional<Box> intersection(const Box& a, const Box& b) {
  const Box box{std::max(a.minX, b.minX), std::max(a.minY, b.minY), std::min(a.maxX, b.maxX),
                std::min(a.maxY, b.maxY)};
  if (box.minX > box.maxX || box.minY > box.maxY) return std::nullopt;
  return box;
}

// The item's own extent, before clipping.
std::optional<Box> itemBounds(const graphics::DisplayItem& item) {
  if (const auto* fill = std::get_if<graphics::FillItem>(&item)) return pathBounds(fill->path);
  const auto& image = std::get<graphics::ImageItem>(item);
  graphics::Point lo, hi;
  graphics::mappedBounds({0, 0}, {double(image.width), double(image.height)},
                         [&](graphics::Point p) { return image.imageToDevice.apply(p); }, lo, hi);
  return Box{lo.x, lo.y, hi.x, hi.y};
}

// Per clip id, the page cut to the bounds of the clips from the root down to it (nullopt: nothing
// is left); parents come before their children, so one pass in id order sees each parent done.
std::vector<std::optional<Box>> clipBoxes(const DrawableItems& drawable, const Box& pageBox) {
  const graphics::Page& page = drawable.page();
  std::vector<std::optional<Box>> boxes(page.clips.size());
  boxes[0] = pageBox;
  for (graphics::ClipId id = 1; id < page.clips.size(); ++id) {
    if (!drawable.isUsableClip(id)) continue;
    const std::optional<Box>& parent = boxes[page.clips[id].parent];
    const std::optional<Box> own = pathBounds(page.clips[id].path);
    if (parent && own) boxes[id] = intersection(*parent, *own);
  }
  return boxes;
}

}  // namespace

std::optional<Box> paintedBounds(const DrawableItems& drawable) {
  const graphics::Page& page = drawable.page();
  const Box pageBox{0, 0, double(page.widthPixels), double(page.heightPixels)};
  const std::vector<std::optional<Box>> clips = clipBoxes(drawable, pageBox);
  std::optional<Box> painted;
  for (const graphics::DisplayItem& item : page.items) {
    if (!drawable.isDrawable(item)) continue;
    const graphics::ClipId clip = std::visit([](const auto& x) { return x.clip; }, item);
    std::optional<Box> box = itemBounds(item);
    if (box) box = clips[clip] ? intersection(*box, *clips[clip]) : std::nullopt;
    if (!box) continue;
    if (!painted) painted = *box;
    painted = Box{std::min(painted->minX, box->minX), std::min(painted->minY, box->minY),
                  std::max(painted->maxX, box->maxX), std::max(painted->maxY, box->maxY)};
  }
  return painted;
}

}  // namespace sinew::vector
