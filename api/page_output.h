// Where the pages a run shows go: rendered into rasters for the embedding program, written to
// files in any format the command line writes, or rendered and dropped. Shared by the library's
// Interpreter; the command line's cli/output.cpp does the same for its options and could use it.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "graphics/display_list.h"
#include "raster/render.h"
#include "sinew/sinew.h"

namespace sinew::api {

// How pages are rendered and which are delivered.
struct PageSettings {
  int firstPage = 1, lastPage = 0;  // 0: to the end
  int threads = 0;                  // 0: all cores
  bool antialias = true;
  bool linearBlend = false;
  bool transparentBackground = false;
};

// What rendering a page may spend: the job's deadline, and the memory the budget has left.
struct RenderBudget {
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  size_t bytesAvailable = SIZE_MAX;
};

enum class PageOutcome {
  Done,         // delivered, skipped (outside the page range) or dropped after an earlier failure
  Failed,       // not delivered: error() says why
  OutOfTime,    // rendering passed the deadline and stopped
  OutOfMemory,  // rendering would take more memory than is left; nothing was done
};

class PageOutput {
 public:
  virtual ~PageOutput() = default;
  static std::unique_ptr<PageOutput> discarding(const PageSettings& settings);
  static std::unique_ptr<PageOutput> toRasters(const PageSettings& settings, PixelFormat format,
                                               RasterHandler handler);
  // Files as -o path -sDEVICE=device writes them; nullptr with `error` set for an unknown format.
  static std::unique_ptr<PageOutput> toFiles(const PageSettings& settings, const std::string& path,
                                             const std::string& device, std::string& error);

  PageOutcome pageShown(const graphics::Page& page, const RenderBudget& budget);
  // Writes what is gathered (a PDF, a GIF); returns the first error, or empty.
  std::string finish();
  const std::string& error() const { return error_; }

 protected:
  explicit PageOutput(const PageSettings& settings) : settings_(settings) {}
  virtual std::string deliver(const graphics::Page& page, int pageNumber) = 0;
  // The memory deliver() takes besides the page.
  virtual size_t workingSetBytes(const graphics::Page& page) const = 0;
  virtual std::string finishOutput() { return {}; }
  // The settings' render options, with the deadline and thread count of the page in hand.
  raster::RenderOptions renderOptions() const;

  PageSettings settings_;

 private:
  int pageNumber_ = 0;
  std::string error_;
  RenderBudget budget_;
  int threads_ = 0;
};

// The file name of a page: %d, %03d... replaced by the page number, as Ghostscript does.
std::string pathForPage(const std::string& pattern, int pageNumber);

}  // namespace sinew::api
