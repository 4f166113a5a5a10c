// String widths against Ghostscript 10 with the same URW fonts, when gs is installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "fonts/encodings.h"
#include "fonts/font_file.h"
#include "fonts/font_map.h"

namespace sinew::fonts {
namespace {

std::optional<double> ghostscriptNumber(const std::string& program) {
  std::string command = "echo '" + program + "' | gs -q -dNODISPLAY -dBATCH -dSAFER - 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return std::nullopt;
  double value = 0;
  if (std::fscanf(pipe.get(), "%lf", &value) != 1) return std::nullopt;
  return value;
}

// The sum of the widths of `text`'s glyphs through the font's own encoding, in glyph units.
double stringWidth(const FontFile& font, std::string_view text) {
  double width = 0;
  for (unsigned char c : text) width += font.loadGlyph(font.builtinEncoding()[c]).advanceX;
  return width;
}

std::shared_ptr<const FontFile> load(std::string_view name) {
  std::optional<std::string> path = FontMap().findFontFile(name);
  return path ? FontFile::open(*path).font : nullptr;
}

TEST(Metrics, HelloInHelveticaAt1000MatchesGhostscript) {
  auto helvetica = load("Helvetica");
  if (!helvetica) GTEST_SKIP() << "fonts-urw-base35 missing";
  double ours = stringWidth(*helvetica, "Hello") * helvetica->info().fontMatrix.a * 1000;
  EXPECT_NEAR(ours, 2278, 1e-9);  // NimbusSans-Regular.afm: 722 + 556 + 222 + 222 + 556
  std::optional<double> gs = ghostscriptNumber(
      "/Helvetica findfont 1000 scalefont setfont (Hello) stringwidth pop =");
  if (!gs) GTEST_SKIP() << "gs not available";
  EXPECT_NEAR(ours, *gs, 0.001);
}

TEST(Metrics, SeveralFontsAndStringsMatchGhostscriptAt1000) {
  if (!load("Helvetica")) GTEST_SKIP() << "fonts-urw-base35 missing";
  if (!ghostscriptNumber("1 =")) GTEST_SKIP() << "gs not available";
  struct Case { const char* font; const char* text; };
  for (Case c : {Case{"Times-Roman", "Quick brown fox"}, Case{"Courier-Bold", "abc xyz"},
                 Case{"Palatino-Italic", "Waffle"}, Case{"Symbol", "abgd"},
                 Case{"ZapfDingbats", "3456"}, Case{"NewCenturySchlbk-Roman", "AVATAR"}}) {
    auto font = load(c.font);
    ASSERT_TRUE(font) << c.font;
    double ours = stringWidth(*font, c.text) * font->info().fontMatrix.a * 1000;
    std::optional<double> gs = ghostscriptNumber(std::string("/") + c.font +
        " findfont 1000 scalefont setfont (" + c.text + ") stringwidth pop =");
    ASSERT_TRUE(gs) << c.font;
    EXPECT_NEAR(ours, *gs, 0.001) << c.font << " (" << c.text << ")";
  }
}

// At 10 points gs answers 22.7734, not 22.78: on its 72 dpi null device each glyph's width is
// cut down to gs's fixed-point grid of 1/256 device pixel before the widths are added. This is
// gs's device arithmetic, not the font's; the interpreter's stringwidth may want to match it.
TEST(Metrics, GhostscriptAt10PointsTruncatesEachWidthTo256thPixel) {
  auto helvetica = load("Helvetica");
  if (!helvetica) GTEST_SKIP() << "fonts-urw-base35 missing";
  double exact = 0, quantised = 0;
  for (unsigned char c : std::string_view("Hello")) {
    double width = helvetica->loadGlyph(helvetica->builtinEncoding()[c]).advanceX *
                   helvetica->info().fontMatrix.a * 10;
    exact += width;
    quantised += std::floor(width * 256) / 256;
  }
  EXPECT_NEAR(exact, 22.78, 1e-9);
  EXPECT_NEAR(quantised, 22.7734375, 1e-9);
  std::optional<double> gs = ghostscriptNumber(
      "/Helvetica findfont 10 scalefont setfont (Hello) stringwidth pop =");
  if (!gs) GTEST_SKIP() << "gs not available";
  EXPECT_NEAR(quantised, *gs, 0.0001);  // gs prints 6 significant digits: 22.7734
}

}  // namespace
}  // namespace sinew::fonts
