// Coverage masks for the clips of a page, computed per band on demand and cached by clip id.
// A mask is first built only over the area the first item under it needs, so a clip used once
// (gsave ... clip ... grestore around one small item) costs that item's area; when a later item
// needs more, the mask is rebuilt over the clip's whole extent in the band, once.
#pragma once

#include <memory>
#include <vector>

#include "graphics/display_list.h"
#include "raster/rasterizer.h"

namespace sinew::raster {

// Masks kept per band beyond this are dropped and rebuilt when needed again (one chain's masks,
// each at most a band, may go past it while they are built).
inline constexpr size_t kClipMaskCacheBytes = size_t{64} << 20;

struct ClipMask {
  IntRect bounds;                 // nothing outside is visible
  std::vector<uint8_t> coverage;  // bounds.width() x bounds.height(), 0..255

  const uint8_t* rowAt(int x, int y) const {
    return coverage.data() + static_cast<size_t>(y - bounds.y0) * bounds.width() + (x - bounds.x0);
  }
};

// The pixel bounds of every clip of the page: its own path's bounds within its parent's.
// A parent id that is not smaller than the node's own id (which addClip never makes) is read
// as 0, so chains always end.
std::vector<IntRect> clipPixelBounds(const graphics::Page& page);

inline graphics::ClipId parentOf(const graphics::Page& page, graphics::ClipId id) {
  graphics::ClipId parent = page.clips[id].parent;
  return parent < id ? parent : 0;
}

class ClipMaskCache {
 public:
  void reset(const graphics::Page& page, const std::vector<IntRect>& clipBounds, IntRect band,
             bool antialias);
  // The mask of clip `id` covering at least `area` (within the band and the clip's bounds);
  // null for clip 0, the whole page. The id must be valid. Uses `rasterizer`, so call it before
  // starting a shape of one's own; the pointer stays valid until the next call.
  const ClipMask* mask(graphics::ClipId id, IntRect area, Rasterizer& rasterizer);

 private:
  struct PendingBuild {
    graphics::ClipId id;
    IntRect region;
  };
  void build(graphics::ClipId id, IntRect region, const ClipMask* parent, Rasterizer& rasterizer);
  void release(graphics::ClipId id);
  void releaseAllBut(graphics::ClipId keep);

  const graphics::Page* page_ = nullptr;
  const std::vector<IntRect>* clipBounds_ = nullptr;
  IntRect band_;
  bool antialias_ = true;
  std::vector<std::unique_ptr<ClipMask>> masks_;
  size_t cachedBytes_ = 0;
  std::vector<PendingBuild> chain_;
};

}  // namespace sinew::raster
