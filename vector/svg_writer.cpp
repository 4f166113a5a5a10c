#include "vector/svg_writer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "vector/drawable.h"
#include "vector/encoding.h"
#include "vector/far_geometry.h"
#include "vector/number_format.h"
#include "vector/svg_text.h"
#include "vector/png_encoder.h"

namespace sinew::vector {

namespace {

using graphics::Point;
using graphics::Verb;

// Device pixels to points, y down as in both, from the bottom of the page as the default user
// space is (so the drawing does not move with the rounding of the page to pixels).
graphics::Matrix deviceToSvgPoints(const graphics::Page& page) {
  return graphics::concat(deviceToPoints(page), {1, 0, 0, -1, 0, pageSizePoints(page)->height});
}

// Path data of `path` mapped by `map`, with `decimals` places.
std::string pathDataMapped(const graphics::Path& path, const graphics::Matrix& map, int decimals) {
  std::string d;
  auto appendPoint = [&](std::string& out, Point p) {
    p = map.apply(p);
    appendNumber(out, p.x, decimals);
    out += ' ';
    appendNumber(out, p.y, decimals);
  };
  for (const graphics::Segment& s : graphics::segmentsOf(path)) {
    if (!d.empty() && s.verb != Verb::Close) d += ' ';
    switch (s.verb) {
      case Verb::Move:
        d += 'M';
        appendPoint(d, s.points[0]);
        break;
      case Verb::Line:
      case Verb::Cubic:
        // A segment without a current point starts a subpath at its end, as in the PDF writer.
        if (!s.hasCurrentPoint) {
          d += 'M';
          appendPoint(d, s.end());
        } else if (s.verb == Verb::Line) {
          d += 'L';
          appendPoint(d, s.points[0]);
        } else {
          d += 'C';
          appendPoint(d, s.points[0]);
          d += ' ';
          appendPoint(d, s.points[1]);
          d += ' ';
          appendPoint(d, s.points[2]);
        }
        break;
      case Verb::Close:
        if (s.hasCurrentPoint) d += 'Z';
        break;
    }
  }
  return d;
}

// Path data in points of the device path clipped to the far box if it reaches outside
// (far_geometry.h).
std::string pathData(const graphics::Page& page, const graphics::Path& path) {
  return withPathInBox(path, farBox(page), [&](const graphics::Path& inBox) {
    return pathDataMapped(inBox, deviceToSvgPoints(page), kPointDecimals);
  });
}

void appendMatrixAttribute(std::string& out, const graphics::Matrix& m) {
  out += " transform=\"matrix(";
  const int linear = linearDecimals(m);
  const double values[6] = {m.a, m.b, m.c, m.d, m.tx, m.ty};
  for (int i = 0; i < 6; ++i) {
    if (i > 0) out += ' ';
    appendNumber(out, values[i], i < 4 ? linear : kPointDecimals + 1);
  }
  out += ")\"";
}

const char* ruleName(graphics::FillRule rule) {
  return rule == graphics::FillRule::EvenOdd ? "evenodd" : "nonzero";
}

// Colour components as bytes; NaN counts as 0.
std::array<uint8_t, 3> colorBytes(const graphics::Color& color) {
  std::array<uint8_t, 3> bytes{};
  const float components[3] = {color.r, color.g, color.b};
  for (int i = 0; i < 3; ++i) {
    const double clamped = components[i] >= 0 ? (components[i] <= 1 ? components[i] : 1.0) : 0.0;
    bytes[size_t(i)] = static_cast<uint8_t>(std::lround(clamped * 255));
  }
  return bytes;
}

std::string hexColor(const graphics::Color& color) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex = "#";
  for (uint8_t byte : colorBytes(color)) {
    hex += kDigits[byte >> 4];
    hex += kDigits[byte & 15];
  }
  return hex;
}

std::string clipId(graphics::ClipId clip) { return "clip" + std::to_string(clip); }

// Nested groups, one per clip of the chain, so readers intersect the clips by nesting alone
// (librsvg ignores clip-path on a <clipPath> element). Items with the same chain share groups.
class ClipGroups {
 public:
  explicit ClipGroups(std::string& out) : out_(out) {}
  void enter(const std::vector<graphics::ClipId>& chain) {
    size_t common = 0;
    while (common < open_.size() && common < chain.size() && open_[common] == chain[common]) ++common;
    while (open_.size() > common) {
      out_ += "</g>\n";
      open_.pop_back();
    }
    for (size_t i = common; i < chain.size(); ++i) {
      out_ += "<g clip-path=\"url(#" + clipId(chain[i]) + ")\">\n";
      open_.push_back(chain[i]);
    }
  }
  void closeAll() { enter({}); }

