#include "raster/image_output.h"


#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <utility>
#include <vector>

#include "raster/imageio_module.h"
#include "raster/png_encoder.h"
#include "raster/transfer.h"

namespace sinew::raster {

namespace {

template <typename Sample>
size_t count(const BasicImage<Sample>& image) {
  return static_cast<size_t>(image.width) * image.height * BasicImage<Sample>::kChannels;
}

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

// The same nonnegative value as std::lround, without a libm call per sample.
inline long roundNonNegative(double v) {
  long whole = static_cast<long>(v);
  return whole + (v - static_cast<double>(whole) >= 0.5);
}

// One sample from In units (uint8_t or uint16_t) to Out units, rounded to nearest: exact
// integer forms of lround(v * Out::max / In::max) (v / 257 never lies near a half).
template <typename Out, typename In>
inline Out scaleSample(uint32_t v) {
  if constexpr (sizeof(Out) == sizeof(In)) {
    return static_cast<Out>(v);
  } else if constexpr (sizeof(Out) > sizeof(In)) {
    return static_cast<Out>(v * 257);
  } else {
    return static_cast<Out>((v + 128) / 257);
  }
}

// `count` premultiplied RGBA pixels as the file will hold them, in `Out` units.
template <typename Out, typename In>
void integerSamples(const In* src, size_t count, ChannelLayout layout, Out* dst) {
  const uint32_t maxIn = BasicImage<In>::kMaxValue;
  if (layout == ChannelLayout::RGBA) {
    for (size_t i = 0; i < count * 4; ++i) dst[i] = scaleSample<Out, In>(src[i]);
    return;
  }
  if (layout == ChannelLayout::RGB) {
    // Premultiplied over white: colour plus the uncovered part of the white.
    for (size_t i = 0; i < count; ++i, src += 4, dst += 3) {
      // Loaded first: dst may be bytes, which could alias src as far as the compiler knows.
      const uint32_t r = src[0], g = src[1], b = src[2], white = maxIn - src[3];
      dst[0] = scaleSample<Out, In>(std::min(r + white, maxIn));
      dst[1] = scaleSample<Out, In>(std::min(g + white, maxIn));
      dst[2] = scaleSample<Out, In>(std::min(b + white, maxIn));
    }
    return;
  }
  const double scale = static_cast<double>(BasicImage<Out>::kMaxValue) / maxIn;
  const double maxOut = BasicImage<Out>::kMaxValue;
  for (size_t i = 0; i < count; ++i, src += 4, ++dst) {
    const uint32_t white = maxIn - src[3];
    const double r = src[0] + white, g = src[1] + white, b = src[2] + white;
    const double gray = 0.30 * r + 0.59 * g + 0.11 * b;  // Ghostscript's luminance weights
    *dst = static_cast<Out>(roundNonNegative(std::min(gray * scale, maxOut)));
  }
}

// Linear-light, premultiplied half floats for EXR.
template <typename In>
void linearHalfSamples(const In* src, size_t count, ChannelLayout layout, uint16_t* dst) {
  const int channels = channelCount(layout);
  const float maxIn = BasicImage<In>::kMaxValue;
  for (size_t i = 0; i < count; ++i, dst += channels) {
    const In* p = src + i * 4;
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
}

// What is really written: JPEG is 8-bit RGB or gray, GIF 8-bit RGB, 1 bit only for gray PNG,
// other depths than 16 are 8.
OutputFormat effectiveFormat(const OutputFormat& requested) {
  OutputFormat format = requested;
  const bool oneBit = format.bitsPerChannel == 1 && format.type == FileType::PNG &&
                      format.channels == ChannelLayout::Gray;
  if (!oneBit && (format.type == FileType::JPEG || format.bitsPerChannel != 16)) format.bitsPerChannel = 8;
  if (format.type == FileType::JPEG && format.channels == ChannelLayout::RGBA) format.channels = ChannelLayout::RGB;
  if (format.type == FileType::GIF && format.channels != ChannelLayout::RGB) format.channels = ChannelLayout::RGB;
  return format;
}

imageio::SampleType sampleTypeFor(const OutputFormat& format) {
  if (format.type == FileType::EXR) return imageio::SampleType::Half;
  return format.bitsPerChannel == 16 ? imageio::SampleType::UInt16 : imageio::SampleType::UInt8;
}

// Rows handed to writeImage's writer at a time, so its conversion buffer stays small.
constexpr int kWriteImageRows = 64;

template <typename In>
std::string writeAny(const BasicImage<In>& image, const std::string& path,
                     const OutputFormat& format) {
  if (image.empty() || image.pixels.size() != static_cast<size_t>(image.width) * image.height * 4) {
    return path + ": nothing to write (empty image)";
  }
  ImageFileWriter writer(path, format, image.width, image.height, image.xResolution,
                         image.yResolution);
  for (int top = 0; top < image.height && writer.error().empty(); top += kWriteImageRows) {
    writer.write(image.row(top), std::min(kWriteImageRows, image.height - top));
  }
  return writer.finish();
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
      {"pngmono", {FileType::PNG, ChannelLayout::Gray, 1}},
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

// Where the converted rows go: libpng for PNG, the OpenImageIO module for the rest.
struct ImageFileWriter::Encoder {
  virtual ~Encoder() = default;
  virtual std::string writeRows(int rows, const void* samples) = 0;
  virtual std::string close() = 0;
};

namespace {

class PngFileEncoder final : public ImageFileWriter::Encoder {
 public:
  explicit PngFileEncoder(std::unique_ptr<PngEncoder> png) : png_(std::move(png)) {}
  std::string writeRows(int rows, const void* samples) override {
    return png_->writeRows(rows, samples);
  }
  std::string close() override { return png_->close(); }

 private:
  std::unique_ptr<PngEncoder> png_;
};

class ModuleEncoder final : public ImageFileWriter::Encoder {
 public:
  ModuleEncoder(const imageio::Functions* module, void* output) : module_(module), output_(output) {}
  ~ModuleEncoder() override {
    if (output_) module_->closeOutput(output_);
  }
  std::string writeRows(int rows, const void* samples) override {
    return module_->writeRows(output_, rows, samples);
  }
  std::string close() override {
    void* open = output_;
    output_ = nullptr;
    return module_->closeOutput(open);
  }

 private:
  const imageio::Functions* module_;
  void* output_;
};

std::unique_ptr<ImageFileWriter::Encoder> openEncoder(const std::string& path, int descriptor,
                                                      const OutputFormat& format, int width,
                                                      int height, double xResolution,
                                                      double yResolution, std::string& error) {
  if (format.type == FileType::PNG) {
    PngSettings settings{width, height, channelCount(format.channels), format.bitsPerChannel,
                         xResolution, yResolution, format.pngCompression};
    std::unique_ptr<PngEncoder> png = PngEncoder::open(descriptor, settings, error);
    if (!png) return nullptr;
    return std::make_unique<PngFileEncoder>(std::move(png));
  }
  const imageio::Functions* module = imageio::functions(error);
  if (!module) return nullptr;
  imageio::EncodeRequest request;
  request.path = &path;
  request.descriptor = descriptor;
  request.format = format;
  request.width = width;
  request.height = height;
  request.channels = channelCount(format.channels);
  request.xResolution = xResolution;
  request.yResolution = yResolution;
  request.sampleType = sampleTypeFor(format);
  void* output = module->openOutput(request, error);
  if (!output) return nullptr;
  return std::make_unique<ModuleEncoder>(module, output);
}

}  // namespace

ImageFileWriter::ImageFileWriter(const std::string& path, const OutputFormat& format, int width,
                                 int height, double xResolution, double yResolution)
    : path_(path), format_(effectiveFormat(format)), width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    fail("nothing to write (empty image)");
    return;
  }
  if (std::string error = file_.open(path); !error.empty()) {
    error_ = error;
    return;
  }
  std::string error;
  encoder_ = openEncoder(path, file_.descriptor(), format_, width, height, xResolution,
                         yResolution, error);
  if (!encoder_) fail(error);
}

ImageFileWriter::~ImageFileWriter() {
  encoder_.reset();  // closes what it holds of the file before the file goes
  file_.abandon();
}

std::string ImageFileWriter::fail(const std::string& message) {
  if (error_.empty()) error_ = path_ + ": " + message;
  return error_;
}

template <typename In>
std::string ImageFileWriter::writeRows(const In* pixels, int rows) {
  if (!error_.empty()) return error_;
  if (rows <= 0) return {};
  if (rows > height_ - rowsWritten_) return fail("more rows than the image has");
  const size_t count = static_cast<size_t>(width_) * rows;
  const int channels = channelCount(format_.channels);
  const imageio::SampleType type = sampleTypeFor(format_);
  const size_t sampleBytes = type == imageio::SampleType::UInt8 ? 1 : 2;
  buffer_.resize(count * channels * sampleBytes);
  if (type == imageio::SampleType::Half) {
    linearHalfSamples(pixels, count, format_.channels, reinterpret_cast<uint16_t*>(buffer_.data()));
  } else if (type == imageio::SampleType::UInt16) {
    integerSamples(pixels, count, format_.channels, reinterpret_cast<uint16_t*>(buffer_.data()));
  } else {
    integerSamples(pixels, count, format_.channels, buffer_.data());
  }
  std::string error = encoder_->writeRows(rows, buffer_.data());
  if (!error.empty()) return fail(error);
  rowsWritten_ += rows;
  return {};
}

std::string ImageFileWriter::write(const Image& rows) {
  if (rows.width != width_ || rows.pixels.size() != count(rows)) {
    return fail("rows of the wrong size");
  }
  return writeRows(rows.pixels.data(), rows.height);
}

std::string ImageFileWriter::write(const Image16& rows) {
  if (rows.width != width_ || rows.pixels.size() != count(rows)) {
    return fail("rows of the wrong size");
  }
  return writeRows(rows.pixels.data(), rows.height);
}

std::string ImageFileWriter::write(const uint8_t* pixels, int rows) {
  return writeRows(pixels, rows);
}

std::string ImageFileWriter::write(const uint16_t* pixels, int rows) {
  return writeRows(pixels, rows);
}

std::string ImageFileWriter::finish() {
  if (!error_.empty()) return error_;
  if (rowsWritten_ != height_) return fail("the image is incomplete");
  std::string error = encoder_->close();
  encoder_.reset();
  if (!error.empty()) return fail(error);
  if (std::string committed = file_.commit(); !committed.empty()) {
    error_ = committed;
    return error_;
  }
  return {};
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
  encoder_.reset();  // closes what it holds of the file before the file goes
}

int AnimationWriter::delayCentiseconds(int framesPerSecond) {
  if (framesPerSecond < 1) return 100;
  return std::max(1, static_cast<int>(std::lround(100.0 / framesPerSecond)));
}

std::string AnimationWriter::abandon(const std::string& error) {
  encoder_.reset();  // closes what it holds of the file
  file_.abandon();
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
    if (static_cast<long long>(image.width) * image.height > kMaxGifFramePixels) {
      return abandon("a GIF frame holds at most " + std::to_string(kMaxGifFramePixels) +
                     " pixels (OpenImageIO's GIF writer fails beyond), this page has " +
                     std::to_string(image.width) + " x " + std::to_string(image.height) +
                     ": lower the resolution");
    }
    if (std::string opened = file_.open(path_); !opened.empty()) {
      state_ = State::Failed;
      return opened;
    }
    width_ = image.width;
    height_ = image.height;
    imageio::AnimationRequest request;
    request.path = &path_;
    request.descriptor = file_.descriptor();
    request.readable = !file_.writesThrough();
    request.width = width_;
    request.height = height_;
    request.delayCentiseconds = delay_;
    encoder_ = module->openAnimation(request, error);
    if (!encoder_) return abandon(error);
  }
  const size_t pixelCount = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
  std::vector<uint8_t> samples(pixelCount * 3);
  integerSamples(image.pixels.data(), pixelCount, ChannelLayout::RGB, samples.data());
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
  if (!error.empty()) return abandon(error);
  if (std::string committed = file_.commit(); !committed.empty()) {
    state_ = State::Failed;
    return committed;
  }
  state_ = State::Finished;
  return {};
}

}  // namespace sinew::raster
