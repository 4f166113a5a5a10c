// PDF 1.4 with every page in one file: a classic xref table, Flate-compressed content streams
// and image XObjects. Pages keep device space: each content stream starts by mapping device
// pixels (y down) to points (y up), so path coordinates are the display list's own.
// No dates and no /ID, so the same pages give the same bytes. Glyph fills of embeddable fonts
// are text with fonts written once at the end (vector/pdf_fonts.h, vector/pdf_text.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vector/pdf_fonts.h"
#include "vector/vector_writer.h"

namespace sinew::vector {

class PdfWriter final : public VectorWriter {
 public:
  // `embedStandardFonts` false references the standard 35 by name (vector/pdf_fonts.h).
  explicit PdfWriter(bool embedStandardFonts = true) : fonts_(embedStandardFonts) {}
  ErrorMessage open(const std::string& path) override;
  ErrorMessage addPage(const graphics::Page& page) override;
  ErrorMessage finish() override;

 private:
  int reserveObject();
  void beginObject(int number);
  void writeStreamObject(int number, const std::string& dictionaryEntries, const std::string& data);
  // Writes the image as an XObject and returns its object number.
  int writeImage(const graphics::ImageItem& image);
  void writePage(const graphics::Page& page);
  PdfObjectSink objectSink();

  AtomicFile file_;
  std::vector<uint64_t> offsets_;  // by object number; 0 is the free-list head
  std::vector<int> pageObjects_;
  PdfFonts fonts_;
};

}  // namespace sinew::vector
