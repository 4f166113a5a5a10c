// Comparing rendered images, and reading image files back (for tests and conformance checks).
#pragma once

#include <optional>
#include <string>

#include "raster/image.h"

namespace sinew::raster {

// Peak signal-to-noise ratio in dB of the two images as seen on white paper (each composited
// over white), over the R, G and B channels: 10 log10(255² / mean squared error). Identical
// images give +infinity; images of different sizes give 0.
double psnr(const Image& a, const Image& b);

// Reads any file OpenImageIO can (PNG, TIFF, JPEG, EXR, ...) as 8-bit RGBA, premultiplied,
// sRGB-encoded. Gray becomes RGB, missing alpha is opaque; EXR's linear light is encoded.
// nullopt when the file cannot be read or the image module cannot be loaded.
std::optional<Image> readImage(const std::string& path);

}  // namespace sinew::raster
