#include "vector/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace sinew::vector {

AtomicFile::~AtomicFile() { abandon(); }

ErrorMessage AtomicFile::open(const std::string& targetPath) {
  abandon();
  if (std::string error = output_.open(targetPath); !error.empty()) return error;
  int descriptor = ::dup(output_.descriptor());
  file_ = descriptor < 0 ? nullptr : ::fdopen(descriptor, "wb");
  if (!file_) {
    std::string error = "cannot open " + targetPath + ": " + std::strerror(errno);
    if (descriptor >= 0) ::close(descriptor);
    output_.abandon();
    return error;
  }
  offset_ = 0;
  writeErrno_ = 0;
  return std::nullopt;
}

void AtomicFile::write(std::string_view bytes) {
  if (!file_ || writeErrno_ != 0 || bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    writeErrno_ = errno != 0 ? errno : EIO;
    return;
  }
  offset_ += bytes.size();
}

ErrorMessage AtomicFile::commit() {
  if (!file_) return std::string("output file is not open");
  int error = writeErrno_;
  if (std::fflush(file_) != 0 && error == 0) error = errno;
  if (std::fclose(file_) != 0 && error == 0) error = errno;
  file_ = nullptr;
  if (error != 0) {
    std::string message = "cannot write " + output_.path() + ": " + std::strerror(error);
    output_.abandon();
    return message;
  }
  std::string committed = output_.commit();
  if (!committed.empty()) return committed;
  return std::nullopt;
}

void AtomicFile::abandon() {
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  output_.abandon();
}

}  // namespace sinew::vector
