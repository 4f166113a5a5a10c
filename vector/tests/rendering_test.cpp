// Each format, read back by its real reader at 72 dpi: pixels inside shapes have the fill colour,
// pixels outside are white. Sample points keep a few pixels from every edge, so antialiasing
// does not matter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "vector/tests/readers.h"
#include "vector/tests/test_pages.h"

namespace sinew::vector::testing {
namespace {

using graphics::Color;

constexpr Color kWhite{1, 1, 1};
constexpr Color kBlack{0, 0, 0};

Color gray(int level) { return {level / 255.0f, level / 255.0f, level / 255.0f}; }

::testing::AssertionResult pixelIs(const RgbImage& image, int x, int y, Color expected) {
  const Rgb got = image.at(x, y);
  const int want[3] = {int(std::lround(expected.r * 255)), int(std::lround(expected.g * 255)),
                       int(std::lround(expected.b * 255))};
  const int have[3] = {got.r, got.g, got.b};
  for (int c = 0; c < 3; ++c) {
    if (std::abs(want[c] - have[c]) > 10) {
      return ::testing::AssertionFailure() << "pixel (" << x << "," << y << ") is " << got.r << "," << got.g << ","
                                           << got.b << "; expected " << want[0] << "," << want[1] << "," << want[2];
    }
  }
  return ::testing::AssertionSuccess();
}

class RenderingTest : public ::testing::TestWithParam<VectorFormat> {
 protected:
  RgbImage render(const graphics::Page& page) {
    const VectorFormat format = GetParam();
    const auto file = scratch_.file(std::string("page") + extension(format));
    const ErrorMessage error = writePage(format, page, file);
    EXPECT_FALSE(error.has_value()) << *error;
    std::optional<RgbImage> image = renderWithReader(format, file, 1, pageSizePoints(page));
    EXPECT_TRUE(image.has_value()) << readerProgram(format) << " could not read " << file;
    return image.value_or(RgbImage{});
  }

  void SetUp() override {
    if (!isInstalled(readerProgram(GetParam()))) GTEST_SKIP() << readerProgram(GetParam()) << " is not installed";
  }

  ScratchDirectory scratch_;
};

TEST_P(RenderingTest, PageSizeIsTheDevicePageInPoints) {
  const RgbImage image = render(rectanglesPage());
  EXPECT_EQ(image.width, 100);
  EXPECT_EQ(image.height, 80);
}

TEST_P(RenderingTest, EmptyPageIsWhite) {
  const RgbImage image = render(blankPage(30, 20));
  ASSERT_EQ(image.width, 30);
  ASSERT_EQ(image.height, 20);
  for (int y = 0; y < 20; y += 3) {
    for (int x = 0; x < 30; x += 3) EXPECT_TRUE(pixelIs(image, x, y, kWhite));
  }
}

TEST_P(RenderingTest, Rectangles) {
  const RgbImage image = render(rectanglesPage());
  EXPECT_TRUE(pixelIs(image, 12, 12, kRed));
  EXPECT_TRUE(pixelIs(image, 38, 28, kRed));
  EXPECT_TRUE(pixelIs(image, 70, 55, kBlue));
  EXPECT_TRUE(pixelIs(image, 5, 5, kWhite));
  EXPECT_TRUE(pixelIs(image, 45, 35, kWhite));
  EXPECT_TRUE(pixelIs(image, 95, 75, kWhite));
}

TEST_P(RenderingTest, CurveFollowsTheCircle) {
  const RgbImage image = render(curvePage());
  EXPECT_TRUE(pixelIs(image, 50, 40, kGreen));
  EXPECT_TRUE(pixelIs(image, 50 + 19, 40 + 19, kGreen));  // radius 26.9, inside
  EXPECT_TRUE(pixelIs(image, 50 + 23, 40 + 23, kWhite));  // radius 32.5, outside
  EXPECT_TRUE(pixelIs(image, 50, 40 - 27, kGreen));
  EXPECT_TRUE(pixelIs(image, 50, 40 - 33, kWhite));
}

TEST_P(RenderingTest, EvenOddStarHasAHoleNonzeroDoesNot) {
  const RgbImage image = render(starsPage());
  EXPECT_TRUE(pixelIs(image, 25, 41, kBlue));   // nonzero: centre filled
  EXPECT_TRUE(pixelIs(image, 75, 41, kWhite));  // even-odd: centre empty
  EXPECT_TRUE(pixelIs(image, 25, 22, kBlue));   // a point of each star
  EXPECT_TRUE(pixelIs(image, 75, 22, kBlue));
  EXPECT_TRUE(pixelIs(image, 50, 40, kWhite));
}

TEST_P(RenderingTest, ClipsIntersectAlongTheChainAndEndWithTheirItems) {
  const RgbImage image = render(clippedPage());
  EXPECT_TRUE(pixelIs(image, 40, 20, kRed));    // inside A and B
  EXPECT_TRUE(pixelIs(image, 20, 20, kWhite));  // inside A, outside B
  EXPECT_TRUE(pixelIs(image, 60, 20, kWhite));  // inside B, outside A
  EXPECT_TRUE(pixelIs(image, 20, 60, kGreen));  // inside A
  EXPECT_TRUE(pixelIs(image, 5, 60, kWhite));
  EXPECT_TRUE(pixelIs(image, 80, 20, kBlue));   // unclipped after clipped items
  EXPECT_TRUE(pixelIs(image, 64, 60, kOrange));  // in the even-odd ring
  EXPECT_TRUE(pixelIs(image, 77, 61, kWhite));   // in the ring's hole
  EXPECT_TRUE(pixelIs(image, 57, 44, kWhite));   // filled rectangle, outside the ring
}

TEST_P(RenderingTest, RgbImageCellsLandInPlace) {
  const RgbImage image = render(imagesPage());
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < 4; ++column) {
      EXPECT_TRUE(pixelIs(image, 20 + 10 * column + 5, 30 + 10 * row + 5, imageCellColor(column, row)))
          << "cell " << column << "," << row;
    }
  }
  EXPECT_TRUE(pixelIs(image, 15, 40, kWhite));
  EXPECT_TRUE(pixelIs(image, 35, 55, kWhite));
}

