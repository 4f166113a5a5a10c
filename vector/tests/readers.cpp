#include "vector/tests/readers.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sinew::vector {
void PrintTo(VectorFormat format, std::ostream* out) {
  switch (format) {
    case VectorFormat::Pdf: *out << "pdf"; break;
    case VectorFormat::Svg: *out << "svg"; break;
    case VectorFormat::Eps: *out << "eps"; break;
  }
}
}  // namespace sinew::vector

namespace sinew::vector::testing {

namespace fs = std::filesystem;

Rgb RgbImage::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) return {-1, -1, -1};
  const uint8_t* p = &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3];
  return {p[0], p[1], p[2]};
}

const char* readerProgram(VectorFormat format) {
  switch (format) {
    case VectorFormat::Pdf: return "pdftoppm";
    case VectorFormat::Svg: return "rsvg-convert";
    case VectorFormat::Eps: return "gs";
  }
  return "";
}

bool isInstalled(const char* program) {
  const std::string command = std::string("command -v ") + program + " >/dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

namespace {

std::string quoted(const fs::path& path) {
  std::string out = "'";
  for (char ch : path.string()) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

// Reads a PNG, compositing any alpha over white.
std::optional<RgbImage> decodePng(const fs::path& file) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // straight alpha, as the file has it
  auto input = OIIO::ImageInput::open(file.string(), &config);
  if (!input) return std::nullopt;
  const OIIO::ImageSpec& spec = input->spec();
  const int channels = spec.nchannels;
  std::vector<uint8_t> pixels(size_t(spec.width) * size_t(spec.height) * size_t(channels));
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data())) return std::nullopt;
  RgbImage image{spec.width, spec.height, {}};
  image.rgb.resize(size_t(spec.width) * size_t(spec.height) * 3);
  for (size_t i = 0; i < size_t(spec.width) * size_t(spec.height); ++i) {
    const uint8_t* p = &pixels[i * size_t(channels)];
    const int alpha = channels == 4 || channels == 2 ? p[channels - 1] : 255;
    for (int c = 0; c < 3; ++c) {
      const int value = channels >= 3 ? p[c] : p[0];
      image.rgb[i * 3 + size_t(c)] = static_cast<uint8_t>((value * alpha + 255 * (255 - alpha) + 127) / 255);
    }
  }
  return image;
}

}  // namespace

std::optional<RgbImage> renderWithReader(VectorFormat format, const fs::path& file, int pageNumber,
                                         std::optional<PageSizePoints> epsPage) {
  const fs::path png = fs::path(file).replace_extension(".render.png");
  std::string command;
  switch (format) {
    case VectorFormat::Pdf: {
      const std::string page = std::to_string(pageNumber);
      const fs::path prefix = fs::path(png).replace_extension("");
      command = "pdftoppm -r 72 -png -f " + page + " -l " + page + " -singlefile " + quoted(file) + ' ' +
                quoted(prefix);
      break;
    }
    case VectorFormat::Svg:
      command = "rsvg-convert -d 72 -p 72 -o " + quoted(png) + ' ' + quoted(file);
      break;
    case VectorFormat::Eps:
      // The box is the marks painted: on the page they were painted on when it is given.
      command = "gs -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=png16m -r72 ";
      command += epsPage ? "-dDEVICEWIDTHPOINTS=" + std::to_string(epsPage->width) + " -dDEVICEHEIGHTPOINTS=" +
                               std::to_string(epsPage->height) + " -dFIXEDMEDIA"
                         : std::string("-dEPSCrop");
      command += " -sOutputFile=" + quoted(png) + ' ' + quoted(file);
      break;
  }
  command += " >" + quoted(fs::path(png).replace_extension(".log")) + " 2>&1";
  if (std::system(command.c_str()) != 0) return std::nullopt;
  return decodePng(png);
}

ScratchDirectory::ScratchDirectory() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("sinew_vector_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

ScratchDirectory::~ScratchDirectory() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

const char* extension(VectorFormat format) {
  switch (format) {
    case VectorFormat::Pdf: return ".pdf";
    case VectorFormat::Svg: return ".svg";
    case VectorFormat::Eps: return ".eps";
  }
  return "";
}

ErrorMessage writePage(VectorFormat format, const graphics::Page& page, const fs::path& file) {
  std::unique_ptr<VectorWriter> writer = makeVectorWriter(format);
  if (ErrorMessage error = writer->open(file.string())) return error;
  if (ErrorMessage error = writer->addPage(page)) return error;
  return writer->finish();
}

}  // namespace sinew::vector::testing
