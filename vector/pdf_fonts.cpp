#include "vector/pdf_fonts.h"

#include <cstdio>
#include <functional>
#include <iostream>

#include "fonts/sfnt_subset.h"
#include "fonts/type1_subset.h"
#include "vector/encoding.h"
#include "vector/number_format.h"

namespace sinew::vector {

using graphics::FontProgram;

namespace {

constexpr unsigned kSimpleFontCodes = 256;

std::string reference(int object) { return std::to_string(object) + " 0 R"; }

std::string hex(unsigned value, int digits) {
  char text[16];
  std::snprintf(text, sizeof text, "%0*X", digits, value);
  return text;
}

// A name as a PDF name token: bytes outside the regular characters as #XX.
std::string pdfName(const std::string& name) {
  std::string out = "/";
  for (unsigned char c : name) {
    const bool regular = c > 32 && c < 127 && std::string_view("()<>[]{}/%#").find(char(c)) == std::string_view::npos;
    out += regular ? std::string(1, char(c)) : '#' + hex(c, 2);
  }
  return out;
}

// The six capital letters before a subset's name (PDF 9.9.2), from the font and its glyphs,
// so the same subset always gets the same tag.
std::string subsetTag(const std::string& fontName, const std::string& glyphKey) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (char c : fontName + '\0' + glyphKey) h = (h ^ uint8_t(c)) * 1099511628211ull;
  std::string tag;
  for (int i = 0; i < 6; ++i, h /= 26) tag += char('A' + h % 26);
  return tag + '+';
}

// The Latin ligatures U+FB00..FB06 as their letters, as pdfwrite maps them: search finds "fi".
std::u32string withoutLigatures(const std::u32string& text) {
  static constexpr const char32_t* kLetters[] = {U"ff", U"fi", U"fl", U"ffi", U"ffl", U"st", U"st"};
  std::u32string out;
  for (char32_t c : text) out += c >= 0xFB00 && c <= 0xFB06 ? std::u32string(kLetters[c - 0xFB00]) : std::u32string(1, c);
  return out;
}

std::string utf16Hex(const std::u32string& text) {
  std::string out;
  for (char32_t c : withoutLigatures(text)) {
    if (c >= 0x10000) {
      const uint32_t v = uint32_t(c) - 0x10000;
      out += hex(0xD800 + (v >> 10), 4) + hex(0xDC00 + (v & 0x3FF), 4);
    } else {
      out += hex(uint32_t(c), 4);
    }
  }
  return out;
}

std::string number(double v) { return formatNumber(v, 3); }

std::string bboxArray(const FontProgram& program, double toThousandths) {
  std::string out = "[";
  for (int i = 0; i < 4; ++i) out += (i ? " " : "") + formatNumber(program.bbox[i] * toThousandths, 0);
  return out + "]";
}

bool referencedByName(const FontProgram& program, bool embedStandardFonts) {
  return program.installedFont && !embedStandardFonts;
}

// Simple fonts (one-byte codes by glyph name) for Type 1 programs and fonts referenced by name;
// Type 0 fonts (two-byte glyph indexes) for embedded sfnts.
bool isSimpleFont(const FontProgram& program, bool embedStandardFonts) {
  return program.format == FontProgram::Format::Type1 || referencedByName(program, embedStandardFonts);
}

}  // namespace

bool PdfFonts::canEmbed(const FontProgram& program) {
  if (program.format == FontProgram::Format::None) return false;
  if (program.format == FontProgram::Format::Type1) return !program.type1.charStrings.empty();
  return fonts::subsetSfnt(program.sfnt, {0}).has_value();
}

