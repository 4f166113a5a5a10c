// The graphics state and the page being built: what the graphics operator families share.
// It lives in the interpreter as an Extension, so save/restore and the collector know about it.
#pragma once

#include <functional>
#include <memory>
#include <unordered_map>
#include <vector>

#include "graphics/display_list.h"
#include "graphics/path.h"
#include "graphics/stroke.h"
#include "interp/interpreter.h"

namespace sinew::operators {

using graphics::Color;
using graphics::Matrix;
using graphics::Path;
using graphics::Point;

// A clip is the intersection of a chain of paths (device space); gstates share chains.
struct ClipChain {
  std::shared_ptr<const ClipChain> parent;
  Path path;
  graphics::FillRule rule = graphics::FillRule::NonZero;
  size_t depth = 1;       // nodes from here to the root
  size_t chainBytes = 0;  // what the nodes from here to the root hold
};

// clip, eoclip, rectclip: intersects the current clip with `devicePath` (operators/path.cpp).
// Raises limitcheck for a chain too deep to render and VMerror beyond the memory budget.
void intersectClip(interp::Interpreter& I, Path devicePath, graphics::FillRule rule);

enum class ColorSpaceFamily : uint8_t { DeviceGray, DeviceRGB, DeviceCMYK, Indexed, Separation, Pattern };

struct PaintColor {
  ColorSpaceFamily family = ColorSpaceFamily::DeviceGray;
  float components[4] = {0, 0, 0, 0};
  int count = 1;
};

struct GState {
  Matrix ctm;
  Path path;  // device space
  std::shared_ptr<const ClipChain> clip;
  std::vector<std::shared_ptr<const ClipChain>> savedClips;  // clipsave / cliprestore
  PaintColor color;
  interp::Object colorSpace;  // the operand of setcolorspace (a name or an array)
  interp::Object pattern;     // in a Pattern space: the pattern setcolor gave (null before)
  Color deviceColor;          // color converted to device RGB
  graphics::StrokeStyle stroke;
  double flatness = 1.0;
  interp::Object font;        // current font dictionary (null if none)
  // Skeletal strokes: selected stroke name (or null), width (number, array or null), shear.
  interp::Object skeletalStroke;
  interp::Object skeletalWidth;
  double skeletalShear = 0;
  // Accepted device-dependent parameters, returned by their current... operators.
  interp::Object transfer, screenProc, halftone, blackGeneration, undercolorRemoval;
  double screenFrequency = 60, screenAngle = 45;
  bool overprint = false;
  double smoothness = 0.02;  // Level 3 shading tolerance, as gs's initial value
  interp::SaveStore* savedBy = nullptr;  // non-null: this entry was pushed by save
};

struct DeviceSetup {
  double xResolution = 72, yResolution = 72;
  double pageWidthPoints = 595, pageHeightPoints = 842;  // A4, Ghostscript's Debian default
  int widthPixels = 0, heightPixels = 0;                  // fixed size (-g), or 0 from the page size
  Point originOffset;  // user-space translation of the default matrix (-dEPSCrop)
};

// A gstate object (the operand of setgstate).
struct GStateStore final : interp::ExternalStore {
  GState state;
  size_t byteSize() const override { return sizeof(*this) + state.path.points().size() * sizeof(Point); }
  void forEachReference(const std::function<void(const interp::Object&)>& visit) const override;
};

// While a skeletal stroke's /Picture (or a speed-lines object) runs, painting is recorded here
// instead of going to the page. Paths arrive in device space, which is the capture's own space
// (its CTM starts as the identity).
class PaintCapture {
 public:
  virtual ~PaintCapture() = default;
  virtual void fill(const Path& devicePath, graphics::FillRule rule, Color color) = 0;
};

class GraphicsContext final : public interp::Extension {
 public:
  explicit GraphicsContext(interp::Interpreter& I);

  GState gs;
  std::vector<GState> stack;  // gsave / save entries
  DeviceSetup device;
  graphics::Page page;
  // Receives every finished page (showpage, copypage); the command line renders or writes it.
  std::function<void(const graphics::Page&)> pageSink;
  PaintCapture* capture = nullptr;  // non-null while painting is being recorded
  // While a Type 3 BuildChar runs under charpath, fill and eofill hand their path here and stroke
  // its path (or, for `true charpath`, its outline), as Ghostscript does; nothing is painted.
  struct CharpathCollector {
    Path path;
    bool strokeOutlines = false;
  };
  CharpathCollector* charpath = nullptr;
  int pagesShown = 0;

