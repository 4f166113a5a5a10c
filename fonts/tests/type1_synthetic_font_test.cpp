// A Type 1 font made in the test, with the operators the URW fonts never use (seac, div, flex
// with its standard Subrs, hint replacement, sbw-free hsbw variants), loaded by FreeType and run
// through our interpreter: FreeType is the reference for seac placement and flex.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <string>

#include "fonts/font_file.h"
#include "fonts/type1.h"
#include "type1_builder.h"
#include "type1_font_reader.h"

namespace sinew::fonts {
namespace {

using graphics::Point;
using testing::Program;
using namespace testing::ops;

std::vector<uint8_t> withLeadBytes(const std::vector<uint8_t>& program) {
  std::vector<uint8_t> plain = {0x11, 0x22, 0x33, 0x44};
  plain.insert(plain.end(), program.begin(), program.end());
  return testing::encryptType1(plain, kCharstringKey);
}

void appendText(std::vector<uint8_t>& out, const std::string& text) {
  out.insert(out.end(), text.begin(), text.end());
}

void appendEntry(std::vector<uint8_t>& out, const std::string& head, const std::vector<uint8_t>& program,
                 const std::string& tail) {
  std::vector<uint8_t> cipher = withLeadBytes(program);
  appendText(out, head + " " + std::to_string(cipher.size()) + " RD ");
  out.insert(out.end(), cipher.begin(), cipher.end());
  appendText(out, " " + tail + "\n");
}

// A PFA file: clear text, then the private dictionary under binary eexec, then the trailer.
std::vector<uint8_t> buildFont(const std::vector<std::vector<uint8_t>>& subrs,
                               const std::map<std::string, std::vector<uint8_t>>& glyphs,
                               const std::map<int, std::string>& encoding,
                               const std::string& fontMatrix) {
  std::vector<uint8_t> file;
  appendText(file,
             "%!PS-AdobeFont-1.0: SinewTest 001.000\n"
             "11 dict begin\n"
             "/FontInfo 8 dict dup begin\n"
             "/FullName (Sinew Test) readonly def\n/FamilyName (Sinew) readonly def\n"
             "/Weight (Medium) readonly def\n/ItalicAngle -7.25 def\n/isFixedPitch false def\n"
             "/UnderlinePosition -90 def\n/UnderlineThickness 40 def\nend readonly def\n"
             "/FontName /SinewTest def\n/PaintType 0 def\n/FontType 1 def\n"
             "/FontMatrix " + fontMatrix + " readonly def\n"
             "/FontBBox {-50 -200 1000 900} readonly def\n"
             "/Encoding 256 array\n0 1 255 {1 index exch /.notdef put} for\n");
  for (const auto& [code, name] : encoding) {
    appendText(file, "dup " + std::to_string(code) + " /" + name + " put\n");
  }
  appendText(file, "readonly def\ncurrentdict end\ncurrentfile eexec\n");

  std::vector<uint8_t> priv;
  appendText(priv,
             "dup /Private 10 dict dup begin\n"
             "/RD {string currentfile exch readstring pop} executeonly def\n"
             "/ND {noaccess def} executeonly def\n/NP {noaccess put} executeonly def\n"
             "/MinFeature {16 16} def\n/password 5839 def\n/BlueValues [] def\n/lenIV 4 def\n"
             "/OtherSubrs [ {} {} {} {} ] ND\n");
  appendText(priv, "/Subrs " + std::to_string(subrs.size()) + " array\n");
  for (size_t i = 0; i < subrs.size(); ++i) appendEntry(priv, "dup " + std::to_string(i), subrs[i], "NP");
  appendText(priv, "ND\n2 index /CharStrings " + std::to_string(glyphs.size()) +
                       " dict dup begin\n");
  for (const auto& [name, program] : glyphs) appendEntry(priv, "/" + name, program, "ND");
  appendText(priv, "end\nend\nreadonly put\nnoaccess put\n"
                   "dup /FontName get exch definefont pop\nmark currentfile closefile\n");

  std::vector<uint8_t> cipher = testing::encryptType1(
      [&] { std::vector<uint8_t> p = {0xA5, 0x5A, 0x01, 0xFE}; p.insert(p.end(), priv.begin(), priv.end()); return p; }(),
      kEexecKey);
  file.insert(file.end(), cipher.begin(), cipher.end());
  appendText(file, "\n");
  for (int line = 0; line < 8; ++line) appendText(file, std::string(64, '0') + "\n");
  appendText(file, "cleartomark\n");
  return file;
}

struct SyntheticFont {
  std::vector<uint8_t> file;
  std::map<std::string, std::vector<uint8_t>> glyphs;
};

SyntheticFont makeFont(const std::string& fontMatrix = "[0.001 0 0 0.001 0 0]") {
  std::vector<std::vector<uint8_t>> subrs = {
      Program().n(3).n(0).op(callothersubr).op(pop).op(pop).op(setcurrentpoint).op(return_).bytes(),
      Program().n(0).n(1).op(callothersubr).op(return_).bytes(),
      Program().n(0).n(2).op(callothersubr).op(return_).bytes(),
      Program().op(return_).bytes(),
      Program().n(0).n(40).op(hstem).op(return_).bytes(),  // a hint replacement set
  };
  std::map<std::string, std::vector<uint8_t>> glyphs;
  glyphs[".notdef"] = Program().n(0).n(500).op(hsbw).op(endchar).bytes();
  glyphs["A"] = Program().n(15).n(700).op(hsbw).n(0).n(20).op(hstem).n(335).n(650).op(rlineto)
                    .n(335).n(-650).op(rlineto).op(closepath).op(endchar).bytes();
  glyphs["acute"] = Program().n(40).n(300).op(hsbw).n(0).n(700).op(rmoveto).n(120).n(0)
                        .op(rlineto).n(60).n(150).op(rlineto).op(closepath).op(endchar).bytes();
  // seac with the composite's side bearing (25) unlike the base's (15).
  glyphs["Aacute"] = Program().n(25).n(700).op(hsbw).n(40).n(250).n(30).n('A').n(0302)
                         .op(seac).bytes();
  glyphs["o"] = Program().n(30).n(560).op(hsbw).n(250).op(vmoveto).n(140).n(110).n(-250)
                    .n(140).op(vhcurveto).n(140).n(110).n(250).n(140).op(hvcurveto)
                    .n(-140).n(-110).n(250).n(-140).op(vhcurveto).n(-140).n(-110).n(-250)
                    .n(-140).op(hvcurveto).op(closepath).op(endchar).bytes();
  Program flex;
  flex.n(20).n(800).op(hsbw).n(0).n(300).op(rmoveto).n(200).op(hlineto).n(1).op(callsubr)
      .n(150).n(0).op(rmoveto).n(2).op(callsubr);
  int deltas[6][2] = {{-100, 0}, {50, 12}, {50, 0}, {50, 0}, {50, -12}, {50, 0}};
  for (auto& d : deltas) flex.n(d[0]).n(d[1]).op(rmoveto).n(2).op(callsubr);
  flex.n(50).n(520).n(300).n(0).op(callsubr).n(100).op(hlineto).n(-300).op(vlineto)
      .n(-600).op(hlineto).op(closepath).op(endchar);
  glyphs["f"] = flex.bytes();
  glyphs["d"] = Program().n(2000).n(4).op(div).n(1200).n(2).op(div).op(hsbw).n(600).n(3).op(div)
                    .n(0).op(rmoveto).n(4).n(1).n(3).op(callothersubr).op(pop).op(callsubr)
                    .n(900).n(2).op(div).n(0).op(rlineto).n(0).n(300).op(rlineto).op(closepath)
                    .op(endchar).bytes();
  SyntheticFont font;
  font.file = buildFont(subrs, glyphs, {{'A', "A"}, {0301, "Aacute"}, {'o', "o"}, {'f', "f"},
                                        {'d', "d"}, {0302, "acute"}},
                        fontMatrix);
  font.glyphs = glyphs;
  return font;
}

class SyntheticType1 : public ::testing::Test {
 protected:
  void SetUp() override {
    synthetic_ = makeFont();
    FontLoadResult loaded = FontFile::fromMemory(synthetic_.file);
    ASSERT_TRUE(loaded.font) << loaded.error;
    font_ = loaded.font;
    program_ = testing::readType1Program(synthetic_.file);
    ASSERT_TRUE(program_);
  }
  SyntheticFont synthetic_;
  std::shared_ptr<const FontFile> font_;
  std::optional<testing::Type1Program> program_;
};

TEST_F(SyntheticType1, FreeTypeReadsItsInfoAndEncoding) {
  EXPECT_EQ(font_->info().fontName, "SinewTest");
  EXPECT_EQ(font_->info().italicAngle, -7.25);
  EXPECT_EQ(font_->info().underlinePosition, -90);
  EXPECT_EQ(font_->info().bboxLeft, -50);
  EXPECT_EQ(font_->info().bboxTop, 900);
  EXPECT_EQ(font_->builtinEncoding()['A'], "A");
  EXPECT_EQ(font_->builtinEncoding()[0301], "Aacute");
  EXPECT_EQ(font_->builtinEncoding()['B'], ".notdef");
  EXPECT_EQ(font_->glyphNames().size(), synthetic_.glyphs.size());
}

TEST_F(SyntheticType1, OurReaderFindsWhatWeWrote) {
  EXPECT_EQ(program_->lenIV, 4);
  EXPECT_EQ(program_->subrs.size(), 5u);
  EXPECT_EQ(program_->charStrings.size(), synthetic_.glyphs.size());
  EXPECT_EQ(decryptCharstring(program_->charStrings.at("A"), 4), synthetic_.glyphs.at("A"));
}

TEST_F(SyntheticType1, EveryGlyphMatchesFreeType) {
  CharstringContext context = program_->context();
  for (const auto& [name, unused] : synthetic_.glyphs) {
    Type1GlyphResult ours = interpretCharstring(program_->charStrings.at(name), context);
    ASSERT_EQ(ours.status, Type1Status::Ok) << name;
    Glyph reference = font_->loadGlyph(name);
    EXPECT_EQ(ours.advance.x, reference.advanceX) << name;
    Point refMin, refMax, ourMin, ourMax;
    bool refNonEmpty = reference.outline.bounds(refMin, refMax);
    ASSERT_EQ(ours.path.bounds(ourMin, ourMax), refNonEmpty) << name;
    if (!refNonEmpty) continue;
    EXPECT_EQ(ourMin, refMin) << name;
    EXPECT_EQ(ourMax, refMax) << name;
    // Every FreeType point is one of ours (FreeType may drop a closing duplicate).
    for (Point p : reference.outline.points()) {
      bool found = false;
      for (Point q : ours.path.points()) found = found || (std::abs(p.x - q.x) < 1e-6 && std::abs(p.y - q.y) < 1e-6);
      EXPECT_TRUE(found) << name << " lacks (" << p.x << ", " << p.y << ")";
    }
  }
}

TEST_F(SyntheticType1, SeacPlacesTheAccentAtCompositeSideBearingPlusAdx) {
  Type1GlyphResult r = interpretCharstring(program_->charStrings.at("Aacute"), program_->context());
  ASSERT_EQ(r.status, Type1Status::Ok);
  // Accent's side bearing point: (25 + 250, 30), then its rmoveto 0 700.
  const auto& points = r.path.points();
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0], (Point{0, 0}));  // the base's first line starts at the origin
  EXPECT_EQ(points[1], (Point{350, 650}));
  EXPECT_EQ(points[3], (Point{275, 730}));
  EXPECT_EQ(r.sideBearing, (Point{25, 0}));
}

