// The display list a page becomes: every painting operator appends device-space items here.
// Strokes and text arrive already converted to filled outlines, so renderers (raster/, vector/)
// only fill paths and draw images, each under a clip. A fill that PostScript's `stroke` made may
// also carry the stroke it came from, for vector output to write as a stroke; a glyph's fill also
// says which glyph of which font it is, for writers that keep text as text.
#pragma once

#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

#include "graphics/glyph_text.h"
#include "graphics/path.h"
#include "graphics/stroke.h"

namespace sinew::graphics {

// Device colour: RGB in encoded (sRGB) values 0..1; DeviceGray/CMYK/HSB are converted on the way in.
struct Color {
  float r = 0, g = 0, b = 0;
  friend bool operator==(const Color&, const Color&) = default;
};

// A clip is an intersection of paths; nodes form a tree so gsave/grestore share prefixes.
// Id 0 is "no clip": the whole page.
using ClipId = uint32_t;
struct ClipNode {
  ClipId parent = 0;
  Path path;  // device space
  FillRule rule = FillRule::NonZero;
};

// The stroke a fill is the outline of: the path as it was stroked (device space, as the graphics
// state keeps it), the CTM it was stroked under and the line parameters in that user space.
struct StrokeOrigin {
  Path devicePath;
  Matrix ctm;
  StrokeStyle style;
};

// A fill that is a band of a gradient painted as many fills (FillItem::gradientBand).
enum class GradientBand : uint8_t { None, First, Next };

struct FillItem {
  Path path;  // device space, may contain curves
  FillRule rule = FillRule::NonZero;
  Color color;
  ClipId clip = 0;
  // Set when the fill is the outline of a PostScript stroke and the device keeps strokes
  // (vector output): the rasterizer fills `path`, vector writers stroke `stroke`.
  std::shared_ptr<const StrokeOrigin> stroke;
  // Set when the fill is a glyph shown with a font a writer may embed (graphics/glyph_text.h).
  std::shared_ptr<const GlyphText> text;
  // Set when the fill is a band of a gradient that PostScript paints as many abutting fills, each
  // a small step of colour from the last (pdftops' axialSH and radialSH): the rasterizer
  // composites the bands' antialiased edges as those of one shape, so that the background does
  // not show through the edges they share (paint::PagePainter decides).
  GradientBand gradientBand = GradientBand::None;
};

// A sampled image: samples are 8-bit, row-major, first row at image-space y = 0.
// imageToDevice maps the unit square of image space ([0,width]x[0,height] sample grid) to device.
struct ImageItem {
  int width = 0, height = 0;
  int components = 3;          // 1 gray, 3 RGB; CMYK is converted to RGB before it gets here
  std::vector<uint8_t> samples;
  Matrix imageToDevice;
  bool isMask = false;         // imagemask: samples are 0/255 alpha, painted in `color`
  bool glyphMask = false;      // an imagemask a Type 3 glyph painted (antialiased as text)
  Color color;
  bool interpolate = false;
  ClipId clip = 0;
};

using DisplayItem = std::variant<FillItem, ImageItem>;

struct Page {
  int widthPixels = 0, heightPixels = 0;
  double xResolution = 72, yResolution = 72;
  std::vector<DisplayItem> items;
  std::vector<ClipNode> clips{ClipNode{}};  // clips[0] is the whole page

  ClipId addClip(ClipId parent, Path path, FillRule rule) {
    clips.push_back(ClipNode{parent, std::move(path), rule});
    return static_cast<ClipId>(clips.size() - 1);
  }
};

}  // namespace sinew::graphics
