#include "interp/scanner.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "interp/binary_token.h"
#include "interp/errors.h"

namespace sinew::interp {

namespace {

int digitValue(int c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'z') return c - 'a' + 10;
  if (c >= 'A' && c <= 'Z') return c - 'A' + 10;
  return 99;
}

bool parseRadix(std::string_view text, size_t hash, Object& out) {
  int base = 0;
  for (size_t i = 0; i < hash; ++i) {
    if (text[i] < '0' || text[i] > '9') return false;
    base = base * 10 + (text[i] - '0');
    if (base > 36) return false;
  }
  if (base < 2) return false;  // no digits after the # is zero, as in Ghostscript
  uint64_t value = 0;
  for (size_t i = hash + 1; i < text.size(); ++i) {
    int d = digitValue(static_cast<unsigned char>(text[i]));
    if (d >= base) return false;
    if (value > (UINT64_MAX - d) / base) throwError(ErrorCode::limitcheck);  // as Ghostscript
    value = value * base + d;
  }
  // A radix number is a 64-bit pattern: 16#FFFFFFFF is 4294967295, 16#FFFFFFFFFFFFFFFF is -1.
  out = Object::makeInt(static_cast<int64_t>(value));
  return true;
}

}  // namespace

bool parseNumber(std::string_view text, Object& out) {
  if (text.empty()) return false;
  size_t hash = text.find('#');
  if (hash != std::string_view::npos) return parseRadix(text, hash, out);
  size_t i = 0;
  bool negative = false;
  if (text[i] == '+' || text[i] == '-') { negative = text[i] == '-'; ++i; }
  size_t intStart = i;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
  size_t intDigits = i - intStart;
  if (i == text.size()) {
    if (intDigits == 0) return false;
    // An integer; beyond 64 bits it becomes a real, as in Ghostscript.
    uint64_t v = 0;
    bool overflow = false;
    for (size_t k = intStart; k < i; ++k) {
      uint64_t d = text[k] - '0';
      if (v > (UINT64_MAX - d) / 10) { overflow = true; break; }
      v = v * 10 + d;
    }
    uint64_t limit = negative ? uint64_t(INT64_MAX) + 1 : uint64_t(INT64_MAX);
    if (!overflow && v <= limit) {
      out = Object::makeInt(negative ? static_cast<int64_t>(0 - v) : static_cast<int64_t>(v));
      return true;
    }
    std::string s(text);
    out = Object::makeReal(static_cast<float>(std::strtod(s.c_str(), nullptr)));
    return true;
  }
  size_t fracDigits = 0;
  if (text[i] == '.') {
    ++i;
    size_t fracStart = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    fracDigits = i - fracStart;
  }
  if (intDigits + fracDigits == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    size_t expStart = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    if (i == expStart) return false;
  }
  if (i != text.size()) return false;
  std::string s(text);
  double v = std::strtod(s.c_str(), nullptr);
  if (!std::isfinite(v) || std::fabs(v) > 3.4028234663852886e38) {
    throwError(ErrorCode::limitcheck);  // as Ghostscript: a real too large for single precision
  }
  out = Object::makeReal(static_cast<float>(v));
  return true;
}

