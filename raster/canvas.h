// The pixels of one band while it is being painted: RGBA, 16 bits per channel, premultiplied,
// in the blend space (sRGB-encoded values, or linear light in RenderOptions::Blend::Linear).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "graphics/display_list.h"
#include "raster/image.h"

namespace sinew::raster {

using Pixel16 = std::array<uint16_t, 4>;  // r, g, b, a; premultiplied

enum class BlendSpace { Encoded, Linear };

// An opaque device colour in the blend space.
Pixel16 toBlendSpace(const graphics::Color& color, BlendSpace space);

class BandCanvas {
 public:
  void reset(int width, int top, int height, Pixel16 background);
  int top() const { return top_; }
  int height() const { return height_; }

  // Paints `color` over pixels (x .. x+count-1, y) with coverage[i] (0..255), each first scaled
  // by mask[i] (0..255) when mask is not null.
  void blendSpan(int y, int x, int count, const uint8_t* coverage, const uint8_t* mask,
                 Pixel16 color);
  // As blendSpan, for a band of a gradient painted as many fills (FillItem::gradientBand):
  // joined[i] holds the coverage the gradient's earlier bands gave the pixel, under[i] what the
  // pixel was before the first of them; both are updated here. Bands that abut composite as the
  // parts of one shape: a pixel covered a by one band and b by another ends up a parts the one
  // colour, b parts the other and 1 - a - b what was under them (source-over would leave
  // (1 - a)(1 - b) of it showing through the seam). Coverage beyond 1 (bands that overlap) is
  // painted over as usual.
  void blendGradientSpan(int y, int x, int count, const uint8_t* coverage, const uint8_t* mask,
                         Pixel16 color, uint8_t* joined, Pixel16* under);
  // Paints one pixel with coverage 0..255.
  void blendPixel(int y, int x, Pixel16 color, unsigned coverage) {
    blendInto(pixelAt(x, y), color, coverage);
  }

  // Stores the band's rows into `out`, which must have the band's width and height, converting
  // from the blend space.
  void copyTo(Image& out, BlendSpace space) const;
  void copyTo(Image16& out, BlendSpace space) const;

 private:
  uint16_t* pixelAt(int x, int y) {
    return pixels_.data() + (static_cast<size_t>(y - top_) * width_ + x) * 4;
  }
  // Source-over of an opaque colour at partial coverage: a straight interpolation, in integers
  // so that every thread computes the same bytes.
  static void blendInto(uint16_t* dst, Pixel16 color, unsigned coverage) {
    if (coverage == 0) return;
    if (coverage >= 255) {
      for (int c = 0; c < 4; ++c) dst[c] = color[c];
      return;
    }
    const uint32_t keep = 255 - coverage;
    for (int c = 0; c < 4; ++c) {
      dst[c] = static_cast<uint16_t>((dst[c] * keep + color[c] * coverage + 127) / 255);
    }
  }

  int width_ = 0, top_ = 0, height_ = 0;
  std::vector<uint16_t> pixels_;
};

}  // namespace sinew::raster
