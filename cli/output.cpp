#include "cli/output.h"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "cli/document_info.h"
#include "cli/bounding_box.h"
#include "files/output_file.h"
#include "raster/image_output.h"
#include "raster/render_to_file.h"
#include "vector/vector_writer.h"

namespace sinew::cli {

namespace {

// Why page `pageNumber` could not be rendered: its size, else (it could be) memory.
std::string renderFailure(const graphics::Page& page, int pageNumber) {
  std::string why = raster::whyCannotRender(page);
  return "cannot render page " + std::to_string(pageNumber) + ": " +
         (why.empty() ? "out of memory" : why);
}

// No output file: pages are rendered and dropped, as the contract says (so that a run without
// output costs what a run with output costs, less the writing).
class DiscardOutput final : public PageOutput {
 public:
  explicit DiscardOutput(const Options& o) : PageOutput(o) {}

 protected:
  std::string writePage(const graphics::Page& page, int) override {
    raster::renderBands(page, renderOptions(), [](const raster::Image&, int) { return true; });
    return {};
  }
  size_t workingSetBytes(const graphics::Page& page) const override {
    return raster::renderWorkingSetBytes(page, renderOptions());
  }
};

// -sDEVICE=nullpage: pages are dropped unrendered, as gs's nullpage device does.
class NullOutput final : public PageOutput {
 public:
  explicit NullOutput(const Options& o) : PageOutput(o) {}

 protected:
  std::string writePage(const graphics::Page&, int) override { return {}; }
};

// -sDEVICE=bbox: the bounding box of what each page paints, on standard error, as gs's bbox
// device prints it.
class BoundingBoxOutput final : public PageOutput {
 public:
  explicit BoundingBoxOutput(const Options& o) : PageOutput(o) {}

 protected:
  std::string writePage(const graphics::Page& page, int) override {
    std::fputs(boundingBoxComments(page).c_str(), stderr);
    return {};
  }
};

class RasterOutput final : public PageOutput {
 public:
  RasterOutput(const Options& o, raster::OutputFormat f) : PageOutput(o), format_(f) {}

 protected:
  std::string writePage(const graphics::Page& page, int pageNumber) override {
    raster::RenderOptions r = renderOptions();
    r.transparentBackground = format_.channels == raster::ChannelLayout::RGBA;
    raster::RenderToFileResult result =
        raster::renderToFile(page, r, pathForPage(pageNumber), format_);
    if (!result.rendered) return renderFailure(page, pageNumber);
    return result.error;
  }
  size_t workingSetBytes(const graphics::Page& page) const override {
    return raster::renderWorkingSetBytes(page, renderOptions());
  }

 private:
  raster::OutputFormat format_;
};

// Every page a frame of one animated GIF, written as it is shown; the file is renamed into place
// at the end, with the frames shown before an error.
class AnimationOutput final : public PageOutput {
 public:
  explicit AnimationOutput(const Options& o) : PageOutput(o), writer_(o.outputFile, o.fps) {}

 protected:
  std::string writePage(const graphics::Page& page, int pageNumber) override {
    raster::Image image = raster::renderPage(page, renderOptions());
    if (image.width == 0) return renderFailure(page, pageNumber);
    return writer_.addFrame(image);
  }
  size_t workingSetBytes(const graphics::Page& page) const override {
    return raster::renderWorkingSetBytes(page, renderOptions(), raster::Image::kChannels);
  }
  std::string finishOutput() override { return writer_.finish(); }

 private:
  raster::AnimationWriter writer_;
};

// The first file of the command line (not standard input), whose DSC comments name the document.
std::string firstInputFile(const Options& o) {
  std::vector<std::string> files = inputFiles(o);
  return files.empty() ? std::string() : files.front();
}

// PDF gathers every page in one file; SVG and EPS write one file per page.

class VectorOutput final : public PageOutput {
 public:
  VectorOutput(const Options& o, vector::VectorFormat f)
      : PageOutput(o), format_(f),
        info_(readDocumentInfo(firstInputFile(o), std::getenv("SOURCE_DATE_EPOCH"))) {}
  bool keepsStrokes() const override { return true; }

