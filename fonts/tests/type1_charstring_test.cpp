#include <gtest/gtest.h>

#include <map>
#include <random>

#include "fonts/encodings.h"
#include "fonts/type1.h"
#include "type1_builder.h"

namespace sinew::fonts {
namespace {

using testing::Program;
using namespace testing::ops;
using graphics::Point;
using graphics::Verb;

struct Font {
  std::vector<std::vector<uint8_t>> subrs;
  std::map<std::string, std::vector<uint8_t>> glyphs;

  CharstringContext context() const {
    CharstringContext c;
    c.lenIV = -1;
    c.subr = [this](int i) -> std::optional<std::span<const uint8_t>> {
      if (i < 0 || static_cast<size_t>(i) >= subrs.size()) return std::nullopt;
      return std::span<const uint8_t>(subrs[static_cast<size_t>(i)]);
    };
    c.glyphForStandardCode = [this](int code) -> std::optional<std::span<const uint8_t>> {
      if (code < 0 || code > 255) return std::nullopt;
      auto found = glyphs.find(std::string(standardEncoding()[static_cast<size_t>(code)]));
      if (found == glyphs.end()) return std::nullopt;
      return std::span<const uint8_t>(found->second);
    };
    return c;
  }
};

// The standard Subrs 0-3 every Type 1 font carries for flex and hint replacement.
Font fontWithStandardSubrs() {
  Font font;
  font.subrs.push_back(Program().n(3).n(0).op(callothersubr).op(pop).op(pop)
                           .op(setcurrentpoint).op(return_).bytes());
  font.subrs.push_back(Program().n(0).n(1).op(callothersubr).op(return_).bytes());
  font.subrs.push_back(Program().n(0).n(2).op(callothersubr).op(return_).bytes());
  font.subrs.push_back(Program().op(return_).bytes());
  return font;
}

Type1GlyphResult run(const Program& program, const Font& font = Font()) {
  return interpretCharstring(program.bytes(), font.context());
}

TEST(Charstring, SquareWithHsbw) {
  Program p;
  p.n(50).n(600).op(hsbw).n(100).op(vmoveto).n(400).op(hlineto).n(500).op(vlineto)
      .n(-400).op(hlineto).op(closepath).op(endchar);
  Type1GlyphResult r = run(p);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.sideBearing, (Point{50, 0}));
  EXPECT_EQ(r.advance, (Point{600, 0}));
  EXPECT_EQ(r.path.verbs(), (std::vector<Verb>{Verb::Move, Verb::Line, Verb::Line, Verb::Line,
                                                Verb::Close}));
  EXPECT_EQ(r.path.points(), (std::vector<Point>{{50, 100}, {450, 100}, {450, 600}, {50, 600}}));
}

TEST(Charstring, NumberEncodings) {
  Program p;
  p.n(-1000).n(100000).op(hsbw).n(107).n(-107).op(rmoveto).n(1131).n(-1131).op(rlineto)
      .op(endchar);
  Type1GlyphResult r = run(p);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.advance.x, 100000);
  EXPECT_EQ(r.path.points(), (std::vector<Point>{{-893, -107}, {238, -1238}}));
}

TEST(Charstring, CurvesAndSbw) {
  Program p;
  p.n(10).n(20).n(700).n(30).op(sbw).n(1).n(2).n(3).n(4).n(5).n(6).op(rrcurveto)
      .n(10).n(20).n(30).n(40).op(hvcurveto).n(1).n(2).n(3).n(4).op(vhcurveto).op(endchar);
  Type1GlyphResult r = run(p);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.sideBearing, (Point{10, 20}));
  EXPECT_EQ(r.advance, (Point{700, 30}));
  // No move before the first curve: the subpath starts at the glyph origin, as in gs.
  EXPECT_EQ(r.path.points(), (std::vector<Point>{{0, 0}, {11, 22}, {14, 26}, {19, 32},
                                                 {29, 32}, {49, 62}, {49, 102},
                                                 {49, 103}, {51, 106}, {55, 106}}));
}

TEST(Charstring, HintsAreIgnoredAndDivWorks) {
  Program p;
  p.n(0).n(500).op(hsbw).n(0).n(10).op(hstem).n(0).n(10).op(vstem)
      .n(1).n(2).n(3).n(4).n(5).n(6).op(hstem3).n(1).n(2).n(3).n(4).n(5).n(6).op(vstem3)
      .op(dotsection).n(7).n(2).op(div).n(1000).n(4).op(div).op(rmoveto).n(10).n(0).op(rlineto)
      .op(endchar);
  Type1GlyphResult r = run(p);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.path.points(), (std::vector<Point>{{3.5, 250}, {13.5, 250}}));
}

