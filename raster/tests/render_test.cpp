#include "raster/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raster/tests/raster_test_util.h"

namespace sinew::raster {
namespace {

using graphics::Color;
using graphics::FillItem;
using graphics::FillRule;
using graphics::ImageItem;
using graphics::Matrix;
using graphics::Page;
using testing::polygonPath;
using testing::rectanglePath;

using Rgba = std::array<int, 4>;

Rgba pixel(const Image& image, int x, int y) {
  const uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

Page blankPage(int width, int height) {
  Page page;
  page.widthPixels = width;
  page.heightPixels = height;
  return page;
}

const Rgba kWhite{255, 255, 255, 255};
const Rgba kBlack{0, 0, 0, 255};
const Rgba kRed{255, 0, 0, 255};
const Rgba kBlue{0, 0, 255, 255};

TEST(Render, BackgroundIsWhiteOrTransparent) {
  Page page = blankPage(3, 2);
  Image white = renderPage(page);
  ASSERT_EQ(white.width, 3);
  ASSERT_EQ(white.height, 2);
  EXPECT_EQ(pixel(white, 2, 1), kWhite);
  RenderOptions options;
  options.transparentBackground = true;
  EXPECT_EQ(pixel(renderPage(page, options), 2, 1), (Rgba{0, 0, 0, 0}));
}

TEST(Render, FillPaintsItsPixelsOnly) {
  Page page = blankPage(6, 6);
  page.items.push_back(FillItem{rectanglePath(1, 2, 3, 4), FillRule::NonZero, Color{}, 0});
  Image image = renderPage(page);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 6; ++x) {
      bool inside = x >= 1 && x < 3 && y >= 2 && y < 4;
      EXPECT_EQ(pixel(image, x, y), inside ? kBlack : kWhite) << x << "," << y;
    }
  }
}

TEST(Render, LaterItemsPaintOverEarlierOnes) {
  Page page = blankPage(4, 1);
  page.items.push_back(FillItem{rectanglePath(0, 0, 3, 1), FillRule::NonZero, Color{1, 0, 0}, 0});
  page.items.push_back(FillItem{rectanglePath(1, 0, 4, 1), FillRule::NonZero, Color{0, 0, 1}, 0});
  Image image = renderPage(page);
  EXPECT_EQ(pixel(image, 0, 0), kRed);
  EXPECT_EQ(pixel(image, 1, 0), kBlue);
  EXPECT_EQ(pixel(image, 3, 0), kBlue);
}

TEST(Render, EdgesBlendInEncodedOrLinearValues) {
  Page page = blankPage(2, 1);
  page.items.push_back(FillItem{rectanglePath(0, 0, 1.5, 1), FillRule::NonZero, Color{}, 0});
  Image encoded = renderPage(page);
  EXPECT_EQ(pixel(encoded, 1, 0), (Rgba{127, 127, 127, 255}));  // coverage 128/255
  RenderOptions linear;
  linear.blend = RenderOptions::Blend::Linear;
  // Half of white in linear light is about 0.5, sRGB-encoded 0.734.
  EXPECT_EQ(pixel(renderPage(page, linear), 1, 0), (Rgba{187, 187, 187, 255}));
  RenderOptions aliased;
  aliased.antialias = false;
  EXPECT_EQ(pixel(renderPage(page, aliased), 1, 0), kBlack);
}

// pdftops paints a radial gradient as hundreds of rings a fraction of a pixel wide: composited
// one over the other, the white page showed through every shared edge (25 dB against gs).
TEST(Render, GradientBandsShareTheirEdgesWithoutShowingTheBackground) {
  auto twoBands = [](graphics::GradientBand first, graphics::GradientBand next) {
    Page page = blankPage(3, 1);
    page.items.push_back(FillItem{rectanglePath(0, 0, 1.5, 1), FillRule::NonZero, Color{1, 0, 0}, 0});
    page.items.push_back(FillItem{rectanglePath(1.5, 0, 3, 1), FillRule::NonZero, Color{0, 0, 1}, 0});
    std::get<FillItem>(page.items[0]).gradientBand = first;
    std::get<FillItem>(page.items[1]).gradientBand = next;
    return pixel(renderPage(page), 1, 0);
  };
  using graphics::GradientBand;
  // Half red, half blue; plain source-over leaves a quarter of the white.
  EXPECT_EQ(twoBands(GradientBand::First, GradientBand::Next), (Rgba{127, 0, 128, 255}));
  EXPECT_EQ(twoBands(GradientBand::None, GradientBand::None), (Rgba{127, 63, 191, 255}));
  // Bands with no first band (a display list made by hand) are painted as plain fills.
  EXPECT_EQ(twoBands(GradientBand::Next, GradientBand::Next), (Rgba{127, 63, 191, 255}));
}

TEST(Render, GradientBandsUnderAClipLetTheClipsEdgeShowTheBackground) {
  Page page = blankPage(3, 1);
  graphics::ClipId clip = page.addClip(0, rectanglePath(0, 0, 2.5, 1), FillRule::NonZero);
  page.items.push_back(FillItem{rectanglePath(0, 0, 2.25, 1), FillRule::NonZero, Color{1, 0, 0}, clip});
  page.items.push_back(FillItem{rectanglePath(2.25, 0, 3, 1), FillRule::NonZero, Color{0, 0, 1}, clip});
  std::get<FillItem>(page.items[0]).gradientBand = graphics::GradientBand::First;
  std::get<FillItem>(page.items[1]).gradientBand = graphics::GradientBand::Next;
  // Each band's coverage times the clip's: an eighth red, three eighths blue, and the half of the
  // white page beyond the clip.
  EXPECT_EQ(pixel(renderPage(page), 2, 0), (Rgba{159, 127, 223, 255}));
}

TEST(Render, AGradientsFirstBandForgetsTheLastGradient) {
  Page page = blankPage(2, 1);
  for (Color color : {Color{1, 0, 0}, Color{0, 0, 1}}) {  // two gradients of one band and a half
    page.items.push_back(FillItem{rectanglePath(0, 0, 1.5, 1), FillRule::NonZero, color, 0});
    page.items.push_back(FillItem{rectanglePath(1.5, 0, 2, 1), FillRule::NonZero, color, 0});
    std::get<FillItem>(page.items[page.items.size() - 2]).gradientBand = graphics::GradientBand::First;
    std::get<FillItem>(page.items.back()).gradientBand = graphics::GradientBand::Next;
  }
  EXPECT_EQ(pixel(renderPage(page), 1, 0), kBlue);
  // Without a first band, the second gradient's bands are painted over the first's as its own.
  std::get<FillItem>(page.items[2]).gradientBand = graphics::GradientBand::Next;
  EXPECT_EQ(pixel(renderPage(page), 1, 0), (Rgba{63, 0, 192, 255}));
}

TEST(Render, TransparentBackgroundKeepsCoverageAsAlpha) {
  Page page = blankPage(2, 1);
  page.items.push_back(FillItem{rectanglePath(0, 0, 1.5, 1), FillRule::NonZero, Color{1, 0, 0}, 0});
  RenderOptions options;
  options.transparentBackground = true;
  Image image = renderPage(page, options);
  EXPECT_EQ(pixel(image, 0, 0), kRed);
  EXPECT_EQ(pixel(image, 1, 0), (Rgba{128, 0, 0, 128}));  // premultiplied
  options.blend = RenderOptions::Blend::Linear;
  EXPECT_EQ(pixel(renderPage(page, options), 1, 0), (Rgba{128, 0, 0, 128}));
}

TEST(Render, ClipRestrictsFill) {
  Page page = blankPage(8, 8);
  graphics::ClipId outer = page.addClip(0, rectanglePath(2, 2, 6, 6), FillRule::NonZero);
  graphics::ClipId inner = page.addClip(outer, rectanglePath(4, 0, 8, 8), FillRule::NonZero);
  page.items.push_back(
      FillItem{rectanglePath(0, 0, 8, 8), FillRule::NonZero, Color{1, 0, 0}, outer});
  page.items.push_back(
      FillItem{rectanglePath(0, 0, 8, 8), FillRule::NonZero, Color{0, 0, 1}, inner});
  Image image = renderPage(page);
  EXPECT_EQ(pixel(image, 1, 1), kWhite);
  EXPECT_EQ(pixel(image, 2, 2), kRed);
  EXPECT_EQ(pixel(image, 3, 5), kRed);
  EXPECT_EQ(pixel(image, 4, 2), kBlue);
  EXPECT_EQ(pixel(image, 5, 5), kBlue);
  EXPECT_EQ(pixel(image, 6, 5), kWhite);
  EXPECT_EQ(pixel(image, 7, 7), kWhite);
}

TEST(Render, EvenOddClipHasAHole) {
  Page page = blankPage(10, 10);
  graphics::Path ring = rectanglePath(0, 0, 10, 10);
  ring.append(rectanglePath(3, 3, 7, 7));
  graphics::ClipId clip = page.addClip(0, ring, FillRule::EvenOdd);
  page.items.push_back(FillItem{rectanglePath(0, 0, 10, 10), FillRule::NonZero, Color{}, clip});
  Image image = renderPage(page);
  EXPECT_EQ(pixel(image, 1, 1), kBlack);
  EXPECT_EQ(pixel(image, 5, 5), kWhite);
}

TEST(Render, AntialiasedClipScalesCoverage) {
  Page page = blankPage(4, 1);
  graphics::ClipId clip = page.addClip(0, rectanglePath(0, 0, 1.5, 1), FillRule::NonZero);
  page.items.push_back(FillItem{rectanglePath(0, 0, 4, 1), FillRule::NonZero, Color{}, clip});
  Image image = renderPage(page);
  EXPECT_EQ(pixel(image, 0, 0), kBlack);
  EXPECT_EQ(pixel(image, 1, 0), (Rgba{127, 127, 127, 255}));
  EXPECT_EQ(pixel(image, 2, 0), kWhite);
}

TEST(Render, SharedClipServesItemsAnywhereInIt) {
  Page page = blankPage(20, 20);
  graphics::ClipId clip =
      page.addClip(0, polygonPath({{0, 0}, {20, 0}, {0, 20}}), FillRule::NonZero);
  // The first item asks for a small corner of the mask, the second for more of it.
  page.items.push_back(
      FillItem{rectanglePath(1, 1, 3, 3), FillRule::NonZero, Color{1, 0, 0}, clip});
  page.items.push_back(
      FillItem{rectanglePath(0, 0, 20, 20), FillRule::NonZero, Color{0, 0, 1}, clip});
  page.items.push_back(
      FillItem{rectanglePath(4, 4, 6, 6), FillRule::NonZero, Color{1, 0, 0}, clip});
  Image image = renderPage(page);
  EXPECT_EQ(pixel(image, 1, 1), kBlue);
  EXPECT_EQ(pixel(image, 5, 5), kRed);
  EXPECT_EQ(pixel(image, 12, 2), kBlue);
  EXPECT_EQ(pixel(image, 2, 16), kBlue);
  EXPECT_EQ(pixel(image, 15, 15), kWhite);
}

TEST(Render, DeepClipChainsAndManyClips) {
  Page page = blankPage(300, 300);
  graphics::ClipId clip = 0;
  for (int i = 0; i < 1000; ++i) {
    clip = page.addClip(clip, rectanglePath(i * 0.03, 0, 300, 300), FillRule::NonZero);
  }
  page.items.push_back(FillItem{rectanglePath(0, 0, 300, 300), FillRule::NonZero, Color{}, clip});
  // Each of these small items has a page-sized clip of its own.
  for (int i = 0; i < 3000; ++i) {
    graphics::ClipId own = page.addClip(0, rectanglePath(0, 0, 300, 300), FillRule::NonZero);
    double x = i % 290, y = 150 + (i / 290) * 10;
    page.items.push_back(
        FillItem{rectanglePath(x, y, x + 3, y + 3), FillRule::NonZero, Color{1, 0, 0}, own});
  }
  Image image = renderPage(page);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(pixel(image, 0, 0), kWhite);  // clipped away by x >= 29.97
  EXPECT_EQ(pixel(image, 100, 100), kBlack);
  EXPECT_EQ(pixel(image, 1, 151), kRed);
}

ImageItem twoSampleImage() {
  ImageItem image;
  image.width = 2;
  image.height = 1;
  image.components = 3;
  image.samples = {255, 0, 0, 0, 0, 255};  // red, blue
  return image;
}

TEST(Render, ImageSamplesCoverTheirSquares) {
  Page page = blankPage(6, 3);
  ImageItem image = twoSampleImage();
  image.imageToDevice = Matrix{2, 0, 0, 2, 1, 0};  // 2 px per sample, from x = 1
  page.items.push_back(image);
  Image out = renderPage(page);
  EXPECT_EQ(pixel(out, 0, 0), kWhite);
  EXPECT_EQ(pixel(out, 1, 0), kRed);
  EXPECT_EQ(pixel(out, 2, 1), kRed);
  EXPECT_EQ(pixel(out, 3, 1), kBlue);
  EXPECT_EQ(pixel(out, 4, 0), kBlue);
  EXPECT_EQ(pixel(out, 5, 0), kWhite);
  EXPECT_EQ(pixel(out, 2, 2), kWhite);
}

TEST(Render, RotatedImageDrawsTheRightPixels) {
  // (u, v) -> (4 - 2v, 2u): the image's x axis runs down the page, its y axis to the left.
  Page page = blankPage(6, 6);
  ImageItem image = twoSampleImage();
  image.imageToDevice = Matrix{0, 2, -2, 0, 4, 0};
  page.items.push_back(image);
  Image out = renderPage(page);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 6; ++x) {
      Rgba expected = x >= 2 && x < 4 && y < 2 ? kRed : x >= 2 && x < 4 && y < 4 ? kBlue : kWhite;
      EXPECT_EQ(pixel(out, x, y), expected) << x << "," << y;
    }
  }
}