 protected:
  std::string writePage(const graphics::Page& page, int pageNumber) override {
    // A PDF named with %d is one file per page, as gs writes it.
    if (vector::holdsManyPages(format_) && !namesPages(options_.outputFile)) {
      if (!document_) {
        document_ = vector::makeVectorWriter(format_, options_.embedStandardFonts);
        document_->setDocumentInfo(info_);
        if (auto e = document_->open(options_.outputFile)) return *e;
      }
      if (auto e = document_->addPage(page)) return *e;
      return {};
    }
    auto writer = vector::makeVectorWriter(format_);
    writer->setDocumentInfo(info_);
    if (auto e = writer->open(pathForPage(pageNumber))) return *e;
    if (auto e = writer->addPage(page)) return *e;
    if (auto e = writer->finish()) return *e;
    return {};
  }
  std::string finishOutput() override {
    if (!document_) return {};
    auto e = document_->finish();
    return e ? *e : std::string();
  }

 private:
  vector::VectorFormat format_;
  vector::DocumentInfo info_;
  std::unique_ptr<vector::VectorWriter> document_;
};

// The printf conversion for the page number at `i` (%d, %3d, %03d): its length, else 0.
size_t pageConversionAt(const std::string& name, size_t i, int& width, bool& zeroPad) {
  size_t j = i + 1;
  zeroPad = j < name.size() && name[j] == '0';
  if (zeroPad) ++j;
  width = 0;
  while (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j])) && width < 100)
    width = width * 10 + (name[j++] - '0');
  return j < name.size() && name[j] == 'd' ? j + 1 - i : 0;
}

// A folder that is not there or cannot be written is found before the program runs, as gs
// refuses to start.
std::string whyCannotWrite(const std::string& outputFile) {
  if (outputFile == kStandardOutputName) return {};
  std::string path = files::resolveSymlinks(expandPageName(outputFile, 1));
  struct stat status;
  if (::stat(path.c_str(), &status) == 0) {
    if (S_ISDIR(status.st_mode)) return "cannot write " + outputFile + ": it is a folder";
    if (!S_ISREG(status.st_mode)) return ::access(path.c_str(), W_OK) == 0 ? "" : "cannot write " + outputFile + ": " + std::strerror(errno);
  }
  size_t slash = path.rfind('/');
  std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    return "cannot write " + outputFile + ": " + folder + ": " + std::strerror(errno);
  return {};
}

