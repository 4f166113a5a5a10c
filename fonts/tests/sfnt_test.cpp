// Type 42 reassembly: sfnts strings joined (padding bytes dropped), the table directory checked,
// glyf and loca rebuilt from a GlyphDirectory; and the faces FreeType opens from the result.
#include "fonts/sfnt.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "fonts/memory_face.h"

namespace sinew::fonts {
namespace {

constexpr const char* kDejaVu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

std::vector<uint8_t> readFile(const char* path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

#define DEJAVU_OR_SKIP(var)              \
  std::vector<uint8_t> var = readFile(kDejaVu); \
  if (var.empty()) GTEST_SKIP() << "fonts-dejavu-core missing"

uint32_t read32(const std::vector<uint8_t>& b, size_t at) {
  return (uint32_t(b[at]) << 24) | (uint32_t(b[at + 1]) << 16) | (uint32_t(b[at + 2]) << 8) | b[at + 3];
}

TEST(JoinSfntStrings, DropsThePaddingByteOfOddStrings) {
  std::vector<uint8_t> a{1, 2, 3, 0xEE}, b{4, 5, 0xEE}, c{6};
  std::vector<std::span<const uint8_t>> strings{a, b, c};
  EXPECT_EQ(joinSfntStrings(strings), (std::vector<uint8_t>{1, 2, 3, 0xEE, 4, 5}));
}

TEST(ReadSfntDirectory, RefusesShortAndOutOfRangeDirectories) {
  std::string error;
  EXPECT_FALSE(readSfntDirectory(std::vector<uint8_t>{0, 1, 0, 0}, &error));
  EXPECT_FALSE(error.empty());
  // Two tables announced, room for none.
  std::vector<uint8_t> header{0, 1, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0};
  EXPECT_FALSE(readSfntDirectory(header));
  // One table starting far past the end.
  std::vector<uint8_t> past{0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 'g', 'l', 'y', 'f', 0, 0, 0, 0,
                            0x7f, 0xff, 0xff, 0xff, 0, 0, 0, 16};
  EXPECT_FALSE(readSfntDirectory(past));
}

TEST(ReadSfntDirectory, CutsATableThatRunsPastTheEnd) {
  std::vector<uint8_t> sfnt{0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 'h', 'e', 'a', 'd', 0, 0, 0, 0,
                            0, 0, 0, 28, 0, 0, 0x10, 0, 9, 9, 9, 9};
  std::optional<SfntDirectory> directory = readSfntDirectory(sfnt);
  ASSERT_TRUE(directory);
  ASSERT_NE(directory->find(sfntTag("head")), nullptr);
  EXPECT_EQ(directory->find(sfntTag("head"))->length, 4u);
  EXPECT_EQ(directory->find(sfntTag("glyf")), nullptr);
}

// The font split as producers split it: at every 1000 bytes (inside tables), each piece padded
// to odd length with a junk byte as the spec allows.
TEST(AssembleType42, SplitAndPaddedStringsGiveTheSameFont) {
  DEJAVU_OR_SKIP(ttf);
  std::vector<std::vector<uint8_t>> pieces;
  for (size_t at = 0; at < ttf.size(); at += 1000) {
    pieces.emplace_back(ttf.begin() + at, ttf.begin() + std::min(ttf.size(), at + 1000));
    if (pieces.back().size() % 2 == 0) pieces.back().push_back(0xAB);
  }
  std::vector<std::span<const uint8_t>> strings(pieces.begin(), pieces.end());
  SfntAssembly sfnt = assembleType42(strings, std::nullopt);
  ASSERT_TRUE(sfnt.error.empty()) << sfnt.error;
  EXPECT_EQ(sfnt.bytes, ttf);
}

struct GlyfAndLoca {
  std::vector<std::span<const uint8_t>> glyphs;
};

GlyfAndLoca splitGlyphs(const std::vector<uint8_t>& ttf) {
  std::optional<SfntDirectory> directory = readSfntDirectory(ttf);
  const SfntTable* head = directory->find(sfntTag("head"));
  const SfntTable* loca = directory->find(sfntTag("loca"));
  const SfntTable* glyf = directory->find(sfntTag("glyf"));
  bool longOffsets = ttf[head->offset + 51] == 1;
  size_t count = loca->length / (longOffsets ? 4 : 2) - 1;
  auto offset = [&](size_t i) -> size_t {
    size_t at = loca->offset + i * (longOffsets ? 4 : 2);
    return longOffsets ? read32(ttf, at) : 2 * ((ttf[at] << 8) | ttf[at + 1]);
  };
  GlyfAndLoca result;
  std::span<const uint8_t> glyfBytes(ttf.data() + glyf->offset, glyf->length);
  for (size_t i = 0; i < count; ++i) result.glyphs.push_back(glyfBytes.subspan(offset(i), offset(i + 1) - offset(i)));
  return result;
}

TEST(AssembleType42, GlyphDirectoryGivesTheSameOutlines) {
  DEJAVU_OR_SKIP(ttf);
  GlyfAndLoca split = splitGlyphs(ttf);
  GlyphDirectoryData directory(split.glyphs.begin(), split.glyphs.end());
  directory[36].reset();  // 'A' left out: an empty glyph
  std::vector<std::span<const uint8_t>> strings{ttf};
  SfntAssembly rebuilt = assembleType42(strings, directory);
  ASSERT_TRUE(rebuilt.error.empty()) << rebuilt.error;
  SfntFace::Result original = SfntFace::fromMemory(ttf);
  SfntFace::Result incremental = SfntFace::fromMemory(rebuilt.bytes);
  ASSERT_TRUE(original.face && incremental.face) << incremental.error;
  EXPECT_EQ(incremental.face->glyphCount(), original.face->glyphCount());
  for (unsigned gid : {1u, 37u, 68u, 200u, 1000u}) {
    Glyph a = original.face->loadGlyph(gid), b = incremental.face->loadGlyph(gid);
    EXPECT_EQ(a.outline.points(), b.outline.points()) << "glyph " << gid;
    EXPECT_EQ(a.advanceX, b.advanceX) << "glyph " << gid;
  }
  EXPECT_FALSE(original.face->loadGlyph(36).outline.points().empty());
  EXPECT_TRUE(incremental.face->loadGlyph(36).outline.points().empty());
  // Glyph space has the em as unit: DejaVu's advance of A is 1401 of 2048.
  EXPECT_DOUBLE_EQ(original.face->loadGlyph(36).advanceX, 1401.0 / 2048);
}

TEST(AssembleType42, GlyphDirectoryNeedsHeadAndMaxp) {
  std::vector<uint8_t> empty{0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  std::vector<std::span<const uint8_t>> strings{empty};
  SfntAssembly result = assembleType42(strings, GlyphDirectoryData{});
  EXPECT_TRUE(result.bytes.empty());
  EXPECT_NE(result.error.find("head"), std::string::npos);
}

TEST(SfntFace, RefusesWhatIsNotTrueType) {
  EXPECT_FALSE(SfntFace::fromMemory(std::vector<uint8_t>{0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}).face);
  EXPECT_FALSE(SfntFace::fromMemory(std::vector<uint8_t>(100, 0xff)).face);
}

TEST(SfntFace, ScaledGlyphIsHintedAtGhostscriptsScaling) {
  DEJAVU_OR_SKIP(ttf);
  SfntFace::Result face = SfntFace::fromMemory(ttf);
  ASSERT_TRUE(face.face);
  // 20 pt at 150 dpi, as GlyphPlacement computes it for FontMatrix x CTM.
  GlyphPlacement placement(graphics::Matrix{20 * 150.0 / 72, 0, 0, -20 * 150.0 / 72, 0, 0}, 150, 150,
                           face.face->unitsPerEm());
  ASSERT_TRUE(placement.followsGhostscript());
  EXPECT_EQ(placement.scaling().charWidth, 1279);  // what gs passes to FT_Set_Char_Size (traced)
  graphics::Path h = face.face->loadScaledGlyph(43, placement.scaling());  // 'H'
  ASSERT_FALSE(h.points().empty());
  // The classic interpreter puts the stems of H on whole pixels.
  for (graphics::Point p : h.points()) EXPECT_EQ(p.x, std::round(p.x)) << p.x;
}

}  // namespace
}  // namespace sinew::fonts
