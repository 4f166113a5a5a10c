#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <random>
#include <string>

#include "fonts/type1.h"
#include "type1_builder.h"

namespace sinew::fonts {
namespace {

std::vector<uint8_t> encrypt(const std::vector<uint8_t>& plain, uint16_t key) {
  return testing::encryptType1(plain, key);
}

std::vector<uint8_t> bytesOf(std::string_view text) { return {text.begin(), text.end()}; }

std::vector<uint8_t> toHex(const std::vector<uint8_t>& bytes, size_t lineLength) {
  static const char digits[] = "0123456789abcdef";
  std::vector<uint8_t> hex;
  for (size_t i = 0; i < bytes.size(); ++i) {
    hex.push_back(static_cast<uint8_t>(digits[bytes[i] >> 4]));
    hex.push_back(static_cast<uint8_t>(digits[bytes[i] & 15]));
    if (lineLength && (i + 1) % lineLength == 0) hex.push_back('\n');
  }
  return hex;
}

// Lead bytes chosen so that the binary cipher does not start with 4 hex digits.
std::vector<uint8_t> eexecCipher(std::string_view text) {
  for (uint8_t seed = 0;; ++seed) {
    std::vector<uint8_t> plain = {seed, 0x71, 0x9c, 0x03};
    plain.insert(plain.end(), text.begin(), text.end());
    std::vector<uint8_t> cipher = encrypt(plain, kEexecKey);
    bool allHex = std::all_of(cipher.begin(), cipher.begin() + 4, [](uint8_t c) {
      return std::isxdigit(c) != 0;
    });
    if (!allHex && !std::strchr(" \t\r\n", cipher[0])) return cipher;
  }
}

TEST(Eexec, KnownVector) {
  // The first cipher byte is the plain byte xor the key's high byte: 0x64 ^ (55665 >> 8) = 0xBD.
  std::vector<uint8_t> cipher = encrypt({0, 0, 0, 0, 'd'}, kEexecKey);
  EXPECT_EQ(encrypt({'d'}, kEexecKey)[0], 0xBD);
  EXPECT_EQ(decryptEexec(cipher, false), std::vector<uint8_t>{'d'});
}

TEST(Eexec, BinaryAndHexDecryptTheSame) {
  std::string_view text = "dup /Private 8 dict dup begin /lenIV 4 def";
  std::vector<uint8_t> cipher = eexecCipher(text);
  EXPECT_EQ(decryptEexec(cipher, false), bytesOf(text));
  EXPECT_EQ(decryptEexec(toHex(cipher, 32), true), bytesOf(text));
}

TEST(Eexec, HexStopsAtFirstBadCharacter) {
  std::string_view text = "abcdef";
  std::vector<uint8_t> hex = toHex(eexecCipher(text), 0);
  hex.insert(hex.begin() + 8 + 6, {'x', '0', '0'});  // after lead bytes and 3 plaintext bytes
  EexecDecryptor decryptor(EexecDecryptor::Form::Hex);
  std::vector<uint8_t> plain;
  decryptor.decrypt(hex, plain);
  EXPECT_EQ(plain, bytesOf("abc"));
  EXPECT_TRUE(decryptor.stoppedAtBadHex());
}

TEST(EexecDecryptor, DetectsBinary) {
  std::string_view text = "/Subrs 3 array";
  std::vector<uint8_t> input = bytesOf("\r\n");
  std::vector<uint8_t> cipher = eexecCipher(text);
  input.insert(input.end(), cipher.begin(), cipher.end());
  EexecDecryptor decryptor;
  std::vector<uint8_t> plain;
  decryptor.decrypt(input, plain);
  EXPECT_EQ(decryptor.form(), EexecDecryptor::Form::Binary);
  EXPECT_EQ(plain, bytesOf(text));
}

TEST(EexecDecryptor, DetectsHexWithLeadingWhiteSpaceAndLineBreaks) {
  std::string_view text = "/CharStrings 2 dict dup begin";
  std::vector<uint8_t> input = bytesOf(" \r\n");
  std::vector<uint8_t> hex = toHex(eexecCipher(text), 2);  // a line break every 4 digits
  input.insert(input.end(), hex.begin(), hex.end());
  EexecDecryptor decryptor;
  std::vector<uint8_t> plain;
  decryptor.decrypt(input, plain);
  EXPECT_EQ(decryptor.form(), EexecDecryptor::Form::Hex);
  EXPECT_EQ(plain, bytesOf(text));
}

TEST(EexecDecryptor, ChunkBoundariesDoNotMatter) {
  std::string text(500, ' ');
  for (size_t i = 0; i < text.size(); ++i) text[i] = static_cast<char>('a' + i % 26);
  std::vector<uint8_t> cipher = eexecCipher(text);
  std::vector<uint8_t> hex = toHex(cipher, 40);
  std::mt19937 random(7);
  for (const std::vector<uint8_t>* input : {&cipher, &hex}) {
    for (int trial = 0; trial < 20; ++trial) {
      EexecDecryptor decryptor;
      std::vector<uint8_t> plain;
      size_t pos = 0;
      while (pos < input->size()) {
        size_t chunk = std::min<size_t>(input->size() - pos, random() % 7);
        decryptor.decrypt(std::span(*input).subspan(pos, chunk), plain);
        pos += chunk;
      }
      EXPECT_EQ(plain, bytesOf(text)) << (input == &hex ? "hex" : "binary") << " trial " << trial;
    }
  }
}

TEST(EexecDecryptor, ShortInputGivesNothing) {
  EexecDecryptor decryptor;
  std::vector<uint8_t> plain;
  decryptor.decrypt(bytesOf("ab"), plain);
  EXPECT_TRUE(plain.empty());
  EXPECT_EQ(decryptor.form(), EexecDecryptor::Form::Undecided);
  EXPECT_TRUE(decryptEexec({}, true).empty());
}

TEST(Charstring, DecryptsWithLenIV) {
  std::vector<uint8_t> program = {139, 139, 13, 14};
  std::vector<uint8_t> plain = {1, 2, 3, 4};
  plain.insert(plain.end(), program.begin(), program.end());
  EXPECT_EQ(decryptCharstring(encrypt(plain, kCharstringKey), 4), program);
  std::vector<uint8_t> noLeadBytes = encrypt(program, kCharstringKey);
  EXPECT_EQ(decryptCharstring(noLeadBytes, 0), program);
  EXPECT_EQ(decryptCharstring(program, -1), program);
  EXPECT_TRUE(decryptCharstring(std::vector<uint8_t>{1, 2}, 4).empty());
}

}  // namespace
}  // namespace sinew::fonts
