// Encoding filters. Their output matches Ghostscript 10 byte for byte: ASCIIHexEncode writes
// upper-case digits in lines of 64, ASCII85Encode lines of 75, RunLengthEncode encodes a pair
// as a run only where no literal is pending.
#include <zlib.h>

#include "interp/errors.h"
#include "interp/filters_internal.h"

namespace sinew::interp {

namespace {

class NullEncode final : public EncodeStream {
 public:
  using EncodeStream::EncodeStream;

 protected:
  void encode(const uint8_t* data, size_t n, std::vector<uint8_t>& out) override {
    out.insert(out.end(), data, data + n);
  }
};

class AsciiHexEncode final : public EncodeStream {
 public:
  using EncodeStream::EncodeStream;

 protected:
  void encode(const uint8_t* data, size_t n, std::vector<uint8_t>& out) override {
    static const char digits[] = "0123456789ABCDEF";
    for (size_t i = 0; i < n; ++i) {
      for (int d : {data[i] >> 4, data[i] & 15}) {
        if (column_ == 64) {
          out.push_back('\n');
          column_ = 0;
        }
        out.push_back(static_cast<uint8_t>(digits[d]));
        ++column_;
      }
    }
  }
  void finish(std::vector<uint8_t>& out) override { out.push_back('>'); }

 private:
  int column_ = 0;
};

class Ascii85Encode final : public EncodeStream {
 public:
  using EncodeStream::EncodeStream;

 protected:
  void encode(const uint8_t* data, size_t n, std::vector<uint8_t>& out) override {
    for (size_t i = 0; i < n; ++i) {
      group_[filled_++] = data[i];
      if (filled_ == 4) {
        emitGroup(4, out);
        filled_ = 0;
      }
    }
  }
  void finish(std::vector<uint8_t>& out) override {
    if (filled_ > 0) {
      for (int i = filled_; i < 4; ++i) group_[i] = 0;
      emitGroup(filled_, out);
    }
    out.push_back('~');
    out.push_back('>');
  }

 private:
  void put(char c, std::vector<uint8_t>& out) {
    if (column_ == 75) {
      out.push_back('\n');
      column_ = 0;
    }
    out.push_back(static_cast<uint8_t>(c));
    ++column_;
  }
  void emitGroup(int bytes, std::vector<uint8_t>& out) {
    uint32_t v = static_cast<uint32_t>(group_[0]) << 24 | group_[1] << 16 | group_[2] << 8 | group_[3];
    if (v == 0 && bytes == 4) {
      put('z', out);
      return;
    }
    char chars[5];
    for (int i = 4; i >= 0; --i) {
      chars[i] = static_cast<char>('!' + v % 85);
      v /= 85;
    }
    for (int i = 0; i <= bytes; ++i) put(chars[i], out);
  }
  uint8_t group_[4] = {};
  int filled_ = 0;
  int column_ = 0;
};

// Keeps the data of the current record (all of it when RecordSize is 0) and encodes it whole.
class RunLengthEncode final : public EncodeStream {
 public:
  RunLengthEncode(std::shared_ptr<Stream> target, bool closeTarget, int64_t recordSize)
      : EncodeStream(std::move(target), closeTarget), recordSize_(static_cast<size_t>(recordSize)) {}

 protected:
  void encode(const uint8_t* data, size_t n, std::vector<uint8_t>& out) override {
    for (size_t i = 0; i < n; ++i) {
      record_.push_back(data[i]);
      if (recordSize_ && record_.size() == recordSize_) encodeRecord(out);
    }
  }
  void finish(std::vector<uint8_t>& out) override {
    encodeRecord(out);
    out.push_back(128);
  }

 private:
  static size_t runLength(const std::vector<uint8_t>& d, size_t i) {
    size_t n = 1;
    while (i + n < d.size() && n < 128 && d[i + n] == d[i]) ++n;
    return n;
  }
  void encodeRecord(std::vector<uint8_t>& out) {
    const auto& d = record_;
    size_t i = 0;
    while (i < d.size()) {
      size_t run = runLength(d, i);
      if (run >= 2) {
        out.push_back(static_cast<uint8_t>(257 - run));
        out.push_back(d[i]);
        i += run;
        continue;
      }
      size_t start = i;
      while (i < d.size() && i - start < 128 && runLength(d, i) < 3) ++i;
      out.push_back(static_cast<uint8_t>(i - start - 1));
      out.insert(out.end(), d.begin() + static_cast<std::ptrdiff_t>(start), d.begin() + static_cast<std::ptrdiff_t>(i));
    }
    record_.clear();
  }
  size_t recordSize_;
  std::vector<uint8_t> record_;
};

class FlateEncode final : public EncodeStream {
 public:
  FlateEncode(std::shared_ptr<Stream> target, const FilterParams& p)
      : EncodeStream(std::move(target), p.closeTarget), predictor_(p, true) {
    if (deflateInit(&zs_, Z_DEFAULT_COMPRESSION) != Z_OK) failed_ = true;
  }
  ~FlateEncode() override { deflateEnd(&zs_); }

