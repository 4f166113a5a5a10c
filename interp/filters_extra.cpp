// Predictors, SubFileDecode and eexecDecode.
#include <cctype>
#include <cstdlib>

#include "interp/filters_internal.h"

namespace sinew::interp {

// ---- Predictor ----------------------------------------------------------------------------------

bool Predictor::valid(const FilterParams& p) {
  bool known = p.predictor == 1 || p.predictor == 2 || (p.predictor >= 10 && p.predictor <= 15);
  bool bpc = p.bitsPerComponent == 1 || p.bitsPerComponent == 2 || p.bitsPerComponent == 4 ||
             p.bitsPerComponent == 8 || p.bitsPerComponent == 16;
  return known && bpc && p.colors >= 1 && p.colors <= 60 && p.columns >= 1 && p.columns <= (1 << 24);
}

Predictor::Predictor(const FilterParams& p)
    : predictor_(p.predictor), colors_(p.colors), bpc_(p.bitsPerComponent) {
  size_t bits = static_cast<size_t>(p.colors) * p.bitsPerComponent;
  rowBytes_ = (bits * static_cast<size_t>(p.columns) + 7) / 8;
  pixelBytes_ = std::max<size_t>(1, (bits + 7) / 8);
  if (predictor_ >= 10) {
    row_.assign(rowBytes_ + 1, 0);
    previous_.assign(rowBytes_, 0);
  } else if (predictor_ == 2) {
    row_.assign(rowBytes_, 0);
  }
}

void Predictor::feed(const uint8_t* data, size_t n, std::vector<uint8_t>& out) {
  if (predictor_ == 1) {
    out.insert(out.end(), data, data + n);
    return;
  }
  for (size_t i = 0; i < n; ++i) {
    row_[filled_++] = data[i];
    if (filled_ == row_.size()) decodeRow(out);
  }
}

void Predictor::finish(std::vector<uint8_t>& out) {
  if (predictor_ == 1 || filled_ == 0) return;
  size_t have = filled_;
  std::fill(row_.begin() + static_cast<std::ptrdiff_t>(filled_), row_.end(), 0);
  filled_ = row_.size();
  decodeRow(out);
  // Only the bytes that arrived are data.
  size_t produced = predictor_ >= 10 ? have - 1 : have;
  out.resize(out.size() - (rowBytes_ - produced));
}

void Predictor::decodeRow(std::vector<uint8_t>& out) {
  filled_ = 0;
  if (predictor_ == 2) {
    decodeTiffRow();
    out.insert(out.end(), row_.begin(), row_.end());
    return;
  }
  decodePngRow(row_[0]);
  out.insert(out.end(), row_.begin() + 1, row_.end());
  std::copy(row_.begin() + 1, row_.end(), previous_.begin());
}

void Predictor::decodeTiffRow() {
  if (bpc_ == 8) {
    for (size_t i = static_cast<size_t>(colors_); i < rowBytes_; ++i)
      row_[i] = static_cast<uint8_t>(row_[i] + row_[i - colors_]);
    return;
  }
  if (bpc_ == 16) {
    size_t step = 2 * static_cast<size_t>(colors_);
    for (size_t i = step; i + 1 < rowBytes_; i += 2) {
      unsigned v = (row_[i] << 8 | row_[i + 1]) + (row_[i - step] << 8 | row_[i + 1 - step]);
      row_[i] = static_cast<uint8_t>(v >> 8);
      row_[i + 1] = static_cast<uint8_t>(v);
    }
    return;
  }
  // 1, 2 or 4 bits: components packed in bytes, most significant first.
  size_t total = rowBytes_ * 8 / static_cast<size_t>(bpc_);
  unsigned mask = (1u << bpc_) - 1;
  auto get = [&](size_t k) {
    size_t bit = k * static_cast<size_t>(bpc_);
    return (row_[bit / 8] >> (8 - bpc_ - bit % 8)) & mask;
  };
  auto put = [&](size_t k, unsigned v) {
    size_t bit = k * static_cast<size_t>(bpc_);
    int shift = static_cast<int>(8 - bpc_ - bit % 8);
    row_[bit / 8] = static_cast<uint8_t>((row_[bit / 8] & ~(mask << shift)) | ((v & mask) << shift));
  };
  for (size_t k = static_cast<size_t>(colors_); k < total; ++k) put(k, get(k) + get(k - colors_));
}

void Predictor::decodePngRow(int type) {
  uint8_t* r = row_.data() + 1;
  const uint8_t* up = previous_.data();
  size_t bpp = pixelBytes_;
  for (size_t i = 0; i < rowBytes_; ++i) {
    int a = i >= bpp ? r[i - bpp] : 0;
    int b = up[i];
    int c = i >= bpp ? up[i - bpp] : 0;
    int add = 0;
    switch (type) {
      case 1: add = a; break;
      case 2: add = b; break;
      case 3: add = (a + b) / 2; break;
      case 4: {
        int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
        add = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
        break;
      }
      default: break;
    }
    r[i] = static_cast<uint8_t>(r[i] + add);
  }
}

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