  Matrix defaultMatrix() const;
  void resetPage();        // a blank page of the device's size
  void initGraphics();     // initgraphics
  void setDeviceColorFromPaint();

  // Paints into the display list, under the current clip.
  void fillPath(const Path& devicePath, graphics::FillRule rule);
  void fillPathWithColor(const Path& devicePath, graphics::FillRule rule, Color color);
  void addImage(graphics::ImageItem item);
  graphics::ClipId clipIdForPage();

  // Raises VMerror unless `extra` more bytes fit in the memory budget besides the VM, the page's
  // display list and the paths saved by gsave and save (which live outside the VM).
  void checkMemory(size_t extra) const;
  // For gsave and save: room to copy the current state onto the stack.
  void checkRoomToSave() const;
  // What the page's display list holds, counted against the memory budget.
  size_t displayListBytes() const { return pageBytes_; }

  // The tolerance to flatten at, in device pixels (from setflat).
  double flatnessTolerance() const;

  // Back to the state a nested procedure saved on entry (a gsave at stack depth `depth`), with
  // the capture and charpath collector of before it: what ends a Type 3 glyph or a PaintProc,
  // dropping any gsaves it left unbalanced.
  void returnToSavedState(size_t depth, PaintCapture* previousCapture,
                          CharpathCollector* previousCharpath);

  void markRoots(const std::function<void(const interp::Object&)>& mark) override;
  void onSave(interp::SaveStore* save) override;
  void onRestore(interp::SaveStore* save) override;

 private:
  const interp::Vm& vm_;
  size_t pageBytes_ = 0;  // what the display list holds
  std::unordered_map<const ClipChain*, graphics::ClipId> pageClips_;
  std::vector<std::shared_ptr<const ClipChain>> pageClipOwners_;  // keep interned chains alive
};

GraphicsContext& graphicsOf(interp::Interpreter& I);
// A new gstate object holding a copy of `s`.
interp::Object newGStateObject(interp::Interpreter& I, const GState& s);

// Patterns (operators/pattern.cpp). fillPath hands a path to paintWithPattern when the current
// colour is a pattern; setcolor and currentcolor in a Pattern space call the other two.
void paintWithPattern(GraphicsContext& g, const Path& devicePath, graphics::FillRule rule);
void setPatternColor(interp::Interpreter& I);    // comp1 ... compn pattern setcolor
void pushPatternColor(interp::Interpreter& I);   // currentcolor in a Pattern space
// The family and number of components of a colour space operand (a name or an array).
ColorSpaceFamily colorSpaceFamily(interp::Interpreter& I, const interp::Object& space, int& components);

// Converters shared by the graphics families.
Color toDeviceRgb(const PaintColor& c);
// DeviceCMYK as Ghostscript paints it on an RGB device (through its default CMYK profile).
Color cmykToDeviceRgb(float c, float m, float y, float k);
// Reads a 6-element numeric array operand into a Matrix (typecheck/rangecheck as PostScript).
Matrix matrixFromArray(const interp::Object& array);
void storeMatrix(interp::Interpreter& I, const interp::Object& array, const Matrix& m);
// The matrix at single precision, as Ghostscript holds the CTM (so that its digits print the same).
Matrix singlePrecisionMatrix(const Matrix& m);
// A user point in device space in Ghostscript's order of operations (so that it rounds the same).
Point transformPoint(const Matrix& m, Point user);
// A device point in user space as Ghostscript maps it back: through the matrix held at single
// precision, dividing directly when it has no rotation; undefinedresult when it is singular.
Point inverseTransform(const Matrix& m, Point device);
// Ghostscript stores path points in 24.8 fixed point (rounded to 1/256 device pixel), so what
// pathbbox, pathforall and upath report back carries that quantization; sinew reports the same.
Point deviceFixedPoint(Point device);
// The user-space box pathbbox reports for the first `pointCount` points of a non-empty device
// path: the points' 1/256-pixel box, mapped back through the CTM.
void reportedUserBounds(const Path& path, size_t pointCount, const Matrix& ctm, Point& lo, Point& hi);
// Reads the point operands (x y) at stack positions i+1, i.
Point pointOperand(interp::Interpreter& I, size_t i);

void registerGraphicsStateOperators(interp::Interpreter&);
void registerMatrixOperators(interp::Interpreter&);
void registerPathOperators(interp::Interpreter&);
void registerUserPathOperators(interp::Interpreter&);
void registerPaintOperators(interp::Interpreter&);
void registerDeviceOperators(interp::Interpreter&);
void registerPatternOperators(interp::Interpreter&);

}  // namespace sinew::operators
