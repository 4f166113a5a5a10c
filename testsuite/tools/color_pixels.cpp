// color_pixels IMAGE R G B [x0 y0 x1 y1]: prints how many pixels of IMAGE (composited over white)
// lie within 48 of the colour R G B (0..255) in every channel, in the box of pixel columns
// x0..x1-1 and rows y0..y1-1 counted from the top (the whole image by default); exit 2 if the
// image is unreadable.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "raster/compare.h"

int main(int argc, char** argv) {
  if (argc != 5 && argc != 9) {
    std::fprintf(stderr, "usage: color_pixels IMAGE R G B [x0 y0 x1 y1]\n");
    return 2;
  }
  auto image = sinew::raster::readImage(argv[1]);
  if (!image) {
    std::fprintf(stderr, "color_pixels: cannot read %s\n", argv[1]);
    return 2;
  }
  int want[3] = {std::atoi(argv[2]), std::atoi(argv[3]), std::atoi(argv[4])};
  int x0 = 0, y0 = 0, x1 = image->width, y1 = image->height;
  if (argc == 9) {
    x0 = std::max(0, std::atoi(argv[5]));
    y0 = std::max(0, std::atoi(argv[6]));
    x1 = std::min(image->width, std::atoi(argv[7]));
    y1 = std::min(image->height, std::atoi(argv[8]));
  }
  constexpr int kTolerance = 48;
  long count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const auto* p = image->pixel(x, y);
      bool near = true;
      for (int c = 0; c < 3; ++c) {
        int over_white = p[c] + (255 - p[3]);  // premultiplied
        near = near && std::abs(over_white - want[c]) <= kTolerance;
      }
      count += near;
    }
  }
  std::printf("%ld\n", count);
  return 0;
}
