#include "cli/document_info.h"

#include <charconv>
#include <fstream>

namespace sinew::cli {

namespace {

// The value of a DSC comment: blanks trimmed, and a text in parentheses unwrapped
// ("%%Title: (golfer)" is golfer).
std::string commentValue(std::string_view value) {
  while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) value.remove_prefix(1);
  while (!value.empty() && (value.back() == ' ' || value.back() == '\t' || value.back() == '\r')) value.remove_suffix(1);
  if (value.size() >= 2 && value.front() == '(' && value.back() == ')') value = value.substr(1, value.size() - 2);
  return std::string(value);
}

}  // namespace

vector::DocumentInfo readDocumentInfo(const std::string& path, const char* sourceDateEpoch) {
  vector::DocumentInfo info;
  if (sourceDateEpoch) {
    const std::string_view text(sourceDateEpoch);
    long long seconds = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seconds);
    if (ec == std::errc() && end == text.data() + text.size() && seconds >= 0) info.creationTime = seconds;
  }
  if (path.empty() || path == "-") return info;
  std::ifstream in(path, std::ios::binary);
  // The header comments come first; stop at their end, or after a bounded number of lines.
  constexpr int kMaxHeaderLines = 200;
  std::string line;
  for (int n = 0; n < kMaxHeaderLines && std::getline(in, line); ++n) {
    if (line.rfind("%%EndComments", 0) == 0 || (n > 0 && line.rfind("%", 0) != 0)) break;
    if (line.rfind("%%Title:", 0) == 0 && info.title.empty()) info.title = commentValue(std::string_view(line).substr(8));
    if (line.rfind("%%Creator:", 0) == 0 && info.creator.empty())
      info.creator = commentValue(std::string_view(line).substr(10));
  }
  return info;
}

}  // namespace sinew::cli
