#include "fonts/fontmap_file.h"

#include <cctype>
#include <charconv>
#include <optional>
#include <utility>

namespace sinew::fonts {

namespace {

enum class TokenKind { Name, String, Integer, DictOpen, DictClose, Semicolon, Other, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;
};

// The few PostScript tokens a Fontmap holds.
class FontmapScanner {
 public:
  explicit FontmapScanner(std::string_view text) : text_(text) {}

  Token next() {
    if (peeked_) return *std::exchange(peeked_, std::nullopt);
    return scan();
  }
  const Token& peek() {
    if (!peeked_) peeked_ = scan();
    return *peeked_;
  }

 private:
  Token scan() {
    skipSpaceAndComments();
    if (pos_ >= text_.size()) return {};
    char c = text_[pos_];
    if (c == ';') return {TokenKind::Semicolon, std::string(1, text_[pos_++])};
    if (c == '/') {
      ++pos_;
      return {TokenKind::Name, regularRun()};
    }
    if (c == '(') return {TokenKind::String, stringBody()};
    if (text_.compare(pos_, 2, "<<") == 0) {
      pos_ += 2;
      return {TokenKind::DictOpen, "<<"};
    }
    if (text_.compare(pos_, 2, ">>") == 0) {
      pos_ += 2;
      return {TokenKind::DictClose, ">>"};
    }
    std::string word = regularRun();
    if (word.empty()) word = std::string(1, text_[pos_++]);  // a delimiter of no use here
    bool integer = !word.empty() && word.find_first_not_of("0123456789") == std::string::npos;
    return {integer ? TokenKind::Integer : TokenKind::Other, word};
  }

  static bool isDelimiter(char c) {
    return std::isspace(static_cast<unsigned char>(c)) || c == '(' || c == ')' || c == '<' ||
           c == '>' || c == '[' || c == ']' || c == '{' || c == '}' || c == '/' || c == '%' ||
           c == ';';
  }

  void skipSpaceAndComments() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == '%') {
        while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c)) || c == '\0') {
        ++pos_;
      } else {
        return;
      }
    }
  }

  std::string regularRun() {
    size_t start = pos_;
    while (pos_ < text_.size() && !isDelimiter(text_[pos_])) ++pos_;
    return std::string(text_.substr(start, pos_ - start));
  }

  // A string's body with its nesting and the escapes a file name can hold (\\, \(, \)).
  std::string stringBody() {
    std::string body;
    int depth = 0;
    ++pos_;
    while (pos_ < text_.size()) {
      char c = text_[pos_++];
      if (c == '\\' && pos_ < text_.size()) {
        body += text_[pos_++];
        continue;
      }
      if (c == '(') ++depth;
      if (c == ')' && depth-- == 0) return body;
      body += c;
    }
    return body;
  }

  std::string_view text_;
  size_t pos_ = 0;
  std::optional<Token> peeked_;
};

// `<< /Path (file) /SubfontID n >>` after its opening `<<`; nullopt when it has no /Path. An
// unclosed dictionary stops before the record's `;`.
std::optional<FontmapEntry> parseCollectionFace(FontmapScanner& scanner) {
  FontmapEntry entry;
  bool hasPath = false;
  while (true) {
    TokenKind next = scanner.peek().kind;
    if (next == TokenKind::End || next == TokenKind::Semicolon) return std::nullopt;
    Token key = scanner.next();
    if (key.kind == TokenKind::DictClose) break;
    if (scanner.peek().kind == TokenKind::Semicolon) return std::nullopt;
    Token value = scanner.next();
    if (key.kind == TokenKind::Name && key.text == "Path" && value.kind == TokenKind::String) {
      entry.target = value.text;
      hasPath = true;
    } else if (key.kind == TokenKind::Name && key.text == "SubfontID" &&
               value.kind == TokenKind::Integer) {
      auto [end, error] = std::from_chars(value.text.data(), value.text.data() + value.text.size(),
                                          entry.subfontIndex);
      if (error != std::errc()) return std::nullopt;
    }
  }
  if (!hasPath) return std::nullopt;
  return entry;
}

}  // namespace

std::vector<FontmapEntry> parseFontmap(std::string_view text) {
  std::vector<FontmapEntry> entries;
  FontmapScanner scanner(text);
  for (Token token = scanner.next(); token.kind != TokenKind::End; token = scanner.next()) {
    if (token.kind != TokenKind::Name || token.text.empty()) continue;
    std::string fontName = token.text;
    Token value = scanner.next();
    std::optional<FontmapEntry> entry;
    if (value.kind == TokenKind::Name && !value.text.empty()) {
      entry = FontmapEntry{fontName, value.text, true, 0};
    } else if (value.kind == TokenKind::String && !value.text.empty()) {
      entry = FontmapEntry{fontName, value.text, false, 0};
    } else if (value.kind == TokenKind::DictOpen) {
      entry = parseCollectionFace(scanner);
      if (entry) entry->fontName = fontName;
    }
    Token end = value.kind == TokenKind::Semicolon ? value : scanner.next();
    if (entry && end.kind == TokenKind::Semicolon) entries.push_back(std::move(*entry));
    // A record that does not parse: skip to its end.
    while (end.kind != TokenKind::Semicolon && end.kind != TokenKind::End) end = scanner.next();
  }
  return entries;
}

}  // namespace sinew::fonts
