// The structure of the one-page formats; rendering_test.cpp checks how they look.
#include <gtest/gtest.h>

#include <filesystem>

#include "vector/eps_writer.h"
#include "vector/svg_writer.h"
#include "vector/tests/readers.h"
#include "vector/tests/test_pages.h"

namespace sinew::vector {
namespace {

size_t countOf(const std::string& text, const std::string& what) {
  size_t count = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

TEST(SvgWriter, SizeAndViewBoxInPoints) {
  const std::string svg = svgDocument(testing::blankPage(200, 160, 144));
  EXPECT_NE(svg.find("width=\"100pt\" height=\"80pt\" viewBox=\"0 0 100 80\""), std::string::npos) << svg;
}

TEST(SvgWriter, StrokesAreStrokesInTheirUserSpace) {
  const std::string svg = svgDocument(testing::strokesPage());
  EXPECT_NE(svg.find("<path d=\"M5 5 L40 5\" transform=\"matrix(2 0 0 -2 0 80)\" fill=\"none\" stroke=\"#0000ff\" "
                     "stroke-width=\"3\" stroke-linecap=\"round\" stroke-linejoin=\"bevel\" stroke-miterlimit=\"10\" "
                     "stroke-dasharray=\"2 1\" stroke-dashoffset=\"0.5\"/>"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find("stroke-width=\"1\" vector-effect=\"non-scaling-stroke\""), std::string::npos);
  EXPECT_EQ(countOf(svg, "stroke=\""), 2u);  // the third has a CTM without inverse: its outline
}

TEST(SvgWriter, PathsCarryColourAndFillRule) {
  const std::string svg = svgDocument(testing::starsPage());
  EXPECT_EQ(countOf(svg, "<path "), 2u);
  EXPECT_NE(svg.find("fill=\"#0000ff\" fill-rule=\"nonzero\""), std::string::npos);
  EXPECT_NE(svg.find("fill=\"#0000ff\" fill-rule=\"evenodd\""), std::string::npos);
  const std::string rectangles = svgDocument(testing::rectanglesPage());
  EXPECT_NE(rectangles.find("<path d=\"M10 10 L40 10 L40 30 L10 30Z\" fill=\"#ff0000\""), std::string::npos);
  EXPECT_NE(svgDocument(testing::curvePage()).find(" C"), std::string::npos);
}

TEST(SvgWriter, ClipChainsBecomeNestedGroupsSharedByConsecutiveItems) {
  const std::string svg = svgDocument(testing::clippedPage());
  EXPECT_EQ(countOf(svg, "<clipPath "), 3u);
  EXPECT_NE(svg.find("clip-rule=\"evenodd\""), std::string::npos);
  // Red under A∩B opens groups A then B; green under A closes B only; blue closes A.
  const size_t red = svg.find("#ff0000"), green = svg.find("#00ff00"), blue = svg.find("#0000ff");
  ASSERT_LT(red, green);
  ASSERT_LT(green, blue);
  EXPECT_NE(svg.find("<g clip-path=\"url(#clip1)\">\n<g clip-path=\"url(#clip2)\">\n<path"), std::string::npos);
  EXPECT_EQ(countOf(svg.substr(red, green - red), "</g>"), 1u);
  EXPECT_EQ(countOf(svg.substr(green, blue - green), "</g>"), 1u);
  EXPECT_EQ(countOf(svg, "<g "), countOf(svg, "</g>"));
}

TEST(SvgWriter, ImagesArePngDataUrlsWithTheirMatrix) {
  const std::string svg = svgDocument(testing::imagesPage());
  EXPECT_EQ(countOf(svg, "xlink:href=\"data:image/png;base64,iVBORw0KGgo"), 2u);
  EXPECT_NE(svg.find("transform=\"matrix(10 0 0 10 20 30)\""), std::string::npos);
  EXPECT_NE(svg.find("transform=\"matrix(0 10 -10 0 90 10)\""), std::string::npos);
}

TEST(SvgWriter, HoldsOnePage) {
  testing::ScratchDirectory scratch;
  SvgWriter writer;
  ASSERT_FALSE(writer.open(scratch.file("one.svg").string()));
  ASSERT_FALSE(writer.addPage(testing::rectanglesPage()));
  EXPECT_TRUE(writer.addPage(testing::rectanglesPage()).has_value());
  EXPECT_TRUE(writer.finish().has_value());
  EXPECT_TRUE(std::filesystem::is_empty(scratch.path()));
}

TEST(EpsWriter, BoundingBoxIsTheMarksPaintedInPoints) {
  EXPECT_EQ(epsDocument(testing::blankPage(201, 160, 144))
                .rfind("%!PS-Adobe-3.0 EPSF-3.0\n%%BoundingBox: 0 0 0 0\n%%HiResBoundingBox: 0 0 0 0\n", 0),
            0u);
  // Rectangles (10,10)-(40,30) and (50,40)-(90,70) in pixels, y down, on a page 80 high.
  const std::string eps = epsDocument(testing::rectanglesPage());
  EXPECT_EQ(eps.rfind("%!PS-Adobe-3.0 EPSF-3.0\n%%BoundingBox: 10 10 90 70\n%%HiResBoundingBox: 10 10 90 70\n", 0), 0u)
      << eps.substr(0, 120);
  // Each fill cut to its clip chain's box: red to (30,10)-(50,40), green to (10,40)-(50,70), the
  // orange one to (60,45)-(95,78); blue (70,10)-(90,30) is unclipped.
  const std::string clipped = epsDocument(testing::clippedPage());
  EXPECT_NE(clipped.find("%%BoundingBox: 10 2 95 70\n"), std::string::npos) << clipped.substr(0, 120);
  const std::string ending = "restore\nend\nshowpage\n%%Trailer\n%%EOF\n";
  EXPECT_EQ(eps.substr(eps.size() - ending.size()), ending);
}

TEST(EpsWriter, UsesTheShortProceduresAndBalancesItsGsaves) {
  graphics::Page page = testing::clippedPage();
  for (const auto& item : testing::starsPage().items) page.items.push_back(item);
  const std::string eps = epsDocument(page);
  EXPECT_NE(eps.find("/m /moveto load def"), std::string::npos);
  EXPECT_NE(eps.find("10 70 m\n50 70 l\n"), std::string::npos);
  EXPECT_NE(eps.find("h\nclip newpath\n"), std::string::npos);
  EXPECT_NE(eps.find("eoclip newpath\n"), std::string::npos);
  EXPECT_NE(eps.find("1 0 0 setrgbcolor\n"), std::string::npos);
  EXPECT_NE(eps.find("\neofill\n"), std::string::npos);
  EXPECT_NE(eps.find("\nf\n"), std::string::npos);
  EXPECT_EQ(countOf(eps, "gsave"), countOf(eps, "grestore"));
}

TEST(EpsWriter, StrokesAreStrokesInTheirUserSpace) {
  const std::string eps = epsDocument(testing::strokesPage());
  EXPECT_NE(eps.find("gsave\n[2 0 0 2 0 0] concat\n0 0 1 setrgbcolor\n3 setlinewidth\n1 setlinecap\n2 setlinejoin\n"
                     "10 setmiterlimit\n[2 1] 0.5 setdash\n5 5 m\n40 5 l\nstroke\n0 setlinewidth\n5 30 m\n"),
            std::string::npos)
      << eps;
  EXPECT_EQ(countOf(eps, "gsave"), countOf(eps, "grestore"));
}

// Ghostscript would widen every fill by its fill adjustment even when antialiasing, thickening
// thin outlines (render.vector.eps.* measure the effect); the request for none is guarded so that
// other interpreters skip it, and made inside the page's save so that it ends with the file.
TEST(EpsWriter, AsksGhostscriptForExactFillsOnlyWhenItAntialiases) {
  const std::string eps = epsDocument(testing::rectanglesPage());
  const size_t request = eps.find("/.setfilladjust2 where { pop currentpagedevice /GraphicsAlphaBits");
  ASSERT_NE(request, std::string::npos);
  EXPECT_NE(eps.find("{ get 1 gt { 0 0 .setfilladjust2 } if } { pop pop } ifelse } if\n", request),
            std::string::npos);
  EXPECT_LT(eps.find("%%Page: 1 1\nSinewDict begin\nsave\n"), request);
  EXPECT_LT(request, eps.find(" m\n"));
  EXPECT_LT(request, eps.rfind("restore\nend\nshowpage\n"));
}

TEST(EpsWriter, ImageDataIsAscii85OnShortLinesThatNeverLookLikeComments) {
  graphics::Page page = testing::imagesPage();
  graphics::ImageItem big;
  big.width = 64;
  big.height = 64;
  for (int i = 0; i < 64 * 64 * 3; ++i) big.samples.push_back(static_cast<uint8_t>((i * 37) & 0xff));
  big.imageToDevice = {1, 0, 0, 1, 0, 0};
  page.items.emplace_back(big);
  for (const auto& item : testing::maskPage().items) page.items.push_back(item);
  const std::string eps = epsDocument(page);
  EXPECT_EQ(countOf(eps, ">> Im\n"), 3u);
  EXPECT_EQ(countOf(eps, ">> Mk\n"), 1u);
  EXPECT_EQ(countOf(eps, "~>\n"), 4u);
  bool inProlog = true;
  for (size_t start = 0; start < eps.size();) {
    const size_t end = eps.find('\n', start);
    ASSERT_NE(end, std::string::npos);
    const std::string line = eps.substr(start, end - start);
    EXPECT_LE(line.size(), 255u);
    if (!inProlog && line.rfind("%", 0) == 0) {
      EXPECT_TRUE(line == "%%Trailer" || line == "%%EOF") << line;
    }
    if (line == "%%Page: 1 1") inProlog = false;
    start = end + 1;
  }
}

TEST(EpsWriter, HoldsOnePage) {
  testing::ScratchDirectory scratch;
  EpsWriter writer;
  ASSERT_FALSE(writer.open(scratch.file("one.eps").string()));
  ASSERT_FALSE(writer.addPage(testing::rectanglesPage()));
  EXPECT_TRUE(writer.addPage(testing::rectanglesPage()).has_value());
  EXPECT_TRUE(writer.finish().has_value());
  EXPECT_TRUE(std::filesystem::is_empty(scratch.path()));
}

}  // namespace
}  // namespace sinew::vector
