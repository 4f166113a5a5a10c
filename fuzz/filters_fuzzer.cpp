// libFuzzer target: every decode filter over arbitrary data. The first byte picks the filter
// and its parameters (predictors, colour transform, early change, fax coding); the rest is its
// source. LZW, Flate and fax data also go through their encoders and back, which must be lossless
// (for fax, the whole rows with their padding bits white). Each
// decoder must end with data or a failure, within the output cap, never crash or hang.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "interp/errors.h"
#include "interp/filters.h"

using namespace sinew::interp;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kDecoders[] = {"ASCIIHexDecode", "ASCII85Decode", "RunLengthDecode",
                                          "FlateDecode",    "LZWDecode",     "DCTDecode",
                                          "SubFileDecode",  "CCITTFaxDecode"};
  uint8_t choice = data[0];
  FilterParams params;
  params.predictor = (choice & 0x10) ? 12 : (choice & 0x20) ? 2 : 1;
  params.colors = 1 + (choice >> 6);
  params.columns = 1 + (choice & 0x7);
  params.earlyChange = (choice >> 3) & 1;
  params.colorTransform = static_cast<int>(choice % 3) - 1;
  params.eodCount = choice;
  params.eodString = "~>";
  // CCITTFaxDecode: K < 0, 0, > 0, and the flags, from the same byte.
  params.ccitt.k = static_cast<int>(choice >> 6) - 1;
  params.ccitt.columns = 1 + (choice & 0x3F) * 13;
  params.ccitt.endOfLine = choice & 0x10;
  params.ccitt.encodedByteAlign = choice & 0x20;
  params.ccitt.endOfBlock = !(choice & 0x8);
  params.ccitt.blackIs1 = choice & 0x4;
  params.ccitt.damagedRows = choice & 0x3;
  params.bitsPerComponent = 1 << ((choice >> 1) % 5);
  const char* name = kDecoders[choice % std::size(kDecoders)];
  std::vector<uint8_t> in(data + 1, data + size), out;
  try {
    auto filter = makeDecodeFilter(name, std::make_shared<MemoryStream>(in), params);
    // A decoder may expand a few bytes into a lot (Flate, a JPEG header): 64 MB is enough.
    for (int c; out.size() < (64u << 20) && (c = filter->read()) >= 0;) out.push_back(static_cast<uint8_t>(c));
    // The encoders, predictors included, must give back what they were given.
    const std::string_view decoder = name;
    if (decoder == "LZWDecode" || decoder == "FlateDecode") {
      auto encoded = encodeAll(decoder == "LZWDecode" ? "LZWEncode" : "FlateEncode", in, params);
      std::vector<uint8_t> decoded;
      // Except that the TIFF predictor drops half a 16-bit sample at the end.
      if (!decodeAll(decoder, encoded, decoded, params)) __builtin_trap();
      bool halfSample = params.predictor == 2 && params.bitsPerComponent == 16 && decoded.size() + 1 == in.size();
      if (decoded != in && !(halfSample && std::equal(decoded.begin(), decoded.end(), in.begin()))) __builtin_trap();
    }
    if (decoder == "CCITTFaxDecode") {
      size_t rowBytes = (static_cast<size_t>(params.ccitt.columns) + 7) / 8;
      std::vector<uint8_t> rows(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(in.size() / rowBytes * rowBytes));
      const uint8_t padding = static_cast<uint8_t>(0xFF >> (params.ccitt.columns % 8 == 0 ? 8 : params.ccitt.columns % 8));
      for (size_t end = rowBytes; end <= rows.size(); end += rowBytes) {
        if (params.ccitt.blackIs1) rows[end - 1] &= static_cast<uint8_t>(~padding);
        else rows[end - 1] |= padding;
      }
      std::vector<uint8_t> decoded;
      if (!decodeAll(decoder, encodeAll("CCITTFaxEncode", rows, params), decoded, params) || decoded != rows) {
        __builtin_trap();
      }
    }
  } catch (const PsError&) {
  }
  return 0;
}
