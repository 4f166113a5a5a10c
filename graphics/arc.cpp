#include "graphics/arc.h"

#include <cmath>

namespace sinew::graphics {

namespace {

constexpr int kMaxArcPieces = 1 << 16;

bool allFinite(std::initializer_list<double> values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

void moveOrLineTo(Path& path, Point p) {
  if (path.hasCurrentPoint()) path.lineTo(p);
  else path.moveTo(p);
}

// One cubic from angle `from` to angle `to` (|to - from| <= 90); the path is already at `from`.
void appendArcPiece(Path& path, const Matrix& ctm, Point center, double radius, double from, double to) {
  double s0, c0, s1, c1;
  sinCosDegrees(from, s0, c0);
  sinCosDegrees(to, s1, c1);
  // The classic control distance (4/3) tan(sweep/4) r, signed with the sweep.
  double k = radius * (4.0 / 3.0) * std::tan((to - from) * (M_PI / 180.0) / 4);
  Point p0 = center + Point{c0, s0} * radius;
  Point p3 = center + Point{c1, s1} * radius;
  Point control1 = p0 + Point{-s0, c0} * k;
  Point control2 = p3 - Point{-s1, c1} * k;
  path.cubicTo(ctm.apply(control1), ctm.apply(control2), ctm.apply(p3));
}

}  // namespace

void sinCosDegrees(double degrees, double& sine, double& cosine) {
  double r = std::fmod(degrees, 360.0);
  if (r < 0) r += 360.0;
  if (r == 0) { sine = 0; cosine = 1; }
  else if (r == 90) { sine = 1; cosine = 0; }
  else if (r == 180) { sine = 0; cosine = -1; }
  else if (r == 270) { sine = -1; cosine = 0; }
  else {
    sine = std::sin(r * (M_PI / 180.0));
    cosine = std::cos(r * (M_PI / 180.0));
  }
}

bool appendArc(Path& path, const Matrix& ctm, Point center, double radius, double angle1, double angle2,
               ArcDirection direction) {
  if (!allFinite({center.x, center.y, radius, angle1, angle2})) return false;
  if (radius < 0) {
    radius = -radius;
    angle1 += 180;
    angle2 += 180;
  }
  // sign = +1 counter-clockwise; the sweep is made to go in that direction, without a loop so that
  // huge angles cannot hang.
  double sign = direction == ArcDirection::CounterClockwise ? 1 : -1;
  double sweep = (angle2 - angle1) * sign;
  if (!std::isfinite(sweep)) return false;
  if (sweep < 0) sweep += 360 * std::ceil(-sweep / 360);
  if (sweep < 0) sweep += 360;  // rounding in the line above
  if (sweep > 90 * kMaxArcPieces) sweep = std::fmod(sweep, 360.0) + 360.0 * (kMaxArcPieces / 8);
  double end = angle1 + sign * sweep;

  double s, c;
  sinCosDegrees(angle1, s, c);
  moveOrLineTo(path, ctm.apply(center + Point{c, s} * radius));
  if (sweep == 0) {
    appendArcPiece(path, ctm, center, radius, angle1, angle1);
    return true;
  }
  // Pieces end at multiples of 90 degrees, so full quadrants come out exact.
  double angle = angle1;
  double boundary = sign > 0 ? std::floor(angle1 / 90) * 90 + 90 : std::ceil(angle1 / 90) * 90 - 90;
  // The count bound also ends the loop where angles are so large that adding 90 changes nothing.
  for (int pieces = 0; (boundary - end) * sign < 0 && pieces < kMaxArcPieces; ++pieces) {
    appendArcPiece(path, ctm, center, radius, angle, boundary);
    angle = boundary;
    boundary += 90 * sign;
  }
  appendArcPiece(path, ctm, center, radius, angle, end);
  return true;
}

std::optional<ArcTangents> appendArcTo(Path& path, const Matrix& ctm, Point current, Point p1, Point p2,
                                       double radius) {
  if (!allFinite({current.x, current.y, p1.x, p1.y, p2.x, p2.y, radius})) return std::nullopt;
  Point d0 = current - p1;
  Point d2 = p2 - p1;
  double squared0 = dot(d0, d0), squared2 = dot(d2, d2);
  if (squared0 == 0 || squared2 == 0) return std::nullopt;
  double sinLike = cross(d2, d0);
  if (sinLike == 0) {  // collinear: PLRM says just a lineto p1
    moveOrLineTo(path, ctm.apply(p1));
    return ArcTangents{p1, p1};
  }
  // Distance from p1 to either tangent point: r / tan(half the angle at p1), without trigonometry.
  double denominator = std::sqrt(squared0 * squared2) - dot(d0, d2);
  double distance = std::fabs(radius * sinLike / denominator);
  double l0 = distance / std::sqrt(squared0), l2 = distance / std::sqrt(squared2);
  if (radius < 0) {
    l0 = -l0;
    l2 = -l2;
  }
  Point t1 = p1 + d0 * l0;
  Point t2 = p1 + d2 * l2;
  if (!allFinite({t1.x, t1.y, t2.x, t2.y})) return std::nullopt;
  moveOrLineTo(path, ctm.apply(t1));
  // The arc's control points lie on the tangents towards p1, at the fraction of the way that the
  // classic (4/3) tan(sweep/4) construction gives; written with tan(sweep/2) = |t1 - p1| / r.
  double squaredTangent = dot(t1 - p1, t1 - p1);
  double fraction = 0;
  if (squaredTangent < radius * radius * 1e8)
    fraction = (4.0 / 3.0) / (1 + std::sqrt(1 + squaredTangent / (radius * radius)));
  path.cubicTo(ctm.apply(lerp(t1, p1, fraction)), ctm.apply(lerp(t2, p1, fraction)), ctm.apply(t2));
  return ArcTangents{t1, t2};
}

}  // namespace sinew::graphics
