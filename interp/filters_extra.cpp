// SubFileDecode and eexecDecode.
#include <cctype>
#include <cstdlib>

#include "interp/filters_internal.h"

namespace sinew::interp {

namespace {

// ---- SubFileDecode --------------------------------------------------------------------------------

// Passes its source through up to an end marker. Like Ghostscript's, it reads ahead (up to a
// buffer, or the marker) as soon as it is first read. With an EODString, as Ghostscript: EODCount 0 ends before the first occurrence of the
// string; a count n > 0 ends right after the n-th occurrence. Without one, EODCount bytes pass
// (0: all of the source).
class SubFileDecode final : public DecodeStream {
 public:
  SubFileDecode(std::shared_ptr<Stream> source, const FilterParams& p)
      : DecodeStream(std::move(source), p.closeSource), remaining_(p.eodCount), marker_(p.eodString) {}

 protected:
  bool produce(std::vector<uint8_t>& out) override {
    if (marker_.empty()) {
      while (out.size() < kChunk) {
        if (remaining_ == 0 && limited_) return false;
        int c = source_->read();
        if (c < 0) return false;
        out.push_back(static_cast<uint8_t>(c));
        if (limited_) --remaining_;
      }
      return true;
    }
    while (out.size() < kChunk) {
      int c = source_->read();
      if (c < 0) {
        out.insert(out.end(), held_.begin(), held_.end());
        return false;
      }
      held_.push_back(static_cast<char>(c));
      while (!held_.empty() && marker_.compare(0, held_.size(), held_) != 0) {
        out.push_back(static_cast<uint8_t>(held_[0]));
        held_.erase(0, 1);
      }
      if (held_.size() == marker_.size()) {
        if (remaining_ == 0) return false;
        out.insert(out.end(), held_.begin(), held_.end());
        held_.clear();
        if (--remaining_ == 0) return false;
      }
    }
    return true;
  }

 private:
  int64_t remaining_;
  bool limited_ = remaining_ > 0;
  std::string marker_;
  std::string held_;
};

// ---- eexecDecode -------------------------------------------------------------------------------

// Type 1 font encryption (Adobe Type 1 Font Format, 7.2): hex or binary, told apart by the first
// four characters after white space; the first four plain bytes are discarded.
class EexecDecode final : public DecodeStream {
 public:
  EexecDecode(std::shared_ptr<Stream> source, const FilterParams& p)
      : DecodeStream(std::move(source), p.closeSource), key_(p.eexecKey) {}

 protected:
  bool produce(std::vector<uint8_t>& out) override {
    if (!started_ && !start()) return false;
    for (;;) {
      int c = nextCipherByte();
      if (c < 0) return false;
      uint8_t plain = decrypt(static_cast<uint8_t>(c));
      if (skip_ > 0) {
        --skip_;
        continue;
      }
      out.push_back(plain);
      return true;
    }
  }

 private:
  bool start() {
    started_ = true;
    int c;
    do c = source_->read(); while (c == ' ' || c == '\t' || c == '\r' || c == '\n');
    bool allHex = true;
    for (int i = 0; i < 4 && c >= 0; ++i) {
      lookahead_.push_back(static_cast<uint8_t>(c));
      if (!std::isxdigit(c)) allHex = false;
      if (i < 3) c = source_->read();
    }
    hex_ = allHex && lookahead_.size() == 4;
    return !lookahead_.empty();
  }

  int rawByte() {
    if (used_ < lookahead_.size()) return lookahead_[used_++];
    return source_->read();
  }

  int nextCipherByte() {
    if (!hex_) return rawByte();
    int digits[2];
    for (int& d : digits) {
      int c;
      do c = rawByte(); while (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f');
      if (c < 0 || !std::isxdigit(c)) return -1;
      d = std::isdigit(c) ? c - '0' : (std::tolower(c) - 'a' + 10);
    }
    return digits[0] << 4 | digits[1];
  }

  uint8_t decrypt(uint8_t cipher) {
    uint8_t plain = static_cast<uint8_t>(cipher ^ (key_ >> 8));
    key_ = static_cast<uint16_t>((cipher + key_) * 52845u + 22719u);
    return plain;
  }

  uint16_t key_;
  bool started_ = false;
  bool hex_ = false;
  int skip_ = 4;
  std::vector<uint8_t> lookahead_;
  size_t used_ = 0;
};

}  // namespace

std::shared_ptr<Stream> makeSubFileDecode(std::shared_ptr<Stream> source, const FilterParams& p) {
  if (p.eodCount < 0) throwError(ErrorCode::rangecheck);
  return std::make_shared<SubFileDecode>(std::move(source), p);
}

std::shared_ptr<Stream> makeEexecDecode(std::shared_ptr<Stream> source, const FilterParams& p) {
  return std::make_shared<EexecDecode>(std::move(source), p);
}

}  // namespace sinew::interp
