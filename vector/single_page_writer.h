// What the one-page-per-file writers (SVG, EPS) share: open, one addPage that renders the whole
// document, finish; a second page or no page is an error, and nothing appears under the name
// unless finish() succeeds.
#pragma once

#include <string>

#include "vector/atomic_file.h"
#include "vector/vector_writer.h"

namespace sinew::vector {

class SinglePageWriter : public VectorWriter {
 public:
  ErrorMessage open(const std::string& path) override;
  ErrorMessage addPage(const graphics::Page& page) override;
  ErrorMessage finish() override;

 protected:
  // "SVG", "EPS": how messages name the format.
  virtual const char* formatName() const = 0;
  // The whole file for one page whose size pageSizePoints() accepts.
  virtual std::string document(const graphics::Page& page) const = 0;

 private:
  AtomicFile file_;
  bool hasPage_ = false;
};

}  // namespace sinew::vector
