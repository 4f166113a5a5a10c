#include "vector/svg_text.h"

#include <cmath>

namespace sinew::vector {

namespace {

constexpr double kWordGapEms = 0.2;

void appendUtf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6));
    out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18));
    out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  }
}

// The characters as XML attribute and element text.
std::string xmlText(const std::u32string& text) {
  std::string out;
  for (char32_t c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else if (c >= 0x20 && c != 0xFFFE && c != 0xFFFF && !(c >= 0xD800 && c <= 0xDFFF)) appendUtf8(out, c);
  }
  return out;
}

}  // namespace

void SvgTextRun::add(const graphics::FillItem& fill, const std::string& pathElement) {
  const graphics::GlyphText& glyph = *fill.text;
  const graphics::Matrix& m = glyph.glyphToDevice;
  const graphics::Point origin{m.tx, m.ty};
  if (open_ && expectedOrigin_) {
    const double gap = std::hypot(origin.x - expectedOrigin_->x, origin.y - expectedOrigin_->y);
    if (gap > kWordGapEms * em_ && !text_.empty() && text_.back() != U' ') text_ += U' ';
  }
  open_ = true;
  clip_ = fill.clip;
  text_ += glyph.unicode;
  body_ += pathElement;
  const double unitsPerEm = glyph.font ? glyph.font->unitsPerEm : 1000;
  em_ = std::hypot(m.a, m.b) * unitsPerEm;
  const graphics::Point advance = m.applyDelta({glyph.advance, 0});
  expectedOrigin_ = origin + advance;
}

void SvgTextRun::end(std::string& out) {
  if (!open_) return;
  const std::string label = xmlText(text_);
  out += "<g aria-label=\"" + label + "\"><title>" + label + "</title>\n" + body_ + "</g>\n";
  open_ = false;
  text_.clear();
  body_.clear();
  expectedOrigin_.reset();
}

}  // namespace sinew::vector