 private:
  std::string& out_;
  std::vector<graphics::ClipId> open_;
};

// Clips that drawable items use, with their ancestors, in id order (parents first).
std::set<graphics::ClipId> usedClips(const DrawableItems& drawable) {
  std::set<graphics::ClipId> used;
  graphics::ClipId previous = 0;
  for (const graphics::DisplayItem& item : drawable.page().items) {
    if (!drawable.isDrawable(item)) continue;
    const graphics::ClipId clip = std::visit([](const auto& x) { return x.clip; }, item);
    if (clip == previous) continue;  // runs of items share a clip
    previous = clip;
    const std::vector<graphics::ClipId> chain = drawable.clipChain(clip);
    used.insert(chain.begin(), chain.end());
  }
  return used;
}

void appendClipDefinitions(std::string& out, const DrawableItems& drawable) {
  const graphics::Page& page = drawable.page();
  const std::set<graphics::ClipId> used = usedClips(drawable);
  if (used.empty()) return;
  out += "<defs>\n";
  for (graphics::ClipId id : used) {
    const graphics::ClipNode& node = page.clips[id];
    out += "<clipPath id=\"" + clipId(id) + "\"><path d=\"" +
           pathData(page, node.path) + "\" clip-rule=\"" + ruleName(node.rule) + "\"/></clipPath>\n";
  }
  out += "</defs>\n";
}

// librsvg (2.54) ignores image-rendering and smooths every magnified image. An image without
// /Interpolate is therefore embedded with each sample repeated `factor` times each way, so any
// smoothing blurs about a device pixel at sample edges, as antialiasing does in the other formats.
int replicationFactor(const graphics::ImageItem& image) {
  if (image.interpolate) return 1;
  constexpr int kMaxFactor = 8;
  constexpr double kMaxPixels = 16e6;
  const graphics::Matrix& m = image.imageToDevice;
  const double sampleSize = std::min(std::hypot(m.a, m.b), std::hypot(m.c, m.d));  // in device pixels
  int factor = static_cast<int>(std::clamp(std::ceil(sampleSize), 1.0, double(kMaxFactor)));
  const double samples = double(image.width) * double(image.height);
  while (factor > 1 && samples * factor * factor > kMaxPixels) --factor;
  return factor;
}

std::string replicated(std::string_view pixels, int width, int height, int bytesPerPixel, int factor) {
  if (factor == 1) return std::string(pixels);
  const size_t rowBytes = size_t(width) * size_t(bytesPerPixel);
  std::string out;
  out.reserve(pixels.size() * size_t(factor) * size_t(factor));
  std::string row;
  for (size_t y = 0; y < size_t(height); ++y) {
    row.clear();
    for (size_t x = 0; x < size_t(width); ++x) {
      const std::string_view pixel = pixels.substr(y * rowBytes + x * size_t(bytesPerPixel), size_t(bytesPerPixel));
      for (int k = 0; k < factor; ++k) row += pixel;
    }
    for (int k = 0; k < factor; ++k) out += row;
  }
  return out;
}

std::string imagePng(const graphics::ImageItem& image) {
  const int factor = replicationFactor(image);
  PngColor color = image.components == 1 ? PngColor::Gray : PngColor::Rgb;
  std::string pixels;
  if (image.isMask) {
    // The fill colour everywhere, the mask as alpha.
    color = PngColor::Rgba;
    const std::array<uint8_t, 3> bytes = colorBytes(image.color);
    const char rgb[3] = {char(bytes[0]), char(bytes[1]), char(bytes[2])};
    const std::string_view alpha = sampleBytes(image);
    pixels.reserve(alpha.size() * 4);
    for (char a : alpha) {
      pixels.append(rgb, 3);
      pixels += a;
    }
  } else {
    pixels = sampleBytes(image);
  }
  const int bytesPerPixel = static_cast<int>(color);
  return encodePng(image.width * factor, image.height * factor, color,
                   replicated(pixels, image.width, image.height, bytesPerPixel, factor));
}

// Images go inside the clip groups; the PNG, whatever its pixel count, fills width x height.
void appendImage(std::string& out, const graphics::Page& page, const graphics::ImageItem& image) {
  out += "<image width=\"" + std::to_string(image.width) + "\" height=\"" + std::to_string(image.height) +
         "\" preserveAspectRatio=\"none\"";
  if (!image.interpolate) out += " image-rendering=\"optimizeSpeed\"";
  appendMatrixAttribute(out, graphics::concat(image.imageToDevice, deviceToSvgPoints(page)));
  // xlink:href rather than SVG 2's plain href: SVG 1.1 readers know only the former.
  out += " xlink:href=\"data:image/png;base64," + base64(imagePng(image)) + "\"/>\n";
}

const char* capName(graphics::LineCap cap) {
  switch (cap) {
    case graphics::LineCap::Butt: return "butt";
    case graphics::LineCap::Round: return "round";
    case graphics::LineCap::Square: return "square";
  }
  return "butt";
}

const char* joinName(graphics::LineJoin join) {
  switch (join) {
    case graphics::LineJoin::Miter: return "miter";
    case graphics::LineJoin::Round: return "round";
    case graphics::LineJoin::Bevel: return "bevel";
  }
  return "miter";
}

// A stroke in its user space, placed by a transform. A hairline (width 0) is a stroke one CSS
// pixel wide whatever the transform, as vector-effect makes it; SVG would draw nothing at 0.
void appendStroke(std::string& out, const graphics::Page& page, const graphics::FillItem& fill,
                  const DrawableItems::Stroke& stroke) {
  const graphics::Matrix userToPoints = graphics::concat(stroke.ctm, deviceToSvgPoints(page));
  const int decimals = decimalsMappedToPoints(userToPoints);
  const graphics::StrokeStyle& style = *stroke.style;
  out += "<path d=\"" + pathDataMapped(stroke.userPath, graphics::Matrix(), decimals) + '"';
  appendMatrixAttribute(out, userToPoints);
  out += " fill=\"none\" stroke=\"" + hexColor(fill.color) + '"';
  if (style.lineWidth == 0) out += " stroke-width=\"1\" vector-effect=\"non-scaling-stroke\"";
  else out += " stroke-width=\"" + formatNumber(std::abs(style.lineWidth), decimals) + '"';
  if (style.cap != graphics::LineCap::Butt) out += std::string(" stroke-linecap=\"") + capName(style.cap) + '"';
  if (style.join != graphics::LineJoin::Miter) out += std::string(" stroke-linejoin=\"") + joinName(style.join) + '"';
  if (style.miterLimit != 4) out += " stroke-miterlimit=\"" + formatNumber(std::max(style.miterLimit, 1.0), 4) + '"';
  if (!style.dashArray.empty()) {
    out += " stroke-dasharray=\"";
    for (size_t i = 0; i < style.dashArray.size(); ++i) {
      if (i > 0) out += ' ';
      out += formatNumber(style.dashArray[i], decimals);
    }
    out += "\" stroke-dashoffset=\"" + formatNumber(style.dashOffset, decimals) + '"';
  }
  out += "/>\n";
}

}  // namespace

