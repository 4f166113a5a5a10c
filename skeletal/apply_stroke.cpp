// Skeletal strokes: how a picture is drawn along a path.
//
// A skeletal stroke (Hsu, Lee & Wiseman, UIST 93; Hsu & Lee, SIGGRAPH 94) is a picture, the
// flesh, abstracted by a reference backbone B0 -> B1 and a reference thickness T. Every point of
// the flesh gets stroke coordinates: u, the fraction of the way along the backbone, and v, the
// signed distance from it in thicknesses. Applying the stroke along a path of length L with
// width W puts the point (u, v) at arc length sigma = u L and lateral offset n = v W: the
// picture is stretched along the path and scaled across it. lib2geom's path-along-path toy
// does the same in four steps, and so does this code, each step testable alone:
//
//   1. Arc-length parametrisation (skeleton.cpp). Each subpath becomes a list of segments with
//      their lengths; a cubic keeps a table of arc length at evenly spaced t, so sigma -> t is a
//      binary search and a linear step, done once per application.
//   2. A frame at every sigma (skeleton.cpp): the point, the unit tangent and the curvature.
//      The lateral axis is the left normal N, tilted along the tangent: D = N + tilt T. At a
//      corner the tilt of both segments' ends makes D lie on the corner's bisector, so the two
//      segments' flesh meets along one line; along a segment the tilt is linear in sigma, so the
//      lateral lines of a straight segment all pass through the point where its two end
//      bisectors meet. On the inner side of a corner this is what stops the flesh from folding
//      (/Overlap /Avoid); on the outer side it makes a mitre, used when the joint is a mitre
//      within the limit. Otherwise the outer side keeps the plain normal and the wedge that opens
//      between two segments is filled with the flesh's cross section at that corner swept round
//      the corner (a round or bevel joint). A rectangle of flesh therefore paints exactly what
//      PostScript's stroke paints with butt caps.
//   3. The map (skeleton.cpp): point(sigma, n) = P(sigma) + n D(sigma). Its Jacobian is
//      1 - n (curvature (1 + tilt^2) - dtilt/dsigma); where that would turn negative the flesh
//      would fold over itself, so the offset stops at the centre of curvature instead: lateral
//      lines converge there and never cross (nor pass the point where they would meet on a
//      straight segment, whatever the curvature). Beyond the ends the path is extended along
//      its end tangents. A shear turns D by its angle toward the tangent on a path without
//      corners; on one with corners it slides the flesh along the path instead (sigma += n sin a,
//      n *= cos a), which keeps corners continuous; /Ribbon replaces D by one fixed direction.
//   4. Refitting (flesh_mapper.cpp). Mapping only control points would be wrong: a straight
//      flesh edge becomes a curve. Each flesh segment is mapped as a curve: it is first split
//      where the map changes smooth piece (at the path's corners and the centre line), then fitted
//      with a line or a cubic whose end tangents come from the mapped curve's derivatives, and
//      halved until the fit is within the tolerance in device pixels at its sample points.
//
// Around the map sit the parts of the model that shape the flesh before it is mapped
// (effective_picture.cpp): examples, pictures of the stroke at other aspect factors
// k = (L/W) / (|B1-B0|/T), blended point by point at the application's k; and anchors, regions
// whose points are squeezed back along the backbone by 1/k, so what they draw keeps its shape
// however long the stroke is drawn. And the parts that make strokes of strokes (this file): a
// sub-stroke inside a picture is either applied along its path mapped through the outer map
// (/Deferred, its width scaled by the outer's local lateral scale), or applied once in
// definition space with the result deformed like any flesh (/Flattened). A sub-stroke that names
// the stroke itself makes an iterated function system: /Recurse expands it to /MaxDepth levels
// (or until an application is smaller than /MinSize device pixels) and then draws /Terminal along
// the applications of the last level; /Random plots the attractor by random iteration instead.
// /Random restarts the iteration in the picture's flesh items (the condensation set), so they
// appear at every level. Work is bounded by a Budget; running out is limitcheck, and then
// nothing is output - except for a recursive stroke, which is then drawn at the deepest depth
// that fits (applyCutToFit).
#include "skeletal/apply_stroke.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "graphics/path_ops.h"
#include "skeletal/effective_picture.h"
#include "skeletal/flatten.h"

