#include "vector/vector_writer.h"

#include <algorithm>
#include <cctype>

#include "vector/eps_writer.h"
#include "vector/pdf_writer.h"
#include "vector/svg_writer.h"

namespace sinew::vector {

namespace {

bool endsWithIgnoringCase(std::string_view text, std::string_view suffix) {
  if (text.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), text.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                    [](char a, char b) {
                      return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
                    });
}

}  // namespace

std::optional<VectorFormat> formatFromExtension(std::string_view path) {
  if (endsWithIgnoringCase(path, ".pdf")) return VectorFormat::Pdf;
  if (endsWithIgnoringCase(path, ".svg")) return VectorFormat::Svg;
  if (endsWithIgnoringCase(path, ".eps")) return VectorFormat::Eps;
  return std::nullopt;
}

std::optional<VectorFormat> formatFromDeviceName(std::string_view device) {
  if (device == "pdfwrite") return VectorFormat::Pdf;
  if (device == "svg") return VectorFormat::Svg;
  if (device == "eps2write" || device == "epswrite") return VectorFormat::Eps;
  return std::nullopt;
}

bool holdsManyPages(VectorFormat format) { return format == VectorFormat::Pdf; }

std::unique_ptr<VectorWriter> makeVectorWriter(VectorFormat format, bool embedStandardFonts) {
  switch (format) {
    case VectorFormat::Pdf: return std::make_unique<PdfWriter>(embedStandardFonts);
    case VectorFormat::Svg: return std::make_unique<SvgWriter>();
    case VectorFormat::Eps: return std::make_unique<EpsWriter>();
  }
  return nullptr;
}

}  // namespace sinew::vector