TEST_F(SyntheticType1, DivAndHintReplacement) {
  Type1GlyphResult r = interpretCharstring(program_->charStrings.at("d"), program_->context());
  ASSERT_EQ(r.status, Type1Status::Ok);
  EXPECT_EQ(r.sideBearing, (Point{500, 0}));
  EXPECT_EQ(r.advance, (Point{600, 0}));
  EXPECT_EQ(r.path.points(), (std::vector<Point>{{700, 0}, {1150, 0}, {1150, 300}}));
}

// The same font as PFB segments: 0x80, type (1 text, 2 binary, 3 end), little-endian length.
std::vector<uint8_t> toPfb(const std::vector<uint8_t>& pfa) {
  std::string_view text(reinterpret_cast<const char*>(pfa.data()), pfa.size());
  size_t binaryStart = text.find("eexec\n") + 6;
  size_t binaryEnd = text.find("\n" + std::string(64, '0'), binaryStart) + 1;
  std::vector<uint8_t> pfb;
  auto segment = [&](uint8_t type, size_t from, size_t to) {
    size_t length = to - from;
    pfb.insert(pfb.end(), {0x80, type, uint8_t(length), uint8_t(length >> 8), uint8_t(length >> 16),
                           uint8_t(length >> 24)});
    pfb.insert(pfb.end(), pfa.begin() + static_cast<long>(from), pfa.begin() + static_cast<long>(to));
  };
  segment(1, 0, binaryStart);
  segment(2, binaryStart, binaryEnd);
  segment(1, binaryEnd, pfa.size());
  pfb.insert(pfb.end(), {0x80, 3});
  return pfb;
}

