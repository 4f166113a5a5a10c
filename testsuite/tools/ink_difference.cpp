// ink_difference A B: compares where two pages put ink, as seen on white paper: a pixel is ink
// when its luminance is below half. Prints "differing inkA inkB fraction", the fraction being
// the pixels that are ink in one page only over the larger ink count. Sizes may differ by one
// pixel (renderers round a page's size differently); exit 1 beyond, 2 if a file is unreadable.
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "raster/compare.h"

namespace {

bool isInk(const sinew::raster::Image& image, int x, int y) {
  const uint8_t* p = image.pixel(x, y);
  int white = 255 - p[3];  // premultiplied: composite over white
  int luminance = (299 * (p[0] + white) + 587 * (p[1] + white) + 114 * (p[2] + white)) / 1000;
  return luminance < 128;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: ink_difference A B\n");
    return 2;
  }
  auto a = sinew::raster::readImage(argv[1]);
  auto b = sinew::raster::readImage(argv[2]);
  if (!a || !b) {
    std::fprintf(stderr, "ink_difference: cannot read %s\n", !a ? argv[1] : argv[2]);
    return 2;
  }
  if (std::abs(a->width - b->width) > 1 || std::abs(a->height - b->height) > 1) {
    std::fprintf(stderr, "ink_difference: sizes %dx%d and %dx%d differ\n", a->width, a->height,
                 b->width, b->height);
    return 1;
  }
  int width = std::min(a->width, b->width), height = std::min(a->height, b->height);
  long differing = 0, inkA = 0, inkB = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      bool ia = isInk(*a, x, y), ib = isInk(*b, x, y);
      inkA += ia;
      inkB += ib;
      differing += ia != ib;
    }
  }
  long most = std::max(inkA, inkB);
  std::printf("%ld %ld %ld %.5f\n", differing, inkA, inkB,
              most > 0 ? static_cast<double>(differing) / static_cast<double>(most) : 0.0);
  return 0;
}
