#include "vector/pdf_writer.h"

#include <ctime>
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
// Objects per object stream: readers load a whole stream to reach one of its objects.
constexpr size_t kObjectsPerStream = 200;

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

// A PDF text string: literal when the text is printable ASCII, else UTF-16BE of its bytes taken
// as Latin-1 (DSC comments carry no encoding).
std::string textString(const std::string& text) {
  bool ascii = true;
  for (unsigned char c : text) ascii = ascii && c >= 32 && c < 127;
  static constexpr char kHex[] = "0123456789ABCDEF";
  if (!ascii) {
    std::string hex = "<FEFF";
    for (unsigned char c : text) hex += {'0', '0', kHex[c >> 4], kHex[c & 15]};
    return hex + '>';
  }
  std::string literal = "(";
  for (char c : text) {
    if (c == '(' || c == ')' || c == '\\') literal += '\\';
    literal += c;
  }
  return literal + ')';
}

// D:YYYYMMDDHHmmSSZ for seconds since 1970, in UTC.
std::string pdfDate(long long seconds) {
  const std::time_t time = static_cast<std::time_t>(seconds);
  std::tm utc{};
  if (!gmtime_r(&time, &utc)) return "(D:19700101000000Z)";
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "(D:%Y%m%d%H%M%SZ)", &utc);
  return buffer;
}

void appendBigEndian(std::string& out, uint64_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out += char((value >> (8 * i)) & 0xFF);
}

}  // namespace

ErrorMessage PdfWriter::open(const std::string& path) {
  // The free entry, the catalog and the page tree, written by finish().
  xref_.assign(3, XrefEntry{});
  pendingObjects_.clear();
  pageObjects_.clear();
  images_.clear();
  strokeAdjustOn_ = 0;
  contentHash_[0] = 0xcbf29ce484222325ULL;  // FNV-1a's offset basis, and another
  contentHash_[1] = 0x84222325cbf29ce4ULL;
  if (ErrorMessage error = file_.open(path)) return error;
  // The comment of bytes above 127 tells transfer programs that the file is binary.
  write("%PDF-1.5\n%\xE2\xE3\xCF\xD3\n");
  return std::nullopt;
}

void PdfWriter::write(std::string_view bytes) {
  for (unsigned char c : bytes) {
    for (uint64_t& hash : contentHash_) hash = (hash ^ c) * 0x100000001b3ULL;
  }
  file_.write(bytes);
}

int PdfWriter::reserveObject() {
  xref_.push_back(XrefEntry{});
  return static_cast<int>(xref_.size() - 1);
}

void PdfWriter::writeStreamObject(int number, const std::string& dictionaryEntries, const std::string& data) {
  xref_[size_t(number)] = XrefEntry{1, file_.offset(), 0};
  write(std::to_string(number) + " 0 obj\n<< " + dictionaryEntries + "/Length " + std::to_string(data.size()) +
        " >>\nstream\n");
  write(data);
  write("\nendstream\nendobj\n");
}

void PdfWriter::addObject(int number, std::string body) { pendingObjects_.emplace_back(number, std::move(body)); }

int PdfWriter::imageObject(const graphics::ImageItem& image) {
  const std::string entries = imageDictionaryEntries(image);
  std::string data = image.isMask ? deflate(packMaskBits(image)) : deflate(sampleBytes(image));
  std::string key = entries + data;
  if (auto it = images_.find(key); it != images_.end()) return it->second;
  const int number = reserveObject();
  writeStreamObject(number, entries, data);
  images_.emplace(std::move(key), number);
  return number;
}

// The resources entry naming the stroke-adjustment graphics state, made on first use.
std::string PdfWriter::strokeAdjustResources() {
  if (strokeAdjustOn_ == 0) {
    strokeAdjustOn_ = reserveObject();
    addObject(strokeAdjustOn_, "<< /Type /ExtGState /SA true >>");
  }
  return " /ExtGState << /SAon " + reference(strokeAdjustOn_) + " >>";
}

