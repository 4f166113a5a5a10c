// The renderer against Ghostscript on the same drawing: a PostScript file for gs, and the
// display list the interpreter would build from it, built here by hand.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "raster/compare.h"
#include "raster/image_output.h"
#include "raster/render.h"
#include "raster/tests/raster_test_util.h"

namespace sinew::raster {
namespace {

namespace fs = std::filesystem;
using graphics::Color;
using graphics::FillItem;
using graphics::FillRule;
using graphics::Matrix;
using graphics::Page;
using graphics::Path;
using graphics::Point;

constexpr int kWidth = 200, kHeight = 150;

const char* kProgram = R"PS(
1 0 0 setrgbcolor 20 20 moveto 180 40 lineto 100 130 lineto closepath fill
0 0 1 setrgbcolor 130 80 moveto 130 102.09 112.09 120 90 120 curveto
  67.91 120 50 102.09 50 80 curveto 50 57.91 67.91 40 90 40 curveto
  112.09 40 130 57.91 130 80 curveto closepath fill
0.2 0.7 0.3 setrgbcolor
  100 145 moveto 123.5 72.6 lineto 61.9 117.4 lineto 138.1 117.4 lineto 76.5 72.6 lineto
  closepath eofill
gsave 10 10 60 30 rectclip 0.9 0.6 0.1 setrgbcolor 0 0 100 100 rectfill grestore
gsave 120 10 translate 60 40 scale
  2 2 8 [2 0 0 -2 0 2] <ff0000 00ff00 0000ff ffffff> false 3 colorimage grestore
showpage
)PS";

// User space (PostScript, y up) to our device space (y down, origin top left) at 72 dpi.
const Matrix kDefaultMatrix{1, 0, 0, -1, 0, kHeight};

Path userPath(const Path& path) { return path.transformed(kDefaultMatrix); }

Page equivalentPage() {
  Page page;
  page.widthPixels = kWidth;
  page.heightPixels = kHeight;
  page.items.push_back(FillItem{userPath(testing::polygonPath({{20, 20}, {180, 40}, {100, 130}})),
                                FillRule::NonZero, Color{1, 0, 0}, 0});
  Path circle;
  circle.moveTo({130, 80});
  circle.cubicTo({130, 102.09}, {112.09, 120}, {90, 120});
  circle.cubicTo({67.91, 120}, {50, 102.09}, {50, 80});
  circle.cubicTo({50, 57.91}, {67.91, 40}, {90, 40});
  circle.cubicTo({112.09, 40}, {130, 57.91}, {130, 80});
  circle.close();
  page.items.push_back(FillItem{userPath(circle), FillRule::NonZero, Color{0, 0, 1}, 0});
  Path star = testing::polygonPath(
      {{100, 145}, {123.5, 72.6}, {61.9, 117.4}, {138.1, 117.4}, {76.5, 72.6}});
  page.items.push_back(FillItem{userPath(star), FillRule::EvenOdd, Color{0.2f, 0.7f, 0.3f}, 0});
  graphics::ClipId clip =
      page.addClip(0, userPath(testing::rectanglePath(10, 10, 70, 40)), FillRule::NonZero);
  page.items.push_back(FillItem{userPath(testing::rectanglePath(0, 0, 100, 100)), FillRule::NonZero,
                                Color{0.9f, 0.6f, 0.1f}, clip});
  graphics::ImageItem image;
  image.width = 2;
  image.height = 2;
  image.components = 3;
  image.samples = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  Matrix userFromImage = *Matrix{2, 0, 0, -2, 0, 2}.inverted();
  Matrix ctm = concat(Matrix{60, 0, 0, 40, 0, 0}, Matrix::translation(120, 10));
  image.imageToDevice = concat(userFromImage, concat(ctm, kDefaultMatrix));
  page.items.push_back(image);
  return page;
}

TEST(Ghostscript, SimplePageMatchesWithinPsnr) {
  if (std::system("gs --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no Ghostscript";
  fs::path directory = fs::temp_directory_path() / ("sinew-gs-" + std::to_string(getpid()));
  fs::create_directories(directory);
  fs::path program = directory / "page.ps", reference = directory / "gs.png";
  std::ofstream(program) << kProgram;
  std::string command = "gs -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=png16m -r72 -g" +
                        std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                        " -dGraphicsAlphaBits=4 -sOutputFile=" + reference.string() + " " +
                        program.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::optional<Image> expected = readImage(reference.string());
  ASSERT_TRUE(expected);

  Image ours = renderPage(equivalentPage());
  double quality = psnr(ours, *expected);
  RecordProperty("psnr", std::to_string(quality));
  if (quality < 28) writeImage(ours, (directory / "ours.png").string(), OutputFormat{});
  EXPECT_GE(quality, 28) << "compare " << reference << " with " << directory / "ours.png";
  // A sample per feature, away from edges.
  auto rgb = [](const Image& image, int x, int y) {
    const uint8_t* p = image.pixel(x, kHeight - 1 - y);
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  for (Point user : {Point{40, 30}, Point{90, 80}, Point{100, 130}, Point{30, 15}, Point{130, 40},
                     Point{170, 20}, Point{5, 5}}) {
    int x = static_cast<int>(user.x), y = static_cast<int>(user.y);
    auto mine = rgb(ours, x, y), theirs = rgb(*expected, x, y);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mine[c], theirs[c], 2) << user.x << "," << user.y;
  }
  if (quality >= 28) fs::remove_all(directory);
}

}  // namespace
}  // namespace sinew::raster
