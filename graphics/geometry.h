// Points and affine matrices in PostScript's convention.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace sinew::graphics {

struct Point {
  double x = 0, y = 0;
  friend Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
  friend Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
  friend Point operator*(Point a, double s) { return {a.x * s, a.y * s}; }
  friend Point operator*(double s, Point a) { return {a.x * s, a.y * s}; }
  friend bool operator==(Point a, Point b) { return a.x == b.x && a.y == b.y; }
};

inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
inline double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
inline double length(Point a) { return std::hypot(a.x, a.y); }
inline Point lerp(Point a, Point b, double t) { return a + (b - a) * t; }
// The left normal: +y for a vector along +x.
inline Point leftNormal(Point a) { return {-a.y, a.x}; }

// The PostScript matrix [a b c d tx ty]: x' = a x + c y + tx, y' = b x + d y + ty.
struct Matrix {
  double a = 1, b = 0, c = 0, d = 1, tx = 0, ty = 0;

  static Matrix translation(double x, double y) { return {1, 0, 0, 1, x, y}; }
  static Matrix scaling(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
  // Rotation by `degrees` counter-clockwise; exact for multiples of 90, as PostScript users expect.
  static Matrix rotation(double degrees);

  Point apply(Point p) const { return {a * p.x + c * p.y + tx, b * p.x + d * p.y + ty}; }
  Point applyDelta(Point p) const { return {a * p.x + c * p.y, b * p.x + d * p.y}; }
  double determinant() const { return a * d - b * c; }
  std::optional<Matrix> inverted() const;
  bool isIdentity() const { return a == 1 && b == 0 && c == 0 && d == 1 && tx == 0 && ty == 0; }

  friend bool operator==(const Matrix&, const Matrix&) = default;
};

// The bounds of the box lo..hi's four corners after `map` (a transform, or an inverse one).
template <typename Map>
void mappedBounds(Point lo, Point hi, Map&& map, Point& outLo, Point& outHi) {
  const Point corners[4] = {map(lo), map(Point{lo.x, hi.y}), map(Point{hi.x, lo.y}), map(hi)};
  outLo = outHi = corners[0];
  for (Point c : corners) {
    outLo = {std::min(outLo.x, c.x), std::min(outLo.y, c.y)};
    outHi = {std::max(outHi.x, c.x), std::max(outHi.y, c.y)};
  }
}

// The roots of a t^2 + b t + c strictly between 0 and 1, in increasing order (a double root once).
std::vector<double> quadraticRootsInUnitInterval(double a, double b, double c);

// PostScript's concatmatrix order: the result maps a point through `first`, then `second`.
Matrix concat(const Matrix& first, const Matrix& second);

// v rounded to single precision, as Ghostscript's floats hold it. (volatile: g++ -O2 would
// otherwise fold a double -> float -> double round trip away.)
inline float toSingle(double v) {
  volatile float f = static_cast<float>(v);
  return f;
}

// The matrix at single precision, as Ghostscript holds the CTM (so that its digits print the same).
inline Matrix singlePrecision(const Matrix& m) {
  return {toSingle(m.a), toSingle(m.b), toSingle(m.c), toSingle(m.d), toSingle(m.tx), toSingle(m.ty)};
}

}  // namespace sinew::graphics
