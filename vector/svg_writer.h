// SVG 1.1, one page per file: width and height in points, a viewBox in device pixels so paths
// keep the display list's coordinates, clips as <clipPath> elements that reference their parent
// clip, images as embedded PNG data: URLs placed by a transform. Masks become RGBA PNGs in the
// fill colour. The background is left transparent, as an imported drawing expects.
#pragma once

#include <string>

#include "vector/vector_writer.h"

namespace sinew::vector {

class SvgWriter final : public VectorWriter {
 public:
  ErrorMessage open(const std::string& path) override;
  // The one page of the file; a second call is an error.
  ErrorMessage addPage(const graphics::Page& page) override;
  ErrorMessage finish() override;

 private:
  AtomicFile file_;
  bool hasPage_ = false;
};

// The whole SVG document for one page whose size pageSizePoints() accepts.
std::string svgDocument(const graphics::Page& page);

}  // namespace sinew::vector