namespace sinew::skeletal {

namespace {

constexpr uint32_t kRandomSeed = 0x5eed;
constexpr int kRandomBurnIn = 32;

double deviceScale(const graphics::Matrix& m) {
  return std::sqrt(std::fabs(m.determinant()));
}

// The most a user-space length can grow on its way to the device (the larger singular value).
double maxStretch(const graphics::Matrix& m) {
  double sum = m.a * m.a + m.b * m.b + m.c * m.c + m.d * m.d;
  double det = m.determinant();
  return std::sqrt(0.5 * (sum + std::sqrt(std::max(0.0, sum * sum - 4 * det * det))));
}

bool hasSelfApplication(const Picture& picture, const std::string& name) {
  return std::any_of(picture.begin(), picture.end(), [&](const PictureElement& e) {
    const auto* sub = std::get_if<SubStrokeApplication>(&e);
    return sub && sub->strokeName == name;
  });
}

// The outer map's lateral scale sampled along the sub-stroke's path, as a width profile.
WidthSpec deferredWidth(const SubStrokeApplication& sub, const Deformation& deformation,
                        bool proportional) {
  std::vector<Polyline> lines = flattenForFill(sub.path, deformation.frame().thickness * 1e-3);
  if (lines.empty()) {
    return sub.width.scaled(deformation.lateralScale(sub.path.currentPoint(), false));
  }
  const Polyline& line = lines.front();
  std::vector<double> along{0};
  for (size_t i = 1; i < line.size(); ++i) {
    along.push_back(along.back() + graphics::length(line[i] - line[i - 1]));
  }
  size_t samples = std::max<size_t>(9, (sub.width.values.size() - 1) * 4 + 1);
  WidthSpec out;
  out.values.clear();
  size_t segment = 1;
  for (size_t j = 0; j < samples; ++j) {
    double fraction = static_cast<double>(j) / static_cast<double>(samples - 1);
    double target = fraction * along.back();
    while (segment + 1 < line.size() && along[segment] < target) ++segment;
    double span = along[segment] - along[segment - 1];
    double t = span > 0 ? std::clamp((target - along[segment - 1]) / span, 0.0, 1.0) : 0.0;
    Point p = graphics::lerp(line[segment - 1], line[segment], t);
    out.values.push_back(sub.width.at(fraction) * deformation.lateralScale(p, proportional));
  }
  bool uniform = std::all_of(out.values.begin(), out.values.end(), [&](double v) {
    return std::fabs(v - out.values.front()) <= 1e-12 * std::fabs(out.values.front());
  });
  if (uniform) out.values.resize(1);
  return out;
}

// An even-odd path as one that fills the same under nonzero, counter-clockwise overall: each
// subpath is wound counter-clockwise when it lies inside an even number of the others, clockwise
// when odd. Exact for subpaths that do not cross one another (outlines with holes, rings); a path
// of more subpaths than kMaxNestingCheck is left as it is.
Path evenOddAsNonzero(const Path& path) {
  constexpr size_t kMaxNestingCheck = 256;
  std::vector<Path> subpaths = graphics::subpathsOf(path);
  if (subpaths.size() > kMaxNestingCheck) return path;
  Point min, max;
  if (!path.bounds(min, max)) return path;
  double tolerance = std::max(graphics::length(max - min) * 1e-4, 1e-12);
  std::vector<std::vector<Polyline>> outlines;
  for (const Path& subpath : subpaths) outlines.push_back(flattenForFill(subpath, tolerance));
  Path out;
  for (size_t i = 0; i < subpaths.size(); ++i) {
    if (outlines[i].empty() || outlines[i].front().empty()) continue;
    Point probe = outlines[i].front().front();
    int depth = 0;
    for (size_t j = 0; j < subpaths.size(); ++j) {
      if (j != i && windingNumber(outlines[j], probe) != 0) ++depth;
    }
    bool counterClockwise = graphics::signedArea(subpaths[i]) >= 0;
    bool wanted = depth % 2 == 0;
    out.append(counterClockwise == wanted ? subpaths[i] : graphics::reversePath(subpaths[i]));
  }
  return out;
}

class Applier {
 public:
  struct Request {
    const std::string& name;
    const Path& path;
    const WidthSpec& width;
    double shearDegrees;
    int selfDepth;  // levels of `self` expansion above this application
    int nesting;    // sub-stroke applications above this one, of any name
    graphics::Matrix toDevice;
  };

