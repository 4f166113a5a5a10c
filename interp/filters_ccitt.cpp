// CCITTFaxDecode (PLRM 3.13.3): Group 3 one-dimensional (K = 0), mixed one- and
// two-dimensional (K > 0, a tag bit before each row) and Group 4 (K < 0) facsimile data, rows
// of Columns pixels, 0 for black unless BlackIs1. End-of-line codes, fill bits before them and
// the end-of-block pattern are recognised wherever they may be. Data that ends in the middle of
// a row ends the rows (as in Ghostscript); other malformed data is an ioerror, except that with
// EndOfLine, up to DamagedRowsBeforeError damaged rows are replaced by the row
// above and decoding goes on after the next end-of-line code.
#include <array>

#include "interp/errors.h"
#include "interp/filters_ccitt_tables.h"
#include "interp/filters_internal.h"

namespace sinew::interp {

namespace {

using namespace ccitt;

constexpr int kPeekBits = 13;  // the longest run code

// What a code peeked from the data is: a run length (or mode) and how many bits it took;
// length 0 for bits that are no code.
struct Decoded {
  int16_t value = 0;
  uint8_t length = 0;
};
using RunTable = std::array<Decoded, 1 << kPeekBits>;

void addCode(RunTable& table, Code code, int value) {
  int shift = kPeekBits - code.length;
  for (int i = 0; i < (1 << shift); ++i)
    table[static_cast<size_t>(code.bits << shift | i)] = {static_cast<int16_t>(value), code.length};
}

RunTable makeRunTable(const Code* terminating, const Code* makeUp) {
  RunTable table{};
  for (int i = 0; i < 64; ++i) addCode(table, terminating[i], i);
  for (int i = 0; i < 27; ++i) addCode(table, makeUp[i], 64 * (i + 1));
  for (int i = 0; i < 13; ++i) addCode(table, kExtendedMakeUp[i], 1792 + 64 * i);
  return table;
}

// Vertical modes are kModeVertical0 + (a1 - b1), from -3 to 3.
enum Mode : int16_t { kModeVertical0 = 100, kModePass = 200, kModeHorizontal = 201 };

RunTable makeModeTable() {
  RunTable table{};
  addCode(table, kPass, kModePass);
  addCode(table, kHorizontal, kModeHorizontal);
  for (int d = -3; d <= 3; ++d) addCode(table, kVertical[d + 3], kModeVertical0 + d);
  return table;
}

// Immutable once built.
const RunTable& whiteCodes() { static const RunTable t = makeRunTable(kWhiteTerminating, kWhiteMakeUp); return t; }
const RunTable& blackCodes() { static const RunTable t = makeRunTable(kBlackTerminating, kBlackMakeUp); return t; }
const RunTable& modeCodes() { static const RunTable t = makeModeTable(); return t; }

// A row is the list of the positions where its colour changes, starting white; two entries at
// Columns end the list of a reference row.
class CcittFaxDecode final : public DecodeStream {
 public:
  CcittFaxDecode(std::shared_ptr<Stream> source, const FilterParams& p)
      : DecodeStream(std::move(source), p.closeSource), k_(p.ccitt.k), columns_(p.ccitt.columns),
        rows_(p.rows), endOfLine_(p.ccitt.endOfLine), byteAlign_(p.ccitt.encodedByteAlign),
        endOfBlock_(p.ccitt.endOfBlock), blackIs1_(p.ccitt.blackIs1), damagedAllowed_(p.ccitt.damagedRows) {
    reference_ = {columns_, columns_};
  }

 protected:
  bool produce(std::vector<uint8_t>& out) override {
    // As in Ghostscript, Rows counts only where no end-of-block pattern is expected.
    if (!endOfBlock_ && rows_ > 0 && rowsDone_ >= rows_) return false;
    bool twoDimensional = k_ < 0;
    switch (startRow(twoDimensional)) {
      case RowStart::End: return false;
      case RowStart::Bad: return fail();
      case RowStart::Row: break;
    }
    coding_.clear();
    bool ok = twoDimensional ? decode2D() : decode1D();
    if (!ok) {
      if (atEnd_) return false;  // the data ended: a partial last row is dropped, as by gs
      if (!endOfLine_ || k_ < 0 || damaged_ >= damagedAllowed_) return fail();
      ++damaged_;
      coding_.assign(reference_.begin(), reference_.end() - 2);
      skipToEndOfLine();
    }
    emitRow(out);
    coding_.push_back(columns_);
    coding_.push_back(columns_);
    reference_.swap(coding_);
    ++rowsDone_;
    // Group 4's end-of-block pattern is taken with the row before it, as Ghostscript does: a
    // program reading its image from the current file goes on after it.
    if (k_ < 0 && endOfBlock_ && peek(12) == kEndOfLine.bits && peek(24) == (kEndOfLine.bits << 12 | kEndOfLine.bits)) {
      skip(24);
      return false;
    }
    return true;
  }

 private:
  enum class RowStart { Row, End, Bad };

  // ---- Bits ----
  uint32_t peek(int n) {
    while (bitCount_ < n) {
      int c = source_->read();
      if (c < 0) {
        atEnd_ = true;
        c = 0;
        ++padBytes_;
      }
      bits_ = bits_ << 8 | static_cast<uint32_t>(c);
      bitCount_ += 8;
    }
    return (bits_ >> (bitCount_ - n)) & ((1u << n) - 1);
  }
  void skip(int n) { bitCount_ -= n; }
  // Were all the bits used so far real data (not the zeros that stand for the end)?
  bool inData() const { return padBytes_ == 0 || bitCount_ >= 8 * padBytes_; }
  void alignToByte() { bitCount_ -= bitCount_ % 8; }