TEST_P(RenderingTest, RotatedGrayImage) {
  const RgbImage image = render(imagesPage());
  EXPECT_TRUE(pixelIs(image, 85, 15, gray(0)));
  EXPECT_TRUE(pixelIs(image, 85, 25, gray(80)));
  EXPECT_TRUE(pixelIs(image, 75, 15, gray(160)));
  EXPECT_TRUE(pixelIs(image, 75, 25, gray(255)));
  EXPECT_TRUE(pixelIs(image, 80, 35, kWhite));
}

TEST_P(RenderingTest, ImageMaskPaintsItsColourWhereSet) {
  const RgbImage image = render(maskPage());
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      const Color expected = (row + column) % 2 == 0 ? kMagenta : kWhite;
      EXPECT_TRUE(pixelIs(image, 30 + 10 * column + 5, 20 + 10 * row + 5, expected)) << "cell " << column << "," << row;
    }
  }
  EXPECT_TRUE(pixelIs(image, 25, 25, kWhite));
}

TEST_P(RenderingTest, ClippedImage) {
  graphics::Page page = imagesPage();
  const graphics::ClipId clip = page.addClip(0, rectangle(0, 0, 40, 80), graphics::FillRule::NonZero);
  std::get<graphics::ImageItem>(page.items[0]).clip = clip;
  const RgbImage image = render(page);
  EXPECT_TRUE(pixelIs(image, 25, 35, imageCellColor(0, 0)));
  EXPECT_TRUE(pixelIs(image, 35, 45, imageCellColor(1, 1)));
  EXPECT_TRUE(pixelIs(image, 45, 35, kWhite));  // cell (2,0) is clipped away
  EXPECT_TRUE(pixelIs(image, 85, 15, kBlack));  // the unclipped gray image still draws
}

TEST_P(RenderingTest, ResolutionScalesDevicePixelsToPoints) {
  // At 144 dpi the 200x160 device page is 100x80 points: everything appears at half size.
  graphics::Page page = blankPage(200, 160, 144);
  addFill(page, rectangle(20, 20, 80, 60), kRed);
  const RgbImage image = render(page);
  EXPECT_EQ(image.width, 100);
  EXPECT_EQ(image.height, 80);
  EXPECT_TRUE(pixelIs(image, 12, 12, kRed));
  EXPECT_TRUE(pixelIs(image, 38, 28, kRed));
  EXPECT_TRUE(pixelIs(image, 45, 35, kWhite));
}

TEST_P(RenderingTest, BadItemsAreSkippedAndTheRestDraws) {
  graphics::Page page = rectanglesPage();
  const double nan = std::nan("");
  addFill(page, rectangle(0, 0, nan, 80), kGreen);
  addFill(page, rectangle(0, 0, INFINITY, 80), kGreen);
  addFill(page, rectangle(0, 0, 100, 80), kGreen, graphics::FillRule::NonZero, 77);  // no such clip
  graphics::Path movesOnly;
  movesOnly.moveTo({1, 1});
  const graphics::ClipId empty = page.addClip(0, movesOnly, graphics::FillRule::NonZero);
  addFill(page, rectangle(0, 0, 100, 80), kGreen, graphics::FillRule::NonZero, empty);
  graphics::ImageItem shortImage;
  shortImage.width = 100;
  shortImage.height = 100;
  shortImage.samples = {1, 2, 3};
  page.items.emplace_back(shortImage);
  graphics::ImageItem singular = std::get<graphics::ImageItem>(maskPage().items[0]);
  singular.imageToDevice = {1, 1, 1, 1, 0, 0};
  page.items.emplace_back(singular);
  // A huge triangle whose far corners are clamped; it must not break the file.
  graphics::Path huge;
  huge.moveTo({95, 5});
  huge.lineTo({1e300, 5});
  huge.lineTo({95, -1e300});
  huge.close();
  addFill(page, huge, kBlue);

  const RgbImage image = render(page);
  EXPECT_TRUE(pixelIs(image, 12, 12, kRed));
  EXPECT_TRUE(pixelIs(image, 70, 55, kBlue));
  EXPECT_TRUE(pixelIs(image, 5, 60, kWhite));
}

INSTANTIATE_TEST_SUITE_P(Formats, RenderingTest,
                         ::testing::Values(VectorFormat::Pdf, VectorFormat::Svg, VectorFormat::Eps),
                         [](const ::testing::TestParamInfo<VectorFormat>& info) {
                           return ::testing::PrintToString(info.param);
                         });

}  // namespace
}  // namespace sinew::vector::testing
