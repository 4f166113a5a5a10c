// DCTDecode and DCTEncode (PLRM 3.13.3) through libjpeg: baseline and progressive JPEG, one to
// four components, decoded to interleaved 8-bit samples as Ghostscript's filter gives them.
//
// libjpeg reports errors through a callback that must not return; it longjmps back to the
// entry point here. Those entry points hold no C++ objects with destructors, and the data
// source callback never lets an exception out into libjpeg's C frames.
#include <algorithm>
#include <csetjmp>
#include <cstdlib>
#include <cstdio>

#include <jpeglib.h>

#include "interp/filters_internal.h"

namespace sinew::interp {

namespace {

struct JpegErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
};

void jumpOnError(j_common_ptr info) {
  std::longjmp(reinterpret_cast<JpegErrorManager*>(info->err)->jump, 1);
}
void discardMessage(j_common_ptr, int) {}  // warnings (corrupt data that it recovers from)

// The largest image decoded: width x height x components, about 256 MB of samples.
constexpr uint64_t kMaxSamples = uint64_t{1} << 28;

// libjpeg's data source: the filter's source stream, read in blocks.
struct StreamSource {
  jpeg_source_mgr base;
  Stream* stream;
  JOCTET buffer[4096];
  bool ended;
};

const JOCTET kEndOfImage[2] = {0xFF, JPEG_EOI};

boolean fillInput(j_decompress_ptr info) {
  auto* src = reinterpret_cast<StreamSource*>(info->src);
  size_t n = 0;
  try {
    for (int c; n < sizeof src->buffer && (c = src->stream->read()) >= 0;) src->buffer[n++] = static_cast<JOCTET>(c);
  } catch (...) {
    n = 0;  // an error in the source: treated as the end of the data
  }
  if (n == 0) {
    // Truncated data: libjpeg's own remedy, an end-of-image marker; what was decoded stands.
    src->ended = true;
    src->base.next_input_byte = kEndOfImage;
    src->base.bytes_in_buffer = sizeof kEndOfImage;
    return TRUE;
  }
  src->base.next_input_byte = src->buffer;
  src->base.bytes_in_buffer = n;
  return TRUE;
}

void skipInput(j_decompress_ptr info, long count) {
  auto* src = reinterpret_cast<StreamSource*>(info->src);
  while (count > 0) {
    if (src->base.bytes_in_buffer == 0) fillInput(info);
    long step = std::min<long>(count, static_cast<long>(src->base.bytes_in_buffer));
    src->base.next_input_byte += step;
    src->base.bytes_in_buffer -= static_cast<size_t>(step);
    count -= step;
  }
}

void noOp(j_decompress_ptr) {}

class DctDecode final : public DecodeStream {
 public:
  DctDecode(std::shared_ptr<Stream> source, bool closeSource, const FilterParams& p)
      : DecodeStream(std::move(source), closeSource), colorTransform_(p.colorTransform) {
    info_.err = jpeg_std_error(&errors_.base);
    errors_.base.error_exit = jumpOnError;
    errors_.base.emit_message = discardMessage;
    source_manager_.base.init_source = noOp;
    source_manager_.base.fill_input_buffer = fillInput;
    source_manager_.base.skip_input_data = skipInput;
    source_manager_.base.resync_to_restart = jpeg_resync_to_restart;
    source_manager_.base.term_source = noOp;
    source_manager_.base.bytes_in_buffer = 0;
    source_manager_.base.next_input_byte = nullptr;
    source_manager_.stream = source_.get();
    source_manager_.ended = false;
  }
  ~DctDecode() override {
    if (created_) jpeg_destroy_decompress(&info_);
  }

 protected:
  bool produce(std::vector<uint8_t>& out) override {
    if (failed_ || done_) return false;
    if (!started_ && !skipToStartOfImage()) return done_ = true, false;
    if (!started_ && !start()) return fail();
    if (info_.output_scanline >= info_.output_height) return finishImage();
    size_t rowBytes = static_cast<size_t>(info_.output_width) * static_cast<size_t>(info_.output_components);
    size_t before = out.size();
    out.resize(before + rowBytes);
    if (!readRow(out.data() + before)) {
      out.resize(before);
      return fail();
    }
    return true;
  }

 private:
  // As gs: bytes before the JPEG's start-of-image marker are skipped, and data without one is
  // no image at all, simply the end of the data. The marker is left for libjpeg to read.
  bool skipToStartOfImage() {
    int previous = -1;
    for (int c; (c = source_->read()) >= 0; previous = c) {
      if (previous == 0xFF && c == 0xD8) {
        source_manager_.buffer[0] = 0xFF;
        source_manager_.buffer[1] = 0xD8;
        source_manager_.base.next_input_byte = source_manager_.buffer;
        source_manager_.base.bytes_in_buffer = 2;
        return true;
      }
    }
    return false;
  }

  // Reads the header and starts decompressing; false on an error (or an image too large).
  bool start() {
    started_ = true;
    if (setjmp(errors_.jump)) return false;
    jpeg_create_decompress(&info_);
    created_ = true;
    info_.src = &source_manager_.base;
    jpeg_read_header(&info_, TRUE);
    chooseColorConversion();
    if (uint64_t{info_.image_width} * info_.image_height * static_cast<uint64_t>(info_.num_components) > kMaxSamples) {
      return false;
    }
    jpeg_start_decompress(&info_);
    return true;
  }