namespace {

void skipToEndOfLine(ByteSource& in) {
  for (int c = in.get(); c >= 0; c = in.get())
    if (c == '\n' || c == '\r' || c == '\f') return;
}

Object finishString(Vm& vm, const std::string& bytes) { return vm.newString(bytes); }

// The scanner's own buffers (a string's bytes, the elements of procedures being built) are not
// VM yet, but a token can be as large as its source: each time a buffer is about to grow, what
// the buffers will hold (`pendingBytes` besides the buffer itself, and the grown buffer) must
// fit in the memory budget.
template <typename Buffer>
void reserveWithinBudget(Vm& vm, const Buffer& buffer, size_t pendingBytes = 0) {
  if (buffer.size() + 4 <= buffer.capacity()) return;  // room for the next (up to 4) elements
  vm.checkBudget(pendingBytes + 2 * (buffer.capacity() + 16) * sizeof(buffer[0]));
}

Object scanLiteralString(Vm& vm, ByteSource& in) {
  std::string bytes;
  int depth = 1;
  for (;;) {
    int c = in.get();
    if (c < 0) throwError(ErrorCode::syntaxerror);
    if (c == '(') {
      ++depth;
    } else if (c == ')') {
      if (--depth == 0) return finishString(vm, bytes);
    } else if (c == '\r') {
      // CR and CR LF in a string are a newline, as PLRM says.
      int n = in.get();
      if (n != '\n') in.unget(n);
      c = '\n';
    } else if (c == '\\') {
      c = in.get();
      switch (c) {
        case -1: throwError(ErrorCode::syntaxerror);
        case 'n': c = '\n'; break;
        case 'r': c = '\r'; break;
        case 't': c = '\t'; break;
        case 'b': c = '\b'; break;
        case 'f': c = '\f'; break;
        case '\r': {
          int n = in.get();
          if (n != '\n') in.unget(n);
          continue;
        }
        case '\n': continue;
        default:
          if (c >= '0' && c <= '7') {
            int v = c - '0';
            for (int k = 0; k < 2; ++k) {
              int d = in.get();
              if (d >= '0' && d <= '7') v = v * 8 + (d - '0');
              else { in.unget(d); break; }
            }
            c = v & 0xFF;
          }
          break;  // \\ \( \) and unknown escapes stand for the character itself
      }
    }
    if (bytes.size() >= 0x7FFFFFFF) throwError(ErrorCode::limitcheck);
    reserveWithinBudget(vm, bytes);
    bytes.push_back(static_cast<char>(c));
  }
}

Object scanHexString(Vm& vm, ByteSource& in) {
  std::string bytes;
  int high = -1;
  for (;;) {
    int c = in.get();
    if (c < 0) throwError(ErrorCode::syntaxerror);
    if (c == '>') break;
    if (isPsWhitespace(c)) continue;
    int d = digitValue(c);
    if (d > 15) throwError(ErrorCode::syntaxerror);
    if (high < 0) high = d;
    else {
      reserveWithinBudget(vm, bytes);
      bytes.push_back(static_cast<char>(high * 16 + d));
      high = -1;
    }
  }
  if (high >= 0) bytes.push_back(static_cast<char>(high * 16));
  return finishString(vm, bytes);
}

Object scanAscii85String(Vm& vm, ByteSource& in) {
  std::string bytes;
  uint64_t group = 0;
  int n = 0;
  for (;;) {
    int c = in.get();
    if (c < 0) throwError(ErrorCode::syntaxerror);
    if (isPsWhitespace(c)) continue;
    if (c == '~') {
      if (in.get() != '>') throwError(ErrorCode::syntaxerror);
      break;
    }
    reserveWithinBudget(vm, bytes);
    if (c == 'z' && n == 0) { bytes.append(4, '\0'); continue; }
    if (c < '!' || c > 'u') throwError(ErrorCode::syntaxerror);
    group = group * 85 + (c - '!');
    if (++n == 5) {
      if (group > 0xFFFFFFFFu) throwError(ErrorCode::syntaxerror);
      for (int k = 3; k >= 0; --k) bytes.push_back(static_cast<char>((group >> (8 * k)) & 0xFF));
      group = 0;
      n = 0;
    }
  }
  if (n == 1) throwError(ErrorCode::syntaxerror);
  if (n > 1) {
    for (int k = n; k < 5; ++k) group = group * 85 + 84;
    if (group > 0xFFFFFFFFu) throwError(ErrorCode::syntaxerror);
    for (int k = 0; k < n - 1; ++k) bytes.push_back(static_cast<char>((group >> (8 * (3 - k))) & 0xFF));
  }
  return finishString(vm, bytes);
}

// The characters of a regular token (a number or a name), up to a delimiter.
std::string scanRegular(ByteSource& in, int first) {
  std::string text;
  if (first >= 0) text.push_back(static_cast<char>(first));
  for (;;) {
    int c = in.get();
    if (c < 0) break;
    if (isPsWhitespace(c)) {
      // The whitespace that ends a token is consumed (CR LF as one), as the PLRM says for files.
      if (c == '\r') {
        int n = in.get();
        if (n != '\n') in.unget(n);
      }
      break;
    }
    if (isPsDelimiter(c) || isBinaryTokenByte(c)) { in.unget(c); break; }
    if (text.size() >= 65535) throwError(ErrorCode::limitcheck);
    text.push_back(static_cast<char>(c));
  }
  return text;
}

Object makeProcedure(Vm& vm, const std::vector<Object>& elements, bool packed) {
  Object a = vm.newArray(elements.size());
  std::copy(elements.begin(), elements.end(), a.array->elements.begin());
  a.setExecutable(true);
  if (packed) {
    a.type = Type::PackedArray;
    a.setAccess(Access::ReadOnly);
  }
  return a;
}

}  // namespace

