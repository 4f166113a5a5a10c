#include "raster/render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <variant>

#include "raster/canvas.h"
#include "raster/clip_masks.h"
#include "raster/rasterizer.h"
#include "raster/transfer.h"

namespace sinew::raster {

using graphics::FillItem;
using graphics::ImageItem;
using graphics::Page;

namespace {

// The band canvas (8 bytes a pixel) the renderer aims for when it picks the band height: small
// enough to stay in cache while many small items land at scattered places on it.
constexpr size_t kAutoBandBytes = size_t{1} << 20;

bool drawable(const ImageItem& image) {
  if (image.width <= 0 || image.height <= 0) return false;
  if (image.components != 1 && image.components != 3) return false;
  uint64_t needed = static_cast<uint64_t>(image.width) * static_cast<uint64_t>(image.height) *
                    static_cast<uint64_t>(image.components);
  return image.samples.size() >= needed && image.imageToDevice.inverted().has_value();
}

IntRect imagePixelBounds(const ImageItem& image, int pageWidth, int pageHeight) {
  if (!drawable(image)) return {};
  const double w = image.width, h = image.height;
  graphics::Path outline;
  outline.moveTo(image.imageToDevice.apply({0, 0}));
  for (graphics::Point corner : {graphics::Point{w, 0}, {w, h}, {0, h}}) {
    outline.lineTo(image.imageToDevice.apply(corner));
  }
  for (graphics::Point p : outline.points()) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return {};
  }
  return pathPixelBounds(outline, pageWidth, pageHeight);
}

// What every band needs to know about the page, computed once.
struct PreparedPage {
  const Page& page;
  RenderOptions options;
  BlendSpace space;
  std::vector<IntRect> clipBounds;
  std::vector<IntRect> itemBounds;  // each item's pixels within its clip; empty: skip it
};

PreparedPage preparePage(const Page& page, const RenderOptions& options) {
  PreparedPage prepared{
      page,
      options,
      options.blend == RenderOptions::Blend::Linear ? BlendSpace::Linear : BlendSpace::Encoded,
      clipPixelBounds(page),
      {}};
  prepared.itemBounds.reserve(page.items.size());
  for (const graphics::DisplayItem& item : page.items) {
    IntRect bounds = std::visit(
        [&](const auto& it) -> IntRect {
          if (it.clip >= prepared.clipBounds.size()) return {};
          IntRect own;
          if constexpr (std::is_same_v<std::decay_t<decltype(it)>, FillItem>) {
            own = pathPixelBounds(it.path, page.widthPixels, page.heightPixels);
          } else {
            own = imagePixelBounds(it, page.widthPixels, page.heightPixels);
          }
          return own.intersect(prepared.clipBounds[it.clip]);
        },
        item);
    prepared.itemBounds.push_back(bounds);
  }
  return prepared;
}

// What the bands painted so far of one gradient (FillItem::gradientBand) did to each pixel of the
// band being rendered: their coverage, and the pixel before them (BandCanvas::blendGradientSpan).
// Only the rectangle they touched is cleared for the next gradient.
class GradientCoverage {
 public:
  void begin(int width, int top, int height) {
    if (width_ != width || top_ != top || height_ != height) {
      width_ = width, top_ = top, height_ = height;
      coverage_.assign(static_cast<size_t>(width) * height, 0);
      under_.resize(coverage_.size());
    } else {
      for (int y = touched_.y0; y < touched_.y1; ++y)
        std::fill_n(coverage_.data() + offset(touched_.x0, y), touched_.width(), uint8_t{0});
    }
    touched_ = {};
    active_ = true;
  }
  // Before a band's first item: no gradient has begun in it.
  void end() { active_ = false; }
  bool active() const { return active_; }
  // Pixels (x .. x + count - 1, y), marked as touched.
  std::pair<uint8_t*, Pixel16*> span(int x, int y, int count) {
    IntRect span{x, y, x + count, y + 1};
    touched_ = touched_.empty() ? span
                                : IntRect{std::min(touched_.x0, x), std::min(touched_.y0, y),
                                          std::max(touched_.x1, span.x1), std::max(touched_.y1, span.y1)};
    return {coverage_.data() + offset(x, y), under_.data() + offset(x, y)};
  }

