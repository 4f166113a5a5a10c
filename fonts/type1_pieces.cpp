#include "fonts/type1_pieces.h"

#include <charconv>
#include <string_view>

#include "fonts/type1.h"

namespace sinew::fonts {

namespace {

// A PFB file's segments joined (type 1 text, type 2 binary); other files as they are.
std::vector<uint8_t> withoutPfbHeaders(const std::vector<uint8_t>& file) {
  if (file.size() < 6 || file[0] != 0x80) return file;
  std::vector<uint8_t> flat;
  for (size_t i = 0; i + 6 <= file.size() && file[i] == 0x80 && file[i + 1] != 3;) {
    const size_t length = file[i + 2] | file[i + 3] << 8 | file[i + 4] << 16 | size_t(file[i + 5]) << 24;
    const size_t begin = i + 6, end = std::min(file.size(), begin + length);
    flat.insert(flat.end(), file.begin() + long(begin), file.begin() + long(end));
    i = end;
  }
  return flat;
}

// Reads the decrypted text's tokens from `at`: skips white space.
struct Reader {
  std::string_view text;
  size_t at = 0;

  void skipSpace() {
    while (at < text.size() && (text[at] == ' ' || text[at] == '\n' || text[at] == '\r' || text[at] == '\t')) ++at;
  }
  std::string_view token() {
    skipSpace();
    const size_t begin = at;
    while (at < text.size() && text[at] != ' ' && text[at] != '\n' && text[at] != '\r' && text[at] != '\t') ++at;
    return text.substr(begin, at - begin);
  }
  std::optional<long> integer() {
    std::string_view t = token();
    long v = 0;
    auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (error != std::errc() || end != t.data() + t.size()) return std::nullopt;
    return v;
  }
  // "<length> RD <bytes>": the bytes (RD may be spelt -|); nullopt when malformed.
  std::optional<std::vector<uint8_t>> binary() {
    std::optional<long> length = integer();
    token();  // RD or -|
    if (!length || *length < 0 || at + 1 + size_t(*length) > text.size()) return std::nullopt;
    ++at;  // the single space before the bytes
    std::vector<uint8_t> bytes(text.begin() + long(at), text.begin() + long(at) + *length);
    at += size_t(*length);
    token();  // NP / | / ND / |-
    return bytes;
  }
};

std::vector<double> numberArrayAfter(std::string_view text, std::string_view key) {
  std::vector<double> numbers;
  size_t at = text.find(key);
  if (at == std::string_view::npos) return numbers;
  size_t open = text.find('[', at), close = text.find(']', at);
  if (open == std::string_view::npos || close == std::string_view::npos || close < open) return numbers;
  Reader reader{text.substr(open + 1, close - open - 1)};
  for (std::string_view t = reader.token(); !t.empty(); t = reader.token()) {
    double v = 0;
    std::from_chars(t.data(), t.data() + t.size(), v);
    numbers.push_back(v);
  }
  return numbers;
}

}  // namespace

std::optional<graphics::FontProgram::Type1Pieces> type1PiecesOfFile(const std::vector<uint8_t>& file) {
  const std::vector<uint8_t> flat = withoutPfbHeaders(file);
  const std::string_view all(reinterpret_cast<const char*>(flat.data()), flat.size());
  size_t eexec = all.find("eexec");
  if (eexec == std::string_view::npos) return std::nullopt;
  eexec += 5;
  while (eexec < all.size() && (all[eexec] == '\r' || all[eexec] == '\n' || all[eexec] == ' ')) ++eexec;
  const bool isHex = all.size() >= eexec + 4 && std::isxdigit(uint8_t(all[eexec])) && std::isxdigit(uint8_t(all[eexec + 1])) &&
                     std::isxdigit(uint8_t(all[eexec + 2])) && std::isxdigit(uint8_t(all[eexec + 3]));
  const std::vector<uint8_t> plain = decryptEexec({flat.data() + eexec, flat.size() - eexec}, isHex);
  const std::string_view text(reinterpret_cast<const char*>(plain.data()), plain.size());
  graphics::FontProgram::Type1Pieces pieces;
  if (size_t lenIV = text.find("/lenIV"); lenIV != std::string_view::npos) {
    Reader reader{text, lenIV + 6};
    if (auto v = reader.integer()) pieces.lenIV = int(*v);
  }
  const size_t charStrings = text.find("/CharStrings");
  if (charStrings == std::string_view::npos) return std::nullopt;
  pieces.blueValues = numberArrayAfter(text.substr(0, charStrings), "/BlueValues");
  pieces.otherBlues = numberArrayAfter(text.substr(0, charStrings), "/OtherBlues");
  if (size_t subrs = text.find("/Subrs"); subrs != std::string_view::npos && subrs < charStrings) {
    Reader reader{text, subrs + 6};
    const std::optional<long> count = reader.integer();
    reader.token();  // array
    for (long i = 0; count && i < *count && reader.token() == "dup"; ++i) {
      std::optional<long> index = reader.integer();
      std::optional<std::vector<uint8_t>> bytes = reader.binary();
      if (!index || !bytes || *index < 0 || *index >= *count) break;
      if (pieces.subrs.size() <= size_t(*index)) pieces.subrs.resize(size_t(*index) + 1);
      pieces.subrs[size_t(*index)] = std::move(*bytes);
    }
  }
  Reader reader{text, text.find("begin", charStrings) + 5};
  for (std::string_view name = reader.token(); name.size() > 1 && name[0] == '/'; name = reader.token()) {
    std::optional<std::vector<uint8_t>> bytes = reader.binary();
    if (!bytes) break;
    pieces.charStrings.emplace(std::string(name.substr(1)), std::move(*bytes));
  }
  if (pieces.charStrings.empty()) return std::nullopt;
  return pieces;
}

}  // namespace sinew::fonts
