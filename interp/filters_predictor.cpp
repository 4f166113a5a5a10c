// The TIFF and PNG predictors of FlateDecode/LZWDecode and FlateEncode/LZWEncode. Their output
// matches Ghostscript 10's: padding bits pass unchanged, and Predictor 15 (PNG "optimum")
// encodes every row with the Sub predictor as Ghostscript's encoder does.
#include <algorithm>
#include <cstdlib>

#include "interp/filters_internal.h"

namespace sinew::interp {

bool Predictor::valid(const FilterParams& p) {
  bool known = p.predictor == 1 || p.predictor == 2 || (p.predictor >= 10 && p.predictor <= 15);
  bool bpc = p.bitsPerComponent == 1 || p.bitsPerComponent == 2 || p.bitsPerComponent == 4 ||
             p.bitsPerComponent == 8 || p.bitsPerComponent == 16;
  return known && bpc && p.colors >= 1 && p.colors <= 60 && p.columns >= 1 && p.columns <= (1 << 24);
}

Predictor::Predictor(const FilterParams& p, bool encode)
    : encode_(encode), predictor_(p.predictor), colors_(p.colors), bpc_(p.bitsPerComponent) {
  components_ = static_cast<size_t>(p.colors) * static_cast<size_t>(p.columns);
  size_t bits = static_cast<size_t>(p.colors) * p.bitsPerComponent;
  rowBytes_ = (bits * static_cast<size_t>(p.columns) + 7) / 8;
  pixelBytes_ = std::max<size_t>(1, (bits + 7) / 8);
  if (predictor_ >= 10) {
    row_.assign(encode_ ? rowBytes_ : rowBytes_ + 1, 0);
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
    if (filled_ == row_.size()) processRow(out);
  }
}

void Predictor::finish(std::vector<uint8_t>& out) {
  if (predictor_ == 1 || filled_ == 0) return;
  size_t have = filled_;
  std::fill(row_.begin() + static_cast<std::ptrdiff_t>(filled_), row_.end(), 0);
  filled_ = row_.size();
  size_t before = out.size();
  // A TIFF predictor predicts the components that arrived whole; half of a 16-bit one is
  // dropped (Ghostscript's results for partial rows vary with its buffering).
  const size_t whole = predictor_ == 2 ? have * 8 / static_cast<size_t>(bpc_) : components_;
  const size_t all = components_;
  components_ = std::min(all, whole);
  processRow(out);
  components_ = all;
  // Only as many bytes as arrived are data (a PNG encoder adds the tag, a decoder drops it).
  size_t produced = predictor_ >= 10 ? (encode_ ? have + 1 : have - 1) : bpc_ == 16 ? have & ~size_t{1} : have;
  out.resize(before + produced);
}

void Predictor::processRow(std::vector<uint8_t>& out) {
  filled_ = 0;
  if (predictor_ == 2) {
    tiffRow(row_.data());
    out.insert(out.end(), row_.begin(), row_.end());
    return;
  }
  if (encode_) {
    int type = predictor_ == 15 ? 1 : predictor_ - 10;
    std::vector<uint8_t> raw = row_;
    pngEncodeRow(type);
    out.push_back(static_cast<uint8_t>(type));
    out.insert(out.end(), row_.begin(), row_.end());
    previous_ = std::move(raw);
    return;
  }
  pngDecodeRow(row_[0]);
  out.insert(out.end(), row_.begin() + 1, row_.end());
  std::copy(row_.begin() + 1, row_.end(), previous_.begin());
}

// Each component less (encoding) or plus (decoding) the same component of the pixel before.
// Encoding runs right to left so that every difference is taken from original samples.
void Predictor::tiffRow(uint8_t* row) {
  const size_t c = static_cast<size_t>(colors_), n = components_;
  if (bpc_ == 8) {
    if (encode_) for (size_t i = n; i-- > c;) row[i] = static_cast<uint8_t>(row[i] - row[i - c]);
    else for (size_t i = c; i < n; ++i) row[i] = static_cast<uint8_t>(row[i] + row[i - c]);
    return;
  }
  const unsigned mask = bpc_ == 16 ? 0xFFFF : (1u << bpc_) - 1;
  auto get = [&](size_t k) -> unsigned {
    if (bpc_ == 16) return static_cast<unsigned>(row[2 * k] << 8 | row[2 * k + 1]);
    size_t bit = k * static_cast<size_t>(bpc_);
    return (row[bit / 8] >> (8 - bpc_ - bit % 8)) & mask;
  };
  auto put = [&](size_t k, unsigned v) {
    v &= mask;
    if (bpc_ == 16) {
      row[2 * k] = static_cast<uint8_t>(v >> 8);
      row[2 * k + 1] = static_cast<uint8_t>(v);
      return;
    }
    size_t bit = k * static_cast<size_t>(bpc_);
    int shift = static_cast<int>(8 - bpc_ - bit % 8);
    row[bit / 8] = static_cast<uint8_t>((row[bit / 8] & ~(mask << shift)) | (v << shift));
  };
  if (encode_) for (size_t k = n; k-- > c;) put(k, get(k) - get(k - c));
  else for (size_t k = c; k < n; ++k) put(k, get(k) + get(k - c));
}

namespace {

// PNG's prediction of a byte from the one to its left (a), above (b) and above-left (c).
int pngPrediction(int type, int a, int b, int c) {
  switch (type) {
    case 1: return a;
    case 2: return b;
    case 3: return (a + b) / 2;
    case 4: {
      int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
      return (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
    }
    default: return 0;
  }
}

}  // namespace

void Predictor::pngDecodeRow(int type) {
  uint8_t* r = row_.data() + 1;
  const uint8_t* up = previous_.data();
  const size_t bpp = pixelBytes_;
  for (size_t i = 0; i < rowBytes_; ++i) {
    int a = i >= bpp ? r[i - bpp] : 0, c = i >= bpp ? up[i - bpp] : 0;
    r[i] = static_cast<uint8_t>(r[i] + pngPrediction(type, a, up[i], c));
  }
}

// Right to left, so that the bytes to the left are still the original ones.
void Predictor::pngEncodeRow(int type) {
  uint8_t* r = row_.data();
  const uint8_t* up = previous_.data();
  const size_t bpp = pixelBytes_;
  for (size_t i = rowBytes_; i-- > 0;) {
    int a = i >= bpp ? r[i - bpp] : 0, c = i >= bpp ? up[i - bpp] : 0;
    r[i] = static_cast<uint8_t>(r[i] - pngPrediction(type, a, up[i], c));
  }
}

}  // namespace sinew::interp
