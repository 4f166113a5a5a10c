#include "cli/resources.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace sinew::cli {

std::vector<std::string> resourceDirectories() {
  std::vector<std::string> folders;
  auto add = [&](const fs::path& p) {
    std::error_code ec;
    if (!fs::is_directory(p, ec)) return;
    std::string c = fs::weakly_canonical(p, ec).string();
    for (const auto& f : folders)
      if (f == c) return;
    folders.push_back(c);
  };
  if (std::string folder = executableFolder(); !folder.empty()) add(fs::path(folder) / SINEW_DATA_FROM_BINDIR);
  add(SINEW_DATA_INSTALL_DIR);
  return folders;
}

std::string findResource(const std::string& name) {
  for (const auto& folder : resourceDirectories()) {
    std::error_code ec;
    fs::path p = fs::path(folder) / name;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return {};
}

namespace {

fs::path executablePath() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : p;
}

}  // namespace

std::string selfExecutable() {
  fs::path p = executablePath();
  return p.empty() ? std::string("sinew") : p.string();
}

std::string executableFolder() {
  return executablePath().parent_path().string();
}

}  // namespace sinew::cli
