// Writing rendered pages to image files: PNG through libpng (raster/png_encoder.h), TIFF, JPEG,
// OpenEXR and animated GIF through OpenImageIO, which lives in a module loaded on the first such
// write (raster/imageio_module.h).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "files/output_file.h"
#include "raster/image.h"

namespace sinew::raster {

enum class FileType { PNG, TIFF, JPEG, EXR, GIF };
enum class ChannelLayout { Gray, RGB, RGBA };

struct OutputFormat {
  FileType type = FileType::PNG;
  ChannelLayout channels = ChannelLayout::RGB;
  int bitsPerChannel = 8;  // 8 or 16 for PNG and TIFF (1 for gray PNG: black below half grey);
                           // JPEG is always 8, EXR always half float
  int pngCompression = 6;  // zlib level 0..9
  int jpegQuality = 92;    // 0..100
  friend bool operator==(const OutputFormat&, const OutputFormat&) = default;
};

// From the file name's extension (.png .exr .tif .tiff .jpg .jpeg .gif, any case); nullopt
// otherwise. PNG, TIFF, JPEG and GIF are 8-bit RGB; EXR is RGBA.
std::optional<OutputFormat> formatForPath(std::string_view path);
// From a Ghostscript device name (png16m, pngalpha, png48, pnggray, tiff24nc, tiff48nc,
// tiffgray, jpeg, jpeggray, ..., exr, and gif). Palette and 1-bit devices get the nearest format
// OpenImageIO writes: png16 and png256 become 8-bit RGB, pngmono 1-bit gray (thresholded).
std::optional<OutputFormat> formatForDevice(std::string_view device);

// Writes the image whole or not at all (files::OutputFile: an unnamed temporary file in the same
// directory put in place when complete; a device or FIFO is written straight through, a symlink
// followed). Returns an empty string on success, else what went wrong (a full disk included;
// nothing is left behind), which includes the image module failing to load. Alpha is dropped
// by compositing over white when the format has none; EXR
// holds linear light, premultiplied, with Rec. 709 primaries. Files carry the image's resolution
// and a fixed date, so the same image always gives the same bytes.
std::string writeImage(const Image& image, const std::string& path, const OutputFormat& format);
std::string writeImage(const Image16& image, const std::string& path, const OutputFormat& format);

namespace imageio {
class AnimationEncoder;
}

// OpenImageIO 2.4's GIF writer overflows an int, and crashes, on a frame of more pixels than
// this: its palette builder computes pixels * 127 (GifSplitPalette in gif.h). Larger frames
// are refused.
inline constexpr long long kMaxGifFramePixels = 0x7fffffff / 127;  // 16,909,320

// An animated GIF, every frame written as it is added so that only the latest frames are held
// in memory, to a files::OutputFile that finish() puts in place at `path`: the file is written
// whole or not at all. GIF stores the time between frames in hundredths of a
// second, one delay for the whole file, so the frame rate is 100 / delayCentiseconds(fps).
// Frames are composited over white and quantised by OpenImageIO (a 256-colour palette per frame,
// dithered); the same frames always give the same bytes.
class AnimationWriter {
 public:
  AnimationWriter(std::string path, int framesPerSecond);
  ~AnimationWriter();  // unfinished: nothing is left behind
  AnimationWriter(const AnimationWriter&) = delete;
  AnimationWriter& operator=(const AnimationWriter&) = delete;

  // The first frame sets the size of the animation (at most kMaxGifFramePixels); a later frame of another size is drawn at
  // the top left of a white frame of that size (cropped where it is larger). Returns an empty
  // string on success, else what went wrong, after which the animation is abandoned.
  std::string addFrame(const Image& image);
  // Closes the file, checks it by reading it back (unless it is a device or FIFO) and puts it
  // in place. With no frames, nothing is written. Returns an empty string on success.
  std::string finish();
  int frameCount() const { return frames_; }

  // The delay nearest 1/fps second, in hundredths (8 for 12 fps, which plays at 12.5).
  static int delayCentiseconds(int framesPerSecond);

 private:
  std::string abandon(const std::string& error);

  std::string path_;
  files::OutputFile file_;
  int delay_;
  int width_ = 0, height_ = 0, frames_ = 0;
  std::unique_ptr<imageio::AnimationEncoder> encoder_;
  enum class State { Open, Finished, Failed } state_ = State::Open;
};

// The same file written as it is rendered, a band of rows at a time (top first), so the page is
// never held whole: the bytes are those writeImage gives for the whole image. Nothing appears
// at `path` until finish() succeeds (unless it is a device or FIFO, written as rows come); a
// writer destroyed before that leaves nothing behind.
class ImageFileWriter {
 public:
  ImageFileWriter(const std::string& path, const OutputFormat& format, int width, int height,
                  double xResolution, double yResolution);
  ~ImageFileWriter();
  ImageFileWriter(const ImageFileWriter&) = delete;
  ImageFileWriter& operator=(const ImageFileWriter&) = delete;

  // The next rows; `rows.width` must be the image's. After a failure every call returns the
  // first error (prefixed with the path), as does error().
  std::string write(const Image& rows);
  std::string write(const Image16& rows);
  // The same for `rows` rows of premultiplied RGBA samples, `width` pixels each.
  std::string write(const uint8_t* pixels, int rows);
  std::string write(const uint16_t* pixels, int rows);
  // Closes the file and renames it over the path once every row has been written.
  std::string finish();
  const std::string& error() const { return error_; }

  struct Encoder;  // the file format's side (imageio module), in image_output.cpp

 private:
  template <typename In>
  std::string writeRows(const In* pixels, int rows);
  std::string fail(const std::string& message);

  std::string path_, error_;
  files::OutputFile file_;
  OutputFormat format_;
  int width_ = 0, height_ = 0, rowsWritten_ = 0;
  std::unique_ptr<Encoder> encoder_;
  std::vector<uint8_t> buffer_;  // one band's samples in the file's layout
};

}  // namespace sinew::raster