TEST(Render, GrayImageAndInterpolation) {
  Page page = blankPage(4, 1);
  ImageItem image;
  image.width = 2;
  image.height = 1;
  image.components = 1;
  image.samples = {0, 255};
  image.imageToDevice = Matrix{2, 0, 0, 1, 0, 0};
  image.interpolate = true;
  page.items.push_back(image);
  Image out = renderPage(page);
  // Sample centres at x = 1 and x = 3; pixel centres 0.5 .. 3.5 clamp at the ends.
  EXPECT_EQ(pixel(out, 0, 0), kBlack);
  EXPECT_EQ(pixel(out, 1, 0), (Rgba{64, 64, 64, 255}));
  EXPECT_EQ(pixel(out, 2, 0), (Rgba{191, 191, 191, 255}));
  EXPECT_EQ(pixel(out, 3, 0), kWhite);
}

TEST(Render, ImageMaskPaintsColourWhereSamplesAreSet) {
  Page page = blankPage(3, 1);
  ImageItem mask;
  mask.width = 3;
  mask.height = 1;
  mask.components = 1;
  mask.samples = {255, 0, 255};
  mask.isMask = true;
  mask.color = Color{0, 0, 1};
  page.items.push_back(mask);
  Image out = renderPage(page);
  EXPECT_EQ(pixel(out, 0, 0), kBlue);
  EXPECT_EQ(pixel(out, 1, 0), kWhite);
  EXPECT_EQ(pixel(out, 2, 0), kBlue);
}

