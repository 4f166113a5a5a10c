// Filter streams (PLRM 3.8.4): decoders that read from another stream and encoders that write to
// one. A filter's source or target is always a Stream; strings and procedures are adapted to
// streams by the operator layer (see ProcedureSourceStream, ProcedureTargetStream and
// StringTargetStream below).
//
// Decoders produce data in chunks (DecodeStream::produce). eexecDecode takes exactly the bytes it
// decrypts from its source, so that once the encrypted part is closed the source goes on right
// after it - Type 1 fonts rely on that to read the clear text after their encrypted part.
// SubFileDecode reads ahead up to its end marker, as Ghostscript's does. FlateDecode reads its
// source in blocks and gives back what it read past the compressed data where the source can
// seek (disk files, strings); from other sources those bytes are consumed.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "interp/stream.h"

namespace sinew::interp {

// Parameters of the filter dictionary (or the operands some filters take), already checked for
// type by the operator layer.
struct FilterParams {
  // FlateDecode / LZWDecode predictors.
  int predictor = 1;
  int colors = 1;
  int bitsPerComponent = 8;
  int columns = 1;
  int earlyChange = 1;  // LZWDecode
  // SubFileDecode.
  int64_t eodCount = 0;
  std::string eodString;
  // eexecDecode.
  uint16_t eexecKey = 55665;
  // RunLengthEncode.
  int64_t recordSize = 0;
  // DCTDecode: -1 lets the JPEG's markers decide, 0 keeps the components as coded, 1 converts.
  int colorTransform = -1;
  // DCTEncode: the image is Columns x Rows samples of Colors components; QFactor scales the
  // quantization (1.0, also for 0, is libjpeg's quality 75).
  int rows = 0;
  double qFactor = 0;
  // CCITTFaxDecode (Rows is `rows` above).
  struct Ccitt {
    int k = 0;
    int columns = 1728;
    bool endOfLine = false, encodedByteAlign = false, endOfBlock = true, blackIs1 = false;
    int damagedRows = 0;
  } ccitt;
  // Closing the filter closes its source (decoders) or target (encoders) too.
  bool closeSource = false;
  bool closeTarget = false;
};

// Filters stacked on filters: a read or write recurses once per filter in the chain, so a chain
// longer than this is limitcheck (real documents stack a handful).
inline constexpr int kMaxFilterChain = 100;
// The depth a new filter on `below` would have; raises limitcheck beyond kMaxFilterChain.
int filterDepthOver(const Stream& below);

// Is `name` a filter this library makes? (false: the filter operator raises undefined)
bool isDecodeFilter(std::string_view name);
bool isEncodeFilter(std::string_view name);
// Raise rangecheck for parameters out of range, limitcheck for a chain too long.
std::shared_ptr<Stream> makeDecodeFilter(std::string_view name, std::shared_ptr<Stream> source,
                                         const FilterParams& params);
std::shared_ptr<Stream> makeEncodeFilter(std::string_view name, std::shared_ptr<Stream> target,
                                         const FilterParams& params);

// ReusableStreamDecode's stream: data read in advance, which setfileposition and resetfile
// move back into (as in Ghostscript).
std::shared_ptr<Stream> makeReusableStream(std::vector<uint8_t> data);
bool isReusableStream(const Stream& s);
// The most a ReusableStreamDecode keeps (more is limitcheck).
inline constexpr size_t kMaxReusableBytes = size_t{1} << 28;

// A data source that is a procedure: `next` runs it and stores the string it returned; false
// (or an empty string) is the end of the data.
class ProcedureSourceStream final : public Stream {
 public:
  using Next = std::function<bool(std::string&)>;
  explicit ProcedureSourceStream(Next next) : next_(std::move(next)) { name_ = "%procedure"; }
  bool canRead() const override { return !closed_; }
  int64_t bytesAvailable() override { return closed_ ? -1 : static_cast<int64_t>(chunk_.size() - used_); }

 protected:
  int readByte() override;

 private:
  Next next_;
  std::string chunk_;
  size_t used_ = 0;
  bool ended_ = false;
};

// A data target that is a procedure, with Ghostscript's protocol: the procedure is called with
// a string holding the data and `true` (or `false` when the filter is closed) and returns the
// string to fill next; so the first call, made when the first byte arrives, passes an empty
// string. `deliver` runs it and returns the length of the string it returned.
class ProcedureTargetStream final : public Stream {
 public:
  using Deliver = std::function<size_t(const std::string& data, bool more)>;
  explicit ProcedureTargetStream(Deliver deliver) : deliver_(std::move(deliver)) { name_ = "%procedure"; }
  bool write(const uint8_t* data, size_t n) override;
  bool canWrite() const override { return !closed_; }
  void flush() override;
  void close() override;

 private:
  Deliver deliver_;
  std::string pending_;
  size_t capacity_ = 0;
};

// A data target that is a string: bytes fill it from the start; writing past its end fails
// (ioerror), as in Ghostscript.
class StringTargetStream final : public Stream {
 public:
  StringTargetStream(uint8_t* data, size_t capacity) : data_(data), capacity_(capacity) { name_ = "%string"; }
  bool write(const uint8_t* data, size_t n) override;
  bool canWrite() const override { return !closed_; }
  size_t used() const { return used_; }

 private:
  uint8_t* data_;
  size_t capacity_;
  size_t used_ = 0;
};

// Encoders and decoders as plain functions over whole buffers (used by tests and by operators
// that need a one-shot conversion). Decoders return false on malformed data.
bool decodeAll(std::string_view filter, const std::vector<uint8_t>& in, std::vector<uint8_t>& out,
               const FilterParams& params = {});
std::vector<uint8_t> encodeAll(std::string_view filter, const std::vector<uint8_t>& in,
                               const FilterParams& params = {});

}  // namespace sinew::interp