  // Fill bits (zeros) and an end-of-line code, if there: true for the code.
  bool takeEndOfLine() {
    while (peek(12) == 0) {
      if (!inData() || atEnd_) return false;
      skip(1);
    }
    if (peek(12) != kEndOfLine.bits) return false;
    skip(12);
    return true;
  }

  void skipToEndOfLine() {
    while (!atEnd_ && peek(12) != kEndOfLine.bits) skip(1);
    if (!atEnd_) skip(12);
  }

  // Reads what comes before a row: alignment and end-of-line codes. Two end-of-line codes in a
  // row (or one in Group 4 data without EndOfLine, where no row starts with one) end the block. With K > 0, a tag bit after an end-of-line code
  // says whether the row is one- or two-dimensional; without end-of-line codes, as Ghostscript,
  // every K-th row is one-dimensional, from the first.
  RowStart startRow(bool& twoDimensional) {
    // With end-of-line codes the alignment is in their fill bits, which takeEndOfLine skips.
    if (byteAlign_ && !endOfLine_ && rowsDone_ > 0) alignToByte();
    int lines = 0;
    bool tagged = false;
    while (takeEndOfLine()) {
      tagged = true;
      if (endOfBlock_ && ((k_ < 0 && !endOfLine_) || ++lines >= 2)) return RowStart::End;
      if (k_ > 0 && (peek(13) & 0xFFF) == kEndOfLine.bits) skip(1);  // a tag bit before the next EOL
    }
    if (atEnd_ && !inData()) return RowStart::End;
    if (k_ > 0) {
      if (tagged) {
        twoDimensional = peek(1) == 0;
        skip(1);
      } else {
        twoDimensional = sinceOneDimensional_ + 1 < k_;
      }
      sinceOneDimensional_ = twoDimensional ? sinceOneDimensional_ + 1 : 0;
    }
    return RowStart::Row;
  }

  // A run of white or black pixels: make-up codes and a terminating code; -1 if malformed.
  int readRun(bool black) {
    const RunTable& table = black ? blackCodes() : whiteCodes();
    int run = 0;
    for (;;) {
      Decoded d = table[peek(kPeekBits)];
      if (d.length == 0 || !inData()) return -1;
      skip(d.length);
      run += d.value;
      if (run > columns_ + kMaxMakeUp) return -1;
      if (d.value < 64) return run;
    }
  }

  bool decode1D() {
    int position = 0;
    bool black = false;
    while (position < columns_) {
      int run = readRun(black);
      if (run < 0 || position + run > columns_) return false;
      position += run;
      coding_.push_back(position);
      black = !black;
    }
    coding_.pop_back();  // the end of the last run is the end of the row
    return true;
  }

  // The reference row's entry i, its end beyond the list.
  int referenceAt(size_t i) const { return i < reference_.size() ? reference_[i] : columns_; }

  bool decode2D() {
    int a0 = -1;
    bool black = false;
    size_t first = 0;  // the first change on the reference row right of a0 (a0 only grows)
    while (a0 < columns_) {
      while (first + 1 < reference_.size() && reference_[first] <= a0) ++first;
      // b1 is a change to the colour opposite a0's: even entries change to black.
      size_t b = first + ((first & 1) != (black ? 1u : 0u) ? 1 : 0);
      const int b1 = referenceAt(b), b2 = referenceAt(b + 1);
      Decoded d = modeCodes()[peek(kPeekBits)];
      if (d.length == 0 || !inData()) return false;
      skip(d.length);
      if (d.value == kModePass) {
        a0 = b2;
      } else if (d.value == kModeHorizontal) {
        int start = a0 < 0 ? 0 : a0;
        int first = readRun(black), second = first < 0 ? -1 : readRun(!black);
        if (second < 0 || start + first + second > columns_) return false;
        coding_.push_back(start + first);
        coding_.push_back(start + first + second);
        a0 = start + first + second;
      } else {
        int a1 = b1 + (d.value - kModeVertical0);
        if (a1 < (a0 < 0 ? 0 : a0) || a1 > columns_) return false;
        coding_.push_back(a1);
        a0 = a1;
        black = !black;
      }
    }
    // Changes at the right edge are no changes.
    while (!coding_.empty() && coding_.back() >= columns_) coding_.pop_back();
    return true;
  }

  void emitRow(std::vector<uint8_t>& out) {
    const size_t start = out.size();
    const uint8_t white = blackIs1_ ? 0x00 : 0xFF;
    out.resize(start + (static_cast<size_t>(columns_) + 7) / 8, white);
    uint8_t* row = out.data() + start;
    for (size_t i = 0; i < coding_.size(); i += 2) {
      int end = i + 1 < coding_.size() ? coding_[i + 1] : columns_;
      for (int x = coding_[i]; x < end; ++x) row[x >> 3] ^= static_cast<uint8_t>(0x80 >> (x & 7));
    }
  }

  const int k_, columns_, rows_;
  const bool endOfLine_, byteAlign_, endOfBlock_, blackIs1_;
  const int damagedAllowed_;
  std::vector<int> reference_, coding_;
  int rowsDone_ = 0, damaged_ = 0;
  int sinceOneDimensional_ = 1 << 30;  // rows since the last one-dimensional one
  uint64_t bits_ = 0;
  int bitCount_ = 0;
  int padBytes_ = 0;
  bool atEnd_ = false;
};

}  // namespace

std::shared_ptr<Stream> makeCcittFaxDecode(std::shared_ptr<Stream> source, const FilterParams& p) {
  if (p.ccitt.columns < 1 || p.ccitt.columns > (1 << 20) || p.rows < 0 || p.ccitt.damagedRows < 0)
    throwError(ErrorCode::rangecheck);
  return std::make_shared<CcittFaxDecode>(std::move(source), p);
}

}  // namespace sinew::interp