TEST(Charstring, LineWithoutMoveStartsAtTheOrigin) {
  // Ghostscript and FreeType agree: hsbw places the current point at the side bearing, but the
  // glyph's path continues from the origin, where show left the current point.
  Program p;
  p.n(40).n(500).op(hsbw).n(100).n(0).op(rlineto).n(10).op(hmoveto).n(5).op(vlineto).op(endchar);
  Type1GlyphResult r = run(p);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.path.points(), (std::vector<Point>{{0, 0}, {140, 0}, {150, 0}, {150, 5}}));
}

TEST(Charstring, ClosepathKeepsTheCurrentPoint) {
  // After closepath, a line without a move starts at the last point, not the subpath start.
  Program p;
  p.n(0).n(500).op(hsbw).n(100).n(0).op(rlineto).n(0).n(100).op(rlineto).op(closepath)
      .n(50).op(hlineto).op(endchar);
  Type1GlyphResult r = run(p);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.path.verbs(), (std::vector<Verb>{Verb::Move, Verb::Line, Verb::Line, Verb::Close,
                                                Verb::Move, Verb::Line}));
  EXPECT_EQ(r.path.points().back(), (Point{150, 100}));
}

TEST(Charstring, SubroutinesCallAndReturn) {
  Font font = fontWithStandardSubrs();
  font.subrs.push_back(Program().n(100).n(0).op(rlineto).op(return_).bytes());   // 4
  font.subrs.push_back(Program().n(4).op(callsubr).n(4).op(callsubr).op(return_).bytes());  // 5
  Program p;
  p.n(0).n(500).op(hsbw).n(5).op(callsubr).op(endchar);
  Type1GlyphResult r = run(p, font);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.path.points(), (std::vector<Point>{{0, 0}, {100, 0}, {200, 0}}));
}

TEST(Charstring, FlexBecomesTwoCurves) {
  Font font = fontWithStandardSubrs();
  Program p;
  p.n(0).n(1000).op(hsbw).n(100).n(100).op(rmoveto).n(1).op(callsubr)
      .n(50).n(0).op(rmoveto).n(2).op(callsubr);  // reference point (150,100)
  int deltas[6][2] = {{-40, 0}, {20, 10}, {20, 0}, {20, 0}, {20, -10}, {20, 0}};
  for (auto& d : deltas) p.n(d[0]).n(d[1]).op(rmoveto).n(2).op(callsubr);
  p.n(50).n(210).n(100).n(0).op(callsubr).n(20).n(0).op(rlineto).op(endchar);
  Type1GlyphResult r = run(p, font);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.path.verbs(), (std::vector<Verb>{Verb::Move, Verb::Cubic, Verb::Cubic, Verb::Line}));
  EXPECT_EQ(r.path.points(), (std::vector<Point>{{100, 100}, {110, 100}, {130, 110}, {150, 110},
                                                 {170, 110}, {190, 100}, {210, 100}, {230, 100}}));
}

TEST(Charstring, HintReplacementReturnsThree) {
  Font font = fontWithStandardSubrs();
  // Subrs 4 stands for a hint subroutine; it draws so that running it would show.
  font.subrs.push_back(Program().n(0).n(50).op(rlineto).op(return_).bytes());
  Program p;
  // 4 1 3 callothersubr pop callsubr: OtherSubr 3 hands back 3, so Subrs 3 (empty) runs.
  p.n(0).n(500).op(hsbw).n(4).n(1).n(3).op(callothersubr).op(pop).op(callsubr).n(10)
      .op(hlineto).op(endchar);
  Type1GlyphResult r = run(p, font);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.path.points(), (std::vector<Point>{{0, 0}, {10, 0}}));
}

TEST(Charstring, UnknownOtherSubrHandsArgumentsBack) {
  Program p;
  p.n(0).n(500).op(hsbw).n(7).n(9).n(2).n(25).op(callothersubr).op(pop).op(pop).op(rlineto)
      .op(endchar);
  Type1GlyphResult r = run(p);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.path.points(), (std::vector<Point>{{0, 0}, {7, 9}}));
}

