// sinew as a library: run PostScript and receive its pages (docs/api.md).
//
//   sinew::Options options;
//   options.xResolution = options.yResolution = 150;
//   sinew::Interpreter interpreter(options);
//   interpreter.renderPagesTo(sinew::PixelFormat::RGBA8, [](sinew::Raster page) { ... });
//   sinew::RunResult result = interpreter.runFile("tiger.ps");
//   if (result.error) std::cerr << result.error->name << " in " << result.error->command << "\n";
//
// Each Interpreter keeps all of its state: several may run at once on different threads (one
// thread per interpreter at a time). Nothing here throws for a PostScript error; errors are
// values in RunResult. Options that cannot work (an unknown output format) throw
// std::invalid_argument.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#define SINEW_API __attribute__((visibility("default")))

namespace sinew {

inline constexpr int kVersionMajor = 0, kVersionMinor = 1, kVersionPatch = 0;
SINEW_API const char* version();  // "0.1.0"

// What a document may spend before its job ends (with VMerror, limitcheck or timeout). The
// defaults are those of the command line: safe for untrusted documents.
struct Budgets {
  double maxMemoryMB = 2048;                     // VM, display list and rendering together
  unsigned long long maxOperations = 2'000'000'000;  // 0: unlimited
  double timeoutSeconds = 600;                   // 0: unlimited
};

// A -dNAME=token or -sNAME=string switch: defined in systemdict, as Ghostscript does.
struct Definition {
  std::string name, value;
  bool isString = false;  // -s: value is a string; -d: value is scanned (true, 12, /name...)
};

struct Options {
  double xResolution = 72, yResolution = 72;  // pixels per inch
  double pageWidthPoints = 595, pageHeightPoints = 842;  // A4 unless the program sets it
  int widthPixels = 0, heightPixels = 0;  // a page size in pixels instead (both > 0), as -g
  // SAFER (the default): a program reads only the files it is run from, the paths below and
  // sinew's resources, and writes nothing. Off, it reads and writes any plain path.
  bool safer = true;
  std::vector<std::string> readablePaths;  // files, or folders ending in '/'
  // Folders readable under SAFER where a relative name not found from the current folder is
  // looked for, as the command line looks in sinew's resources (share/sinew: strokes/...).
  std::vector<std::string> resourceFolders;
  std::vector<std::string> fontSearchPath;  // searched for fonts and Fontmap files first
  Budgets budgets;
  int threads = 0;  // threads rendering each page; 0: all cores. The pixels are the same.
  bool antialias = true;
  bool linearBlend = false;  // blend edges in linear light instead of sRGB-encoded values
  bool transparentBackground = false;  // pages start transparent rather than opaque white
  bool draft = false;                  // skeletal strokes as their deformed rectangles
  bool quiet = true;                   // QUIET is true, font substitutions are not reported
  int firstPage = 1, lastPage = 0;     // pages outside these are not delivered (0: to the end)
  std::vector<Definition> definitions;
};

enum class PixelFormat {
  RGBA8,        // sRGB-encoded, 8 bits a sample
  RGBA16,       // sRGB-encoded, 16 bits a sample
  RGBAFloat32,  // linear light (Rec. 709 primaries), 32-bit floats, as EXR holds it
};

// A rendered page: width * height pixels of 4 samples (R, G, B, A), rows from the top, alpha
// premultiplied (with the default opaque background alpha is always full).
struct Raster {
  int width = 0, height = 0;
  double xResolution = 72, yResolution = 72;
  int pageNumber = 0;  // 1 for the first page the run showed
  PixelFormat format = PixelFormat::RGBA8;
  std::vector<uint8_t> bytes;  // samples in native byte order: uint8_t, uint16_t or float

  size_t bytesPerSample() const { return format == PixelFormat::RGBA8 ? 1 : format == PixelFormat::RGBA16 ? 2 : 4; }
  size_t rowBytes() const { return static_cast<size_t>(width) * 4 * bytesPerSample(); }
};

// The error that ended a job, as Ghostscript reports it.
struct Error {
  std::string name;     // "undefined", "typecheck", "timeout"...
  std::string command;  // the offending object, as the report writes it ("foo", "--add--")
  std::vector<std::string> operandStack;  // bottom first, each as the report writes it
  std::string report;   // the whole report ("Error: /undefined in foo\nOperand stack: ...")
  // The line (from 1) of the program run where the error happened: the line of the token being
  // executed (for an error inside a procedure, the line that called it); 0 when the error came
  // while another file was running (one the program ran), or from no file.
  int line = 0;
};

struct RunResult {
  std::optional<Error> error;  // set when an uncaught error (or a budget) ended the job
  std::string output;          // what the program wrote to standard output (unless streamed)
  std::string messages;        // what it wrote to standard error (unless streamed)
  int pages = 0;               // pages shown (delivered or not)
  std::string outputError;     // a page that could not be written or rendered, else empty
  bool quit = false;           // the program ran quit (or an error ended the session)
  bool ok() const { return !error && outputError.empty(); }
};

// Handlers are called on the thread running the job, in the middle of it: they must not throw.
using RasterHandler = std::function<void(Raster page)>;
using TextHandler = std::function<void(std::string_view text)>;
// An output file's bytes: the number of its page, or 0 for a document of many pages (PDF, GIF).
using FileHandler = std::function<void(int pageNumber, std::string bytes)>;

// A PostScript session. Runs are jobs in it, as the files of one command line are: what one
// run defines, the next sees. When a job ends with an error or quit, the session is over, as it
// is in Ghostscript, and the next run starts a fresh one with the same options. Budgets count
// per run.
class SINEW_API Interpreter {
 public:
  explicit Interpreter(Options options = {});
  ~Interpreter();
  Interpreter(Interpreter&&) noexcept;
  Interpreter& operator=(Interpreter&&) noexcept;

  const Options& options() const;

  // Where the pages of the following runs go (by default they are rendered and dropped).
  // Each page rendered in `format`, handed over on the calling thread as it is shown.
  void renderPagesTo(PixelFormat format, RasterHandler handler);
  // Written as the command line writes -o path (-sDEVICE=device): the format from the device
  // name or the extension (.png .tif .jpg .exr .gif .pdf .svg .eps), "%d" numbering pages of
  // one-page formats. Each run writes its own files; throws std::invalid_argument for an
  // unknown format.
  void writePagesTo(const std::string& path, const std::string& device = {});
  // As writePagesTo, but each file handed over as bytes instead of written where the caller
  // sees it: in page order, when the run ends. `format` is an extension ("png", "svg", "pdf",
  // "tif", "jpg", "exr", "gif", "eps") or a device name ("png16m", "pdfwrite"); throws
  // std::invalid_argument for an unknown one.
  void encodePagesTo(const std::string& format, FileHandler handler);
  void discardPages();
  // Only pages first..last (0: to the end) of the following runs are delivered, as
  // Options::firstPage and lastPage (which this replaces) say.
  void setPageRange(int first, int last);

  // Standard output and error streamed to handlers instead of gathered in RunResult.
  void streamOutputTo(TextHandler stdoutHandler, TextHandler stderrHandler = {});

  RunResult runFile(const std::string& path);  // the file is readable to itself under SAFER
  RunResult runString(std::string_view program);
  RunResult runStream(std::istream& in, const std::string& name = "%stream");

  void reset();  // a fresh session now

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sinew
