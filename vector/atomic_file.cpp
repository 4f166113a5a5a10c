#include "vector/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace sinew::vector {

namespace {

std::string describeErrno(const std::string& what, const std::string& path, int error) {
  return what + " " + path + ": " + std::strerror(error);
}

}  // namespace

AtomicFile::~AtomicFile() { abandon(); }

ErrorMessage AtomicFile::open(const std::string& targetPath) {
  abandon();
  if (targetPath.empty()) return std::string("empty output file name");
  // O_EXCL with a fresh name rather than mkstemp: mkstemp creates mode 0600, and the renamed
  // file should get the usual permissions from the umask.
  const std::string base = targetPath + ".tmp" + std::to_string(::getpid()) + "-";
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string candidate = base + std::to_string(attempt);
    int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      if (errno == EEXIST) continue;
      return describeErrno("cannot create", targetPath, errno);
    }
    file_ = ::fdopen(fd, "wb");
    if (!file_) {
      int error = errno;
      ::close(fd);
      ::unlink(candidate.c_str());
      return describeErrno("cannot open", targetPath, error);
    }
    targetPath_ = targetPath;
    tempPath_ = std::move(candidate);
    offset_ = 0;
    writeErrno_ = 0;
    return std::nullopt;
  }
  return "cannot create a temporary file next to " + targetPath;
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
  if (error == 0 && std::rename(tempPath_.c_str(), targetPath_.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(tempPath_.c_str());
    tempPath_.clear();
    return describeErrno("cannot write", targetPath_, error);
  }
  tempPath_.clear();
  return std::nullopt;
}

void AtomicFile::abandon() {
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (!tempPath_.empty()) {
    ::unlink(tempPath_.c_str());
    tempPath_.clear();
  }
}

}  // namespace sinew::vector
