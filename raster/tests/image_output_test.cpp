#include "raster/image_output.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <memory>
#include <thread>
#include <vector>

#include "raster/compare.h"

namespace sinew::raster {
namespace {

namespace fs = std::filesystem;

class ImageOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("sinew-raster-" + std::to_string(getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string file(const std::string& name) const { return (directory_ / name).string(); }

  fs::path directory_;
};

// A frame big enough that its GIF does not fit the writer's first buffer.
Image animationFrameForFullDisk() {
  Image image;
  image.allocate(320, 240);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<uint8_t>(i * 7);
  for (size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return image;
}

// A 4x3 test card: primaries, grays, and one half-transparent red pixel.
Image testCard() {
  Image image;
  image.allocate(4, 3);
  image.xResolution = 150;
  image.yResolution = 150;
  const uint8_t pixels[12][4] = {{255, 0, 0, 255},     {0, 255, 0, 255}, {0, 0, 255, 255},
                                 {255, 255, 255, 255}, {0, 0, 0, 255},   {128, 128, 128, 255},
                                 {10, 200, 30, 255},   {128, 0, 0, 128}, {40, 40, 40, 255},
                                 {250, 240, 230, 255}, {1, 2, 3, 255},   {77, 88, 99, 255}};
  for (int i = 0; i < 12; ++i) std::copy(pixels[i], pixels[i] + 4, image.pixels.begin() + i * 4);
  return image;
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(OutputFormat, ChosenFromExtension) {
  EXPECT_EQ(formatForPath("a/b.png"), (OutputFormat{FileType::PNG, ChannelLayout::RGB, 8}));
  EXPECT_EQ(formatForPath("x.TIFF")->type, FileType::TIFF);
  EXPECT_EQ(formatForPath("x.tif")->type, FileType::TIFF);
  EXPECT_EQ(formatForPath("x.jpeg")->type, FileType::JPEG);
  EXPECT_EQ(formatForPath("x.JPG")->type, FileType::JPEG);
  EXPECT_EQ(formatForPath("x.exr")->channels, ChannelLayout::RGBA);
  EXPECT_EQ(formatForPath("x.GIF"), (OutputFormat{FileType::GIF, ChannelLayout::RGB, 8}));
  EXPECT_FALSE(formatForPath("x.pdf"));
  EXPECT_FALSE(formatForPath("png"));
}

TEST(OutputFormat, ChosenFromDeviceName) {
  EXPECT_EQ(formatForDevice("png16m"), (OutputFormat{FileType::PNG, ChannelLayout::RGB, 8}));
  EXPECT_EQ(formatForDevice("pngalpha"), (OutputFormat{FileType::PNG, ChannelLayout::RGBA, 8}));
  EXPECT_EQ(formatForDevice("png48"), (OutputFormat{FileType::PNG, ChannelLayout::RGB, 16}));
  EXPECT_EQ(formatForDevice("pnggray")->channels, ChannelLayout::Gray);
  EXPECT_EQ(formatForDevice("png256")->channels, ChannelLayout::RGB);
  EXPECT_EQ(formatForDevice("tiff48nc"), (OutputFormat{FileType::TIFF, ChannelLayout::RGB, 16}));
  EXPECT_EQ(formatForDevice("tiffgray")->channels, ChannelLayout::Gray);
  EXPECT_EQ(formatForDevice("jpeg")->type, FileType::JPEG);
  EXPECT_EQ(formatForDevice("exr")->type, FileType::EXR);
  EXPECT_EQ(formatForDevice("gif")->type, FileType::GIF);
  EXPECT_FALSE(formatForDevice("pdfwrite"));
  EXPECT_FALSE(formatForDevice("x11"));
}

TEST_F(ImageOutputTest, PngRgbRoundTripsAndCompositesAlphaOverWhite) {
  Image card = testCard();
  ASSERT_EQ(writeImage(card, file("card.png"), *formatForPath("card.png")), "");
  std::optional<Image> back = readImage(file("card.png"));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->width, 4);
  EXPECT_EQ(back->height, 3);
  EXPECT_NEAR(back->xResolution, 150, 0.05);  // PNG stores pixels per metre
  for (size_t i = 0; i < card.pixels.size(); i += 4) {
    if (i == 7 * 4) continue;
    for (int c = 0; c < 4; ++c) EXPECT_EQ(back->pixels[i + c], card.pixels[i + c]) << i;
  }
  // Half-transparent red over white.
  const uint8_t* p = back->pixel(3, 1);
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 127);
  EXPECT_EQ(p[3], 255);
  EXPECT_EQ(psnr(*back, card), std::numeric_limits<double>::infinity());
}

TEST_F(ImageOutputTest, PngAlphaKeepsTransparency) {
  Image card = testCard();
  ASSERT_EQ(writeImage(card, file("a.png"), *formatForDevice("pngalpha")), "");
  std::optional<Image> back = readImage(file("a.png"));
  ASSERT_TRUE(back);
  const uint8_t* p = back->pixel(3, 1);
  EXPECT_EQ(p[3], 128);
  EXPECT_NEAR(p[0], 128, 1);
  EXPECT_EQ(p[1], 0);
}

TEST_F(ImageOutputTest, SixteenBitPngAndTiffAndGray) {
  Image16 deep;
  deep.allocate(2, 1);
  deep.pixels = {1000, 2000, 3000, 65535, 65535, 65535, 65535, 65535};
  ASSERT_EQ(writeImage(deep, file("d.png"), *formatForDevice("png48")), "");
  auto input = OIIO::ImageInput::open(file("d.png"));
  ASSERT_TRUE(input);
  EXPECT_EQ(input->spec().format, OIIO::TypeDesc::UINT16);
  EXPECT_EQ(input->spec().nchannels, 3);
  uint16_t samples[6];
  ASSERT_TRUE(input->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT16, samples));
  EXPECT_EQ(samples[0], 1000);
  EXPECT_EQ(samples[2], 3000);
  input->close();

  ASSERT_EQ(writeImage(deep, file("d.tif"), *formatForDevice("tiff48nc")), "");
  auto tiff = OIIO::ImageInput::open(file("d.tif"));
  ASSERT_TRUE(tiff);
  EXPECT_EQ(tiff->spec().format, OIIO::TypeDesc::UINT16);
  ASSERT_TRUE(tiff->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT16, samples));
  EXPECT_EQ(samples[1], 2000);
  tiff->close();

