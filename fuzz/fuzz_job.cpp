#include "fuzz/fuzz_job.h"

#include "operators/font.h"
#include "operators/graphics_state.h"
#include "operators/operators.h"

namespace sinew::fuzz {

FuzzJob::FuzzJob() {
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
  render_.threads = 1;
  // The page is rendered under the job's time budget, as the command line renders it.
  graphics.pageSink = [this](const graphics::Page& page) {
    raster::RenderOptions options = render_;
    options.deadline = I.deadline();
    raster::renderPage(page, options);
  };
}

}  // namespace sinew::fuzz
