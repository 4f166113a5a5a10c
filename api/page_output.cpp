#include "api/page_output.h"

#include <cctype>
#include <cstring>
#include <thread>

#include "raster/image_output.h"
#include "raster/render_to_file.h"
#include "raster/transfer.h"
#include "vector/vector_writer.h"

namespace sinew::api {

namespace {

std::string renderFailure(const graphics::Page& page, int pageNumber) {
  std::string why = raster::whyCannotRender(page);
  return "cannot render page " + std::to_string(pageNumber) + ": " + (why.empty() ? "out of memory" : why);
}

class DiscardOutput final : public PageOutput {
 public:
  explicit DiscardOutput(const PageSettings& s) : PageOutput(s) {}

 protected:
  std::string deliver(const graphics::Page& page, int) override {
    raster::renderBands(page, renderOptions(), [](const raster::Image&, int) { return true; });
    return {};
  }
  size_t workingSetBytes(const graphics::Page& page) const override {
    return raster::renderWorkingSetBytes(page, renderOptions());
  }
};

// Premultiplied sRGB-encoded 16-bit samples to premultiplied linear floats: each colour is
// divided by alpha, decoded, and multiplied again (exact for opaque pixels, the usual case).
void linearFloats(const raster::Image16& image, std::vector<uint8_t>& bytes) {
  const auto& table = raster::transferTables().linearFromEncoded16;
  bytes.resize(image.pixels.size() * sizeof(float));
  float* out = reinterpret_cast<float*>(bytes.data());
  for (size_t i = 0; i < image.pixels.size(); i += 4) {
    const uint16_t* p = &image.pixels[i];
    uint32_t alpha = p[3];
    float a = alpha / 65535.0f;
    for (int c = 0; c < 3; ++c) {
      uint32_t straight = alpha == 0 ? 0 : alpha == 65535 ? p[c] : std::min<uint32_t>(65535, (p[c] * 65535u + alpha / 2) / alpha);
      out[i + c] = table[straight] * a;
    }
    out[i + 3] = a;
  }
}

class RasterOutput final : public PageOutput {
 public:
  RasterOutput(const PageSettings& s, PixelFormat format, RasterHandler handler)
      : PageOutput(s), format_(format), handler_(std::move(handler)) {}

 protected:
  std::string deliver(const graphics::Page& page, int pageNumber) override {
    raster::RenderOptions options = renderOptions();
    Raster r;
    r.format = format_;
    r.pageNumber = pageNumber;
    if (format_ == PixelFormat::RGBA8) {
      raster::Image image = raster::renderPage(page, options);
      if (image.empty()) return renderFailure(page, pageNumber);
      describe(r, image);
      r.bytes = std::move(image.pixels);
    } else {
      raster::Image16 image = raster::renderPage16(page, options);
      if (image.empty()) return renderFailure(page, pageNumber);
      describe(r, image);
      if (format_ == PixelFormat::RGBAFloat32) {
        linearFloats(image, r.bytes);
      } else {
        r.bytes.resize(image.pixels.size() * 2);
        std::memcpy(r.bytes.data(), image.pixels.data(), r.bytes.size());
      }
    }
    handler_(std::move(r));
    return {};
  }
  size_t workingSetBytes(const graphics::Page& page) const override {
    size_t perPixel = format_ == PixelFormat::RGBA8 ? 4 : format_ == PixelFormat::RGBA16 ? 16 : 24;
    return raster::renderWorkingSetBytes(page, renderOptions(), perPixel);
  }

 private:
  template <typename Image>
  static void describe(Raster& r, const Image& image) {
    r.width = image.width;
    r.height = image.height;
    r.xResolution = image.xResolution;
    r.yResolution = image.yResolution;
  }

  PixelFormat format_;
  RasterHandler handler_;
};

class ImageFileOutput final : public PageOutput {
 public:
  ImageFileOutput(const PageSettings& s, std::string path, raster::OutputFormat format)
      : PageOutput(s), path_(std::move(path)), format_(format) {}

 protected:
  std::string deliver(const graphics::Page& page, int pageNumber) override {
    raster::RenderOptions r = renderOptions();
    r.transparentBackground = format_.channels == raster::ChannelLayout::RGBA;
    raster::RenderToFileResult result = raster::renderToFile(page, r, pathForPage(path_, pageNumber), format_);
    if (!result.rendered) return renderFailure(page, pageNumber);
    return result.error;
  }
  size_t workingSetBytes(const graphics::Page& page) const override {
    return raster::renderWorkingSetBytes(page, renderOptions());
  }

 private:
  std::string path_;
  raster::OutputFormat format_;
};

// Every page a frame of one animated GIF (12 frames a second, the command line's default).
class AnimationOutput final : public PageOutput {
 public:
  AnimationOutput(const PageSettings& s, const std::string& path) : PageOutput(s), writer_(path, 12) {}

 protected:
  std::string deliver(const graphics::Page& page, int pageNumber) override {
    raster::Image image = raster::renderPage(page, renderOptions());
    if (image.empty()) return renderFailure(page, pageNumber);
    return writer_.addFrame(image);
  }
  size_t workingSetBytes(const graphics::Page& page) const override {
    return raster::renderWorkingSetBytes(page, renderOptions(), raster::Image::kChannels);
  }
  std::string finishOutput() override { return writer_.finish(); }

