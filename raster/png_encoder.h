// PNG files written with libpng directly. OpenImageIO can write them too, but loading it (some
// 250 shared libraries) cost each run 0.7 s of CPU and 120 MB of memory, more than rendering a
// page at 300 dpi; PNG is the common case, so it goes straight to libpng, which with zlib is two
// small libraries linked into sinew. The file is the one OpenImageIO 2.4 writes for
// the same spec: the same chunks (oFFs, pHYs, tIME, tEXt Software), alpha un-premultiplied as
// OpenImageIO does it, with the zlib level asked for (bench/README.md measures them).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sinew::raster {

struct PngSettings {
  int width = 0, height = 0;
  int channels = 3;   // 1 gray, 3 RGB, 4 RGBA (premultiplied samples in, straight alpha out)
  int bitDepth = 8;   // 8 or 16 (16-bit samples in native byte order); 1 for gray, from 8-bit
                      // samples: black below 128
  double xResolution = 72, yResolution = 72;  // pixels per inch
  int compressionLevel = 6;  // zlib 0..9 (rows are never filtered: see png_encoder.cpp)
};

class PngEncoder {
 public:
  // Writes the header to the open file `descriptor` (written through a dup of it, which
  // close() closes); nullptr with `error` set when that fails.
  static std::unique_ptr<PngEncoder> open(int descriptor, const PngSettings& settings,
                                          std::string& error);
  ~PngEncoder();
  PngEncoder(const PngEncoder&) = delete;
  PngEncoder& operator=(const PngEncoder&) = delete;

  // The next `rows` rows of interleaved samples; returns an error or empty.
  std::string writeRows(int rows, const void* samples);
  // Writes the end of the file and closes it.
  std::string close();

  struct State;  // libpng's structures and the error message (png_encoder.cpp)

 private:
  explicit PngEncoder(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace sinew::raster
