// libsinew_imageio.so: the only code that calls OpenImageIO (see imageio_module.h).
#include "raster/imageio_module.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <memory>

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
      // Fast: zlib level 1 and no row filter. libpng's adaptive filtering tries all five
      // filters on every row, which took three quarters of the encoding time, and on rendered
      // pages (flat areas, sharp edges) the files come out about as small without it.
      spec.attribute("png:compressionLevel", 1);
      spec.attribute("png:filter", 8);  // PNG_FILTER_NONE
      break;
    case FileType::TIFF: spec.attribute("compression", "zip"); break;
    case FileType::JPEG: spec.attribute("CompressionQuality", 92); break;
    case FileType::EXR:
      spec.attribute("compression", "zip");
      spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8),
                     kRec709Chromaticities);
      break;
    case FileType::GIF: break;
  }
  return spec;
}

std::string encode(const EncodeRequest& request) {
  const char* formatName = oiioFormatName(request.format.type);
  std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(formatName);
  if (!output) return "cannot write " + std::string(formatName) + " files: " + OIIO::geterror();
  if (!output->open(*request.path, specFor(request))) return output->geterror();
  std::string error;
  if (!output->write_image(oiioType(request.sampleType), request.samples)) {
    error = output->geterror();
  }
  if (!output->close() && error.empty()) error = output->geterror();
  return error;
}

struct StreamingOutput {
  std::unique_ptr<OIIO::ImageOutput> output;
  OIIO::TypeDesc type;
  int nextRow = 0;
};

void* openOutput(const EncodeRequest& request, std::string& error) {
  const char* formatName = oiioFormatName(request.format.type);
  auto stream = std::make_unique<StreamingOutput>();
  stream->output = OIIO::ImageOutput::create(formatName);
  if (!stream->output) {
    error = "cannot write " + std::string(formatName) + " files: " + OIIO::geterror();
    return nullptr;
  }
  if (!stream->output->open(*request.path, specFor(request))) {
    error = stream->output->geterror();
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
    std::string error = stream->output->geterror();
    return error.empty() ? "cannot write rows" : error;
  }
  return {};
}

std::string closeOutput(void* handle) {
  std::unique_ptr<StreamingOutput> stream(static_cast<StreamingOutput*>(handle));
  if (stream->output->close()) return {};
  std::string error = stream->output->geterror();
  return error.empty() ? "cannot close the file" : error;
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
      : path_(*request.path), delay_(request.delayCentiseconds),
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
    if (!output_->open(path_, spec_)) return failed();  // the first frame, written by addFrame
    return {};
  }

  std::string addFrame(const uint8_t* rgb) override {
    if (!output_) return "the animation is closed";
    bool opened =
        frames_ == 0 || output_->open(path_, spec_, OIIO::ImageOutput::AppendSubimage);
    if (!opened || !output_->write_image(OIIO::TypeDesc::UINT8, rgb)) return failed();
    ++frames_;
    return {};
  }

  std::string finish() override {
    if (!output_) return "the animation is closed";
    bool closed = output_->close();
    output_.reset();
    if (!closed) return "cannot finish " + path_;
    return verify();
  }

 private:
  std::string failed() {
    std::string error = output_->geterror();
    output_->close();
    output_.reset();
    return error.empty() ? "cannot write " + path_ : error;
  }

  // The file read back: as many frames as were written, of the right size and delay.
  std::string verify() const {
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path_);
    if (!input) {
      OIIO::geterror();
      return "the GIF written cannot be read back";
    }
    const OIIO::ImageSpec& first = input->spec();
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
  int delay_;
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

constexpr Functions kFunctions{kAbiVersion, encode, decode, openAnimation, openOutput, writeRows, closeOutput};

}  // namespace

}  // namespace sinew::raster::imageio

extern "C" __attribute__((visibility("default"))) const sinew::raster::imageio::Functions*
sinew_imageio_functions() {
  return &sinew::raster::imageio::kFunctions;
}