TEST(Render, BadInputIsSkippedNotFatal) {
  EXPECT_TRUE(renderPage(blankPage(0, 10)).empty());
  EXPECT_TRUE(renderPage(blankPage(-5, 10)).empty());
  EXPECT_TRUE(renderPage(blankPage(1 << 19, 1)).empty());
  EXPECT_TRUE(renderPage(blankPage(1 << 17, 1 << 17)).empty());

  Page page = blankPage(4, 4);
  page.items.push_back(FillItem{rectanglePath(0, 0, 4, 4), FillRule::NonZero, Color{}, 99});
  page.items.push_back(FillItem{rectanglePath(0, 0, NAN, 4), FillRule::NonZero, Color{}, 0});
  page.items.push_back(
      FillItem{rectanglePath(0, 0, 4, 4), FillRule::NonZero, Color{NAN, 2, -1}, 0});
  ImageItem shortSamples = twoSampleImage();
  shortSamples.samples.resize(3);
  page.items.push_back(shortSamples);
  ImageItem singular = twoSampleImage();
  singular.imageToDevice = Matrix{0, 0, 0, 0, 0, 0};
  page.items.push_back(singular);
  ImageItem notFinite = twoSampleImage();
  notFinite.imageToDevice = Matrix{INFINITY, 0, 0, 1, 0, 0};
  page.items.push_back(notFinite);
  Image out = renderPage(page);
  ASSERT_FALSE(out.empty());
  // Only the third fill painted: NaN red became 0, green clamped to 1, blue to 0.
  EXPECT_EQ(pixel(out, 0, 0), (Rgba{0, 255, 0, 255}));
}

