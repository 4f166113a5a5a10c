#include "fonts/glyph_placement.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_GLYPH_H

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace sinew::fonts {

namespace {

// Ghostscript keeps matrices in single precision.
double single(double v) { return static_cast<double>(static_cast<float>(v)); }

// gxfapi.c: a matrix entry as 16.16, `(int)(v * 65536 + 0.5)`, truncating toward zero, so a
// negative entry rounds differently from a positive one of the same size.
std::optional<int64_t> toFracInt(double v) {
  double scaled = v * 65536.0 + 0.5;
  if (!std::isfinite(scaled) || std::abs(scaled) >= 2147483647.0) return std::nullopt;
  return static_cast<int64_t>(std::trunc(scaled));
}

int64_t truncToLong(double v) { return static_cast<int64_t>(std::trunc(v)); }

// fapi_ft.c transform_decompose: splits the 16.16 transform into a character size (26.6 points,
// about 1 pt for ordinary text) and the transform that is left, at the given resolutions.
// Ghostscript's serialised Type 1 font has 1 unit to the em in FreeType's terms, so the bound
// on the size uses its floor of 512 units per em; a TrueType font has its own units per em.
void decompose(FreeTypeScaling& s, double unitsPerEm) {
  const double kUnitsPerEmFloor = std::max(unitsPerEm, 512.0);
  double scaleX = std::hypot(static_cast<double>(s.xx), static_cast<double>(s.xy));
  double scaleY = std::hypot(static_cast<double>(s.yx), static_cast<double>(s.yy));
  double factX = 1.0, factY = 1.0;
  if (scaleX < 64.0 || scaleY < 64.0) {
    factX = 64.0 / scaleX;
    factY = 64.0 / scaleY;
    s.xx = truncToLong(static_cast<double>(s.xx) * factX);
    s.xy = truncToLong(static_cast<double>(s.xy) * factY);
    s.yx = truncToLong(static_cast<double>(s.yx) * factX);
    s.yy = truncToLong(static_cast<double>(s.yy) * factY);
    scaleX = std::hypot(static_cast<double>(s.xx), static_cast<double>(s.xy));
    scaleY = std::hypot(static_cast<double>(s.yx), static_cast<double>(s.yy));
  }
  unsigned xRes = s.xResolution, yRes = s.yResolution;
  if (xRes != yRes) {
    // Non-square resolutions: the ratio goes into the transform, the larger one is used.
    unsigned used = std::max(xRes, yRes);
    FT_Matrix ratio{static_cast<FT_Fixed>(static_cast<int>(static_cast<double>(xRes) / used * 65536)), 0, 0,
                    static_cast<FT_Fixed>(static_cast<int>(static_cast<double>(yRes) / used * 65536))};
    FT_Matrix t{static_cast<FT_Fixed>(s.xx), static_cast<FT_Fixed>(s.xy), static_cast<FT_Fixed>(s.yx),
                static_cast<FT_Fixed>(s.yy)};
    FT_Matrix_Multiply(&ratio, &t);
    s.xx = t.xx, s.xy = t.xy, s.yx = t.yx, s.yy = t.yy;
    xRes = static_cast<unsigned>(used / factX);
    yRes = static_cast<unsigned>(used / factY);
  } else {
    xRes = static_cast<unsigned>(xRes / factX);
    yRes = static_cast<unsigned>(yRes / factY);
  }
  scaleX /= 65536.0;
  scaleY /= 65536.0;
  scaleX = scaleY = std::min(scaleX, scaleY);
  if (scaleX < 1.0) {
    double fact = 1.016 / scaleX;  // FreeType will not take a size under 1 pt
    scaleX *= fact;
    scaleY *= fact;
  }
  if (scaleX * xRes < 2268.0 / 64.0) {
    double fact = (2400.0 / 64.0) / (xRes * scaleX);
    scaleX *= fact;
    scaleY *= fact;
  }
  double fact = 1.0;
  while (scaleY * yRes > kUnitsPerEmFloor * 72.0 && xRes > 0 && yRes > 0 && scaleX > 0 && scaleY > 0) {
    if (scaleY < yRes) {
      xRes >>= 1;
      yRes >>= 1;
      fact *= 2.0;
    } else {
      scaleX /= 1.25;
      scaleY /= 1.25;
    }
  }
  FT_Matrix size{static_cast<FT_Fixed>(65536.0 / scaleX * fact), 0, 0,
                 static_cast<FT_Fixed>(65536.0 / scaleY * fact)};
  FT_Matrix t{static_cast<FT_Fixed>(s.xx), static_cast<FT_Fixed>(s.xy), static_cast<FT_Fixed>(s.yx),
              static_cast<FT_Fixed>(s.yy)};
  FT_Matrix_Multiply(&t, &size);  // size = t x size
  s.xx = size.xx, s.xy = size.xy, s.yx = size.yx, s.yy = size.yy;
  s.xResolution = xRes;
  s.yResolution = yRes;
  s.charWidth = truncToLong(scaleX * 64);
  s.charHeight = truncToLong(scaleY * 64);
}

// FT_Set_Char_Size and FT_Request_Metrics: the size in 26.6 pixels per em.
int64_t scaledSize(int64_t charSize, unsigned resolution) {
  charSize = std::max<int64_t>(charSize, 64);
  if (resolution == 0) resolution = 72;
  return (charSize * resolution + 36) / 72;
}

}  // namespace

GlyphPlacement::GlyphPlacement(const graphics::Matrix& glyphToDevice, double xResolution,
                               double yResolution, unsigned unitsPerEm)
    : exact_{glyphToDevice.a, glyphToDevice.b, glyphToDevice.c, glyphToDevice.d, 0, 0} {
  if (!(xResolution >= 1 && yResolution >= 1 && xResolution < 1e6 && yResolution < 1e6)) return;
  // gxfapi.c gs_fapi_do_char: the glyph matrix without the resolution.
  double toPointsX = single(1.0 / single(xResolution / 72.0));
  double toPointsY = single(1.0 / single(yResolution / 72.0));
  auto a = toFracInt(single(single(exact_.a) * toPointsX));
  auto b = toFracInt(single(single(exact_.b) * toPointsY));
  auto c = toFracInt(single(single(exact_.c) * toPointsX));
  auto d = toFracInt(single(single(exact_.d) * toPointsY));
  if (!a || !b || !c || !d) return;  // Ghostscript scales such glyphs itself
  // FreeType's y axis points up, the device's down.
  scaling_.xx = *a;
  scaling_.xy = *c;
  scaling_.yx = -*b;
  scaling_.yy = -*d;
  if (std::hypot(static_cast<double>(scaling_.xx), static_cast<double>(scaling_.xy)) == 0 ||
      std::hypot(static_cast<double>(scaling_.yx), static_cast<double>(scaling_.yy)) == 0) {
    return;
  }
  scaling_.xResolution = static_cast<unsigned>(xResolution);
  scaling_.yResolution = static_cast<unsigned>(yResolution);
  decompose(scaling_, unitsPerEm);
  scaledWidth_ = scaledSize(scaling_.charWidth, scaling_.xResolution);
  scaledHeight_ = scaledSize(scaling_.charHeight, scaling_.yResolution);
  // Keep FreeType's 26.6 products in range (glyph units are at most a few thousand).
  constexpr int64_t kLimit = int64_t{1} << 40;
  followsGhostscript_ = scaledWidth_ > 0 && scaledHeight_ > 0 && scaledWidth_ < kLimit &&
                        scaledHeight_ < kLimit;
}

graphics::Point GlyphPlacement::placeOffset(graphics::Point p) const {
  constexpr double kMaxUnits = 1e7;
  if (!followsGhostscript_ || !(std::abs(p.x) < kMaxUnits && std::abs(p.y) < kMaxUnits)) {
    return exact_.applyDelta(p);
  }
  // FreeType rounds the charstring's coordinates to whole units, scales them by the size
  // (x_scale = 26.6 pixels per em, with 1 unit to the em), then applies the transform.
  FT_Vector v{static_cast<FT_Pos>(std::round(p.x)) * static_cast<FT_Pos>(scaledWidth_),
              static_cast<FT_Pos>(std::round(p.y)) * static_cast<FT_Pos>(scaledHeight_)};
  FT_Matrix t{static_cast<FT_Fixed>(scaling_.xx), static_cast<FT_Fixed>(scaling_.xy),
              static_cast<FT_Fixed>(scaling_.yx), static_cast<FT_Fixed>(scaling_.yy)};
  FT_Vector_Transform(&v, &t);
  return {static_cast<double>(v.x) / 64.0, -static_cast<double>(v.y) / 64.0};
}

namespace {

// Ghostscript adds the outline to the origin in 24.8 fixed point.
graphics::Point fixedOrigin(graphics::Point origin) {
  graphics::Point at{std::round(origin.x * 256) / 256, std::round(origin.y * 256) / 256};
  if (!std::isfinite(at.x) || !std::isfinite(at.y)) at = origin;
  return at;
}

}  // namespace

graphics::Path GlyphPlacement::placeScaled(const graphics::Path& offsets, graphics::Point origin) {
  graphics::Point at = fixedOrigin(origin);
  return offsets.transformed(graphics::Matrix{1, 0, 0, 1, at.x, at.y});
}

graphics::Path GlyphPlacement::place(const graphics::Path& glyph, graphics::Point origin) const {
  graphics::Point at = fixedOrigin(origin);
  graphics::Path placed;
  auto put = [&](graphics::Point p) { return at + placeOffset(p); };
  graphics::forEachSegment(glyph, [&](graphics::Verb verb, const graphics::Point* p) {
    switch (verb) {
      case graphics::Verb::Move: placed.moveTo(put(p[0])); break;
      case graphics::Verb::Line: placed.lineTo(put(p[0])); break;
      case graphics::Verb::Cubic: placed.cubicTo(put(p[0]), put(p[1]), put(p[2])); break;
      case graphics::Verb::Close: placed.close(); break;
    }
  });
  return placed;
}

}  // namespace sinew::fonts