 protected:
  void encode(const uint8_t* data, size_t n, std::vector<uint8_t>& out) override {
    predicted_.clear();
    predictor_.feed(data, n, predicted_);
    run(predicted_.data(), predicted_.size(), Z_NO_FLUSH, out);
  }
  void finish(std::vector<uint8_t>& out) override {
    predicted_.clear();
    predictor_.finish(predicted_);
    run(predicted_.data(), predicted_.size(), Z_FINISH, out);
  }

 private:
  void run(const uint8_t* data, size_t n, int mode, std::vector<uint8_t>& out) {
    if (failed_) return;
    zs_.next_in = const_cast<Bytef*>(data);
    zs_.avail_in = static_cast<uInt>(n);
    uint8_t buf[4096];
    int rc;
    do {
      zs_.next_out = buf;
      zs_.avail_out = sizeof buf;
      rc = deflate(&zs_, mode);
      out.insert(out.end(), buf, buf + (sizeof buf - zs_.avail_out));
    } while (rc == Z_OK && (zs_.avail_in > 0 || zs_.avail_out == 0 || mode == Z_FINISH));
  }
  z_stream zs_{};
  Predictor predictor_;
  std::vector<uint8_t> predicted_;
};

}  // namespace

bool EncodeStream::deliver() {
  if (out_.empty()) return true;
  bool ok = target_->write(out_.data(), out_.size());
  out_.clear();
  if (!ok) failed_ = true;
  return ok;
}

bool EncodeStream::write(const uint8_t* data, size_t n) {
  if (closed_ || failed_) return false;
  encode(data, n, out_);
  return out_.size() < 4096 || deliver();
}

void EncodeStream::flush() {
  if (closed_) return;
  deliver();
  target_->flush();
}

void EncodeStream::close() {
  if (closed_) return;
  finish(out_);
  closed_ = true;
  deliver();
  if (closeTarget_) target_->close();
  else target_->flush();
}

bool isEncodeFilter(std::string_view name) {
  return name == "NullEncode" || name == "ASCIIHexEncode" || name == "ASCII85Encode" ||
         name == "RunLengthEncode" || name == "FlateEncode" || name == "LZWEncode" || name == "DCTEncode" ||
         name == "CCITTFaxEncode";
}

std::shared_ptr<Stream> makeEncodeFilter(std::string_view name, std::shared_ptr<Stream> target,
                                         const FilterParams& p) {
  const int depth = filterDepthOver(*target);
  bool ct = p.closeTarget;
  std::shared_ptr<Stream> s;
  if (name == "NullEncode") s = std::make_shared<NullEncode>(std::move(target), ct);
  else if (name == "ASCIIHexEncode") s = std::make_shared<AsciiHexEncode>(std::move(target), ct);
  else if (name == "ASCII85Encode") s = std::make_shared<Ascii85Encode>(std::move(target), ct);
  else if (name == "RunLengthEncode") {
    if (p.recordSize < 0) throwError(ErrorCode::rangecheck);
    s = std::make_shared<RunLengthEncode>(std::move(target), ct, p.recordSize);
  } else if (name == "FlateEncode") {
    if (!Predictor::valid(p)) throwError(ErrorCode::rangecheck);
    s = std::make_shared<FlateEncode>(std::move(target), p);
  } else if (name == "LZWEncode") s = makeLzwEncode(std::move(target), p);
  else if (name == "DCTEncode") s = makeDctEncode(std::move(target), p);
  else if (name == "CCITTFaxEncode") s = makeCcittFaxEncode(std::move(target), p);
  if (s) s->filterDepth = depth;
  return s;
}

namespace {

class VectorTarget final : public Stream {
 public:
  explicit VectorTarget(std::vector<uint8_t>& out) : out_(out) {}
  bool write(const uint8_t* data, size_t n) override {
    out_.insert(out_.end(), data, data + n);
    return true;
  }
  bool canWrite() const override { return true; }

 private:
  std::vector<uint8_t>& out_;
};

}  // namespace

std::vector<uint8_t> encodeAll(std::string_view filter, const std::vector<uint8_t>& in, const FilterParams& params) {
  std::vector<uint8_t> out;
  auto s = makeEncodeFilter(filter, std::make_shared<VectorTarget>(out), params);
  if (s) {
    s->write(in.data(), in.size());
    s->close();
  }
  return out;
}

}  // namespace sinew::interp
