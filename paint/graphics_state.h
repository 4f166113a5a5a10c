// The device side of the graphics state: what painting needs to know (CTM, current path, clip,
// colour, line parameters, flatness) and the device the pages are made for. The PostScript side
// of the state (the colour space operand, the font dictionary, procedures: the objects the
// collector must see) extends this in operators/graphics_state.h.
#pragma once

#include <memory>
#include <vector>

#include "graphics/display_list.h"
#include "graphics/path.h"
#include "graphics/stroke.h"
#include "paint/color.h"

namespace sinew::paint {

using graphics::Matrix;
using graphics::Path;
using graphics::Point;

// A clip is the intersection of a chain of paths (device space); graphics states share chains.
struct ClipChain {
  std::shared_ptr<const ClipChain> parent;
  Path path;
  graphics::FillRule rule = graphics::FillRule::NonZero;
  size_t depth = 1;       // nodes from here to the root
  size_t chainBytes = 0;  // what the nodes from here to the root hold
};

struct TilePattern;  // paint/tiling.h

struct DeviceGraphicsState {
  Matrix ctm;
  Path path;  // device space
  std::shared_ptr<const ClipChain> clip;
  std::vector<std::shared_ptr<const ClipChain>> savedClips;  // clipsave / cliprestore
  PaintColor color;
  Color deviceColor;  // color converted to device RGB (for a pattern: an uncoloured one's tint)
  // For Indexed, Separation and DeviceN: the colour `color` is in the base or alternate space
  // (what the current...color operators report from, as gs).
  PaintColor alternateColor;
  // In a Pattern space, the tiles setcolor chose (null when none, or before its PaintProc ran).
  std::shared_ptr<const TilePattern> tilePattern;
  graphics::StrokeStyle stroke;
  double flatness = 1.0;
  double screenFrequency = 60, screenAngle = 45;
  bool overprint = false;
  double smoothness = 0.02;  // Level 3 shading tolerance, as gs's initial value

  // The tolerance curves are flattened to, in device pixels (from setflat).
  double flatnessTolerance() const;
  // The colour the current...color operators report from: `color`, or for Indexed, Separation
  // and DeviceN the colour it converts to.
  const PaintColor& reportedColor() const {
    return color.family == ColorSpaceFamily::Indexed || color.family == ColorSpaceFamily::Separation
               ? alternateColor : color;
  }
  // The colour family's device colour, from `color` (device families only).
  void setDeviceColorFromPaint() { deviceColor = toDeviceRgb(color); }
  // initgraphics: the state's device-side defaults under `defaultMatrix`.
  void initGraphics(const Matrix& defaultMatrix);
};

// The output device a page is made for.
struct DeviceSetup {
  double xResolution = 72, yResolution = 72;
  double pageWidthPoints = 595, pageHeightPoints = 842;  // A4, Ghostscript's Debian default
  int widthPixels = 0, heightPixels = 0;                  // fixed size (-g), or 0 from the page size
  Point originOffset;  // user-space translation of the default matrix (-dEPSCrop)
  // Vector output: fills made by `stroke` also record the stroke (graphics::StrokeOrigin).
  bool keepsStrokes = false;

  // The page's size in device pixels.
  int pageWidthPixels() const;
  int pageHeightPixels() const;
  // The default matrix: PostScript points to device pixels, y up, at single precision as gs.
  Matrix defaultMatrix() const;
};

}  // namespace sinew::paint
