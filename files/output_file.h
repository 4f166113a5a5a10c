// Where an output file's bytes go, so that a failed or killed run never leaves a half-written
// file or a stray temporary behind, and writing to a device or through a symlink does what the
// user meant:
//   - a path that names something other than a regular file (a device such as /dev/null or
//     /dev/stdout, a FIFO) is written straight through: it is never replaced;
//   - symlinks are followed first: the link stays and its target receives the new file;
//   - anything else (a regular file, or nothing yet) is written to an unnamed temporary file
//     (O_TMPFILE) in the target's directory and linked into place by commit(), so a crash or
//     kill -9 leaves nothing; where the filesystem refuses O_TMPFILE, to a hidden named file
//     that commit() renames, and stale ones of dead sinew processes are removed on the next run.
#pragma once

#include <string>

namespace sinew::files {

// The output name for standard output (gs's %stdout): written straight through to descriptor 1.
inline constexpr const char* kStandardOutput = "%stdout";

class OutputFile {
 public:
  OutputFile() = default;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // uncommitted: abandoned

  // How a regular file is replaced: Unnamed falls back to Named where O_TMPFILE is refused;
  // Named is there for the tests of that fallback.
  enum class Temporary { Unnamed, Named };
  // Empty on success, else a message for the user naming `path`.
  std::string open(const std::string& path, Temporary temporary = Temporary::Unnamed);
  bool isOpen() const { return descriptor_ >= 0; }
  const std::string& path() const { return path_; }  // as given to open()
  // Write here (write(2), or fdopen a dup(2) of it); open for reading too unless writesThrough().
  // Owned by the OutputFile.
  int descriptor() const { return descriptor_; }
  // True when the output is a device or FIFO written straight through: it cannot be read back
  // or seeked, and a failure cannot take back what was written.
  bool writesThrough() const { return mode_ == Mode::Through; }
  // Puts the complete file in place (nothing to do when writing through) and closes it.
  // Empty on success; on failure nothing is left but the old file, if there was one.
  std::string commit();
  // Closes and removes the temporary file; a target written through keeps what it was sent.
  void abandon();

 private:
  enum class Mode { Through, Unnamed, Named };
  std::string openReplacement(Temporary temporary);
  std::string failure(const std::string& what, int error) const;

  std::string path_;         // as given, for messages
  std::string target_;       // with symlinks resolved: what commit() replaces
  std::string temporary_;    // the named temporary (Mode::Named)
  int descriptor_ = -1;
  Mode mode_ = Mode::Through;
};

// The path with every symlink along its last component followed (a dangling link gives the
// path it points to); the path itself when it is not a link. At most 40 links are followed.
std::string resolveSymlinks(const std::string& path);

}  // namespace sinew::files
