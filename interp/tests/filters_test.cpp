#include "interp/filters.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace sinew::interp {
namespace {

std::vector<uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }
std::string text(const std::vector<uint8_t>& v) { return {v.begin(), v.end()}; }

std::string decode(const char* filter, const std::string& in, const FilterParams& p = {}, bool* ok = nullptr) {
  std::vector<uint8_t> out;
  bool good = decodeAll(filter, bytes(in), out, p);
  if (ok) *ok = good;
  return text(out);
}

TEST(AsciiHexDecode, DigitsWhitespaceAndOddDigit) {
  EXPECT_EQ(decode("ASCIIHexDecode", "61 62\n6>"), "ab`");
  EXPECT_EQ(decode("ASCIIHexDecode", "4a4B>ignored"), "JK");
  bool ok = true;
  decode("ASCIIHexDecode", "61g6>", {}, &ok);
  EXPECT_FALSE(ok);
}

TEST(Ascii85Decode, GroupsZeroAndPartial) {
  EXPECT_EQ(decode("ASCII85Decode", "87cURD]i,\"Ebo80~>"), "Hello World!");
  EXPECT_EQ(decode("ASCII85Decode", "z!!~>"), std::string(5, '\0'));
  bool ok = true;
  decode("ASCII85Decode", "<~87~>", {}, &ok);
  EXPECT_FALSE(ok);
  decode("ASCII85Decode", "s8W-\"~>", {}, &ok);  // above 2^32 - 1
  EXPECT_FALSE(ok);
}

TEST(RunLengthDecode, LiteralsRunsAndEnd) {
  EXPECT_EQ(decode("RunLengthDecode", "\003abcd\375x\200zz"), "abcdxxxx");
}

TEST(FlateDecode, RoundTripAndCorruption) {
  std::string data;
  for (int i = 0; i < 5000; ++i) data += static_cast<char>('a' + i % 7);
  auto packed = encodeAll("FlateEncode", bytes(data));
  EXPECT_LT(packed.size(), data.size());
  EXPECT_EQ(decode("FlateDecode", text(packed)), data);
  bool ok = true;
  decode("FlateDecode", "\x78\x9c\xff\xff\xff\xff", {}, &ok);
  EXPECT_FALSE(ok);
}

TEST(FlateDecode, PngPredictors) {
  FilterParams p;
  p.predictor = 12;
  p.columns = 3;
  // Row 1 with Sub (1): 1, +1, +1 -> 1 2 3; row 2 with Up (2): +1 each -> 2 3 4.
  std::string rows = std::string("\x01\x01\x01\x01\x02\x01\x01\x01", 8);
  auto packed = encodeAll("FlateEncode", bytes(rows));
  EXPECT_EQ(decode("FlateDecode", text(packed), p), std::string("\x01\x02\x03\x02\x03\x04", 6));
  // Paeth (4) and Average (3) on a second row.
  rows = std::string("\x00\x0a\x14\x1e\x03\x05\x05\x05", 8);
  packed = encodeAll("FlateEncode", bytes(rows));
  // Average: 5+(0+10)/2=10, 5+(10+20)/2=20, 5+(20+30)/2=30.
  EXPECT_EQ(decode("FlateDecode", text(packed), p), std::string("\x0a\x14\x1e\x0a\x14\x1e", 6));
}

TEST(FlateDecode, TiffPredictor) {
  FilterParams p;
  p.predictor = 2;
  p.columns = 4;
  auto packed = encodeAll("FlateEncode", bytes(std::string("\x05\x01\x01\x01", 4)));
  EXPECT_EQ(decode("FlateDecode", text(packed), p), std::string("\x05\x06\x07\x08", 4));
  p.bitsPerComponent = 4;
  p.columns = 4;
  packed = encodeAll("FlateEncode", bytes(std::string("\x11\x11", 2)));
  EXPECT_EQ(decode("FlateDecode", text(packed), p), std::string("\x12\x34", 2));
}

TEST(LzwDecode, PlrmExample) {
  // PLRM 3.13.3: "-----A---B" encodes as 80 0B 60 50 22 0C 0C 85 01.
  EXPECT_EQ(decode("LZWDecode", "\x80\x0b\x60\x50\x22\x0c\x0c\x85\x01"), "-----A---B");
}

