#include "paint/page_painter.h"

#include "paint/shading.h"
#include "paint/tile_bitmap.h"
#include "paint/tiling.h"

namespace sinew::paint {

size_t pathBytes(const Path& path) {
  return path.points().size() * sizeof(Point) + path.verbs().size() * sizeof(graphics::Verb);
}

PagePainter::PagePainter(std::function<void(size_t)> checkMemory) : checkMemory_(std::move(checkMemory)) {}

void PagePainter::resetPage() {
  page = graphics::Page();
  pageBytes_ = 0;
  page.xResolution = device.xResolution;
  page.yResolution = device.yResolution;
  page.widthPixels = device.pageWidthPixels();
  page.heightPixels = device.pageHeightPixels();
  pageClips_.clear();
  pageClipOwners_.clear();
}

graphics::ClipId PagePainter::clipIdForPage(const std::shared_ptr<const ClipChain>& clip) {
  if (!clip) return 0;
  auto it = pageClips_.find(clip.get());
  if (it != pageClips_.end()) return it->second;
  // Intern the chain root first, iteratively.
  std::vector<std::shared_ptr<const ClipChain>> todo;
  for (auto c = clip; c && !pageClips_.count(c.get()); c = c->parent) todo.push_back(c);
  for (auto rit = todo.rbegin(); rit != todo.rend(); ++rit) {
    const auto& c = *rit;
    graphics::ClipId parent = c->parent ? pageClips_.at(c->parent.get()) : 0;
    graphics::ClipId id = page.addClip(parent, c->path, c->rule);
    pageClips_[c.get()] = id;
    pageClipOwners_.push_back(c);
  }
  return pageClips_.at(clip.get());
}

void PagePainter::fillPathWithColor(const std::shared_ptr<const ClipChain>& clip, const Path& devicePath,
                                    graphics::FillRule rule, Color color) {
  if (devicePath.empty()) return;
  if (capture) {
    capture->fill(devicePath, rule, color, clip);
    return;
  }
  size_t bytes = sizeof(graphics::DisplayItem) + pathBytes(devicePath);
  checkMemory(bytes);
  pageBytes_ += bytes;
  graphics::FillItem item;
  item.path = devicePath;
  item.rule = rule;
  item.color = color;
  item.clip = clipIdForPage(clip);
  page.items.emplace_back(std::move(item));
}

void PagePainter::fillPath(const DeviceGraphicsState& state, const Path& devicePath, graphics::FillRule rule) {
  if (state.color.family == ColorSpaceFamily::Pattern) {
    const TilePattern* p = state.tilePattern.get();
    if (p && p->shading) paintShading(*this, *p->shading, p->matrix, state, devicePath, rule, true);
    else if (p && p->bitmap) paintTileBitmap(*this, *p, *p->bitmap, state, devicePath, rule);
    else if (p) paintTiled(*this, *p, state, devicePath, rule);
    return;
  }
  fillPathWithColor(state.clip, devicePath, rule, state.deviceColor);
}

void PagePainter::fillStrokeOutline(const DeviceGraphicsState& state, const Path& outline,
                                    const Path& strokedPath, const Matrix& ctm) {
  const bool plainColor = state.color.family != ColorSpaceFamily::Pattern;
  if (capture && plainColor && !outline.empty()) {
    capture->fillStroke(outline, strokedPath, ctm, state.stroke, state.deviceColor, state.clip);
    return;
  }
  if (!device.keepsStrokes || capture || !plainColor || outline.empty()) {
    fillPath(state, outline, graphics::FillRule::NonZero);
    return;
  }
  const size_t originBytes = sizeof(graphics::StrokeOrigin) + pathBytes(strokedPath) +
                             state.stroke.dashArray.size() * sizeof(double);
  checkMemory(originBytes);
  fillPathWithColor(state.clip, outline, graphics::FillRule::NonZero, state.deviceColor);
  pageBytes_ += originBytes;
  auto& item = std::get<graphics::FillItem>(page.items.back());
  item.stroke = std::make_shared<const graphics::StrokeOrigin>(graphics::StrokeOrigin{strokedPath, ctm, state.stroke});
}

void PagePainter::addImage(const std::shared_ptr<const ClipChain>& clip, graphics::ImageItem item) {
  if (capture) return;  // images are not part of skeletal stroke flesh (docs/skeletal.md)
  size_t bytes = sizeof(graphics::DisplayItem) + item.samples.size();
  checkMemory(bytes);
  pageBytes_ += bytes;
  item.clip = clipIdForPage(clip);
  page.items.emplace_back(std::move(item));
}

}  // namespace sinew::paint
