#include "paint/color.h"

#include <algorithm>
#include <cmath>

namespace sinew::paint {

int deviceComponents(ColorSpaceFamily family) {
  switch (family) {
    case ColorSpaceFamily::DeviceRGB: return 3;
    case ColorSpaceFamily::DeviceCMYK: return 4;
    default: return 1;
  }
}

namespace {

float clamp01(float v) { return std::clamp(v, 0.0f, 1.0f); }

}  // namespace

Color toDeviceRgb(const PaintColor& c) {
  switch (c.family) {
    case ColorSpaceFamily::DeviceRGB:
      return {clamp01(c.components[0]), clamp01(c.components[1]), clamp01(c.components[2])};
    case ColorSpaceFamily::DeviceCMYK:
      return cmykToDeviceRgb(c.components[0], c.components[1], c.components[2], c.components[3]);
    case ColorSpaceFamily::Separation: {
      float g = 1 - clamp01(c.components[0]);
      return {g, g, g};
    }
    default: {
      float g = clamp01(c.components[0]);
      return {g, g, g};
    }
  }
}

void hsbToRgb(double h, double s, double b, float out[3]) {
  h = std::clamp(h, 0.0, 1.0);
  s = std::clamp(s, 0.0, 1.0);
  b = std::clamp(b, 0.0, 1.0);
  double h6 = h * 6.0;
  int i = static_cast<int>(std::floor(h6));
  double f = h6 - i;
  double p = b * (1 - s), q = b * (1 - s * f), t = b * (1 - s * (1 - f));
  double r, g, bl;
  switch (i % 6) {
    case 0: r = b; g = t; bl = p; break;
    case 1: r = q; g = b; bl = p; break;
    case 2: r = p; g = b; bl = t; break;
    case 3: r = p; g = q; bl = b; break;
    case 4: r = t; g = p; bl = b; break;
    default: r = b; g = p; bl = q; break;
  }
  out[0] = static_cast<float>(r);
  out[1] = static_cast<float>(g);
  out[2] = static_cast<float>(bl);
}

void rgbToHsb(float r, float g, float b, double out[3]) {
  double mx = std::max({r, g, b}), mn = std::min({r, g, b});
  double delta = mx - mn, h = 0;
  if (delta > 0) {
    if (mx == r) h = (g - b) / delta;
    else if (mx == g) h = 2 + (b - r) / delta;
    else h = 4 + (r - g) / delta;
    h /= 6;
    if (h < 0) h += 1;
  }
  out[0] = h;
  out[1] = mx > 0 ? delta / mx : 0;
  out[2] = mx;
}

double reportedGray(const PaintColor& c, Color painted) {
  const float* v = c.components;
  switch (c.family) {
    case ColorSpaceFamily::Pattern:
      return 0;
    case ColorSpaceFamily::DeviceRGB:
      return 0.3 * v[0] + 0.59 * v[1] + 0.11 * v[2];
    case ColorSpaceFamily::DeviceCMYK:
      return 1.0 - std::min(1.0, 0.3 * v[0] + 0.59 * v[1] + 0.11 * v[2] + v[3]);
    default:
      return painted.r;
  }
}

Color reportedRgb(const PaintColor& c, Color painted) {
  if (c.family == ColorSpaceFamily::Pattern) return {0, 0, 0};
  if (c.family != ColorSpaceFamily::DeviceCMYK) return painted;
  const float* v = c.components;
  auto channel = [&](int i) { return 1 - std::min(1.0f, clamp01(v[i]) + v[3]); };
  return {channel(0), channel(1), channel(2)};
}

void reportedCmyk(const PaintColor& c, Color painted, float out[4]) {
  if (c.family == ColorSpaceFamily::DeviceCMYK) {
    std::copy(c.components, c.components + 4, out);
    return;
  }
  if (c.family == ColorSpaceFamily::DeviceGray) {
    out[0] = out[1] = out[2] = 0;
    out[3] = 1 - c.components[0];
    return;
  }
  // Ghostscript's default black generation and undercolour removal are {pop 0}.
  out[0] = 1 - painted.r;
  out[1] = 1 - painted.g;
  out[2] = 1 - painted.b;
  out[3] = 0;
}

int IndexedLookup::indexOf(double value) const {
  double rounded = std::floor(value + 0.5);
  if (!(rounded >= 0)) return 0;  // NaN too
  return rounded > hival ? hival : static_cast<int>(rounded);
}

PaintColor IndexedLookup::entry(int index) const {
  PaintColor out;
  out.family = baseFamily;
  out.count = baseComponents;
  for (int k = 0; k < baseComponents && k < 4; ++k) {
    size_t pos = static_cast<size_t>(index) * baseComponents + k;
    out.components[k] = pos < table.size() ? table[pos] / 255.0f : 0;
  }
  return out;
}

}  // namespace sinew::paint
