// Shadings: the functions' values (exponential, stitching with reversed Encode, Range), and what
// painting an axial and a radial shading appends: bands of the right colours, no more than the
// colour has steps, inside the painted box.
#include <gtest/gtest.h>

#include "graphics/path_ops.h"
#include "paint/shading.h"

namespace sinew::paint {
namespace {

Function exponential(std::vector<double> c0, std::vector<double> c1, double n) {
  Function f;
  f.c0 = std::move(c0);
  f.c1 = std::move(c1);
  f.exponent = n;
  return f;
}

TEST(Function, ExponentialInterpolatesWithItsExponent) {
  double out[2];
  exponential({0, 1}, {1, 0}, 2).evaluate(0.5, out);
  EXPECT_DOUBLE_EQ(out[0], 0.25);
  EXPECT_DOUBLE_EQ(out[1], 0.75);
  exponential({0}, {1}, 1).evaluate(7, out);  // clipped to the domain
  EXPECT_DOUBLE_EQ(out[0], 1);
}

TEST(Function, StitchingPicksTheSubdomainAndEncodes) {
  Function f;
  f.type = 3;
  f.functions = {exponential({0}, {1}, 1), exponential({10}, {20}, 1)};
  f.bounds = {0.5};
  f.encode = {0, 1, 1, 0};  // the second function runs backwards
  double out[1];
  f.evaluate(0.25, out);
  EXPECT_DOUBLE_EQ(out[0], 0.5);
  f.evaluate(0.75, out);
  EXPECT_DOUBLE_EQ(out[0], 15);
  f.evaluate(1, out);
  EXPECT_DOUBLE_EQ(out[0], 10);
  f.range = {0, 12};
  f.evaluate(0.75, out);
  EXPECT_DOUBLE_EQ(out[0], 12);
}

Shading grayShading(int type, std::initializer_list<double> coords) {
  Shading s;
  s.type = type;
  std::copy(coords.begin(), coords.end(), s.coords);
  s.space.family = ColorSpaceFamily::DeviceGray;
  s.space.count = 1;
  s.functions = {exponential({0}, {1}, 1)};
  return s;
}

struct Painted {
  PagePainter painter{[](size_t) {}};
  DeviceGraphicsState state;
  Painted() {
    painter.device.widthPixels = painter.device.heightPixels = 100;
    painter.resetPage();
  }
  const graphics::FillItem& fill(size_t i) const { return std::get<graphics::FillItem>(painter.page.items.at(i)); }
};

TEST(PaintShading, AxialBandsGoFromTheStartColourToTheEnd) {
  Painted p;
  Path area;
  graphics::appendRect(area, Matrix(), 0, 0, 100, 100);
  paintShading(p.painter, grayShading(2, {0, 0, 100, 0}), Matrix(), p.state, area, graphics::FillRule::NonZero);
  ASSERT_EQ(p.painter.page.items.size(), 100u);  // one per pixel: fewer than 256 colour steps
  EXPECT_LT(p.fill(0).color.r, 0.01f);
  EXPECT_GT(p.fill(99).color.r, 0.99f);
  Point lo, hi;
  ASSERT_TRUE(p.fill(50).path.bounds(lo, hi));
  EXPECT_NEAR(lo.x, 50, 1e-9);
  EXPECT_NEAR(hi.x, 52, 1e-9);  // reaches into the next band
}

TEST(PaintShading, NoMoreBandsThanColourSteps) {
  Painted p;
  Shading s = grayShading(2, {0, 0, 100, 0});
  s.functions = {exponential({0.5}, {0.5}, 1)};  // one colour
  Path area;
  graphics::appendRect(area, Matrix(), 0, 0, 100, 100);
  paintShading(p.painter, s, Matrix(), p.state, area, graphics::FillRule::NonZero);
  EXPECT_EQ(p.painter.page.items.size(), 1u);
}

TEST(PaintShading, RadialRingsGoFromTheOutsideIn) {
  Painted p;
  Path area;
  graphics::appendRect(area, Matrix(), 0, 0, 100, 100);
  paintShading(p.painter, grayShading(3, {50, 50, 0, 50, 50, 40}), Matrix(), p.state, area,
               graphics::FillRule::NonZero);
  ASSERT_GE(p.painter.page.items.size(), 2u);
  const auto& outer = p.fill(0);
  EXPECT_GT(outer.color.r, 0.95f);  // the large circle is the end colour, painted first
  EXPECT_EQ(outer.rule, graphics::FillRule::EvenOdd);
  Point lo, hi;
  ASSERT_TRUE(outer.path.bounds(lo, hi));
  EXPECT_NEAR(hi.x - lo.x, 80, 0.5);
  EXPECT_LT(p.fill(p.painter.page.items.size() - 1).color.r, 0.05f);
}

MeshVertex vertex(double x, double y, float gray) {
  MeshVertex v;
  v.point = {x, y};
  v.values[0] = gray;
  return v;
}

TEST(ShadingImage, GouraudTriangleInterpolatesAndOutlines) {
  Shading s = grayShading(4, {});
  s.functions.clear();
  s.triangles = {vertex(0, 0, 0), vertex(20, 0, 1), vertex(0, 20, 0)};
  ShadingImage picture = shadingImage(s, Matrix(), 0, 0, 20, 20);
  ASSERT_EQ(picture.image.width, 20);
  auto gray = [&](int x, int y) { return picture.image.samples[3 * (y * 20 + x)]; };
  EXPECT_NEAR(gray(10, 2), 10.5 / 20 * 255, 1);  // the centre (10.5, 2.5): 10.5 / 20 of the way
  EXPECT_EQ(gray(19, 19), gray(18, 19));         // outside: a neighbour's colour (or none)
  Point lo, hi;
  ASSERT_TRUE(picture.outline.bounds(lo, hi));
  EXPECT_DOUBLE_EQ(hi.x, 20);
}

TEST(ShadingImage, PatchesSplitIntoTrianglesWithinTheBudget) {
  Shading s = grayShading(6, {});
  s.functions.clear();
  MeshPatch patch;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) patch.points[i][j] = {i * 10.0, j * 10.0};
  patch.corners[2][0] = patch.corners[3][0] = 1;  // u = 1 is white
  s.patches = {patch};
  ShadingImage picture = shadingImage(s, Matrix(), 0, 0, 30, 30);
  auto gray = [&](int x, int y) { return picture.image.samples[3 * (y * 30 + x)]; };
  EXPECT_LT(gray(1, 15), 20);
  EXPECT_GT(gray(28, 15), 235);
  EXPECT_NEAR(gray(15, 3), 15.5 / 30 * 255, 3);
}

}  // namespace
}  // namespace sinew::paint
