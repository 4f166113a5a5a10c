#include "files/output_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace sinew::files {

namespace {

constexpr int kMaxSymlinks = 40;  // as the kernel's own limit (ELOOP)
constexpr int kNameAttempts = 100;

struct SplitPath {
  std::string directory, name;
};

SplitPath splitPath(const std::string& path) {
  size_t slash = path.rfind('/');
  if (slash == std::string::npos) return {".", path};
  return {slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1)};
}

// The hidden temporary names: ".<name>.sinew-<pid>-<n>.tmp" beside the target.
std::string temporaryPrefix(const std::string& name) { return "." + name + ".sinew-"; }

std::string temporaryPath(const SplitPath& target, int attempt) {
  return target.directory + "/" + temporaryPrefix(target.name) + std::to_string(::getpid()) +
         "-" + std::to_string(attempt) + ".tmp";
}

// A named temporary of this target left by a sinew process that no longer runs (killed before
// it could remove it) is removed. A live process's, or one whose number was reused, stays.
void removeStaleTemporaries(const SplitPath& target) {
  DIR* directory = ::opendir(target.directory.c_str());
  if (!directory) return;
  const std::string prefix = temporaryPrefix(target.name);
  while (const dirent* entry = ::readdir(directory)) {
    std::string name = entry->d_name;
    if (name.compare(0, prefix.size(), prefix) != 0 || name.size() < prefix.size() + 5 ||
        name.compare(name.size() - 4, 4, ".tmp") != 0) {
      continue;
    }
    char* end = nullptr;
    long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
    if (pid <= 0 || *end != '-' || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    ::unlinkat(::dirfd(directory), name.c_str(), 0);
  }
  ::closedir(directory);
}

// Gives the unnamed file `descriptor` the name `path`: through /proc (any user), else by
// AT_EMPTY_PATH (needs CAP_DAC_READ_SEARCH, for when /proc is not mounted). 0 or an errno.
int linkUnnamed(int descriptor, const std::string& path) {
  const std::string self = "/proc/self/fd/" + std::to_string(descriptor);
  if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, path.c_str(), AT_SYMLINK_FOLLOW) == 0) return 0;
  const int error = errno;
  if (error == ENOENT && ::linkat(descriptor, "", AT_FDCWD, path.c_str(), AT_EMPTY_PATH) == 0) {
    return 0;
  }
  return error;
}

}  // namespace

std::string resolveSymlinks(const std::string& path) {
  std::string current = path;
  for (int hop = 0; hop < kMaxSymlinks; ++hop) {
    struct stat status;
    if (::lstat(current.c_str(), &status) != 0 || !S_ISLNK(status.st_mode)) return current;
    std::vector<char> link(static_cast<size_t>(status.st_size > 0 ? status.st_size : 4095) + 1);
    ssize_t length = ::readlink(current.c_str(), link.data(), link.size());
    if (length <= 0 || static_cast<size_t>(length) >= link.size()) return current;
    std::string next(link.data(), static_cast<size_t>(length));
    if (next.front() != '/') {
      size_t slash = current.rfind('/');
      if (slash != std::string::npos) next = current.substr(0, slash + 1) + next;
    }
    current = std::move(next);
  }
  return current;
}

OutputFile::~OutputFile() { abandon(); }

std::string OutputFile::failure(const std::string& what, int error) const {
  return what + " " + path_ + ": " + std::strerror(error);
}

std::string OutputFile::open(const std::string& path, Temporary temporary) {
  abandon();
  path_ = path;
  if (path.empty()) return "empty output file name";
  if (path == kStandardOutput) {
    int descriptor = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 0);
    if (descriptor < 0) return failure("cannot write", errno);
    descriptor_ = descriptor;
    mode_ = Mode::Through;
    return {};
  }
  target_ = resolveSymlinks(path);
  struct stat status;
  if (::lstat(target_.c_str(), &status) == 0) {
    if (S_ISLNK(status.st_mode)) return failure("cannot write", ELOOP);
    if (!S_ISREG(status.st_mode)) {
      // A device or FIFO (or a directory, which the open refuses): never replaced.
      int descriptor = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
      if (descriptor < 0) return failure("cannot write", errno);
      descriptor_ = descriptor;
      mode_ = Mode::Through;
      return {};
    }
  }
  return openReplacement(temporary);
}

std::string OutputFile::openReplacement(Temporary temporary) {
  const SplitPath target = splitPath(target_);
  if (temporary == Temporary::Unnamed) {
    int descriptor = ::open(target.directory.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);
    if (descriptor >= 0) {
      descriptor_ = descriptor;
      mode_ = Mode::Unnamed;
      return {};
    }
    // Filesystems without O_TMPFILE say EOPNOTSUPP; kernels without it, EISDIR.
    if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) {
      return failure("cannot create", errno);
    }
  }
  removeStaleTemporaries(target);
  // O_EXCL with a fresh name rather than mkstemp: mkstemp creates mode 0600, and the renamed
  // file should get the usual permissions from the umask.
  for (int attempt = 0; attempt < kNameAttempts; ++attempt) {
    std::string candidate = temporaryPath(target, attempt);
    int descriptor = ::open(candidate.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (descriptor < 0) {
      if (errno == EEXIST) continue;
      return failure("cannot create", errno);
    }
    descriptor_ = descriptor;
    temporary_ = std::move(candidate);
    mode_ = Mode::Named;
    return {};
  }
  return "cannot create a temporary file next to " + path_;
}

std::string OutputFile::commit() {
  if (descriptor_ < 0) return "output file " + path_ + " is not open";
  int error = 0;
  if (mode_ == Mode::Unnamed) {
    // link(2) never replaces: a new target gets its name at once, an existing one is replaced
    // by renaming a second, momentary name over it.
    error = linkUnnamed(descriptor_, target_);
    for (int attempt = 0; error == EEXIST && attempt < kNameAttempts; ++attempt) {
      std::string candidate = temporaryPath(splitPath(target_), attempt);
      error = linkUnnamed(descriptor_, candidate);
      if (error == 0 && std::rename(candidate.c_str(), target_.c_str()) != 0) {
        error = errno;
        ::unlink(candidate.c_str());
      }
    }
  }
  if (::close(descriptor_) != 0 && error == 0) error = errno;
  descriptor_ = -1;
  if (mode_ == Mode::Named) {
    if (error == 0 && std::rename(temporary_.c_str(), target_.c_str()) != 0) error = errno;
    if (error != 0) ::unlink(temporary_.c_str());
    temporary_.clear();
  }
  return error == 0 ? std::string() : failure("cannot write", error);
}

void OutputFile::abandon() {
  if (descriptor_ >= 0) {
    ::close(descriptor_);
    descriptor_ = -1;
  }
  if (!temporary_.empty()) {
    ::unlink(temporary_.c_str());
    temporary_.clear();
  }
}

}  // namespace sinew::files
