#include "raster/transfer.h"

#include <cmath>
#include <memory>

namespace sinew::raster {

double srgbToLinear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

double linearToSrgb(double v) {
  return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
}

namespace {

std::unique_ptr<TransferTables> buildTables() {
  auto tables = std::make_unique<TransferTables>();
  for (int i = 0; i < 256; ++i) {
    tables->linear16FromEncoded8[i] =
        static_cast<uint16_t>(std::lround(srgbToLinear(i / 255.0) * 65535));
  }
  for (int i = 0; i < 65536; ++i) {
    double v = i / 65535.0;
    tables->linearFromEncoded16[i] = static_cast<float>(srgbToLinear(v));
    double encoded = linearToSrgb(v);
    tables->encoded8FromLinear16[i] = static_cast<uint8_t>(std::lround(encoded * 255));
    tables->encoded16FromLinear16[i] = static_cast<uint16_t>(std::lround(encoded * 65535));
  }
  return tables;
}

}  // namespace

const TransferTables& transferTables() {
  static const std::unique_ptr<TransferTables> tables = buildTables();
  return *tables;
}

}  // namespace sinew::raster
