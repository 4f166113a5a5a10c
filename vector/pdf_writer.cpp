#include "vector/pdf_writer.h"

#include <cstdio>
#include <exception>

#include "vector/content_stream.h"
#include "vector/drawable.h"
#include "vector/encoding.h"
#include "vector/number_format.h"
#include "vector/pdf_text.h"

namespace sinew::vector {

namespace {

constexpr int kCatalogObject = 1;
constexpr int kPagesObject = 2;

std::string reference(int object) { return std::to_string(object) + " 0 R"; }

// PDF draws an image into the unit square with its first row at the top (y = 1); the display
// list's matrix starts from the sample grid, first row at v = 0.
graphics::Matrix unitSquareToSampleGrid(const graphics::ImageItem& image) {
  return {double(image.width), 0, 0, -double(image.height), 0, double(image.height)};
}

std::string imageDictionaryEntries(const graphics::ImageItem& image) {
  std::string entries = "/Type /XObject /Subtype /Image /Width " + std::to_string(image.width) + " /Height " +
                        std::to_string(image.height);
  if (image.isMask) {
    entries += " /ImageMask true /BitsPerComponent 1 /Decode [1 0]";
  } else {
    entries += image.components == 1 ? " /ColorSpace /DeviceGray" : " /ColorSpace /DeviceRGB";
    entries += " /BitsPerComponent 8";
  }
  if (image.interpolate) entries += " /Interpolate true";
  entries += " /Filter /FlateDecode ";
  return entries;
}

}  // namespace

ErrorMessage PdfWriter::open(const std::string& path) {
  offsets_.assign(3, 0);  // the free entry, the catalog and the page tree, written by finish()
  pageObjects_.clear();
  if (ErrorMessage error = file_.open(path)) return error;
  // The comment of bytes above 127 tells transfer programs that the file is binary.
  file_.write("%PDF-1.4\n%\xE2\xE3\xCF\xD3\n");
  return std::nullopt;
}

int PdfWriter::reserveObject() {
  offsets_.push_back(0);
  return static_cast<int>(offsets_.size() - 1);
}

void PdfWriter::beginObject(int number) {
  offsets_[size_t(number)] = file_.offset();
  file_.write(std::to_string(number) + " 0 obj\n");
}

void PdfWriter::writeStreamObject(int number, const std::string& dictionaryEntries, const std::string& data) {
  beginObject(number);
  file_.write("<< " + dictionaryEntries + "/Length " + std::to_string(data.size()) + " >>\nstream\n");
  file_.write(data);
  file_.write("\nendstream\nendobj\n");
}

int PdfWriter::writeImage(const graphics::ImageItem& image) {
  const int number = reserveObject();
  const std::string data = image.isMask ? deflate(packMaskBits(image)) : deflate(sampleBytes(image));
  writeStreamObject(number, imageDictionaryEntries(image), data);
  return number;
}

void PdfWriter::writePage(const graphics::Page& page) {
  const int pageObject = reserveObject();
  const int contentObject = reserveObject();
  const DrawableItems drawable(page);
  ContentStreamBuilder content(drawable, kPdfOperators);
  PdfTextWriter text(content);
  const PdfObjectSink sink = objectSink();
  std::string xobjects;
  int imageCount = 0;
  for (const graphics::DisplayItem& item : page.items) {
    if (const auto* fill = std::get_if<graphics::FillItem>(&item)) {
      if (!drawable.isDrawable(*fill)) continue;
      if (std::optional<ShownGlyph> glyph = fill->text ? fonts_.show(*fill->text, sink) : std::nullopt) {
        text.show(*fill, *glyph);
        continue;
      }
      text.end();
      content.fill(*fill);
      continue;
    }
    const auto& image = std::get<graphics::ImageItem>(item);
    if (!drawable.isDrawable(image)) continue;
    text.end();
    const std::string name = "/Im" + std::to_string(++imageCount);
    xobjects += name + ' ' + reference(writeImage(image)) + ' ';
    content.beginImage(image, graphics::concat(unitSquareToSampleGrid(image), image.imageToDevice));
    content.out() += name + " Do\n";
    content.endImage();
  }
  text.end();
  writeStreamObject(contentObject, "/Filter /FlateDecode ", deflate(content.finish()));
  std::string fonts;
  for (int font : text.fontsUsed()) fonts += "/F" + std::to_string(font) + ' ' + reference(font) + ' ';

  const PageSizePoints size = *pageSizePoints(page);
  std::string dictionary = "<< /Type /Page /Parent " + reference(kPagesObject) + " /MediaBox [0 0 " +
                           formatNumber(size.width, 4) + ' ' + formatNumber(size.height, 4) + "]";
  dictionary += " /Resources <<";
  if (!xobjects.empty()) dictionary += " /XObject << " + xobjects + ">>";
  if (!fonts.empty()) dictionary += " /Font << " + fonts + ">>";
  dictionary += " >> /Contents " + reference(contentObject) + " >>\nendobj\n";
  beginObject(pageObject);
  file_.write(dictionary);
  pageObjects_.push_back(pageObject);
}

PdfObjectSink PdfWriter::objectSink() {
  return {[this] { return reserveObject(); },
          [this](int number, const std::string& dictionary) {
            beginObject(number);
            file_.write(dictionary + "\nendobj\n");
          },
          [this](int number, const std::string& entries, const std::string& data) {
            writeStreamObject(number, entries, data);
          }};
}

ErrorMessage PdfWriter::addPage(const graphics::Page& page) {
  if (!file_.isOpen()) return std::string("PDF writer: no open output file");
  if (!pageSizePoints(page)) {
    file_.abandon();
    return std::string("PDF writer: the page has no area or an invalid resolution");
  }
  try {
    writePage(page);
  } catch (const std::exception& e) {
    file_.abandon();
    return std::string("PDF writer: ") + e.what();
  }
  return std::nullopt;
}

ErrorMessage PdfWriter::finish() {
  if (!file_.isOpen()) return std::string("PDF writer: no open output file");
  if (pageObjects_.empty()) {
    file_.abandon();
    return std::string("PDF writer: no pages to write");
  }
  try {
    fonts_.writeAll(objectSink());
  } catch (const std::exception& e) {
    file_.abandon();
    return std::string("PDF writer: ") + e.what();
  }
  std::string kids;
  for (size_t i = 0; i < pageObjects_.size(); ++i) {
    if (i > 0) kids += i % 10 == 0 ? '\n' : ' ';
    kids += reference(pageObjects_[i]);
  }
  beginObject(kPagesObject);
  file_.write("<< /Type /Pages /Kids [" + kids + "] /Count " + std::to_string(pageObjects_.size()) +
              " >>\nendobj\n");
  beginObject(kCatalogObject);
  file_.write("<< /Type /Catalog /Pages " + reference(kPagesObject) + " >>\nendobj\n");

  const uint64_t xrefOffset = file_.offset();
  std::string xref = "xref\n0 " + std::to_string(offsets_.size()) + "\n0000000000 65535 f \n";
  for (size_t number = 1; number < offsets_.size(); ++number) {
    char entry[32];
    std::snprintf(entry, sizeof entry, "%010llu 00000 n \n", static_cast<unsigned long long>(offsets_[number]));
    xref += entry;
  }
  xref += "trailer\n<< /Size " + std::to_string(offsets_.size()) + " /Root " + reference(kCatalogObject) +
          " >>\nstartxref\n" + std::to_string(xrefOffset) + "\n%%EOF\n";
  file_.write(xref);
  return file_.commit();
}

}  // namespace sinew::vector
