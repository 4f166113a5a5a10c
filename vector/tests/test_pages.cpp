#include "vector/tests/test_pages.h"

#include <cmath>
#include <numbers>

namespace sinew::vector::testing {

using graphics::Color;
using graphics::FillRule;
using graphics::Page;
using graphics::Path;
using graphics::Point;

Path rectangle(double x0, double y0, double x1, double y1) {
  Path path;
  path.moveTo({x0, y0});
  path.lineTo({x1, y0});
  path.lineTo({x1, y1});
  path.lineTo({x0, y1});
  path.close();
  return path;
}

Path circle(Point centre, double radius) {
  const double k = 0.5522847498 * radius;  // control distance for a quarter circle
  const double x = centre.x, y = centre.y, r = radius;
  Path path;
  path.moveTo({x + r, y});
  path.cubicTo({x + r, y + k}, {x + k, y + r}, {x, y + r});
  path.cubicTo({x - k, y + r}, {x - r, y + k}, {x - r, y});
  path.cubicTo({x - r, y - k}, {x - k, y - r}, {x, y - r});
  path.cubicTo({x + k, y - r}, {x + r, y - k}, {x + r, y});
  path.close();
  return path;
}

Path pentagram(Point centre, double radius) {
  Path path;
  for (int i = 0; i < 5; ++i) {
    const double angle = -std::numbers::pi / 2 + i * 4 * std::numbers::pi / 5;
    const Point p{centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle)};
    if (i == 0) path.moveTo(p); else path.lineTo(p);
  }
  path.close();
  return path;
}

Page blankPage(int width, int height, double resolution) {
  Page page;
  page.widthPixels = width;
  page.heightPixels = height;
  page.xResolution = page.yResolution = resolution;
  return page;
}

void addFill(Page& page, Path path, Color color, FillRule rule, graphics::ClipId clip) {
  page.items.emplace_back(graphics::FillItem{std::move(path), rule, color, clip});
}

Page rectanglesPage() {
  Page page = blankPage();
  addFill(page, rectangle(10, 10, 40, 30), kRed);
  addFill(page, rectangle(50, 40, 90, 70), kBlue);
  return page;
}

Page curvePage() {
  Page page = blankPage();
  addFill(page, circle({50, 40}, 30), kGreen);
  return page;
}

Page starsPage() {
  Page page = blankPage();
  addFill(page, pentagram({25, 40}, 22), kBlue, FillRule::NonZero);
  addFill(page, pentagram({75, 40}, 22), kBlue, FillRule::EvenOdd);
  return page;
}

Page clippedPage() {
  Page page = blankPage();
  const graphics::ClipId a = page.addClip(0, rectangle(10, 10, 50, 70), FillRule::NonZero);
  const graphics::ClipId b = page.addClip(a, rectangle(30, 0, 100, 80), FillRule::NonZero);
  Path ring = rectangle(60, 45, 95, 78);
  ring.append(rectangle(70, 55, 85, 68));
  const graphics::ClipId c = page.addClip(0, ring, FillRule::EvenOdd);
  addFill(page, rectangle(0, 0, 100, 40), kRed, FillRule::NonZero, b);
  addFill(page, rectangle(0, 40, 100, 80), kGreen, FillRule::NonZero, a);
  addFill(page, rectangle(70, 10, 90, 30), kBlue);
  addFill(page, rectangle(55, 42, 100, 80), kOrange, FillRule::NonZero, c);
  return page;
}

Color imageCellColor(int column, int row) {
  static const Color kCells[2][4] = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}},
                                     {{0, 1, 1}, {1, 0, 1}, {0, 0, 0}, {1, 0.5f, 0}}};
  return kCells[row][column];
}

Page imagesPage() {
  Page page = blankPage();
  graphics::ImageItem rgb;
  rgb.width = 4;
  rgb.height = 2;
  rgb.components = 3;
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < 4; ++column) {
      const Color c = imageCellColor(column, row);
      for (float v : {c.r, c.g, c.b}) rgb.samples.push_back(static_cast<uint8_t>(std::lround(v * 255)));
    }
  }
  rgb.imageToDevice = {10, 0, 0, 10, 20, 30};
  page.items.emplace_back(rgb);

  // Gray samples 0, 80 / 160, 255, drawn rotated: sample (u, v) lands at device (90 - 10 v, 10 + 10 u).
  graphics::ImageItem gray;
  gray.width = 2;
  gray.height = 2;
  gray.components = 1;
  gray.samples = {0, 80, 160, 255};
  gray.imageToDevice = {0, 10, -10, 0, 90, 10};
  page.items.emplace_back(gray);
  return page;
}

Page maskPage() {
  Page page = blankPage();
  graphics::ImageItem mask;
  mask.width = 4;
  mask.height = 4;
  mask.components = 1;
  mask.isMask = true;
  mask.color = kMagenta;
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) mask.samples.push_back((row + column) % 2 == 0 ? 255 : 0);
  }
  mask.imageToDevice = {10, 0, 0, 10, 30, 20};
  page.items.emplace_back(mask);
  return page;
}

Page strokesPage() {
  Page page = blankPage();
  const graphics::Matrix ctm{2, 0, 0, -2, 0, 80};
  graphics::StrokeStyle style;
  style.lineWidth = 3;
  style.cap = graphics::LineCap::Round;
  style.join = graphics::LineJoin::Bevel;
  style.dashArray = {2, 1};
  style.dashOffset = 0.5;
  auto addStroke = [&](double y, const graphics::Matrix& m, const graphics::StrokeStyle& s) {
    Path line;
    line.moveTo(ctm.apply({5, y}));
    line.lineTo(ctm.apply({40, y}));
    addFill(page, rectangle(10, 80 - 2 * y - 3, 80, 80 - 2 * y + 3), kBlue);
    std::get<graphics::FillItem>(page.items.back()).stroke =
        std::make_shared<const graphics::StrokeOrigin>(graphics::StrokeOrigin{line, m, s});
  };
  addStroke(5, ctm, style);
  graphics::StrokeStyle hairline = style;
  hairline.lineWidth = 0;
  addStroke(30, ctm, hairline);
  addStroke(20, graphics::Matrix{0, 0, 0, 0, 0, 0}, style);
  return page;
}

}  // namespace sinew::vector::testing
