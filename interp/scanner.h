// The PostScript scanner: turns bytes into tokens - numbers (with radix and exponent forms),
// names (/literal, //immediate), strings ((...) with escapes, <hex>, <~ASCII85~>), procedures
// the self-delimiting [ ] << >> names, and the binary tokens (interp/binary_token.h).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "interp/object.h"
#include "interp/stream.h"
#include "interp/vm.h"

namespace sinew::interp {

// Where the scanner reads from: a stream, or a string (with a position).
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual int get() = 0;
  virtual void unget(int c) = 0;
};

class StreamSource final : public ByteSource {
 public:
  explicit StreamSource(Stream& s) : stream_(s) {}
  int get() override { return stream_.read(); }
  void unget(int c) override { stream_.unread(c); }

 private:
  Stream& stream_;
};

class StringSource final : public ByteSource {
 public:
  StringSource(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  int get() override { return pos_ < size_ ? data_[pos_++] : (++pos_, -1); }
  void unget(int c) override { --pos_; }
  size_t position() const { return pos_ > size_ ? size_ : pos_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

struct ScannerContext {
  Vm& vm;
  // Looks up //name; returns nullopt if undefined (the scanner then raises undefined).
  std::function<std::optional<Object>(NameId)> immediateLookup;
  size_t maxProcedureNesting = 1000;
  bool packing = false;  // procedures become packed arrays
  // User names by index (defineusername), for binary tokens 147/148 and binary object
  // sequences; an index without a name is undefined.
  const std::vector<std::optional<NameId>>* userNames = nullptr;
  // Set by scanToken: the token is a binary object sequence, which a file or string being
  // executed runs at once (a procedure it would push).
  bool scannedSequence = false;
};

// Reads one token. Returns false at end of input. Raises syntaxerror (or undefined for //name).
bool scanToken(ScannerContext& ctx, ByteSource& in, Object& token);

// Number syntax alone (for cvi/cvr of strings): true if `text` is exactly one number token.
bool parseNumber(std::string_view text, Object& out);

inline bool isPsWhitespace(int c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == 0; }
inline bool isPsDelimiter(int c) {
  return c == '(' || c == ')' || c == '<' || c == '>' || c == '[' || c == ']' || c == '{' ||
         c == '}' || c == '/' || c == '%';
}

}  // namespace sinew::interp
