// The stroke library of sinew serve (GET /api/strokes): every stroke that the .ps files of the
// stroke folders define (sinew's samples/strokes and the user's --strokes folders), each with
// the source that defines it and a small preview, rendered once and kept while its file is
// unchanged.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "cli/serve_render.h"

namespace sinew::cli {

// A folder of stroke files, and how a program runs one of them: `runPrefix` + file name,
// e.g. "strokes/" for sinew's own ((strokes/basic.ps) run), the folder's path for the user's.
struct StrokeFolder {
  std::string path;
  std::string runPrefix;
};

// The names of the strokes a file defines: each `/name <<` at the start of a line whose
// dictionary ends in `>> defstroke`.
std::vector<std::string> strokeNames(const std::string& source);

class StrokeLibrary {
 public:
  StrokeLibrary(std::vector<StrokeFolder> folders, RenderSettings settings)
      : folders_(std::move(folders)), settings_(std::move(settings)) {}
  // The JSON array [{name, file, run, source, preview}, ...], files in name order.
  std::string json();

 private:
  struct CachedFile {
    long long modified = 0;
    std::string json;  // the entries of the file, without the brackets
  };
  std::string fileEntries(const StrokeFolder& folder, const std::string& file);
  std::string preview(const std::string& path, const std::string& name) const;

  std::vector<StrokeFolder> folders_;
  RenderSettings settings_;
  std::mutex mutex_;
  std::map<std::string, CachedFile> cache_;  // by path
};

}  // namespace sinew::cli
