// Rendered pages: RGBA, premultiplied alpha, sRGB-encoded values, rows from the top.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace sinew::raster {

template <typename Sample>
struct BasicImage {
  static constexpr int kChannels = 4;
  static constexpr int kMaxValue = std::numeric_limits<Sample>::max();

  int width = 0, height = 0;
  double xResolution = 72, yResolution = 72;  // pixels per inch
  std::vector<Sample> pixels;                 // width * height * 4 samples

  bool empty() const { return width <= 0 || height <= 0; }
  Sample* row(int y) { return pixels.data() + static_cast<size_t>(y) * width * kChannels; }
  const Sample* row(int y) const {
    return pixels.data() + static_cast<size_t>(y) * width * kChannels;
  }
  const Sample* pixel(int x, int y) const { return row(y) + static_cast<size_t>(x) * kChannels; }
  void allocate(int w, int h) {
    width = w;
    height = h;
    pixels.assign(static_cast<size_t>(w) * h * kChannels, 0);
  }
};

using Image = BasicImage<uint8_t>;     // what most callers want
using Image16 = BasicImage<uint16_t>;  // for 16-bit PNG/TIFF and EXR

}  // namespace sinew::raster
