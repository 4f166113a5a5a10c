// CFF faces from bare CFF data (the CFF table of OpenType fonts on the system): name-keyed
// fonts by glyph index and name, CID-keyed ones by CID.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "fonts/memory_face.h"
#include "fonts/sfnt.h"

namespace sinew::fonts {
namespace {

constexpr const char* kBonum = "/usr/share/texmf/fonts/opentype/public/tex-gyre/texgyrebonum-regular.otf";
constexpr const char* kNotoCjk = "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc";

std::vector<uint8_t> readFile(const char* path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

uint32_t read32(const std::vector<uint8_t>& b, size_t at) {
  return (uint32_t(b[at]) << 24) | (uint32_t(b[at + 1]) << 16) | (uint32_t(b[at + 2]) << 8) | b[at + 3];
}

// The 'CFF ' table of an OpenType font, or of the first font of a collection (whose table
// offsets count from the start of the file).
std::vector<uint8_t> cffTable(const char* path) {
  std::vector<uint8_t> file = readFile(path);
  if (file.size() < 16) return {};
  size_t directoryAt = read32(file, 0) == sfntTag("ttcf") ? read32(file, 12) : 0;
  if (directoryAt + 12 > file.size()) return {};
  size_t count = (file[directoryAt + 4] << 8) | file[directoryAt + 5];
  for (size_t i = 0; i < count; ++i) {
    size_t at = directoryAt + 12 + 16 * i;
    if (read32(file, at) != sfntTag("CFF ")) continue;
    size_t offset = read32(file, at + 8), length = read32(file, at + 12);
    if (offset + length > file.size()) return {};
    return {file.begin() + offset, file.begin() + offset + length};
  }
  return {};
}

TEST(CffFace, NameKeyedFontByIndexAndName) {
  std::vector<uint8_t> cff = cffTable(kBonum);
  if (cff.empty()) GTEST_SKIP() << "TeX Gyre Bonum missing";
  EXPECT_EQ(CffFace::fontCount(cff), 1);
  CffFace::Result face = CffFace::fromMemory(cff);
  ASSERT_TRUE(face.face) << face.error;
  EXPECT_FALSE(face.face->isCidKeyed());
  EXPECT_EQ(face.face->info().fontName, "TeXGyreBonum-Regular");
  EXPECT_DOUBLE_EQ(face.face->info().fontMatrix.a, 0.001);
  const auto& names = face.face->glyphNames();
  auto a = std::find(names.begin(), names.end(), "A");
  ASSERT_NE(a, names.end());
  Glyph glyph = face.face->loadGlyph(static_cast<unsigned>(a - names.begin()));
  EXPECT_FALSE(glyph.outline.points().empty());
  EXPECT_GT(glyph.advanceX, 600);
  EXPECT_LT(glyph.advanceX, 900);
  EXPECT_EQ(face.face->builtinEncoding()['A'], "A");
  EXPECT_TRUE(face.face->loadGlyph(1u << 30).outline.points().empty());
}

TEST(CffFace, CidKeyedFontByCid) {
  std::vector<uint8_t> cff = cffTable(kNotoCjk);
  if (cff.empty()) GTEST_SKIP() << "fonts-noto-cjk missing";
  CffFace::Result face = CffFace::fromMemory(cff);
  ASSERT_TRUE(face.face) << face.error;
  ASSERT_TRUE(face.face->isCidKeyed());
  // Noto Sans CJK is in Adobe-Identity order: CID = glyph index.
  std::optional<unsigned> index = face.face->glyphIndexOfCid(1000);
  ASSERT_TRUE(index);
  EXPECT_EQ(*index, 1000u);
  Glyph byCid = face.face->loadGlyphByCid(1000);
  Glyph byIndex = face.face->loadGlyph(1000);
  EXPECT_FALSE(byCid.outline.points().empty());
  EXPECT_EQ(byCid.outline.points(), byIndex.outline.points());
  EXPECT_EQ(face.face->loadGlyphByCid(1u << 30).outline.points(), face.face->loadGlyphByCid(0).outline.points());
}

TEST(CffFace, RefusesWhatIsNotCff) {
  EXPECT_EQ(CffFace::fontCount(std::vector<uint8_t>{1, 0, 4, 4}), 0);
  EXPECT_FALSE(CffFace::fromMemory(std::vector<uint8_t>{1, 0, 4, 4}).face);
  EXPECT_FALSE(CffFace::fromMemory(std::vector<uint8_t>(64, 0)).face);
}

}  // namespace
}  // namespace sinew::fonts