  Image card = testCard();
  ASSERT_EQ(writeImage(card, file("g.png"), *formatForDevice("pnggray")), "");
  auto gray = OIIO::ImageInput::open(file("g.png"));
  ASSERT_TRUE(gray);
  EXPECT_EQ(gray->spec().nchannels, 1);
  uint8_t values[12];
  ASSERT_TRUE(gray->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT8, values));
  EXPECT_EQ(values[0], 77);   // red: 0.30 * 255
  EXPECT_EQ(values[3], 255);  // white
}

TEST_F(ImageOutputTest, ExrIsLinearPremultipliedHalfWithRec709Primaries) {
  Image card = testCard();
  ASSERT_EQ(writeImage(card, file("c.exr"), *formatForPath("c.exr")), "");
  auto input = OIIO::ImageInput::open(file("c.exr"));
  ASSERT_TRUE(input);
  const OIIO::ImageSpec& spec = input->spec();
  EXPECT_EQ(spec.format, OIIO::TypeDesc::HALF);
  EXPECT_EQ(spec.nchannels, 4);
  const OIIO::ParamValue* chroma = spec.find_attribute("chromaticities");
  ASSERT_NE(chroma, nullptr);
  ASSERT_EQ(chroma->type().numelements(), 8);
  EXPECT_FLOAT_EQ(static_cast<const float*>(chroma->data())[0], 0.64f);
  EXPECT_FLOAT_EQ(static_cast<const float*>(chroma->data())[7], 0.3290f);
  std::vector<float> samples(12 * 4);
  ASSERT_TRUE(input->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, samples.data()));
  EXPECT_NEAR(samples[5 * 4], 0.2158f, 1e-3);  // 128/255 encoded is 0.2158 linear
  EXPECT_NEAR(samples[7 * 4], 0.502f, 1e-3);   // full red at alpha 128/255, premultiplied
  EXPECT_NEAR(samples[7 * 4 + 3], 0.502f, 1e-3);
  input->close();
  std::optional<Image> back = readImage(file("c.exr"));
  ASSERT_TRUE(back);
  EXPECT_GT(psnr(*back, card), 45);
}

