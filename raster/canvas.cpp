#include "raster/canvas.h"

#include <algorithm>
#include <cmath>

#include "raster/transfer.h"

namespace sinew::raster {

namespace {

uint16_t channel16(float value, BlendSpace space) {
  double v = value >= 0 ? std::min<double>(value, 1.0) : 0.0;  // NaN becomes 0 too
  if (space == BlendSpace::Linear) v = srgbToLinear(v);
  return static_cast<uint16_t>(std::lround(v * 65535));
}

// From a premultiplied linear channel to a premultiplied encoded one, both 0..65535.
double encodePremultiplied(uint16_t value, uint16_t alpha) {
  if (alpha == 0) return 0;
  double straight = std::min(1.0, static_cast<double>(value) / alpha);
  return linearToSrgb(straight) * alpha;
}

}  // namespace

Pixel16 toBlendSpace(const graphics::Color& color, BlendSpace space) {
  return {channel16(color.r, space), channel16(color.g, space), channel16(color.b, space), 65535};
}

void BandCanvas::reset(int width, int top, int height, Pixel16 background) {
  width_ = width;
  top_ = top;
  height_ = height;
  const size_t rowSamples = static_cast<size_t>(width) * 4;
  pixels_.resize(rowSamples * height);
  if (pixels_.empty()) return;
  for (size_t i = 0; i < rowSamples; i += 4) {
    std::copy(background.begin(), background.end(), pixels_.begin() + i);
  }
  for (int y = 1; y < height; ++y) {
    std::copy_n(pixels_.begin(), rowSamples, pixels_.begin() + y * rowSamples);
  }
}

void BandCanvas::blendSpan(int y, int x, int count, const uint8_t* coverage, const uint8_t* mask,
                           Pixel16 color) {
  uint16_t* dst = pixelAt(x, y);
  if (!mask) {
    for (int i = 0; i < count; ++i, dst += 4) blendInto(dst, color, coverage[i]);
    return;
  }
  for (int i = 0; i < count; ++i, dst += 4)
    blendInto(dst, color, (coverage[i] * mask[i] + 127u) / 255);
}

void BandCanvas::blendGradientSpan(int y, int x, int count, const uint8_t* coverage, const uint8_t* mask,
                                   Pixel16 color, uint8_t* joined, Pixel16* under) {
  uint16_t* dst = pixelAt(x, y);
  for (int i = 0; i < count; ++i, dst += 4) {
    const unsigned own = mask ? (coverage[i] * mask[i] + 127u) / 255 : coverage[i];
    if (own == 0) continue;
    const unsigned before = joined[i];
    if (before == 0) std::copy_n(dst, 4, under[i].begin());
    const unsigned added = std::min(own, 255 - before);
    joined[i] = static_cast<uint8_t>(before + added);
    if (added > 0) {  // dst += added * (color - under): the band's share replaces what was under
      for (int c = 0; c < 4; ++c) {
        const int change = static_cast<int>(color[c]) - under[i][c];
        const int step = (change * static_cast<int>(added) + (change >= 0 ? 127 : -127)) / 255;
        dst[c] = static_cast<uint16_t>(std::clamp(dst[c] + step, 0, 65535));
      }
    }
    if (own > added) blendInto(dst, color, own - added);
  }
}

void BandCanvas::copyTo(Image& out, BlendSpace space) const {
  const TransferTables& tables = transferTables();
  for (int y = 0; y < height_; ++y) {
    const uint16_t* src = pixels_.data() + static_cast<size_t>(y) * width_ * 4;
    uint8_t* dst = out.row(y);
    if (space == BlendSpace::Encoded) {
      // One flat loop over the samples, which the compiler vectorizes.
      const size_t samples = static_cast<size_t>(width_) * 4;
      for (size_t i = 0; i < samples; ++i) {
        dst[i] = static_cast<uint8_t>((src[i] * 255u + 32767) / 65535);
      }
      continue;
    }
    for (int x = 0; x < width_; ++x, src += 4, dst += 4) {
      uint16_t alpha = src[3];
      dst[3] = static_cast<uint8_t>((alpha * 255u + 32767) / 65535);
      for (int c = 0; c < 3; ++c) {
        if (alpha == 65535) {
          dst[c] = tables.encoded8FromLinear16[src[c]];
        } else {
          dst[c] = static_cast<uint8_t>(std::lround(encodePremultiplied(src[c], alpha) / 257));
        }
      }
    }
  }
}

void BandCanvas::copyTo(Image16& out, BlendSpace space) const {
  const TransferTables& tables = transferTables();
  for (int y = 0; y < height_; ++y) {
    const uint16_t* src = pixels_.data() + static_cast<size_t>(y) * width_ * 4;
    uint16_t* dst = out.row(y);
    if (space == BlendSpace::Encoded) {
      std::copy(src, src + static_cast<size_t>(width_) * 4, dst);
      continue;
    }
    for (int x = 0; x < width_; ++x, src += 4, dst += 4) {
      uint16_t alpha = src[3];
      dst[3] = alpha;
      for (int c = 0; c < 3; ++c) {
        dst[c] = alpha == 65535
                     ? tables.encoded16FromLinear16[src[c]]
                     : static_cast<uint16_t>(std::lround(encodePremultiplied(src[c], alpha)));
      }
    }
  }
}

}  // namespace sinew::raster
