// Encapsulated PostScript (EPSF-3.0, LanguageLevel 2), one page per file: the bounding box is the
// marks painted (painted_bounds.h), coordinates are points (content_stream.h), paths use the
// short procedures m l c h f defined in the prolog, strokes are PostScript strokes in their user
// space, clips live inside gsave/grestore, and images are Level 2 image dictionaries whose
// samples follow inline as ASCII85. Fills are exact outlines: an antialiasing Ghostscript is
// asked not to widen them (eps_writer.cpp, kExactFillsWhenAntialiased).
#pragma once

#include <string>

#include "vector/single_page_writer.h"

namespace sinew::vector {

// The whole EPS file for one page whose size pageSizePoints() accepts.
std::string epsDocument(const graphics::Page& page);

class EpsWriter final : public SinglePageWriter {
 protected:
  const char* formatName() const override { return "EPS"; }
  std::string document(const graphics::Page& page) const override { return epsDocument(page); }
};

}  // namespace sinew::vector
