#include "skeletal/effective_picture.h"

#include <algorithm>
#include <cmath>

#include "skeletal/flatten.h"
#include "skeletal/interpolation.h"

namespace sinew::skeletal {

namespace {

// A copy of `shape` with its points replaced, verb by verb.
Path withPoints(const Path& shape, const std::vector<Point>& points) {
  Path out;
  size_t next = 0;
  for (graphics::Verb verb : shape.verbs()) {
    switch (verb) {
      case graphics::Verb::Move: out.moveTo(points[next++]); break;
      case graphics::Verb::Line: out.lineTo(points[next++]); break;
      case graphics::Verb::Cubic:
        out.cubicTo(points[next], points[next + 1], points[next + 2]);
        next += 3;
        break;
      case graphics::Verb::Close: out.close(); break;
    }
  }
  return out;
}

const Path& elementPath(const PictureElement& e) {
  return std::holds_alternative<FleshItem>(e) ? std::get<FleshItem>(e).path
                                              : std::get<SubStrokeApplication>(e).path;
}

Path& elementPath(PictureElement& e) {
  return std::holds_alternative<FleshItem>(e) ? std::get<FleshItem>(e).path
                                              : std::get<SubStrokeApplication>(e).path;
}

Path blendPaths(const std::vector<const Path*>& paths, const std::vector<double>& weights) {
  std::vector<Point> points(paths.front()->points().size(), Point{0, 0});
  for (size_t j = 0; j < paths.size(); ++j) {
    const auto& source = paths[j]->points();
    for (size_t i = 0; i < points.size(); ++i) points[i] = points[i] + source[i] * weights[j];
  }
  return withPoints(*paths.front(), points);
}

PictureElement blendElement(const Picture& base, const std::vector<const Picture*>& pictures,
                            size_t index, const std::vector<double>& weights) {
  std::vector<const Path*> paths;
  for (const Picture* p : pictures) {
    paths.push_back(&elementPath((*p)[index]));
  }
  // Paint and names come from the base picture; geometry, widths and shears are blended.
  PictureElement out = base[index];
  if (auto* item = std::get_if<FleshItem>(&out)) {
    item->path = blendPaths(paths, weights);
    return out;
  }
  auto& sub = std::get<SubStrokeApplication>(out);
  sub.path = blendPaths(paths, weights);
  std::fill(sub.width.values.begin(), sub.width.values.end(), 0.0);
  sub.shearDegrees = 0;
  for (size_t j = 0; j < pictures.size(); ++j) {
    const auto& source = std::get<SubStrokeApplication>((*pictures[j])[index]);
    for (size_t w = 0; w < sub.width.values.size(); ++w) {
      sub.width.values[w] += source.width.values[w] * weights[j];
    }
    sub.shearDegrees += source.shearDegrees * weights[j];
  }
  return out;
}

Picture blendExamples(const StrokeDefinition& definition, double k) {
  std::vector<std::pair<double, const Picture*>> examples{{1.0, &definition.picture}};
  for (const Example& e : definition.examples) examples.push_back({e.k, &e.picture});
  std::sort(examples.begin(), examples.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> knots;
  std::vector<const Picture*> pictures;
  for (const auto& [knot, picture] : examples) {
    knots.push_back(knot);
    pictures.push_back(picture);
  }
  std::vector<double> weights = exampleWeights(knots, k, definition.interpolation);
  Picture out;
  out.reserve(definition.picture.size());
  for (size_t i = 0; i < definition.picture.size(); ++i) {
    out.push_back(blendElement(definition.picture, pictures, i, weights));
  }
  return out;
}

// Points inside an anchor region move toward the region's origin along the backbone by 1/k,
// so what they draw keeps the proportions of aspect factor 1.
void anchorPath(Path& path, const std::vector<std::vector<Polyline>>& regions,
                const StrokeDefinition& definition, double k) {
  Point direction = definition.backbone1 - definition.backbone0;
  direction = direction * (1 / graphics::length(direction));
  std::vector<Point> points = path.points();
  bool moved = false;
  for (Point& p : points) {
    for (size_t r = 0; r < regions.size(); ++r) {
      if (windingNumber(regions[r], p) == 0) continue;
      Point origin = definition.anchors[r].origin;
      double along = graphics::dot(p - origin, direction);
      p = p + direction * (along / k - along);
      moved = true;
      break;
    }
  }
  if (moved) path = withPoints(path, points);
}

// With examples, the picture is blended in a box k times as long. A point that the base picture
// has inside an anchor region ignores the examples: it keeps its base position relative to the
// region's origin, and the origin moves as the box stretches (its distance along the backbone
// from B0 times k). Outside the regions the examples decide.
void anchorInBlend(Path& blended, const Path& base, const std::vector<std::vector<Polyline>>& regions,
                   const StrokeDefinition& definition, double k) {
  Point direction = definition.backbone1 - definition.backbone0;
  direction = direction * (1 / graphics::length(direction));
  std::vector<Point> points = blended.points();
  const std::vector<Point>& basePoints = base.points();
  bool moved = false;
  for (size_t i = 0; i < points.size() && i < basePoints.size(); ++i) {
    for (size_t r = 0; r < regions.size(); ++r) {
      if (windingNumber(regions[r], basePoints[i]) == 0) continue;
      double originAlong = graphics::dot(definition.anchors[r].origin - definition.backbone0, direction);
      points[i] = basePoints[i] + direction * (originAlong * (k - 1));
      moved = true;
      break;
    }
  }
  if (moved) blended = withPoints(blended, points);
}

}  // namespace

EffectivePictureResult effectivePicture(const StrokeDefinition& definition, double k) {
  EffectivePictureResult result;
  bool blend = !definition.examples.empty();
  bool anchor = !definition.anchors.empty() && std::fabs(k - 1) > 1e-12;
  if (!blend && !anchor) return result;
  result.usesBase = false;
  result.effective.backboneScale = blend ? k : 1;
  result.effective.picture = blend ? blendExamples(definition, k) : definition.picture;
  if (!anchor) return result;
  std::vector<std::vector<Polyline>> regions;
  for (const Anchor& a : definition.anchors) {
    regions.push_back(flattenForFill(a.region, definition.thickness * 1e-4));
  }
  for (size_t i = 0; i < result.effective.picture.size(); ++i) {
    Path& path = elementPath(result.effective.picture[i]);
    if (blend) {
      anchorInBlend(path, elementPath(definition.picture[i]), regions, definition, k);
    } else {
      anchorPath(path, regions, definition, k);
    }
  }
  return result;
}

}  // namespace sinew::skeletal
