#include "raster/image_output.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <utility>
#include <vector>

#include "raster/imageio_module.h"
#include "raster/transfer.h"

namespace sinew::raster {

namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

int channelCount(ChannelLayout layout) {
  switch (layout) {
    case ChannelLayout::Gray: return 1;
    case ChannelLayout::RGB: return 3;
    case ChannelLayout::RGBA: return 4;
  }
  return 3;
}

// IEEE half from a float, rounding to nearest even; for the finite values EXR output needs.
uint16_t halfFromFloat(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  uint32_t sign = (bits >> 16) & 0x8000u;
  uint32_t magnitude = bits & 0x7fffffffu;
  if (magnitude >= 0x47800000u) return static_cast<uint16_t>(sign | 0x7c00u);  // too big: inf
  if (magnitude < 0x38800000u) {
    // Subnormal half (or zero): shift the significand, with its implicit bit, into place.
    if (magnitude < 0x33000000u) return static_cast<uint16_t>(sign);
    uint32_t exponent = magnitude >> 23;
    uint32_t significand = (magnitude & 0x7fffffu) | 0x800000u;
    uint32_t shift = 126 - exponent;  // 14..24
    uint32_t half = significand >> shift;
    uint32_t rest = significand & ((1u << shift) - 1), midpoint = 1u << (shift - 1);
    if (rest > midpoint || (rest == midpoint && (half & 1))) ++half;
    return static_cast<uint16_t>(sign | half);
  }
  uint32_t half = ((magnitude - 0x38000000u) >> 13);
  uint32_t rest = magnitude & 0x1fffu;
  if (rest > 0x1000u || (rest == 0x1000u && (half & 1))) ++half;
  return static_cast<uint16_t>(sign | half);
}

// The samples of `image` as the file will hold them, in `Out` units (uint8_t or uint16_t).
template <typename Out, typename In>
std::vector<Out> integerSamples(const BasicImage<In>& image, ChannelLayout layout) {
  const int channels = channelCount(layout);
  const double scale = static_cast<double>(BasicImage<Out>::kMaxValue) / BasicImage<In>::kMaxValue;
  const uint32_t maxIn = BasicImage<In>::kMaxValue;
  std::vector<Out> out(static_cast<size_t>(image.width) * image.height * channels);
  const double maxOut = BasicImage<Out>::kMaxValue;
  auto convert = [&](double v) {
    return static_cast<Out>(std::lround(std::min(v * scale, maxOut)));
  };
  Out* dst = out.data();
  for (size_t i = 0; i < image.pixels.size(); i += 4, dst += channels) {
    const In* p = image.pixels.data() + i;
    if (layout == ChannelLayout::RGBA) {
      for (int c = 0; c < 4; ++c) dst[c] = convert(p[c]);
      continue;
    }
    // Premultiplied over white: colour plus the uncovered part of the white.
    uint32_t white = maxIn - p[3];
    double r = p[0] + white, g = p[1] + white, b = p[2] + white;
    if (layout == ChannelLayout::RGB) {
      dst[0] = convert(r);
      dst[1] = convert(g);
      dst[2] = convert(b);
    } else {
      dst[0] = convert(0.30 * r + 0.59 * g + 0.11 * b);  // Ghostscript's luminance weights
    }
  }
  return out;
}

// Linear-light, premultiplied half floats for EXR.
template <typename In>
std::vector<uint16_t> linearHalfSamples(const BasicImage<In>& image, ChannelLayout layout) {
  const int channels = channelCount(layout);
  const float maxIn = BasicImage<In>::kMaxValue;
  std::vector<uint16_t> out(static_cast<size_t>(image.width) * image.height * channels);
  uint16_t* dst = out.data();
  for (size_t i = 0; i < image.pixels.size(); i += 4, dst += channels) {
    const In* p = image.pixels.data() + i;
    float alpha = p[3] / maxIn;
    float rgb[3];
    for (int c = 0; c < 3; ++c) {
      float straight = alpha > 0 ? std::min(1.0f, p[c] / maxIn / alpha) : 0.0f;
      float linear = static_cast<float>(srgbToLinear(straight));
      rgb[c] = layout == ChannelLayout::RGBA ? linear * alpha : linear * alpha + (1 - alpha);
    }
    if (layout == ChannelLayout::Gray) {
      dst[0] = halfFromFloat(0.2126f * rgb[0] + 0.7152f * rgb[1] + 0.0722f * rgb[2]);
      continue;
    }
    for (int c = 0; c < 3; ++c) dst[c] = halfFromFloat(rgb[c]);
    if (layout == ChannelLayout::RGBA) dst[3] = halfFromFloat(alpha);
  }
  return out;
}

std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path target(path);
  std::string name = "." + target.filename().string() + ".sinew-" + std::to_string(getpid()) + "-" +
                     std::to_string(counter++) + ".tmp";
  return (target.parent_path() / name).string();
}

