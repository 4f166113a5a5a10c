// CCITTFaxEncode (PLRM 3.13.3): rows of Columns pixels (1 bit each, 0 for black unless
// BlackIs1) coded as Group 3 one-dimensional (K = 0), mixed one- and two-dimensional (K > 0: every
// K-th row one-dimensional, from the first) or Group 4 (K < 0) facsimile data, as Ghostscript's
// encoder writes it: with EndOfLine an end-of-line code before each row (and, for K > 0, the tag
// bit saying how the row is coded); with EncodedByteAlign each row's end-of-line code ending on a
// byte boundary, or without them each row starting on one, and the end block starting on one;
// with EndOfBlock the return-to-control (six end-of-line codes) or, in
// Group 4, the end-of-facsimile-block pattern at the end. A last partial row is dropped.
#include "interp/errors.h"
#include "interp/filters_ccitt_tables.h"
#include "interp/filters_internal.h"

namespace sinew::interp {

namespace {

using namespace ccitt;

class CcittFaxEncode final : public EncodeStream {
 public:
  CcittFaxEncode(std::shared_ptr<Stream> target, const FilterParams& p)
      : EncodeStream(std::move(target), p.closeTarget), k_(p.ccitt.k), columns_(p.ccitt.columns),
        endOfLine_(p.ccitt.endOfLine), byteAlign_(p.ccitt.encodedByteAlign),
        endOfBlock_(p.ccitt.endOfBlock), blackIs1_(p.ccitt.blackIs1),
        rowBytes_((static_cast<size_t>(columns_) + 7) / 8) {
    reference_ = {columns_, columns_};
  }

 protected:
  void encode(const uint8_t* data, size_t n, std::vector<uint8_t>& out) override {
    for (size_t i = 0; i < n; ++i) {
      row_.push_back(data[i]);
      if (row_.size() == rowBytes_) encodeRow(out);
    }
  }

  void finish(std::vector<uint8_t>& out) override {
    if (endOfBlock_) {
      // It starts on a byte boundary, and its end-of-line codes take no fill bits.
      if (byteAlign_) alignToByte(out);
      if (k_ < 0) {
        put(kEndOfLine, out);
        put(kEndOfLine, out);
      } else {
        for (int i = 0; i < 6; ++i) {
          put(kEndOfLine, out);
          if (k_ > 0) putBits(1, 1, out);
        }
      }
    }
    if (bitCount_ > 0) out.push_back(static_cast<uint8_t>(bits_ << (8 - bitCount_)));
    bitCount_ = 0;
  }

 private:
  // ---- Bits ----
  void putBits(uint32_t bits, int length, std::vector<uint8_t>& out) {
    bits_ = bits_ << length | bits;
    bitCount_ += length;
    while (bitCount_ >= 8) {
      bitCount_ -= 8;
      out.push_back(static_cast<uint8_t>(bits_ >> bitCount_));
    }
    bits_ &= (1u << bitCount_) - 1;
  }
  void put(Code code, std::vector<uint8_t>& out) { putBits(code.bits, code.length, out); }
  void alignToByte(std::vector<uint8_t>& out) {
    if (bitCount_ > 0) putBits(0, 8 - bitCount_, out);
  }
  // Fill bits so that the end-of-line code that follows ends on a byte boundary.
  void alignBeforeEndOfLine(std::vector<uint8_t>& out) {
    if (!byteAlign_) return;
    int fill = (8 - (bitCount_ + kEndOfLine.length) % 8) % 8;
    if (fill > 0) putBits(0, fill, out);
  }

  // ---- Rows ----
  // The positions where the row's colour changes, starting white, then Columns twice.
  void readChanges() {
    coding_.clear();
    bool black = false;
    for (int x = 0; x < columns_; ++x) {
      bool bit = (row_[static_cast<size_t>(x) >> 3] >> (7 - (x & 7))) & 1;
      if ((bit == blackIs1_) != black) {
        coding_.push_back(x);
        black = !black;
      }
    }
    coding_.push_back(columns_);
    coding_.push_back(columns_);
  }

