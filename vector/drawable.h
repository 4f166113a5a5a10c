// What of a display list can be written: every writer skips the same items, so a page looks the
// same in PDF, SVG and EPS. Skipped are items that paint nothing (paths without segments, images
// without samples or with a singular matrix) and items that cannot be represented (NaN or
// infinite coordinates, sample buffers shorter than their size says, broken clip trees).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "graphics/display_list.h"

namespace sinew::vector {

// Longer dash arrays are written as the outline (PDF readers limit arrays; no real file has them).
inline constexpr size_t kMaxWrittenDashes = 1000;

bool isFinite(const graphics::Path& path);
bool isFinite(const graphics::Matrix& m);
// True if the path has a line or curve: a path of movetos alone fills and clips to nothing.
bool hasSegments(const graphics::Path& path);

// True if the path is finite and, once clipped to the page's far box (far_geometry.h), still has
// a segment.
bool paintsSomething(const graphics::Page& page, const graphics::Path& path);

// The items of one page that can be written, with the page's clips checked once: a clip is
// usable if its parent is usable and older than it (which also rules out cycles) and its path
// paints something. Items under an unusable clip are skipped: it is broken, or clips all away.
class DrawableItems {
 public:
  explicit DrawableItems(const graphics::Page& page);

  const graphics::Page& page() const { return page_; }
  bool isUsableClip(graphics::ClipId clip) const;
  // The clips from the outermost to `clip` itself, without the page (id 0); `clip` must be usable.
  std::vector<graphics::ClipId> clipChain(graphics::ClipId clip) const;

  bool isDrawable(const graphics::FillItem& fill) const;
  bool isDrawable(const graphics::ImageItem& image) const;
  bool isDrawable(const graphics::DisplayItem& item) const;

  // The stroke a drawable fill can be written as instead of its outline (graphics::StrokeOrigin),
  // or nullopt: the fill did not come from `stroke`, or its stroke cannot be written faithfully
  // (a CTM without inverse, non-finite parameters, a dash that is not a usable pattern, a path
  // reaching outside the far box, which only outlines are clipped to).
  struct Stroke {
    graphics::Path userPath;      // the stroked path in the user space it was stroked in
    graphics::Matrix ctm;         // user space to device
    const graphics::StrokeStyle* style;
  };
  std::optional<Stroke> strokeOf(const graphics::FillItem& fill) const;

 private:
  const graphics::Page& page_;
  std::vector<bool> usableClips_;  // by clip id
};

// Bytes per sample as the samples hold them: masks have one byte (0 or 255) per sample.
int imageComponents(const graphics::ImageItem& image);

// The page size in PostScript points, the pixels' size snapped to whole points within half a
// pixel (the size asked for, whatever the resolution); nullopt if the page has no area or a
// useless resolution.
struct PageSizePoints {
  double width = 0, height = 0;
};
std::optional<PageSizePoints> pageSizePoints(const graphics::Page& page);
// Maps device pixels (y down) to points (y up), the origin at the bottom of the page as in
// PostScript's default user space.
graphics::Matrix deviceToPoints(const graphics::Page& page);

}  // namespace sinew::vector
