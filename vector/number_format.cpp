#include "vector/number_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "graphics/stroke.h"

namespace sinew::vector {

void appendNumber(std::string& out, double value, int decimals) {
  decimals = std::clamp(decimals, 0, 9);
  if (std::isnan(value)) value = 0;
  value = std::clamp(value, -kLargestCoordinate, kLargestCoordinate);
  char buffer[48];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  if (ec != std::errc()) {  // cannot happen for clamped values; print something valid regardless
    out += '0';
    return;
  }
  char* last = end;
  if (std::find(buffer, end, '.') != end) {
    while (last[-1] == '0') --last;
    if (last[-1] == '.') --last;
  }
  std::string_view digits(buffer, static_cast<size_t>(last - buffer));
  if (digits == "-0") digits = "0";  // tiny negatives round to zero; "-0" is legal but not canonical
  out += digits;
}

std::string formatNumber(double value, int decimals) {
  std::string out;
  appendNumber(out, value, decimals);
  return out;
}

int decimalsMappedToPoints(const graphics::Matrix& toPoints) {
  const double scale = graphics::maxScale(toPoints);
  if (!(scale > 0) || !std::isfinite(scale)) return kPointDecimals;
  return std::clamp(int(std::ceil(kPointDecimals + std::log10(scale))), 0, 9);
}

int linearDecimals(const graphics::Matrix& m) {
  const double largest = std::max({std::abs(m.a), std::abs(m.b), std::abs(m.c), std::abs(m.d)});
  if (!(largest > 0) || !std::isfinite(largest)) return 0;
  return std::clamp(5 - int(std::floor(std::log10(largest))), 0, 9);
}

}  // namespace sinew::vector
