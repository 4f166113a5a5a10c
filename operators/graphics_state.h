// The graphics state and the page being built: what the graphics operator families share.
// It lives in the interpreter as an Extension, so save/restore and the collector know about it.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "graphics/display_list.h"
#include "graphics/path.h"
#include "graphics/stroke.h"
#include "interp/interpreter.h"
#include "paint/graphics_state.h"
#include "paint/page_painter.h"
#include "paint/shading.h"

namespace sinew::operators {

using graphics::Color;
using graphics::Matrix;
using graphics::Path;
using graphics::Point;

using paint::ClipChain;
using paint::ColorSpaceFamily;
using paint::DeviceSetup;
using paint::PaintCapture;
using paint::PaintColor;

// clip, eoclip, rectclip: intersects the current clip with `devicePath` (operators/path.cpp).
// Raises limitcheck for a chain too deep to render and VMerror beyond the memory budget.
void intersectClip(interp::Interpreter& I, Path devicePath, graphics::FillRule rule);

// The graphics state: its device side (paint/graphics_state.h) and the PostScript objects that
// belong to it, which the collector must see (markState lists them).
struct GState : paint::DeviceGraphicsState {
  interp::Object colorSpace;  // the operand of setcolorspace (a name or an array)
  interp::Object pattern;     // in a Pattern space: the pattern setcolor gave (null before)
  interp::Object font;        // current font dictionary (null if none)
  // Skeletal strokes: selected stroke name (or null), width (number, array or null), shear.
  interp::Object skeletalStroke;
  interp::Object skeletalWidth;
  double skeletalShear = 0;
  // Accepted device-dependent parameters, returned by their current... operators.
  interp::Object transfer, screenProc, halftone, blackGeneration, undercolorRemoval;
  interp::Object dashPattern;  // the array setdash was given, which currentdash returns (as gs)
  interp::SaveStore* savedBy = nullptr;  // non-null: this entry was pushed by save
};

// A gstate object (the operand of setgstate).
struct GStateStore final : interp::ExternalStore {
  GState state;
  size_t byteSize() const override { return sizeof(*this) + state.path.points().size() * sizeof(Point); }
  void forEachReference(const std::function<void(const interp::Object&)>& visit) const override;
};

// The graphics state, its stack, and the page painter, kept in the interpreter as an Extension so
// that save/restore and the collector know about them.
class GraphicsContext final : public interp::Extension, public paint::PagePainter {
 public:
  explicit GraphicsContext(interp::Interpreter& I);

  GState gs;
  std::vector<GState> stack;  // gsave / save entries
  // Receives every finished page (showpage, copypage); the command line renders or writes it.
  std::function<void(const graphics::Page&)> pageSink;
  // While a Type 3 BuildChar runs under charpath, fill and eofill hand their path here and stroke
  // its path (or, for `true charpath`, its outline), as Ghostscript does; nothing is painted.
  struct CharpathCollector {
    Path path;
    bool strokeOutlines = false;
  };
  CharpathCollector* charpath = nullptr;
  int pagesShown = 0;
  // Which numbers of setpagedevice's PageSize and HWResolution were integers: currentpagedevice
  // gives them back as they were given (as gs: [300 400], not [300.0 400.0]).
  bool pageSizeIntegers[2] = {false, false};
  bool resolutionIntegers[2] = {false, false};
  // -dFIXEDMEDIA: setpagedevice checks a PageSize but keeps the page size (as gs).
  bool fixedMedia = false;
  // Installed by the skeletal family: stroke (strokepath = false) and strokepath call it when a
  // skeletal stroke is selected.
  void (*skeletalStrokeHook)(interp::Interpreter&, bool strokepath) = nullptr;

  void initGraphics();  // initgraphics

  // Paints into the display list in the current colour (or `color`), under the current clip;
  // a pattern's limitcheck is raised here.
  void fillPath(const Path& devicePath, graphics::FillRule rule);
  void fillPathWithColor(const Path& devicePath, graphics::FillRule rule, Color color);
  // Fills the outline of stroking `strokedPath` under `ctm` (PagePainter::fillStrokeOutline).
  void fillStrokeOutline(const Path& outline, const Path& strokedPath, const Matrix& ctm);
  void addImage(graphics::ImageItem item) { PagePainter::addImage(gs.clip, std::move(item)); }

  // For gsave and save: room to copy the current state onto the stack (the paths saved by gsave
  // and save live outside the VM; the budget counts them with the display list).
  void checkRoomToSave() const;
  // The tolerance to flatten at, in device pixels (from setflat).
  double flatnessTolerance() const { return gs.flatnessTolerance(); }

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
};

GraphicsContext& graphicsOf(interp::Interpreter& I);
// A new gstate object holding a copy of `s`.
interp::Object newGStateObject(interp::Interpreter& I, const GState& s);

// Patterns (operators/pattern.cpp): setcolor and currentcolor in a Pattern space.
void setPatternColor(interp::Interpreter& I);    // comp1 ... compn pattern setcolor
void pushPatternColor(interp::Interpreter& I);   // currentcolor in a Pattern space
// The family and number of components of a colour space operand (a name or an array).
ColorSpaceFamily colorSpaceFamily(interp::Interpreter& I, const interp::Object& space, int& components);

// The table of an Indexed space operand whose lookup is a string (rangecheck/typecheck as gs);
// it views the string's bytes, so it is valid while the space is.
paint::IndexedLookup indexedLookup(interp::Interpreter& I, const interp::Object& space);
// The entry an Indexed colour value of `space` selects (whatever its lookup is).
int indexedIndex(const interp::Object& space, double value);
// The procedure that gives the colours of `space` (a Separation or DeviceN tint transform, an
// Indexed lookup procedure), or null when its colours need none.
interp::Object colorProcedure(const interp::Object& space, ColorSpaceFamily family);
// After a colour procedure of `space` ran: its results (in the alternate space, or the base space
// of an Indexed space) are popped, as a colour of that space or converted to the device colour.
paint::PaintColor popProcedureResult(interp::Interpreter& I, const interp::Object& space, bool indexed);
Color popProcedureColor(interp::Interpreter& I, const interp::Object& space, bool indexed);
// Reads a 6-element numeric array operand into a Matrix (typecheck/rangecheck as PostScript).
Matrix matrixFromArray(const interp::Object& array);
void storeMatrix(interp::Interpreter& I, const interp::Object& array, const Matrix& m);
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
void registerShadingOperators(interp::Interpreter&);
// A shading dictionary (ShadingType 2 or 3) read for painting (operators/shading.cpp).
std::shared_ptr<const paint::Shading> readShading(interp::Interpreter& I, const interp::Object& shading);

}  // namespace sinew::operators