TEST_F(SyntheticType1, LoadsAsPfbToo) {
  std::vector<uint8_t> pfb = toPfb(synthetic_.file);
  FontLoadResult loaded = FontFile::fromMemory(pfb);
  ASSERT_TRUE(loaded.font) << loaded.error;
  EXPECT_EQ(loaded.font->info().fontName, "SinewTest");
  EXPECT_EQ(loaded.font->info().italicAngle, -7.25);
  EXPECT_EQ(loaded.font->loadGlyph("o").outline.points(), font_->loadGlyph("o").outline.points());
  auto program = testing::readType1Program(pfb);
  ASSERT_TRUE(program);
  EXPECT_EQ(program->charStrings, program_->charStrings);
}

// Damaged fonts: whatever FreeType or our interpreter make of them, nothing may crash.
TEST_F(SyntheticType1, MutatedFontsNeverCrash) {
  std::mt19937 random(99);
  int loadedCount = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> file = synthetic_.file;
    for (int flips = 1 + static_cast<int>(random() % 8); flips > 0; --flips) {
      file[random() % file.size()] = static_cast<uint8_t>(random());
    }
    FontLoadResult loaded = FontFile::fromMemory(file);
    if (loaded.font) {
      ++loadedCount;
      for (const std::string& name : loaded.font->glyphNames()) loaded.font->loadGlyph(name);
    }
    if (auto program = testing::readType1Program(file)) {
      CharstringContext context = program->context();
      for (const auto& [name, charstring] : program->charStrings) interpretCharstring(charstring, context);
    }
  }
  EXPECT_GT(loadedCount, 0);
}

