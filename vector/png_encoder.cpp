#include "vector/png_encoder.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>

#include "vector/encoding.h"

namespace sinew::vector {

namespace {

void appendBigEndian32(std::string& out, uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((value >> shift) & 0xff);
}

// length, type, data, then the CRC of type and data.
void appendChunk(std::string& out, const char type[4], std::string_view data) {
  appendBigEndian32(out, static_cast<uint32_t>(data.size()));
  const size_t typeStart = out.size();
  out.append(type, 4);
  out.append(data);
  uLong crc = crc32(0L, Z_NULL, 0);
  // crc32 takes uInt lengths: feed large chunks in pieces.
  const char* p = out.data() + typeStart;
  size_t remaining = out.size() - typeStart;
  while (remaining > 0) {
    const size_t piece = std::min<size_t>(remaining, 1u << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(p), static_cast<uInt>(piece));
    p += piece;
    remaining -= piece;
  }
  appendBigEndian32(out, static_cast<uint32_t>(crc));
}

int pngColorType(PngColor color) {
  switch (color) {
    case PngColor::Gray: return 0;
    case PngColor::Rgb: return 2;
    case PngColor::Rgba: return 6;
  }
  return 0;
}

}  // namespace

std::string encodePng(int width, int height, PngColor color, std::string_view pixels) {
  const size_t rowBytes = size_t(width) * size_t(static_cast<int>(color));
  std::string filtered;
  filtered.reserve((rowBytes + 1) * size_t(height));
  for (size_t y = 0; y < size_t(height); ++y) {
    const std::string_view row = pixels.substr(y * rowBytes, rowBytes);
    // A row equal to the one above goes out with filter Up as zeros, which deflate all but
    // removes (the SVG writer repeats rows to enlarge images); any other row uses filter None.
    if (y > 0 && row == pixels.substr((y - 1) * rowBytes, rowBytes)) {
      filtered += '\2';
      filtered.append(rowBytes, '\0');
    } else {
      filtered += '\0';
      filtered.append(row);
    }
  }

  std::string header;
  appendBigEndian32(header, static_cast<uint32_t>(width));
  appendBigEndian32(header, static_cast<uint32_t>(height));
  header += static_cast<char>(8);  // bit depth
  header += static_cast<char>(pngColorType(color));
  header.append(3, '\0');  // compression, filter method, no interlace

  std::string png("\x89PNG\r\n\x1a\n", 8);
  appendChunk(png, "IHDR", header);
  appendChunk(png, "IDAT", deflate(filtered));
  appendChunk(png, "IEND", {});
  return png;
}

}  // namespace sinew::vector
