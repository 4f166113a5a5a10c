// The text record of a painted glyph (graphics/glyph_text.h): show.cpp calls this after it
// filled a glyph's outline, and the record goes onto that fill, for writers that keep text as
// text. Which font program stands behind a font dictionary is worked out once per font (FID).
#pragma once

#include <optional>

#include "graphics/geometry.h"
#include "interp/interpreter.h"

namespace sinew::operators {

struct PaintedGlyph {
  const interp::Object& font;          // the base font the glyph came from
  const interp::Object& glyphName;     // a name object (.notdef when unknown)
  std::optional<unsigned> glyphIndex;  // Type 42: the index in the sfnt
  graphics::Matrix glyphToDevice;      // sinew's glyph space to device, origin exact
  double advance = 0;                  // glyph space, along the baseline
};

// Attaches the record to the display list's last item, which must be the glyph's fill.
void recordGlyphText(interp::Interpreter& I, const PaintedGlyph& glyph);

}  // namespace sinew::operators
