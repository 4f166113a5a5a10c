#include "paint/graphics_state.h"

#include <algorithm>
#include <cmath>

namespace sinew::paint {

double DeviceGraphicsState::flatnessTolerance() const {
  // setflat's value is in device pixels; sinew never flattens coarser than a quarter pixel so
  // antialiased edges stay smooth (large flatness values only speed up a printer).
  return std::clamp(flatness, 0.05, 0.25);
}

void DeviceGraphicsState::initGraphics(const Matrix& defaultMatrix) {
  ctm = defaultMatrix;
  path.clear();
  clip.reset();
  color = PaintColor();
  setDeviceColorFromPaint();
  tilePattern.reset();
  stroke = graphics::StrokeStyle();
  flatness = 1.0;
}

int DeviceSetup::pageWidthPixels() const {
  return widthPixels > 0 ? widthPixels : static_cast<int>(std::lround(pageWidthPoints * xResolution / 72.0));
}

int DeviceSetup::pageHeightPixels() const {
  return heightPixels > 0 ? heightPixels : static_cast<int>(std::lround(pageHeightPoints * yResolution / 72.0));
}

Matrix DeviceSetup::defaultMatrix() const {
  double sx = xResolution / 72.0, sy = yResolution / 72.0;
  Matrix m{sx, 0, 0, -sy, 0, static_cast<double>(pageHeightPixels())};
  return graphics::singlePrecision(concat(Matrix::translation(originOffset.x, originOffset.y), m));
}

}  // namespace sinew::paint
