#include "skeletal/speed_lines.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "skeletal/flatten.h"

namespace sinew::skeletal {

using graphics::Matrix;
using graphics::Path;
using graphics::Point;

namespace {

constexpr size_t kMaxLines = 100000;
constexpr int kSamplesPerCubic = 16;

Point bezier(const Point p[4], double t) {
  double s = 1 - t;
  return p[0] * (s * s * s) + p[1] * (3 * s * s * t) + p[2] * (3 * s * t * t) + p[3] * (t * t * t);
}

// The first `fraction` of a path of cubics, by arc length (measured on chords).
Path cutByLength(const Path& curve, double fraction) {
  std::vector<std::array<Point, 4>> cubics;
  for (const graphics::Segment& s : graphics::segmentsOf(curve)) {
    if (s.verb == graphics::Verb::Cubic) cubics.push_back({s.start, s.points[0], s.points[1], s.points[2]});
  }
  std::vector<double> lengths;
  double total = 0;
  for (const auto& c : cubics) {
    double l = 0;
    for (int i = 1; i <= kSamplesPerCubic; ++i) {
      l += graphics::length(bezier(c.data(), double(i) / kSamplesPerCubic) -
                            bezier(c.data(), double(i - 1) / kSamplesPerCubic));
    }
    lengths.push_back(l);
    total += l;
  }
  Path out;
  if (cubics.empty()) return out;
  out.moveTo(cubics.front()[0]);
  double remaining = std::clamp(fraction, 0.0, 1.0) * total;
  for (size_t i = 0; i < cubics.size(); ++i) {
    const auto& c = cubics[i];
    if (remaining >= lengths[i]) {
      out.cubicTo(c[1], c[2], c[3]);
      remaining -= lengths[i];
      continue;
    }
    double t = lengths[i] > 0 ? remaining / lengths[i] : 0;  // chord-length estimate of t
    if (t <= 0) break;
    // de Casteljau: the part of the cubic on [0, t].
    Point ab = graphics::lerp(c[0], c[1], t), bc = graphics::lerp(c[1], c[2], t);
    Point cd = graphics::lerp(c[2], c[3], t);
    Point abc = graphics::lerp(ab, bc, t), bcd = graphics::lerp(bc, cd, t);
    out.cubicTo(ab, abc, graphics::lerp(abc, bcd, t));
    break;
  }
  return out;
}

double signedArea(const std::vector<Polyline>& lines) {
  double area = 0;
  for (const Polyline& l : lines) {
    for (size_t i = 0; i < l.size(); ++i) area += graphics::cross(l[i], l[(i + 1) % l.size()]);
  }
  return area / 2;
}

SpeedLine makeLine(Point objectPoint, const std::vector<Matrix>& configurations,
                   const SpeedLineOptions& options, double lengthFraction) {
  std::vector<Point> positions;
  for (auto it = configurations.rbegin(); it != configurations.rend(); ++it) {
    positions.push_back(it->apply(objectPoint));
  }
  SpeedLine line;
  line.base = positions.front();
  line.trail = cutByLength(catmullRomPath(positions), lengthFraction);
  Point apex = line.trail.currentPoint();
  Point back = apex - line.base;
  double l = graphics::length(back);
  if (!(l > 0)) return line;
  Point across = graphics::leftNormal(back) * (0.5 * options.width / l);
  line.triangle.moveTo(line.base + across);
  line.triangle.lineTo(apex);
  line.triangle.lineTo(line.base - across);
  line.triangle.close();
  return line;
}

}  // namespace

Path catmullRomPath(const std::vector<Point>& points) {
  Path out;
  if (points.empty()) return out;
  out.moveTo(points.front());
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    Point p0 = points[i == 0 ? 0 : i - 1], p1 = points[i], p2 = points[i + 1];
    Point p3 = points[std::min(i + 2, points.size() - 1)];
    out.cubicTo(p1 + (p2 - p0) * (1.0 / 6), p2 - (p3 - p1) * (1.0 / 6), p2);
  }
  return out;
}

// Walks the flattened outline at the newest configuration; where the outward normal faces
// away from the motion (the trailing edge) it accumulates the distance covered across the
// motion, |step| sin(angle to the motion), and drops a base point every `spacing`.
std::vector<SpeedLine> speedLines(const Path& outline, const std::vector<Matrix>& configurations,
                                  const SpeedLineOptions& options, Budget& budget) {
  std::vector<SpeedLine> out;
  if (configurations.size() < 2 || !(options.spacing > 0) || !std::isfinite(options.spacing)) {
    return out;
  }
  const Matrix& newest = configurations.back();
  const Matrix& previous = configurations[configurations.size() - 2];
  std::vector<Polyline> lines = flattenForFill(outline, 0.01);
  std::vector<Polyline> placed = lines;
  for (Polyline& l : placed) {
    for (Point& p : l) p = newest.apply(p);
  }
  double orientation = signedArea(placed) >= 0 ? 1 : -1;  // outward normal = -orientation * left
  std::mt19937 random(options.seed);
  auto uniform = [&random] { return static_cast<double>(random()) / 4294967296.0; };
  double jitter = std::clamp(options.jitter, 0.0, 1.0);
  auto nextSpacing = [&] { return options.spacing * (1 + jitter * (uniform() - 0.5)); };
  double untilNext = nextSpacing() / 2;
  for (size_t li = 0; li < lines.size(); ++li) {
    const Polyline& object = lines[li];
    for (size_t i = 0; i < object.size(); ++i) {
      size_t j = (i + 1) % object.size();
      Point a = placed[li][i], b = placed[li][j];
      Point mid = graphics::lerp(object[i], object[j], 0.5);
      Point motion = newest.apply(mid) - previous.apply(mid);
      double speed = graphics::length(motion);
      Point step = b - a;
      Point outward = graphics::leftNormal(step) * -orientation;
      if (!(speed > 0) || graphics::dot(outward, motion) >= 0) continue;
      double acrossLength = std::fabs(graphics::cross(step, motion)) / speed;
      double covered = 0;
      while (covered + untilNext <= acrossLength && out.size() < kMaxLines) {
        // A trail is a cubic per configuration, and a triangle.
        if (!budget.spend(configurations.size() + 4)) return out;
        covered += untilNext;
        double t = covered / acrossLength;
        double fraction = options.length * (1 - jitter * uniform());
        out.push_back(
            makeLine(graphics::lerp(object[i], object[j], t), configurations, options, fraction));
        untilNext = nextSpacing();
      }
      untilNext -= acrossLength - covered;
    }
  }
  return out;
}

}  // namespace sinew::skeletal
