#include "interp/file_policy.h"

#include <climits>
#include <cstdlib>
#include <sys/stat.h>

namespace sinew::interp {

namespace {

std::string canonical(const std::string& path) {
  char buf[PATH_MAX];
  if (!realpath(path.c_str(), buf)) return {};
  return buf;
}

bool under(const std::string& path, const std::string& dir) {
  return path.size() > dir.size() && path.compare(0, dir.size(), dir) == 0 && path[dir.size()] == '/';
}

}  // namespace

bool FilePolicy::isPlainPath(const std::string& name) {
  // Device names (%pipe%cmd, %os%..., %ram%), pipes and NUL bytes are never plain paths.
  if (name.empty() || name[0] == '%' || name[0] == '|') return false;
  return name.find('\0') == std::string::npos;
}

void FilePolicy::allowRead(const std::string& path) {
  std::string c = canonical(path);
  if (!c.empty()) files_.push_back(c);
}

void FilePolicy::allowReadDirectory(const std::string& dir) {
  std::string c = canonical(dir);
  if (!c.empty()) directories_.push_back(c);
}

void FilePolicy::addResourceDirectory(const std::string& dir) {
  std::string c = canonical(dir);
  if (c.empty()) return;
  directories_.push_back(c);
  resourceDirectories_.push_back(c);
}

std::string FilePolicy::resolveForRead(const std::string& name, bool& refusedAsMissing) const {
  refusedAsMissing = false;
  if (!isPlainPath(name)) return {};
  std::string path = resolveAsGiven(name, refusedAsMissing);
  if (!path.empty() || name[0] == '/') return path;
  for (const auto& d : resourceDirectories_) {
    bool missing = false;
    std::string found = resolveAsGiven(d + "/" + name, missing);
    if (!found.empty()) {
      refusedAsMissing = false;
      return found;
    }
  }
  return {};
}

std::string FilePolicy::resolveAsGiven(const std::string& name, bool& refusedAsMissing) const {
  // realpath follows every link, so a link cannot lead out of what is allowed.
  std::string c = canonical(name);
  if (c.empty()) {
    refusedAsMissing = true;
    return {};
  }
  struct stat st;
  if (stat(c.c_str(), &st) != 0 || S_ISDIR(st.st_mode)) {
    refusedAsMissing = true;
    return {};
  }
  if (!safer_) return c;
  for (const auto& f : files_)
    if (f == c) return c;
  for (const auto& d : directories_)
    if (under(c, d)) return c;
  return {};
}

std::string FilePolicy::resolveForWrite(const std::string& name) const {
  if (safer_ || !isPlainPath(name)) return {};
  return name;
}

}  // namespace sinew::interp
