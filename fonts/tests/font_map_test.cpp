#include "fonts/font_map.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace sinew::fonts {
namespace {

TEST(FontMap, ThirtyFiveDistinctStandardFonts) {
  std::set<std::string_view> postScriptNames, urwNames;
  for (const StandardFont& font : standardFonts()) {
    postScriptNames.insert(font.postScriptName);
    urwNames.insert(font.urwName);
  }
  EXPECT_EQ(postScriptNames.size(), 35u);
  EXPECT_EQ(urwNames.size(), 35u);
}

TEST(FontMap, MapsAsGhostscriptFontmap) {
  EXPECT_EQ(urwNameFor("Courier"), "NimbusMonoPS-Regular");
  EXPECT_EQ(urwNameFor("Courier-BoldOblique"), "NimbusMonoPS-BoldItalic");
  EXPECT_EQ(urwNameFor("Helvetica"), "NimbusSans-Regular");
  EXPECT_EQ(urwNameFor("Helvetica-Narrow-BoldOblique"), "NimbusSansNarrow-BoldOblique");
  EXPECT_EQ(urwNameFor("Times-Roman"), "NimbusRoman-Regular");
  EXPECT_EQ(urwNameFor("Symbol"), "StandardSymbolsPS");
  EXPECT_EQ(urwNameFor("ZapfDingbats"), "D050000L");
  EXPECT_EQ(urwNameFor("NewCenturySchlbk-BoldItalic"), "C059-BdIta");
  EXPECT_EQ(urwNameFor("ZapfChancery-MediumItalic"), "Z003-MediumItalic");
  EXPECT_EQ(urwNameFor("AvantGarde-DemiOblique"), "URWGothic-DemiOblique");
  EXPECT_EQ(urwNameFor("Bookman-LightItalic"), "URWBookman-LightItalic");
  EXPECT_EQ(urwNameFor("Palatino-Roman"), "P052-Roman");
}

TEST(FontMap, UrwNamesResolveToThemselves) {
  EXPECT_EQ(urwNameFor("NimbusSans-Regular"), "NimbusSans-Regular");
  EXPECT_EQ(urwNameFor("P052-Bold"), "P052-Bold");
  EXPECT_FALSE(urwNameFor("Helvetica-Light").has_value());
  EXPECT_FALSE(urwNameFor("").has_value());
}

// Through fontconfig, as Ghostscript finds them: the .t1 files its Resource/Font links to, not
// the .pfb or .otf copies of the same faces.
TEST(FontMap, FindsEveryStandardFontAmongTheSystemFonts) {
  FontMap map;
  if (!map.findFontFile("Courier")) GTEST_SKIP() << "fonts-urw-base35 missing";
  for (const StandardFont& font : standardFonts()) {
    std::optional<std::string> path = map.findFontFile(font.postScriptName);
    ASSERT_TRUE(path.has_value()) << font.postScriptName;
    EXPECT_EQ(std::filesystem::path(*path).filename().string(), std::string(font.urwName) + ".t1");
  }
  EXPECT_FALSE(map.findFontFile("NoSuchFont").has_value());
}

TEST(FontMap, SearchDirectoriesAreOverridableAndOrdered) {
  std::filesystem::path root = std::filesystem::temp_directory_path() / "sinew_font_map_test";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "first");
  std::filesystem::create_directories(root / "second");
  std::ofstream(root / "second" / "NimbusSans-Regular.t1") << "x";
  std::ofstream(root / "first" / "MyFont.pfb") << "x";
  std::ofstream(root / "second" / "MyFont.t1") << "x";
  FontMap map({(root / "first").string(), (root / "second").string()}, false);
  EXPECT_EQ(map.findFontFile("Helvetica"), (root / "second" / "NimbusSans-Regular.t1").string());
  EXPECT_EQ(map.findFontFile("MyFont"), (root / "first" / "MyFont.pfb").string());
  EXPECT_FALSE(map.findFontFile("Courier").has_value());
  map.setSearchDirectories({});
  EXPECT_FALSE(map.findFontFile("Helvetica").has_value());
  std::filesystem::remove_all(root);
}

