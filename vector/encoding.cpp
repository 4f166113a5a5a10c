#include "vector/encoding.h"

#include <zlib.h>

#include <algorithm>
#include <stdexcept>

#include "vector/drawable.h"

namespace sinew::vector {

std::string deflate(std::string_view bytes) {
  // compress2 takes uLong sizes; chunking through deflate() lifts that limit on every platform.
  z_stream stream{};
  if (deflateInit(&stream, Z_DEFAULT_COMPRESSION) != Z_OK) throw std::runtime_error("zlib: deflateInit failed");
  std::string out;
  out.resize(deflateBound(&stream, static_cast<uLong>(std::min<size_t>(bytes.size(), 1u << 30))) + 64);
  const char* next = bytes.data();
  size_t remaining = bytes.size();
  int status = Z_OK;
  while (status != Z_STREAM_END) {
    if (stream.avail_in == 0 && remaining > 0) {
      const size_t chunk = std::min<size_t>(remaining, 1u << 30);
      stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(next));
      stream.avail_in = static_cast<uInt>(chunk);
      next += chunk;
      remaining -= chunk;
    }
    if (stream.total_out + 4096 > out.size()) out.resize(out.size() * 2 + 4096);
    stream.next_out = reinterpret_cast<Bytef*>(out.data() + stream.total_out);
    stream.avail_out = static_cast<uInt>(std::min<size_t>(out.size() - stream.total_out, 1u << 30));
    status = ::deflate(&stream, remaining == 0 ? Z_FINISH : Z_NO_FLUSH);
    if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) {
      deflateEnd(&stream);
      throw std::runtime_error("zlib: deflate failed");
    }
  }
  out.resize(stream.total_out);
  deflateEnd(&stream);
  return out;
}

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const uint32_t group = uint32_t(uint8_t(bytes[i])) << 16 | uint32_t(uint8_t(bytes[i + 1])) << 8 |
                           uint8_t(bytes[i + 2]);
    for (int shift = 18; shift >= 0; shift -= 6) out += kAlphabet[(group >> shift) & 63];
  }
  const size_t rest = bytes.size() - i;
  if (rest > 0) {
    uint32_t group = uint32_t(uint8_t(bytes[i])) << 16;
    if (rest == 2) group |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    out += kAlphabet[(group >> 18) & 63];
    out += kAlphabet[(group >> 12) & 63];
    out += rest == 2 ? kAlphabet[(group >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

void appendAscii85(std::string& out, std::string_view bytes) {
  constexpr size_t kLineLength = 76;
  size_t column = 0;
  auto put = [&](char ch) {
    if (column == 0) {
      out += ' ';
      column = 1;
    }
    out += ch;
    if (++column >= kLineLength) {
      out += '\n';
      column = 0;
    }
  };
  for (size_t i = 0; i < bytes.size(); i += 4) {
    const size_t count = std::min<size_t>(4, bytes.size() - i);
    uint32_t group = 0;
    for (size_t k = 0; k < 4; ++k) group = group << 8 | (k < count ? uint8_t(bytes[i + k]) : 0);
    if (count == 4 && group == 0) {
      put('z');
      continue;
    }
    char digits[5];
    for (int k = 4; k >= 0; --k) {
      digits[k] = static_cast<char>('!' + group % 85);
      group /= 85;
    }
    // A final group of n bytes is written as its first n + 1 digits.
    for (size_t k = 0; k < count + 1; ++k) put(digits[k]);
  }
  if (column == 0) out += ' ';
  out += "~>\n";
}

std::string packMaskBits(const graphics::ImageItem& mask) {
  const size_t width = size_t(mask.width), height = size_t(mask.height);
  const size_t rowBytes = (width + 7) / 8;
  std::string bits(rowBytes * height, '\0');
  for (size_t y = 0; y < height; ++y) {
    const uint8_t* row = mask.samples.data() + y * width;
    char* packed = bits.data() + y * rowBytes;
    for (size_t x = 0; x < width; ++x) {
      if (row[x] >= 128) packed[x / 8] = static_cast<char>(packed[x / 8] | (0x80 >> (x % 8)));
    }
  }
  return bits;
}

std::string_view sampleBytes(const graphics::ImageItem& image) {
  const size_t size = size_t(image.width) * size_t(image.height) * size_t(imageComponents(image));
  return {reinterpret_cast<const char*>(image.samples.data()), size};
}

}  // namespace sinew::vector
