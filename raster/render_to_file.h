// Rendering a page straight into an image file, band by band: neither the page's pixels nor the
// file's samples are ever held whole, so memory stays at a few bands whatever the resolution.
#pragma once

#include <string>

#include "graphics/display_list.h"
#include "raster/image_output.h"
#include "raster/render.h"

namespace sinew::raster {

struct RenderToFileResult {
  bool rendered = true;  // false: the page could not be rendered (bad size, out of memory)
  std::string error;     // empty on success
};

// The file holds the same bytes as writeImage(renderPage(page, options), path, format) (16-bit
// rendering for 16-bit formats and EXR). Nothing is left at `path` on failure.
RenderToFileResult renderToFile(const graphics::Page& page, const RenderOptions& options,
                                const std::string& path, const OutputFormat& format);

}  // namespace sinew::raster
