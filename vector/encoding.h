// Byte encodings the vector formats need: zlib streams (PDF FlateDecode, PNG IDAT), base64
// (SVG data: URLs), ASCII85 (PostScript image data) and 1-bit packing of image masks.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "graphics/display_list.h"

namespace sinew::vector {

// A zlib stream (RFC 1950) at a fixed level, so equal input gives equal bytes.
std::string deflate(std::string_view bytes);
std::string base64(std::string_view bytes);
// ASCII85 lines of at most 76 characters, each starting with a space so that no line of an EPS
// file begins with '%' (DSC readers would take it for a comment); ends with the "~>" marker.
void appendAscii85(std::string& out, std::string_view bytes);

// The mask as 1 bit per sample, rows padded to whole bytes, bit set where the mask paints
// (sample >= 128). Readers get /Decode [1 0] to match. `mask` must be drawable.
std::string packMaskBits(const graphics::ImageItem& mask);
// The samples of a drawable image as a byte string of exactly width*height*components bytes.
std::string_view sampleBytes(const graphics::ImageItem& image);

}  // namespace sinew::vector
