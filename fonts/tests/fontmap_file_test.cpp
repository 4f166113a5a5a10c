#include "fonts/fontmap_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace sinew::fonts;

TEST(FontmapFile, ReadsFilesAliasesAndCollectionFaces) {
  auto entries = parseFontmap(
      "% comment /Not (this) ;\n"
      "/Times-Roman\t\t/NimbusRoman-Regular ;\n"
      "/CenturySchL-Ital (c059033l.pfb) ;\n"
      "/Nested (a\\(b\\)c(d).pfb) ;  % trailing comment\n"
      "/Face << /Path (/fonts/x.ttc) /SubfontID 2 >> ;\n");
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[0].fontName, "Times-Roman");
  EXPECT_EQ(entries[0].target, "NimbusRoman-Regular");
  EXPECT_TRUE(entries[0].isAlias);
  EXPECT_EQ(entries[1].target, "c059033l.pfb");
  EXPECT_FALSE(entries[1].isAlias);
  EXPECT_EQ(entries[2].target, "a(b)c(d).pfb");
  EXPECT_EQ(entries[3].fontName, "Face");
  EXPECT_EQ(entries[3].target, "/fonts/x.ttc");
  EXPECT_EQ(entries[3].subfontIndex, 2);
}

TEST(FontmapFile, ABadRecordLosesOnlyItself) {
  auto entries = parseFontmap(
      "/A /B /C ;\n/Good (good.pfb) ;\n/Empty () ;\n/NoPath << /SubfontID 1 >> ;\n"
      "/Unclosed << /Path (u.ttc) ;\n/Last /Alias ;\n"
      // Without its `;` a record runs into the next one, which is lost with it.
      "/NoEnd (x.pfb)\n/Swallowed (s.pfb) ;\n/Truncated (abc");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].fontName, "Good");
  EXPECT_EQ(entries[1].fontName, "Last");
}

// Ghostscript's own Fontmap.GS, when it is installed: every record parses.
TEST(FontmapFile, ParsesGhostscriptsFontmap) {
  const char* path = "/usr/share/ghostscript/10.00.0/Resource/Init/Fontmap.GS";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "Ghostscript 10.00.0 not installed";
  std::ifstream file(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  auto entries = parseFontmap(text);
  size_t records = 0;
  for (size_t at = text.find("\n/"); at != std::string::npos; at = text.find("\n/", at + 1)) ++records;
  EXPECT_EQ(entries.size(), records);
  bool helvetica = false;
  for (const auto& e : entries) helvetica |= e.fontName == "Helvetica" && e.target == "NimbusSans-Regular";
  EXPECT_TRUE(helvetica);
}
