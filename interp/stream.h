// Byte streams behind PostScript file objects: disk files, standard input and output, strings
// read as files, and filters (which wrap another stream).
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "interp/vm.h"

namespace sinew::interp {

class Stream {
 public:
  virtual ~Stream() = default;

  // Next byte, or -1 at end of data (or on error, see failed()).
  int read() {
    if (pushedBack_ >= 0) { int c = pushedBack_; pushedBack_ = -1; ++position_; return c; }
    int c = readByte();
    if (c >= 0) ++position_;
    return c;
  }
  // Puts back the byte just read (one byte of look-ahead, as the scanner needs).
  void unread(int c) {
    if (c < 0) return;
    pushedBack_ = c;
    --position_;
  }
  virtual bool write(const uint8_t* data, size_t n) { return false; }
  bool write(const std::string& s) { return write(reinterpret_cast<const uint8_t*>(s.data()), s.size()); }
  virtual void flush() {}
  virtual void close() { closed_ = true; }
  virtual bool canRead() const { return false; }
  virtual bool canWrite() const { return false; }
  // Bytes that can be read without waiting; -1 if unknown or at end.
  virtual int64_t bytesAvailable() { return pushedBack_ >= 0 ? 1 : -1; }
  virtual bool seek(int64_t pos) { return false; }
  virtual bool resetable() const { return false; }
  int64_t position() const { return position_; }
  bool closed() const { return closed_; }
  bool failed() const { return failed_; }
  const std::string& name() const { return name_; }
  // How many filters this stream is stacked on (0 for a plain file or string): each read or
  // write of a filter recurses through the filters below it.
  int filterDepth = 0;

 protected:
  virtual int readByte() { return -1; }
  void setPosition(int64_t p) { position_ = p; pushedBack_ = -1; }
  std::string name_;
  bool closed_ = false;
  bool failed_ = false;

 private:
  int pushedBack_ = -1;
  int64_t position_ = 0;
};

// Reads from memory it owns (a copy of a string, or data read in advance).
class MemoryStream final : public Stream {
 public:
  explicit MemoryStream(std::vector<uint8_t> data, std::string name = "%string")
      : data_(std::move(data)) { name_ = std::move(name); }
  bool canRead() const override { return !closed_; }
  int64_t bytesAvailable() override {
    return closed_ ? -1 : static_cast<int64_t>(data_.size() - next_);
  }
  bool seek(int64_t pos) override {
    if (pos < 0 || static_cast<size_t>(pos) > data_.size()) return false;
    next_ = static_cast<size_t>(pos);
    setPosition(pos);
    return true;
  }
  bool resetable() const override { return true; }

 protected:
  int readByte() override { return next_ < data_.size() && !closed_ ? data_[next_++] : -1; }

 private:
  std::vector<uint8_t> data_;
  size_t next_ = 0;
};

// A C stdio stream: a disk file, or standard input/output/error.
class StdioStream final : public Stream {
 public:
  StdioStream(FILE* f, std::string name, bool readable, bool writable, bool owned)
      : file_(f), readable_(readable), writable_(writable), owned_(owned) { name_ = std::move(name); }
  ~StdioStream() override { StdioStream::close(); }
  bool write(const uint8_t* data, size_t n) override {
    if (!writable_ || closed_) return false;
    return std::fwrite(data, 1, n, file_) == n;
  }
  void flush() override { if (!closed_ && writable_) std::fflush(file_); }
  void close() override {
    if (closed_) return;
    closed_ = true;
    if (owned_) std::fclose(file_); else if (writable_) std::fflush(file_);
  }
  bool canRead() const override { return readable_ && !closed_; }
  bool canWrite() const override { return writable_ && !closed_; }
  int64_t bytesAvailable() override;
  bool seek(int64_t pos) override {
    if (closed_ || std::fseek(file_, pos, SEEK_SET) != 0) return false;
    setPosition(pos);
    return true;
  }

 protected:
  int readByte() override {
    if (!readable_ || closed_) return -1;
    int c = std::getc(file_);
    if (c == EOF && std::ferror(file_)) failed_ = true;
    return c == EOF ? -1 : c;
  }

 private:
  FILE* file_;
  bool readable_, writable_, owned_;
};

// The store behind a file object.
struct FileStore final : ExternalStore {
  std::shared_ptr<Stream> stream;
  // What a filter's stream uses and the collector must keep: its source or target object.
  std::vector<Object> references;
  explicit FileStore(std::shared_ptr<Stream> s) : stream(std::move(s)) {}
  void forEachReference(const std::function<void(const Object&)>& visit) const override {
    for (const Object& o : references) visit(o);
  }
  size_t byteSize() const override { return sizeof(*this) + 64; }
};

}  // namespace sinew::interp
