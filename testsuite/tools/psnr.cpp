// psnr A B: prints the PSNR (dB) of two image files as seen on white paper; exit 2 if unreadable.
#include <cstdio>

#include "raster/compare.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: psnr A B\n");
    return 2;
  }
  auto a = sinew::raster::readImage(argv[1]);
  auto b = sinew::raster::readImage(argv[2]);
  if (!a || !b) {
    std::fprintf(stderr, "psnr: cannot read %s\n", !a ? argv[1] : argv[2]);
    return 2;
  }
  std::printf("%.2f\n", sinew::raster::psnr(*a, *b));
  return 0;
}