std::string svgDocument(const graphics::Page& page) {
  const PageSizePoints size = *pageSizePoints(page);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\"";
  out += " width=\"" + formatNumber(size.width, 3) + "pt\" height=\"" + formatNumber(size.height, 3) + "pt\"";
  out += " viewBox=\"0 0 " + formatNumber(size.width, 3) + ' ' + formatNumber(size.height, 3) + "\">\n";
  const DrawableItems drawable(page);
  appendClipDefinitions(out, drawable);
  ClipGroups groups(out);
  SvgTextRun text;
  for (const graphics::DisplayItem& item : page.items) {
    if (const auto* fill = std::get_if<graphics::FillItem>(&item)) {
      if (!drawable.isDrawable(*fill)) continue;
      if (!fill->text || (text.open() && text.clip() != fill->clip)) text.end(out);
      if (!text.open()) groups.enter(drawable.clipChain(fill->clip));
      if (std::optional<DrawableItems::Stroke> stroke = drawable.strokeOf(*fill)) {
        appendStroke(out, page, *fill, *stroke);
        continue;
      }
      const std::string path = "<path d=\"" + pathData(page, fill->path) + "\" fill=\"" + hexColor(fill->color) +
                               "\" fill-rule=\"" + ruleName(fill->rule) + "\"/>\n";
      if (fill->text) text.add(*fill, path);
      else out += path;
      continue;
    }
    const auto& image = std::get<graphics::ImageItem>(item);
    if (!drawable.isDrawable(image)) continue;
    text.end(out);
    groups.enter(drawable.clipChain(image.clip));
    appendImage(out, page, image);
  }
  text.end(out);
  groups.closeAll();
  out += "</svg>\n";
  return out;
}

}  // namespace sinew::vector
