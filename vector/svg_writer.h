// SVG 1.1, one page per file: width, height and viewBox in points (paths are mapped from device
// pixels as they are written, so -r does not change them), strokes as stroked paths in their user
// space placed by a transform (docs/vector-output.md), clips as <clipPath> elements, images as
// embedded PNG data: URLs placed by a transform. Masks become RGBA PNGs in the
// fill colour. The background is left transparent, as an imported drawing expects.
#pragma once

#include <string>

#include "vector/single_page_writer.h"

namespace sinew::vector {

// The whole SVG document for one page whose size pageSizePoints() accepts.
std::string svgDocument(const graphics::Page& page);

class SvgWriter final : public SinglePageWriter {
 protected:
  const char* formatName() const override { return "SVG"; }
  std::string document(const graphics::Page& page) const override { return svgDocument(page); }
};

}  // namespace sinew::vector