std::string writeSamples(const std::string& path, const OutputFormat& format, int width, int height,
                         double xResolution, double yResolution, imageio::SampleType sampleType,
                         const void* samples) {
  std::string error;
  const imageio::Functions* module = imageio::functions(error);
  if (!module) return path + ": " + error;
  const std::string temporary = temporaryPathFor(path);
  imageio::EncodeRequest request;
  request.path = &temporary;
  request.format = format;
  request.width = width;
  request.height = height;
  request.channels = channelCount(format.channels);
  request.xResolution = xResolution;
  request.yResolution = yResolution;
  request.sampleType = sampleType;
  request.samples = samples;
  error = module->encode(request);
  std::error_code ec;
  if (error.empty()) {
    std::filesystem::rename(temporary, path, ec);
    if (ec) error = ec.message();
  }
  if (!error.empty()) {
    std::filesystem::remove(temporary, ec);
    return path + ": " + error;
  }
  return {};
}

template <typename In>
std::string writeAny(const BasicImage<In>& image, const std::string& path,
                     const OutputFormat& requested) {
  if (image.empty() || image.pixels.size() != static_cast<size_t>(image.width) * image.height * 4) {
    return path + ": nothing to write (empty image)";
  }
  OutputFormat format = requested;
  if (format.type == FileType::JPEG || format.bitsPerChannel != 16) format.bitsPerChannel = 8;
  if ((format.type == FileType::JPEG || format.type == FileType::GIF) &&
      format.channels != ChannelLayout::RGB) {
    format.channels = ChannelLayout::RGB;
  }
  if (format.type == FileType::EXR) {
    std::vector<uint16_t> samples = linearHalfSamples(image, format.channels);
    return writeSamples(path, format, image.width, image.height, image.xResolution,
                        image.yResolution, imageio::SampleType::Half, samples.data());
  }
  if (format.bitsPerChannel == 16) {
    std::vector<uint16_t> samples = integerSamples<uint16_t>(image, format.channels);
    return writeSamples(path, format, image.width, image.height, image.xResolution,
                        image.yResolution, imageio::SampleType::UInt16, samples.data());
  }
  std::vector<uint8_t> samples = integerSamples<uint8_t>(image, format.channels);
  return writeSamples(path, format, image.width, image.height, image.xResolution, image.yResolution,
                      imageio::SampleType::UInt8, samples.data());
}

}  // namespace

std::optional<OutputFormat> formatForPath(std::string_view path) {
  std::string extension = lowercase(std::filesystem::path(path).extension().string());
  if (extension == ".png") return OutputFormat{FileType::PNG, ChannelLayout::RGB, 8};
  if (extension == ".tif" || extension == ".tiff") {
    return OutputFormat{FileType::TIFF, ChannelLayout::RGB, 8};
  }
  if (extension == ".jpg" || extension == ".jpeg") {
    return OutputFormat{FileType::JPEG, ChannelLayout::RGB, 8};
  }
  if (extension == ".exr") return OutputFormat{FileType::EXR, ChannelLayout::RGBA, 16};
  if (extension == ".gif") return OutputFormat{FileType::GIF, ChannelLayout::RGB, 8};
  return std::nullopt;
}

