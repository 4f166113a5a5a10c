// PDF 1.5 with every page in one file. Streams (page contents, image XObjects) are Flate-
// compressed objects of their own; every other object (pages, catalog, document information,
// graphics states) goes into compressed object streams, and the cross-reference table is a
// compressed cross-reference stream (PDF 1.5, 7.5.7 and 7.5.8). Written by sinew itself rather
// than through qpdf: the format is a few dozen lines, and the product gains no library.
//
// Resources are written once per file: an image that recurs (same samples and parameters, on
// any page) is one XObject, and the stroke-adjustment ExtGState is made on first use.
// Pages are in points: content_stream.h. The /ID is a hash of the file's contents, and dates are
// written only when the caller gives one (SOURCE_DATE_EPOCH), so the same pages give the same bytes.
// Glyph fills of embeddable fonts are text, with fonts written once at the end
// (vector/pdf_fonts.h, vector/pdf_text.h).
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "vector/pdf_fonts.h"
#include "vector/vector_writer.h"

namespace sinew::vector {

class PdfWriter final : public VectorWriter {
 public:
  // `embedStandardFonts` false references the standard 35 by name (vector/pdf_fonts.h).
  explicit PdfWriter(bool embedStandardFonts = true) : fonts_(embedStandardFonts) {}
  void setDocumentInfo(const DocumentInfo& info) override { info_ = info; }
  ErrorMessage open(const std::string& path) override;
  ErrorMessage addPage(const graphics::Page& page) override;
  ErrorMessage finish() override;

 private:
  // One row of the cross-reference stream: type 1 (at `where`, a byte offset) or type 2 (in
  // object stream `where`, at `index`).
  struct XrefEntry {
    uint8_t type = 0;
    uint64_t where = 0;
    uint32_t index = 0;
  };

  int reserveObject();
  void write(std::string_view bytes);
  void writeStreamObject(int number, const std::string& dictionaryEntries, const std::string& data);
  // An object that is not a stream: kept for an object stream written by finish().
  void addObject(int number, std::string body);
  // The XObject for the image, written the first time these samples and parameters are seen.
  int imageObject(const graphics::ImageItem& image);
  std::string strokeAdjustResources();
  void writePage(const graphics::Page& page);
  void writeObjectStreams();
  std::string informationDictionary() const;
  void writeCrossReferenceStream(int infoObject);
  PdfObjectSink objectSink();

  AtomicFile file_;
  DocumentInfo info_;
  std::vector<XrefEntry> xref_;  // by object number; 0 is the free-list head
  std::vector<std::pair<int, std::string>> pendingObjects_;
  std::vector<int> pageObjects_;
  std::unordered_map<std::string, int> images_;  // dictionary entries + compressed data -> object
  int strokeAdjustOn_ = 0;  // the ExtGState object, once made
  uint64_t contentHash_[2] = {};  // two FNV-1a hashes of every byte written, for the /ID
  PdfFonts fonts_;
};

}  // namespace sinew::vector
