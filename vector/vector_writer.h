// Vector output: display-list pages written as PDF, SVG or EPS that any reader shows, strokes kept
// as strokes (docs/vector-output.md).
//
// Every writer is used the same way:
//   open(path)  addPage(page)...  finish()
// and reports failure as an ErrorMessage (the caller prints it and exits with status 2).
// Nothing appears under `path` until finish() succeeds; a writer destroyed before that removes
// its temporary file. PDF holds every page in one file; SVG and EPS hold exactly one page, so
// the caller opens one writer per page for them (see holdsManyPages).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "graphics/display_list.h"
#include "vector/atomic_file.h"

namespace sinew::vector {

// What a document says about itself (from its DSC comments) and when it was made: PDF writes it
// as the document information dictionary; the other formats do not use it yet.
struct DocumentInfo {
  std::string title;    // %%Title, without the parentheses DSC text may have
  std::string creator;  // %%Creator
  // Seconds since 1970 (SOURCE_DATE_EPOCH): the creation date to write; none when unset, so
  // that the same input always gives the same bytes.
  std::optional<long long> creationTime;
};

class VectorWriter {
 public:
  virtual ~VectorWriter() = default;
  // Before open(): what the document says about itself.
  virtual void setDocumentInfo(const DocumentInfo&) {}
  [[nodiscard]] virtual ErrorMessage open(const std::string& path) = 0;
  [[nodiscard]] virtual ErrorMessage addPage(const graphics::Page& page) = 0;
  [[nodiscard]] virtual ErrorMessage finish() = 0;
};

enum class VectorFormat { Pdf, Svg, Eps };

// ".pdf", ".svg", ".eps" in any letter case; nullopt for anything else.
std::optional<VectorFormat> formatFromExtension(std::string_view path);
// Ghostscript's device names: "pdfwrite", "svg", "eps2write" and the older "epswrite".
std::optional<VectorFormat> formatFromDeviceName(std::string_view device);
bool holdsManyPages(VectorFormat format);
// `embedStandardFonts` false: a PDF references the standard 35 fonts by name (vector/pdf_fonts.h).
std::unique_ptr<VectorWriter> makeVectorWriter(VectorFormat format, bool embedStandardFonts = true);

}  // namespace sinew::vector