 private:
  size_t offset(int x, int y) const { return static_cast<size_t>(y - top_) * width_ + x; }
  int width_ = 0, top_ = 0, height_ = 0;
  bool active_ = false;
  IntRect touched_;
  std::vector<uint8_t> coverage_;
  std::vector<Pixel16> under_;
};

// One thread's tools, reused from band to band.
struct BandWorker {
  BandCanvas canvas;
  Rasterizer rasterizer;
  ClipMaskCache masks;
  GradientCoverage gradient;
};

void paintFill(const PreparedPage& prepared, const FillItem& fill, IntRect area, bool gradientBand,
               BandWorker& worker) {
  const ClipMask* mask = worker.masks.mask(fill.clip, area, worker.rasterizer);
  if (mask) area = area.intersect(mask->bounds);
  if (area.empty()) return;
  Pixel16 color = toBlendSpace(fill.color, prepared.space);
  Rasterizer& rasterizer = worker.rasterizer;
  rasterizer.reset(prepared.page.widthPixels, prepared.page.heightPixels, area);
  rasterizer.addPath(fill.path);
  rasterizer.sweep(
      fill.rule, prepared.options.antialias, [&](int y, int x, int count, const uint8_t* coverage) {
        const uint8_t* clip = mask ? mask->rowAt(x, y) : nullptr;
        if (gradientBand) {
          auto [joined, under] = worker.gradient.span(x, y, count);
          worker.canvas.blendGradientSpan(y, x, count, coverage, clip, color, joined, under);
        } else {
          worker.canvas.blendSpan(y, x, count, coverage, clip, color);
        }
      });
}

// Reads an image's samples as colours in the blend space, or as alpha for a mask.
class ImageSampler {
 public:
  ImageSampler(const ImageItem& image, BlendSpace space) : image_(image), space_(space) {}

  uint16_t channel(int column, int row, int component) const {
    size_t index = (static_cast<size_t>(row) * image_.width + column) * image_.components +
                   (image_.components == 1 ? 0 : component);
    uint8_t sample = image_.samples[index];
    return space_ == BlendSpace::Linear ? transferTables().linear16FromEncoded8[sample]
                                        : static_cast<uint16_t>(sample * 257);
  }
  uint8_t alpha(int column, int row) const {
    return image_.samples[(static_cast<size_t>(row) * image_.width + column) * image_.components];
  }

  // The sample whose square holds (u, v), which the caller has checked lies in the image.
  Pixel16 nearest(double u, double v) const {
    auto [column, row] = cell(u, v);
    return {channel(column, row, 0), channel(column, row, 1), channel(column, row, 2), 65535};
  }
  unsigned nearestAlpha(double u, double v) const {
    auto [column, row] = cell(u, v);
    return alpha(column, row);
  }

  // Bilinear interpolation between sample centres, clamped at the image's edges.
  template <typename Fetch>
  double bilinear(double u, double v, Fetch&& fetch) const {
    double fu = u - 0.5, fv = v - 0.5;
    double u0 = std::floor(fu), v0 = std::floor(fv);
    double tu = fu - u0, tv = fv - v0;
    int c0 = clampIndex(u0, image_.width), c1 = clampIndex(u0 + 1, image_.width);
    int r0 = clampIndex(v0, image_.height), r1 = clampIndex(v0 + 1, image_.height);
    double top = fetch(c0, r0) * (1 - tu) + fetch(c1, r0) * tu;
    double bottom = fetch(c0, r1) * (1 - tu) + fetch(c1, r1) * tu;
    return top * (1 - tv) + bottom * tv;
  }
  Pixel16 interpolated(double u, double v) const {
    Pixel16 out{0, 0, 0, 65535};
    for (int c = 0; c < 3; ++c) {
      double value = bilinear(u, v, [&](int col, int row) { return channel(col, row, c); });
      out[c] = static_cast<uint16_t>(std::lround(value));
    }
    return out;
  }
  unsigned interpolatedAlpha(double u, double v) const {
    return static_cast<unsigned>(
        std::lround(bilinear(u, v, [&](int col, int row) { return alpha(col, row); })));
  }

 private:
  static int clampIndex(double i, int size) {
    return static_cast<int>(std::clamp(i, 0.0, static_cast<double>(size - 1)));
  }
  std::pair<int, int> cell(double u, double v) const {
    return {clampIndex(std::floor(u), image_.width), clampIndex(std::floor(v), image_.height)};
  }