void PdfWriter::writePage(const graphics::Page& page) {
  const int pageObject = reserveObject();
  const int contentObject = reserveObject();
  const DrawableItems drawable(page);
  ContentStreamBuilder content(drawable, kPdfOperators);
  PdfTextWriter text(content);
  const PdfObjectSink sink = objectSink();
  std::string xobjects;
  for (const graphics::DisplayItem& item : page.items) {
    if (const auto* fill = std::get_if<graphics::FillItem>(&item)) {
      if (!drawable.isDrawable(*fill)) continue;
      if (std::optional<ShownGlyph> glyph = fill->text ? fonts_.show(*fill->text, sink) : std::nullopt) {
        text.show(*fill, *glyph);
        continue;
      }
      text.end();
      content.paint(*fill);
      continue;
    }
    const auto& image = std::get<graphics::ImageItem>(item);
    if (!drawable.isDrawable(image)) continue;
    text.end();
    const int object = imageObject(image);
    const std::string name = "/Im" + std::to_string(object);
    if (xobjects.find(name + ' ') == std::string::npos) xobjects += name + ' ' + reference(object) + ' ';
    content.beginImage(image, graphics::concat(unitSquareToSampleGrid(image), image.imageToDevice));
    content.out() += name + " Do\n";
    content.endImage();
  }
  text.end();
  const bool strokeAdjust = content.usesStrokeAdjust();
  writeStreamObject(contentObject, "/Filter /FlateDecode ", deflate(content.finish()));
  std::string fonts;
  for (int font : text.fontsUsed()) fonts += "/F" + std::to_string(font) + ' ' + reference(font) + ' ';

  const PageSizePoints size = *pageSizePoints(page);
  std::string dictionary = "<< /Type /Page /Parent " + reference(kPagesObject) + " /MediaBox [0 0 " +
                           formatNumber(size.width, 4) + ' ' + formatNumber(size.height, 4) + "]";
  dictionary += " /Resources <<";
  if (!xobjects.empty()) dictionary += " /XObject << " + xobjects + ">>";
  if (strokeAdjust) dictionary += strokeAdjustResources();
  if (!fonts.empty()) dictionary += " /Font << " + fonts + ">>";
  dictionary += " >> /Contents " + reference(contentObject) + " >>";
  addObject(pageObject, std::move(dictionary));
  pageObjects_.push_back(pageObject);
}

PdfObjectSink PdfWriter::objectSink() {
  return {[this] { return reserveObject(); },
          [this](int number, const std::string& dictionary) { addObject(number, dictionary); },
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

// Each object stream: "number offset" pairs, then the objects themselves (PDF 1.5, 7.5.7).
void PdfWriter::writeObjectStreams() {
  for (size_t first = 0; first < pendingObjects_.size(); first += kObjectsPerStream) {
    const size_t end = std::min(pendingObjects_.size(), first + kObjectsPerStream);
    const int streamObject = reserveObject();
    std::string header, bodies;
    for (size_t i = first; i < end; ++i) {
      const auto& [number, body] = pendingObjects_[i];
      header += std::to_string(number) + ' ' + std::to_string(bodies.size()) + ' ';
      bodies += body + '\n';
      xref_[size_t(number)] = XrefEntry{2, uint64_t(streamObject), uint32_t(i - first)};
    }
    writeStreamObject(streamObject,
                      "/Type /ObjStm /N " + std::to_string(end - first) + " /First " +
                          std::to_string(header.size()) + " /Filter /FlateDecode ",
                      deflate(header + bodies));
  }
  pendingObjects_.clear();
}

std::string PdfWriter::informationDictionary() const {
  std::string info = "<< /Producer (sinew)";
  if (!info_.title.empty()) info += " /Title " + textString(info_.title);
  if (!info_.creator.empty()) info += " /Creator " + textString(info_.creator);
  if (info_.creationTime) {
    const std::string date = pdfDate(*info_.creationTime);
    info += " /CreationDate " + date + " /ModDate " + date;
  }
  return info + " >>";
}

// The cross-reference stream (PDF 1.5, 7.5.8): per object a type byte, the offset or object
// stream number in as few bytes as the file needs, and two bytes of index (or generation).
void PdfWriter::writeCrossReferenceStream(int infoObject) {
  const int xrefObject = reserveObject();
  const uint64_t xrefOffset = file_.offset();
  xref_[size_t(xrefObject)] = XrefEntry{1, xrefOffset, 0};
  int whereBytes = 1;
  while (whereBytes < 8 && (xrefOffset >> (8 * whereBytes)) != 0) ++whereBytes;
  std::string rows;
  for (size_t number = 0; number < xref_.size(); ++number) {
    const XrefEntry& e = xref_[number];
    rows += char(e.type);
    appendBigEndian(rows, e.where, whereBytes);
    appendBigEndian(rows, number == 0 ? 0xFFFF : e.index, 2);
  }
  char id[40];
  std::snprintf(id, sizeof id, "%016llX%016llX", static_cast<unsigned long long>(contentHash_[0]),
                static_cast<unsigned long long>(contentHash_[1]));
  writeStreamObject(xrefObject,
                    "/Type /XRef /Size " + std::to_string(xref_.size()) + " /W [1 " + std::to_string(whereBytes) +
                        " 2] /Root " + reference(kCatalogObject) + " /Info " + reference(infoObject) + " /ID [<" +
                        id + "> <" + id + ">] /Filter /FlateDecode ",
                    deflate(rows));
  write("startxref\n" + std::to_string(xrefOffset) + "\n%%EOF\n");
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
  addObject(kPagesObject,
            "<< /Type /Pages /Kids [" + kids + "] /Count " + std::to_string(pageObjects_.size()) + " >>");
  addObject(kCatalogObject, "<< /Type /Catalog /Pages " + reference(kPagesObject) + " >>");
  const int infoObject = reserveObject();
  addObject(infoObject, informationDictionary());
  writeObjectStreams();
  writeCrossReferenceStream(infoObject);
  return file_.commit();
}

}  // namespace sinew::vector
