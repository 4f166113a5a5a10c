#include "interp/filters.h"

#include <algorithm>
#include <zlib.h>

#include "interp/errors.h"
#include "interp/filters_internal.h"

namespace sinew::interp {

namespace {

int hexDigit(int c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool isWhite(int c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == 0; }

// <hex digits> with white space anywhere; '>' ends the data, an odd last digit is followed by 0.
class AsciiHexDecode final : public DecodeStream {
 public:
  using DecodeStream::DecodeStream;

 protected:
  bool produce(std::vector<uint8_t>& out) override {
    int high = -1;
    for (;;) {
      int c = source_->read();
      if (c < 0 || c == '>') {
        if (high >= 0) out.push_back(static_cast<uint8_t>(high << 4));
        return false;
      }
      if (isWhite(c)) continue;
      int d = hexDigit(c);
      if (d < 0) return fail();
      if (high < 0) {
        high = d;
      } else {
        out.push_back(static_cast<uint8_t>(high << 4 | d));
        high = -1;
        if (out.size() >= kChunk) return true;
      }
    }
  }
};

// Base-85 groups of five characters ('!'..'u'), 'z' for four zero bytes, '~>' at the end.
class Ascii85Decode final : public DecodeStream {
 public:
  using DecodeStream::DecodeStream;

 protected:
  bool produce(std::vector<uint8_t>& out) override {
    uint32_t digits[5];
    int n = 0;
    for (;;) {
      int c = source_->read();
      if (isWhite(c)) continue;
      if (c < 0 || c == '~') {
        if (c == '~') {
          int d;
          do d = source_->read(); while (isWhite(d));
          if (d != '>') return fail();
        }
        if (n == 1) return fail();
        if (n > 1) {
          for (int i = n; i < 5; ++i) digits[i] = 84;
          if (!emitGroup(digits, n - 1, out)) return fail();
        }
        return false;
      }
      if (c == 'z' && n == 0) {
        out.insert(out.end(), 4, 0);
      } else if (c >= '!' && c <= 'u') {
        digits[n++] = static_cast<uint32_t>(c - '!');
        if (n == 5) {
          if (!emitGroup(digits, 4, out)) return fail();
          n = 0;
        }
      } else {
        return fail();
      }
      if (n == 0 && out.size() >= kChunk) return true;
    }
  }

 private:
  static bool emitGroup(const uint32_t* d, int bytes, std::vector<uint8_t>& out) {
    uint64_t v = 0;
    for (int i = 0; i < 5; ++i) v = v * 85 + d[i];
    if (v > 0xFFFFFFFFu) return false;
    for (int i = 0; i < bytes; ++i) out.push_back(static_cast<uint8_t>(v >> (24 - 8 * i)));
    return true;
  }
};

// length byte n: 0-127 copy n+1 bytes, 129-255 repeat the next byte 257-n times, 128 ends.
class RunLengthDecode final : public DecodeStream {
 public:
  using DecodeStream::DecodeStream;

 protected:
  bool produce(std::vector<uint8_t>& out) override {
    while (out.size() < kChunk) {
      int n = source_->read();
      if (n < 0 || n == 128) return false;
      if (n < 128) {
        for (int i = 0; i <= n; ++i) {
          int c = source_->read();
          if (c < 0) return false;
          out.push_back(static_cast<uint8_t>(c));
        }
      } else {
        int c = source_->read();
        if (c < 0) return false;
        out.insert(out.end(), static_cast<size_t>(257 - n), static_cast<uint8_t>(c));
      }
    }
    return true;
  }
};

class FlateDecode final : public DecodeStream {
 public:
  FlateDecode(std::shared_ptr<Stream> source, bool closeSource, const FilterParams& p)
      : DecodeStream(std::move(source), closeSource), predictor_(p) {
    zs_.zalloc = Z_NULL;
    zs_.zfree = Z_NULL;
    zs_.opaque = Z_NULL;
    zs_.next_in = Z_NULL;
    zs_.avail_in = 0;
    if (inflateInit(&zs_) != Z_OK) failed_ = true;
  }
  ~FlateDecode() override { inflateEnd(&zs_); }

 protected:
  bool produce(std::vector<uint8_t>& out) override {
    if (failed_) return false;
    uint8_t buf[kChunk];
    for (;;) {
      if (zs_.avail_in == 0) {
        size_t n = 0;
        for (int c; n < sizeof input_ && (c = source_->read()) >= 0;) input_[n++] = static_cast<uint8_t>(c);
        if (n == 0) return predictor_.finish(out), false;  // truncated data: what was decoded stands
        zs_.next_in = input_;
        zs_.avail_in = static_cast<uInt>(n);
      }
      zs_.next_out = buf;
      zs_.avail_out = sizeof buf;
      int rc = inflate(&zs_, Z_NO_FLUSH);
      size_t got = sizeof buf - zs_.avail_out;
      predictor_.feed(buf, got, out);
      if (rc == Z_STREAM_END) {
        // Give back what was read past the compressed data, where the source can seek (a disk
        // file or a string): the program may go on reading it.
        if (zs_.avail_in > 0) source_->seek(source_->position() - zs_.avail_in);
        predictor_.finish(out);
        return false;
      }
      if (rc != Z_OK && rc != Z_BUF_ERROR) return fail();
      if (!out.empty()) return true;
    }
  }

 private:
  z_stream zs_{};
  uint8_t input_[kChunk];
  Predictor predictor_;
};

}  // namespace

// ---- Decoder base ---------------------------------------------------------------------------

int DecodeStream::readByte() {
  while (next_ >= buffer_.size()) {
    if (ended_ || closed_) return -1;
    buffer_.clear();
    next_ = 0;
    if (!produce(buffer_)) ended_ = true;
  }
  return buffer_[next_++];
}

void DecodeStream::close() {
  if (closed_) return;
  closed_ = true;
  if (closeSource_) source_->close();
}

// ---- Procedure and string adapters ------------------------------------------------------------

int ProcedureSourceStream::readByte() {
  while (used_ >= chunk_.size()) {
    if (ended_ || closed_) return -1;
    chunk_.clear();
    used_ = 0;
    if (!next_(chunk_) || chunk_.empty()) ended_ = true;
  }
  return static_cast<uint8_t>(chunk_[used_++]);
}

bool ProcedureTargetStream::write(const uint8_t* data, size_t n) {
  if (closed_ || failed_) return false;
  for (size_t i = 0; i < n; ++i) {
    if (pending_.size() >= capacity_) {
      capacity_ = deliver_(pending_, true);
      pending_.clear();
      if (capacity_ == 0) {  // a procedure that gives no room would never let the data out
        failed_ = true;
        return false;
      }
    }
    pending_ += static_cast<char>(data[i]);
  }
  return true;
}

void ProcedureTargetStream::flush() {
  if (closed_ || pending_.empty()) return;
  capacity_ = deliver_(pending_, true);
  pending_.clear();
}

void ProcedureTargetStream::close() {
  if (closed_) return;
  closed_ = true;
  deliver_(pending_, false);
  pending_.clear();
}

bool StringTargetStream::write(const uint8_t* data, size_t n) {
  if (closed_) return false;
  size_t room = capacity_ - used_;
  std::copy_n(data, std::min(n, room), data_ + used_);
  used_ += std::min(n, room);
  if (n > room) failed_ = true;
  return n <= room;
}

// ---- Factories ----------------------------------------------------------------------------------

bool isDecodeFilter(std::string_view name) {
  return name == "ASCIIHexDecode" || name == "ASCII85Decode" || name == "RunLengthDecode" ||
         name == "FlateDecode" || name == "LZWDecode" || name == "SubFileDecode" || name == "eexecDecode" ||
         name == "DCTDecode" || name == "CCITTFaxDecode";
}

int filterDepthOver(const Stream& below) {
  if (below.filterDepth >= kMaxFilterChain) throwError(ErrorCode::limitcheck);
  return below.filterDepth + 1;
}

std::shared_ptr<Stream> makeDecodeFilter(std::string_view name, std::shared_ptr<Stream> source,
                                         const FilterParams& p) {
  const int depth = filterDepthOver(*source);
  bool cs = p.closeSource;
  if ((name == "FlateDecode" || name == "LZWDecode") && !Predictor::valid(p)) throwError(ErrorCode::rangecheck);
  std::shared_ptr<Stream> s;
  if (name == "ASCIIHexDecode") s = std::make_shared<AsciiHexDecode>(std::move(source), cs);
  else if (name == "ASCII85Decode") s = std::make_shared<Ascii85Decode>(std::move(source), cs);
  else if (name == "RunLengthDecode") s = std::make_shared<RunLengthDecode>(std::move(source), cs);
  else if (name == "FlateDecode") s = std::make_shared<FlateDecode>(std::move(source), cs, p);
  else if (name == "LZWDecode") s = makeLzwDecode(std::move(source), p);
  else if (name == "SubFileDecode") s = makeSubFileDecode(std::move(source), p);
  else if (name == "eexecDecode") s = makeEexecDecode(std::move(source), p);
  else if (name == "DCTDecode") s = makeDctDecode(std::move(source), p);
  else if (name == "CCITTFaxDecode") s = makeCcittFaxDecode(std::move(source), p);
  if (s) s->filterDepth = depth;
  return s;
}

namespace {
constexpr const char* kReusableName = "%reusable";
}

std::shared_ptr<Stream> makeReusableStream(std::vector<uint8_t> data) {
  return std::make_shared<MemoryStream>(std::move(data), kReusableName);
}

bool isReusableStream(const Stream& s) { return s.name() == kReusableName; }

bool decodeAll(std::string_view filter, const std::vector<uint8_t>& in, std::vector<uint8_t>& out,
               const FilterParams& params) {
  auto s = makeDecodeFilter(filter, std::make_shared<MemoryStream>(in), params);
  if (!s) return false;
  out.clear();
  for (int c; (c = s->read()) >= 0;) out.push_back(static_cast<uint8_t>(c));
  return !s->failed();
}

}  // namespace sinew::interp