TEST(Render, RandomGarbageGeometryNeverBreaks) {
  std::mt19937 random(7);
  const double specials[] = {NAN, INFINITY, -INFINITY, 1e300, -1e300, 1e18, -1e18, 0, 0.5, 3e38};
  std::uniform_int_distribution<int> pick(0, 9);
  std::uniform_real_distribution<double> near(-20, 80);
  auto coordinate = [&] { return pick(random) < 3 ? specials[pick(random)] : near(random); };
  Page page = blankPage(64, 48);
  for (int i = 0; i < 300; ++i) {
    graphics::Path path;
    path.moveTo({coordinate(), coordinate()});
    for (int k = 0; k < 6; ++k) {
      if (k % 2) {
        path.cubicTo({coordinate(), coordinate()}, {coordinate(), coordinate()},
                     {coordinate(), coordinate()});
      } else {
        path.lineTo({coordinate(), coordinate()});
      }
    }
    graphics::ClipId clip = i % 5 == 0 ? page.addClip(0, path, FillRule::EvenOdd) : 0;
    page.items.push_back(FillItem{path, FillRule::NonZero, Color{0.5f, 0.5f, 0.5f}, clip});
    if (i % 10 == 0) {
      ImageItem& image =
          std::get<ImageItem>(page.items.emplace_back(std::in_place_type<ImageItem>));
      image.width = 3;
      image.height = 2;
      image.components = 1;
      image.samples = {0, 50, 100, 150, 200, 250};
      image.imageToDevice = Matrix{coordinate(), coordinate(), coordinate(),
                                   coordinate(), coordinate(), coordinate()};
      image.interpolate = i % 20 == 0;
      image.clip = clip;
    }
  }
  RenderOptions options;
  options.bandHeight = 5;
  Image image = renderPage(page, options);
  ASSERT_FALSE(image.empty());
  options.bandHeight = 0;
  options.threads = 1;
  EXPECT_EQ(renderPage(page, options).pixels, image.pixels);
}

