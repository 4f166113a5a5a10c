#include "raster/png_encoder.h"

#include <unistd.h>

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace sinew::raster {

// libpng reports errors by longjmp to the last setjmp on png_jmpbuf; every function below that
// calls libpng sets one first and touches nothing with a destructor after it.
struct PngEncoder::State {
  PngSettings settings;
  FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = "";
  std::vector<uint8_t> row;  // one row being prepared (straight alpha, big-endian samples)
  png_text software{};
  png_time time{};

  ~State() {
    if (png) png_destroy_write_struct(&png, &info);
    if (file) std::fclose(file);
  }
  std::string error() const { return message[0] ? message : "PNG library error"; }
};

namespace {

void onError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngEncoder::State*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message ? message : "");
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

// libpng's own stdio writer says only "Write Error"; this one says why (a full disk).
void writeToFile(png_structp png, png_bytep data, size_t length) {
  auto* state = static_cast<PngEncoder::State*>(png_get_io_ptr(png));
  if (std::fwrite(data, 1, length, state->file) != length) {
    png_error(png, errno != 0 ? std::strerror(errno) : "write error");
  }
}

void flushFile(png_structp png) {
  auto* state = static_cast<PngEncoder::State*>(png_get_io_ptr(png));
  if (std::fflush(state->file) != 0) png_error(png, std::strerror(errno));
}

const char kSoftwareKey[] = "Software";
const char kSoftwareValue[] = "sinew";

// Writes the signature and every chunk before the image data; false on a libpng error.
bool writeHeader(PngEncoder::State& s) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  const PngSettings& p = s.settings;
  png_set_write_fn(s.png, &s, writeToFile, flushFile);
  png_set_compression_level(s.png, p.compressionLevel);
  png_set_compression_strategy(s.png, 0);  // Z_DEFAULT_STRATEGY
  // No row filter: on antialiased pages libpng's adaptive choice (or Sub or Up alone) makes the
  // files 10-20% larger than none, at any level (bench/README.md, PNG compression).
  png_set_filter(s.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  const int colorType = p.channels == 1   ? PNG_COLOR_TYPE_GRAY
                        : p.channels == 4 ? PNG_COLOR_TYPE_RGB_ALPHA
                                          : PNG_COLOR_TYPE_RGB;
  png_set_IHDR(s.png, s.info, p.width, p.height, p.bitDepth, colorType, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_set_oFFs(s.png, s.info, 0, 0, PNG_OFFSET_PIXEL);
  // As OpenImageIO converts: the resolution as a float, times 100 / 2.54, truncated.
  const double perInchToPerMetre = 100.0 / 2.54;
  png_set_pHYs(s.png, s.info,
               static_cast<png_uint_32>(static_cast<float>(p.xResolution) * perInchToPerMetre),
               static_cast<png_uint_32>(static_cast<float>(p.yResolution) * perInchToPerMetre),
               PNG_RESOLUTION_METER);
  s.time.year = 1980;  // a fixed date, so the same page always gives the same bytes
  s.time.month = 1;
  s.time.day = 1;
  png_set_tIME(s.png, s.info, &s.time);
  s.software.compression = PNG_TEXT_COMPRESSION_NONE;
  // libpng's text fields are not const, but png_set_text only copies them.
  s.software.key = const_cast<char*>(kSoftwareKey);
  s.software.text = const_cast<char*>(kSoftwareValue);
  png_set_text(s.png, s.info, &s.software, 1);
  png_write_info(s.png, s.info);
  return true;
}

bool writeRow(PngEncoder::State& s, const uint8_t* row) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_write_row(s.png, row);
  return true;
}

bool writeEnd(PngEncoder::State& s) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_write_end(s.png, nullptr);
  return true;
}

// PNG holds straight alpha: each colour times max / alpha, truncated, as OpenImageIO does.
template <typename T>
void unpremultiply(T* samples, int pixels) {
  constexpr uint32_t max = sizeof(T) == 1 ? 255 : 65535;
  for (int x = 0; x < pixels; ++x, samples += 4) {
    const uint32_t alpha = samples[3];
    if (alpha == 0) continue;
    for (int c = 0; c < 3; ++c) {
      samples[c] = static_cast<T>(std::min<uint32_t>(max, samples[c] * max / alpha));
    }
  }
}

// 8-bit gray to 1 bit per pixel, most significant first: white from 128 up.
void packBits(const uint8_t* gray, int width, uint8_t* bits) {
  std::memset(bits, 0, (static_cast<size_t>(width) + 7) / 8);
  for (int x = 0; x < width; ++x)
    if (gray[x] >= 128) bits[x >> 3] |= static_cast<uint8_t>(0x80u >> (x & 7));
}

}  // namespace

PngEncoder::PngEncoder(std::unique_ptr<State> state) : state_(std::move(state)) {}

PngEncoder::~PngEncoder() = default;

std::unique_ptr<PngEncoder> PngEncoder::open(int descriptor, const PngSettings& settings,
                                             std::string& error) {
  auto state = std::make_unique<State>();
  state->settings = settings;
  const int own = ::dup(descriptor);
  state->file = own < 0 ? nullptr : ::fdopen(own, "wb");
  if (!state->file) {
    error = "could not open the file: " + std::string(std::strerror(errno));
    if (own >= 0) ::close(own);
    return nullptr;
  }
  state->png = png_create_write_struct(PNG_LIBPNG_VER_STRING, state.get(), onError, onWarning);
  if (state->png) state->info = png_create_info_struct(state->png);
  if (!state->png || !state->info) {
    error = "cannot start libpng";
    return nullptr;
  }
  if (!writeHeader(*state)) {
    error = state->error();
    return nullptr;
  }
  state->row.resize((static_cast<size_t>(settings.width) * settings.channels * settings.bitDepth + 7) / 8);
  return std::unique_ptr<PngEncoder>(new PngEncoder(std::move(state)));
}

std::string PngEncoder::writeRows(int rows, const void* samples) {
  State& s = *state_;
  const bool oneBit = s.settings.bitDepth == 1;
  const size_t rowBytes = oneBit ? static_cast<size_t>(s.settings.width) : s.row.size();
  const auto* source = static_cast<const uint8_t*>(samples);
  const bool sixteen = s.settings.bitDepth == 16;
  const bool straighten = s.settings.channels == 4;
  for (int y = 0; y < rows; ++y, source += rowBytes) {
    const uint8_t* row = source;
    if (oneBit) {
      packBits(source, s.settings.width, s.row.data());
      row = s.row.data();
    } else if (sixteen || straighten) {
      std::memcpy(s.row.data(), source, rowBytes);
      if (straighten && sixteen) {
        unpremultiply(reinterpret_cast<uint16_t*>(s.row.data()), s.settings.width);
      } else if (straighten) {
        unpremultiply(s.row.data(), s.settings.width);
      }
      if (sixteen) {  // PNG is big-endian
        for (size_t i = 0; i + 1 < rowBytes; i += 2) std::swap(s.row[i], s.row[i + 1]);
      }
      row = s.row.data();
    }
    if (!writeRow(s, row)) return s.error();
  }
  return {};
}

std::string PngEncoder::close() {
  State& s = *state_;
  if (!writeEnd(s)) return s.error();
  png_destroy_write_struct(&s.png, &s.info);
  s.png = nullptr;
  FILE* file = s.file;
  s.file = nullptr;
  if (std::fclose(file) != 0) return "could not write the file: " + std::string(std::strerror(errno));
  return {};
}

}  // namespace sinew::raster
