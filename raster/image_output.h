// Writing rendered pages to image files through OpenImageIO: PNG, TIFF, JPEG, OpenEXR.
// OpenImageIO lives in a module loaded on the first write (raster/imageio_module.h).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "raster/image.h"

namespace sinew::raster {

enum class FileType { PNG, TIFF, JPEG, EXR };
enum class ChannelLayout { Gray, RGB, RGBA };

struct OutputFormat {
  FileType type = FileType::PNG;
  ChannelLayout channels = ChannelLayout::RGB;
  int bitsPerChannel = 8;  // 8 or 16 for PNG and TIFF; JPEG is always 8, EXR always half float
  friend bool operator==(const OutputFormat&, const OutputFormat&) = default;
};

// From the file name's extension (.png .exr .tif .tiff .jpg .jpeg, any case); nullopt otherwise.
// PNG, TIFF and JPEG are 8-bit RGB; EXR is RGBA.
std::optional<OutputFormat> formatForPath(std::string_view path);
// From a Ghostscript device name (png16m, pngalpha, png48, pnggray, tiff24nc, tiff48nc,
// tiffgray, jpeg, jpeggray, ..., and exr). Palette and 1-bit devices get the nearest format
// OpenImageIO writes: png16 and png256 become 8-bit RGB, pngmono 8-bit gray.
std::optional<OutputFormat> formatForDevice(std::string_view device);

// Writes the image whole or not at all: to a temporary file in the same directory, renamed over
// `path` when complete. Returns an empty string on success, else what went wrong (the temporary
// file is removed), which includes the image module failing to load. Alpha is dropped by compositing over white when the format has none; EXR
// holds linear light, premultiplied, with Rec. 709 primaries. Files carry the image's resolution
// and a fixed date, so the same image always gives the same bytes.
std::string writeImage(const Image& image, const std::string& path, const OutputFormat& format);
std::string writeImage(const Image16& image, const std::string& path, const OutputFormat& format);

}  // namespace sinew::raster
