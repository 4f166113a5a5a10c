#include "vector/pdf_writer.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdlib>
#include <string_view>

#include "vector/tests/readers.h"
#include "vector/tests/test_pages.h"

namespace sinew::vector {
namespace {

using testing::ScratchDirectory;

std::string writePdf(const std::vector<graphics::Page>& pages, const ScratchDirectory& scratch) {
  PdfWriter writer;
  const auto file = scratch.file("out.pdf");
  EXPECT_FALSE(writer.open(file.string()));
  for (const graphics::Page& page : pages) EXPECT_FALSE(writer.addPage(page));
  EXPECT_FALSE(writer.finish());
  return testing::readFile(file);
}

// The inflated data of every "stream" in the file, in order.
std::vector<std::string> inflatedStreams(const std::string& pdf) {
  std::vector<std::string> streams;
  for (size_t at = pdf.find("/Length "); at != std::string::npos; at = pdf.find("/Length ", at + 1)) {
    size_t digitsEnd = 0;
    const size_t length = std::stoul(pdf.substr(at + 8, 20), &digitsEnd);
    const std::string_view marker = " >>\nstream\n";
    const size_t start = at + 8 + digitsEnd + marker.size();
    if (pdf.compare(at + 8 + digitsEnd, marker.size(), marker) != 0) {
      ADD_FAILURE() << "no stream after /Length at " << at;
      continue;
    }
    std::string out(1 << 20, '\0');
    uLongf size = out.size();
    if (uncompress(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(pdf.data() + start),
                   length) != Z_OK) {
      ADD_FAILURE() << "stream at " << start << " does not inflate";
      continue;
    }
    out.resize(size);
    streams.push_back(out);
  }
  return streams;
}

TEST(PdfWriter, XrefOffsetsPointAtTheirObjects) {
  ScratchDirectory scratch;
  const std::string pdf = writePdf({testing::rectanglesPage(), testing::imagesPage(), testing::maskPage()}, scratch);
  ASSERT_EQ(pdf.rfind("%PDF-1.4\n", 0), 0u);
  const size_t startxref = pdf.rfind("startxref\n");
  ASSERT_NE(startxref, std::string::npos);
  const size_t xref = std::stoul(pdf.substr(startxref + 10));
  ASSERT_EQ(pdf.compare(xref, 5, "xref\n"), 0);

  ASSERT_EQ(pdf.compare(xref, 7, "xref\n0 "), 0);
  size_t digits = 0;
  const int count = std::stoi(pdf.substr(xref + 7, 12), &digits);
  ASSERT_EQ(pdf[xref + 7 + digits], '\n');
  EXPECT_NE(pdf.find("/Size " + std::to_string(count) + " "), std::string::npos);
  const size_t entries = xref + 7 + digits + 1;
  EXPECT_EQ(pdf.substr(entries, 20), "0000000000 65535 f \n");
  for (int number = 1; number < count; ++number) {
    const std::string entry = pdf.substr(entries + 20 * size_t(number), 20);
    ASSERT_EQ(entry.substr(10), " 00000 n \n") << "entry " << number;
    const size_t offset = std::stoul(entry.substr(0, 10));
    EXPECT_EQ(pdf.compare(offset, std::to_string(number).size() + 6, std::to_string(number) + " 0 obj"), 0)
        << "object " << number;
  }
  EXPECT_EQ(pdf.substr(pdf.size() - 6), "%%EOF\n");
}

TEST(PdfWriter, MediaBoxIsInPointsAndEveryPageIsListed) {
  ScratchDirectory scratch;
  const std::string pdf =
      writePdf({testing::blankPage(200, 160, 144), testing::blankPage(300, 100, 72), testing::rectanglesPage()}, scratch);
  EXPECT_NE(pdf.find("/MediaBox [0 0 100 80]"), std::string::npos);
  EXPECT_NE(pdf.find("/MediaBox [0 0 300 100]"), std::string::npos);
  EXPECT_NE(pdf.find("/Count 3"), std::string::npos);
  EXPECT_EQ(pdf.find("/CreationDate"), std::string::npos);
  EXPECT_EQ(pdf.find("/ID"), std::string::npos);
}

TEST(PdfWriter, ContentStreamsUseFlateAndThePdfOperators) {
  ScratchDirectory scratch;
  graphics::Page page = testing::clippedPage();
  for (const auto& item : testing::starsPage().items) page.items.push_back(item);
  const std::vector<std::string> streams = inflatedStreams(writePdf({page}, scratch));
  ASSERT_EQ(streams.size(), 1u);
  const std::string& content = streams[0];
  EXPECT_EQ(content.rfind("1 0 0 -1 0 80 cm\n", 0), 0u) << content.substr(0, 40);
  EXPECT_NE(content.find("q\n10 10 m\n50 10 l\n50 70 l\n10 70 l\nh\nW n\n30 0 m\n"), std::string::npos);
  EXPECT_NE(content.find("W* n\n"), std::string::npos);
  EXPECT_NE(content.find("1 0 0 rg\n"), std::string::npos);
  EXPECT_NE(content.find("1 0.5 0 rg\n"), std::string::npos);
  EXPECT_NE(content.find("f*\n"), std::string::npos);
  // Every q has its Q.
  size_t saves = 0, restores = 0;
  for (size_t i = 0; i < content.size(); ++i) {
    if (i == 0 || content[i - 1] == '\n') {
      saves += content.compare(i, 2, "q\n") == 0;
      restores += content.compare(i, 2, "Q\n") == 0;
    }
  }
  EXPECT_EQ(saves, restores);
  EXPECT_GE(saves, 3u);
}

TEST(PdfWriter, ImagesAreFlateXObjectsDrawnThroughTheUnitSquare) {
  ScratchDirectory scratch;
  graphics::Page page = testing::imagesPage();
  for (const auto& item : testing::maskPage().items) page.items.push_back(item);
  const std::string pdf = writePdf({page}, scratch);
  EXPECT_NE(pdf.find("/Subtype /Image /Width 4 /Height 2 /ColorSpace /DeviceRGB /BitsPerComponent 8 /Filter "
                     "/FlateDecode"),
            std::string::npos);
  EXPECT_NE(pdf.find("/ColorSpace /DeviceGray"), std::string::npos);
  EXPECT_NE(pdf.find("/ImageMask true /BitsPerComponent 1 /Decode [1 0]"), std::string::npos);
  const std::vector<std::string> streams = inflatedStreams(pdf);
  ASSERT_EQ(streams.size(), 4u);  // three images, then the page's content
  EXPECT_EQ(streams[0].size(), 4u * 2 * 3);
  // The RGB image: [10 0 0 10 20 30] from the sample grid, so the unit square maps by [40 0 0 -20 20 50].
  EXPECT_NE(streams[3].find("q\n40 0 0 -20 20 50 cm\n/Im1 Do\nQ\n"), std::string::npos) << streams[3];
  EXPECT_NE(streams[3].find("1 0 1 rg\nq\n40 0 0 -40 30 60 cm\n/Im3 Do\nQ\n"), std::string::npos);
}

TEST(PdfWriter, InterpolateIsPassedOn) {
  ScratchDirectory scratch;
  graphics::Page page = testing::imagesPage();
  EXPECT_EQ(writePdf({page}, scratch).find("/Interpolate"), std::string::npos);
  std::get<graphics::ImageItem>(page.items[0]).interpolate = true;
  EXPECT_NE(writePdf({page}, scratch).find("/Interpolate true"), std::string::npos);
}

TEST(PdfWriter, EveryPageRendersInOneFile) {
  if (!testing::isInstalled("pdftoppm")) GTEST_SKIP() << "pdftoppm is not installed";
  ScratchDirectory scratch;
  PdfWriter writer;
  const auto file = scratch.file("pages.pdf");
  ASSERT_FALSE(writer.open(file.string()));
  ASSERT_FALSE(writer.addPage(testing::rectanglesPage()));
  ASSERT_FALSE(writer.addPage(testing::curvePage()));
  ASSERT_FALSE(writer.finish());
  const auto first = testing::renderWithReader(VectorFormat::Pdf, file, 1);
  const auto second = testing::renderWithReader(VectorFormat::Pdf, file, 2);
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->at(12, 12).r, 255);
  EXPECT_EQ(first->at(12, 12).g, 0);
  EXPECT_EQ(second->at(12, 12).g, 255);  // outside the circle: white
  EXPECT_EQ(second->at(50, 40).r, 0);
  EXPECT_EQ(second->at(50, 40).g, 255);
}

TEST(PdfWriter, NoPagesIsAnErrorAndLeavesNoFile) {
  ScratchDirectory scratch;
  PdfWriter writer;
  ASSERT_FALSE(writer.open(scratch.file("empty.pdf").string()));
  EXPECT_TRUE(writer.finish().has_value());
  EXPECT_TRUE(std::filesystem::is_empty(scratch.path()));
}

TEST(PdfWriter, CallsOutOfOrderAreErrors) {
  PdfWriter writer;
  EXPECT_TRUE(writer.addPage(testing::rectanglesPage()).has_value());
  EXPECT_TRUE(writer.finish().has_value());
}

}  // namespace
}  // namespace sinew::vector