TEST_F(ImageOutputTest, TiffAndJpeg) {
  Image card = testCard();
  ASSERT_EQ(writeImage(card, file("c.tif"), *formatForDevice("tiff24nc")), "");
  std::optional<Image> tiff = readImage(file("c.tif"));
  ASSERT_TRUE(tiff);
  EXPECT_EQ(psnr(*tiff, card), std::numeric_limits<double>::infinity());
  // JPEG is lossy: compare a smooth gradient, which it keeps well.
  Image gradient;
  gradient.allocate(32, 32);
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      uint8_t* p = gradient.row(y) + x * 4;
      p[0] = static_cast<uint8_t>(x * 8);
      p[1] = static_cast<uint8_t>(y * 8);
      p[2] = 128;
      p[3] = 255;
    }
  }
  ASSERT_EQ(writeImage(gradient, file("c.jpg"), *formatForPath("c.jpg")), "");
  std::optional<Image> jpeg = readImage(file("c.jpg"));
  ASSERT_TRUE(jpeg);
  EXPECT_GT(psnr(*jpeg, gradient), 35);
}

TEST_F(ImageOutputTest, SameImageGivesSameBytes) {
  Image card = testCard();
  const char* names[] = {"r.png", "r.exr", "r.tif", "r.jpg"};
  for (const char* name : names) {
    ASSERT_EQ(writeImage(card, file(std::string("1") + name), *formatForPath(name)), "");
  }
  // Past a second boundary, so a clock time in the file would show.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  for (const char* name : names) {
    ASSERT_EQ(writeImage(card, file(std::string("2") + name), *formatForPath(name)), "");
    std::string first = fileBytes(file(std::string("1") + name));
    EXPECT_FALSE(first.empty());
    EXPECT_EQ(first, fileBytes(file(std::string("2") + name))) << name;
  }
}

TEST_F(ImageOutputTest, FailureLeavesNothingBehind) {
  Image card = testCard();
  EXPECT_NE(writeImage(card, file("missing/dir/x.png"), *formatForPath("x.png")), "");
  // The target is a directory: refused (never replaced), and nothing is left.
  fs::create_directories(directory_ / "taken.png" / "inside");
  EXPECT_NE(writeImage(card, file("taken.png"), *formatForPath("x.png")), "");
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(directory_)) {
    ++entries;
    EXPECT_EQ(entry.path().filename(), "taken.png");
  }
  EXPECT_EQ(entries, 1);
  EXPECT_NE(writeImage(Image{}, file("empty.png"), *formatForPath("x.png")), "");
  EXPECT_FALSE(fs::exists(directory_ / "empty.png"));
}

// A full disk is a message, never exit(): libjpeg's own error handler would end the process
// on a short write, so OpenImageIO writes through sinew's proxy (raster/imageio_module.cpp).
TEST_F(ImageOutputTest, FullDiskIsAnErrorInEveryFormat) {
  Image card = testCard();
  for (const char* name : {"full.png", "full.jpg", "full.tif", "full.exr"}) {
    fs::create_symlink("/dev/full", directory_ / name);
    std::string error = writeImage(card, file(name), *formatForPath(name));
    EXPECT_NE(error.find("No space left on device"), std::string::npos) << name << ": " << error;
    EXPECT_TRUE(fs::is_symlink(directory_ / name)) << name;
  }
  fs::create_symlink("/dev/full", directory_ / "full.gif");
  AnimationWriter writer(file("full.gif"), 12);
  std::string error = writer.addFrame(animationFrameForFullDisk());
  if (error.empty()) error = writer.finish();
  EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
}

