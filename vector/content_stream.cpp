#include "vector/content_stream.h"

#include <algorithm>
#include <cmath>

#include "vector/drawable.h"
#include "vector/far_geometry.h"
#include "vector/number_format.h"

namespace sinew::vector {

using graphics::Point;
using graphics::Verb;

const OperatorDialect kPdfOperators{"f",  "f*", "W n", "W* n", "q", "Q", "rg", "RG", "", " cm", "S",
                                    "w",  "J",  "j",   "M",    "d", "/SAon gs"};
// The PostScript spellings of m, l, c and h are defined by EpsWriter's prolog.
const OperatorDialect kPostScriptOperators{
    "f",           "eofill",     "clip newpath", "eoclip newpath", "gsave",         "grestore",
    "setrgbcolor", nullptr,      "[",            "] concat",       "stroke",        "setlinewidth",
    "setlinecap",  "setlinejoin", "setmiterlimit", "setdash",      "true setstrokeadjust"};

namespace {

// Colours finer than 8 bits.
constexpr int kColorDecimals = 3;

}  // namespace

ContentStreamBuilder::ContentStreamBuilder(const DrawableItems& drawable, const OperatorDialect& ops)
    : drawable_(drawable), page_(drawable.page()), ops_(ops), deviceToPoints_(vector::deviceToPoints(page_)) {}

void ContentStreamBuilder::appendMatrix(const graphics::Matrix& m) {
  out_ += ops_.matrixOpen;
  const int linear = linearDecimals(m);
  const double values[6] = {m.a, m.b, m.c, m.d, m.tx, m.ty};
  for (int i = 0; i < 6; ++i) {
    if (i > 0) out_ += ' ';
    appendNumber(out_, values[i], i < 4 ? linear : kPointDecimals + 1);
  }
  out_ += ops_.matrixClose;
  out_ += '\n';
}

void ContentStreamBuilder::appendDevicePath(const graphics::Path& path) {
  withPathInBox(path, farBox(page_),
                [this](const graphics::Path& inBox) { appendPath(inBox, deviceToPoints_, kPointDecimals); });
}

void ContentStreamBuilder::appendPath(const graphics::Path& path, const graphics::Matrix& map, int decimals) {
  auto point = [&](Point p) {
    p = map.apply(p);
    appendNumber(out_, p.x, decimals);
    out_ += ' ';
    appendNumber(out_, p.y, decimals);
  };
  for (const graphics::Segment& s : graphics::segmentsOf(path)) {
    switch (s.verb) {
      case Verb::Move:
        point(s.points[0]);
        out_ += " m\n";
        break;
      case Verb::Line:
      case Verb::Cubic:
        // Readers reject a segment without a current point; start a subpath at its end instead.
        if (!s.hasCurrentPoint) {
          point(s.end());
          out_ += " m\n";
          break;
        }
        if (s.verb == Verb::Cubic) {
          point(s.points[0]);
          out_ += ' ';
          point(s.points[1]);
          out_ += ' ';
        }
        point(s.end());
        out_ += s.verb == Verb::Line ? " l\n" : " c\n";
        break;
      case Verb::Close:
        if (s.hasCurrentPoint) out_ += "h\n";
        break;
    }
  }
}

void ContentStreamBuilder::restoreLevel() {
  out_ += ops_.restore;
  out_ += '\n';
  // restore brings back a state this builder did not track
  fillColor_.reset();
  strokeColor_.reset();
  lineStyle_.reset();
}

void ContentStreamBuilder::closeMatrixLevel() {
  if (!openMatrix_) return;
  openMatrix_.reset();
  restoreLevel();
}

void ContentStreamBuilder::setClip(graphics::ClipId clip) {
  closeMatrixLevel();
  if (clip == currentClip_) return;
  if (currentClip_ != 0) restoreLevel();
  currentClip_ = clip;
  if (clip == 0) return;
  out_ += ops_.save;
  out_ += '\n';
  for (graphics::ClipId id : drawable_.clipChain(clip)) {
    const graphics::ClipNode& node = page_.clips[id];
    appendDevicePath(node.path);
    out_ += node.rule == graphics::FillRule::EvenOdd ? ops_.evenOddClip : ops_.clip;
    out_ += '\n';
  }
}

void ContentStreamBuilder::setColor(const graphics::Color& color, bool forStroke) {
  const bool shared = ops_.setStrokeRgb == nullptr;
  std::optional<graphics::Color>& current = forStroke && !shared ? strokeColor_ : fillColor_;
  if (current && *current == color) return;
  current = color;
  for (float component : {color.r, color.g, color.b}) {
    const double clamped = component >= 0 ? (component <= 1 ? component : 1.0) : 0.0;  // NaN -> 0
    appendNumber(out_, clamped, kColorDecimals);
    out_ += ' ';
  }
  out_ += forStroke && !shared ? ops_.setStrokeRgb : ops_.setRgb;
  out_ += '\n';
}

void ContentStreamBuilder::setLineStyle(const graphics::StrokeStyle& style) {
  const graphics::StrokeStyle* known = lineStyle_ ? &*lineStyle_ : nullptr;
  const int decimals = decimalsMappedToPoints(*openMatrix_);
  auto number = [&](double value, int places, const char* op) {
    appendNumber(out_, value, places);
    out_ += ' ';
    out_ += op;
    out_ += '\n';
  };
  if (!known || known->lineWidth != style.lineWidth) number(std::abs(style.lineWidth), decimals, ops_.lineWidth);
  if (!known || known->cap != style.cap) number(int(style.cap), 0, ops_.lineCap);
  if (!known || known->join != style.join) number(int(style.join), 0, ops_.lineJoin);
  // Both formats refuse mitre limits below 1; PostScript's setmiterlimit already did too.
  if (!known || known->miterLimit != style.miterLimit) number(std::max(style.miterLimit, 1.0), 4, ops_.miterLimit);
  if (!known || known->dashArray != style.dashArray || known->dashOffset != style.dashOffset) {
    out_ += '[';
    for (size_t i = 0; i < style.dashArray.size(); ++i) {
      if (i > 0) out_ += ' ';
      appendNumber(out_, style.dashArray[i], decimals);
    }
    out_ += "] ";
    number(style.dashOffset, decimals, ops_.dash);
  }
  lineStyle_ = style;
}

void ContentStreamBuilder::fill(const graphics::FillItem& item) {
  setClip(item.clip);
  setColor(item.color, false);
  appendDevicePath(item.path);
  out_ += item.rule == graphics::FillRule::EvenOdd ? ops_.evenOddFill : ops_.fill;
  out_ += '\n';
}

void ContentStreamBuilder::stroke(const graphics::FillItem& item, const DrawableItems::Stroke& stroke) {
  const graphics::Matrix userToPoints = graphics::concat(stroke.ctm, deviceToPoints_);
  const bool strokeAdjust = stroke.style->strokeAdjust;
  if (currentClip_ != item.clip || openMatrix_ != userToPoints || openStrokeAdjust_ != strokeAdjust) {
    setClip(item.clip);
    out_ += ops_.save;
    out_ += '\n';
    appendMatrix(userToPoints);
    openMatrix_ = userToPoints;
    openStrokeAdjust_ = strokeAdjust;
    if (strokeAdjust) {
      out_ += ops_.strokeAdjustOn;
      out_ += '\n';
      usesStrokeAdjust_ = true;
    }
  }
  setColor(item.color, true);
  setLineStyle(*stroke.style);
  appendPath(stroke.userPath, graphics::Matrix(), decimalsMappedToPoints(userToPoints));
  out_ += ops_.stroke;
  out_ += '\n';
}

void ContentStreamBuilder::paint(const graphics::FillItem& item) {
  if (std::optional<DrawableItems::Stroke> s = drawable_.strokeOf(item)) stroke(item, *s);
  else fill(item);
}

void ContentStreamBuilder::beginImage(const graphics::ImageItem& image, const graphics::Matrix& imageToDevice) {
  setClip(image.clip);
  if (image.isMask) setColor(image.color, false);
  out_ += ops_.save;
  out_ += '\n';
  appendMatrix(graphics::concat(imageToDevice, deviceToPoints_));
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
