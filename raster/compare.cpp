#include "raster/compare.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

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
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path);
  if (!input) {
    OIIO::geterror();  // clear the message OpenImageIO keeps for this thread
    return std::nullopt;
  }
  const OIIO::ImageSpec& spec = input->spec();
  const int channels = spec.nchannels;
  if (spec.width <= 0 || spec.height <= 0 || channels <= 0 ||
      static_cast<long long>(spec.width) * spec.height > (1LL << 28)) {
    return std::nullopt;
  }
  std::vector<float> samples(static_cast<size_t>(spec.width) * spec.height * channels);
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, samples.data())) {
    return std::nullopt;
  }
  // Float formats hold linear light; integer formats hold encoded values.
  const bool linear =
      spec.format.basetype == OIIO::TypeDesc::HALF || spec.format.basetype == OIIO::TypeDesc::FLOAT;
  Image image;
  image.allocate(spec.width, spec.height);
  const double perInch = spec.get_string_attribute("ResolutionUnit") == "cm" ? 2.54 : 1.0;
  image.xResolution = spec.get_float_attribute("XResolution", 72) * perInch;
  image.yResolution = spec.get_float_attribute("YResolution", 72) * perInch;
  for (size_t i = 0, n = static_cast<size_t>(spec.width) * spec.height; i < n; ++i) {
    storePixel(samples.data() + i * channels, std::min(channels, 4), linear,
               image.pixels.data() + i * 4);
  }
  return image;
}

}  // namespace sinew::raster
