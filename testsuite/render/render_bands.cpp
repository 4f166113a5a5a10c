// render_bands FILE DPI: runs FILE and renders its first page unbanded on one thread, then in
// bands of several heights on one and on two threads; exits 1 unless every rendering has the
// same bytes (the renderer promises the same output whatever the banding and thread count).
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include "graphics/display_list.h"
#include "interp/interpreter.h"
#include "operators/graphics_state.h"
#include "operators/operators.h"
#include "raster/render.h"

using namespace sinew;

namespace {

std::optional<graphics::Page> firstPage(const char* path, double dpi) {
  interp::Interpreter I;
  operators::registerAllOperators(I);
  I.filePolicy.allowRead(path);
  auto& g = operators::graphicsOf(I);
  g.device.xResolution = g.device.yResolution = dpi;
  g.resetPage();
  g.initGraphics();
  std::optional<graphics::Page> page;
  g.pageSink = [&](const graphics::Page& shown) {
    if (!page) page = shown;
  };
  FILE* f = std::fopen(path, "rb");
  if (!f) return std::nullopt;
  interp::Object program = I.newFileObject(std::make_shared<interp::StdioStream>(f, path, true, false, true));
  program.setExecutable(true);
  I.runJob(program);
  return page;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: render_bands FILE DPI\n");
    return 2;
  }
  auto page = firstPage(argv[1], std::atof(argv[2]));
  if (!page || page->items.empty()) {
    std::fprintf(stderr, "render_bands: %s shows no page with marks\n", argv[1]);
    return 1;
  }
  raster::RenderOptions whole;
  whole.threads = 1;
  whole.bandHeight = page->heightPixels;
  raster::Image reference = raster::renderPage(*page, whole);
  if (reference.empty()) return 1;
  int failures = 0;
  for (int threads : {1, 2}) {
    for (int band : {0, 16, 100, 1000}) {
      raster::RenderOptions options;
      options.threads = threads;
      options.bandHeight = band;
      raster::Image image = raster::renderPage(*page, options);
      bool same = image.width == reference.width && image.height == reference.height &&
                  image.pixels == reference.pixels;
      std::printf("%d thread(s), band height %d: %s\n", threads, band, same ? "same bytes" : "DIFFERENT");
      if (!same) ++failures;
    }
  }
  return failures ? 1 : 0;
}
