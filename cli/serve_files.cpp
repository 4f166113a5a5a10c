#include "cli/serve_files.h"

#include <filesystem>
#include <string_view>

#include "cli/resources.h"

namespace fs = std::filesystem;

namespace sinew::cli {

namespace {

bool isDirectory(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// Whether `path` (canonical) is `root` (canonical) or inside it.
bool isInside(const std::string& path, const std::string& root) {
  return path == root || (path.size() > root.size() && path.compare(0, root.size(), root) == 0 &&
                          (root.back() == '/' || path[root.size()] == '/'));
}

}  // namespace

const char* const kEditorMissingPage =
    "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>sinew serve</title></head>\n"
    "<body><h1>sinew serve</h1>\n"
    "<p>The editor is not built: build the project (its web files go to <code>build/web</code>), "
    "or name its folder with <code>sinew serve --web DIR</code>.</p>\n"
    "<p>The API answers meanwhile: <code>POST /api/render</code>, <code>GET /api/strokes</code> "
    "(docs/serve.md).</p>\n</body></html>\n";

std::string findWebFolder(const std::string& given) {
  if (!given.empty()) return isDirectory(given) ? given : std::string();
  fs::path besideBuild = fs::path(executableFolder()).parent_path() / "web";
  if (!executableFolder().empty() && isDirectory(besideBuild)) return besideBuild.string();
  for (const std::string& folder : resourceDirectories())
    if (isDirectory(fs::path(folder) / "web")) return (fs::path(folder) / "web").string();
  return {};
}

std::string staticFilePath(const std::string& root, const std::string& urlPath) {
  if (root.empty() || urlPath.empty() || urlPath[0] != '/') return {};
  if (urlPath.find('\0') != std::string::npos || urlPath.find('\\') != std::string::npos) return {};
  // No segment may be "..": the canonical check below would also catch it, but a request that
  // tries is refused whatever the folder holds.
  for (size_t start = 1; start <= urlPath.size();) {
    size_t end = urlPath.find('/', start);
    if (end == std::string::npos) end = urlPath.size();
    if (std::string_view(urlPath).substr(start, end - start) == "..") return {};
    start = end + 1;
  }
  std::error_code ec;
  std::string base = fs::canonical(root, ec).string();
  if (ec) return {};
  fs::path wanted = fs::path(base) / urlPath.substr(1);
  if (isDirectory(wanted)) wanted /= "index.html";
  // canonical follows every symlink, so a link cannot lead out of the folder.
  std::string resolved = fs::canonical(wanted, ec).string();
  if (ec || !isInside(resolved, base) || !fs::is_regular_file(resolved, ec)) return {};
  return resolved;
}

const char* contentTypeFor(const std::string& path) {
  static const std::pair<const char*, const char*> types[] = {
      {".html", "text/html; charset=utf-8"}, {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"}, {".css", "text/css; charset=utf-8"},
      {".json", "application/json"}, {".map", "application/json"}, {".svg", "image/svg+xml"},
      {".png", "image/png"}, {".gif", "image/gif"}, {".jpg", "image/jpeg"}, {".ico", "image/x-icon"},
      {".woff", "font/woff"}, {".woff2", "font/woff2"}, {".ttf", "font/ttf"}, {".wasm", "application/wasm"},
      {".txt", "text/plain; charset=utf-8"}, {".ps", "application/postscript"}, {".pdf", "application/pdf"}};
  std::string extension = fs::path(path).extension().string();
  for (const auto& [suffix, type] : types)
    if (extension == suffix) return type;
  return "application/octet-stream";
}

}  // namespace sinew::cli