TEST(Render, ResolutionIsCarriedToTheImage) {
  Page page = blankPage(2, 2);
  page.xResolution = 300;
  page.yResolution = 150;
  Image out = renderPage(page);
  EXPECT_EQ(out.xResolution, 300);
  EXPECT_EQ(out.yResolution, 150);
}

// A page with a bit of everything: overlapping translucent-edged shapes, clips, images.
Page busyPage() {
  Page page = blankPage(173, 131);
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> coordinate(-30, 200);
  std::uniform_real_distribution<float> unit(0, 1);
  graphics::ClipId circleish = page.addClip(
      0, polygonPath({{20, 10}, {160, 30}, {150, 120}, {40, 125}, {5, 60}}), FillRule::NonZero);
  graphics::ClipId nested =
      page.addClip(circleish, rectanglePath(30.5, 0, 140.25, 97.3), FillRule::EvenOdd);
  graphics::ClipId clips[] = {0, circleish, nested};
  for (int i = 0; i < 60; ++i) {
    std::vector<graphics::Point> points;
    for (int k = 0; k < 5; ++k) points.push_back({coordinate(random), coordinate(random)});
    graphics::Path path = polygonPath(points);
    path.moveTo({coordinate(random), coordinate(random)});
    path.cubicTo({coordinate(random), coordinate(random)}, {coordinate(random), coordinate(random)},
                 {coordinate(random), coordinate(random)});
    path.close();
    page.items.push_back(FillItem{path, i % 2 ? FillRule::EvenOdd : FillRule::NonZero,
                                  Color{unit(random), unit(random), unit(random)}, clips[i % 3]});
    if (i % 10 >= 2 && i % 10 <= 6) {  // runs of gradient bands, some not reaching every band
      std::get<FillItem>(page.items.back()).gradientBand =
          i % 10 == 2 ? graphics::GradientBand::First : graphics::GradientBand::Next;
    }
    if (i % 15 == 7) {
      // Built in place: copying a fresh ImageItem into the variant trips a false
      // -Wmaybe-uninitialized in g++ 12 under the sanitizers.
      ImageItem& image =
          std::get<ImageItem>(page.items.emplace_back(std::in_place_type<ImageItem>));
      image.width = 5;
      image.height = 4;
      image.components = 3;
      for (int s = 0; s < 60; ++s) image.samples.push_back(static_cast<uint8_t>(random()));
      image.imageToDevice = Matrix{30, 11, -9, 25, coordinate(random), coordinate(random)};
      image.interpolate = i % 2;
      image.clip = clips[(i + 1) % 3];
    }
  }
  return page;
}

