#include "paint/page_painter.h"

#include <algorithm>
#include <cmath>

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
  gradientRun_ = {};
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
  fillWithState(state, devicePath, rule, true);
}

void PagePainter::fillWithState(const DeviceGraphicsState& state, const Path& devicePath,
                                graphics::FillRule rule, bool mayBeGradientBand) {
  if (state.color.family == ColorSpaceFamily::Pattern) {
    const TilePattern* p = state.tilePattern.get();
    if (p && p->shading) paintShading(*this, *p->shading, p->matrix, state, devicePath, rule, true);
    else if (p && p->bitmap) paintTileBitmap(*this, *p, *p->bitmap, state, devicePath, rule);
    else if (p) paintTiled(*this, *p, state, devicePath, rule);
    return;
  }
  const size_t before = page.items.size();
  fillPathWithColor(state.clip, devicePath, rule, state.deviceColor);
  if (mayBeGradientBand && page.items.size() > before) markGradientBand();
}

namespace {

// The largest step of any colour channel between two bands of one gradient. Programs that paint
// gradients as fills step by about 1/255 (pdftops subdivides until the ends of a band differ by
// 0.004, at most 256 bands, so a steep function steps more).
constexpr float kGradientBandStep = 0.1f;

float largestChannelStep(const Color& a, const Color& b) {
  return std::max({std::fabs(a.r - b.r), std::fabs(a.g - b.g), std::fabs(a.b - b.b)});
}

}  // namespace

// The fill just appended continues the run of candidates when it comes straight after the last
// (nothing else painted between, not even a stroke or a shading's own band) under the same clip.
// Two candidates whose colours differ a little (and not by nothing: fills of one colour are just
// shapes) make the run a gradient, the first its first band; a later candidate is a band when
// its colour is near the growing end's or the first band's, else it begins a new run.
void PagePainter::markGradientBand() {
  const size_t index = page.items.size() - 1;
  auto& current = std::get<graphics::FillItem>(page.items[index]);
  GradientRun& run = gradientRun_;
  const bool follows = index > 0 && run.nextIndex == index && run.clip == current.clip;
  run.nextIndex = index + 1;
  if (follows && run.bands) {
    const float fromEnd = largestChannelStep(run.end, current.color);
    if (fromEnd <= kGradientBandStep || largestChannelStep(run.first, current.color) <= kGradientBandStep) {
      current.gradientBand = graphics::GradientBand::Next;
      if (fromEnd <= kGradientBandStep) run.end = current.color;
      return;
    }
  } else if (follows) {
    const float step = largestChannelStep(run.end, current.color);
    if (step > 0 && step <= kGradientBandStep) {
      std::get<graphics::FillItem>(page.items[index - 1]).gradientBand = graphics::GradientBand::First;
      current.gradientBand = graphics::GradientBand::Next;
      run.bands = true;
      run.end = current.color;
      return;
    }
  }
  run.clip = current.clip;
  run.first = run.end = current.color;
  run.bands = false;
}

void PagePainter::fillStrokeOutline(const DeviceGraphicsState& state, const Path& outline,
                                    const Path& strokedPath, const Matrix& ctm) {
  const bool plainColor = state.color.family != ColorSpaceFamily::Pattern;
  if (capture && plainColor && !outline.empty()) {
    capture->fillStroke(outline, strokedPath, ctm, state.stroke, state.deviceColor, state.clip);
    return;
  }
  if (!device.keepsStrokes || capture || !plainColor || outline.empty()) {
    fillWithState(state, outline, graphics::FillRule::NonZero, false);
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
