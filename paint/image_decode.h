// Sampled images (PLRM 4.10): from the bytes an image's data sources delivered to the 8-bit gray
// or RGB samples of a display-list ImageItem. The interpreter gathers the bytes (strings, files,
// procedures) and, for colour spaces whose colours come from a procedure, runs it for each
// distinct pixel value (see ImageColorMapping); everything else about decoding is here.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "graphics/display_list.h"
#include "paint/color.h"

namespace sinew::paint {

using graphics::Matrix;

struct ImageLayout {
  int width = 0, height = 0;
  int bitsPerComponent = 8;  // 1, 2, 4, 8, 12 or 16
  int components = 1;
  bool multipleSources = false;  // one data source per component
  std::vector<double> decode;    // 2 per component

  int sourceCount() const { return multipleSources ? components : 1; }
  // The bytes of one row of one data source (rows start on byte boundaries).
  size_t sourceRowBytes() const;
  // The bytes each data source delivers for the whole image.
  size_t bytesPerSource() const { return sourceRowBytes() * static_cast<size_t>(height); }
  // The largest raw sample value (16-bit samples are read as their high byte).
  unsigned maxSample() const;
  // The default Decode array: [0 1] per component, [0 2^bits-1] for an Indexed image.
  static std::vector<double> defaultDecode(int components, int bitsPerComponent, bool indexed);
};

// The bytes delivered for an image: one buffer per data source, each bytesPerSource() long.
using ImageData = std::vector<std::vector<uint8_t>>;

// The raw samples of the pixel (x, y) packed 16 bits a component (component 0 lowest): the key
// by which colours computed by a procedure are found.
uint64_t pixelKey(const ImageLayout& layout, const ImageData& data, int x, int y);
// The components a key decodes to, through the Decode array.
void decodeKey(const ImageLayout& layout, uint64_t key, float components[4]);
// The distinct keys of the image in increasing order; empty when there are more than `limit`.
std::vector<uint64_t> distinctPixelKeys(const ImageLayout& layout, const ImageData& data, size_t limit);

// How decoded components become device colours.
struct ImageColorMapping {
  enum class Kind : uint8_t { Device, Indexed, Converted };
  Kind kind = Kind::Device;
  ColorSpaceFamily family = ColorSpaceFamily::DeviceGray;  // Device: the image's family
  IndexedLookup indexed;                                    // Indexed with a lookup table
  // Converted: the colour of each pixel key (keys in increasing order, as distinctPixelKeys).
  std::vector<uint64_t> keys;
  std::vector<Color> colors;

  static ImageColorMapping device(ColorSpaceFamily family);
  static ImageColorMapping indexedTable(IndexedLookup lookup);
  static ImageColorMapping converted(std::vector<uint64_t> keys, std::vector<Color> colors);
};

// The image's samples as an ImageItem (gray for a one-component device image, otherwise RGB);
// the caller sets the matrix, colour and clip.
graphics::ImageItem decodeImage(const ImageLayout& layout, const ImageData& data, const ImageColorMapping& mapping);
// imagemask: 255 where the sample paints (a 1 sample when `paintOnes`, else a 0 sample).
graphics::ImageItem decodeMask(const ImageLayout& layout, const ImageData& data, bool paintOnes);

// Image space to device space: the inverse of the image matrix, then the CTM; none when the
// image matrix is singular.
std::optional<Matrix> imageToDevice(const Matrix& imageMatrix, const Matrix& ctm);

}  // namespace sinew::paint
