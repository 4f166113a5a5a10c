// What the three writers share: format dispatch, determinism, errors without files.
#include "vector/vector_writer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "vector/tests/readers.h"
#include "vector/tests/test_pages.h"

namespace sinew::vector {
namespace {

namespace fs = std::filesystem;

TEST(VectorFormatDispatch, ByExtensionInAnyCase) {
  EXPECT_EQ(formatFromExtension("out.pdf"), VectorFormat::Pdf);
  EXPECT_EQ(formatFromExtension("dir.x/OUT.PDF"), VectorFormat::Pdf);
  EXPECT_EQ(formatFromExtension("page%03d.svg"), VectorFormat::Svg);
  EXPECT_EQ(formatFromExtension("a.Eps"), VectorFormat::Eps);
  EXPECT_EQ(formatFromExtension("a.png"), std::nullopt);
  EXPECT_EQ(formatFromExtension("pdf"), std::nullopt);
  EXPECT_EQ(formatFromExtension(""), std::nullopt);
}

TEST(VectorFormatDispatch, ByGhostscriptDeviceName) {
  EXPECT_EQ(formatFromDeviceName("pdfwrite"), VectorFormat::Pdf);
  EXPECT_EQ(formatFromDeviceName("svg"), VectorFormat::Svg);
  EXPECT_EQ(formatFromDeviceName("eps2write"), VectorFormat::Eps);
  EXPECT_EQ(formatFromDeviceName("epswrite"), VectorFormat::Eps);
  EXPECT_EQ(formatFromDeviceName("png16m"), std::nullopt);
  EXPECT_TRUE(holdsManyPages(VectorFormat::Pdf));
  EXPECT_FALSE(holdsManyPages(VectorFormat::Svg));
  EXPECT_FALSE(holdsManyPages(VectorFormat::Eps));
}

class EveryFormat : public ::testing::TestWithParam<VectorFormat> {};

graphics::Page everythingPage() {
  graphics::Page page = testing::clippedPage();
  for (const graphics::Page& other : {testing::curvePage(), testing::starsPage(), testing::imagesPage(),
                                      testing::maskPage()}) {
    page.items.insert(page.items.end(), other.items.begin(), other.items.end());
  }
  return page;
}

TEST_P(EveryFormat, SamePageGivesTheSameBytes) {
  testing::ScratchDirectory scratch;
  const std::string ext = testing::extension(GetParam());
  const graphics::Page page = everythingPage();
  ASSERT_FALSE(testing::writePage(GetParam(), page, scratch.file("a" + ext)));
  ASSERT_FALSE(testing::writePage(GetParam(), page, scratch.file("b" + ext)));
  const std::string a = testing::readFile(scratch.file("a" + ext));
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, testing::readFile(scratch.file("b" + ext)));
}

TEST_P(EveryFormat, PageWithoutAreaIsAnErrorAndLeavesNoFile) {
  testing::ScratchDirectory scratch;
  const std::string ext = testing::extension(GetParam());
  graphics::Page zeroWidth = testing::blankPage(0, 80);
  graphics::Page badResolution = testing::blankPage(100, 80, 0);
  graphics::Page nanResolution = testing::blankPage(100, 80, std::nan(""));
  for (const graphics::Page* page : {&zeroWidth, &badResolution, &nanResolution}) {
    const ErrorMessage error = testing::writePage(GetParam(), *page, scratch.file("bad" + ext));
    ASSERT_TRUE(error.has_value());
    EXPECT_FALSE(error->empty());
  }
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST_P(EveryFormat, UnwritableTargetIsAnError) {
  testing::ScratchDirectory scratch;
  const ErrorMessage error =
      testing::writePage(GetParam(), testing::rectanglesPage(), scratch.file("missing/dir/x.out"));
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("missing/dir/x.out"), std::string::npos) << *error;
}

TEST_P(EveryFormat, ReplacesAnExistingFileOnlyWhenDone) {
  testing::ScratchDirectory scratch;
  const fs::path file = scratch.file(std::string("page") + testing::extension(GetParam()));
  ASSERT_FALSE(testing::writePage(GetParam(), testing::rectanglesPage(), file));
  const std::string first = testing::readFile(file);
  {
    std::unique_ptr<VectorWriter> writer = makeVectorWriter(GetParam());
    ASSERT_FALSE(writer->open(file.string()));
    ASSERT_FALSE(writer->addPage(testing::curvePage()));
    // destroyed without finish()
  }
  EXPECT_EQ(testing::readFile(file), first);
  ASSERT_FALSE(testing::writePage(GetParam(), testing::curvePage(), file));
  EXPECT_NE(testing::readFile(file), first);
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch.path()), fs::directory_iterator()), 1);
}

TEST_P(EveryFormat, BrokenClipTreesAreSkippedWithoutHanging) {
  graphics::Page page = testing::rectanglesPage();
  page.clips.push_back({5, testing::rectangle(0, 0, 10, 10), graphics::FillRule::NonZero});  // parent after child
  page.clips.push_back({2, testing::rectangle(0, 0, 10, 10), graphics::FillRule::NonZero});  // its own parent
  testing::addFill(page, testing::rectangle(0, 0, 100, 80), testing::kGreen, graphics::FillRule::NonZero, 1);
  testing::addFill(page, testing::rectangle(0, 0, 100, 80), testing::kGreen, graphics::FillRule::NonZero, 2);
  testing::ScratchDirectory scratch;
  const fs::path file = scratch.file(std::string("page") + testing::extension(GetParam()));
  ASSERT_FALSE(testing::writePage(GetParam(), page, file));
  const std::string bytes = testing::readFile(file);
  EXPECT_EQ(bytes.find("00ff00"), std::string::npos);     // SVG colour of the skipped fills
  EXPECT_EQ(bytes.find("0 1 0 setrgbcolor"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Formats, EveryFormat,
                         ::testing::Values(VectorFormat::Pdf, VectorFormat::Svg, VectorFormat::Eps),
                         [](const ::testing::TestParamInfo<VectorFormat>& info) {
                           return ::testing::PrintToString(info.param);
                         });

}  // namespace
}  // namespace sinew::vector
