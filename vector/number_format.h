// Numbers as PDF, PostScript and SVG want them: fixed decimals with trailing zeros trimmed,
// independent of the C locale, so the same value always prints as the same bytes.
#pragma once

#include <string>

#include "graphics/geometry.h"

namespace sinew::vector {

// Coordinates beyond this are clamped: readers use floats or worse, and such points are far
// outside any page anyway.
inline constexpr double kLargestCoordinate = 1e9;

// Appends `value` rounded to `decimals` places (0..9), trimmed ("1.5", "-2", "0"); NaN prints as 0,
// magnitudes above kLargestCoordinate are clamped.
void appendNumber(std::string& out, double value, int decimals);
std::string formatNumber(double value, int decimals);

// Page coordinates are written in points to a hundredth (a 7200th of an inch).
inline constexpr int kPointDecimals = 2;
// The decimals a coordinate needs to land within half a hundredth of a point once `toPoints`
// maps it: more the more toPoints stretches.
int decimalsMappedToPoints(const graphics::Matrix& toPoints);
// Decimals for the linear part (a b c d) of a matrix: five significant digits of its largest entry.
int linearDecimals(const graphics::Matrix& m);

}  // namespace sinew::vector
