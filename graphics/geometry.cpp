#include "graphics/geometry.h"

namespace sinew::graphics {

Matrix Matrix::rotation(double degrees) {
  double r = std::fmod(degrees, 360.0);
  if (r < 0) r += 360.0;
  double s, c;
  if (r == 0) { s = 0; c = 1; }
  else if (r == 90) { s = 1; c = 0; }
  else if (r == 180) { s = 0; c = -1; }
  else if (r == 270) { s = -1; c = 0; }
  else {
    double rad = degrees * M_PI / 180.0;
    s = std::sin(rad);
    c = std::cos(rad);
  }
  return {c, s, -s, c, 0, 0};
}

std::optional<Matrix> Matrix::inverted() const {
  double det = determinant();
  if (det == 0 || !std::isfinite(det)) return std::nullopt;
  Matrix m;
  m.a = d / det;
  m.b = -b / det;
  m.c = -c / det;
  m.d = a / det;
  m.tx = -(tx * m.a + ty * m.c);
  m.ty = -(tx * m.b + ty * m.d);
  return m;
}

Matrix concat(const Matrix& m, const Matrix& n) {
  return {m.a * n.a + m.b * n.c,   m.a * n.b + m.b * n.d,
          m.c * n.a + m.d * n.c,   m.c * n.b + m.d * n.d,
          m.tx * n.a + m.ty * n.c + n.tx, m.tx * n.b + m.ty * n.d + n.ty};
}

}  // namespace sinew::graphics
