#include "raster/clip_masks.h"

namespace sinew::raster {

namespace {
// Masks kept per band beyond this are dropped and rebuilt when needed again.
constexpr size_t kCacheBudgetBytes = size_t{64} << 20;
}  // namespace

std::vector<IntRect> clipPixelBounds(const graphics::Page& page) {
  std::vector<IntRect> bounds(page.clips.size());
  if (bounds.empty()) return bounds;
  bounds[0] = IntRect{0, 0, page.widthPixels, page.heightPixels};
  for (graphics::ClipId id = 1; id < bounds.size(); ++id) {
    bounds[id] = pathPixelBounds(page.clips[id].path, page.widthPixels, page.heightPixels)
                     .intersect(bounds[parentOf(page, id)]);
  }
  return bounds;
}

void ClipMaskCache::reset(const graphics::Page& page, const std::vector<IntRect>& clipBounds,
                          IntRect band, bool antialias) {
  page_ = &page;
  clipBounds_ = &clipBounds;
  band_ = band;
  antialias_ = antialias;
  masks_.clear();
  masks_.resize(page.clips.size());
  cachedBytes_ = 0;
}

const ClipMask* ClipMaskCache::mask(graphics::ClipId id, Rasterizer& rasterizer) {
  if (id == 0) return nullptr;
  if (masks_[id]) return masks_[id].get();
  // Walk up to the nearest ancestor already built (or the page), then build downwards.
  chain_.clear();
  for (graphics::ClipId node = id; node != 0 && !masks_[node]; node = parentOf(*page_, node)) {
    chain_.push_back(node);
  }
  if (cachedBytes_ > kCacheBudgetBytes) {
    graphics::ClipId keep = parentOf(*page_, chain_.back());
    for (graphics::ClipId other = 1; other < masks_.size(); ++other) {
      if (other != keep) release(other);
    }
  }
  for (size_t i = chain_.size(); i-- > 0;) {
    graphics::ClipId node = chain_[i];
    graphics::ClipId parent = parentOf(*page_, node);
    build(node, parent == 0 ? nullptr : masks_[parent].get(), rasterizer);
    // Over budget: the parent is no longer needed for this chain, so let it go.
    if (cachedBytes_ > kCacheBudgetBytes && parent != 0) release(parent);
  }
  return masks_[id].get();
}

void ClipMaskCache::build(graphics::ClipId id, const ClipMask* parent, Rasterizer& rasterizer) {
  auto mask = std::make_unique<ClipMask>();
  mask->bounds = (*clipBounds_)[id].intersect(band_);
  if (mask->bounds.empty()) {
    mask->bounds = {};
  } else {
    mask->coverage.assign(static_cast<size_t>(mask->bounds.width()) * mask->bounds.height(), 0);
    const graphics::ClipNode& node = page_->clips[id];
    rasterizer.reset(page_->widthPixels, page_->heightPixels, mask->bounds);
    rasterizer.addPath(node.path);
    ClipMask& out = *mask;
    rasterizer.sweep(node.rule, antialias_, [&](int y, int x, int count, const uint8_t* row) {
      uint8_t* dst = out.coverage.data() +
                     static_cast<size_t>(y - out.bounds.y0) * out.bounds.width() + (x - out.bounds.x0);
      const uint8_t* outer = parent ? parent->rowAt(x, y) : nullptr;
      for (int i = 0; i < count; ++i) {
        dst[i] = outer ? static_cast<uint8_t>((row[i] * outer[i] + 127) / 255) : row[i];
      }
    });
  }
  cachedBytes_ += mask->coverage.size();
  masks_[id] = std::move(mask);
}

void ClipMaskCache::release(graphics::ClipId id) {
  if (!masks_[id]) return;
  cachedBytes_ -= masks_[id]->coverage.size();
  masks_[id].reset();
}

}  // namespace sinew::raster