std::string extensionOf(const std::string& path) {
  size_t dot = path.rfind('.');
  if (dot == std::string::npos) return {};
  std::string e = path.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

bool namesPages(const std::string& name) {
  int width;
  bool zeroPad;
  for (size_t i = 0; i < name.size(); ++i) {
    if (name[i] != '%') continue;
    if (i + 1 < name.size() && name[i + 1] == '%') { ++i; continue; }
    if (pageConversionAt(name, i, width, zeroPad)) return true;
  }
  return false;
}

std::string expandPageName(const std::string& name, int pageNumber) {
  if (name == kStandardOutputName) return name;
  std::string out;
  bool replaced = false;
  for (size_t i = 0; i < name.size(); ++i) {
    int width;
    bool zeroPad;
    size_t length = name[i] == '%' && !replaced ? pageConversionAt(name, i, width, zeroPad) : 0;
    if (name[i] == '%' && i + 1 < name.size() && name[i + 1] == '%') {
      out += '%';  // %% is a %, as in printf
      ++i;
    } else if (length) {
      std::string number = std::to_string(pageNumber);
      if (static_cast<int>(number.size()) < width)
        number.insert(0, static_cast<size_t>(width) - number.size(), zeroPad ? '0' : ' ');
      out += number;
      i += length - 1;
      replaced = true;
    } else {
      out += name[i];
    }
  }
  return out;
}

std::unique_ptr<PageOutput> PageOutput::create(const Options& o, std::string& error) {
  if (o.device == "nullpage") return std::make_unique<NullOutput>(o);
  if (o.device == "bbox") return std::make_unique<BoundingBoxOutput>(o);
  if (o.outputFile.empty()) {
    if (o.device.empty()) return std::make_unique<DiscardOutput>(o);
    // As gs: a device that writes files needs a file to write.
    error = "device " + o.device + " requires an output file (-o PATH, or -o - for standard output)";
    return nullptr;
  }
  if (std::string why = whyCannotWrite(o.outputFile); !why.empty()) {
    error = why;
    return nullptr;
  }
  const bool toStdout = o.outputFile == kStandardOutputName;
  auto vectorFormat = !o.device.empty() ? vector::formatFromDeviceName(o.device)
                      : toStdout        ? std::nullopt
                                        : vector::formatFromExtension(o.outputFile);
  if (vectorFormat) return std::make_unique<VectorOutput>(o, *vectorFormat);
  std::optional<raster::OutputFormat> format;
  if (!o.device.empty()) {
    format = raster::formatForDevice(o.device);
    if (!format) {
      error = "unknown device " + o.device;
      return nullptr;
    }
  } else if (toStdout) {
    format = raster::formatForDevice("png16m");  // gs's default for files, and the contract's
  } else {
    format = raster::formatForPath(o.outputFile);
    if (!format) {
      error = "cannot tell the output format from the name " + o.outputFile + " (extension ." +
              extensionOf(o.outputFile) + "): name a device with -sDEVICE=";
      return nullptr;
    }
  }
  format->pngCompression = o.pngCompression;
  format->jpegQuality = o.jpegQuality;
  if (format->type == raster::FileType::GIF) return std::make_unique<AnimationOutput>(o);
  return std::make_unique<RasterOutput>(o, *format);
}

raster::RenderOptions PageOutput::renderOptions() const {
  raster::RenderOptions r;
  r.threads = threads_;
  r.antialias = options_.antialias;
  r.blend = options_.linearBlend ? raster::RenderOptions::Blend::Linear : raster::RenderOptions::Blend::Encoded;
  r.deadline = budget_.deadline;
  return r;
}

PageOutcome PageOutput::pageShown(const graphics::Page& page, const RenderBudget& budget) {
  ++pageNumber_;
  if (pageNumber_ < options_.firstPage) return PageOutcome::Done;
  if (options_.lastPage && pageNumber_ > options_.lastPage) return PageOutcome::Done;
  if (!error_.empty()) return PageOutcome::Done;
  budget_ = budget;
  // Fewer threads hold fewer bands (and give the same bytes): as many as the memory left allows.
  threads_ = options_.threads > 0 ? options_.threads : static_cast<int>(std::thread::hardware_concurrency());
  while (threads_ > 1 && workingSetBytes(page) > budget.bytesAvailable) threads_ /= 2;
  if (workingSetBytes(page) > budget.bytesAvailable) return PageOutcome::OutOfMemory;
  // As gs, output files are numbered from 1 whatever -dFirstPage is.
  std::string error = writePage(page, pageNumber_ - options_.firstPage + 1);
  // Past the deadline the renderer stops (and a file is not written); the job ends with timeout.
  if (std::chrono::steady_clock::now() > budget.deadline) return PageOutcome::OutOfTime;
  error_ = error;
  if (!error_.empty()) return PageOutcome::Failed;
  if (!options_.quiet && !options_.outputFile.empty()) std::fprintf(stderr, "Page %d\n", pageNumber_);
  return PageOutcome::Done;
}

std::string PageOutput::finish() {
  if (!error_.empty()) return error_;
  error_ = finishOutput();
  return error_;
}

std::string PageOutput::pathForPage(int pageNumber) const {
  return expandPageName(options_.outputFile, pageNumber);
}

}  // namespace sinew::cli
