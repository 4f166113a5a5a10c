// The painting operators PDF content streams and PostScript share: paths as m/l/c/h, fills,
// strokes, clips inside save/restore, RGB colours. PdfWriter and EpsWriter differ only in the
// operator spellings (an OperatorDialect) and in how they draw images, so both build pages with
// this.
//
// Coordinates are PostScript points, y up: device paths are mapped to points as they are
// written, so a page made at any resolution gives the same numbers (to the decimals written).
// Strokes are written in the user space they were stroked in: the CTM, mapped to points, is
// concatenated inside a save level (which also turns stroke adjustment on when the stroke asked
// for it; elsewhere it is left to the reader, as gs's pdfwrite leaves it), and the path follows in user coordinates with as many
// decimals as that matrix's scale needs. The line parameters are set outside that level (PDF
// keeps them across q/Q only if they are set outside it; line widths are taken under the CTM at
// painting time, so setting them before the cm is the same stroke).
//
// Clipping: display-list clips form a tree and items name the node they are clipped by. The
// builder keeps at most one clip save level open: when an item's clip differs from the current
// one, it restores (forgetting the colour and line parameters it knows), saves, and intersects
// the chain of clip paths from the root down to the item's node. Inside it, at most one matrix
// level: consecutive strokes under the same CTM share it.
#pragma once

#include <optional>
#include <string>

#include "graphics/display_list.h"
#include "vector/drawable.h"

namespace sinew::vector {

struct OperatorDialect {
  const char* fill;          // nonzero fill
  const char* evenOddFill;
  const char* clip;          // nonzero clip, then end the path
  const char* evenOddClip;
  const char* save;
  const char* restore;
  const char* setRgb;        // the fill colour...
  const char* setStrokeRgb;  // ...and the stroke colour: nullptr when they are one (PostScript)
  const char* matrixOpen;    // text before the six matrix numbers...
  const char* matrixClose;   // ...and after, concatenating the matrix to the CTM
  const char* stroke;
  const char* lineWidth;
  const char* lineCap;
  const char* lineJoin;
  const char* miterLimit;
  const char* dash;           // after "[array] offset"
  const char* strokeAdjustOn;  // a complete operation
};

extern const OperatorDialect kPdfOperators;
extern const OperatorDialect kPostScriptOperators;

class ContentStreamBuilder {
 public:
  ContentStreamBuilder(const DrawableItems& drawable, const OperatorDialect& ops);

  // Paints a fill that `drawable` accepts: as its stroke when it has one that can be written
  // (DrawableItems::strokeOf), else as the fill of its outline.
  void paint(const graphics::FillItem& item);
  // Switches to the image's clip (and, for masks, colour), then opens a save level and applies
  // `imageToDevice` mapped to points; the caller appends the image itself, drawn in the unit
  // square (PDF) or in its sample grid (PostScript), and then calls endImage().
  void beginImage(const graphics::ImageItem& image, const graphics::Matrix& imageToDevice);
  void endImage();
  // Closes any open level and hands over the stream.
  std::string finish();
  // True once a stroke set stroke adjustment (PDF pages then need the ExtGStates it names).
  bool usesStrokeAdjust() const { return usesStrokeAdjust_; }

  // Switches to a clip and fill colour, in points, for what the caller appends itself (text,
  // vector/pdf_text.h).
  void useClipAndColor(graphics::ClipId clip, const graphics::Color& color) {
    closeMatrixLevel();
    setClip(clip);
    setColor(color, false);
  }
  // Device pixels to points, as the page's paths are written.
  const graphics::Matrix& deviceToPoints() const { return deviceToPoints_; }

  std::string& out() { return out_; }

 private:
  void fill(const graphics::FillItem& item);
  void stroke(const graphics::FillItem& item, const DrawableItems::Stroke& stroke);
  void appendMatrix(const graphics::Matrix& m);
  void setClip(graphics::ClipId clip);
  void closeMatrixLevel();
  void restoreLevel();
  void setColor(const graphics::Color& color, bool forStroke);
  void setLineStyle(const graphics::StrokeStyle& style);
  // Writes the device path in points, first clipped to the far box if it reaches outside
  // (far_geometry.h).
  void appendDevicePath(const graphics::Path& path);
  // Writes the path's coordinates through `map` with `decimals` places.
  void appendPath(const graphics::Path& path, const graphics::Matrix& map, int decimals);

  const DrawableItems& drawable_;
  const graphics::Page& page_;
  const OperatorDialect& ops_;
  const graphics::Matrix deviceToPoints_;
  std::string out_;
  graphics::ClipId currentClip_ = 0;
  std::optional<graphics::Matrix> openMatrix_;  // the user-to-points matrix of the open stroke level
  bool openStrokeAdjust_ = false;               // and whether it turned stroke adjustment on
  std::optional<graphics::Color> fillColor_, strokeColor_;
  std::optional<graphics::StrokeStyle> lineStyle_;
  bool usesStrokeAdjust_ = false;
};

}  // namespace sinew::vector
