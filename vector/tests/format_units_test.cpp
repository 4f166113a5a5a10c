// Unit tests of the pieces the writers share: numbers, encodings, PNG, the atomic file.
#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>

#include "vector/atomic_file.h"
#include "vector/encoding.h"
#include "vector/number_format.h"
#include "vector/png_encoder.h"
#include "vector/tests/readers.h"

namespace sinew::vector {
namespace {

namespace fs = std::filesystem;

TEST(NumberFormat, FixedDecimalsTrimmed) {
  EXPECT_EQ(formatNumber(1.5, 3), "1.5");
  EXPECT_EQ(formatNumber(2.0, 3), "2");
  EXPECT_EQ(formatNumber(0.12345, 3), "0.123");
  EXPECT_EQ(formatNumber(-7.25, 1), "-7.2");  // round half to even, as printf does
  EXPECT_EQ(formatNumber(100, 3), "100");
  EXPECT_EQ(formatNumber(1234.5678, 0), "1235");
}

TEST(NumberFormat, NegativeZeroNaNAndHugeValues) {
  EXPECT_EQ(formatNumber(-0.0001, 3), "0");
  EXPECT_EQ(formatNumber(-0.0, 3), "0");
  EXPECT_EQ(formatNumber(std::nan(""), 3), "0");
  EXPECT_EQ(formatNumber(INFINITY, 3), "1000000000");
  EXPECT_EQ(formatNumber(-1e300, 3), "-1000000000");
}

TEST(Encoding, Base64KnownVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\xfe", 2)), "//4=");
}

TEST(Encoding, Ascii85KnownVectorsAndZeroGroups) {
  std::string out;
  appendAscii85(out, "Man ");
  EXPECT_EQ(out, " 9jqo^~>\n");
  out.clear();
  appendAscii85(out, std::string("\0\0\0\0M", 5));
  EXPECT_EQ(out, " z9`~>\n");
  out.clear();
  appendAscii85(out, "");
  EXPECT_EQ(out, " ~>\n");
}

TEST(Encoding, Ascii85LinesAreShortAndNeverStartWithPercent) {
  std::string bytes;
  for (int i = 0; i < 5000; ++i) bytes += static_cast<char>((i * 7919) & 0xff);
  std::string out;
  appendAscii85(out, bytes);
  size_t lines = 0;
  for (size_t start = 0; start < out.size();) {
    const size_t end = out.find('\n', start);
    ASSERT_NE(end, std::string::npos);
    EXPECT_LE(end - start, 76u);
    EXPECT_EQ(out[start], ' ');
    start = end + 1;
    ++lines;
  }
  EXPECT_GT(lines, 50u);
  EXPECT_EQ(out.substr(out.size() - 3), "~>\n");
}

TEST(Encoding, DeflateRoundTripsThroughZlib) {
  std::string bytes;
  for (int i = 0; i < 100000; ++i) bytes += static_cast<char>(i % 251);
  const std::string packed = deflate(bytes);
  EXPECT_LT(packed.size(), bytes.size() / 10);
  std::string unpacked(bytes.size(), '\0');
  uLongf size = unpacked.size();
  ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(unpacked.data()), &size,
                       reinterpret_cast<const Bytef*>(packed.data()), packed.size()),
            Z_OK);
  EXPECT_EQ(size, bytes.size());
  EXPECT_EQ(unpacked, bytes);
  EXPECT_EQ(deflate(bytes), packed);
}

TEST(Encoding, MaskBitsPackRowsToBytesWithPaintedBitsSet) {
  graphics::ImageItem mask;
  mask.isMask = true;
  mask.width = 10;
  mask.height = 2;
  mask.samples.assign(20, 0);
  mask.samples[0] = 255;
  mask.samples[9] = 200;
  mask.samples[10 + 1] = 127;  // below half: not painted
  mask.samples[10 + 8] = 128;
  const std::string bits = packMaskBits(mask);
  ASSERT_EQ(bits.size(), 4u);
  EXPECT_EQ(uint8_t(bits[0]), 0x80);
  EXPECT_EQ(uint8_t(bits[1]), 0x40);
  EXPECT_EQ(uint8_t(bits[2]), 0x00);
  EXPECT_EQ(uint8_t(bits[3]), 0x80);
}

TEST(PngEncoder, DecodesToTheSamePixels) {
  testing::ScratchDirectory scratch;
  std::string pixels;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) pixels += {char(x * 50), char(y * 100), char(7), char(255 - x * 40)};
  }
  pixels.replace(pixels.size() - 20, 20, pixels.substr(pixels.size() - 40, 20));  // a repeated row
  const std::string png = encodePng(5, 3, PngColor::Rgba, pixels);
  const fs::path file = scratch.file("a.png");
  {
    AtomicFile out;
    ASSERT_FALSE(out.open(file.string()));
    out.write(png);
    ASSERT_FALSE(out.commit());
  }
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // OIIO premultiplies otherwise
  auto input = OIIO::ImageInput::open(file.string(), &config);
  ASSERT_TRUE(input);
  ASSERT_EQ(input->spec().width, 5);
  ASSERT_EQ(input->spec().height, 3);
  ASSERT_EQ(input->spec().nchannels, 4);
  std::string decoded(pixels.size(), '\0');
  // libpng checks every chunk's CRC, so a wrong one fails here.
  ASSERT_TRUE(input->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, decoded.data()));
  EXPECT_EQ(decoded, pixels);
}

TEST(AtomicFile, NothingAppearsUntilCommit) {
  testing::ScratchDirectory scratch;
  const fs::path target = scratch.file("out.bin");
  AtomicFile file;
  ASSERT_FALSE(file.open(target.string()));
  file.write("hello");
  EXPECT_EQ(file.offset(), 5u);
  EXPECT_FALSE(fs::exists(target));
  ASSERT_FALSE(file.commit());
  EXPECT_EQ(testing::readFile(target), "hello");
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch.path()), fs::directory_iterator()), 1);
}

TEST(AtomicFile, AbandoningOrDestroyingLeavesNoFile) {
  testing::ScratchDirectory scratch;
  {
    AtomicFile file;
    ASSERT_FALSE(file.open(scratch.file("a").string()));
    file.write("x");
  }
  AtomicFile file;
  ASSERT_FALSE(file.open(scratch.file("b").string()));
  file.write("x");
  file.abandon();
  EXPECT_TRUE(file.commit().has_value());
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(AtomicFile, KeepsAnExistingFileUntilTheNewOneIsComplete) {
  testing::ScratchDirectory scratch;
  const fs::path target = scratch.file("keep.txt");
  {
    AtomicFile first;
    ASSERT_FALSE(first.open(target.string()));
    first.write("old");
    ASSERT_FALSE(first.commit());
  }
  {
    AtomicFile second;
    ASSERT_FALSE(second.open(target.string()));
    second.write("new but unfinished");
  }
  EXPECT_EQ(testing::readFile(target), "old");
}

TEST(AtomicFile, ReportsAMissingDirectory) {
  testing::ScratchDirectory scratch;
  AtomicFile file;
  const ErrorMessage error = file.open(scratch.file("no/such/dir/out.pdf").string());
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("no/such/dir/out.pdf"), std::string::npos) << *error;
  EXPECT_FALSE(file.isOpen());
}

}  // namespace
}  // namespace sinew::vector