  // `depthCap` bounds every recursive stroke's depth below its /MaxDepth.
  Applier(const StrokeLibrary& library, const Application& application, Budget& budget,
          int depthCap = std::numeric_limits<int>::max())
      : library_(library), application_(application), budget_(budget), depthCap_(depthCap) {
    tolerance_ = application.tolerance > 0 && std::isfinite(application.tolerance)
                     ? std::max(application.tolerance, 1e-6)
                     : 0.1;
  }

  StrokeError apply(const Request& request, std::vector<FleshItem>& out);
  // The deepest `self` level the applications so far expanded a recursive stroke to.
  int deepestRecursion() const { return deepestRecursion_; }

 private:
  StrokeError applyAlong(const Request& request, const StrokeDefinition& definition,
                         const Skeleton& skeleton, std::vector<FleshItem>& out);
  StrokeError paintItem(const FleshItem& item, FleshFitter& fitter, bool colorize,
                        std::vector<FleshItem>& out);
  StrokeError applySubStroke(const Request& request, const StrokeDefinition& definition,
                             const SubStrokeApplication& sub, const Deformation& deformation,
                             FleshFitter& fitter, std::vector<FleshItem>& out);
  StrokeError paintAttractor(const Request& request, const StrokeDefinition& definition,
                             const Picture& picture, const Deformation& deformation,
                             std::vector<FleshItem>& out);

