#include "skeletal/stroke_definition.h"

#include <algorithm>
#include <cmath>

namespace sinew::skeletal {

double WidthSpec::at(double fraction) const {
  if (values.empty()) return 0;
  if (values.size() == 1 || !(fraction > 0)) return values.front();
  if (fraction >= 1) return values.back();
  double position = fraction * static_cast<double>(values.size() - 1);
  size_t index = std::min(static_cast<size_t>(position), values.size() - 2);
  double t = position - static_cast<double>(index);
  return values[index] + (values[index + 1] - values[index]) * t;
}

// The mean of |w| along the subpath: the integral of the piecewise-linear profile's magnitude.
double WidthSpec::meanMagnitude() const {
  if (values.empty()) return 0;
  if (values.size() == 1) return std::fabs(values.front());
  double sum = 0;
  for (size_t i = 0; i + 1 < values.size(); ++i) {
    double a = values[i], b = values[i + 1];
    if ((a >= 0) == (b >= 0)) {
      sum += 0.5 * std::fabs(a + b);
    } else {  // a zero crossing splits the interval into two triangles
      double crossing = a / (a - b);
      sum += 0.5 * (std::fabs(a) * crossing + std::fabs(b) * (1 - crossing));
    }
  }
  return sum / static_cast<double>(values.size() - 1);
}

double WidthSpec::maxMagnitude() const {
  double m = 0;
  for (double v : values) m = std::max(m, std::fabs(v));
  return m;
}

WidthSpec WidthSpec::scaled(double factor) const {
  WidthSpec out = *this;
  for (double& v : out.values) v *= factor;
  return out;
}

Anchor Anchor::rectangle(Point lowerLeft, Point upperRight, Point origin) {
  Anchor anchor;
  anchor.region.moveTo(lowerLeft);
  anchor.region.lineTo({upperRight.x, lowerLeft.y});
  anchor.region.lineTo(upperRight);
  anchor.region.lineTo({lowerLeft.x, upperRight.y});
  anchor.region.close();
  anchor.origin = origin;
  return anchor;
}

namespace {

bool finite(Point p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

bool pathIsFinite(const Path& path) {
  return std::all_of(path.points().begin(), path.points().end(), finite);
}

bool widthIsFinite(const WidthSpec& width) {
  return std::all_of(width.values.begin(), width.values.end(),
                     [](double v) { return std::isfinite(v); });
}

DefinitionError checkElement(const PictureElement& element) {
  if (const auto* item = std::get_if<FleshItem>(&element)) {
    return pathIsFinite(item->path) ? DefinitionError::None : DefinitionError::NonFiniteCoordinate;
  }
  const auto& sub = std::get<SubStrokeApplication>(element);
  if (sub.width.values.empty()) return DefinitionError::BadWidth;
  if (!pathIsFinite(sub.path) || !widthIsFinite(sub.width) || !std::isfinite(sub.shearDegrees)) {
    return DefinitionError::NonFiniteCoordinate;
  }
  return DefinitionError::None;
}

// Examples are interpolated point by point, so each must have the base's exact structure.
bool sameShape(const PictureElement& a, const PictureElement& b) {
  if (a.index() != b.index()) return false;
  if (const auto* itemA = std::get_if<FleshItem>(&a)) {
    return itemA->path.verbs() == std::get<FleshItem>(b).path.verbs();
  }
  const auto& subA = std::get<SubStrokeApplication>(a);
  const auto& subB = std::get<SubStrokeApplication>(b);
  return subA.strokeName == subB.strokeName && subA.path.verbs() == subB.path.verbs() &&
         subA.width.values.size() == subB.width.values.size();
}

DefinitionError checkExamples(const StrokeDefinition& d) {
  std::vector<double> factors{1.0};
  for (const Example& example : d.examples) {
    if (!(example.k > 0) || !std::isfinite(example.k)) return DefinitionError::BadExampleFactor;
    factors.push_back(example.k);
    if (example.picture.size() != d.picture.size()) return DefinitionError::ExampleMismatch;
    for (size_t i = 0; i < d.picture.size(); ++i) {
      if (DefinitionError e = checkElement(example.picture[i]); e != DefinitionError::None)
        return e;
      if (!sameShape(d.picture[i], example.picture[i])) return DefinitionError::ExampleMismatch;
    }
  }
  std::sort(factors.begin(), factors.end());
  if (std::adjacent_find(factors.begin(), factors.end()) != factors.end()) {
    return DefinitionError::BadExampleFactor;
  }
  return DefinitionError::None;
}

}  // namespace

DefinitionError StrokeDefinition::validate() const {
  if (!finite(backbone0) || !finite(backbone1) || !std::isfinite(thickness)) {
    return DefinitionError::NonFiniteCoordinate;
  }
  double backboneLength = graphics::length(backbone1 - backbone0);
  if (!(backboneLength > 0) || !std::isfinite(backboneLength)) {
    return DefinitionError::ZeroLengthBackbone;
  }
  if (!(thickness > 0)) return DefinitionError::BadThickness;
  if (maxDepth < 0) return DefinitionError::BadMaxDepth;
  if (!(minSize >= 0) || !std::isfinite(minSize)) return DefinitionError::BadMinSize;
  for (const PictureElement& element : picture) {
    if (DefinitionError e = checkElement(element); e != DefinitionError::None) return e;
  }
  for (const Anchor& anchor : anchors) {
    if (!pathIsFinite(anchor.region) || !finite(anchor.origin)) {
      return DefinitionError::NonFiniteCoordinate;
    }
  }
  return checkExamples(*this);
}

bool pictureBounds(const Picture& picture, Point& min, Point& max) {
  bool any = false;
  for (const PictureElement& element : picture) {
    const Path& path = std::holds_alternative<FleshItem>(element)
                           ? std::get<FleshItem>(element).path
                           : std::get<SubStrokeApplication>(element).path;
    Point lo, hi;
    if (!path.bounds(lo, hi)) continue;
    if (!any) {
      min = lo;
      max = hi;
      any = true;
    } else {
      min = {std::min(min.x, lo.x), std::min(min.y, lo.y)};
      max = {std::max(max.x, hi.x), std::max(max.y, hi.y)};
    }
  }
  return any;
}

DefinitionError setDefaultFrame(StrokeDefinition& definition) {
  Point min, max;
  if (!pictureBounds(definition.picture, min, max)) return DefinitionError::EmptyPicture;
  double middle = 0.5 * (min.y + max.y);
  definition.backbone0 = {min.x, middle};
  definition.backbone1 = {max.x, middle};
  definition.thickness = max.y - min.y;
  if (!(max.x > min.x)) return DefinitionError::ZeroLengthBackbone;
  if (!(definition.thickness > 0)) return DefinitionError::BadThickness;
  return DefinitionError::None;
}

DefinitionError StrokeLibrary::define(const std::string& name, StrokeDefinition definition) {
  DefinitionError error = definition.validate();
  if (error != DefinitionError::None) return error;
  definitions_[name] = std::make_shared<const StrokeDefinition>(std::move(definition));
  return DefinitionError::None;
}

std::shared_ptr<const StrokeDefinition> StrokeLibrary::find(const std::string& name) const {
  auto it = definitions_.find(name);
  return it == definitions_.end() ? nullptr : it->second;
}

}  // namespace sinew::skeletal