// A symlink stays and its target gets the image; a FIFO is written through to its reader.
TEST_F(ImageOutputTest, SymlinkAndFifoAreWrittenThrough) {
  std::ofstream(file("real.png")) << "old";
  fs::create_symlink("real.png", directory_ / "link.png");
  ASSERT_EQ(writeImage(testCard(), file("link.png"), *formatForPath("x.png")), "");
  EXPECT_TRUE(fs::is_symlink(directory_ / "link.png"));
  EXPECT_TRUE(readImage(file("real.png")));
  ASSERT_EQ(::mkfifo(file("pipe.jpg").c_str(), 0600), 0);
  std::thread reader([&] {
    std::ifstream in(file("pipe.jpg"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(file("from-pipe.jpg"), std::ios::binary) << bytes;
  });
  EXPECT_EQ(writeImage(testCard(), file("pipe.jpg"), *formatForPath("x.jpg")), "");
  reader.join();
  EXPECT_TRUE(fs::is_fifo(directory_ / "pipe.jpg"));
  EXPECT_TRUE(readImage(file("from-pipe.jpg")));
}

TEST_F(ImageOutputTest, ExistingFileIsReplacedWhole) {
  std::ofstream(file("old.png")) << "not a png";
  ASSERT_EQ(writeImage(testCard(), file("old.png"), *formatForPath("old.png")), "");
  EXPECT_TRUE(readImage(file("old.png")));
}

// A frame of an animation: a gradient background with a square that moves with `frame`.
Image animationFrame(int frame, int width = 64, int height = 48) {
  Image image;
  image.allocate(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint8_t* p = image.row(y) + x * 4;
      const bool square = x >= 8 + frame * 6 && x < 24 + frame * 6 && y >= 10 && y < 30;
      p[0] = square ? 200 : static_cast<uint8_t>(x * 4);
      p[1] = square ? 30 : static_cast<uint8_t>(y * 5);
      p[2] = square ? 40 : 160;
      p[3] = 255;
    }
  }
  return image;
}

// Every frame of a GIF, read in order through OpenImageIO (reading a frame out of order does
// not compose it over the ones before in OpenImageIO 2.4), with the file's frame rate.
struct GifFrames {
  std::vector<Image> frames;
  float framesPerSecond = 0;
};
GifFrames readGif(const std::string& path) {
  GifFrames result;
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path);
  if (!input) return result;
  result.framesPerSecond = input->spec().get_float_attribute("FramesPerSecond", 0.0f);
  for (int n = 0; input->seek_subimage(n, 0); ++n) {
    const OIIO::ImageSpec& spec = input->spec();
    std::vector<uint8_t> samples(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
    if (!input->read_image(n, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, samples.data())) break;
    Image frame;
    frame.allocate(spec.width, spec.height);
    for (size_t i = 0; i < static_cast<size_t>(spec.width) * spec.height; ++i) {
      for (int c = 0; c < 3; ++c) frame.pixels[i * 4 + c] = samples[i * spec.nchannels + c];
      frame.pixels[i * 4 + 3] = 255;
    }
    result.frames.push_back(std::move(frame));
  }
  return result;
}

TEST(AnimationWriter, DelayIsTheNearestWholeCentisecond) {
  EXPECT_EQ(AnimationWriter::delayCentiseconds(12), 8);
  EXPECT_EQ(AnimationWriter::delayCentiseconds(1), 100);
  EXPECT_EQ(AnimationWriter::delayCentiseconds(25), 4);
  EXPECT_EQ(AnimationWriter::delayCentiseconds(30), 3);
  EXPECT_EQ(AnimationWriter::delayCentiseconds(50), 2);
}

TEST_F(ImageOutputTest, GifHoldsEveryFrameAtItsRate) {
  AnimationWriter writer(file("a.gif"), 12);
  for (int frame = 0; frame < 5; ++frame) ASSERT_EQ(writer.addFrame(animationFrame(frame)), "");
  EXPECT_FALSE(fs::exists(directory_ / "a.gif"));  // only once finished
  ASSERT_EQ(writer.finish(), "");
  GifFrames back = readGif(file("a.gif"));
  ASSERT_EQ(back.frames.size(), 5u);
  EXPECT_FLOAT_EQ(back.framesPerSecond, 12.5f);  // 8/100 s a frame
  for (int frame = 0; frame < 5; ++frame) {
    EXPECT_EQ(back.frames[frame].width, 64);
    EXPECT_EQ(back.frames[frame].height, 48);
    EXPECT_GT(psnr(back.frames[frame], animationFrame(frame)), 30) << frame;
  }
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(directory_)) ++entries;
  EXPECT_EQ(entries, 1);  // no temporary file left
}

