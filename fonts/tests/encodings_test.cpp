#include "fonts/encodings.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "fonts/font_file.h"
#include "fonts/font_map.h"

namespace sinew::fonts {
namespace {

TEST(Encodings, StandardEncodingLandmarks) {
  const Encoding& e = standardEncoding();
  EXPECT_EQ(e[0], ".notdef");
  EXPECT_EQ(e[040], "space");
  EXPECT_EQ(e[047], "quoteright");
  EXPECT_EQ(e[055], "hyphen");
  EXPECT_EQ(e['A'], "A");
  EXPECT_EQ(e[0140], "quoteleft");
  EXPECT_EQ(e[0177], ".notdef");
  EXPECT_EQ(e[0241], "exclamdown");
  EXPECT_EQ(e[0256], "fi");
  EXPECT_EQ(e[0302], "acute");
  EXPECT_EQ(e[0341], "AE");
  EXPECT_EQ(e[0373], "germandbls");
  EXPECT_EQ(e[0377], ".notdef");
}

TEST(Encodings, IsoLatin1IsGhostscriptsNotIso8859) {
  const Encoding& e = isoLatin1Encoding();
  EXPECT_EQ(e[047], "quoteright");  // ISO 8859-1 has quotesingle
  EXPECT_EQ(e[0140], "quoteleft");  // ISO 8859-1 has grave
  EXPECT_EQ(e[055], "minus");
  EXPECT_EQ(e[0220], "dotlessi");
  EXPECT_EQ(e[0221], "grave");
  EXPECT_EQ(e[0231], ".notdef");
  EXPECT_EQ(e[0237], "caron");
  EXPECT_EQ(e[0240], "space");
  EXPECT_EQ(e[0255], "hyphen");
  EXPECT_EQ(e[0311], "Eacute");
  EXPECT_EQ(e[0377], "ydieresis");
  for (int code = 0; code < 0200; ++code) {
    if (code != 055) {
      EXPECT_EQ(e[code], standardEncoding()[code]) << code;
    }
  }
}

TEST(Encodings, SymbolAndDingbatsLandmarks) {
  EXPECT_EQ(symbolEncoding()['a'], "alpha");
  EXPECT_EQ(symbolEncoding()[0240], "Euro");
  EXPECT_EQ(symbolEncoding()[0376], "bracerightbt");
  EXPECT_EQ(dingbatsEncoding()[041], "a1");
  EXPECT_EQ(dingbatsEncoding()[0376], "a191");
}

TEST(Encodings, StandardCodeLookup) {
  EXPECT_EQ(standardEncodingCode("A"), 'A');
  EXPECT_EQ(standardEncodingCode("acute"), 0302);
  EXPECT_FALSE(standardEncodingCode("Aacute").has_value());
  EXPECT_FALSE(standardEncodingCode(".notdef").has_value());
}

// `extrasUpTo`: codes from 0200 to this one may hold the URW fonts' additional glyphs.
void expectBuiltinEncodingMatches(std::string_view fontName, const Encoding& expected,
                                  size_t extrasUpTo = 0) {
  std::optional<std::string> path = FontMap().findFontFile(fontName);
  if (!path) GTEST_SKIP() << "fonts-urw-base35 missing";
  FontLoadResult loaded = FontFile::open(*path);
  ASSERT_TRUE(loaded.font) << loaded.error;
  int differences = 0;
  for (size_t code = 0; code < 256; ++code) {
    if (code >= 0200 && code <= extrasUpTo && expected[code] == ".notdef") continue;
    if (loaded.font->builtinEncoding()[code] != expected[code]) {
      ++differences;
      ADD_FAILURE() << fontName << " code " << code << ": font has "
                    << loaded.font->builtinEncoding()[code] << ", table " << expected[code];
    }
  }
  EXPECT_EQ(differences, 0);
}

TEST(Encodings, SymbolEncodingIsTheSymbolFontsOwn) {
  expectBuiltinEncodingMatches("Symbol", symbolEncoding(), 0200);
}

TEST(Encodings, DingbatsEncodingIsTheDingbatsFontsOwn) {
  expectBuiltinEncodingMatches("ZapfDingbats", dingbatsEncoding(), 0215);
}

TEST(Encodings, TextFontsUseStandardEncoding) {
  expectBuiltinEncodingMatches("Helvetica", standardEncoding());
}

}  // namespace
}  // namespace sinew::fonts
