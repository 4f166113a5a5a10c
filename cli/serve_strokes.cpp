#include "cli/serve_strokes.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace sinew::cli {

namespace {

// The preview: a 96 x 48 point page at 72 dpi (96 x 48 pixels), a gentle S drawn with the
// stroke 16 wide, in black (strokes with /Colorize take it; the others keep their colours).
constexpr const char* kPreviewDrawing =
    " setstroke 16 setstrokewidth 0 setgray\n"
    "newpath 8 22 moveto 30 40 60 6 88 26 curveto stroke showpage\n";

constexpr double kPreviewSeconds = 30;

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t n = static_cast<uint8_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<uint8_t>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<uint8_t>(bytes[i + 2]);
    out += digits[n >> 18 & 63];
    out += digits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

long long modificationTime(const fs::path& path) {
  std::error_code ec;
  auto time = fs::last_write_time(path, ec);
  return ec ? 0 : static_cast<long long>(time.time_since_epoch().count());
}

// PostScript string syntax for `text` (a path), with \ ( ) escaped.
std::string postscriptString(const std::string& text) {
  std::string out = "(";
  for (char c : text) {
    if (c == '\\' || c == '(' || c == ')') out += '\\';
    out += c;
  }
  return out + ")";
}

}  // namespace

std::vector<std::string> strokeNames(const std::string& source) {
  static const std::regex definition(R"((?:^|\n)/([^\s/<>()\[\]{}%]+)\s*<<)");
  static const std::regex end(R"(>>\s*defstroke)");
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(source.begin(), source.end(), definition); it != std::sregex_iterator(); ++it) {
    // The dictionary is a stroke's when the next `>> defstroke` comes before the next definition.
    size_t from = it->position(0) + it->length(0);
    auto next = std::next(it);
    size_t until = next == std::sregex_iterator() ? source.size() : static_cast<size_t>(next->position(0));
    std::smatch closing;
    if (std::regex_search(source.begin() + from, source.begin() + until, closing, end)) names.push_back((*it)[1]);
  }
  return names;
}

std::string StrokeLibrary::preview(const std::string& path, const std::string& name) const {
  Options options;
  options.safer = true;
  options.budgets = settings_.budgets;
  // The library's own files, drawn once: recursive strokes may take a while on a busy machine,
  // more than a request is given.
  double& seconds = options.budgets.timeoutSeconds;
  if (seconds > 0) seconds = std::max(seconds, kPreviewSeconds);
  options.threads = 1;
  options.pageWidthPoints = 96;
  options.pageHeightPoints = 48;
  options.resourceFolders = settings_.resourceFolders;
  options.readablePaths = settings_.readableFolders;
  Interpreter interpreter(options);
  std::string png;
  interpreter.encodePagesTo("png", [&](int, std::string bytes) { png = std::move(bytes); });
  if (!interpreter.runFile(path).ok()) return {};
  RunResult drawn = interpreter.runString("/" + name + kPreviewDrawing);
  if (!drawn.ok() || png.empty()) return {};
  return "data:image/png;base64," + base64(png);
}

std::string StrokeLibrary::fileEntries(const StrokeFolder& folder, const std::string& file) {
  fs::path path = fs::path(folder.path) / file;
  long long modified = modificationTime(path);
  auto cached = cache_.find(path.string());
  if (cached != cache_.end() && cached->second.modified == modified) return cached->second.json;
  std::string source = readFile(path);
  std::string entries;
  for (const std::string& name : strokeNames(source)) {
    nlohmann::json entry = {{"name", name},
                            {"file", file},
                            {"run", postscriptString(folder.runPrefix + file) + " run"},
                            {"source", source},
                            {"preview", preview(path.string(), name)}};
    if (!entries.empty()) entries += ",";
    entries += entry.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  cache_[path.string()] = {modified, entries};
  return entries;
}

std::string StrokeLibrary::json() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string out = "[";
  for (const StrokeFolder& folder : folders_) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder.path, ec))
      if (entry.path().extension() == ".ps" && entry.is_regular_file(ec)) files.push_back(entry.path().filename().string());
    std::sort(files.begin(), files.end());
    for (const std::string& file : files) {
      std::string entries = fileEntries(folder, file);
      if (entries.empty()) continue;
      if (out.size() > 1) out += ",";
      out += entries;
    }
  }
  return out + "]";
}

}  // namespace sinew::cli
