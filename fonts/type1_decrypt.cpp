// Type 1 encryption (Type 1 Font Format, chapter 7): plain = cipher ^ (r >> 8), then
// r = (cipher + r) * 52845 + 22719, all in 16 bits; r starts at 55665 for eexec, 4330 for
// charstrings. The first bytes of plaintext (4 for eexec, lenIV for charstrings) are random.
#include "fonts/type1.h"

#include <algorithm>

namespace sinew::fonts {

namespace {

constexpr uint16_t kCipherMultiplier = 52845;
constexpr uint16_t kCipherIncrement = 22719;

uint8_t decryptStep(uint8_t cipher, uint16_t& key) {
  uint8_t plain = static_cast<uint8_t>(cipher ^ (key >> 8));
  // In 32 unsigned bits: the product overflows int.
  key = static_cast<uint16_t>((uint32_t{cipher} + key) * kCipherMultiplier + kCipherIncrement);
  return plain;
}

bool isWhiteSpace(uint8_t c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\0';
}

int hexValue(uint8_t c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

void EexecDecryptor::decryptByte(uint8_t cipherByte, std::vector<uint8_t>& plain) {
  uint8_t plainByte = decryptStep(cipherByte, key_);
  if (leadBytesLeft_ > 0) {
    --leadBytesLeft_;
  } else {
    plain.push_back(plainByte);
  }
}

void EexecDecryptor::decideForm(std::vector<uint8_t>& plain) {
  bool allHex = std::all_of(pending_.begin(), pending_.end(),
                            [](uint8_t c) { return hexValue(c) >= 0; });
  form_ = allHex ? Form::Hex : Form::Binary;
  std::vector<uint8_t> held;
  held.swap(pending_);
  decrypt(held, plain);
}

void EexecDecryptor::decrypt(std::span<const uint8_t> cipher, std::vector<uint8_t>& plain) {
  for (size_t i = 0; i < cipher.size(); ++i) {
    uint8_t c = cipher[i];
    switch (form_) {
      case Form::Undecided:
        if (pending_.empty() && isWhiteSpace(c)) break;
        pending_.push_back(c);
        if (pending_.size() == 4) {
          decideForm(plain);
          decrypt(cipher.subspan(i + 1), plain);
          return;
        }
        break;
      case Form::Binary:
        decryptByte(c, plain);
        break;
      case Form::Hex: {
        if (stoppedAtBadHex_) return;
        if (isWhiteSpace(c)) break;
        int nibble = hexValue(c);
        if (nibble < 0) {
          stoppedAtBadHex_ = true;
          return;
        }
        if (hexHighNibble_ < 0) {
          hexHighNibble_ = nibble;
        } else {
          decryptByte(static_cast<uint8_t>(hexHighNibble_ << 4 | nibble), plain);
          hexHighNibble_ = -1;
        }
        break;
      }
    }
  }
}

std::vector<uint8_t> decryptEexec(std::span<const uint8_t> cipher, bool isHex) {
  EexecDecryptor decryptor(isHex ? EexecDecryptor::Form::Hex : EexecDecryptor::Form::Binary);
  std::vector<uint8_t> plain;
  plain.reserve(isHex ? cipher.size() / 2 : cipher.size());
  decryptor.decrypt(cipher, plain);
  return plain;
}

std::vector<uint8_t> decryptCharstring(std::span<const uint8_t> cipher, int lenIV) {
  if (lenIV < 0) return {cipher.begin(), cipher.end()};
  std::vector<uint8_t> plain;
  uint16_t key = kCharstringKey;
  for (size_t i = 0; i < cipher.size(); ++i) {
    uint8_t plainByte = decryptStep(cipher[i], key);
    if (i >= static_cast<size_t>(lenIV)) plain.push_back(plainByte);
  }
  return plain;
}

}  // namespace sinew::fonts
