// libFuzzer target: the whole interpreter runs the input as a PostScript job under tight budgets
// (200k operations, 64 MB, 2 s), SAFER, every page shown rendered at 9 dpi and thrown away.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "interp/interpreter.h"
#include "interp/stream.h"
#include "operators/font.h"
#include "operators/graphics_state.h"
#include "operators/operators.h"
#include "raster/render.h"

using namespace sinew;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  interp::Interpreter I;
  operators::registerAllOperators(I);
  I.filePolicy.setSafer(true);
  I.vm.setMemoryLimit(64u << 20);
  I.budgets.maxOperations = 200'000;
  I.budgets.timeoutSeconds = 2;
  operators::setFontMessagesQuiet(I, true);

  auto& graphics = operators::graphicsOf(I);
  graphics.device.xResolution = graphics.device.yResolution = 9;
  graphics.resetPage();
  graphics.initGraphics();
  raster::RenderOptions render;
  render.threads = 1;
  graphics.pageSink = [&](const graphics::Page& page) { raster::renderPage(page, render); };

  interp::Object program = I.newFileObject(
      std::make_shared<interp::MemoryStream>(std::vector<uint8_t>(data, data + size), "%fuzz"));
  program.setExecutable(true);
  I.runJob(program);
  return 0;
}
