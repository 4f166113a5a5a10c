// Finding and loading libsinew_imageio.so on first use (see imageio_module.h).
#include <dlfcn.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "raster/imageio_module.h"

// Defined when the module's objects are linked in (unit tests, test tools): then nothing is
// loaded. Weak, so that sinew itself links without them.
#pragma weak sinew_imageio_functions

namespace sinew::raster::imageio {

namespace {

namespace fs = std::filesystem;

// Where to look, first found wins: next to the executable (the build tree puts the module beside
// cli/sinew), the installed layout relative to the executable (bin/ -> lib/sinew/, so a moved
// installation still works), next to the object holding this code (when sinew_raster is itself
// a shared library) or in its sinew/ folder (libsinew.so in lib/, the module in lib/sinew/), and
// last the installation directory fixed at build time.
std::vector<fs::path> candidatePaths() {
  const fs::path name = SINEW_IMAGEIO_MODULE_NAME;
  std::vector<fs::path> paths;
  auto add = [&](const fs::path& directory) {
    fs::path path = (directory / name).lexically_normal();
    for (const fs::path& seen : paths) {
      if (seen == path) return;
    }
    paths.push_back(path);
  };
  std::error_code ec;
  fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    add(executable.parent_path());
    add(executable.parent_path() / SINEW_IMAGEIO_FROM_BINDIR);
  }
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&candidatePaths), &info) && info.dli_fname &&
      fs::path(info.dli_fname).is_absolute()) {
    add(fs::path(info.dli_fname).parent_path());
    add(fs::path(info.dli_fname).parent_path() / "sinew");
  }
  add(SINEW_IMAGEIO_INSTALL_DIR);
  return paths;
}

struct LoadResult {
  const Functions* table = nullptr;
  std::string error;
};

LoadResult load() {
  if (&sinew_imageio_functions != nullptr) return {sinew_imageio_functions(), {}};
  std::string tried, problem;
  for (const fs::path& path : candidatePaths()) {
    tried += (tried.empty() ? "" : ", ") + path.string();
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* message = dlerror();
      problem = message ? message : path.string() + ": dlopen failed";
      continue;
    }
    auto entry = reinterpret_cast<const Functions* (*)()>(dlsym(handle, "sinew_imageio_functions"));
    const Functions* table = entry ? entry() : nullptr;
    if (table && table->abiVersion == kAbiVersion) return {table, {}};
    problem = path.string() + ": not a sinew image module of this version";
    dlclose(handle);
  }
  std::string error = "cannot load " + std::string(SINEW_IMAGEIO_MODULE_NAME) +
                      ", which reads and writes image files: ";
  return {nullptr, error + (problem.empty() ? "not found (looked for " + tried + ")" : problem)};
}

}  // namespace

const Functions* functions(std::string& error) {
  static const LoadResult loaded = load();  // once, thread-safe
  if (!loaded.table) error = loaded.error;
  return loaded.table;
}

}  // namespace sinew::raster::imageio
