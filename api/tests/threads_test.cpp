// Several interpreters at once: two files rendered on two threads give the bytes each gives
// alone (tools/run-tests.sh also runs this under ThreadSanitizer).
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "sinew/sinew.h"

namespace {

// Text through FreeType and fontconfig, and skeletal strokes with their own state.
const char* const kFiles[] = {SINEW_SOURCE_DIR "/testsuite/render/golden/text.ps",
                              SINEW_SOURCE_DIR "/testsuite/render/golden/skeletal_polyline.ps"};

struct Rendering {
  std::vector<std::vector<uint8_t>> pages;
  std::string output;
  bool ok = false;
};

Rendering render(const char* path) {
  sinew::Options options;
  options.xResolution = options.yResolution = 50;
  options.threads = 2;  // each page in bands on threads of its own too
  sinew::Interpreter interpreter(options);
  Rendering result;
  interpreter.renderPagesTo(sinew::PixelFormat::RGBA8,
                            [&](sinew::Raster page) { result.pages.push_back(std::move(page.bytes)); });
  sinew::RunResult r = interpreter.runFile(path);
  result.ok = r.ok();
  result.output = r.output;
  return result;
}

TEST(Threads, TwoFilesOnTwoThreadsGiveTheSequentialBytes) {
  Rendering alone[2] = {render(kFiles[0]), render(kFiles[1])};
  for (const Rendering& r : alone) {
    ASSERT_TRUE(r.ok) << r.output;
    ASSERT_FALSE(r.pages.empty());
  }
  EXPECT_NE(alone[0].pages[0], alone[1].pages[0]);
  Rendering together[2];
  std::thread first([&] { together[0] = render(kFiles[0]); });
  std::thread second([&] { together[1] = render(kFiles[1]); });
  first.join();
  second.join();
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(together[i].output, alone[i].output);
    EXPECT_TRUE(together[i].pages == alone[i].pages) << kFiles[i];
  }
}

}  // namespace
