#include "raster/clip_masks.h"

namespace sinew::raster {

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

const ClipMask* ClipMaskCache::mask(graphics::ClipId id, IntRect area, Rasterizer& rasterizer) {
  if (id == 0) return nullptr;
  // Walk up while a node's mask is missing or too small, noting what each must be built over:
  // a node's parent must cover the whole region the node is built over.
  chain_.clear();
  IntRect region = area.intersect(band_).intersect((*clipBounds_)[id]);
  graphics::ClipId node = id;
  for (; node != 0; node = parentOf(*page_, node)) {
    const ClipMask* cached = masks_[node].get();
    if (cached && cached->bounds.intersect(region) == region) break;
    // The first build covers what is asked for; a second means the clip is shared: build it all.
    IntRect buildRegion = cached ? (*clipBounds_)[node].intersect(band_) : region;
    chain_.push_back({node, buildRegion});
    region = buildRegion;
  }
  if (cachedBytes_ > kClipMaskCacheBytes) releaseAllBut(node);
  for (size_t i = chain_.size(); i-- > 0;) {
    graphics::ClipId parent = parentOf(*page_, chain_[i].id);
    build(chain_[i].id, chain_[i].region, parent == 0 ? nullptr : masks_[parent].get(), rasterizer);
    // Over budget: the parent is no longer needed for this chain, so let it go.
    if (cachedBytes_ > kClipMaskCacheBytes && parent != 0) release(parent);
  }
  return masks_[id].get();
}

void ClipMaskCache::build(graphics::ClipId id, IntRect region, const ClipMask* parent,
                          Rasterizer& rasterizer) {
  release(id);
  auto mask = std::make_unique<ClipMask>();
  if (!region.empty()) {
    mask->bounds = region;
    mask->coverage.assign(static_cast<size_t>(region.width()) * region.height(), 0);
    const graphics::ClipNode& node = page_->clips[id];
    rasterizer.reset(page_->widthPixels, page_->heightPixels, region);
    rasterizer.addPath(node.path);
    ClipMask& out = *mask;
    rasterizer.sweep(node.rule, antialias_, [&](int y, int x, int count, const uint8_t* row) {
      uint8_t* dst = out.coverage.data() +
                     static_cast<size_t>(y - out.bounds.y0) * out.bounds.width() +
                     (x - out.bounds.x0);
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

void ClipMaskCache::releaseAllBut(graphics::ClipId keep) {
  for (graphics::ClipId other = 1; other < masks_.size(); ++other) {
    if (other != keep) release(other);
  }
}

}  // namespace sinew::raster
