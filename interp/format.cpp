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

std::string formatRealForCvs(float v) {
  if (v == 0) v = 0;  // Ghostscript prints negative zero as 0.0
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
  // Ghostscript picks %g's style from the exponent before rounding: 999999.9 is 1000000.0, not
  // the 1e+06 that rounding to six digits makes of it.
  double magnitude = std::fabs(static_cast<double>(v));
  if (magnitude >= 1e5 && magnitude < 1e6 && std::strchr(buf, 'e'))
    std::snprintf(buf, sizeof buf, "%.0f", static_cast<double>(v));
  return withPoint(buf);
}

std::string formatRealForPrint(float v) {
  if (v == 0) v = 0;
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
  if (static_cast<float>(std::strtod(buf, nullptr)) != v)
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  return withPoint(buf);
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