bool scanToken(ScannerContext& ctx, ByteSource& in, Object& token) {
  Vm& vm = ctx.vm;
  // Procedures under construction; a token completes when this is empty.
  std::vector<std::vector<Object>> open;
  size_t openElements = 0;  // in all of `open`
  ctx.scannedSequence = false;
  for (;;) {
    int c = in.get();
    if (c < 0) {
      if (!open.empty()) throwError(ErrorCode::syntaxerror);
      return false;
    }
    if (isPsWhitespace(c)) continue;
    Object item;
    switch (c) {
      case '%':
        skipToEndOfLine(in);
        continue;
      case '{':
        if (open.size() >= ctx.maxProcedureNesting) throwError(ErrorCode::limitcheck);
        open.emplace_back();
        continue;
      case '}':
        if (open.empty()) throwError(ErrorCode::syntaxerror);
        item = makeProcedure(vm, open.back(), ctx.packing);
        openElements -= open.back().size();
        open.pop_back();
        break;
      case ')':
        throwError(ErrorCode::syntaxerror);
      case '(':
        item = scanLiteralString(vm, in);
        break;
      case '<': {
        int n = in.get();
        if (n == '<') item = vm.name("<<", true);
        else if (n == '~') item = scanAscii85String(vm, in);
        else { in.unget(n); item = scanHexString(vm, in); }
        break;
      }
      case '>': {
        int n = in.get();
        if (n != '>') throwError(ErrorCode::syntaxerror);
        item = vm.name(">>", true);
        break;
      }
      case '[': item = vm.name("[", true); break;
      case ']': item = vm.name("]", true); break;
      case '/': {
        int n = in.get();
        bool immediate = n == '/';
        if (!immediate) in.unget(n);
        int first = in.get();
        std::string text;
        bool regular = !isPsWhitespace(first) && !isPsDelimiter(first) && !isBinaryTokenByte(first);
        if (first >= 0 && regular) text = scanRegular(in, first);
        else if (first >= 0 && isPsWhitespace(first)) {}  // "/" alone is the empty name
        else in.unget(first);
        NameId id = vm.names.intern(text);
        if (immediate) {
          auto value = ctx.immediateLookup ? ctx.immediateLookup(id) : std::nullopt;
          if (!value) throwError(ErrorCode::undefined);
          item = *value;
        } else {
          item = Object::makeName(id, false);
        }
        break;
      }
      default: {
        if (isBinaryTokenByte(c)) {
          item = scanBinaryToken(ctx, in, c);
          break;
        }
        std::string text = scanRegular(in, c);
        if (!parseNumber(text, item)) item = Object::makeName(vm.names.intern(text), true);
        break;
      }
    }
    if (open.empty()) {
      token = item;
      return true;
    }
    reserveWithinBudget(vm, open.back(), (openElements - open.back().size()) * sizeof(Object));
    open.back().push_back(item);
    ++openElements;
    ctx.scannedSequence = false;  // a sequence inside a procedure is one of its elements
  }
}

}  // namespace sinew::interp
