// What painting appends to the display list. fill, stroke, show and image end here with a
// device-space path (or image) and the device side of the graphics state; the painter puts the
// item on the page under the state's clip, or hands it to a capture while a skeletal stroke's
// picture or a pattern's tile is being recorded, and turns a pattern colour into tiled fills.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "graphics/display_list.h"
#include "paint/graphics_state.h"

namespace sinew::paint {

// While a skeletal stroke's /Picture, a speed-lines object or a pattern's PaintProc runs,
// painting is recorded here instead of going to the page. Paths arrive in device space, which is
// the capture's own space, with the clip chain they were painted under.
class PaintCapture {
 public:
  virtual ~PaintCapture() = default;
  virtual void fill(const Path& devicePath, graphics::FillRule rule, Color color,
                    const std::shared_ptr<const ClipChain>& clip) = 0;
  // The outline of stroking `strokedPath` (device space) under `ctm` with `style`, in a plain
  // colour: a fill, unless the capture keeps what was stroked.
  virtual void fillStroke(const Path& outline, const Path& strokedPath, const Matrix& ctm,
                          const graphics::StrokeStyle& style, Color color,
                          const std::shared_ptr<const ClipChain>& clip) {
    (void)strokedPath, (void)ctm, (void)style;
    fill(outline, graphics::FillRule::NonZero, color, clip);
  }
};

// Raised when painting would do more work than any page can use (a pattern's cells over a huge
// area); the operator that painted reports it as limitcheck.
struct PaintLimitExceeded : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class PagePainter {
 public:
  // `checkMemory(bytes)` is asked before the display list grows to `bytes` (besides whatever else
  // the caller counts) and throws when that is over the budget.
  explicit PagePainter(std::function<void(size_t bytes)> checkMemory);

  DeviceSetup device;
  graphics::Page page;
  PaintCapture* capture = nullptr;  // non-null while painting is being recorded

  // A blank page of the device's size.
  void resetPage();
  // The default matrix of the device.
  Matrix defaultMatrix() const { return device.defaultMatrix(); }

  // Fills a device path with the state's colour (tiles when it is a pattern) under its clip.
  void fillPath(const DeviceGraphicsState& state, const Path& devicePath, graphics::FillRule rule);
  // Fills a device path with `color` under `clip`.
  void fillPathWithColor(const std::shared_ptr<const ClipChain>& clip, const Path& devicePath,
                         graphics::FillRule rule, Color color);
  // Fills `outline`, the outline of stroking the state's path under `ctm` (the state's CTM, or
  // rectstroke's with its matrix), and when the device keeps strokes and the colour is a plain
  // one, records that stroke on the item.
  void fillStrokeOutline(const DeviceGraphicsState& state, const Path& outline, const Path& strokedPath,
                         const Matrix& ctm);
  // Puts an image on the page under `clip` (captures do not record images).
  void addImage(const std::shared_ptr<const ClipChain>& clip, graphics::ImageItem item);

  // The bytes the display list holds.
  size_t displayListBytes() const { return pageBytes_; }
  // Throws (through the budget callback) unless `extra` more bytes fit besides the display list.
  void checkMemory(size_t extra) const { checkMemory_(pageBytes_ + extra); }

 private:
  graphics::ClipId clipIdForPage(const std::shared_ptr<const ClipChain>& clip);
  // Fills with the state's colour; `mayBeGradientBand`: a fill (not a stroke's outline) that
  // may continue a gradient painted as many fills.
  void fillWithState(const DeviceGraphicsState& state, const Path& devicePath, graphics::FillRule rule,
                     bool mayBeGradientBand);
  // Marks the fill just appended as a band of a gradient when it continues one (below).
  void markGradientBand();

  std::function<void(size_t)> checkMemory_;
  size_t pageBytes_ = 0;
  std::unordered_map<const ClipChain*, graphics::ClipId> pageClips_;
  std::vector<std::shared_ptr<const ClipChain>> pageClipOwners_;  // keep interned chains alive
  // The fills that may be the bands of one gradient: consecutive items on the page, each a fill
  // that may be a band, under one clip. A gradient grows from its first band's colour at one end
  // (`end`: the band last added there) and may be capped by fills close to either end's colour
  // (pdftops paints the extensions after the bands).
  struct GradientRun {
    size_t nextIndex = 0;  // the display-list index the next candidate must have
    graphics::ClipId clip = 0;
    Color first, end;
    bool bands = false;  // the run has become a gradient
  };
  GradientRun gradientRun_;
};

// The bytes a path's points and verbs take.
size_t pathBytes(const Path& path);

}  // namespace sinew::paint
