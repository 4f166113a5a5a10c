// The charstring interpreter against FreeType, glyph by glyph, over the URW fonts: the programs
// come from our own eexec decryption and Subrs/CharStrings scan, the reference from FontFile.
#include <gtest/gtest.h>

#include <cmath>

#include "fonts/font_file.h"
#include "fonts/font_map.h"
#include "fonts/type1.h"
#include "type1_font_reader.h"

namespace sinew::fonts {
namespace {

using graphics::Path;
using graphics::Point;
using graphics::Verb;

// The signed area of the path flattened to 32 chords per curve; every subpath counts as closed.
double flattenedArea(const Path& path) {
  double area = 0;
  Point start{}, last{};
  auto edge = [&](Point to) {
    area += cross(last, to);
    last = to;
  };
  forEachSegment(path, [&](Verb verb, const Point* p) {
    switch (verb) {
      case Verb::Move:
        edge(start);
        start = last = p[0];
        break;
      case Verb::Line: edge(p[0]); break;
      case Verb::Cubic: {
        Point p0 = last;
        for (int i = 1; i <= 32; ++i) {
          double t = i / 32.0, s = 1 - t;
          edge(p0 * (s * s * s) + p[0] * (3 * s * s * t) + p[1] * (3 * s * t * t) + p[2] * (t * t * t));
        }
        break;
      }
      case Verb::Close: edge(start); break;
    }
  });
  edge(start);
  return area / 2;
}

struct Comparison {
  int glyphs = 0;
  int mismatches = 0;
};

void compareGlyph(const std::string& fontName, const std::string& glyphName, const Glyph& reference,
                  const Type1GlyphResult& ours, Comparison& comparison) {
  ++comparison.glyphs;
  auto fail = [&](const std::string& what) {
    if (++comparison.mismatches <= 10) ADD_FAILURE() << fontName << " /" << glyphName << ": " << what;
  };
  if (ours.status != Type1Status::Ok) return fail("interpreter rejected it");
  if (std::abs(ours.advance.x - reference.advanceX) > 1e-6) {
    return fail("width " + std::to_string(ours.advance.x) + " vs " +
                std::to_string(reference.advanceX));
  }
  Point refMin, refMax, ourMin, ourMax;
  bool refHasPoints = reference.outline.bounds(refMin, refMax);
  bool ourHasPoints = ours.path.bounds(ourMin, ourMax);
  if (refHasPoints != ourHasPoints) return fail("one outline is empty");
  if (!refHasPoints) return;
  // FreeType rounds unscaled coordinates to whole units; ours keep the fractions of `div`.
  constexpr double kRounding = 0.5 + 1e-6;
  if (std::abs(refMin.x - ourMin.x) > kRounding || std::abs(refMin.y - ourMin.y) > kRounding ||
      std::abs(refMax.x - ourMax.x) > kRounding || std::abs(refMax.y - ourMax.y) > kRounding) {
    return fail("bounds differ");
  }
  double refArea = flattenedArea(reference.outline), ourArea = flattenedArea(ours.path);
  double perimeterScale = (refMax.x - refMin.x) + (refMax.y - refMin.y);
  if (std::abs(refArea - ourArea) > 1e-6 + kRounding * perimeterScale * 2) {
    fail("area " + std::to_string(ourArea) + " vs " + std::to_string(refArea));
  }
}

TEST(Type1AgainstFreeType, EveryGlyphOfEveryStandardFont) {
  FontMap map;
  int fontsCompared = 0;
  Comparison comparison;
  for (const StandardFont& font : standardFonts()) {
    std::optional<std::string> path = map.findFontFile(font.postScriptName);
    if (!path) continue;
    FontLoadResult loaded = FontFile::open(*path);
    ASSERT_TRUE(loaded.font) << loaded.error;
    std::optional<testing::Type1Program> program = testing::readType1Program(testing::readFileBytes(*path));
    ASSERT_TRUE(program) << *path;
    EXPECT_EQ(program->charStrings.size(), loaded.font->glyphNames().size()) << *path;
    CharstringContext context = program->context();
    for (const auto& [glyphName, charstring] : program->charStrings) {
      compareGlyph(std::string(font.postScriptName), glyphName, loaded.font->loadGlyph(glyphName),
                   interpretCharstring(charstring, context), comparison);
    }
    ++fontsCompared;
  }
  if (fontsCompared == 0) GTEST_SKIP() << "fonts-urw-base35 missing";
  EXPECT_EQ(fontsCompared, 35);
  EXPECT_GT(comparison.glyphs, 10000);
  EXPECT_EQ(comparison.mismatches, 0);
}

// FreeType ends each contour with a line back to its start; a Type 1 program usually leaves that
// to closepath. Drops such a line so both outlines list the same points.
Path withoutClosingLines(const Path& path) {
  Path out;
  const std::vector<Verb>& verbs = path.verbs();
  const Point* p = path.points().data();
  Point start{};
  for (size_t i = 0; i < verbs.size(); ++i) {
    switch (verbs[i]) {
      case Verb::Move: start = *p; out.moveTo(*p++); break;
      case Verb::Line:
        if (!(i + 1 < verbs.size() && verbs[i + 1] == Verb::Close && *p == start)) out.lineTo(*p);
        ++p;
        break;
      case Verb::Cubic: out.cubicTo(p[0], p[1], p[2]); p += 3; break;
      case Verb::Close: out.close(); break;
    }
  }
  return out;
}

// The exact check where it can be exact: glyphs whose programs use only whole numbers give the
// very points FreeType gives.
TEST(Type1AgainstFreeType, HelveticaPointsAreIdentical) {
  std::optional<std::string> path = FontMap().findFontFile("Helvetica");
  if (!path) GTEST_SKIP();
  FontLoadResult loaded = FontFile::open(*path);
  ASSERT_TRUE(loaded.font);
  auto program = testing::readType1Program(testing::readFileBytes(*path));
  ASSERT_TRUE(program);
  CharstringContext context = program->context();
  for (const char* name : {"H", "e", "l", "o", "a", "g", "S", "ampersand", "Aacute"}) {
    Path reference = withoutClosingLines(loaded.font->loadGlyph(name).outline);
    Type1GlyphResult ours = interpretCharstring(program->charStrings.at(name), context);
    ASSERT_EQ(ours.status, Type1Status::Ok) << name;
    Path ourPath = withoutClosingLines(ours.path);
    EXPECT_EQ(ourPath.verbs(), reference.verbs()) << name;
    ASSERT_EQ(ourPath.points().size(), reference.points().size()) << name;
    for (size_t i = 0; i < reference.points().size(); ++i) {
      EXPECT_NEAR(ourPath.points()[i].x, reference.points()[i].x, 1e-6) << name << " point " << i;
      EXPECT_NEAR(ourPath.points()[i].y, reference.points()[i].y, 1e-6) << name << " point " << i;
    }
    EXPECT_EQ(ours.advance.x, loaded.font->loadGlyph(name).advanceX) << name;
  }
}

}  // namespace
}  // namespace sinew::fonts
