#include "vector/pdf_text.h"

#include "vector/number_format.h"

namespace sinew::vector {

namespace {

constexpr int kMatrixDecimals = 6;
constexpr int kMoveDecimals = 5;  // text space is the em: 1e-5 em is far below a device pixel

bool sameLinearPart(const graphics::Matrix& a, const graphics::Matrix& b) {
  return a.a == b.a && a.b == b.b && a.c == b.c && a.d == b.d;
}

}  // namespace

void PdfTextWriter::show(const graphics::FillItem& item, const ShownGlyph& glyph) {
  if (inText_ && item.clip != clip_) end();
  content_.useClipAndColor(item.clip, item.color);
  std::string& out = content_.out();
  if (!inText_) {
    out += "BT\n";
    inText_ = true;
    clip_ = item.clip;
    font_ = 0;
    lineMatrix_.reset();
  }
  if (glyph.fontObject != font_) {
    out += "/F" + std::to_string(glyph.fontObject) + " 1 Tf\n";
    font_ = glyph.fontObject;
    fontsUsed_.insert(font_);
  }
  // Text space is the em (size 1): scale it to font units, then glyph space to the device and
  // to points.
  const graphics::Matrix m = graphics::concat(
      graphics::concat(graphics::Matrix::scaling(glyph.unitsPerEm, glyph.unitsPerEm), item.text->glyphToDevice),
      content_.deviceToPoints());
  std::optional<graphics::Matrix> inverse = lineMatrix_ ? lineMatrix_->inverted() : std::nullopt;
  if (lineMatrix_ && inverse && sameLinearPart(m, *lineMatrix_)) {
    const graphics::Point move = inverse->applyDelta({m.tx - lineMatrix_->tx, m.ty - lineMatrix_->ty});
    appendNumber(out, move.x, kMoveDecimals);
    out += ' ';
    appendNumber(out, move.y, kMoveDecimals);
    out += " Td ";
  } else {
    const double values[6] = {m.a, m.b, m.c, m.d, m.tx, m.ty};
    for (double v : values) {
      appendNumber(out, v, kMatrixDecimals);
      out += ' ';
    }
    out += "Tm ";
  }
  lineMatrix_ = m;
  out += '<' + glyph.code + "> Tj\n";
}

void PdfTextWriter::end() {
  if (!inText_) return;
  content_.out() += "ET\n";
  inText_ = false;
}

}  // namespace sinew::vector
