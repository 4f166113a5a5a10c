// Test helper: writes Type 1 charstrings operand by operand, and the Type 1 cipher, to make
// font programs for tests.
#pragma once

#include <cstdint>
#include <vector>

namespace sinew::fonts::testing {

// Builds unencrypted charstrings (lenIV -1) operand by operand.
class Program {
 public:
  Program& n(int v) {
    if (v >= -107 && v <= 107) {
      bytes_.push_back(static_cast<uint8_t>(v + 139));
    } else if (v >= 108 && v <= 1131) {
      bytes_.push_back(static_cast<uint8_t>((v - 108) / 256 + 247));
      bytes_.push_back(static_cast<uint8_t>((v - 108) % 256));
    } else if (v >= -1131 && v <= -108) {
      bytes_.push_back(static_cast<uint8_t>((-v - 108) / 256 + 251));
      bytes_.push_back(static_cast<uint8_t>((-v - 108) % 256));
    } else {
      uint32_t u = static_cast<uint32_t>(v);
      bytes_.insert(bytes_.end(), {255, uint8_t(u >> 24), uint8_t(u >> 16), uint8_t(u >> 8), uint8_t(u)});
    }
    return *this;
  }
  Program& op(int code) {
    if (code >= 32) {
      bytes_.push_back(12);
      bytes_.push_back(static_cast<uint8_t>(code - 32));
    } else {
      bytes_.push_back(static_cast<uint8_t>(code));
    }
    return *this;
  }
  const std::vector<uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

namespace ops {
enum : int {
  hstem = 1, vstem = 3, vmoveto = 4, rlineto = 5, hlineto = 6, vlineto = 7, rrcurveto = 8,
  closepath = 9, callsubr = 10, return_ = 11, hsbw = 13, endchar = 14, rmoveto = 21,
  hmoveto = 22, vhcurveto = 30, hvcurveto = 31, dotsection = 32, vstem3 = 33, hstem3 = 34,
  seac = 38, sbw = 39, div = 44, callothersubr = 48, pop = 49, setcurrentpoint = 65,
};
}  // namespace ops

// The inverse of the Type 1 cipher (r = 55665 for eexec, 4330 for charstrings).
inline std::vector<uint8_t> encryptType1(const std::vector<uint8_t>& plain, uint16_t key) {
  std::vector<uint8_t> cipher;
  for (uint8_t p : plain) {
    uint8_t c = static_cast<uint8_t>(p ^ (key >> 8));
    key = static_cast<uint16_t>((uint32_t{c} + key) * 52845u + 22719u);
    cipher.push_back(c);
  }
  return cipher;
}

}  // namespace sinew::fonts::testing