  const StrokeLibrary& library_;
  const Application& application_;
  Budget& budget_;
  double tolerance_;
  int depthCap_;
  int deepestRecursion_ = 0;
};

StrokeError Applier::apply(const Request& request, std::vector<FleshItem>& out) {
  if (request.nesting > budget_.maxNesting) return StrokeError::LimitCheck;
  if (!budget_.spend(Budget::kApplicationCost)) return StrokeError::LimitCheck;
  std::shared_ptr<const StrokeDefinition> definition = library_.find(request.name);
  if (!definition) return StrokeError::Undefined;
  if (request.width.values.empty() || !std::isfinite(request.shearDegrees)) {
    return StrokeError::RangeCheck;
  }
  for (double w : request.width.values) {
    if (!std::isfinite(w)) return StrokeError::RangeCheck;
  }
  SkeletonOptions options{application_.join, application_.miterLimit, definition->overlap,
                          definition->style, request.shearDegrees};
  // A tenth of the tolerance on the device: far below what shows, far above rounding.
  double stretch = maxStretch(request.toDevice);
  if (stretch > 0 && std::isfinite(stretch)) options.negligibleLength = 0.1 * tolerance_ / stretch;
  // On the application's own path (and its terminal) everywhere; the paths of sub-strokes are
  // refits, often cubics down to a fraction of their width with kinks where they were split, on
  // which the slide runs off into the curvature of a neighbouring sliver (the fern in deep
  // recursion), so there only on segments at least as long as the sub-stroke is wide.
  options.followParallelCurves = true;
  // The band of the reference thickness (|v| <= 1/2) keeps its corner tilts only where they fit.
  options.lateralReach = request.width.maxMagnitude() / 2;
  if (&request.path != &application_.path) {
    options.parallelCurveMinLength = request.width.maxMagnitude();
  }
  std::vector<Skeleton> skeletons = Skeleton::fromPath(request.path, options);
  if (skeletons.empty()) return StrokeError::None;

  if (definition->method == RecursionMethod::Recurse &&
      hasSelfApplication(definition->picture, request.name)) {
    double length = 0;
    for (const Skeleton& s : skeletons) length += s.length();
    double size = std::max(length, request.width.maxMagnitude()) * deviceScale(request.toDevice);
    deepestRecursion_ = std::max(deepestRecursion_, request.selfDepth);
    if (request.selfDepth >= std::min(definition->maxDepth, depthCap_) ||
        size < definition->minSize) {
      if (definition->terminal.empty()) return StrokeError::None;
      Request terminal{
          definition->terminal, request.path,    request.width, request.shearDegrees, 0,
          request.nesting + 1,  request.toDevice};
      return apply(terminal, out);
    }
  }
  for (const Skeleton& skeleton : skeletons) {
    StrokeError error = applyAlong(request, *definition, skeleton, out);
    if (error != StrokeError::None) return error;
  }
  return StrokeError::None;
}

StrokeError Applier::applyAlong(const Request& request, const StrokeDefinition& definition,
                                const Skeleton& skeleton, std::vector<FleshItem>& out) {
  double meanWidth = request.width.meanMagnitude();
  if (!(meanWidth > 0)) return StrokeError::None;  // all flesh on the centre line: nothing shows
  Point backbone = definition.backbone1 - definition.backbone0;
  double backboneLength = graphics::length(backbone);
  double k = (skeleton.length() / meanWidth) / (backboneLength / definition.thickness);
  k = std::isfinite(k) ? std::clamp(k, 1e-9, 1e9) : 1e9;

  EffectivePictureResult effective = effectivePicture(definition, k);
  const Picture& picture = effective.usesBase ? definition.picture : effective.effective.picture;
  DefinitionFrame frame{definition.backbone0, backbone * (1 / backboneLength),
                        backboneLength * effective.effective.backboneScale, definition.thickness};
  Deformation deformation(frame, skeleton, request.width);
  FleshFitter fitter(deformation, request.toDevice, tolerance_, budget_);
  bool random =
      definition.method == RecursionMethod::Random && hasSelfApplication(picture, request.name);
  for (const PictureElement& element : picture) {
    StrokeError error = StrokeError::None;
    if (const auto* item = std::get_if<FleshItem>(&element)) {
      error = paintItem(*item, fitter, definition.colorize, out);
    } else {
      const auto& sub = std::get<SubStrokeApplication>(element);
      if (random && sub.strokeName == request.name) continue;
      error = applySubStroke(request, definition, sub, deformation, fitter, out);
    }
    if (error != StrokeError::None) return error;
  }
  return random ? paintAttractor(request, definition, picture, deformation, out)
                : StrokeError::None;
}

StrokeError Applier::paintItem(const FleshItem& item, FleshFitter& fitter, bool colorize,
                               std::vector<FleshItem>& out) {
  FleshItem mapped{Path{}, item.rule,
                   colorize ? colorizeTint(item.color, application_.currentColor) : item.color};
  // Where a ribbon folds, even-odd would clear the overlap of the layers: such an item is mapped
  // as its nonzero equivalent, whose folded layers then add up.
  bool evenOddFolded = item.rule == FillRule::EvenOdd && fitter.turnsFleshOver();
  Path converted;
  if (evenOddFolded) converted = evenOddAsNonzero(item.path);
  const Path& flesh = evenOddFolded ? converted : item.path;
  if (evenOddFolded) mapped.rule = FillRule::NonZero;
  bool mappedWhole = mapped.rule == FillRule::NonZero ? fitter.mapFill(flesh, mapped.path)
                                                      : fitter.mapPath(flesh, mapped.path);
  if (!mappedWhole ||
      !fitter.appendJointWedges(item.path, item.rule, mapped.path)) {
    return StrokeError::LimitCheck;
  }
  if (!mapped.path.empty()) out.push_back(std::move(mapped));
  return StrokeError::None;
}

StrokeError Applier::applySubStroke(const Request& request, const StrokeDefinition& definition,
                                    const SubStrokeApplication& sub, const Deformation& deformation,
                                    FleshFitter& fitter, std::vector<FleshItem>& out) {
  int selfDepth = sub.strokeName == request.name ? request.selfDepth + 1 : 0;
  if (definition.subStrokes == SubStrokeMode::Deferred) {
    Path mappedPath;
    if (!fitter.mapPath(sub.path, mappedPath)) return StrokeError::LimitCheck;
    WidthSpec width =
        deferredWidth(sub, deformation, definition.subStrokeWidth == SubStrokeWidth::Proportional);
    Request inner{sub.strokeName, mappedPath,          width,           sub.shearDegrees,
                  selfDepth,      request.nesting + 1, request.toDevice};
    return apply(inner, out);
  }
  // Flattened: the sub-stroke is drawn in definition space, at the resolution the outer map
  // will give it, and its result is deformed as plain flesh.
  const DefinitionFrame& frame = deformation.frame();
  double spread = std::max(request.width.maxMagnitude() / frame.thickness,
                           deformation.skeleton().length() / frame.backboneLength);
  graphics::Matrix definitionToDevice =
      graphics::concat(graphics::Matrix::scaling(spread, spread), request.toDevice);
  std::vector<FleshItem> flat;
  Request inner{sub.strokeName,      sub.path,          sub.width, sub.shearDegrees, selfDepth,
                request.nesting + 1, definitionToDevice};
  StrokeError error = apply(inner, flat);
  if (error != StrokeError::None) return error;
  for (const FleshItem& item : flat) {
    error = paintItem(item, fitter, false, out);
    if (error != StrokeError::None) return error;
  }
  return StrokeError::None;
}

// The condensation set of a /Random stroke: the picture's flesh items (a tree's stem). The
// random iteration restarts from a random point of one of them now and then, so that the maps
// carry copies of them to every level of the attractor, each dot in its item's colour.
class CondensationSet {
 public:
  CondensationSet(const Picture& picture, double tolerance, bool colorize, Color current) {
    for (const PictureElement& element : picture) {
      const auto* item = std::get_if<FleshItem>(&element);
      Point min, max;
      if (!item || !item->path.bounds(min, max)) continue;
      double weight = (max.x - min.x) * (max.y - min.y);
      if (!(weight > 0) || !std::isfinite(weight)) continue;
      parts_.push_back({flattenForFill(item->path, tolerance), item->rule, min, max, weight,
                        colorize ? colorizeTint(item->color, current) : item->color});
      totalWeight_ += weight;
    }
  }
  size_t size() const { return parts_.size(); }
  Color color(size_t part) const { return parts_[part].color; }

