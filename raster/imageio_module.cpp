// libsinew_imageio.so: the only code that calls OpenImageIO (see imageio_module.h).
#include "raster/imageio_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

namespace sinew::raster::imageio {

namespace {

constexpr const char* kFixedDateTime = "1980:01:01 00:00:00";
// Rec. 709 / sRGB primaries and D65 white: red x y, green x y, blue x y, white x y.
constexpr float kRec709Chromaticities[8] = {0.64f, 0.33f, 0.30f,   0.60f,
                                            0.15f, 0.06f, 0.3127f, 0.3290f};

const char* oiioFormatName(FileType type) {
  switch (type) {
    case FileType::PNG: return "png";
    case FileType::TIFF: return "tiff";
    case FileType::JPEG: return "jpeg";
    case FileType::EXR: return "openexr";
    case FileType::GIF: return "gif";
  }
  return "png";
}

OIIO::TypeDesc oiioType(SampleType type) {
  switch (type) {
    case SampleType::UInt8: return OIIO::TypeDesc::UINT8;
    case SampleType::UInt16: return OIIO::TypeDesc::UINT16;
    case SampleType::Half: return OIIO::TypeDesc::HALF;
  }
  return OIIO::TypeDesc::UINT8;
}

OIIO::ImageSpec specFor(const EncodeRequest& request) {
  OIIO::ImageSpec spec(request.width, request.height, request.channels,
                       oiioType(request.sampleType));
  if (request.format.channels == ChannelLayout::RGBA) spec.alpha_channel = 3;
  spec.attribute("XResolution", static_cast<float>(request.xResolution));
  spec.attribute("YResolution", static_cast<float>(request.yResolution));
  spec.attribute("ResolutionUnit", "inch");
  spec.attribute("DateTime", kFixedDateTime);
  spec.attribute("Software", "sinew");
  switch (request.format.type) {
    case FileType::PNG:
      // As raster/png_encoder.cpp writes them: the zlib level asked for, no row filter.
      spec.attribute("png:compressionLevel", request.format.pngCompression);
      spec.attribute("png:filter", 8);  // PNG_FILTER_NONE
      break;
    case FileType::TIFF: spec.attribute("compression", "zip"); break;
    case FileType::JPEG:
      spec.attribute("CompressionQuality", request.format.jpegQuality);
      spec.attribute("ResolutionUnit", "in");  // OpenImageIO's JPEG writer knows only "in" for JFIF dpi
      break;
    case FileType::EXR:
      spec.attribute("compression", "zip");
      spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8),
                     kRec709Chromaticities);
      break;
    case FileType::GIF: break;
  }
  return spec;
}

// What OpenImageIO writes to, in place of a file it opens itself (see FileRequest). Sequential
// writes are gathered into large ones (the GIF writer writes a byte at a time). Every write
// reports success to the format library; the first failure is kept, later bytes are dropped,
// and error() reports it when the file is closed.
class DescriptorProxy final : public OIIO::Filesystem::IOProxy {
 public:
  DescriptorProxy(int descriptor, Mode mode)
      : IOProxy("", mode), descriptor_(descriptor),
        seekable_(::lseek(descriptor, 0, SEEK_CUR) >= 0) {}
  const char* proxytype() const override { return "sinew-descriptor"; }

  size_t write(const void* data, size_t size) override {
    pwrite(data, size, m_pos);
    m_pos += static_cast<int64_t>(size);
    return size;
  }
  size_t pwrite(const void* data, size_t size, int64_t offset) override {
    if (offset != bufferEnd()) {
      flushBuffer();
      bufferStart_ = offset;
    }
    const auto* bytes = static_cast<const uint8_t*>(data);
    buffer_.insert(buffer_.end(), bytes, bytes + size);
    end_ = std::max(end_, bufferEnd());
    if (buffer_.size() >= kBufferBytes) flushBuffer();
    return size;
  }
  size_t read(void* data, size_t size) override {
    size_t got = pread(data, size, m_pos);
    m_pos += static_cast<int64_t>(got);
    return got;
  }
  size_t pread(void* data, size_t size, int64_t offset) override {
    flushBuffer();
    if (!seekable_ || offset < 0) return 0;
    ssize_t got = ::pread(descriptor_, data, size, offset);
    return got > 0 ? static_cast<size_t>(got) : 0;
  }
  size_t size() const override {
    struct stat status;
    if (seekable_ && ::fstat(descriptor_, &status) == 0) {
      return std::max(static_cast<size_t>(status.st_size), static_cast<size_t>(end_));
    }
    return static_cast<size_t>(end_);
  }
  // The first failed write's errno (after writing what is buffered), or 0.
  int error() {
    flushBuffer();
    return error_;
  }

