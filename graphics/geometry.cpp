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

std::vector<double> quadraticRootsInUnitInterval(double a, double b, double c) {
  std::vector<double> roots;
  auto keep = [&](double t) {
    if (t > 0 && t < 1) roots.push_back(t);
  };
  if (a != 0) {
    double disc = b * b - 4 * a * c;
    if (disc < 0) return roots;
    // The root of larger magnitude first, then the other from the product c / a: no cancellation.
    double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    keep(q / a);
    if (q != 0 && disc > 0) keep(c / q);
  } else if (b != 0) {
    keep(-c / b);
  }
  std::sort(roots.begin(), roots.end());
  return roots;
}

}  // namespace sinew::graphics
