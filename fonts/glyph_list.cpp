#include "fonts/glyph_list.h"

#include <charconv>
#include <string>
#include <unordered_map>

namespace sinew::fonts {

namespace {

constexpr const char* kAdobeGlyphList =
#include "fonts/glyph_list_data.inc"
    ;

using GlyphTable = std::unordered_map<std::string_view, std::u32string>;

std::u32string parseCodes(std::string_view hexList) {
  std::u32string codes;
  while (!hexList.empty()) {
    size_t comma = hexList.find(',');
    std::string_view hex = hexList.substr(0, comma);
    uint32_t value = 0;
    std::from_chars(hex.data(), hex.data() + hex.size(), value, 16);
    codes += char32_t(value);
    hexList = comma == std::string_view::npos ? std::string_view() : hexList.substr(comma + 1);
  }
  return codes;
}

GlyphTable buildTable() {
  GlyphTable table;
  std::string_view rest(kAdobeGlyphList);
  while (!rest.empty()) {
    size_t end = rest.find(';');
    std::string_view entry = rest.substr(0, end);
    size_t colon = entry.find(':');
    if (colon != std::string_view::npos) table.emplace(entry.substr(0, colon), parseCodes(entry.substr(colon + 1)));
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return table;
}

const GlyphTable& adobeGlyphList() {
  static const GlyphTable table = buildTable();  // immutable once built
  return table;
}

bool isUpperHex(std::string_view s) {
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'A' && c <= 'F'))) return false;
  return !s.empty();
}

// A scalar value that is not a surrogate, as the uni and u forms require.
bool isCharacter(uint32_t v) { return v <= 0x10FFFF && !(v >= 0xD800 && v <= 0xDFFF); }

std::u32string unicodeOfComponent(std::string_view component) {
  const GlyphTable& table = adobeGlyphList();
  if (auto it = table.find(component); it != table.end()) return it->second;
  std::u32string codes;
  if (component.starts_with("uni") && (component.size() - 3) % 4 == 0 && isUpperHex(component.substr(3))) {
    for (size_t i = 3; i < component.size(); i += 4) {
      uint32_t v = 0;
      std::from_chars(component.data() + i, component.data() + i + 4, v, 16);
      if (!isCharacter(v)) return {};
      codes += char32_t(v);
    }
    return codes;
  }
  if (component.starts_with('u') && component.size() >= 5 && component.size() <= 7 &&
      isUpperHex(component.substr(1))) {
    uint32_t v = 0;
    std::from_chars(component.data() + 1, component.data() + component.size(), v, 16);
    if (isCharacter(v)) codes += char32_t(v);
  }
  return codes;
}

}  // namespace

std::u32string unicodeOfGlyphName(std::string_view name) {
  name = name.substr(0, name.find('.'));
  std::u32string codes;
  while (!name.empty()) {
    size_t underscore = name.find('_');
    codes += unicodeOfComponent(name.substr(0, underscore));
    name = underscore == std::string_view::npos ? std::string_view() : name.substr(underscore + 1);
  }
  return codes;
}

}  // namespace sinew::fonts
