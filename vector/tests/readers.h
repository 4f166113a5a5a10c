// Renders written files with the real readers (poppler, librsvg, Ghostscript) at 72 dpi and
// decodes their PNG output, so tests can check pixels as any user would see them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "graphics/display_list.h"
#include "vector/drawable.h"
#include "vector/vector_writer.h"

namespace sinew::vector {
// Test names and messages show the format's name.
void PrintTo(VectorFormat format, std::ostream* out);
}  // namespace sinew::vector

namespace sinew::vector::testing {

struct Rgb {
  int r = 0, g = 0, b = 0;
};

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  Rgb at(int x, int y) const;
};

// The reader program for `format` ("pdftoppm", "rsvg-convert", "gs").
const char* readerProgram(VectorFormat format);
bool isInstalled(const char* program);
// Renders page `pageNumber` (from 1) of `file` at 72 dpi; nullopt if the reader failed. An EPS
// file is drawn on a page of `epsPage` when given, else cropped to its box.
std::optional<RgbImage> renderWithReader(VectorFormat format, const std::filesystem::path& file,
                                         int pageNumber = 1, std::optional<PageSizePoints> epsPage = std::nullopt);

// A fresh directory for one test's files, removed when the object goes.
class ScratchDirectory {
 public:
  ScratchDirectory();
  ~ScratchDirectory();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

std::string readFile(const std::filesystem::path& file);
const char* extension(VectorFormat format);
// Writes one page with makeVectorWriter; returns the writers' error message if any.
ErrorMessage writePage(VectorFormat format, const graphics::Page& page, const std::filesystem::path& file);

}  // namespace sinew::vector::testing