TEST(Render, OutputIsIdenticalForAnyThreadCountAndBandHeight) {
  Page page = busyPage();
  for (auto blend : {RenderOptions::Blend::Encoded, RenderOptions::Blend::Linear}) {
    RenderOptions reference;
    reference.threads = 1;
    reference.bandHeight = 0;
    reference.blend = blend;
    Image expected = renderPage(page, reference);
    Image16 expected16 = renderPage16(page, reference);
    ASSERT_FALSE(expected.empty());
    for (int threads : {1, 2, 4}) {
      for (int bandHeight : {0, 16, 64, 7}) {
        RenderOptions options = reference;
        options.threads = threads;
        options.bandHeight = bandHeight;
        EXPECT_EQ(renderPage(page, options).pixels, expected.pixels)
            << threads << " threads, bands of " << bandHeight;
        EXPECT_EQ(renderPage16(page, options).pixels, expected16.pixels)
            << threads << " threads, bands of " << bandHeight;
      }
    }
  }
}

TEST(Render, SixteenBitAgreesWithEightBit) {
  Page page = busyPage();
  Image image = renderPage(page);
  Image16 image16 = renderPage16(page);
  ASSERT_EQ(image.pixels.size(), image16.pixels.size());
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    ASSERT_EQ(image.pixels[i], (image16.pixels[i] * 255 + 32767) / 65535) << i;
  }
}

TEST(Render, ManySmallPathsOnALargePage) {
  Page page = blankPage(1920, 1080);
  for (int i = 0; i < 20000; ++i) {
    double x = (i * 37) % 1900, y = (i * 53) % 1060;
    page.items.push_back(FillItem{polygonPath({{x, y}, {x + 9.5, y + 2}, {x + 4, y + 8.25}}),
                                  FillRule::NonZero, Color{0.2f, 0.4f, 0.6f}, 0});
  }
  Image image = renderPage(page);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(pixel(image, 1919, 1079), kWhite);
  EXPECT_EQ(pixel(image, 4, 1), (Rgba{51, 102, 153, 255}));
}

}  // namespace
}  // namespace sinew::raster

namespace sinew::raster {
namespace {

TEST(RenderBudgets, APassedDeadlineStopsTheRenderer) {
  Page page = blankPage(64, 64);
  page.items.push_back(FillItem{rectanglePath(0, 0, 64, 64), FillRule::NonZero, Color{}, 0});
  RenderOptions options;
  options.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  int bands = 0;
  EXPECT_FALSE(renderBands(page, options, [&](const Image&, int) { return ++bands, true; }));
  EXPECT_EQ(bands, 0);
  EXPECT_EQ(renderPage(page, options).width, 0);
  options.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  EXPECT_EQ(renderPage(page, options).width, 64);
}

TEST(RenderBudgets, WorkingSetCountsBandsCellsAndTheWholeImage) {
  Page page = blankPage(4000, 3000);
  RenderOptions options;
  options.threads = 2;
  size_t bands = renderWorkingSetBytes(page, options);
  EXPECT_GE(bands, 2 * kChunkCells * sizeof(int64_t));  // each thread's cells
  EXPECT_LT(bands, size_t{64} << 20);                     // a few bands, never the page
  EXPECT_EQ(renderWorkingSetBytes(page, options, 4), bands + size_t{4000} * 3000 * 4);
  page.clips.push_back({});  // a clip: its masks are counted too
  EXPECT_GT(renderWorkingSetBytes(page, options), bands);
}

}  // namespace
}  // namespace sinew::raster
