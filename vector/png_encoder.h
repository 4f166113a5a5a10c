// A minimal PNG encoder for images embedded in SVG: 8-bit gray, RGB or RGBA, no interlace,
// filter type 0 on every row. Only what data: URLs need; readers decode it everywhere.
#pragma once

#include <string>
#include <string_view>

namespace sinew::vector {

enum class PngColor { Gray = 1, Rgb = 3, Rgba = 4 };  // value = bytes per pixel

// `pixels` holds height rows of width * bytesPerPixel bytes, top row first.
// Width and height must be 1..2^31-1 and pixels exactly that size (the caller guarantees it).
std::string encodePng(int width, int height, PngColor color, std::string_view pixels);

}  // namespace sinew::vector