  // A point inside one of the items, chosen with the probability of its bounding box's area
  // and uniformly inside it (by rejection; an outline point after kMaxTries misses).
  Point sample(std::mt19937& random, size_t& part) const {
    constexpr int kMaxTries = 64;
    auto uniform = [&random] { return static_cast<double>(random()) / 4294967296.0; };
    double pick = uniform() * totalWeight_;
    part = 0;
    while (part + 1 < parts_.size() && pick >= parts_[part].weight) pick -= parts_[part++].weight;
    const Part& chosen = parts_[part];
    for (int i = 0; i < kMaxTries; ++i) {
      Point p{chosen.min.x + uniform() * (chosen.max.x - chosen.min.x),
              chosen.min.y + uniform() * (chosen.max.y - chosen.min.y)};
      int winding = windingNumber(chosen.outline, p);
      if (chosen.rule == FillRule::EvenOdd ? winding % 2 != 0 : winding != 0) return p;
    }
    for (const Polyline& l : chosen.outline) {
      if (!l.empty()) return l.front();
    }
    return chosen.min;
  }

 private:
  struct Part {
    std::vector<Polyline> outline;
    FillRule rule;
    Point min, max;
    double weight;
    Color color;
  };
  std::vector<Part> parts_;
  double totalWeight_ = 0;
};

void appendDot(Path& path, Point q, double half) {
  path.moveTo({q.x - half, q.y - half});
  path.lineTo({q.x + half, q.y - half});
  path.lineTo({q.x + half, q.y + half});
  path.lineTo({q.x - half, q.y + half});
  path.close();
}

// /Random: the `self` applications are the maps of an iterated function system on definition
// space; a point moved by randomly chosen maps visits the attractor, and each of the /Points
// visits (after a burn-in) is mapped by the outer application and painted as a dot of one device
// pixel. With flesh items in the picture, one more choice restarts the point in them (see
// CondensationSet); the flesh itself, level 0, is painted as flesh by the caller.
StrokeError Applier::paintAttractor(const Request& request, const StrokeDefinition& definition,
                                    const Picture& picture, const Deformation& deformation,
                                    std::vector<FleshItem>& out) {
  double scale = deviceScale(request.toDevice);
  if (!(scale > 0) || !std::isfinite(scale)) return StrokeError::None;
  DefinitionFrame base = deformation.frame();
  base.backboneLength = graphics::length(definition.backbone1 - definition.backbone0);
  std::vector<Skeleton> skeletons;
  std::vector<const WidthSpec*> widths;
  for (const PictureElement& element : picture) {
    const auto* sub = std::get_if<SubStrokeApplication>(&element);
    if (!sub || sub->strokeName != request.name) continue;
    SkeletonOptions options{application_.join, application_.miterLimit, definition.overlap,
                            definition.style, sub->shearDegrees};
    std::vector<Skeleton> found = Skeleton::fromPath(sub->path, options);
    if (found.empty()) continue;
    skeletons.push_back(std::move(found.front()));
    widths.push_back(&sub->width);
  }
  if (skeletons.empty()) return StrokeError::None;
  std::vector<Deformation> maps;
  for (size_t i = 0; i < skeletons.size(); ++i) maps.emplace_back(base, skeletons[i], *widths[i]);

  size_t count = std::min(definition.randomPoints, budget_.maxRandomPoints);
  if (!budget_.spend(count * 5)) return StrokeError::LimitCheck;
  CondensationSet condensation(picture, base.thickness * 1e-3, definition.colorize,
                               application_.currentColor);
  bool condensed = condensation.size() > 0;
  std::vector<FleshItem> dots;
  for (size_t i = 0; i < (condensed ? condensation.size() : 1); ++i) {
    dots.push_back({Path{}, FillRule::NonZero,
                    condensed ? condensation.color(i) : application_.currentColor});
  }
  double half = 0.5 / scale;
  std::mt19937 random(kRandomSeed);
  size_t part = 0;
  Point p = condensed ? condensation.sample(random, part) : base.fromUV({0.5, 0});
  size_t choices = maps.size() + (condensed ? 1 : 0);
  for (size_t i = 0; i < count + kRandomBurnIn; ++i) {
    size_t choice = random() % choices;
    if (choice == maps.size()) {
      p = condensation.sample(random, part);  // on level 0, which the flesh itself paints
      continue;
    }
    p = maps[choice].map(p);
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) break;
    if (i < kRandomBurnIn) continue;
    Point q = deformation.map(p);
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) continue;
    appendDot(dots[part].path, q, half);
  }
  for (FleshItem& d : dots) {
    if (!d.path.empty()) out.push_back(std::move(d));
  }
  return StrokeError::None;
}

}  // namespace