TEST(SubFileDecode, CountsAndStrings) {
  FilterParams p;
  EXPECT_EQ(decode("SubFileDecode", "abcdefghij", p), "abcdefghij");
  p.eodCount = 3;
  EXPECT_EQ(decode("SubFileDecode", "abcdefghij", p), "abc");
  p.eodString = "X";
  p.eodCount = 0;
  EXPECT_EQ(decode("SubFileDecode", "abXcdXef", p), "ab");
  p.eodCount = 2;
  EXPECT_EQ(decode("SubFileDecode", "abXcdXef", p), "abXcdX");
  p.eodCount = 0;
  p.eodString = "XXY";
  EXPECT_EQ(decode("SubFileDecode", "abXXXYcd", p), "abX");
  EXPECT_EQ(decode("SubFileDecode", "abXX", p), "abXX");
}

std::string eexecEncrypt(const std::string& plain) {
  uint16_t r = 55665;
  std::string out;
  for (unsigned char c : plain) {
    uint8_t cipher = static_cast<uint8_t>(c ^ (r >> 8));
    r = static_cast<uint16_t>((cipher + r) * 52845u + 22719u);
    out += static_cast<char>(cipher);
  }
  return out;
}

TEST(EexecDecode, BinaryAndHex) {
  std::string cipher = eexecEncrypt(std::string(4, 'x') + "dup /Private");
  std::string plain = decode("eexecDecode", cipher);
  EXPECT_EQ(plain, "dup /Private");
  std::string hex;
  static const char digits[] = "0123456789abcdef";
  for (unsigned char c : cipher) { hex += digits[c >> 4]; hex += digits[c & 15]; }
  EXPECT_EQ(decode("eexecDecode", "\n" + hex.substr(0, 10) + "\r\n" + hex.substr(10)), "dup /Private");
}

TEST(Encoders, MatchGhostscript) {
  std::vector<uint8_t> ramp;
  for (int i = 0; i < 33; ++i) ramp.push_back(static_cast<uint8_t>(i));
  EXPECT_EQ(text(encodeAll("ASCIIHexEncode", ramp)),
            "000102030405060708090A0B0C0D0E0F101112131415161718191A1B1C1D1E1F\n20>");
  EXPECT_EQ(text(encodeAll("ASCII85Encode", bytes(std::string(8, '\0') + "a"))), "zz@/~>");
  auto rle = encodeAll("RunLengthEncode", bytes("aabccdddeeee"));
  EXPECT_EQ(rle, bytes("\xff\x61\x02\x62\x63\x63\xfe\x64\xfd\x65\x80"));
  FilterParams p;
  p.recordSize = 4;
  EXPECT_EQ(encodeAll("RunLengthEncode", bytes("aaaaaaaaab"), p), bytes("\xfd\x61\xfd\x61\x01\x61\x62\x80"));
  EXPECT_EQ(text(encodeAll("NullEncode", bytes("xyz"))), "xyz");
}

TEST(Encoders, Ascii85LineLength) {
  std::vector<uint8_t> data;
  for (int i = 1; i <= 64; ++i) data.push_back(static_cast<uint8_t>(i));
  std::string a85 = text(encodeAll("ASCII85Encode", data));
  ASSERT_NE(a85.find('\n'), std::string::npos);
  EXPECT_EQ(a85.find('\n'), 75u);
  std::vector<uint8_t> back;
  EXPECT_TRUE(decodeAll("ASCII85Decode", bytes(a85), back));
  EXPECT_EQ(back, data);
}

TEST(Adapters, StringTargetOverflowFails) {
  uint8_t buf[3];
  StringTargetStream s(buf, sizeof buf);
  EXPECT_TRUE(s.write(bytes("ab").data(), 2));
  EXPECT_FALSE(s.write(bytes("cd").data(), 2));
  EXPECT_EQ(s.used(), 3u);
}

