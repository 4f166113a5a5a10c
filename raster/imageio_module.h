// The boundary between sinew_raster and the OpenImageIO module (libsinew_imageio.so).
// OpenImageIO pulls in some 250 shared libraries; linking it into sinew cost every run a third
// of a second in the dynamic linker. So only the module links it, and sinew_raster loads the
// module on the first image read or write (imageio_loader.cpp). Both sides are built together by
// the same compiler, so C++ types may cross; kAbiVersion guards against a stale module.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "raster/image_output.h"

namespace sinew::raster::imageio {

inline constexpr int kAbiVersion = 4;

enum class SampleType { UInt8, UInt16, Half };

// OpenImageIO never opens the output itself: it writes to `descriptor`, an open file that the
// caller owns (files::OutputFile: an unnamed temporary, or a device written through), through a
// proxy that keeps the first write error for the close instead of passing it to the format
// library (libjpeg's error handler calls exit() on a short write). `path` names the file in
// messages and gives OpenImageIO the extension.
struct FileRequest {
  const std::string* path = nullptr;
  int descriptor = -1;
};

// A file of `format.type` whose rows are given to writeRows, top row first.
struct EncodeRequest : FileRequest {
  OutputFormat format;
  int width = 0, height = 0, channels = 0;
  double xResolution = 72, yResolution = 72;  // pixels per inch
  SampleType sampleType = SampleType::UInt8;
};

// A file's pixels as floats, as OpenImageIO hands them over (premultiplied when there is alpha).
struct DecodedImage {
  int width = 0, height = 0, channels = 0;
  bool linear = false;  // float formats hold linear light, integer formats encoded values
  double xResolution = 72, yResolution = 72;  // pixels per inch
  std::vector<float> samples;
};

// An animated GIF written one frame at a time, so that OpenImageIO holds only the frame being
// written and the one before it, never the whole animation.
struct AnimationRequest : FileRequest {
  bool readable = true;       // false for a device or FIFO: the file is not read back
  int width = 0, height = 0;  // every frame's size
  int delayCentiseconds = 8;  // GIF holds one delay per file, in hundredths of a second
};

class AnimationEncoder {
 public:
  virtual ~AnimationEncoder() = default;
  // Interleaved 8-bit RGB, width * height * 3 samples, top row first. Empty string on success.
  virtual std::string addFrame(const uint8_t* rgb) = 0;
  // Closes the file and, when readable, reads it back to check that every frame is there at
  // the right rate. Empty string on success, else the first write error or what is wrong.
  virtual std::string finish() = 0;
};

struct Functions {
  int abiVersion;
  std::optional<DecodedImage> (*decode)(const std::string& path);
  // Starts the animation; nullptr with `error` set when it cannot be.
  std::unique_ptr<AnimationEncoder> (*openAnimation)(const AnimationRequest& request,
                                                     std::string& error);
  // The same file written a few rows at a time, so no whole-page copy is needed: openOutput
  // returns a handle (nullptr with `error` set), writeRows takes the next `rows` rows in order,
  // closeOutput finishes the file and frees the handle (call it after a failure too).
  void* (*openOutput)(const EncodeRequest& request, std::string& error);
  std::string (*writeRows)(void* output, int rows, const void* samples);
  std::string (*closeOutput)(void* output);
};

// The loaded module's table, or nullptr with `error` saying why it could not be loaded.
const Functions* functions(std::string& error);

}  // namespace sinew::raster::imageio

// The module's one exported entry point, looked up with dlsym.
extern "C" const sinew::raster::imageio::Functions* sinew_imageio_functions();
