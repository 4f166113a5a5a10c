// What a skeletal stroke is: a picture (the flesh) in definition space, abstracted by a reference
// backbone and thickness, plus the options of Hsu & Lee's model (anchors, examples, sub-strokes,
// recursion). Nothing here knows of PostScript: the operators build these structures.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "graphics/display_list.h"
#include "graphics/path.h"

namespace sinew::skeletal {

using graphics::Color;
using graphics::FillRule;
using graphics::Path;
using graphics::Point;

// An application width: one value is a constant width, several are a profile sampled evenly
// along the subpath (first at the start, last at the end, linear in between). Negative flips.
struct WidthSpec {
  std::vector<double> values{1.0};

  static WidthSpec constant(double w) { return WidthSpec{{w}}; }
  // The width at `fraction` (0..1, clamped) of the subpath's length.
  double at(double fraction) const;
  double meanMagnitude() const;
  double maxMagnitude() const;
  WidthSpec scaled(double factor) const;
};

// A filled path with its paint; in definition space inside a picture, in user space on output.
struct FleshItem {
  Path path;
  FillRule rule = FillRule::NonZero;
  Color color;
};

// A skeletal stroke applied inside a picture. The name is looked up each time the enclosing
// stroke is applied; a name equal to the enclosing stroke's own name is a `self` application.
struct SubStrokeApplication {
  std::string strokeName;
  Path path;  // definition space
  WidthSpec width;
  double shearDegrees = 0;
};

using PictureElement = std::variant<FleshItem, SubStrokeApplication>;
using Picture = std::vector<PictureElement>;  // in painting order

// Zeroth-order anchoring: flesh points inside `region` (nonzero) keep their aspect ratio
// around `origin`.
struct Anchor {
  Path region;
  Point origin;
  static Anchor rectangle(Point lowerLeft, Point upperRight, Point origin);
};

// The picture as it should look at aspect factor k, in a box whose backbone is k times longer.
struct Example {
  double k = 1;
  Picture picture;
};

enum class ExampleInterpolation { CatmullRom, Polynomial };
enum class SubStrokeMode { Deferred, Flattened };
enum class SubStrokeWidth { Proportional, Invariant };
enum class Overlap { Avoid, Allow };
enum class StrokeStyle { Normal, Ribbon };
enum class RecursionMethod { Recurse, Random };

// Why a definition is refused; every case is a PostScript rangecheck from defstroke.
enum class DefinitionError {
  None,
  EmptyPicture,  // no items to take a default backbone from
  ZeroLengthBackbone,
  BadThickness,         // <= 0 or not finite
  NonFiniteCoordinate,  // NaN or infinity anywhere in the definition
  BadWidth,             // an empty width profile
  BadExampleFactor,     // k <= 0, not finite, or two examples with the same k (k = 1 is the base)
  ExampleMismatch,      // an example's items or point counts differ from the base picture
  BadMaxDepth,          // negative
  BadMinSize,           // negative or not finite
};

struct StrokeDefinition {
  Picture picture;
  Point backbone0{0, 0}, backbone1{1, 0};
  double thickness = 1;
  std::vector<Anchor> anchors;
  std::vector<Example> examples;
  ExampleInterpolation interpolation = ExampleInterpolation::CatmullRom;
  SubStrokeMode subStrokes = SubStrokeMode::Deferred;
  SubStrokeWidth subStrokeWidth = SubStrokeWidth::Proportional;
  Overlap overlap = Overlap::Avoid;
  StrokeStyle style = StrokeStyle::Normal;
  bool colorize = false;
  int maxDepth = 6;
  double minSize = 0.5;  // device pixels
  std::string terminal;  // empty: no terminal stroke
  RecursionMethod method = RecursionMethod::Recurse;
  size_t randomPoints = 50'000;  // /Random: the points the random iteration visits

  DefinitionError validate() const;
};

// Bounds of every path in the picture (control points included); false when there is none.
bool pictureBounds(const Picture& picture, Point& min, Point& max);

// The /Backbone and /Thickness defaults: the horizontal centre line of the picture's bounding
// box, left to right, and the box's height.
DefinitionError setDefaultFrame(StrokeDefinition& definition);

// Stroke names to definitions. Applications look names up when they run, so redefining a
// stroke changes every stroke that uses it from its next application on.
class StrokeLibrary {
 public:
  DefinitionError define(const std::string& name, StrokeDefinition definition);
  std::shared_ptr<const StrokeDefinition> find(const std::string& name) const;
  bool remove(const std::string& name) { return definitions_.erase(name) > 0; }

 private:
  std::map<std::string, std::shared_ptr<const StrokeDefinition>> definitions_;
};

}  // namespace sinew::skeletal
