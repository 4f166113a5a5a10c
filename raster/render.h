// Rendering a display-list page to pixels, in bands on a pool of threads.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

#include "graphics/display_list.h"
#include "raster/image.h"

namespace sinew::raster {

struct RenderOptions {
  int threads = 0;  // 0 = all cores
  // Rows per band. 0 lets the renderer choose (bands of about 1 MB of canvas, at least a few
  // per thread). The output is the same, byte for byte, whatever the choice.
  int bandHeight = 0;
  bool antialias = true;
  // Where antialiased edges are blended: in sRGB-encoded values (as Ghostscript and browsers
  // do) or in linear light (converted through lookup tables).
  enum class Blend { Encoded, Linear } blend = Blend::Encoded;
  bool transparentBackground = false;  // otherwise opaque white
  // Rendering stops, failing, once this moment has passed (the job's time budget); it is polled
  // between the items of each band and between image rows.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

// Pages are refused (an empty image is returned) when either side is not in 1..2^18 pixels or
// the whole page would exceed this many pixels.
inline constexpr long long kMaxPagePixels = 1LL << 28;

// Whether the page's size is one renderPage accepts (see kMaxPagePixels).
bool canRender(const graphics::Page& page);
// Why it is not, for the user ("the page is 40000 x 40000 pixels, more than ..."); empty when
// it is. A page that can be rendered may still fail for want of memory.
std::string whyCannotRender(const graphics::Page& page);

// The memory rendering the page takes besides the page itself, at most: per thread a band
// canvas, the rasterizer's cells and the clip masks, and the finished bands waiting for their
// turn. renderPage and renderPage16 hold the whole image as well (`wholeImageBytesPerPixel`
// bytes a pixel, 0 for renderBands).
size_t renderWorkingSetBytes(const graphics::Page& page, const RenderOptions& options,
                             size_t wholeImageBytesPerPixel = 0);

// Paints every item of page.items in order, each under its clip. Returns an empty image for a
// page that cannot be rendered (bad size, out of memory).
Image renderPage(const graphics::Page& page, const RenderOptions& options = {});
// The same at 16 bits per channel, for 16-bit PNG/TIFF and EXR output.
Image16 renderPage16(const graphics::Page& page, const RenderOptions& options = {});

// Renders the page without holding all of it: each finished band (whole rows, `band.height` of
// them from page row `top`) is handed to `sink` in order from the top, one call at a time, on
// whichever rendering thread finished it; the band is valid only during the call. At most a
// few bands per thread are held at once. Returns false, having stopped, when the page cannot
// be rendered or the sink returns false; the bytes of every band are those renderPage gives.
using BandSink = std::function<bool(const Image& band, int top)>;
using BandSink16 = std::function<bool(const Image16& band, int top)>;
bool renderBands(const graphics::Page& page, const RenderOptions& options, const BandSink& sink);
bool renderBands16(const graphics::Page& page, const RenderOptions& options,
                   const BandSink16& sink);

}  // namespace sinew::raster
