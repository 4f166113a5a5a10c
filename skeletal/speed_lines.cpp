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

// The trail as a polyline: the ends of its cubics, and kSamplesPerCubic points along each when
// it bends (with two configurations the trail is straight: its two ends).
Polyline trailPoints(const Path& trail, bool straight) {
  Polyline out{trail.points().empty() ? Point{} : trail.points().front()};
  for (const graphics::Segment& s : graphics::segmentsOf(trail)) {
    if (s.verb != graphics::Verb::Cubic) continue;
    Point c[4] = {s.start, s.points[0], s.points[1], s.points[2]};
    for (int i = straight ? kSamplesPerCubic : 1; i <= kSamplesPerCubic; ++i) {
      out.push_back(bezier(c, double(i) / kSamplesPerCubic));
    }
  }
  return out;
}

// A line's shape: `width` across the trail at its base, narrowing linearly with the length
// along the trail to a point at its end, so it bends with the trajectory.
Path taperedTrail(const Polyline& points, double width) {
  std::vector<double> along{0};
  for (size_t i = 1; i < points.size(); ++i) {
    along.push_back(along.back() + graphics::length(points[i] - points[i - 1]));
  }
  Path out;
  double total = along.back();
  if (!(total > 0)) return out;
  std::vector<Point> left, right;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    Point before = points[i == 0 ? 0 : i - 1], after = points[i + 1];
    Point direction = after - before;
    double l = graphics::length(direction);
    if (!(l > 0)) continue;
    Point across = graphics::leftNormal(direction) * (0.5 * width * (1 - along[i] / total) / l);
    left.push_back(points[i] + across);
    right.push_back(points[i] - across);
  }
  if (left.empty()) return out;
  out.moveTo(left.front());
  for (size_t i = 1; i < left.size(); ++i) out.lineTo(left[i]);
  out.lineTo(points.back());
  for (size_t i = right.size(); i-- > 0;) out.lineTo(right[i]);
  out.close();
  return out;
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
  line.triangle = taperedTrail(trailPoints(line.trail, positions.size() == 2), options.width);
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
std::vector<SpeedLine> speedLines(const std::vector<Path>& parts,
                                  const std::vector<Matrix>& configurations,
                                  const SpeedLineOptions& options, Budget& budget) {
  std::vector<SpeedLine> out;
  if (configurations.size() < 2 || !(options.spacing > 0) || !std::isfinite(options.spacing)) {
    return out;
  }
  const Matrix& newest = configurations.back();
  const Matrix& previous = configurations[configurations.size() - 2];
  std::vector<Polyline> lines;
  std::vector<size_t> partOf;
  std::vector<double> orientationOf;  // outward normal = -orientation * left, per part
  for (size_t part = 0; part < parts.size(); ++part) {
    std::vector<Polyline> flattened = flattenForFill(parts[part], 0.01);
    std::vector<Polyline> placed = flattened;
    for (Polyline& l : placed) {
      for (Point& p : l) p = newest.apply(p);
    }
    double orientation = signedArea(placed) >= 0 ? 1 : -1;
    for (Polyline& l : flattened) {
      lines.push_back(std::move(l));
      partOf.push_back(part);
      orientationOf.push_back(orientation);
    }
  }
  // A trail is a cubic per configuration; its tapered shape a triangle, or along a bending
  // trail two sides of kSamplesPerCubic segments per cubic.
  size_t cubics = configurations.size() - 1;
  size_t lineCost = cubics + 5 + (cubics > 1 ? 2 * kSamplesPerCubic * cubics : 0);
  std::mt19937 random(options.seed);
  auto uniform = [&random] { return static_cast<double>(random()) / 4294967296.0; };
  double jitter = std::clamp(options.jitter, 0.0, 1.0);
  auto nextSpacing = [&] { return options.spacing * (1 + jitter * (uniform() - 0.5)); };
  double untilNext = nextSpacing() / 2;
  for (size_t li = 0; li < lines.size(); ++li) {
    const Polyline& object = lines[li];
    for (size_t i = 0; i < object.size(); ++i) {
      size_t j = (i + 1) % object.size();
      Point a = newest.apply(object[i]), b = newest.apply(object[j]);
      Point mid = graphics::lerp(object[i], object[j], 0.5);
      Point motion = newest.apply(mid) - previous.apply(mid);
      double speed = graphics::length(motion);
      Point step = b - a;
      Point outward = graphics::leftNormal(step) * -orientationOf[li];
      if (!(speed > 0) || graphics::dot(outward, motion) >= 0) continue;
      double acrossLength = std::fabs(graphics::cross(step, motion)) / speed;
      double covered = 0;
      while (covered + untilNext <= acrossLength && out.size() < kMaxLines) {
        if (!budget.spend(lineCost)) return out;
        covered += untilNext;
        double t = covered / acrossLength;
        double fraction = options.length * (1 - jitter * uniform());
        out.push_back(
            makeLine(graphics::lerp(object[i], object[j], t), configurations, options, fraction));
        out.back().part = partOf[li];
        untilNext = nextSpacing();
      }
      untilNext -= acrossLength - covered;
    }
  }
  return out;
}

}  // namespace sinew::skeletal
