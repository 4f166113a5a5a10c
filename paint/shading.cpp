#include "paint/shading.h"

#include <algorithm>
#include <cmath>

#include "graphics/arc.h"
#include "graphics/path_ops.h"
#include "paint/tiling.h"

namespace sinew::paint {

Color Shading::colorAt(double t) const { return colorOf(&t); }

Color Shading::colorOf(const double* inputs) const {
  PaintColor c = space;
  double values[4] = {0, 0, 0, 0};
  if (functions.empty()) {
    std::copy(inputs, inputs + std::min(space.count, 4), values);
  } else if (functions.size() == 1) {
    functions[0].evaluate(inputs, values);
  } else {
    for (size_t i = 0; i < functions.size() && i < 4; ++i) functions[i].evaluate(inputs, &values[i]);
  }
  for (int i = 0; i < c.count && i < 4; ++i)  // 0^-1 and the like make no colour: 0
    c.components[i] = std::isfinite(values[i]) ? static_cast<float>(values[i]) : 0.0f;
  return toDeviceRgb(c);
}

namespace {

// What the bands of one shading paint into: the painted path under the current clip.
struct BandPainter {
  PagePainter& painter;
  std::shared_ptr<const ClipChain> region;
  const Matrix& toDevice;
  void fill(const Path& shadingSpacePath, Color color, graphics::FillRule rule = graphics::FillRule::NonZero) {
    painter.fillPathWithColor(region, shadingSpacePath.transformed(toDevice), rule, color);
  }
};

double parameterAt(const Shading& s, double along) { return s.domain[0] + along * (s.domain[1] - s.domain[0]); }

// How many 1/255 steps the colour takes from one end of the domain to the other (the largest
// channel's, summed over 256 samples): more bands than that would paint no new colour.
double colorSteps(const Shading& s) {
  constexpr int kSamples = 256;
  double steps = 0;
  Color last = s.colorAt(parameterAt(s, 0));
  for (int i = 1; i <= kSamples; ++i) {
    Color c = s.colorAt(parameterAt(s, static_cast<double>(i) / kSamples));
    steps += 255 * std::max({std::fabs(c.r - last.r), std::fabs(c.g - last.g), std::fabs(c.b - last.b)});
    last = c;
  }
  return steps;
}

// One band per device pixel of the shading's length, or per step of its colour if fewer.
int bandCount(const Shading& s, double deviceLength) {
  double n = std::min(deviceLength, colorSteps(s) + 1);
  if (!std::isfinite(n)) return kMaxShadingBands;
  return std::clamp(static_cast<int>(std::ceil(n)), 1, kMaxShadingBands);
}

// Axial: the bands are strips across the axis in shading space, from `along` a to b (0 and 1 are
// the ends of the axis), as wide as the painted box reaches across.
void paintAxial(BandPainter& out, const Shading& s, Point lo, Point hi) {
  Point p0{s.coords[0], s.coords[1]}, p1{s.coords[2], s.coords[3]};
  Point axis = p1 - p0;
  double length2 = axis.x * axis.x + axis.y * axis.y;
  if (!(length2 > 0)) return;
  Point normal{-axis.y, axis.x};
  double aMin = 1e300, aMax = -1e300, wMin = 1e300, wMax = -1e300;
  for (Point q : {lo, hi, Point{lo.x, hi.y}, Point{hi.x, lo.y}}) {
    Point d = q - p0;
    double a = (d.x * axis.x + d.y * axis.y) / length2, w = (d.x * normal.x + d.y * normal.y) / length2;
    aMin = std::min(aMin, a), aMax = std::max(aMax, a), wMin = std::min(wMin, w), wMax = std::max(wMax, w);
  }
  auto strip = [&](double a, double b) {
    Path p;
    auto at = [&](double along, double across) {
      return Point{p0.x + along * axis.x + across * normal.x, p0.y + along * axis.y + across * normal.y};
    };
    p.moveTo(at(a, wMin));
    p.lineTo(at(b, wMin));
    p.lineTo(at(b, wMax));
    p.lineTo(at(a, wMax));
    p.close();
    return p;
  };
  if (s.extend[0] && aMin < 0) out.fill(strip(aMin, 0), s.colorAt(s.domain[0]));
  double a0 = std::max(0.0, aMin), a1 = std::min(1.0, aMax);
  if (a0 < a1) {
    double deviceLength = (a1 - a0) * std::hypot(out.toDevice.applyDelta(axis).x, out.toDevice.applyDelta(axis).y);
    int n = bandCount(s, deviceLength);
    double step = (a1 - a0) / n;
    for (int i = 0; i < n; ++i) {
      double a = a0 + i * step, b = std::min(a1, a + 2 * step);  // into the next band: no seam
      out.fill(strip(a, b), s.colorAt(parameterAt(s, a + step / 2)));
    }
  }
  if (s.extend[1] && aMax > 1) out.fill(strip(1, aMax), s.colorAt(s.domain[1]));
}


void appendCircle(Path& p, Point center, double radius) {
  graphics::appendArc(p, Matrix(), center, radius, 0, 360, graphics::ArcDirection::CounterClockwise);
  p.close();
}

// Radial: bands from the largest circle to the smallest, each painted over the last, with the
// larger end's extension first (the whole box) and the smaller end's last (its disc). A band is
// the ring between its circle and the circle two bands further in (reaching into the next band:
// no seam), even-odd filled; where the circles do not nest (a cone), a whole disc.
void paintRadial(BandPainter& out, const Shading& s, Point lo, Point hi) {
  Point c0{s.coords[0], s.coords[1]}, c1{s.coords[3], s.coords[4]};
  double r0 = s.coords[2], r1 = s.coords[5];
  if (r0 < 0 || r1 < 0 || (r0 == 0 && r1 == 0)) return;
  bool growing = r1 >= r0;  // the circle at along = 1 is the larger
  double largeEnd = growing ? 1 : 0, smallEnd = 1 - largeEnd;
  auto circle = [&](double along, Point& center) {
    center = {c0.x + along * (c1.x - c0.x), c0.y + along * (c1.y - c0.y)};
    return r0 + along * (r1 - r0);
  };
  if (s.extend[growing ? 1 : 0]) {
    Path box;
    graphics::appendRect(box, Matrix(), lo.x, lo.y, hi.x - lo.x, hi.y - lo.y);
    out.fill(box, s.colorAt(parameterAt(s, largeEnd)));
  }
  Point unit = out.toDevice.applyDelta({1, 0}), unitY = out.toDevice.applyDelta({0, 1});
  double scale = std::max(std::hypot(unit.x, unit.y), std::hypot(unitY.x, unitY.y));
  double centerTravel = std::hypot(c1.x - c0.x, c1.y - c0.y);
  int n = bandCount(s, (std::fabs(r1 - r0) + centerTravel) * scale);
  double step = (smallEnd - largeEnd) / n;  // from the large end towards the small one
  for (int i = 0; i < n; ++i) {
    double along = largeEnd + i * step;
    double inner = i + 2 <= n ? along + 2 * step : smallEnd;
    Point center, innerCenter;
    double r = circle(along, center), ri = circle(inner, innerCenter);
    if (r <= 0) continue;
    Path band;
    appendCircle(band, center, r);
    bool ring = ri > 0 && std::hypot(center.x - innerCenter.x, center.y - innerCenter.y) + ri < r;
    if (ring) appendCircle(band, innerCenter, ri);
    out.fill(band, s.colorAt(parameterAt(s, along + step / 2)), ring ? graphics::FillRule::EvenOdd
                                                                      : graphics::FillRule::NonZero);
  }
  Point center;
  double r = circle(smallEnd, center);
  if (s.extend[growing ? 0 : 1] && r > 0) {
    Path end;
    appendCircle(end, center, r);
    out.fill(end, s.colorAt(parameterAt(s, smallEnd)));
  }
}

std::shared_ptr<ClipChain> clipInside(std::shared_ptr<const ClipChain> parent, Path devicePath, graphics::FillRule rule) {
  auto region = std::make_shared<ClipChain>();
  region->depth = parent ? parent->depth + 1 : 1;
  region->parent = std::move(parent);
  region->path = std::move(devicePath);
  region->rule = rule;
  return region;
}

// Types 1 and 4-7: the image of the shading over the painted box, under its outline.
void paintAsImage(PagePainter& painter, const Shading& shading, const Matrix& toDevice,
                  std::shared_ptr<const ClipChain> region, Point lo, Point hi) {
  int x0 = static_cast<int>(std::floor(lo.x)), y0 = static_cast<int>(std::floor(lo.y));
  int x1 = static_cast<int>(std::ceil(hi.x)), y1 = static_cast<int>(std::ceil(hi.y));
  if (x1 <= x0 || y1 <= y0) return;
  painter.checkMemory(static_cast<size_t>(x1 - x0) * static_cast<size_t>(y1 - y0) * 4);
  ShadingImage picture = shadingImage(shading, toDevice, x0, y0, x1, y1);
  if (picture.outline.empty() || picture.image.width == 0) return;
  painter.checkMemory(picture.image.samples.size() + pathBytes(picture.outline));
  painter.addImage(clipInside(std::move(region), std::move(picture.outline), graphics::FillRule::NonZero),
                   std::move(picture.image));
}

}  // namespace

void paintShading(PagePainter& painter, const Shading& shading, const Matrix& toDevice,
                  const DeviceGraphicsState& state, const Path& devicePath, graphics::FillRule rule,
                  bool withBackground) {
  auto inverse = toDevice.inverted();
  Point deviceLo, deviceHi;
  if (!inverse || !paintedBox(painter, state, devicePath, deviceLo, deviceHi)) return;
  std::shared_ptr<const ClipChain> region = clipInside(state.clip, devicePath, rule);
  if (shading.hasBBox) {
    Path box;
    const double* b = shading.bbox;
    graphics::appendRect(box, Matrix(), b[0], b[1], b[2] - b[0], b[3] - b[1]);
    region = clipInside(region, box.transformed(toDevice), graphics::FillRule::NonZero);
  }
  if (withBackground && shading.hasBackground) {  // within the BBox too, as gs paints it
    Path all;
    graphics::appendRect(all, Matrix(), deviceLo.x, deviceLo.y, deviceHi.x - deviceLo.x, deviceHi.y - deviceLo.y);
    painter.fillPathWithColor(region, all, graphics::FillRule::NonZero, shading.background);
  }
  if (shading.type == 1 || shading.type >= 4) {
    paintAsImage(painter, shading, toDevice, region, deviceLo, deviceHi);
    return;
  }
  if (shading.functions.empty()) return;
  Point lo, hi;  // the painted box in shading space
  graphics::mappedBounds(deviceLo, deviceHi, [&](Point d) { return inverse->apply(d); }, lo, hi);
  BandPainter out{painter, region, toDevice};
  if (shading.type == 2) paintAxial(out, shading, lo, hi);
  else paintRadial(out, shading, lo, hi);
}

}  // namespace sinew::paint
