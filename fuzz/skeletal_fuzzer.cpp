// libFuzzer target: the skeletal engine on a definition and an application decoded from the
// input. Two strokes "a" and "b" are defined (each may apply itself, the other, or an undefined
// name as sub-strokes), then "a" is applied along a decoded path, and its outline taken.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "skeletal/apply_stroke.h"
#include "skeletal/stroke_definition.h"

using namespace sinew;
using namespace sinew::skeletal;

namespace {

// Reads the input front to back; past the end every value is zero.
class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  bool done() const { return pos_ >= size_; }
  // Mostly small coordinates; now and then a raw double (NaN, infinities, huge values).
  double number() {
    uint8_t tag = byte();
    if (tag < 0xf0) return (static_cast<int>(tag) - 120) / 4.0 + byte() / 1024.0;
    switch (tag & 3) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return (tag & 4) ? -INFINITY : INFINITY;
      case 2: return (tag & 4) ? 1e300 : 1e-300;
      default: {
        double d = 0;
        uint8_t raw[sizeof d];
        for (auto& b : raw) b = byte();
        std::memcpy(&d, raw, sizeof d);
        return d;
      }
    }
  }
  Point point() {
    double x = number();
    return {x, number()};
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

Path decodePath(ByteReader& in) {
  Path path;
  int elements = in.byte() % 24;
  for (int i = 0; i < elements; ++i) {
    switch (in.byte() % 6) {
      case 0: path.moveTo(in.point()); break;
      case 1: case 2: if (path.hasCurrentPoint()) path.lineTo(in.point()); break;
      case 3: if (path.hasCurrentPoint()) {
        Point c1 = in.point(), c2 = in.point();
        path.cubicTo(c1, c2, in.point());
      } break;
      case 4: if (path.hasCurrentPoint()) path.close(); break;
      default: path.moveTo(in.point()); path.lineTo(in.point()); break;
    }
  }
  return path;
}

WidthSpec decodeWidth(ByteReader& in) {
  WidthSpec width;
  width.values.clear();
  int count = in.byte() % 5;
  for (int i = 0; i < count; ++i) width.values.push_back(in.number());
  return width;
}

Picture decodePicture(ByteReader& in) {
  static const char* const kNames[] = {"a", "b", "missing"};
  Picture picture;
  int elements = 1 + in.byte() % 4;
  for (int i = 0; i < elements; ++i) {
    uint8_t kind = in.byte();
    if (kind % 4 == 3) {
      SubStrokeApplication sub;
      sub.strokeName = kNames[(kind >> 2) % 3];
      sub.path = decodePath(in);
      sub.width = decodeWidth(in);
      sub.shearDegrees = in.number();
      picture.push_back(std::move(sub));
    } else {
      FleshItem item;
      item.path = decodePath(in);
      item.rule = (kind & 4) ? FillRule::EvenOdd : FillRule::NonZero;
      item.color = {static_cast<float>(in.byte() / 255.0), 0.5f, 0};
      picture.push_back(std::move(item));
    }
  }
  return picture;
}

StrokeDefinition decodeDefinition(ByteReader& in) {
  StrokeDefinition d;
  d.picture = decodePicture(in);
  uint8_t flags = in.byte();
  if (flags & 1) {
    d.backbone0 = in.point();
    d.backbone1 = in.point();
    d.thickness = in.number();
  } else {
    setDefaultFrame(d);
  }
  if (flags & 2) d.anchors.push_back(Anchor::rectangle(in.point(), in.point(), in.point()));
  if (flags & 4) {
    Example e;
    e.k = in.number();
    e.picture = decodePicture(in);
    d.examples.push_back(std::move(e));
  }
  d.interpolation = (flags & 8) ? ExampleInterpolation::Polynomial : ExampleInterpolation::CatmullRom;
  d.subStrokes = (flags & 16) ? SubStrokeMode::Flattened : SubStrokeMode::Deferred;
  d.subStrokeWidth = (flags & 32) ? SubStrokeWidth::Invariant : SubStrokeWidth::Proportional;
  d.overlap = (flags & 64) ? Overlap::Allow : Overlap::Avoid;
  d.style = (flags & 128) ? StrokeStyle::Ribbon : StrokeStyle::Normal;
  uint8_t more = in.byte();
  d.colorize = more & 1;
  d.method = (more & 2) ? RecursionMethod::Random : RecursionMethod::Recurse;
  if (more & 4) d.terminal = (more & 8) ? "b" : "a";
  d.maxDepth = (more & 16) ? 1'000'000 : in.byte() % 12;
  d.minSize = (more & 32) ? in.number() : 0.5;
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ByteReader in(data, size);
  StrokeLibrary library;
  library.define("a", decodeDefinition(in));
  library.define("b", decodeDefinition(in));

  Application application;
  application.path = decodePath(in);
  application.width = decodeWidth(in);
  application.shearDegrees = in.number();
  application.join = static_cast<Join>(in.byte() % 3);
  application.miterLimit = in.number();
  double scale = in.number();
  application.ctm = graphics::Matrix{scale, 0, 0, scale, 0, 0};
  application.tolerance = (in.byte() & 1) ? in.number() : 0.1;

  Budget budget;
  budget.maxSegments = 200'000;
  budget.maxRandomPoints = 5'000;
  std::vector<FleshItem> items;
  applyStroke(library, "a", application, budget, items);
  Budget outlineBudget = budget;
  outlineBudget.segments = 0;
  Path outline;
  strokeOutline(library, "a", application, outlineBudget, outline);
  return 0;
}
