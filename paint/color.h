// Colours as the device sees them: the families of PostScript's colour spaces, a colour value in
// one of them, and the conversions to the device's RGB and back to what the current...color
// operators report. Nothing here knows PostScript objects: an Indexed space's lookup table is a
// byte span, and colours that come from a procedure (Separation, DeviceN, an Indexed lookup
// procedure) are converted by the caller, which runs the procedure.
#pragma once

#include <cstdint>
#include <span>

#include "graphics/display_list.h"

namespace sinew::paint {

using graphics::Color;

enum class ColorSpaceFamily : uint8_t { DeviceGray, DeviceRGB, DeviceCMYK, Indexed, Separation, Pattern };

// The number of components a colour of a device family has (1 for the others).
int deviceComponents(ColorSpaceFamily family);

struct PaintColor {
  ColorSpaceFamily family = ColorSpaceFamily::DeviceGray;
  float components[4] = {0, 0, 0, 0};
  int count = 1;
};

// A device-family colour (gray, RGB, CMYK) on the RGB device; components are clamped to 0..1.
// Separation colours without their tint transform paint as their tint's gray (1 - tint).
Color toDeviceRgb(const PaintColor& c);
// DeviceCMYK as Ghostscript paints it on an RGB device (through its default CMYK profile).
Color cmykToDeviceRgb(float c, float m, float y, float k);

// sethsbcolor and currenthsbcolor (components clamped to 0..1).
void hsbToRgb(double h, double s, double b, float rgb[3]);
void rgbToHsb(float r, float g, float b, double hsb[3]);

// What currentgray reports: the NTSC weights, 1 - min(1, gray + k) for CMYK, 0 in a Pattern
// space (as Ghostscript); `painted` is the device colour for the other families.
double reportedGray(const PaintColor& c, Color painted);
// What currentrgbcolor and currenthsbcolor report: for CMYK, PLRM's 1 - min(1, c + k) as in gs,
// although gs paints CMYK through its ICC profile; black in a Pattern space.
Color reportedRgb(const PaintColor& c, Color painted);
// What currentcmykcolor reports: the colour itself in CMYK, 0 0 0 1-gray for gray, otherwise the
// complement of the painted RGB with no black (gs's black generation is {pop 0}).
void reportedCmyk(const PaintColor& c, Color painted, float cmyk[4]);

// An Indexed space's table: hival + 1 entries of `baseComponents` bytes in the base family.
struct IndexedLookup {
  ColorSpaceFamily baseFamily = ColorSpaceFamily::DeviceGray;
  int baseComponents = 1;
  int hival = 0;
  std::span<const uint8_t> table;

  // The entry a colour value selects: rounded half up, then clamped to 0..hival (as gs).
  int indexOf(double value) const;
  // The base colour of entry `index` (missing table bytes read as 0).
  PaintColor entry(int index) const;
};

}  // namespace sinew::paint
