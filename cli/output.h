// Where finished pages go: rendered and written to image files as each page is shown (so pages
// before an error are kept), or gathered for the multi-page formats written at the end.
#pragma once

#include <memory>
#include <string>

#include "cli/options.h"
#include "graphics/display_list.h"

namespace sinew::cli {

class PageOutput {
 public:
  virtual ~PageOutput() = default;
  // From the options; nullptr with `error` set when the format is unknown.
  static std::unique_ptr<PageOutput> create(const Options& options, std::string& error);

  // Called for every page shown; pages outside -dFirstPage/-dLastPage are skipped.
  void pageShown(const graphics::Page& page);
  // Writes what is gathered; returns the first error, or empty.
  std::string finish();
  const std::string& error() const { return error_; }

 protected:
  explicit PageOutput(const Options& options) : options_(options) {}
  virtual std::string writePage(const graphics::Page& page, int pageNumber) = 0;
  virtual std::string finishOutput() { return {}; }
  // The output file name for a page: %d, %03d... replaced by the page number.
  std::string pathForPage(int pageNumber) const;

  const Options& options_;

 private:
  int pageNumber_ = 0;
  std::string error_;
};

}  // namespace sinew::cli