 private:
  raster::AnimationWriter writer_;
};

// PDF gathers every page in one file; SVG and EPS write one file per page.
class VectorOutput final : public PageOutput {
 public:
  VectorOutput(const PageSettings& s, std::string path, vector::VectorFormat f)
      : PageOutput(s), path_(std::move(path)), format_(f) {}

 protected:
  std::string deliver(const graphics::Page& page, int pageNumber) override {
    std::unique_ptr<vector::VectorWriter> single;
    vector::VectorWriter* writer = document_.get();
    if (!writer) {
      bool many = vector::holdsManyPages(format_);
      auto& made = many ? document_ : single;
      made = vector::makeVectorWriter(format_);
      writer = made.get();
      if (auto e = writer->open(many ? path_ : pathForPage(path_, pageNumber))) return *e;
    }
    if (auto e = writer->addPage(page)) return *e;
    if (single) {
      if (auto e = single->finish()) return *e;
    }
    return {};
  }
  size_t workingSetBytes(const graphics::Page&) const override { return 0; }
  std::string finishOutput() override {
    if (!document_) return {};
    auto e = document_->finish();
    return e ? *e : std::string();
  }

 private:
  std::string path_;
  vector::VectorFormat format_;
  std::unique_ptr<vector::VectorWriter> document_;
};

}  // namespace

std::unique_ptr<PageOutput> PageOutput::discarding(const PageSettings& s) {
  return std::make_unique<DiscardOutput>(s);
}

std::unique_ptr<PageOutput> PageOutput::toRasters(const PageSettings& s, PixelFormat format,
                                                  RasterHandler handler) {
  return std::make_unique<RasterOutput>(s, format, std::move(handler));
}

std::unique_ptr<PageOutput> PageOutput::toFiles(const PageSettings& s, const std::string& path,
                                                const std::string& device, std::string& error) {
  auto vectorFormat = device.empty() ? vector::formatFromExtension(path) : vector::formatFromDeviceName(device);
  if (vectorFormat) return std::make_unique<VectorOutput>(s, path, *vectorFormat);
  auto format = device.empty() ? raster::formatForPath(path) : raster::formatForDevice(device);
  if (!format) {
    error = device.empty() ? "cannot tell the output format from the name " + path : "unknown device " + device;
    return nullptr;
  }
  if (format->type == raster::FileType::GIF) return std::make_unique<AnimationOutput>(s, path);
  return std::make_unique<ImageFileOutput>(s, path, *format);
}

raster::RenderOptions PageOutput::renderOptions() const {
  raster::RenderOptions r;
  r.threads = threads_;
  r.antialias = settings_.antialias;
  r.blend = settings_.linearBlend ? raster::RenderOptions::Blend::Linear : raster::RenderOptions::Blend::Encoded;
  r.transparentBackground = settings_.transparentBackground;
  r.deadline = budget_.deadline;
  return r;
}

PageOutcome PageOutput::pageShown(const graphics::Page& page, const RenderBudget& budget) {
  ++pageNumber_;
  if (pageNumber_ < settings_.firstPage) return PageOutcome::Done;
  if (settings_.lastPage && pageNumber_ > settings_.lastPage) return PageOutcome::Done;
  if (!error_.empty()) return PageOutcome::Done;
  budget_ = budget;
  // Fewer threads hold fewer bands (and give the same bytes): as many as the memory left allows.
  threads_ = settings_.threads > 0 ? settings_.threads : static_cast<int>(std::thread::hardware_concurrency());
  while (threads_ > 1 && workingSetBytes(page) > budget.bytesAvailable) threads_ /= 2;
  if (workingSetBytes(page) > budget.bytesAvailable) return PageOutcome::OutOfMemory;
  std::string error = deliver(page, pageNumber_);
  if (std::chrono::steady_clock::now() > budget.deadline) return PageOutcome::OutOfTime;
  error_ = error;
  return error_.empty() ? PageOutcome::Done : PageOutcome::Failed;
}

std::string PageOutput::finish() {
  if (!error_.empty()) return error_;
  error_ = finishOutput();
  return error_;
}

std::string pathForPage(const std::string& name, int pageNumber) {
  for (size_t i = 0; i < name.size(); ++i) {
    if (name[i] != '%') continue;
    if (i + 1 < name.size() && name[i + 1] == '%') { ++i; continue; }
    size_t j = i + 1;
    bool zeroPad = j < name.size() && name[j] == '0';
    if (zeroPad) ++j;
    int width = 0;
    while (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j])) && width < 100)
      width = width * 10 + (name[j++] - '0');
    if (j < name.size() && name[j] == 'd') {
      std::string number = std::to_string(pageNumber);
      if (static_cast<int>(number.size()) < width)
        number.insert(0, static_cast<size_t>(width) - number.size(), zeroPad ? '0' : ' ');
      return name.substr(0, i) + number + name.substr(j + 1);
    }
  }
  return name;
}

}  // namespace sinew::api
