// Image sample decoding: every bit depth, Decode arrays, multiple sources, Indexed tables, masks
// and colours converted by a procedure (keys).
#include <gtest/gtest.h>

#include "paint/image_decode.h"

namespace sinew::paint {
namespace {

ImageLayout grayLayout(int width, int bits) {
  ImageLayout layout;
  layout.width = width;
  layout.height = 1;
  layout.bitsPerComponent = bits;
  layout.components = 1;
  layout.decode = ImageLayout::defaultDecode(1, bits, false);
  return layout;
}

std::vector<uint8_t> graySamples(const ImageLayout& layout, const ImageData& data) {
  return decodeImage(layout, data, ImageColorMapping::device(ColorSpaceFamily::DeviceGray)).samples;
}

TEST(ImageDecode, RowBytesRoundUpPerRow) {
  ImageLayout layout = grayLayout(3, 1);
  layout.height = 4;
  EXPECT_EQ(layout.sourceRowBytes(), 1u);
  EXPECT_EQ(layout.bytesPerSource(), 4u);
  layout.bitsPerComponent = 12;
  EXPECT_EQ(layout.sourceRowBytes(), 5u);  // 36 bits
}

TEST(ImageDecode, EveryBitDepthReachesFullScale) {
  struct Case { int bits; std::vector<uint8_t> bytes; std::vector<uint8_t> expected; };
  const Case cases[] = {
      {1, {0b10100000}, {255, 0, 255}},
      {2, {0b00011011}, {0, 85, 170, 255}},
      {4, {0x0F, 0x80}, {0, 255, 136}},
      {8, {0, 128, 255}, {0, 128, 255}},
      {12, {0x00, 0x0F, 0xFF, 0x80, 0x00}, {0, 255, 128}},  // samples 000 FFF 800
      {16, {0xFF, 0x00, 0x80, 0xFF}, {255, 128}},           // the high byte of each sample
  };
  for (const Case& c : cases) {
    ImageLayout layout = grayLayout(static_cast<int>(c.expected.size()), c.bits);
    EXPECT_EQ(graySamples(layout, {c.bytes}), c.expected) << c.bits << " bits";
  }
}

TEST(ImageDecode, DecodeArrayInverts) {
  ImageLayout layout = grayLayout(2, 8);
  layout.decode = {1, 0};
  EXPECT_EQ(graySamples(layout, {{0, 255}}), (std::vector<uint8_t>{255, 0}));
  layout.decode = {0.25, 0.75};
  EXPECT_EQ(graySamples(layout, {{0, 255}}), (std::vector<uint8_t>{64, 191}));
}

TEST(ImageDecode, RgbFromOneOrThreeSources) {
  ImageLayout layout;
  layout.width = 2;
  layout.height = 1;
  layout.components = 3;
  layout.decode = ImageLayout::defaultDecode(3, 8, false);
  auto interleaved = decodeImage(layout, {{255, 0, 0, 0, 0, 255}}, ImageColorMapping::device(ColorSpaceFamily::DeviceRGB));
  EXPECT_EQ(interleaved.components, 3);
  EXPECT_EQ(interleaved.samples, (std::vector<uint8_t>{255, 0, 0, 0, 0, 255}));
  layout.multipleSources = true;
  auto separate = decodeImage(layout, {{255, 0}, {0, 0}, {0, 255}}, ImageColorMapping::device(ColorSpaceFamily::DeviceRGB));
  EXPECT_EQ(separate.samples, interleaved.samples);
}

TEST(ImageDecode, CmykBecomesRgb) {
  ImageLayout layout;
  layout.width = 1;
  layout.height = 1;
  layout.components = 4;
  layout.decode = ImageLayout::defaultDecode(4, 8, false);
  auto item = decodeImage(layout, {{0, 0, 0, 255}}, ImageColorMapping::device(ColorSpaceFamily::DeviceCMYK));
  EXPECT_EQ(item.components, 3);
  EXPECT_EQ(item.samples, (std::vector<uint8_t>{35, 31, 32}));  // gs's black
}

TEST(ImageDecode, IndexedUsesTheBaseSpaceOfTheTable) {
  const uint8_t table[] = {0, 0, 0, 255, 255, 0};  // black, yellow
  IndexedLookup lookup{ColorSpaceFamily::DeviceRGB, 3, 1, table};
  ImageLayout layout = grayLayout(3, 4);
  layout.decode = ImageLayout::defaultDecode(1, 4, true);
  EXPECT_EQ(layout.decode[1], 15);
  // Indices 1, 0 and 7 (clamped to hival 1).
  auto item = decodeImage(layout, {{0x10, 0x70}}, ImageColorMapping::indexedTable(lookup));
  EXPECT_EQ(item.components, 3);
  EXPECT_EQ(item.samples, (std::vector<uint8_t>{255, 255, 0, 0, 0, 0, 255, 255, 0}));
}

TEST(ImageDecode, MaskPolarity) {
  ImageLayout layout = grayLayout(4, 1);
  EXPECT_EQ(decodeMask(layout, {{0b10100000}}, true).samples, (std::vector<uint8_t>{255, 0, 255, 0}));
  EXPECT_EQ(decodeMask(layout, {{0b10100000}}, false).samples, (std::vector<uint8_t>{0, 255, 0, 255}));
}

TEST(ImageDecode, ConvertedColorsByDistinctKey) {
  ImageLayout layout = grayLayout(4, 8);
  ImageData data = {{10, 200, 10, 30}};
  std::vector<uint64_t> keys = distinctPixelKeys(layout, data, 16);
  EXPECT_EQ(keys, (std::vector<uint64_t>{10, 30, 200}));
  float components[4];
  decodeKey(layout, keys[2], components);
  EXPECT_FLOAT_EQ(components[0], 200 / 255.0f);
  std::vector<Color> colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  auto item = decodeImage(layout, data, ImageColorMapping::converted(keys, colors));
  EXPECT_EQ(item.components, 3);
  EXPECT_EQ(item.samples, (std::vector<uint8_t>{255, 0, 0, 0, 0, 255, 255, 0, 0, 0, 255, 0}));
  EXPECT_TRUE(distinctPixelKeys(layout, data, 2).empty());  // more than the limit
}

TEST(ImageDecode, KeysPackEveryComponent) {
  ImageLayout layout;
  layout.width = 1;
  layout.height = 1;
  layout.components = 2;
  layout.decode = ImageLayout::defaultDecode(2, 8, false);
  EXPECT_EQ(pixelKey(layout, {{0x12, 0x34}}, 0, 0), 0x0034'0012u);
}

TEST(ImageDecode, ImageToDevice) {
  Matrix imageMatrix{2, 0, 0, -2, 0, 2};  // 2x2 samples over the unit square, top row first
  auto m = imageToDevice(imageMatrix, Matrix::scaling(100, 100));
  ASSERT_TRUE(m);
  graphics::Point p = m->apply({2, 0});  // the top-right corner of the image
  EXPECT_DOUBLE_EQ(p.x, 100);
  EXPECT_DOUBLE_EQ(p.y, 100);
  EXPECT_FALSE(imageToDevice(Matrix{0, 0, 0, 0, 0, 0}, Matrix()));
}

}  // namespace
}  // namespace sinew::paint
