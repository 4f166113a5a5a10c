#include "vector/content_stream.h"

#include "vector/drawable.h"
#include "vector/far_geometry.h"
#include "vector/number_format.h"

namespace sinew::vector {

using graphics::Point;
using graphics::Verb;

const OperatorDialect kPdfOperators{"f", "f*", "W n", "W* n", "q", "Q", "rg", "", " cm"};
// The PostScript spellings of m, l, c and h are defined by EpsWriter's prolog.
const OperatorDialect kPostScriptOperators{
    "f", "eofill", "clip newpath", "eoclip newpath", "gsave", "grestore", "setrgbcolor", "[", "] concat"};

namespace {

// Device pixels to a thousandth, colours finer than 8 bits, matrices a little finer still.
constexpr int kCoordinateDecimals = 3;
constexpr int kColorDecimals = 4;
constexpr int kMatrixDecimals = 6;
// The page matrix is 72 / resolution: keep its digits even at absurd resolutions.
constexpr int kPageMatrixDecimals = 9;

}  // namespace

ContentStreamBuilder::ContentStreamBuilder(const DrawableItems& drawable, const OperatorDialect& ops)
    : drawable_(drawable), page_(drawable.page()), ops_(ops) {
  appendMatrix(deviceToPoints(page_), kPageMatrixDecimals);
  out_ += '\n';
}

void ContentStreamBuilder::appendMatrix(const graphics::Matrix& m) { appendMatrix(m, kMatrixDecimals); }

void ContentStreamBuilder::appendMatrix(const graphics::Matrix& m, int decimals) {
  out_ += ops_.matrixOpen;
  const double values[6] = {m.a, m.b, m.c, m.d, m.tx, m.ty};
  for (int i = 0; i < 6; ++i) {
    if (i > 0) out_ += ' ';
    appendNumber(out_, values[i], decimals);
  }
  out_ += ops_.matrixClose;
}

void ContentStreamBuilder::appendPoint(Point p) {
  appendNumber(out_, p.x, kCoordinateDecimals);
  out_ += ' ';
  appendNumber(out_, p.y, kCoordinateDecimals);
}

void ContentStreamBuilder::appendPath(const graphics::Path& path) {
  withPathInBox(path, farBox(page_), [this](const graphics::Path& inBox) { appendPathInBox(inBox); });
}

void ContentStreamBuilder::appendPathInBox(const graphics::Path& path) {
  for (const graphics::Segment& s : graphics::segmentsOf(path)) {
    switch (s.verb) {
      case Verb::Move:
        appendPoint(s.points[0]);
        out_ += " m\n";
        break;
      case Verb::Line:
      case Verb::Cubic:
        // Readers reject a segment without a current point; start a subpath at its end instead.
        if (!s.hasCurrentPoint) {
          appendPoint(s.end());
          out_ += " m\n";
          break;
        }
        if (s.verb == Verb::Cubic) {
          appendPoint(s.points[0]);
          out_ += ' ';
          appendPoint(s.points[1]);
          out_ += ' ';
        }
        appendPoint(s.end());
        out_ += s.verb == Verb::Line ? " l\n" : " c\n";
        break;
      case Verb::Close:
        if (s.hasCurrentPoint) out_ += "h\n";
        break;
    }
  }
}

void ContentStreamBuilder::setClip(graphics::ClipId clip) {
  if (clip == currentClip_) return;
  if (currentClip_ != 0) {
    out_ += ops_.restore;
    out_ += '\n';
    currentColor_.reset();  // restore brings back a colour this builder did not track
  }
  currentClip_ = clip;
  if (clip == 0) return;
  out_ += ops_.save;
  out_ += '\n';
  for (graphics::ClipId id : drawable_.clipChain(clip)) {
    const graphics::ClipNode& node = page_.clips[id];
    appendPath(node.path);
    out_ += node.rule == graphics::FillRule::EvenOdd ? ops_.evenOddClip : ops_.clip;
    out_ += '\n';
  }
}

void ContentStreamBuilder::setColor(const graphics::Color& color) {
  if (currentColor_ && *currentColor_ == color) return;
  currentColor_ = color;
  for (float component : {color.r, color.g, color.b}) {
    const double clamped = component >= 0 ? (component <= 1 ? component : 1.0) : 0.0;  // NaN -> 0
    appendNumber(out_, clamped, kColorDecimals);
    out_ += ' ';
  }
  out_ += ops_.setRgb;
  out_ += '\n';
}

void ContentStreamBuilder::fill(const graphics::FillItem& item) {
  setClip(item.clip);
  setColor(item.color);
  appendPath(item.path);
  out_ += item.rule == graphics::FillRule::EvenOdd ? ops_.evenOddFill : ops_.fill;
  out_ += '\n';
}

void ContentStreamBuilder::beginImage(const graphics::ImageItem& image, const graphics::Matrix& imageMatrix) {
  setClip(image.clip);
  if (image.isMask) setColor(image.color);
  out_ += ops_.save;
  out_ += '\n';
  appendMatrix(imageMatrix);
  out_ += '\n';
}

void ContentStreamBuilder::endImage() {
  out_ += ops_.restore;
  out_ += '\n';
}

std::string ContentStreamBuilder::finish() {
  setClip(0);
  return std::move(out_);
}

}  // namespace sinew::vector
