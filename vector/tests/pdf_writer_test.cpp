#include "vector/pdf_writer.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "vector/tests/readers.h"
#include "vector/tests/test_pages.h"

namespace sinew::vector {
namespace {

using testing::ScratchDirectory;

std::string writePdf(const std::vector<graphics::Page>& pages, const ScratchDirectory& scratch,
                     const DocumentInfo& info = {}) {
  PdfWriter writer;
  writer.setDocumentInfo(info);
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
    at = start + length;
  }
  return streams;
}

// The file with its streams inflated after it: the objects inside object streams become searchable.
std::string documentText(const std::string& pdf) {
  std::string text = pdf;
  for (const std::string& stream : inflatedStreams(pdf)) text += "\n" + stream;
  return text;
}

// The stream that draws (a page's content has "cm" or paths; images and object streams do not).
std::string contentStream(const std::string& pdf, const std::string& mustHave) {
  for (const std::string& stream : inflatedStreams(pdf)) {
    if (stream.find(mustHave) != std::string::npos && stream.find("/Type") == std::string::npos) return stream;
  }
  ADD_FAILURE() << "no content stream with " << mustHave;
  return {};
}

uint64_t bigEndian(const std::string& bytes, size_t at, int count) {
  uint64_t value = 0;
  for (int i = 0; i < count; ++i) value = value << 8 | uint8_t(bytes[at + size_t(i)]);
  return value;
}

TEST(PdfWriter, CrossReferenceStreamPointsAtEveryObject) {
  ScratchDirectory scratch;
  const std::string pdf = writePdf({testing::rectanglesPage(), testing::imagesPage(), testing::maskPage()}, scratch);
  ASSERT_EQ(pdf.rfind("%PDF-1.5\n", 0), 0u);
  const size_t startxref = pdf.rfind("startxref\n");
  ASSERT_NE(startxref, std::string::npos);
  const size_t xref = std::stoul(pdf.substr(startxref + 10));
  int number = 0, size = 0, whereBytes = 0;
  ASSERT_EQ(std::sscanf(pdf.c_str() + xref, "%d 0 obj\n<< /Type /XRef /Size %d /W [1 %d 2]", &number, &size,
                        &whereBytes),
            3)
      << pdf.substr(xref, 80);
  const std::string rows = inflatedStreams(pdf).back();
  const size_t rowBytes = size_t(3 + whereBytes);
  ASSERT_EQ(rows.size(), size_t(size) * rowBytes);
  EXPECT_EQ(rows[0], 0);
  int compressed = 0;
  for (int object = 1; object < size; ++object) {
    const size_t row = size_t(object) * rowBytes;
    const uint64_t where = bigEndian(rows, row + 1, whereBytes);
    if (rows[row] == 1) {
      const std::string head = std::to_string(object) + " 0 obj\n";
      EXPECT_EQ(pdf.compare(where, head.size(), head), 0) << "object " << object;
    } else {
      ASSERT_EQ(rows[row], 2) << "object " << object;
      const uint64_t streamRow = where * rowBytes;
      ASSERT_EQ(rows[streamRow], 1);
      const uint64_t streamAt = bigEndian(rows, streamRow + 1, whereBytes);
      const std::string head = std::to_string(where) + " 0 obj\n<< /Type /ObjStm";
      EXPECT_EQ(pdf.compare(streamAt, head.size(), head), 0) << pdf.substr(streamAt, 60);
      ++compressed;
    }
  }
  EXPECT_GE(compressed, 5);  // catalog, page tree, information, three pages
  EXPECT_EQ(pdf.substr(pdf.size() - 6), "%%EOF\n");
}

TEST(PdfWriter, MediaBoxIsInPointsAndEveryPageIsListed) {
  ScratchDirectory scratch;
  const std::vector<graphics::Page> pages = {testing::blankPage(200, 160, 144), testing::blankPage(300, 100, 72),
                                             testing::rectanglesPage()};
  const std::string pdf = writePdf(pages, scratch);
  const std::string text = documentText(pdf);
  EXPECT_NE(text.find("/MediaBox [0 0 100 80]"), std::string::npos);
  EXPECT_NE(text.find("/MediaBox [0 0 300 100]"), std::string::npos);
  EXPECT_NE(text.find("/Count 3"), std::string::npos);
  EXPECT_NE(text.find("/Producer (sinew)"), std::string::npos);
  EXPECT_EQ(text.find("/CreationDate"), std::string::npos);
  // The /ID is a hash of the contents: the same pages give the same bytes.
  EXPECT_NE(pdf.find("/ID [<"), std::string::npos);
  EXPECT_EQ(writePdf(pages, scratch), pdf);
}

TEST(PdfWriter, DocumentInformationFromTheCaller) {
  ScratchDirectory scratch;
  DocumentInfo info;
  info.title = "golfer (art)";
  info.creator = "Illustrator\xE9";
  info.creationTime = 1700000000;
  const std::string text = documentText(writePdf({testing::rectanglesPage()}, scratch, info));
  EXPECT_NE(text.find("/Title (golfer \\(art\\))"), std::string::npos);
  EXPECT_NE(text.find("/Creator <FEFF0049006C006C007500730074007200610074006F007200E9>"), std::string::npos);
  EXPECT_NE(text.find("/CreationDate (D:20231114221320Z)"), std::string::npos);
}

TEST(PdfWriter, ContentStreamsUseFlateAndThePdfOperatorsInPoints) {
  ScratchDirectory scratch;
  graphics::Page page = testing::clippedPage();
  for (const auto& item : testing::starsPage().items) page.items.push_back(item);
  const std::string content = contentStream(writePdf({page}, scratch), "W n");
  // Device pixels at 72 dpi, y down, become points, y up: (10, 10) is (10, 70).
  EXPECT_NE(content.find("q\n10 70 m\n50 70 l\n50 10 l\n10 10 l\nh\nW n\n30 80 m\n"), std::string::npos) << content;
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

TEST(PdfWriter, StrokesAreWrittenInTheirUserSpace) {
  ScratchDirectory scratch;
  graphics::Page page = testing::strokesPage();
  const std::string pdf = writePdf({page}, scratch);
  const std::string content = contentStream(pdf, "\nS\n");
  // The CTM [2 0 0 -2 0 80] (user units of 2 pixels, y up) is [2 0 0 2 0 0] in points.
  EXPECT_NE(content.find("q\n2 0 0 2 0 0 cm\n0 0 1 RG\n3 w\n1 J\n2 j\n10 M\n[2 1] 0.5 d\n5 5 m\n40 5 l\nS\n"),
            std::string::npos)
      << content;
  // The hairline shares the level, and only its width changes.
  EXPECT_NE(content.find("S\n0 w\n5 30 m\n40 30 l\nS\nQ\n"), std::string::npos) << content;
  // A stroke whose CTM has no inverse is written as its outline.
  EXPECT_NE(content.find("\nf\n"), std::string::npos);
  EXPECT_EQ(documentText(pdf).find("/ExtGState"), std::string::npos);
}

TEST(PdfWriter, ImagesAreFlateXObjectsDrawnThroughTheUnitSquareAndWrittenOnce) {
  ScratchDirectory scratch;
  graphics::Page page = testing::imagesPage();
  for (const auto& item : testing::maskPage().items) page.items.push_back(item);
  const std::string pdf = writePdf({page, page}, scratch);
  EXPECT_NE(pdf.find("/Subtype /Image /Width 4 /Height 2 /ColorSpace /DeviceRGB /BitsPerComponent 8 /Filter "
                     "/FlateDecode"),
            std::string::npos);
  EXPECT_NE(pdf.find("/ColorSpace /DeviceGray"), std::string::npos);
  EXPECT_NE(pdf.find("/ImageMask true /BitsPerComponent 1 /Decode [1 0]"), std::string::npos);
  // Three images for both pages.
  size_t images = 0;
  for (size_t at = pdf.find("/Subtype /Image"); at != std::string::npos; at = pdf.find("/Subtype /Image", at + 1))
    ++images;
  EXPECT_EQ(images, 3u);
  const std::vector<std::string> streams = inflatedStreams(pdf);
  EXPECT_EQ(streams[0].size(), 4u * 2 * 3);
  const std::string content = contentStream(pdf, " Do\n");
  // The RGB image: [10 0 0 10 20 30] from the sample grid, so the unit square maps by
  // [40 0 0 -20 20 50] in pixels, [40 0 0 20 20 30] in points.
  EXPECT_NE(content.find("q\n40 0 0 20 20 30 cm\n/Im"), std::string::npos) << content;
  EXPECT_NE(content.find("1 0 1 rg\nq\n40 0 0 40 30 20 cm\n/Im"), std::string::npos) << content;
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