std::optional<OutputFormat> formatForDevice(std::string_view device) {
  struct Entry {
    const char* name;
    OutputFormat format;
  };
  static const Entry kDevices[] = {
      {"png16m", {FileType::PNG, ChannelLayout::RGB, 8}},
      {"pngalpha", {FileType::PNG, ChannelLayout::RGBA, 8}},
      {"png16malpha", {FileType::PNG, ChannelLayout::RGBA, 8}},
      {"png48", {FileType::PNG, ChannelLayout::RGB, 16}},
      {"png16", {FileType::PNG, ChannelLayout::RGB, 8}},
      {"png256", {FileType::PNG, ChannelLayout::RGB, 8}},
      {"pnggray", {FileType::PNG, ChannelLayout::Gray, 8}},
      {"pngmono", {FileType::PNG, ChannelLayout::Gray, 8}},
      {"pngmonod", {FileType::PNG, ChannelLayout::Gray, 8}},
      {"tiff24nc", {FileType::TIFF, ChannelLayout::RGB, 8}},
      {"tiff12nc", {FileType::TIFF, ChannelLayout::RGB, 8}},
      {"tiff48nc", {FileType::TIFF, ChannelLayout::RGB, 16}},
      {"tiffgray", {FileType::TIFF, ChannelLayout::Gray, 8}},
      {"jpeg", {FileType::JPEG, ChannelLayout::RGB, 8}},
      {"jpeggray", {FileType::JPEG, ChannelLayout::Gray, 8}},
      {"exr", {FileType::EXR, ChannelLayout::RGBA, 16}},
      {"gif", {FileType::GIF, ChannelLayout::RGB, 8}},
  };
  std::string name = lowercase(device);
  for (const Entry& entry : kDevices) {
    if (name == entry.name) return entry.format;
  }
  return std::nullopt;
}

std::string writeImage(const Image& image, const std::string& path, const OutputFormat& format) {
  return writeAny(image, path, format);
}

std::string writeImage(const Image16& image, const std::string& path, const OutputFormat& format) {
  return writeAny(image, path, format);
}

}  // namespace sinew::raster

namespace sinew::raster {

AnimationWriter::AnimationWriter(std::string path, int framesPerSecond)
    : path_(std::move(path)), delay_(delayCentiseconds(framesPerSecond)) {}

AnimationWriter::~AnimationWriter() {
  if (!temporary_.empty()) abandon({});
}

int AnimationWriter::delayCentiseconds(int framesPerSecond) {
  if (framesPerSecond < 1) return 100;
  return std::max(1, static_cast<int>(std::lround(100.0 / framesPerSecond)));
}

std::string AnimationWriter::abandon(const std::string& error) {
  encoder_.reset();  // closes the file
  if (!temporary_.empty()) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
    temporary_.clear();
  }
  state_ = State::Failed;
  return error.empty() ? error : path_ + ": " + error;
}

std::string AnimationWriter::addFrame(const Image& image) {
  if (state_ != State::Open) return path_ + ": the animation is closed";
  if (image.empty() || image.pixels.size() != static_cast<size_t>(image.width) * image.height * 4) {
    return abandon("nothing to write (empty image)");
  }
  if (!encoder_) {
    std::string error;
    const imageio::Functions* module = imageio::functions(error);
    if (!module) return abandon(error);
    width_ = image.width;
    height_ = image.height;
    temporary_ = temporaryPathFor(path_);
    imageio::AnimationRequest request;
    request.path = &temporary_;
    request.width = width_;
    request.height = height_;
    request.delayCentiseconds = delay_;
    encoder_ = module->openAnimation(request, error);
    if (!encoder_) return abandon(error);
  }
  std::vector<uint8_t> samples = integerSamples<uint8_t>(image, ChannelLayout::RGB);
  if (image.width != width_ || image.height != height_) {
    std::vector<uint8_t> frame(static_cast<size_t>(width_) * height_ * 3, 255);
    const size_t rowBytes = static_cast<size_t>(std::min(width_, image.width)) * 3;
    for (int y = 0; y < std::min(height_, image.height); ++y) {
      std::memcpy(frame.data() + static_cast<size_t>(y) * width_ * 3,
                  samples.data() + static_cast<size_t>(y) * image.width * 3, rowBytes);
    }
    samples = std::move(frame);
  }
  if (std::string error = encoder_->addFrame(samples.data()); !error.empty()) return abandon(error);
  ++frames_;
  return {};
}

std::string AnimationWriter::finish() {
  if (state_ == State::Failed) return path_ + ": the animation was abandoned after an error";
  if (state_ == State::Finished || !encoder_) {
    state_ = State::Finished;
    return {};
  }
  std::string error = encoder_->finish();
  encoder_.reset();
  if (error.empty()) {
    std::error_code ec;
    std::filesystem::rename(temporary_, path_, ec);
    if (ec) error = ec.message();
  }
  if (!error.empty()) return abandon(error);
  temporary_.clear();
  state_ = State::Finished;
  return {};
}

}  // namespace sinew::raster
