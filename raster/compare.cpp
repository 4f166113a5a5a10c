#include "raster/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "raster/imageio_module.h"
#include "raster/transfer.h"

namespace sinew::raster {

double psnr(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size()) return 0;
  double squaredError = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 4) {
    int whiteA = 255 - a.pixels[i + 3], whiteB = 255 - b.pixels[i + 3];
    for (int c = 0; c < 3; ++c) {
      double d = (a.pixels[i + c] + whiteA) - (b.pixels[i + c] + whiteB);
      squaredError += d * d;
    }
  }
  if (squaredError == 0) return std::numeric_limits<double>::infinity();
  double mean = squaredError / (static_cast<double>(a.pixels.size()) / 4 * 3);
  return 10 * std::log10(255.0 * 255.0 / mean);
}

namespace {

uint8_t byteFrom(float v) {
  return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
}

// One pixel of `channels` floats (straight or premultiplied as OpenImageIO hands them over,
// which is premultiplied whenever there is alpha) into 8-bit RGBA.
void storePixel(const float* p, int channels, bool linear, uint8_t* out) {
  float rgb[3], alpha = 1;
  if (channels >= 3) {
    rgb[0] = p[0], rgb[1] = p[1], rgb[2] = p[2];
    if (channels >= 4) alpha = p[3];
  } else {
    rgb[0] = rgb[1] = rgb[2] = p[0];
    if (channels == 2) alpha = p[1];
  }
  alpha = std::clamp(alpha, 0.0f, 1.0f);
  for (int c = 0; c < 3; ++c) {
    float v = rgb[c];
    if (linear) {
      float straight = alpha > 0 ? std::clamp(v / alpha, 0.0f, 1.0f) : 0.0f;
      v = static_cast<float>(linearToSrgb(straight)) * alpha;
    }
    out[c] = byteFrom(v);
  }
  out[3] = byteFrom(alpha);
}

}  // namespace

std::optional<Image> readImage(const std::string& path) {
  std::string error;
  const imageio::Functions* module = imageio::functions(error);
  if (!module) return std::nullopt;
  std::optional<imageio::DecodedImage> decoded = module->decode(path);
  if (!decoded) return std::nullopt;
  const int channels = decoded->channels;
  Image image;
  image.allocate(decoded->width, decoded->height);
  image.xResolution = decoded->xResolution;
  image.yResolution = decoded->yResolution;
  for (size_t i = 0, n = static_cast<size_t>(decoded->width) * decoded->height; i < n; ++i) {
    storePixel(decoded->samples.data() + i * channels, std::min(channels, 4), decoded->linear,
               image.pixels.data() + i * 4);
  }
  return image;
}

}  // namespace sinew::raster