TEST(Charstring, SeacComposesBaseAndAccent) {
  Font font;
  font.glyphs["A"] = Program().n(10).n(600).op(hsbw).n(100).n(0).op(rlineto).op(endchar).bytes();
  font.glyphs["acute"] = Program().n(30).n(300).op(hsbw).n(0).n(500).op(rmoveto).n(50).n(50)
                             .op(rlineto).op(endchar).bytes();
  Program p;
  p.n(10).n(600).op(hsbw).n(30).n(200).n(150).n('A').n(0302).op(seac);
  Type1GlyphResult r = run(p, font);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.advance, (Point{600, 0}));
  EXPECT_EQ(r.sideBearing, (Point{10, 0}));
  // The base's line starts at the origin and ends 100 past its side bearing (10,0); the accent's
  // side bearing point lands at sbx + adx = 210.
  EXPECT_EQ(r.path.points(), (std::vector<Point>{{0, 0}, {110, 0}, {210, 650}, {260, 700}}));
}

TEST(Charstring, SeacWithMissingComponentIsInvalid) {
  Program p;
  p.n(0).n(600).op(hsbw).n(0).n(0).n(0).n('A').n(0302).op(seac);
  EXPECT_EQ(run(p).status, Type1Status::InvalidFont);
}

TEST(Charstring, EncryptedWithLenIV) {
  Program p;
  p.n(0).n(250).op(hsbw).op(endchar);
  std::vector<uint8_t> plain = {9, 9, 9, 9};
  plain.insert(plain.end(), p.bytes().begin(), p.bytes().end());
  std::vector<uint8_t> cipher = testing::encryptType1(plain, kCharstringKey);
  CharstringContext context;
  Type1GlyphResult r = interpretCharstring(cipher, context);
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.advance.x, 250);
}

TEST(Charstring, MalformedProgramsAreInvalidFont) {
  Font font = fontWithStandardSubrs();
  font.subrs.push_back(Program().n(4).op(callsubr).op(return_).bytes());  // 4 calls itself
  std::vector<Program> bad(9);
  bad[0].op(rlineto);                                        // stack underflow
  bad[1].n(0).n(500).op(hsbw).n(99).op(callsubr);            // no such subr
  bad[2].n(0).n(500).op(hsbw).n(4).op(callsubr);             // unbounded recursion
  bad[3].n(1).n(0).op(div);                                  // division by zero
  bad[4].op(return_);                                        // return at top level
  bad[5].n(0).n(0).n(0).op(callothersubr);                   // flex end without flex
  bad[6].op(25);                                             // reserved operator
  bad[7].op(pop);                                            // nothing to pop
  for (int i = 0; i < 300; ++i) bad[8].n(1);                 // operand stack overflow
  for (size_t i = 0; i < bad.size(); ++i) {
    EXPECT_EQ(run(bad[i], font).status, Type1Status::InvalidFont) << "program " << i;
  }
  std::vector<uint8_t> truncatedNumber = {255, 0, 0};
  EXPECT_EQ(interpretCharstring(truncatedNumber, font.context()).status, Type1Status::InvalidFont);
}

TEST(Charstring, OperationCountIsBounded) {
  // Subrs nested 9 deep, each calling the next 8 times: 8^9 calls unless the count stops it.
  Font font = fontWithStandardSubrs();
  for (int level = 0; level < 9; ++level) {
    Program subr;
    for (int i = 0; i < 8; ++i) subr.n(5 + level).op(callsubr);
    font.subrs.push_back(subr.op(return_).bytes());
  }
  font.subrs.push_back(Program().n(1).n(0).op(rlineto).op(return_).bytes());
  Program p;
  p.n(0).n(500).op(hsbw).n(4).op(callsubr).op(endchar);
  EXPECT_EQ(run(p, font).status, Type1Status::InvalidFont);
}

TEST(Charstring, RandomBytesNeverCrash) {
  Font font = fontWithStandardSubrs();
  std::mt19937 random(12345);
  for (int i = 0; i < 4; ++i) {
    std::vector<uint8_t> subr(random() % 40);
    for (uint8_t& b : subr) b = static_cast<uint8_t>(random());
    font.subrs.push_back(subr);
  }
  font.glyphs["A"] = Program().n(0).n(10).op(hsbw).n(4).op(callsubr).op(endchar).bytes();
  font.glyphs["acute"] = font.subrs[4];
  CharstringContext context = font.context();
  int ok = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<uint8_t> bytes(random() % 64);
    // Bias towards small numbers and real operators so programs get somewhere.
    for (uint8_t& b : bytes) b = static_cast<uint8_t>(random() % 3 ? random() % 40 + 120 : random() % 35);
    Type1GlyphResult r = interpretCharstring(bytes, context);
    if (r.status == Type1Status::Ok) ++ok;
    for (Point q : r.path.points()) ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
  }
  EXPECT_GT(ok, 0);
}

}  // namespace
}  // namespace sinew::fonts