Color colorizeTint(Color tint, Color current) {
  return {tint.r + (1 - tint.r) * current.r, tint.g + (1 - tint.g) * current.g,
          tint.b + (1 - tint.b) * current.b};
}

Color firstFleshColor(const StrokeLibrary& library, const std::string& name, Color current) {
  constexpr int kMaxLookups = 64;  // a picture that starts with itself paints nothing first
  std::string stroke = name;
  for (int lookup = 0; lookup < kMaxLookups; ++lookup) {
    std::shared_ptr<const StrokeDefinition> definition = library.find(stroke);
    if (!definition || definition->picture.empty()) return current;
    const PictureElement& first = definition->picture.front();
    if (const auto* item = std::get_if<FleshItem>(&first)) {
      return definition->colorize ? colorizeTint(item->color, current) : item->color;
    }
    stroke = std::get<SubStrokeApplication>(first).strokeName;  // a sub-stroke's flesh comes first
  }
  return current;
}

namespace {

// The deepest uniform cut of a recursive expansion that did not fit: every recursive stroke
// expanded at most `cap` levels, for cap = 0, 1, ... while the expansion fits; the last that fit
// replaces `items` and `budget`. False when not even depth 0 fits (or time ran out).
bool applyCutToFit(const StrokeLibrary& library, const Application& application,
                   const Applier::Request& request, int deepestTried, Budget& budget,
                   std::vector<FleshItem>& items) {
  const Budget start = budget;
  bool found = false;
  for (int cap = 0; cap < deepestTried; ++cap) {
    Budget trial = start;
    std::vector<FleshItem> attempt;
    Applier capped(library, application, trial, cap);
    if (capped.apply(request, attempt) != StrokeError::None) {
      if (!found || trial.outOfTime) budget = trial;  // what made it fail, for the caller
      return found && !trial.outOfTime;
    }
    items = std::move(attempt);
    budget = trial;
    budget.recursionCutTo = cap;
    found = true;
  }
  return found;
}

}  // namespace

