// Reads unsigned values of 1 to 32 bits, most significant bit first, from packed bytes: the
// layout of sampled functions' and mesh shadings' data (PLRM 3.9.1, 4.9.3).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace sinew::paint {

class MsbBitReader {
 public:
  explicit MsbBitReader(std::span<const uint8_t> bytes) : bytes_(bytes) {}

  // The next `count` bits as a number; false, reading nothing, if fewer are left.
  bool read(int count, uint32_t& out) {
    if (bitOffset_ + static_cast<size_t>(count) > bytes_.size() * 8) return false;
    uint64_t value = 0;
    for (int i = 0; i < count; ++i, ++bitOffset_) {
      value = (value << 1) | ((bytes_[bitOffset_ / 8] >> (7 - bitOffset_ % 8)) & 1);
    }
    out = static_cast<uint32_t>(value);
    return true;
  }
  void alignToByte() { bitOffset_ = (bitOffset_ + 7) / 8 * 8; }
  // Whether a byte beyond the one being read is left.
  bool hasByteLeft() const { return (bitOffset_ + 7) / 8 < bytes_.size(); }

 private:
  std::span<const uint8_t> bytes_;
  size_t bitOffset_ = 0;
};

}  // namespace sinew::paint