  void encodeRow(std::vector<uint8_t>& out) {
    readChanges();
    bool twoDimensional = k_ < 0 || (k_ > 0 && rowsSinceOneDimensional_ + 1 < k_);
    if (k_ > 0) rowsSinceOneDimensional_ = twoDimensional ? rowsSinceOneDimensional_ + 1 : 0;
    if (endOfLine_) {
      alignBeforeEndOfLine(out);
      put(kEndOfLine, out);
      if (k_ > 0) putBits(twoDimensional ? 0 : 1, 1, out);
    } else if (byteAlign_ && rowsDone_ > 0) {
      alignToByte(out);
    }
    if (twoDimensional) encode2D(out);
    else encode1D(out);
    reference_.swap(coding_);
    row_.clear();
    ++rowsDone_;
  }

  // A run of white or black pixels: extended make-up codes of 2560 while longer, a make-up code,
  // and a terminating code.
  void putRun(int run, bool black, std::vector<uint8_t>& out) {
    while (run > kMaxMakeUp) {
      put(kExtendedMakeUp[12], out);
      run -= kMaxMakeUp;
    }
    if (run >= 64) {
      int makeUp = run / 64;  // 1 .. 40
      put(makeUp <= 27 ? (black ? kBlackMakeUp : kWhiteMakeUp)[makeUp - 1] : kExtendedMakeUp[makeUp - 28], out);
      run %= 64;
    }
    put((black ? kBlackTerminating : kWhiteTerminating)[run], out);
  }

  void encode1D(std::vector<uint8_t>& out) {
    int position = 0;
    bool black = false;
    for (int change : coding_) {
      putRun(change - position, black, out);
      position = change;
      black = !black;
      if (position >= columns_) break;
    }
  }

  // The first change right of a0 on `changes` whose colour is opposite `black` (even entries
  // change to black), from the index `from` on.
  static size_t nextChange(const std::vector<int>& changes, int a0, bool black, size_t from) {
    size_t i = from;
    while (changes[i] <= a0 && changes[i] < changes.back()) ++i;
    if ((i & 1) != (black ? 1u : 0u)) ++i;
    return std::min(i, changes.size() - 1);
  }

  void encode2D(std::vector<uint8_t>& out) {
    int a0 = -1;
    bool black = false;
    size_t a = 0, b = 0;
    while (a0 < columns_) {
      a = nextChange(coding_, a0, black, a > 0 ? a - 1 : 0);
      b = nextChange(reference_, a0, black, b > 0 ? b - 1 : 0);
      const int a1 = coding_[a], b1 = reference_[b], b2 = reference_[std::min(b + 1, reference_.size() - 1)];
      if (b2 < a1) {
        put(kPass, out);
        a0 = b2;
      } else if (a1 - b1 >= -3 && a1 - b1 <= 3) {
        put(kVertical[a1 - b1 + 3], out);
        a0 = a1;
        black = !black;
      } else {
        const int a2 = coding_[std::min(a + 1, coding_.size() - 1)];
        const int start = a0 < 0 ? 0 : a0;
        put(kHorizontal, out);
        putRun(a1 - start, black, out);
        putRun(a2 - a1, !black, out);
        a0 = a2;
      }
    }
  }

  const int k_, columns_;
  const bool endOfLine_, byteAlign_, endOfBlock_, blackIs1_;
  const size_t rowBytes_;
  std::vector<uint8_t> row_;
  std::vector<int> reference_, coding_;
  int rowsDone_ = 0;
  int rowsSinceOneDimensional_ = 1 << 30;
  uint32_t bits_ = 0;
  int bitCount_ = 0;
};

}  // namespace

std::shared_ptr<Stream> makeCcittFaxEncode(std::shared_ptr<Stream> target, const FilterParams& p) {
  if (p.ccitt.columns < 1 || p.ccitt.columns > (1 << 20)) throwError(ErrorCode::rangecheck);
  return std::make_shared<CcittFaxEncode>(std::move(target), p);
}

}  // namespace sinew::interp