StrokeError applyStroke(const StrokeLibrary& library, const std::string& name,
                        const Application& application, Budget& budget,
                        std::vector<FleshItem>& out) {
  const Budget start = budget;
  Applier applier(library, application, budget);
  std::vector<FleshItem> items;
  Applier::Request request{name, application.path, application.width, application.shearDegrees, 0,
                           0,    application.ctm};
  StrokeError error = applier.apply(request, items);
  // A recursive stroke whose full expansion does not fit is drawn as deep as fits.
  if (error == StrokeError::LimitCheck && !budget.outOfTime && applier.deepestRecursion() > 0) {
    Budget cut = start;
    items.clear();
    if (applyCutToFit(library, application, request, applier.deepestRecursion(), cut, items)) {
      error = StrokeError::None;
    }
    budget = cut;
  }
  if (error != StrokeError::None) return error;
  out.insert(out.end(), std::make_move_iterator(items.begin()),
             std::make_move_iterator(items.end()));
  return StrokeError::None;
}

StrokeError strokeOutline(const StrokeLibrary& library, const std::string& name,
                          const Application& application, Budget& budget, Path& out) {
  std::vector<FleshItem> items;
  StrokeError error = applyStroke(library, name, application, budget, items);
  if (error != StrokeError::None) return error;
  // An item wound clockwise (a picture drawn that way, a flipped width) would cancel the others
  // where they overlap under nonzero; with every item counter-clockwise, they add up to their
  // union.
  for (const FleshItem& item : items) {
    if (item.rule == FillRule::EvenOdd) {
      out.append(evenOddAsNonzero(item.path));
    } else {
      out.append(graphics::signedArea(item.path) < 0 ? graphics::reversePath(item.path) : item.path);
    }
  }
  return StrokeError::None;
}

}  // namespace sinew::skeletal
