#include "cli/bounding_box.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>

namespace sinew::cli {

namespace {

using graphics::Point;

struct Box {
  Point lo{1e300, 1e300}, hi{-1e300, -1e300};
  bool empty() const { return !(lo.x < hi.x && lo.y < hi.y); }
  void add(Point a, Point b) {
    lo = {std::min(lo.x, a.x), std::min(lo.y, a.y)};
    hi = {std::max(hi.x, b.x), std::max(hi.y, b.y)};
  }
  void intersect(Point a, Point b) {
    lo = {std::max(lo.x, a.x), std::max(lo.y, a.y)};
    hi = {std::min(hi.x, b.x), std::min(hi.y, b.y)};
  }
};

bool isWhite(const graphics::Color& c) { return c.r >= 1 && c.g >= 1 && c.b >= 1; }

// The box of an item, cut down by each clip path it is drawn under.
Box clipped(Box box, const graphics::Page& page, graphics::ClipId clip) {
  for (graphics::ClipId id = clip; id != 0 && !box.empty(); id = page.clips[id].parent) {
    Point lo, hi;
    if (!page.clips[id].path.bounds(lo, hi)) return Box{};
    box.intersect(lo, hi);
  }
  return box;
}

Box itemBox(const graphics::Page& page, const graphics::DisplayItem& item) {
  Box box;
  return std::visit(
      [&](const auto& it) {
        using Item = std::decay_t<decltype(it)>;
        Point lo, hi;
        if constexpr (std::is_same_v<Item, graphics::FillItem>) {
          if (isWhite(it.color) || !it.path.bounds(lo, hi)) return Box{};
        } else {
          if (it.isMask && isWhite(it.color)) return Box{};
          graphics::mappedBounds(Point{0, 0}, Point{1, 1},
                                 [&](Point p) { return it.imageToDevice.apply(p); }, lo, hi);
        }
        box.add(lo, hi);
        return clipped(box, page, it.clip);
      },
      item);
}

}  // namespace

std::string boundingBoxComments(const graphics::Page& page) {
  Box marks;
  for (const auto& item : page.items) {
    Box b = itemBox(page, item);
    if (!b.empty()) marks.add(b.lo, b.hi);
  }
  double box[4] = {0, 0, 0, 0};
  if (!marks.empty()) {
    // As gs: coordinates on its 1/256-pixel grid, edges out to whole pixels, then through the
    // inverse of its float default matrix. Device space runs down the page; PostScript's default
    // space up from its bottom edge.
    auto fixed = [](double v) { return std::round(v * 256) / 256; };
    const double toPointsX = 1.0 / static_cast<float>(page.xResolution / 72);
    const double toPointsY = 1.0 / static_cast<float>(page.yResolution / 72);
    box[0] = std::floor(fixed(marks.lo.x)) * toPointsX;
    box[1] = (page.heightPixels - std::ceil(fixed(marks.hi.y))) * toPointsY;
    box[2] = std::ceil(fixed(marks.hi.x)) * toPointsX;
    box[3] = (page.heightPixels - std::floor(fixed(marks.lo.y))) * toPointsY;
  }
  char text[256];
  std::snprintf(text, sizeof text, "%%%%BoundingBox: %d %d %d %d\n%%%%HiResBoundingBox: %f %f %f %f\n",
                static_cast<int>(std::floor(box[0])), static_cast<int>(std::floor(box[1])),
                static_cast<int>(std::ceil(box[2])), static_cast<int>(std::ceil(box[3])), box[0], box[1],
                box[2], box[3]);
  return text;
}

}  // namespace sinew::cli
