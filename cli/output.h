// Where finished pages go: rendered and written to image files as each page is shown (so pages
// before an error are kept), or gathered for the multi-page formats written at the end.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "cli/options.h"
#include "graphics/display_list.h"
#include "raster/render.h"

namespace sinew::cli {

// What rendering a page may spend: the job's deadline, and the memory the budget has left.
struct RenderBudget {
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  size_t bytesAvailable = SIZE_MAX;
};

// What became of a page shown.
enum class PageOutcome {
  Done,         // written, skipped (-dFirstPage...) or dropped after an earlier write error
  Failed,       // not written: error() says why, and the exit status will be 2
  OutOfTime,    // rendering passed the deadline and stopped; nothing of the page was written
  OutOfMemory,  // rendering would take more memory than is left; nothing was done
};

// True when the output name holds a page number conversion (%d, %03d...; %% is a literal %).
bool namesPages(const std::string& name);
// The name with its first page number conversion replaced by `pageNumber`, and %% made %.
std::string expandPageName(const std::string& name, int pageNumber);

class PageOutput {
 public:
  virtual ~PageOutput() = default;
  // From the options; nullptr with `error` set when the format is unknown.
  static std::unique_ptr<PageOutput> create(const Options& options, std::string& error);

  // Called for every page shown; pages outside -dFirstPage/-dLastPage are skipped.
  PageOutcome pageShown(const graphics::Page& page, const RenderBudget& budget = {});
  // Writes what is gathered; returns the first error, or empty.
  std::string finish();
  const std::string& error() const { return error_; }
  // True for vector output, whose writers want strokes kept as strokes (graphics::StrokeOrigin).
  virtual bool keepsStrokes() const { return false; }

 protected:
  explicit PageOutput(const Options& options) : options_(options) {}
  virtual std::string writePage(const graphics::Page& page, int pageNumber) = 0;
  // The memory writePage takes besides the page (0 for vector output, which is not counted).
  virtual size_t workingSetBytes(const graphics::Page& page) const { return 0; }
  // The render options of the command line, with the deadline of the page being written.
  raster::RenderOptions renderOptions() const;
  virtual std::string finishOutput() { return {}; }
  // The output file name for a page: %d, %03d... replaced by the page number (from 1).
  std::string pathForPage(int pageNumber) const;

  const Options& options_;

 private:
  int pageNumber_ = 0;
  std::string error_;
  RenderBudget budget_;  // of the page being written
  int threads_ = 0;      // rendering threads for it: --threads, or fewer to fit the budget
};

}  // namespace sinew::cli