TEST_F(ImageOutputTest, GifOfTheSameFramesIsTheSameBytes) {
  for (const char* name : {"1.gif", "2.gif"}) {
    AnimationWriter writer(file(name), 25);
    for (int frame = 0; frame < 3; ++frame) ASSERT_EQ(writer.addFrame(animationFrame(frame)), "");
    ASSERT_EQ(writer.finish(), "");
  }
  EXPECT_FALSE(fileBytes(file("1.gif")).empty());
  EXPECT_EQ(fileBytes(file("1.gif")), fileBytes(file("2.gif")));
  EXPECT_FLOAT_EQ(readGif(file("1.gif")).framesPerSecond, 25.0f);
}

TEST_F(ImageOutputTest, GifFrameOfAnotherSizeIsPaddedOrCropped) {
  AnimationWriter writer(file("s.gif"), 12);
  ASSERT_EQ(writer.addFrame(animationFrame(0)), "");
  ASSERT_EQ(writer.addFrame(animationFrame(1, 32, 60)), "");
  ASSERT_EQ(writer.finish(), "");
  GifFrames back = readGif(file("s.gif"));
  ASSERT_EQ(back.frames.size(), 2u);
  const Image& second = back.frames[1];
  EXPECT_EQ(second.width, 64);
  EXPECT_EQ(second.height, 48);
  const uint8_t* outside = second.pixel(50, 20);  // right of the 32-wide frame: white
  EXPECT_GT(outside[0] + outside[1] + outside[2], 3 * 245);
  const uint8_t* square = second.pixel(20, 20);   // inside the square
  EXPECT_NEAR(square[0], 200, 16);
  EXPECT_NEAR(square[1], 30, 16);
}

TEST_F(ImageOutputTest, GifFailureOrNoFrameLeavesNothingBehind) {
  {
    AnimationWriter none(file("none.gif"), 12);
    EXPECT_EQ(none.finish(), "");
  }
  {
    AnimationWriter missing(file("missing/dir/x.gif"), 12);
    EXPECT_NE(missing.addFrame(animationFrame(0)), "");
    EXPECT_NE(missing.addFrame(animationFrame(1)), "");
    EXPECT_NE(missing.finish(), "");
  }
  {
    fs::create_directories(directory_ / "taken.gif" / "inside");
    AnimationWriter taken(file("taken.gif"), 12);
    // A directory is not replaced: refused when the first frame opens it.
    EXPECT_NE(taken.addFrame(animationFrame(0)).find("Is a directory"), std::string::npos);
    EXPECT_NE(taken.finish(), "");
  }
  {
    AnimationWriter abandoned(file("abandoned.gif"), 12);
    ASSERT_EQ(abandoned.addFrame(animationFrame(0)), "");
  }  // destroyed unfinished
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(directory_)) {
    ++entries;
    EXPECT_EQ(entry.path().filename(), "taken.gif");
  }
  EXPECT_EQ(entries, 1);
}

TEST(Compare, PsnrOfKnownDifferences) {
  Image a = testCard(), b = testCard();
  EXPECT_EQ(psnr(a, b), std::numeric_limits<double>::infinity());
  b.pixels[0] = 245;  // one channel of 36 off by 10: MSE 100/36
  EXPECT_NEAR(psnr(a, b), 10 * std::log10(255.0 * 255 * 36 / 100), 1e-9);
  Image smaller;
  smaller.allocate(2, 2);
  EXPECT_EQ(psnr(a, smaller), 0);
}

TEST(Compare, ReadingAMissingOrBrokenFileFails) {
  EXPECT_FALSE(readImage("/nonexistent/file.png"));
  std::string path =
      (fs::temp_directory_path() / ("sinew-broken-" + std::to_string(getpid()) + ".png")).string();
  std::ofstream(path) << "garbage";
  EXPECT_FALSE(readImage(path));
  fs::remove(path);
}

}  // namespace
}  // namespace sinew::raster
