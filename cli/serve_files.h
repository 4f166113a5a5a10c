// The static files of sinew serve: the editor's folder, and only what is inside it.
#pragma once

#include <string>

namespace sinew::cli {

// The editor's folder: `given` (--web) when not empty, else web/ beside the executable's folder
// (the build tree: build/cli/sinew serves build/web), else web/ in sinew's installed resources
// (share/sinew/web). Empty when none exists.
std::string findWebFolder(const std::string& given);

// The regular file under `root` that the (decoded) URL path names, index.html for a folder; empty
// when there is none or the path leads outside `root` (a .. segment, a symlink pointing out).
std::string staticFilePath(const std::string& root, const std::string& urlPath);

// The Content-Type for a file by its extension (application/octet-stream when unknown).
const char* contentTypeFor(const std::string& path);

// The page served at / when the editor is not built.
extern const char* const kEditorMissingPage;

}  // namespace sinew::cli
