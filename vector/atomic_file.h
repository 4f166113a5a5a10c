// An output file that appears under its name only when complete, written through stdio: an
// files::OutputFile (files/output_file.h: an unnamed temporary linked into place by commit(),
// devices and FIFOs written straight through, symlinks followed). Abandoning (or destroying) an
// uncommitted AtomicFile removes the temporary, so a failed run never leaves a half-written file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "files/output_file.h"

namespace sinew::vector {

// Writers report failure as a message for the user; nullopt means success.
using ErrorMessage = std::optional<std::string>;

class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  ErrorMessage open(const std::string& targetPath);
  bool isOpen() const { return file_ != nullptr; }
  // Errors are remembered and reported by commit(), so callers need not check every write.
  void write(std::string_view bytes);
  // Bytes written so far: the offset of the next byte (PDF's xref table needs these).
  uint64_t offset() const { return offset_; }
  ErrorMessage commit();
  void abandon();

 private:
  files::OutputFile output_;
  std::FILE* file_ = nullptr;  // on a dup of output_'s descriptor
  uint64_t offset_ = 0;
  int writeErrno_ = 0;
};

}  // namespace sinew::vector
