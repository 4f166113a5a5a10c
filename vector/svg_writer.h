// SVG 1.1, one page per file: width and height in points, a viewBox in device pixels so paths
// keep the display list's coordinates, clips as <clipPath> elements that reference their parent
// clip, images as embedded PNG data: URLs placed by a transform. Masks become RGBA PNGs in the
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
