#include "support.h"

#include "interp/dict.h"
#include "interp/stream.h"
#include "operators/font.h"
#include "operators/graphics_state.h"
#include "operators/operators.h"
#include "raster/render.h"

namespace sinew::testing {

namespace {

// Standard output of a test interpreter: kept, so that a program's prints are part of its result.
class CollectingStream final : public interp::Stream {
 public:
  explicit CollectingStream(std::string& text) : text_(text) { name_ = "%stdout"; }
  bool canWrite() const override { return true; }
  bool write(const uint8_t* data, size_t n) override {
    text_.append(reinterpret_cast<const char*>(data), n);
    return true;
  }

 private:
  std::string& text_;
};

}  // namespace

TestInterpreter::TestInterpreter() : I(std::make_unique<interp::Interpreter>()) {
  operators::registerAllOperators(*I);
  I->budgets.maxOperations = 2'000'000;
  I->budgets.timeoutSeconds = 20;
  I->vm.setMemoryLimit(256u << 20);
  I->filePolicy.setSafer(false);  // filenameforall is one of the contexts
  operators::setFontMessagesQuiet(*I, true);
  auto& g = operators::graphicsOf(*I);
  g.device.xResolution = g.device.yResolution = 18;
  g.resetPage();
  g.initGraphics();
  g.pageSink = [this](const graphics::Page& page) {
    raster::RenderOptions options;
    options.threads = 1;
    pages.push_back(raster::renderPage(page, options));
  };
  I->stdoutFile = I->newFileObject(std::make_shared<CollectingStream>(output));
  I->stdoutFile.gc->global = true;
}

std::string TestInterpreter::runJob(const std::string& program) {
  interp::Object file = I->newFileObject(
      std::make_shared<interp::MemoryStream>(std::vector<uint8_t>(program.begin(), program.end()), "%test"));
  file.setExecutable(true);
  if (I->runJob(file) || !I->quitRequested || I->exitStatus == 0) return "";
  // The job ended with an error (which handleerror has reported and cleared in $error).
  const interp::Object* name = interp::dictFindName(I->dollarError.dict, I->names.errorname);
  if (!name || name->type != interp::Type::Name) return "?";
  return std::string(I->vm.names.text(name->name));
}

interp::Object TestInterpreter::userValue(const std::string& key) {
  const interp::Object* v = interp::dictFindName(I->userdict.dict, I->vm.names.intern(key));
  return v ? *v : interp::Object();
}

}  // namespace sinew::testing
