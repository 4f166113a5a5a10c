#include "type1_font_reader.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>

#include "fonts/encodings.h"

namespace sinew::fonts::testing {

namespace {

// PFB files are segments: 0x80, type (1 text, 2 binary, 3 end), 32-bit little-endian length.
std::vector<uint8_t> unwrapPfb(const std::vector<uint8_t>& file) {
  if (file.size() < 2 || file[0] != 0x80) return file;
  std::vector<uint8_t> joined;
  size_t pos = 0;
  while (pos + 6 <= file.size() && file[pos] == 0x80 && file[pos + 1] != 3) {
    size_t length = file[pos + 2] | file[pos + 3] << 8 | file[pos + 4] << 16 |
                    size_t{file[pos + 5]} << 24;
    pos += 6;
    length = std::min(length, file.size() - pos);
    joined.insert(joined.end(), file.begin() + static_cast<long>(pos),
                  file.begin() + static_cast<long>(pos + length));
    pos += length;
  }
  return joined;
}

class TokenScanner {
 public:
  explicit TokenScanner(const std::vector<uint8_t>& text) : text_(text) {}

  std::string next() {
    while (pos_ < text_.size() && std::strchr(" \t\r\n", text_[pos_])) ++pos_;
    size_t start = pos_;
    while (pos_ < text_.size() && !std::strchr(" \t\r\n", text_[pos_])) ++pos_;
    return std::string(text_.begin() + static_cast<long>(start),
                       text_.begin() + static_cast<long>(pos_));
  }

  // After "<length> RD", exactly one space, then the binary bytes.
  std::optional<std::vector<uint8_t>> binary(const std::string& lengthToken) {
    std::string rd = next();
    char* end = nullptr;
    long length = std::strtol(lengthToken.c_str(), &end, 10);
    if (rd.empty() || *end != '\0' || length < 0) return std::nullopt;
    ++pos_;
    if (pos_ + static_cast<size_t>(length) > text_.size()) return std::nullopt;
    std::vector<uint8_t> bytes(text_.begin() + static_cast<long>(pos_),
                               text_.begin() + static_cast<long>(pos_) + length);
    pos_ += static_cast<size_t>(length);
    return bytes;
  }

  bool atEnd() const { return pos_ >= text_.size(); }
  void seek(size_t pos) { pos_ = pos; }

 private:
  const std::vector<uint8_t>& text_;
  size_t pos_ = 0;
};

size_t find(const std::vector<uint8_t>& text, std::string_view what, size_t from = 0) {
  std::string_view view(reinterpret_cast<const char*>(text.data()), text.size());
  return view.find(what, from);
}

void readSubrs(const std::vector<uint8_t>& text, Type1Program& program) {
  size_t at = find(text, "/Subrs ");
  if (at == std::string_view::npos) return;
  TokenScanner scanner(text);
  scanner.seek(at);
  scanner.next();
  while (!scanner.atEnd()) {
    std::string token = scanner.next();
    if (token == "/CharStrings") return;
    if (token != "dup") continue;
    long index = std::strtol(scanner.next().c_str(), nullptr, 10);
    std::optional<std::vector<uint8_t>> bytes = scanner.binary(scanner.next());
    if (!bytes || index < 0 || index > 65535) return;
    if (program.subrs.size() <= static_cast<size_t>(index)) program.subrs.resize(index + 1);
    program.subrs[static_cast<size_t>(index)] = std::move(*bytes);
  }
}

void readCharStrings(const std::vector<uint8_t>& text, Type1Program& program) {
  size_t at = find(text, "/CharStrings ");
  if (at == std::string_view::npos) return;
  TokenScanner scanner(text);
  scanner.seek(at);
  scanner.next();
  while (!scanner.atEnd()) {
    std::string token = scanner.next();
    if (token == "end") return;
    if (token.size() < 2 || token[0] != '/') continue;
    std::optional<std::vector<uint8_t>> bytes = scanner.binary(scanner.next());
    if (!bytes) return;
    program.charStrings[token.substr(1)] = std::move(*bytes);
  }
}

}  // namespace

std::vector<uint8_t> readFileBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

std::optional<Type1Program> readType1Program(const std::vector<uint8_t>& file) {
  std::vector<uint8_t> joined = unwrapPfb(file);
  size_t eexec = find(joined, "eexec");
  if (eexec == std::string_view::npos) return std::nullopt;
  std::vector<uint8_t> cipher(joined.begin() + static_cast<long>(eexec + 5), joined.end());
  EexecDecryptor decryptor;
  Type1Program program;
  decryptor.decrypt(cipher, program.privateText);
  size_t lenIV = find(program.privateText, "/lenIV ");
  if (lenIV != std::string_view::npos) {
    std::string_view text(reinterpret_cast<const char*>(program.privateText.data()),
                          program.privateText.size());
    program.lenIV = std::atoi(std::string(text.substr(lenIV + 7, 8)).c_str());
  }
  readSubrs(program.privateText, program);
  readCharStrings(program.privateText, program);
  if (program.charStrings.empty()) return std::nullopt;
  return program;
}

CharstringContext Type1Program::context() const {
  CharstringContext context;
  context.lenIV = lenIV;
  context.subr = [this](int index) -> std::optional<std::span<const uint8_t>> {
    if (index < 0 || static_cast<size_t>(index) >= subrs.size()) return std::nullopt;
    return std::span<const uint8_t>(subrs[static_cast<size_t>(index)]);
  };
  context.glyphForStandardCode = [this](int code) -> std::optional<std::span<const uint8_t>> {
    if (code < 0 || code > 255) return std::nullopt;
    auto found = charStrings.find(std::string(standardEncoding()[static_cast<size_t>(code)]));
    if (found == charStrings.end()) return std::nullopt;
    return std::span<const uint8_t>(found->second);
  };
  return context;
}

}  // namespace sinew::fonts::testing
