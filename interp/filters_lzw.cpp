// LZWDecode and LZWEncode (PLRM 3.13.3): codes of 9 to 12 bits, most significant bit first; 256
// clears the table, 257 ends the data. EarlyChange 1 (the default) widens the codes one code
// early. The encoder writes what Ghostscript 10's writes byte for byte: a clear code first, and
// a clear code again when the table reaches 4096 entries.
#include <unordered_map>

#include "interp/errors.h"
#include "interp/filters_internal.h"

namespace sinew::interp {

namespace {

constexpr int kClear = 256, kEod = 257, kFirstCode = 258, kTableSize = 4096;

// The code width a decoder uses after `entries` table entries.
int codeWidth(int entries, int earlyChange) {
  int next = entries + earlyChange;
  return next >= 2048 ? 12 : next >= 1024 ? 11 : next >= 512 ? 10 : 9;
}

class LzwDecode final : public DecodeStream {
 public:
  explicit LzwDecode(std::shared_ptr<Stream> source, const FilterParams& p)
      : DecodeStream(std::move(source), p.closeSource), predictor_(p), earlyChange_(p.earlyChange) {
    reset();
  }

 protected:
  bool produce(std::vector<uint8_t>& out) override {
    std::vector<uint8_t> decoded;
    while (decoded.size() < kChunk) {
      int code = nextCode();
      if (code < 0 || code == kEod) {
        predictor_.feed(decoded.data(), decoded.size(), out);
        predictor_.finish(out);
        return false;
      }
      if (code == kClear) {
        reset();
        continue;
      }
      if (!decodeCode(code, decoded)) return fail();
    }
    predictor_.feed(decoded.data(), decoded.size(), out);
    return true;
  }

 private:
  struct Entry {
    int prefix;
    uint8_t last, first;
    uint16_t length;
  };

  void reset() {
    table_.resize(kFirstCode);
    for (int i = 0; i < 256; ++i) table_[i] = {-1, static_cast<uint8_t>(i), static_cast<uint8_t>(i), 1};
    width_ = 9;
    previous_ = -1;
  }

  int nextCode() {
    while (bitCount_ < width_) {
      int c = source_->read();
      if (c < 0) return -1;
      bits_ = (bits_ << 8) | static_cast<uint32_t>(c);
      bitCount_ += 8;
    }
    bitCount_ -= width_;
    return static_cast<int>((bits_ >> bitCount_) & ((1u << width_) - 1));
  }

  void append(int code, std::vector<uint8_t>& out) const {
    size_t start = out.size();
    out.resize(start + table_[code].length);
    for (int c = code; c >= 0; c = table_[c].prefix) out[start + table_[c].length - 1] = table_[c].last;
  }

  bool decodeCode(int code, std::vector<uint8_t>& out) {
    int size = static_cast<int>(table_.size());
    if (code > size || (code == size && previous_ < 0)) return false;
    if (previous_ >= 0 && size < kTableSize) {
      uint8_t first = code < size ? table_[code].first : table_[previous_].first;
      const Entry& p = table_[previous_];
      table_.push_back({previous_, first, p.first, static_cast<uint16_t>(p.length + 1)});
    }
    append(code, out);
    previous_ = code;
    width_ = codeWidth(static_cast<int>(table_.size()), earlyChange_);
    return true;
  }

  Predictor predictor_;
  int earlyChange_;
  std::vector<Entry> table_;
  int width_ = 9;
  int previous_ = -1;
  uint32_t bits_ = 0;
  int bitCount_ = 0;
};

class LzwEncode final : public EncodeStream {
 public:
  LzwEncode(std::shared_ptr<Stream> target, const FilterParams& p)
      : EncodeStream(std::move(target), p.closeTarget), predictor_(p, true), earlyChange_(p.earlyChange) {
    table_.reserve(kTableSize);
  }

 protected:
  void encode(const uint8_t* data, size_t n, std::vector<uint8_t>& out) override {
    predicted_.clear();
    predictor_.feed(data, n, predicted_);
    encodeBytes(out);
  }
  void finish(std::vector<uint8_t>& out) override {
    predicted_.clear();
    predictor_.finish(predicted_);
    encodeBytes(out);
    if (!started_) put(kClear, out);
    if (current_ >= 0) put(current_, out);
    // The decoder has added an entry for the last code when it reads this one.
    put(kEod, out, nextCode_);
    if (bitCount_ > 0) out.push_back(static_cast<uint8_t>(bits_ << (8 - bitCount_)));
  }

 private:
  void encodeBytes(std::vector<uint8_t>& out) {
    if (!started_ && !predicted_.empty()) {
      put(kClear, out);
      started_ = true;
    }
    for (uint8_t byte : predicted_) {
      if (current_ < 0) {
        current_ = byte;
        continue;
      }
      uint32_t key = static_cast<uint32_t>(current_) << 8 | byte;
      auto found = table_.find(key);
      if (found != table_.end()) {
        current_ = found->second;
        continue;
      }
      put(current_, out);
      table_.emplace(key, nextCode_++);
      current_ = byte;
      if (nextCode_ == kTableSize) {
        put(kClear, out);
        table_.clear();
        nextCode_ = kFirstCode;
      }
    }
  }
  // The width is the one the decoder will use: it adds each entry one code after the encoder.
  void put(int code, std::vector<uint8_t>& out) { put(code, out, nextCode_ - (nextCode_ > kFirstCode ? 1 : 0)); }
  void put(int code, std::vector<uint8_t>& out, int decoderEntries) {
    int width = codeWidth(decoderEntries, earlyChange_);
    bits_ = bits_ << width | static_cast<uint32_t>(code);
    bitCount_ += width;
    while (bitCount_ >= 8) {
      bitCount_ -= 8;
      out.push_back(static_cast<uint8_t>(bits_ >> bitCount_));
    }
    bits_ &= (1u << bitCount_) - 1;
  }

  Predictor predictor_;
  int earlyChange_;
  std::vector<uint8_t> predicted_;
  std::unordered_map<uint32_t, int> table_;
  int nextCode_ = kFirstCode;
  int current_ = -1;  // the code of the string matched so far
  bool started_ = false;
  uint32_t bits_ = 0;
  int bitCount_ = 0;
};

}  // namespace

std::shared_ptr<Stream> makeLzwDecode(std::shared_ptr<Stream> source, const FilterParams& p) {
  if (p.earlyChange != 0 && p.earlyChange != 1) throwError(ErrorCode::rangecheck);
  return std::make_shared<LzwDecode>(std::move(source), p);
}

std::shared_ptr<Stream> makeLzwEncode(std::shared_ptr<Stream> target, const FilterParams& p) {
  if (p.earlyChange != 0 && p.earlyChange != 1) throwError(ErrorCode::rangecheck);
  if (!Predictor::valid(p)) throwError(ErrorCode::rangecheck);
  return std::make_shared<LzwEncode>(std::move(target), p);
}

}  // namespace sinew::interp