std::optional<unsigned> PdfFonts::codeFor(Font& font, const graphics::GlyphText& glyph) {
  const bool simple = isSimpleFont(*font.program, embedStandardFonts_);
  const double toThousandths = 1000 / font.program->unitsPerEm;
  if (!simple) {
    font.glyphs.try_emplace(glyph.glyphIndex,
                            UsedGlyph{glyph.glyphName, glyph.glyphIndex, glyph.unicode, glyph.advance * toThousandths});
    return glyph.glyphIndex;
  }
  if (auto it = font.codeOfName.find(glyph.glyphName); it != font.codeOfName.end()) return it->second;
  const bool known = font.program->format != FontProgram::Format::Type1 ||
                     font.program->type1.charStrings.count(glyph.glyphName);
  if (!known || font.codeOfName.size() >= kSimpleFontCodes) return std::nullopt;
  const auto code = static_cast<unsigned>(font.codeOfName.size());
  font.codeOfName.emplace(glyph.glyphName, code);
  font.glyphs.emplace(code, UsedGlyph{glyph.glyphName, 0, glyph.unicode, glyph.advance * toThousandths});
  return code;
}

std::optional<ShownGlyph> PdfFonts::show(const graphics::GlyphText& glyph, const PdfObjectSink& sink) {
  const FontProgram* program = glyph.font.get();
  if (!program || refused_.count(program)) return std::nullopt;
  auto found = fonts_.find(program);
  if (found == fonts_.end()) {
    if (!referencedByName(*program, embedStandardFonts_) && !canEmbed(*program)) {
      refused_.insert(program);
      std::cerr << "sinew: font " << program->postscriptName << " cannot be embedded ("
                << (program->whyNotEmbeddable.empty() ? "its program is unreadable" : program->whyNotEmbeddable)
                << "); its text is written as outlines\n";
      return std::nullopt;
    }
    found = fonts_.emplace(program, Font{glyph.font, sink.reserve(), {}, {}}).first;
    order_.push_back(program);
  }
  Font& font = found->second;
  std::optional<unsigned> code = codeFor(font, glyph);
  if (!code) return std::nullopt;
  const int digits = isSimpleFont(*program, embedStandardFonts_) ? 2 : 4;
  return ShownGlyph{font.object, hex(*code, digits), program->unitsPerEm};
}

int PdfFonts::writeToUnicode(const Font& font, int codeBytes, const PdfObjectSink& sink) {
  std::string cmap =
      "/CIDInit /ProcSet findresource begin\n12 dict begin\nbegincmap\n"
      "/CIDSystemInfo << /Registry (Adobe) /Ordering (UCS) /Supplement 0 >> def\n"
      "/CMapName /Adobe-Identity-UCS def\n/CMapType 2 def\n1 begincodespacerange\n<" +
      hex(0, codeBytes * 2) + "> <" + hex(codeBytes == 1 ? 0xFF : 0xFFFF, codeBytes * 2) + ">\nendcodespacerange\n";
  std::vector<std::string> entries;
  for (const auto& [code, glyph] : font.glyphs)
    if (!glyph.unicode.empty()) entries.push_back('<' + hex(code, codeBytes * 2) + "> <" + utf16Hex(glyph.unicode) + ">\n");
  for (size_t start = 0; start < entries.size(); start += 100) {
    const size_t count = std::min<size_t>(100, entries.size() - start);
    cmap += std::to_string(count) + " beginbfchar\n";
    for (size_t i = start; i < start + count; ++i) cmap += entries[i];
    cmap += "endbfchar\n";
  }
  cmap += "endcmap\nCMapName currentdict /CMap defineresource pop\nend\nend\n";
  const int object = sink.reserve();
  sink.stream(object, "/Filter /FlateDecode ", deflate(cmap));
  return object;
}

std::string PdfFonts::descriptor(const Font& font, const std::string& name, const std::string& fileEntry) {
  const FontProgram& program = *font.program;
  const double toThousandths = 1000 / program.unitsPerEm;
  return "<< /Type /FontDescriptor /FontName " + pdfName(name) + " /Flags 4 /FontBBox " +
         bboxArray(program, toThousandths) + " /ItalicAngle 0 /Ascent " +
         formatNumber(program.bbox[3] * toThousandths, 0) + " /Descent " +
         formatNumber(program.bbox[1] * toThousandths, 0) + " /CapHeight " +
         formatNumber(program.bbox[3] * toThousandths, 0) + " /StemV 80" + fileEntry + " >>";
}

