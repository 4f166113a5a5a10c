#include "paint/image_decode.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace sinew::paint {

size_t ImageLayout::sourceRowBytes() const {
  int perSource = multipleSources ? 1 : components;
  return (static_cast<size_t>(width) * perSource * bitsPerComponent + 7) / 8;
}

unsigned ImageLayout::maxSample() const { return bitsPerComponent >= 16 ? 255u : (1u << bitsPerComponent) - 1; }

std::vector<double> ImageLayout::defaultDecode(int components, int bitsPerComponent, bool indexed) {
  std::vector<double> d;
  for (int c = 0; c < components; ++c) {
    d.push_back(0);
    d.push_back(indexed ? (1 << bitsPerComponent) - 1 : 1);
  }
  return d;
}

namespace {

// The sample at sample index i of a row: `bits` bits, big-endian; 16-bit samples keep their high
// byte (the device has 8 bits a channel).
unsigned sampleAt(const uint8_t* row, size_t i, int bits) {
  switch (bits) {
    case 8: return row[i];
    case 16: return row[2 * i];
    case 12: {
      size_t bit = i * 12;
      unsigned pair = (unsigned(row[bit / 8]) << 8) | row[bit / 8 + 1];
      return bit % 8 ? pair & 0xFFF : pair >> 4;
    }
    default: {
      size_t bit = i * bits;
      unsigned shift = 8 - bits - (bit % 8);
      return (row[bit / 8] >> shift) & ((1u << bits) - 1);
    }
  }
}

unsigned rawSample(const ImageLayout& layout, const ImageData& data, int x, int y, int c) {
  int perRow = layout.multipleSources ? 1 : layout.components;
  const std::vector<uint8_t>& source = data[layout.multipleSources ? c : 0];
  const uint8_t* row = source.data() + static_cast<size_t>(y) * layout.sourceRowBytes();
  return sampleAt(row, static_cast<size_t>(x) * perRow + (layout.multipleSources ? 0 : c), layout.bitsPerComponent);
}

float decoded(const ImageLayout& layout, int c, unsigned sample) {
  double d0 = layout.decode[2 * c], d1 = layout.decode[2 * c + 1];
  return static_cast<float>(d0 + sample * (d1 - d0) / layout.maxSample());
}

uint8_t toByte(float v) { return static_cast<uint8_t>(std::lround(v * 255)); }

}  // namespace

uint64_t pixelKey(const ImageLayout& layout, const ImageData& data, int x, int y) {
  uint64_t key = 0;
  for (int c = 0; c < layout.components && c < 4; ++c) key |= uint64_t(rawSample(layout, data, x, y, c)) << (16 * c);
  return key;
}

void decodeKey(const ImageLayout& layout, uint64_t key, float components[4]) {
  for (int c = 0; c < 4; ++c)
    components[c] = c < layout.components ? decoded(layout, c, static_cast<unsigned>((key >> (16 * c)) & 0xFFFF)) : 0;
}

std::vector<uint64_t> distinctPixelKeys(const ImageLayout& layout, const ImageData& data, size_t limit) {
  std::unordered_set<uint64_t> seen;
  for (int y = 0; y < layout.height; ++y)
    for (int x = 0; x < layout.width; ++x) {
      seen.insert(pixelKey(layout, data, x, y));
      if (seen.size() > limit) return {};
    }
  std::vector<uint64_t> keys(seen.begin(), seen.end());
  std::sort(keys.begin(), keys.end());
  return keys;
}

ImageColorMapping ImageColorMapping::device(ColorSpaceFamily family) {
  ImageColorMapping m;
  m.kind = Kind::Device;
  m.family = family;
  return m;
}

ImageColorMapping ImageColorMapping::indexedTable(IndexedLookup lookup) {
  ImageColorMapping m;
  m.kind = Kind::Indexed;
  m.family = ColorSpaceFamily::Indexed;
  m.indexed = lookup;
  return m;
}

ImageColorMapping ImageColorMapping::converted(std::vector<uint64_t> keys, std::vector<Color> colors) {
  ImageColorMapping m;
  m.kind = Kind::Converted;
  m.keys = std::move(keys);
  m.colors = std::move(colors);
  return m;
}

graphics::ImageItem decodeImage(const ImageLayout& layout, const ImageData& data, const ImageColorMapping& mapping) {
  graphics::ImageItem item;
  item.width = layout.width;
  item.height = layout.height;
  bool gray = mapping.kind == ImageColorMapping::Kind::Device && layout.components == 1;
  item.components = gray ? 1 : 3;
  item.samples.resize(static_cast<size_t>(layout.width) * layout.height * item.components);
  for (int y = 0; y < layout.height; ++y) {
    for (int x = 0; x < layout.width; ++x) {
      Color rgb;
      if (mapping.kind == ImageColorMapping::Kind::Converted) {
        uint64_t key = pixelKey(layout, data, x, y);
        auto it = std::lower_bound(mapping.keys.begin(), mapping.keys.end(), key);
        if (it != mapping.keys.end() && *it == key) rgb = mapping.colors[it - mapping.keys.begin()];
      } else {
        PaintColor pc;
        pc.family = mapping.family;
        pc.count = layout.components;
        for (int c = 0; c < layout.components && c < 4; ++c)
          pc.components[c] = decoded(layout, c, rawSample(layout, data, x, y, c));
        if (mapping.kind == ImageColorMapping::Kind::Indexed)
          pc = mapping.indexed.entry(mapping.indexed.indexOf(pc.components[0]));
        rgb = toDeviceRgb(pc);
      }
      uint8_t* out = item.samples.data() + (static_cast<size_t>(y) * layout.width + x) * item.components;
      out[0] = toByte(rgb.r);
      if (!gray) {
        out[1] = toByte(rgb.g);
        out[2] = toByte(rgb.b);
      }
    }
  }
  return item;
}

graphics::ImageItem decodeMask(const ImageLayout& layout, const ImageData& data, bool paintOnes) {
  graphics::ImageItem item;
  item.width = layout.width;
  item.height = layout.height;
  item.components = 1;
  item.isMask = true;
  item.samples.resize(static_cast<size_t>(layout.width) * layout.height);
  for (int y = 0; y < layout.height; ++y)
    for (int x = 0; x < layout.width; ++x)
      item.samples[static_cast<size_t>(y) * layout.width + x] = (rawSample(layout, data, x, y, 0) != 0) == paintOnes ? 255 : 0;
  return item;
}

std::optional<Matrix> imageToDevice(const Matrix& imageMatrix, const Matrix& ctm) {
  auto inverse = imageMatrix.inverted();
  if (!inverse) return std::nullopt;
  return concat(*inverse, ctm);
}

}  // namespace sinew::paint
