// common_psnr A B: prints the PSNR (dB) of two image files over the area they share. Renderers
// round a page's size in pixels differently (595 x 842 pt at 150 dpi is 1240 x 1754 in sinew and
// Ghostscript, 1240 x 1755 in pdftoppm and rsvg-convert), so sizes may differ by one pixel;
// larger differences are an error (exit 1). Exit 2 if a file cannot be read.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "raster/compare.h"

namespace {

sinew::raster::Image topLeft(const sinew::raster::Image& image, int width, int height) {
  sinew::raster::Image out;
  out.allocate(width, height);
  for (int y = 0; y < height; ++y)
    std::memcpy(out.row(y), image.row(y), static_cast<size_t>(width) * sinew::raster::Image::kChannels);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: common_psnr A B\n");
    return 2;
  }
  auto a = sinew::raster::readImage(argv[1]);
  auto b = sinew::raster::readImage(argv[2]);
  if (!a || !b) {
    std::fprintf(stderr, "common_psnr: cannot read %s\n", !a ? argv[1] : argv[2]);
    return 2;
  }
  if (std::abs(a->width - b->width) > 1 || std::abs(a->height - b->height) > 1) {
    std::fprintf(stderr, "common_psnr: sizes %dx%d and %dx%d differ\n", a->width, a->height, b->width, b->height);
    return 1;
  }
  int width = std::min(a->width, b->width), height = std::min(a->height, b->height);
  std::printf("%.2f\n", sinew::raster::psnr(topLeft(*a, width, height), topLeft(*b, width, height)));
  return 0;
}
