#include "interp/format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "interp/interpreter.h"

namespace sinew::interp {

namespace {

std::string withPoint(std::string s) {
  // Ghostscript makes sure a real does not read as an integer.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string_view stringBytes(const Object& o) {
  return {reinterpret_cast<const char*>(o.string->bytes.data()) + o.offset, o.size};
}

constexpr size_t kSyntaxLimit = 200;

std::string escapedString(std::string_view bytes) {
  std::string out = "(";
  bool truncated = bytes.size() > kSyntaxLimit;
  if (truncated) bytes = bytes.substr(0, kSyntaxLimit);
  for (unsigned char c : bytes) {
    switch (c) {
      case '(': out += "\\("; break;
      case ')': out += "\\)"; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (c < 32 || c >= 127) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\%03o", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  if (truncated) out += "...";
  out += ')';
  return out;
}

}  // namespace

// %.{precision}g as Ghostscript's own formatter does it: digits are rounded half up on the exact
// binary value (12.59765625 gives 12.5976563, where C's printf rounds the tie to even), and a
// value that only reaches 10^precision by rounding stays in fixed style (999999.9 prints as
// 1000000.0, not 1e+06), while small values follow C (9.99999975e-05 prints as 0.0001).
std::string formatLikeGhostscript(double v, int precision) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.80e", std::fabs(v));
  std::string digits(1, buf[0]);
  const char* p = buf + 2;
  while (*p && *p != 'e') digits.push_back(*p++);
  int exponent = std::atoi(p + 1);
  bool tooLarge = exponent >= precision;
  std::string d = digits.substr(0, precision);
  if (digits[precision] >= '5') {
    int i = precision - 1;
    while (i >= 0 && d[i] == '9') d[i--] = '0';
    if (i >= 0) {
      ++d[i];
    } else {
      d.insert(d.begin(), '1');
      d.pop_back();
      ++exponent;
    }
  }
  bool exponential = tooLarge || exponent < -4;
  std::string out = v < 0 ? "-" : "";
  auto stripZeros = [](std::string& frac) {
    while (!frac.empty() && frac.back() == '0') frac.pop_back();
  };
  if (exponential) {
    std::string frac = d.substr(1);
    stripZeros(frac);
    out += d[0];
    if (!frac.empty()) out += "." + frac;
    char e[16];
    std::snprintf(e, sizeof e, "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
    return out + e;
  }
  std::string integer, frac;
  if (exponent >= 0) {
    if (static_cast<int>(d.size()) < exponent + 1) d.append(exponent + 1 - d.size(), '0');
    integer = d.substr(0, exponent + 1);
    frac = d.substr(exponent + 1);
  } else {
    integer = "0";
    frac = std::string(-exponent - 1, '0') + d;
  }
  stripZeros(frac);
  out += integer;
  if (!frac.empty()) out += "." + frac;
  return out;
}

std::string formatRealForCvs(float v) {
  if (v == 0) v = 0;  // Ghostscript prints negative zero as 0.0
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return withPoint(formatLikeGhostscript(v, 6));
}

std::string formatRealForPrint(float v) {
  if (v == 0) v = 0;
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string text = formatLikeGhostscript(v, 6);
  if (static_cast<float>(std::strtod(text.c_str(), nullptr)) != v) text = formatLikeGhostscript(v, 9);
  return withPoint(text);
}

std::string cvsText(const Interpreter& interp, const Object& o) {
  switch (o.type) {
    case Type::Integer: return std::to_string(o.integer);
    case Type::Real: return formatRealForCvs(o.real);
    case Type::Boolean: return o.boolean ? "true" : "false";
    case Type::Name: return std::string(interp.vm.names.text(o.name));
    case Type::String: return std::string(stringBytes(o));
    case Type::Operator: return interp.operatorEntry(o.op).name;
    default: return "--nostringval--";
  }
}

std::string syntaxText(const Interpreter& interp, const Object& o) {
  switch (o.type) {
    case Type::Null: return "null";
    case Type::Integer: return std::to_string(o.integer);
    case Type::Real: return formatRealForPrint(o.real);
    case Type::Boolean: return o.boolean ? "true" : "false";
    case Type::Mark: return "-mark-";
    case Type::Name: {
      std::string_view text = interp.vm.names.text(o.name);
      std::string out = o.isExecutable() ? "" : "/";
      if (text.size() > kSyntaxLimit) { out += text.substr(0, kSyntaxLimit); out += "..."; }
      else out += text;
      return out;
    }
    case Type::Operator: return "--" + interp.operatorEntry(o.op).name + "--";
    case Type::String:
      if (o.access() >= Access::ExecuteOnly) return "-string-";
      return escapedString(stringBytes(o));
    case Type::Array: return "-array-";
    case Type::PackedArray: return "-packedarray-";
    case Type::Dictionary: return "-dict-";
    case Type::File: return "-file-";
    case Type::Save: return "-save-";
    case Type::GState: return "-gstate-";
    case Type::FontID: return "-fontID-";
    case Type::Internal: return "-internal-";
  }
  return "--nostringval--";
}

std::string syntaxForm(const Interpreter& interp, const Object& root) {
  // Iterative, so that deeply nested (or self-containing) arrays cannot exhaust the C++ stack;
  // self-containing arrays are cut off at a depth Ghostscript would also not print sensibly.
  struct Frame { Object array; uint32_t next; };
  std::string out;
  std::vector<Frame> frames;
  auto emit = [&](const Object& o) {
    if (o.isArrayLike() && o.access() < Access::ExecuteOnly && frames.size() < 100) {
      out += o.isExecutable() ? '{' : '[';
      frames.push_back({o, 0});
    } else {
      out += syntaxText(interp, o);
    }
  };
  emit(root);
  while (!frames.empty()) {
    Frame& f = frames.back();
    if (f.next == f.array.size) {
      out += f.array.isExecutable() ? '}' : ']';
      frames.pop_back();
      continue;
    }
    if (f.next > 0) out += ' ';
    Object e = f.array.array->elements[f.array.offset + f.next++];
    emit(e);
    if (out.size() > (64u << 20)) throwError(ErrorCode::limitcheck);
  }
  return out;
}

}  // namespace sinew::interp
