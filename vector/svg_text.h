// What SVG keeps of text: the glyphs stay paths, and each run of glyphs (consecutive glyph fills
// under one clip) is a group labelled with its characters (aria-label and <title>), so that
// assistive technology and text tools read the words. A space goes where the pen jumps by
// more than a fifth of an em beyond the previous glyph's advance, or to another line.
#pragma once

#include <optional>
#include <string>

#include "graphics/display_list.h"

namespace sinew::vector {

class SvgTextRun {
 public:
  bool open() const { return open_; }
  graphics::ClipId clip() const { return clip_; }
  // Starts a run under `clip` (after ending any other) or continues it with the glyph's path.
  void add(const graphics::FillItem& fill, const std::string& pathElement);
  // Appends the labelled group to `out` and starts over.
  void end(std::string& out);

 private:
  bool open_ = false;
  graphics::ClipId clip_ = 0;
  std::u32string text_;
  std::string body_;
  std::optional<graphics::Point> expectedOrigin_;  // where the next glyph would follow on
  double em_ = 0;                                  // the previous glyph's em, in device pixels
};

}  // namespace sinew::vector
