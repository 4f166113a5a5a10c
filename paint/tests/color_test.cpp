// Colour conversions against the numbers Ghostscript 10 prints and paints (gs -dNODISPLAY for the
// current...color operators, gs -sDEVICE=ppmraw for painted CMYK).
#include <gtest/gtest.h>

#include "paint/color.h"

namespace sinew::paint {
namespace {

PaintColor colorOf(ColorSpaceFamily family, std::initializer_list<float> values) {
  PaintColor c;
  c.family = family;
  c.count = static_cast<int>(values.size());
  int i = 0;
  for (float v : values) c.components[i++] = v;
  return c;
}

TEST(Color, HsbToRgbAsGhostscript) {  // 0.1 0.5 0.8 sethsbcolor currentrgbcolor -> 0.8 0.64 0.4
  float rgb[3];
  hsbToRgb(0.1, 0.5, 0.8, rgb);
  EXPECT_NEAR(rgb[0], 0.8, 1e-6);
  EXPECT_NEAR(rgb[1], 0.64, 1e-6);
  EXPECT_NEAR(rgb[2], 0.4, 1e-6);
}

TEST(Color, RgbToHsbAsGhostscript) {  // 0.2 0.4 0.6 setrgbcolor currenthsbcolor
  double hsb[3];
  rgbToHsb(0.2f, 0.4f, 0.6f, hsb);
  EXPECT_NEAR(hsb[0], 0.583333313, 1e-6);
  EXPECT_NEAR(hsb[1], 0.666666687, 1e-6);
  EXPECT_NEAR(hsb[2], 0.6, 1e-6);
}

TEST(Color, ReportedGrayAsGhostscript) {
  PaintColor cmyk = colorOf(ColorSpaceFamily::DeviceCMYK, {0.1f, 0.2f, 0.3f, 0.4f});
  EXPECT_NEAR(reportedGray(cmyk, toDeviceRgb(cmyk)), 0.419, 1e-6);
  PaintColor rgb = colorOf(ColorSpaceFamily::DeviceRGB, {0.3f, 0.6f, 0.9f});
  EXPECT_NEAR(reportedGray(rgb, toDeviceRgb(rgb)), 0.543, 1e-6);
  PaintColor pattern = colorOf(ColorSpaceFamily::Pattern, {});
  EXPECT_EQ(reportedGray(pattern, Color{1, 1, 1}), 0);
}

TEST(Color, ReportedRgbOfCmykIsThePlrmFormula) {  // gs: 0.5 0.4 0.3
  PaintColor cmyk = colorOf(ColorSpaceFamily::DeviceCMYK, {0.1f, 0.2f, 0.3f, 0.4f});
  Color c = reportedRgb(cmyk, toDeviceRgb(cmyk));
  EXPECT_NEAR(c.r, 0.5, 1e-6);
  EXPECT_NEAR(c.g, 0.4, 1e-6);
  EXPECT_NEAR(c.b, 0.3, 1e-6);
}

TEST(Color, ReportedCmykAsGhostscript) {
  // 0.3 0.6 0.9 setrgbcolor currentcmykcolor -> 0.7 0.4 0.1 0: no black generation.
  PaintColor rgb = colorOf(ColorSpaceFamily::DeviceRGB, {0.3f, 0.6f, 0.9f});
  float cmyk[4];
  reportedCmyk(rgb, toDeviceRgb(rgb), cmyk);
  EXPECT_NEAR(cmyk[0], 0.7, 1e-6);
  EXPECT_NEAR(cmyk[1], 0.4, 1e-6);
  EXPECT_NEAR(cmyk[2], 0.1, 1e-6);
  EXPECT_NEAR(cmyk[3], 0.0, 1e-6);
  PaintColor gray = colorOf(ColorSpaceFamily::DeviceGray, {0.25f});
  reportedCmyk(gray, toDeviceRgb(gray), cmyk);
  EXPECT_EQ(cmyk[0], 0);
  EXPECT_EQ(cmyk[2], 0);
  EXPECT_NEAR(cmyk[3], 0.75, 1e-6);
}

// The bytes gs paints for these CMYK colours on png16m/ppmraw; sinew interpolates gs's values on
// a grid, so colours between grid points may be a few levels off.
TEST(Color, CmykPaintsAsGhostscript) {
  struct Case { float c, m, y, k; int r, g, b, tolerance; };
  const Case cases[] = {
      {1, 1, 1, 0, 54, 54, 57, 0},        // grid points: exact
      {0, 0, 0, 1, 35, 31, 32, 0},
      {0.5f, 0, 0.25f, 0, 122, 204, 200, 0},
      {0.1f, 0.2f, 0.3f, 0.4f, 151, 135, 119, 4},
      {0.3f, 0.7f, 0.1f, 0.2f, 151, 87, 132, 6},
  };
  for (const Case& k : cases) {
    Color c = cmykToDeviceRgb(k.c, k.m, k.y, k.k);
    EXPECT_NEAR(c.r * 255, k.r, k.tolerance + 0.5) << k.c << " " << k.m << " " << k.y << " " << k.k;
    EXPECT_NEAR(c.g * 255, k.g, k.tolerance + 0.5) << k.c << " " << k.m << " " << k.y << " " << k.k;
    EXPECT_NEAR(c.b * 255, k.b, k.tolerance + 0.5) << k.c << " " << k.m << " " << k.y << " " << k.k;
  }
}

TEST(Color, CmykIgnoresNonFiniteComponents) {
  Color c = cmykToDeviceRgb(NAN, 0, 0, 0);
  EXPECT_EQ(c, cmykToDeviceRgb(0, 0, 0, 0));
}

TEST(Color, DeviceColorsClamp) {
  EXPECT_EQ(toDeviceRgb(colorOf(ColorSpaceFamily::DeviceRGB, {2, -1, 0.5f})), (Color{1, 0, 0.5f}));
  EXPECT_EQ(toDeviceRgb(colorOf(ColorSpaceFamily::DeviceGray, {1.5f})), (Color{1, 1, 1}));
  // A Separation colour without its tint transform: the tint's gray.
  EXPECT_EQ(toDeviceRgb(colorOf(ColorSpaceFamily::Separation, {0.25f})), (Color{0.75f, 0.75f, 0.75f}));
}

TEST(IndexedLookup, RoundsHalfUpAndClamps) {
  IndexedLookup lookup;
  lookup.hival = 3;
  EXPECT_EQ(lookup.indexOf(1.5), 2);
  EXPECT_EQ(lookup.indexOf(1.49), 1);
  EXPECT_EQ(lookup.indexOf(-0.7), 0);
  EXPECT_EQ(lookup.indexOf(9), 3);
  EXPECT_EQ(lookup.indexOf(NAN), 0);
}

TEST(IndexedLookup, EntriesInTheBaseSpace) {
  const uint8_t table[] = {255, 0, 0, 0, 128, 255};  // red, then a blue-green
  IndexedLookup lookup{ColorSpaceFamily::DeviceRGB, 3, 1, table};
  PaintColor second = lookup.entry(1);
  EXPECT_EQ(second.family, ColorSpaceFamily::DeviceRGB);
  EXPECT_EQ(second.count, 3);
  EXPECT_FLOAT_EQ(second.components[1], 128 / 255.0f);
  EXPECT_FLOAT_EQ(second.components[2], 1);
  // Entries past a short table read as 0.
  IndexedLookup shortTable{ColorSpaceFamily::DeviceRGB, 3, 5, table};
  EXPECT_EQ(shortTable.entry(4).components[0], 0);
}

}  // namespace
}  // namespace sinew::paint
