// The painting operators PDF content streams and PostScript share: paths as m/l/c/h, fills,
// clips inside save/restore, RGB colours. PdfWriter and EpsWriter differ only in the operator
// spellings (an OperatorDialect) and in how they draw images, so both build pages with this.
//
// Clipping: display-list clips form a tree and items name the node they are clipped by. The
// builder keeps at most one save level open: when an item's clip differs from the current one,
// it restores (dropping the old clip and resetting the colour it knows), saves, and intersects
// the chain of clip paths from the root down to the item's node.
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
  const char* setRgb;
  const char* matrixOpen;    // text before the six matrix numbers...
  const char* matrixClose;   // ...and after, concatenating the matrix to the CTM
};

extern const OperatorDialect kPdfOperators;
extern const OperatorDialect kPostScriptOperators;

class ContentStreamBuilder {
 public:
  ContentStreamBuilder(const DrawableItems& drawable, const OperatorDialect& ops);

  // Fills an item that `drawable` accepts, first switching to its clip and colour.
  void fill(const graphics::FillItem& item);
  // Switches to the image's clip (and, for masks, colour), then opens a save level and applies
  // `imageMatrix`; the caller appends the image itself and then calls endImage().
  void beginImage(const graphics::ImageItem& image, const graphics::Matrix& imageMatrix);
  void endImage();
  // Closes any open clip level and hands over the stream.
  std::string finish();

  // Switches to a clip and colour for what the caller appends itself (text, vector/pdf_text.h).
  void useClipAndColor(graphics::ClipId clip, const graphics::Color& color) {
    setClip(clip);
    setColor(color);
  }

  std::string& out() { return out_; }
  // The six numbers and the dialect's concatenation, e.g. "1 0 0 1 5 5 cm".
  void appendMatrix(const graphics::Matrix& m);

 private:
  void appendMatrix(const graphics::Matrix& m, int decimals);
  void setClip(graphics::ClipId clip);
  void setColor(const graphics::Color& color);
  // Writes the path, first clipped to the far box if it reaches outside (far_geometry.h).
  void appendPath(const graphics::Path& path);
  void appendPathInBox(const graphics::Path& path);
  void appendPoint(graphics::Point p);

  const DrawableItems& drawable_;
  const graphics::Page& page_;
  const OperatorDialect& ops_;
  std::string out_;
  graphics::ClipId currentClip_ = 0;
  std::optional<graphics::Color> currentColor_;
};

}  // namespace sinew::vector