  const ImageItem& image_;
  BlendSpace space_;
};

// The samples per axis of a Type 3 glyph's imagemask under antialiasing: Ghostscript's text
// antialiasing (TextAlphaBits=4) draws a glyph into its cache at 4 times the resolution and
// reduces it to 4-bit alpha, so a thin stroke of a bitmap font shows grey where centre
// sampling would drop it (dvips's PK fonts).
constexpr int kGlyphMaskSamples = 4;

// The share of the kGlyphMaskSamples² points of device pixel (x, y) that fall on painting
// samples of the mask, 0-255.
unsigned glyphMaskAlpha(const ImageSampler& sampler, const graphics::Matrix& inverse, int x, int y,
                        double width, double height) {
  unsigned painted = 0;
  for (int j = 0; j < kGlyphMaskSamples; ++j) {
    for (int i = 0; i < kGlyphMaskSamples; ++i) {
      graphics::Point uv = inverse.apply({x + (i + 0.5) / kGlyphMaskSamples, y + (j + 0.5) / kGlyphMaskSamples});
      if (uv.x >= 0 && uv.x < width && uv.y >= 0 && uv.y < height && sampler.nearestAlpha(uv.x, uv.y) >= 128)
        ++painted;
    }
  }
  return (painted * 255 + kGlyphMaskSamples * kGlyphMaskSamples / 2) / (kGlyphMaskSamples * kGlyphMaskSamples);
}

// Every device pixel whose centre maps inside the image takes the sample there (as Ghostscript
// does, images are not antialiased at their edges); a glyph's mask is sampled finer, above.
void paintImage(const PreparedPage& prepared, const ImageItem& image, IntRect area,
                BandWorker& worker) {
  const ClipMask* mask = worker.masks.mask(image.clip, area, worker.rasterizer);
  if (mask) area = area.intersect(mask->bounds);
  if (area.empty()) return;
  const graphics::Matrix inverse = *image.imageToDevice.inverted();
  const ImageSampler sampler(image, prepared.space);
  const Pixel16 maskColor = toBlendSpace(image.color, prepared.space);
  const double width = image.width, height = image.height;
  const bool sampleGlyph = image.isMask && image.glyphMask && !image.interpolate && prepared.options.antialias;
  for (int y = area.y0; y < area.y1; ++y) {
    const uint8_t* clip = mask ? mask->rowAt(area.x0, y) : nullptr;
    for (int x = area.x0; x < area.x1; ++x) {
      unsigned clipCoverage = clip ? clip[x - area.x0] : 255;
      if (clipCoverage == 0) continue;
      if (sampleGlyph) {
        unsigned alpha = glyphMaskAlpha(sampler, inverse, x, y, width, height);
        if (alpha) worker.canvas.blendPixel(y, x, maskColor, (alpha * clipCoverage + 127) / 255);
        continue;
      }
      graphics::Point uv = inverse.apply({x + 0.5, y + 0.5});
      if (!(uv.x >= 0 && uv.x < width && uv.y >= 0 && uv.y < height)) continue;
      if (image.isMask) {
        unsigned alpha = image.interpolate ? sampler.interpolatedAlpha(uv.x, uv.y)
                                           : sampler.nearestAlpha(uv.x, uv.y);
        worker.canvas.blendPixel(y, x, maskColor, (alpha * clipCoverage + 127) / 255);
      } else {
        Pixel16 color =
            image.interpolate ? sampler.interpolated(uv.x, uv.y) : sampler.nearest(uv.x, uv.y);
        worker.canvas.blendPixel(y, x, color, clipCoverage);
      }
    }
  }
}

// Thrown out of a band when the options' deadline has passed; the pool stops on it.
struct RenderCancelled : std::exception {};

// Checks the deadline every few items painted (a clock read costs about what a tiny item does).
class DeadlinePoll {
 public:
  explicit DeadlinePoll(std::chrono::steady_clock::time_point deadline) : deadline_(deadline) {}
  void operator()() {
    if (deadline_ == std::chrono::steady_clock::time_point::max() || (++count_ & 7) != 0) return;
    if (std::chrono::steady_clock::now() > deadline_) throw RenderCancelled{};
  }

