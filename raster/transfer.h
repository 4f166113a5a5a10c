// Conversions between sRGB-encoded values and linear light, with lookup tables for the hot paths.
#pragma once

#include <cstdint>

namespace sinew::raster {

// The sRGB transfer function (IEC 61966-2-1), on values in 0..1.
double srgbToLinear(double encoded);
double linearToSrgb(double linear);

// Tables built once, on first use (thread-safe).
struct TransferTables {
  uint16_t linear16FromEncoded8[256];
  float linearFromEncoded16[65536];
  uint8_t encoded8FromLinear16[65536];
  uint16_t encoded16FromLinear16[65536];
};
const TransferTables& transferTables();

}  // namespace sinew::raster