void PdfFonts::writeType0(const Font& font, const PdfObjectSink& sink) {
  const FontProgram& program = *font.program;
  std::set<unsigned> glyphIndexes = {0};
  std::string key;
  for (const auto& entry : font.glyphs) {
    glyphIndexes.insert(entry.first);
    key += std::to_string(entry.first) + ',';
  }
  const std::string name = subsetTag(program.postscriptName, key) + program.postscriptName;
  const int fileObject = sink.reserve();
  const std::vector<uint8_t> subset = fonts::subsetSfnt(program.sfnt, glyphIndexes).value_or(program.sfnt);
  const std::string bytes(subset.begin(), subset.end());
  sink.stream(fileObject, "/Length1 " + std::to_string(bytes.size()) + " /Filter /FlateDecode ", deflate(bytes));
  const int descriptorObject = sink.reserve();
  sink.object(descriptorObject, descriptor(font, name, " /FontFile2 " + reference(fileObject)));
  std::string widths;
  for (const auto& [code, glyph] : font.glyphs) widths += std::to_string(code) + " [" + number(glyph.width) + "] ";
  const int cidFontObject = sink.reserve();
  sink.object(cidFontObject, "<< /Type /Font /Subtype /CIDFontType2 /BaseFont " + pdfName(name) +
                                 " /CIDSystemInfo << /Registry (Adobe) /Ordering (Identity) /Supplement 0 >>"
                                 " /FontDescriptor " + reference(descriptorObject) + " /W [" + widths +
                                 "] /CIDToGIDMap /Identity >>");
  const int toUnicode = writeToUnicode(font, 2, sink);
  sink.object(font.object, "<< /Type /Font /Subtype /Type0 /BaseFont " + pdfName(name) +
                               " /Encoding /Identity-H /DescendantFonts [" + reference(cidFontObject) +
                               "] /ToUnicode " + reference(toUnicode) + " >>");
}

void PdfFonts::writeType1(const Font& font, const PdfObjectSink& sink) {
  const FontProgram& program = *font.program;
  const bool embedded = !referencedByName(program, embedStandardFonts_);
  fonts::Type1SubsetRequest request;
  std::string differences, widths, key;
  for (const auto& [code, glyph] : font.glyphs) {
    request.glyphs.insert(glyph.name);
    request.encoding.emplace_back(int(code), glyph.name);
    differences += pdfName(glyph.name);
    widths += number(glyph.width) + ' ';
    key += glyph.name + ',';
  }
  std::string name = embedded || program.standardName.empty() ? program.postscriptName : program.standardName;
  std::string fileEntry;
  if (embedded) {
    name = subsetTag(name, key) + name;
    request.fontName = name;
    std::copy(program.bbox, program.bbox + 4, request.bbox);
    const fonts::Type1File file = fonts::writeType1Subset(program.type1, request);
    const int fileObject = sink.reserve();
    sink.stream(fileObject,
                "/Length1 " + std::to_string(file.clearLength) + " /Length2 " + std::to_string(file.encryptedLength) +
                    " /Length3 " + std::to_string(file.trailerLength) + " /Filter /FlateDecode ",
                deflate(file.bytes));
    fileEntry = " /FontFile " + reference(fileObject);
  }
  const int descriptorObject = sink.reserve();
  sink.object(descriptorObject, descriptor(font, name, fileEntry));
  const int toUnicode = writeToUnicode(font, 1, sink);
  sink.object(font.object, "<< /Type /Font /Subtype /Type1 /BaseFont " + pdfName(name) +
                               " /Encoding << /Type /Encoding /Differences [0 " + differences + "] >> /FirstChar 0"
                               " /LastChar " + std::to_string(font.glyphs.size() - 1) + " /Widths [" + widths +
                               "] /FontDescriptor " + reference(descriptorObject) + " /ToUnicode " +
                               reference(toUnicode) + " >>");
}

void PdfFonts::writeAll(const PdfObjectSink& sink) {
  for (const FontProgram* program : order_) {
    const Font& font = fonts_.at(program);
    if (isSimpleFont(*program, embedStandardFonts_)) writeType1(font, sink);
    else writeType0(font, sink);
  }
  fonts_.clear();
  order_.clear();
  refused_.clear();
}

}  // namespace sinew::vector