 private:
  std::chrono::steady_clock::time_point deadline_;
  unsigned count_ = 7;  // the first item polls
};

void renderBand(const PreparedPage& prepared, int top, int bottom, BandWorker& worker) {
  const Page& page = prepared.page;
  Pixel16 background = prepared.options.transparentBackground ? Pixel16{0, 0, 0, 0}
                                                              : Pixel16{65535, 65535, 65535, 65535};
  worker.canvas.reset(page.widthPixels, top, bottom - top, background);
  IntRect band{0, top, page.widthPixels, bottom};
  worker.masks.reset(page, prepared.clipBounds, band, prepared.options.antialias);
  worker.gradient.end();
  DeadlinePoll poll(prepared.options.deadline);
  for (size_t i = 0; i < page.items.size(); ++i) {
    const auto* fill = std::get_if<FillItem>(&page.items[i]);
    // A gradient's first band starts from no coverage, whether or not it reaches this band; a
    // band with no first band before it is painted as any fill.
    if (fill && fill->gradientBand == graphics::GradientBand::First)
      worker.gradient.begin(page.widthPixels, top, bottom - top);
    const bool gradientBand =
        fill && fill->gradientBand != graphics::GradientBand::None && worker.gradient.active();
    IntRect area = prepared.itemBounds[i].intersect(band);
    if (area.empty()) continue;
    poll();
    if (fill) {
      paintFill(prepared, *fill, area, gradientBand, worker);
    } else {
      paintImage(prepared, std::get<ImageItem>(page.items[i]), area, worker);
    }
  }
}

int chooseBandHeight(int width, int height, int threads, int requested) {
  if (requested > 0) return std::min(requested, height);
  int cacheRows = static_cast<int>(kAutoBandBytes / (static_cast<size_t>(width) * 8));
  // At least a few bands per thread, so threads finishing early find more work.
  int shareRows = (height + threads * 4 - 1) / (threads * 4);
  return std::clamp(std::min(cacheRows, shareRows), std::min(16, height), height);
}

int threadCount(const RenderOptions& options) {
  int threads = options.threads > 0 ? options.threads
                                    : static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(threads, 1, 256);
}

// Finished bands may wait this many per thread for the bands above them.
constexpr int kBandsWaitingPerThread = 2;

}  // namespace

std::string whyCannotRender(const Page& page) {
  const long long width = page.widthPixels, height = page.heightPixels;
  const std::string size = std::to_string(width) + " x " + std::to_string(height) + " pixels";
  if (width <= 0 || height <= 0) return "the page is empty (" + size + ")";
  if (width > kMaxPageDimension || height > kMaxPageDimension) {
    return "the page is " + size + ", more than " + std::to_string(kMaxPageDimension) +
           " on a side";
  }
  if (width * height > kMaxPagePixels) {
    return "the page is " + size + ", more than " + std::to_string(kMaxPagePixels) +
           " (2^28) in all: lower the resolution or the page size";
  }
  if (page.clips.empty()) return "the page has no clipping region";
  return {};
}

size_t renderWorkingSetBytes(const Page& page, const RenderOptions& options,
                             size_t wholeImageBytesPerPixel) {
  if (!canRender(page)) return 0;
  const size_t width = page.widthPixels, height = page.heightPixels;
  const int bandHeight = chooseBandHeight(page.widthPixels, page.heightPixels,
                                          threadCount(options), options.bandHeight);
  const size_t bands = (height + bandHeight - 1) / bandHeight;
  const size_t threads = std::min<size_t>(threadCount(options), bands);
  const size_t bandPixels = width * bandHeight;
  const size_t masks = std::min(kClipMaskCacheBytes, (page.clips.size() - 1) * bandPixels) +
                       (page.clips.size() > 1 ? bandPixels : 0);
  const size_t cells = std::max(kChunkCells, width + 2) * sizeof(int64_t) + width;
  const size_t perThread = bandPixels * 17 /* canvas, gradient bands */ + cells + masks;
  const size_t waiting = kBandsWaitingPerThread * threads * bandPixels * 8;  // 16-bit at most
  return threads * perThread + waiting + width * height * wholeImageBytesPerPixel;
}

bool canRender(const Page& page) { return whyCannotRender(page).empty(); }

namespace {

// Bands are rendered in any order by the pool but must reach the sink in page order. A finished
// band waits in one of `window` slots until the bands above it have been delivered; a thread
// takes a new band only when a slot will be free for it, which bounds the memory held. Whichever
// thread finds the next band ready delivers it (and any ready after it) while the others go on
// rendering, so with 2 threads the file encoder runs beside the rasterizer.
template <typename ImageType>
class OrderedBands {
 public:
  OrderedBands(int bands, int window) : bands_(bands), window_(window), slots_(window) {}