  // As gs: /ColorTransform 0 keeps the components as coded, 1 converts YCbCr (YCCK) to RGB
  // (CMYK); by default libjpeg's reading of the JFIF and Adobe markers decides.
  void chooseColorConversion() {
    if (colorTransform_ == 0) {
      if (info_.num_components == 3) info_.jpeg_color_space = JCS_RGB;
      if (info_.num_components == 4) info_.jpeg_color_space = JCS_CMYK;
    } else if (colorTransform_ == 1) {
      if (info_.num_components == 3) info_.jpeg_color_space = JCS_YCbCr;
      if (info_.num_components == 4) info_.jpeg_color_space = JCS_YCCK;
    }
    info_.out_color_space = info_.num_components == 1   ? JCS_GRAYSCALE
                            : info_.num_components == 3 ? JCS_RGB
                            : info_.num_components == 4 ? JCS_CMYK
                                                        : info_.jpeg_color_space;
  }

  bool readRow(uint8_t* row) {
    if (setjmp(errors_.jump)) return false;
    JSAMPROW rows[1] = {row};
    return jpeg_read_scanlines(&info_, rows, 1) == 1;
  }

  bool finishImage() {
    done_ = true;
    if (setjmp(errors_.jump)) return false;
    if (!source_manager_.ended) jpeg_finish_decompress(&info_);
    return false;
  }

  int colorTransform_;
  jpeg_decompress_struct info_{};
  JpegErrorManager errors_{};
  StreamSource source_manager_{};
  bool created_ = false, started_ = false, done_ = false;
};

// DCTEncode: the whole image (Columns x Rows x Colors samples) is gathered, then compressed at
// close, at /QFactor's quality (gs's default quality, 75, for 1.0).
class DctEncode final : public EncodeStream {
 public:
  DctEncode(std::shared_ptr<Stream> target, bool closeTarget, const FilterParams& p)
      : EncodeStream(std::move(target), closeTarget), params_(p) {}

 protected:
  void encode(const uint8_t* data, size_t n, std::vector<uint8_t>& out) override {
    size_t room = imageBytes() - samples_.size();
    samples_.insert(samples_.end(), data, data + std::min(n, room));
  }
  void finish(std::vector<uint8_t>& out) override {
    samples_.resize(imageBytes(), 0);  // short data: the rest of the image is black
    unsigned char* jpeg = nullptr;
    unsigned long size = 0;
    if (compress(&jpeg, &size)) out.insert(out.end(), jpeg, jpeg + size);
    else failed_ = true;
    std::free(jpeg);
  }

 private:
  size_t imageBytes() const {
    return static_cast<size_t>(params_.columns) * static_cast<size_t>(params_.rows) * static_cast<size_t>(params_.colors);
  }

  bool compress(unsigned char** jpeg, unsigned long* size) {
    jpeg_compress_struct info{};
    JpegErrorManager errors{};
    info.err = jpeg_std_error(&errors.base);
    errors.base.error_exit = jumpOnError;
    errors.base.emit_message = discardMessage;
    if (setjmp(errors.jump)) {
      jpeg_destroy_compress(&info);
      return false;
    }
    jpeg_create_compress(&info);
    jpeg_mem_dest(&info, jpeg, size);
    info.image_width = static_cast<JDIMENSION>(params_.columns);
    info.image_height = static_cast<JDIMENSION>(params_.rows);
    info.input_components = params_.colors;
    info.in_color_space = params_.colors == 1 ? JCS_GRAYSCALE : params_.colors == 3 ? JCS_RGB : JCS_CMYK;
    jpeg_set_defaults(&info);
    // gs writes an Adobe marker (which records the colour transform) rather than a JFIF one.
    info.write_JFIF_header = FALSE;
    info.write_Adobe_marker = TRUE;
    jpeg_set_quality(&info, quality(), TRUE);
    jpeg_start_compress(&info, TRUE);
    size_t rowBytes = static_cast<size_t>(params_.columns) * static_cast<size_t>(params_.colors);
    while (info.next_scanline < info.image_height) {
      JSAMPROW row[1] = {samples_.data() + info.next_scanline * rowBytes};
      jpeg_write_scanlines(&info, row, 1);
    }
    jpeg_finish_compress(&info);
    jpeg_destroy_compress(&info);
    return true;
  }

  // libjpeg's scale: QFactor 1.0 is quality 75; smaller factors mean finer quantization.
  int quality() const {
    double q = params_.qFactor > 0 ? 75.0 / params_.qFactor : 75.0;
    return static_cast<int>(std::clamp(q, 1.0, 100.0));
  }

  FilterParams params_;
  std::vector<uint8_t> samples_;
};

}  // namespace

std::shared_ptr<Stream> makeDctDecode(std::shared_ptr<Stream> source, const FilterParams& p) {
  return std::make_shared<DctDecode>(std::move(source), p.closeSource, p);
}

std::shared_ptr<Stream> makeDctEncode(std::shared_ptr<Stream> target, const FilterParams& p) {
  // The image's size comes first: without it the filter cannot be made (gs: rangecheck).
  if (p.columns < 1 || p.rows < 1 || p.columns > 65500 || p.rows > 65500 ||
      (p.colors != 1 && p.colors != 3 && p.colors != 4) ||
      uint64_t(p.columns) * uint64_t(p.rows) * uint64_t(p.colors) > kMaxSamples) {
    throwError(ErrorCode::rangecheck);
  }
  return std::make_shared<DctEncode>(std::move(target), p.closeTarget, p);
}

}  // namespace sinew::interp