// A Fontmap in a search directory names files (beside it or on the search path) and aliases,
// and wins over files named after the font, as in Ghostscript.
TEST(FontMap, FontmapFilesInTheSearchPath) {
  std::filesystem::path root = std::filesystem::temp_directory_path() / "sinew_fontmap_test";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "maps");
  std::filesystem::create_directories(root / "fonts");
  std::ofstream(root / "maps" / "beside.pfb") << "x";
  std::ofstream(root / "fonts" / "onpath.t1") << "x";
  std::ofstream(root / "fonts" / "Plain.t1") << "x";
  std::ofstream(root / "fonts" / "Shadowed.t1") << "x";
  std::ofstream(root / "maps" / "Fontmap")
      << "% a Fontmap\n/Beside (beside.pfb) ;\n/OnPath (onpath.t1) ;\n"
         "/Absolute (" << (root / "fonts" / "Plain.t1").string() << ") ;\n"
         "/Alias /Beside ;\n/AliasOfAlias /Alias ;\n/ToPlain /Plain ;\n"
         "/Shadowed (beside.pfb) ;\n/Loop1 /Loop2 ;\n/Loop2 /Loop1 ;\n/Missing (nothing.pfb) ;\n";
  FontMap map({(root / "maps").string(), (root / "fonts").string()}, false);
  std::string beside = (root / "maps" / "beside.pfb").string();
  EXPECT_EQ(map.findFontFile("Beside"), beside);
  EXPECT_EQ(map.findFontFile("OnPath"), (root / "fonts" / "onpath.t1").string());
  EXPECT_EQ(map.findFontFile("Absolute"), (root / "fonts" / "Plain.t1").string());
  EXPECT_EQ(map.findFontFile("Alias"), beside);
  EXPECT_EQ(map.findFontFile("AliasOfAlias"), beside);
  EXPECT_EQ(map.findFontFile("ToPlain"), (root / "fonts" / "Plain.t1").string());
  EXPECT_EQ(map.findFontFile("Shadowed"), beside);
  EXPECT_FALSE(map.findFontFile("Loop1").has_value());
  EXPECT_FALSE(map.findFontFile("Missing").has_value());
  std::filesystem::remove_all(root);
}

// Ghostscript finds a font in a FONTPATH folder by the /FontName inside the file.
TEST(FontMap, FindsFontsInTheSearchPathByTheirFontName) {
  std::filesystem::path root = std::filesystem::temp_directory_path() / "sinew_fontname_test";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  std::ofstream(root / "a.pfa") << "%!PS-AdobeFont-1.0: Sinew-Test 001\n/FontType 1 def\n/FontName /Sinew-Test def\n";
  std::ofstream(root / "b.pfa") << "%!\n/FontType 1 def /FontName/Other def\n";
  std::ofstream(root / "notes.txt") << "/FontName /Sinew-Notes def\n";
  FontMap map({root.string()}, false);
  EXPECT_EQ(map.findFontFile("Sinew-Test"), (root / "a.pfa").string());
  EXPECT_EQ(map.findFontFile("Other"), (root / "b.pfa").string());
  EXPECT_FALSE(map.findFontFile("Sinew-Notes").has_value());
  std::filesystem::remove_all(root);
}

TEST(FontMap, RejectsNamesThatLeaveTheDirectory) {
  FontMap map;
  EXPECT_FALSE(map.findFontFile("../urw-base35/NimbusSans-Regular").has_value());
  EXPECT_FALSE(map.findFontFile("").has_value());
  EXPECT_FALSE(map.findFontFile(".hidden").has_value());
  EXPECT_FALSE(map.findFontFile(std::string_view("a\0b", 3)).has_value());
}

// Expected values checked against `gs` 10.0: `/Name findfont /FontName get` after substitution.
TEST(FontSubstitution, FollowsGhostscriptRule) {
  EXPECT_EQ(substituteFontName("Foo"), "Courier");
  EXPECT_EQ(substituteFontName("Foo-Bold"), "Helvetica-Bold");
  EXPECT_EQ(substituteFontName("Foo-Italic"), "Helvetica-Oblique");
  EXPECT_EQ(substituteFontName("Foo-BoldItalic"), "Helvetica-BoldOblique");
  EXPECT_EQ(substituteFontName("Foo-Serif-Bold"), "Times-Bold");
  EXPECT_EQ(substituteFontName("Foo-Sans"), "Courier");
  EXPECT_EQ(substituteFontName("Garamond"), "Palatino-Roman");
  EXPECT_EQ(substituteFontName("Arial-BoldMT"), "Helvetica-Bold");
  EXPECT_EQ(substituteFontName("GillSans-Bold"), "Helvetica-Bold");
  EXPECT_EQ(substituteFontName("Foo-Narrow-Bold"), "Helvetica-Narrow-Bold");
  EXPECT_EQ(substituteFontName("TimesNewRoman"), "Times-Roman");
  EXPECT_EQ(substituteFontName("Symbol-Bold"), "Symbol");
}

TEST(FontSubstitution, NeverReturnsTheRequestedName) {
  EXPECT_EQ(substituteFontName("Helvetica-Bold"), "Courier");
  EXPECT_EQ(substituteFontName(""), "Courier");
}

TEST(FontSubstitution, MessageMatchesGhostscript) {
  EXPECT_EQ(substitutionMessage("Foo-Bold", "Helvetica-Bold"),
            "Substituting font Helvetica-Bold for Foo-Bold.");
}

}  // namespace
}  // namespace sinew::fonts