  // The next band to render, or -1 when there is none (all taken, or a failure).
  int take() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return failed_ || next_ >= bands_ || next_ < delivered_ + window_; });
    if (failed_ || next_ >= bands_) return -1;
    return next_++;
  }
  // A buffer for a band, reused from bands already delivered when there is one.
  ImageType spare() {
    std::lock_guard lock(mutex_);
    if (spares_.empty()) return {};
    ImageType image = std::move(spares_.back());
    spares_.pop_back();
    return image;
  }
  // Hands band `index` over; delivers it now if it is next and no other thread is delivering.
  template <typename Sink>
  void finish(int index, ImageType image, int bandHeight, const Sink& sink) {
    std::unique_lock lock(mutex_);
    slots_[index % window_] = Slot{std::move(image), true};
    if (delivering_) return;
    delivering_ = true;
    while (!failed_ && delivered_ < bands_ && slots_[delivered_ % window_].ready) {
      Slot& slot = slots_[delivered_ % window_];
      ImageType band = std::move(slot.image);
      slot.ready = false;
      const int top = delivered_ * bandHeight;
      lock.unlock();
      bool ok = false;
      try {
        ok = sink(static_cast<const ImageType&>(band), top);
      } catch (const std::exception&) {
      }
      lock.lock();
      spares_.push_back(std::move(band));
      ++delivered_;
      if (!ok) failed_ = true;
      changed_.notify_all();
    }
    delivering_ = false;
  }
  void fail() {
    std::lock_guard lock(mutex_);
    failed_ = true;
    changed_.notify_all();
  }
  bool complete() {
    std::lock_guard lock(mutex_);
    return !failed_ && delivered_ == bands_;
  }

 private:
  struct Slot {
    ImageType image;
    bool ready = false;
  };
  const int bands_, window_;
  std::mutex mutex_;
  std::condition_variable changed_;
  int next_ = 0, delivered_ = 0;
  bool delivering_ = false, failed_ = false;
  std::vector<Slot> slots_;
  std::vector<ImageType> spares_;
};

template <typename ImageType, typename Sink>
bool renderBandsAs(const Page& page, const RenderOptions& options, const Sink& sink) {
  if (!canRender(page)) return false;
  const int width = page.widthPixels, height = page.heightPixels;
  try {
    const PreparedPage prepared = preparePage(page, options);
    int threads = threadCount(options);
    const int bandHeight = chooseBandHeight(width, height, threads, options.bandHeight);
    const int bands = (height + bandHeight - 1) / bandHeight;
    threads = std::min(threads, bands);
    OrderedBands<ImageType> ordered(bands, kBandsWaitingPerThread * threads);

    auto work = [&] {
      try {
        BandWorker worker;
        for (int band; (band = ordered.take()) >= 0;) {
          int top = band * bandHeight, bottom = std::min(height, top + bandHeight);
          renderBand(prepared, top, bottom, worker);
          ImageType rows = ordered.spare();
          rows.width = width;
          rows.height = bottom - top;
          rows.xResolution = page.xResolution;
          rows.yResolution = page.yResolution;
          rows.pixels.resize(static_cast<size_t>(width) * rows.height * ImageType::kChannels);
          worker.canvas.copyTo(rows, prepared.space);
          ordered.finish(band, std::move(rows), bandHeight, sink);
        }
      } catch (const std::exception&) {
        ordered.fail();
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) {
      try {
        pool.emplace_back(work);
      } catch (const std::system_error&) {
        break;  // fewer threads than asked for; the bands are shared among those there are
      }
    }
    work();
    for (std::thread& thread : pool) thread.join();
    return ordered.complete();
  } catch (const std::bad_alloc&) {
    return false;
  }
}

template <typename ImageType>
ImageType renderPageAs(const Page& page, const RenderOptions& options) {
  ImageType out;
  if (!canRender(page)) return out;
  try {
    out.allocate(page.widthPixels, page.heightPixels);
  } catch (const std::bad_alloc&) {
    return ImageType{};
  }
  out.xResolution = page.xResolution;
  out.yResolution = page.yResolution;
  auto store = [&](const ImageType& band, int top) {
    std::copy(band.pixels.begin(), band.pixels.end(), out.row(top));
    return true;
  };
  if (!renderBandsAs<ImageType>(page, options, store)) return ImageType{};
  return out;
}

}  // namespace

Image renderPage(const Page& page, const RenderOptions& options) {
  return renderPageAs<Image>(page, options);
}

Image16 renderPage16(const Page& page, const RenderOptions& options) {
  return renderPageAs<Image16>(page, options);
}

bool renderBands(const Page& page, const RenderOptions& options, const BandSink& sink) {
  return renderBandsAs<Image>(page, options, sink);
}

bool renderBands16(const Page& page, const RenderOptions& options, const BandSink16& sink) {
  return renderBandsAs<Image16>(page, options, sink);
}

}  // namespace sinew::raster