// FreeType maps outlines through a FontMatrix that is not [k 0 0 k 0 0]; FontFile undoes it.
TEST(SyntheticType1Skewed, OutlinesStayInGlyphSpace) {
  SyntheticFont synthetic = makeFont("[0.002 0 0.0005 0.002 0.05 0.1]");
  FontLoadResult loaded = FontFile::fromMemory(synthetic.file);
  ASSERT_TRUE(loaded.font) << loaded.error;
  EXPECT_EQ(loaded.font->info().fontMatrix, (graphics::Matrix{0.002, 0, 0.0005, 0.002, 0.05, 0.1}));
  auto program = testing::readType1Program(synthetic.file);
  ASSERT_TRUE(program);
  CharstringContext context = program->context();
  for (const auto& [name, charstring] : program->charStrings) {
    Type1GlyphResult ours = interpretCharstring(charstring, context);
    Glyph reference = loaded.font->loadGlyph(name);
    EXPECT_NEAR(reference.advanceX, ours.advance.x, 0.5 + 1e-9) << name;
    Point refMin{}, refMax{}, ourMin{}, ourMax{};
    ASSERT_EQ(reference.outline.bounds(refMin, refMax), ours.path.bounds(ourMin, ourMax)) << name;
    EXPECT_NEAR(refMin.x, ourMin.x, 0.5 + 1e-9) << name;
    EXPECT_NEAR(refMin.y, ourMin.y, 0.5 + 1e-9) << name;
    EXPECT_NEAR(refMax.x, ourMax.x, 0.5 + 1e-9) << name;
    EXPECT_NEAR(refMax.y, ourMax.y, 0.5 + 1e-9) << name;
  }
}

}  // namespace
}  // namespace sinew::fonts
