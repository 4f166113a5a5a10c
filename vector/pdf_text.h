// Glyph fills written as PDF text: BT, Tf, Tm, Tj, ET. Consecutive glyphs of one font, clip and
// matrix share a text object and move on with Td; anything else ends it (end() before paths and
// images: q, Q and clipping are not allowed inside BT ... ET).
#pragma once

#include <optional>
#include <set>

#include "graphics/display_list.h"
#include "vector/content_stream.h"
#include "vector/pdf_fonts.h"

namespace sinew::vector {

class PdfTextWriter {
 public:
  explicit PdfTextWriter(ContentStreamBuilder& content) : content_(content) {}

  void show(const graphics::FillItem& item, const ShownGlyph& glyph);
  void end();
  // The fonts the page's text used, by object number (its resource name is /F<number>).
  const std::set<int>& fontsUsed() const { return fontsUsed_; }

 private:
  ContentStreamBuilder& content_;
  bool inText_ = false;
  graphics::ClipId clip_ = 0;
  int font_ = 0;
  std::optional<graphics::Matrix> lineMatrix_;  // the text line matrix in force
  std::set<int> fontsUsed_;
};

}  // namespace sinew::vector
