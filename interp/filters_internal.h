// The pieces the filter implementations share: the decoder and encoder bases and the
// FlateDecode/LZWDecode predictors.
#pragma once

#include <memory>
#include <vector>

#include "interp/filters.h"

namespace sinew::interp {

// A decoder: produce() appends the next decoded bytes and returns false once the data has ended
// (after appending the last bytes, if any). Malformed data: fail().
class DecodeStream : public Stream {
 public:
  DecodeStream(std::shared_ptr<Stream> source, bool closeSource)
      : source_(std::move(source)), closeSource_(closeSource) { name_ = "%filter"; }
  bool canRead() const override { return !closed_; }
  int64_t bytesAvailable() override {
    return closed_ ? -1 : static_cast<int64_t>(buffer_.size() - next_);
  }
  void close() override;

 protected:
  static constexpr size_t kChunk = 512;
  int readByte() override;
  virtual bool produce(std::vector<uint8_t>& out) = 0;
  bool fail() {
    failed_ = true;
    return false;
  }
  std::shared_ptr<Stream> source_;

 private:
  bool closeSource_;
  std::vector<uint8_t> buffer_;
  size_t next_ = 0;
  bool ended_ = false;
};

// An encoder: encode() turns input into output bytes, finish() writes what the end of the data
// needs (a partial group, the EOD marker). Output goes to the target as it accumulates.
class EncodeStream : public Stream {
 public:
  EncodeStream(std::shared_ptr<Stream> target, bool closeTarget)
      : target_(std::move(target)), closeTarget_(closeTarget) { name_ = "%filter"; }
  bool canWrite() const override { return !closed_; }
  bool write(const uint8_t* data, size_t n) override;
  void flush() override;
  void close() override;

 protected:
  virtual void encode(const uint8_t* data, size_t n, std::vector<uint8_t>& out) = 0;
  virtual void finish(std::vector<uint8_t>& out) {}

 private:
  bool deliver();
  std::shared_ptr<Stream> target_;
  bool closeTarget_;
  std::vector<uint8_t> out_;
};

// A TIFF (2) or PNG (10-15) predictor, row by row: a decoder's undoes it, an encoder's applies
// it (predictor 1 passes bytes through). Rows are Columns samples of Colors components of
// BitsPerComponent bits; as in Ghostscript, the bits that pad a row to a byte are left as they
// are, and a last partial row is processed as far as it goes.
class Predictor {
 public:
  Predictor(const FilterParams& p, bool encode = false);
  static bool valid(const FilterParams& p);
  void feed(const uint8_t* data, size_t n, std::vector<uint8_t>& out);
  void finish(std::vector<uint8_t>& out);

 private:
  void processRow(std::vector<uint8_t>& out);
  void tiffRow(uint8_t* row);
  void pngDecodeRow(int type);
  void pngEncodeRow(int type);

  bool encode_;
  int predictor_, colors_, bpc_;
  size_t components_;            // samples x colours in a row
  size_t rowBytes_, pixelBytes_;
  std::vector<uint8_t> row_;     // a decoder's PNG rows start with the row's predictor tag
  std::vector<uint8_t> previous_;
  size_t filled_ = 0;
};

std::shared_ptr<Stream> makeSubFileDecode(std::shared_ptr<Stream> source, const FilterParams& p);
std::shared_ptr<Stream> makeEexecDecode(std::shared_ptr<Stream> source, const FilterParams& p);
std::shared_ptr<Stream> makeDctDecode(std::shared_ptr<Stream> source, const FilterParams& p);
std::shared_ptr<Stream> makeDctEncode(std::shared_ptr<Stream> target, const FilterParams& p);
std::shared_ptr<Stream> makeLzwDecode(std::shared_ptr<Stream> source, const FilterParams& p);
std::shared_ptr<Stream> makeLzwEncode(std::shared_ptr<Stream> target, const FilterParams& p);
std::shared_ptr<Stream> makeCcittFaxDecode(std::shared_ptr<Stream> source, const FilterParams& p);
std::shared_ptr<Stream> makeCcittFaxEncode(std::shared_ptr<Stream> target, const FilterParams& p);

}  // namespace sinew::interp