 private:
  static constexpr size_t kBufferBytes = 1 << 16;
  int64_t bufferEnd() const { return bufferStart_ + static_cast<int64_t>(buffer_.size()); }

  void flushBuffer() {
    const uint8_t* next = buffer_.data();
    size_t left = buffer_.size();
    int64_t at = bufferStart_;
    if (!seekable_ && left > 0 && at != streamed_) error_ = error_ ? error_ : ESPIPE;
    while (error_ == 0 && left > 0) {
      ssize_t wrote = seekable_ ? ::pwrite(descriptor_, next, left, at) : ::write(descriptor_, next, left);
      if (wrote < 0 && errno == EINTR) continue;
      if (wrote <= 0) {
        error_ = wrote < 0 ? errno : EIO;
        break;
      }
      next += wrote;
      left -= static_cast<size_t>(wrote);
      at += wrote;
    }
    streamed_ = at;
    bufferStart_ = bufferEnd();
    buffer_.clear();
  }

  int descriptor_;
  bool seekable_;
  std::vector<uint8_t> buffer_;
  int64_t bufferStart_ = 0, end_ = 0, streamed_ = 0;
  int error_ = 0;
};

// OpenImageIO's message, else the proxy's error, else `fallback`.
std::string outputError(OIIO::ImageOutput& output, DescriptorProxy& proxy,
                        const std::string& fallback) {
  std::string error = output.geterror();
  if (int code = proxy.error(); code != 0) return std::strerror(code);
  return error.empty() ? fallback : error;
}

struct StreamingOutput {
  explicit StreamingOutput(int descriptor)
      : proxy(descriptor, OIIO::Filesystem::IOProxy::Write) {}
  DescriptorProxy proxy;  // declared first: it outlives the output that writes to it
  std::unique_ptr<OIIO::ImageOutput> output;
  OIIO::TypeDesc type;
  int nextRow = 0;
};

void* openOutput(const EncodeRequest& request, std::string& error) {
  const char* formatName = oiioFormatName(request.format.type);
  auto stream = std::make_unique<StreamingOutput>(request.descriptor);
  stream->output = OIIO::ImageOutput::create(formatName);
  if (!stream->output) {
    error = "cannot write " + std::string(formatName) + " files: " + OIIO::geterror();
    return nullptr;
  }
  stream->output->set_ioproxy(&stream->proxy);
  if (!stream->output->open(*request.path, specFor(request))) {
    error = outputError(*stream->output, stream->proxy, "cannot open the file");
    return nullptr;
  }
  stream->type = oiioType(request.sampleType);
  return stream.release();
}

std::string writeRows(void* handle, int rows, const void* samples) {
  auto* stream = static_cast<StreamingOutput*>(handle);
  int first = stream->nextRow;
  stream->nextRow += rows;
  if (!stream->output->write_scanlines(first, first + rows, 0, stream->type, samples)) {
    return outputError(*stream->output, stream->proxy, "cannot write rows");
  }
  // A full disk stops the page at once rather than after every row has been encoded.
  if (int code = stream->proxy.error(); code != 0) return std::strerror(code);
  return {};
}

std::string closeOutput(void* handle) {
  std::unique_ptr<StreamingOutput> stream(static_cast<StreamingOutput*>(handle));
  bool closed = stream->output->close();
  if (closed && stream->proxy.error() == 0) return {};
  return outputError(*stream->output, stream->proxy, "cannot close the file");
}

std::optional<DecodedImage> decode(const std::string& path) {
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path);
  if (!input) {
    OIIO::geterror();  // clear the message OpenImageIO keeps for this thread
    return std::nullopt;
  }
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 ||
      static_cast<long long>(spec.width) * spec.height > (1LL << 28)) {
    return std::nullopt;
  }
  DecodedImage image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  image.linear =
      spec.format.basetype == OIIO::TypeDesc::HALF || spec.format.basetype == OIIO::TypeDesc::FLOAT;
  const double perInch = spec.get_string_attribute("ResolutionUnit") == "cm" ? 2.54 : 1.0;
  image.xResolution = spec.get_float_attribute("XResolution", 72) * perInch;
  image.yResolution = spec.get_float_attribute("YResolution", 72) * perInch;
  image.samples.resize(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.samples.data())) {
    return std::nullopt;
  }
  return image;
}