TEST(Adapters, ProcedureSourceEndsOnEmptyString) {
  int calls = 0;
  auto src = std::make_shared<ProcedureSourceStream>([&](std::string& out) {
    out = ++calls <= 2 ? "61" : "";
    return true;
  });
  auto f = makeDecodeFilter("ASCIIHexDecode", src, {});
  std::string got;
  for (int c; (c = f->read()) >= 0;) got += static_cast<char>(c);
  EXPECT_EQ(got, "aa");
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace sinew::interp

namespace sinew::interp {
namespace {

TEST(Adapters, ProcedureTargetFollowsGhostscriptProtocol) {
  std::vector<std::pair<std::string, bool>> calls;
  ProcedureTargetStream s([&](const std::string& data, bool more) {
    calls.emplace_back(data, more);
    return size_t{4};
  });
  std::string data = "abcdef";
  EXPECT_TRUE(s.write(reinterpret_cast<const uint8_t*>(data.data()), data.size()));
  s.close();
  ASSERT_EQ(calls.size(), 3u);
  EXPECT_EQ(calls[0], std::make_pair(std::string(), true));
  EXPECT_EQ(calls[1], std::make_pair(std::string("abcd"), true));
  EXPECT_EQ(calls[2], std::make_pair(std::string("ef"), false));
}

}  // namespace
}  // namespace sinew::interp

namespace sinew::interp {
namespace {

// Arbitrary bytes never crash or hang a decoder, whatever the parameters.
TEST(Decoders, SurviveArbitraryInput) {
  uint32_t seed = 12345;
  auto next = [&] { seed = seed * 1103515245u + 12345u; return seed >> 16; };
  const char* names[] = {"ASCIIHexDecode", "ASCII85Decode", "RunLengthDecode", "FlateDecode",
                         "LZWDecode", "SubFileDecode", "eexecDecode"};
  size_t total = 0;
  for (int round = 0; round < 300; ++round) {
    std::vector<uint8_t> in(next() % 300);
    for (auto& b : in) b = static_cast<uint8_t>(next());
    FilterParams p;
    p.predictor = (round % 3 == 0) ? 10 + static_cast<int>(next() % 6) : (round % 3 == 1 ? 2 : 1);
    p.colors = 1 + static_cast<int>(next() % 4);
    p.bitsPerComponent = 1 << (next() % 5);
    p.columns = 1 + static_cast<int>(next() % 50);
    p.earlyChange = static_cast<int>(next() % 2);
    p.eodCount = next() % 4;
    p.eodString = next() % 2 ? "" : std::string(1 + next() % 3, static_cast<char>(next()));
    for (const char* name : names) {
      std::vector<uint8_t> out;
      decodeAll(name, in, out, p);
      total += out.size();
    }
  }
  EXPECT_GT(total, 0u);
}

TEST(Decoders, LzwRoundTripOfLongRun) {
  // 9- to 12-bit codes and a table reset: decode what a simple LZW encoder made (EarlyChange 1).
  std::string data;
  uint32_t seed = 7;
  for (int i = 0; i < 60000; ++i) {
    seed = seed * 1103515245u + 12345u;
    data += static_cast<char>('a' + (seed >> 16) % 6);
  }
  int resets = 0;
  std::vector<uint8_t> codes;
  uint32_t bits = 0;
  int count = 0, width = 9;
  auto emit = [&](int code) {
    bits = (bits << width) | static_cast<uint32_t>(code);
    count += width;
    while (count >= 8) { codes.push_back(static_cast<uint8_t>(bits >> (count - 8))); count -= 8; }
  };
  std::map<std::string, int> table;
  auto reset = [&] { table.clear(); for (int i = 0; i < 256; ++i) table[std::string(1, static_cast<char>(i))] = i; width = 9; };
  reset();
  emit(256);
  int nextCode = 258;
  std::string w;
  for (char c : data) {
    std::string wc = w + c;
    if (table.count(wc)) { w = wc; continue; }
    emit(table[w]);
    table[wc] = nextCode++;
    // The decoder learns each entry one code later, hence the switch one code "early" here.
    if (nextCode >= 2048) width = 12;
    else if (nextCode >= 1024) width = 11;
    else if (nextCode >= 512) width = 10;
    if (nextCode >= 4000) { emit(256); reset(); nextCode = 258; ++resets; }
    w = std::string(1, c);
  }
  emit(table[w]);
  emit(257);
  if (count > 0) codes.push_back(static_cast<uint8_t>(bits << (8 - count)));
  std::vector<uint8_t> out;
  ASSERT_GT(resets, 0);
  ASSERT_TRUE(decodeAll("LZWDecode", codes, out));
  EXPECT_EQ(text(out), data);
}

}  // namespace
}  // namespace sinew::interp
