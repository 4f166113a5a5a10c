#include "interp/line_input.h"

namespace sinew::interp {

bool isCompleteStatement(std::string_view text) {
  int braces = 0;
  size_t i = 0, n = text.size();
  while (i < n) {
    char c = text[i++];
    if (c == '%') {
      while (i < n && text[i] != '\n' && text[i] != '\r') ++i;
    } else if (c == '(') {
      int depth = 1;
      while (i < n && depth > 0) {
        char d = text[i++];
        if (d == '\\') ++i;
        else if (d == '(') ++depth;
        else if (d == ')') --depth;
      }
      if (depth > 0) return false;
    } else if (c == '<' && i < n && text[i] == '~') {
      size_t end = text.find("~>", i + 1);
      if (end == std::string_view::npos) return false;
      i = end + 2;
    } else if (c == '<' && i < n && text[i] == '<') {
      ++i;
    } else if (c == '<') {
      size_t end = text.find('>', i);
      if (end == std::string_view::npos) return false;
      i = end + 1;
    } else if (c == '{') {
      ++braces;
    } else if (c == '}') {
      if (braces > 0) --braces;
    }
  }
  return braces == 0;
}

}  // namespace sinew::interp
