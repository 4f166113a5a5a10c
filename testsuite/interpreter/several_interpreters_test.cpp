// Several interpreters in one process: each keeps all its state (issue 12), so two running the
// same programs on two threads at once produce what each produces alone.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "support.h"

namespace sinew::testing {
namespace {

// A Type 3 font, a skeletal stroke, a procedure-fed filter and the loops around them.
const char* const kPrograms[] = {
    R"(/T3 << /FontType 3 /FontMatrix [0.01 0 0 0.01 0 0] /FontBBox [0 0 100 100]
           /Encoding StandardEncoding
           /BuildChar { 100 0 setcharwidth exch pop 10 mod 10 mul dup 0 exch 50 exch 100 rectfill } >>
       definefont pop
       1 1 20 { /T3 findfont exch scalefont setfont 10 200 moveto (PostScript) show
                currentpoint exch = = } for showpage)",
    R"(/leaf << /Picture { 0 -5 moveto 30 -12 70 -12 100 0 curveto 70 12 30 12 0 5 curveto
                          closepath fill } >> defstroke
       /leaf setstroke 12 setstrokewidth
       0 1 30 { dup 10 mul 20 add 20 moveto 15 mul 300 lineto stroke } for showpage)",
    R"(/n 0 def
       /src { /n n 1 add def n 400 le { (0123456789abcdef) } { () } ifelse } def
       /f { src } /ASCIIHexDecode filter def
       0 1 200 { pop f read { 255 div setgray 0 0 300 300 rectfill } if } for
       f 1000 string readstring pop length = showpage)",
};

struct Result {
  std::string error, output;
  std::vector<raster::Image> pages;
};

Result runAll() {
  Result r;
  for (const char* program : kPrograms) {
    TestInterpreter t;
    r.error += t.runJob(program) + ";";
    r.output += t.output + ";";
    for (auto& page : t.pages) r.pages.push_back(std::move(page));
  }
  return r;
}

void expectSame(const Result& a, const Result& b) {
  EXPECT_EQ(a.error, b.error);
  EXPECT_EQ(a.output, b.output);
  ASSERT_EQ(a.pages.size(), b.pages.size());
  for (size_t i = 0; i < a.pages.size(); ++i) EXPECT_EQ(a.pages[i].pixels, b.pages[i].pixels) << "page " << i;
}

TEST(SeveralInterpreters, TwoThreadsGiveWhatEachGivesAlone) {
  Result alone = runAll();
  // The programs did their work: no error, something printed, three pages with ink on them.
  EXPECT_EQ(alone.error, ";;;");
  EXPECT_NE(alone.output.find("1000"), std::string::npos);
  ASSERT_EQ(alone.pages.size(), 3u);
  for (const auto& page : alone.pages) {
    bool inked = false;
    for (size_t i = 0; i < page.pixels.size() && !inked; i += 4) inked = page.pixels[i] != 255;
    EXPECT_TRUE(inked);
  }
  for (int round = 0; round < 3; ++round) {
    Result first, second;
    std::thread a([&] { first = runAll(); });
    std::thread b([&] { second = runAll(); });
    a.join();
    b.join();
    expectSame(alone, first);
    expectSame(alone, second);
  }
}

TEST(SeveralInterpreters, InterleavedOnOneThreadKeepTheirOwnState) {
  // A Type 3 glyph of one interpreter does not see the other's show in progress.
  TestInterpreter a, b;
  const char* font = R"(/T3 << /FontType 3 /FontMatrix [0.01 0 0 0.01 0 0] /FontBBox [0 0 100 100]
      /Encoding StandardEncoding /BuildChar { pop pop 70 0 setcharwidth } >> definefont pop
      /T3 findfont 10 scalefont setfont 0 0 moveto)";
  ASSERT_EQ(a.runJob(font), "");
  ASSERT_EQ(b.runJob(font), "");
  EXPECT_EQ(a.runJob("(abc) stringwidth pop /w exch def"), "");
  EXPECT_EQ(b.runJob("1 0 setcharwidth"), "undefined");  // no glyph is being built in b
  EXPECT_NEAR(a.userValue("w").real, 21, 0.1);
}

}  // namespace
}  // namespace sinew::testing
