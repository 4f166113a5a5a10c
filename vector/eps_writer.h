// Encapsulated PostScript (EPSF-3.0, LanguageLevel 2), one page per file: the bounding box is the
// page in points, the page maps device pixels to points with one concat, paths use the short
// procedures m l c h f defined in the prolog, clips live inside gsave/grestore, and images are
// Level 2 image dictionaries whose samples follow inline as ASCII85.
#pragma once

#include <string>

#include "vector/vector_writer.h"

namespace sinew::vector {

class EpsWriter final : public VectorWriter {
 public:
  ErrorMessage open(const std::string& path) override;
  // The one page of the file; a second call is an error.
  ErrorMessage addPage(const graphics::Page& page) override;
  ErrorMessage finish() override;

 private:
  AtomicFile file_;
  bool hasPage_ = false;
};

// The whole EPS file for one page whose size pageSizePoints() accepts.
std::string epsDocument(const graphics::Page& page);

}  // namespace sinew::vector