// OpenImageIO's GIF writer turns FramesPerSecond into a delay of int(100 / fps) hundredths of a
// second, taken from the first frame for the whole file. A rate a quarter of a centisecond
// beyond the delay gives that delay whether it truncates or rounds.
float framesPerSecondFor(int delayCentiseconds) {
  return 100.0f / (static_cast<float>(delayCentiseconds) + 0.25f);
}

class GifEncoder final : public AnimationEncoder {
 public:
  explicit GifEncoder(const AnimationRequest& request)
      : path_(*request.path), descriptor_(request.descriptor), readable_(request.readable),
        delay_(request.delayCentiseconds), proxy_(request.descriptor, DescriptorProxy::Write),
        spec_(request.width, request.height, 3, OIIO::TypeDesc::UINT8) {
    spec_.attribute("FramesPerSecond", framesPerSecondFor(delay_));
    spec_.attribute("gif:LoopCount", 0);  // loop for ever
    spec_.attribute("gif:Interlacing", 0);
  }
  ~GifEncoder() override {
    if (output_) output_->close();
  }

  std::string create() {
    output_ = OIIO::ImageOutput::create("gif");
    if (!output_) return "cannot write gif files: " + OIIO::geterror();
    if (!output_->supports("appendsubimage")) return "this OpenImageIO cannot append GIF frames";
    output_->set_ioproxy(&proxy_);
    if (!output_->open(path_, spec_)) return failed();  // the first frame, written by addFrame
    return {};
  }

  std::string addFrame(const uint8_t* rgb) override {
    if (!output_) return "the animation is closed";
    bool opened =
        frames_ == 0 || output_->open(path_, spec_, OIIO::ImageOutput::AppendSubimage);
    if (!opened || !output_->write_image(OIIO::TypeDesc::UINT8, rgb)) return failed();
    if (proxy_.error() != 0) return failed();
    ++frames_;
    return {};
  }

  std::string finish() override {
    if (!output_) return "the animation is closed";
    bool closed = output_->close();
    if (!closed || proxy_.error() != 0) return failed();
    output_.reset();
    return readable_ ? verify() : std::string();
  }

 private:
  std::string failed() {
    std::string error = outputError(*output_, proxy_, "cannot write " + path_);
    output_->close();
    output_.reset();
    return error;
  }

  // The file read back: as many frames as were written, of the right size and delay.
  std::string verify() {
    DescriptorProxy reader(descriptor_, DescriptorProxy::Read);
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::create("gif");
    OIIO::ImageSpec first;
    if (!input || !input->set_ioproxy(&reader) || !input->open(path_, first)) {
      OIIO::geterror();
      return "the GIF written cannot be read back";
    }
    if (first.width != spec_.width || first.height != spec_.height) {
      return "the GIF written has the wrong frame size";
    }
    const float rate = first.get_float_attribute("FramesPerSecond", 0.0f);
    if (std::abs(rate - 100.0f / static_cast<float>(delay_)) > 1e-3f * rate) {
      return "the GIF written has the wrong frame rate";
    }
    bool complete = input->seek_subimage(frames_ - 1, 0) && !input->seek_subimage(frames_, 0);
    input->geterror();
    return complete ? std::string() : "the GIF written does not hold every frame";
  }

  std::string path_;
  int descriptor_;
  bool readable_;
  int delay_;
  DescriptorProxy proxy_;  // declared before output_: it outlives the output writing to it
  OIIO::ImageSpec spec_;
  std::unique_ptr<OIIO::ImageOutput> output_;
  int frames_ = 0;
};

std::unique_ptr<AnimationEncoder> openAnimation(const AnimationRequest& request,
                                                std::string& error) {
  auto encoder = std::make_unique<GifEncoder>(request);
  error = encoder->create();
  if (!error.empty()) return nullptr;
  return encoder;
}

constexpr Functions kFunctions{kAbiVersion, decode, openAnimation, openOutput, writeRows,
                               closeOutput};

}  // namespace

}  // namespace sinew::raster::imageio

extern "C" __attribute__((visibility("default"))) const sinew::raster::imageio::Functions*
sinew_imageio_functions() {
  return &sinew::raster::imageio::kFunctions;
}
