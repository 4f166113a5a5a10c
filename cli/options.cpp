#include "cli/options.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cstdint>

namespace sinew::cli {

namespace {

struct PaperSize {
  const char* name;
  double width, height;
};

// Ghostscript's paper names (points), the common ones.
const PaperSize kPaperSizes[] = {
    {"a4", 595, 842},      {"letter", 612, 792}, {"legal", 612, 1008}, {"a3", 842, 1190},
    {"a5", 420, 595},      {"a6", 297, 420},     {"b5", 501, 709},     {"ledger", 1224, 792},
    {"tabloid", 792, 1224}, {"11x17", 792, 1224}, {"executive", 540, 720}, {"a2", 1190, 1684},
    {"a1", 1684, 2384},    {"a0", 2384, 3370},
};

bool parseNumber(const std::string& s, double& out) {
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && !s.empty();
}

bool parseInt(const std::string& s, long long& out) {
  char* end = nullptr;
  out = std::strtoll(s.c_str(), &end, 10);
  return end && *end == '\0' && !s.empty();
}

// -dNAME=value and -sNAME=value switches.
// A search path as Ghostscript writes it, directories separated by ':' (empty parts skipped).
void appendSearchPath(std::vector<std::string>& path, const std::string& list) {
  size_t start = 0;
  while (start <= list.size()) {
    size_t end = list.find(':', start);
    if (end == std::string::npos) end = list.size();
    if (end > start) path.push_back(list.substr(start, end - start));
    start = end + 1;
  }
}

bool applySwitch(Options& o, const std::string& name, const std::string& value, bool hasValue, std::string& error) {
  long long n = 0;
  auto intValue = [&](long long lo, long long hi) {
    if (!parseInt(value, n) || n < lo || n > hi) {
      error = "bad value for " + name + ": " + value;
      return false;
    }
    return true;
  };
  if (name == "OutputFile") o.outputFile = value;
  else if (name == "DEVICE") o.device = value;
  else if (name == "PAPERSIZE") {
    for (const auto& p : kPaperSizes)
      if (value == p.name) {
        o.pageWidthPoints = p.width;
        o.pageHeightPoints = p.height;
        return true;
      }
    error = "unknown paper size " + value;
    return false;
  } else if (name == "EPSCrop") o.epsCrop = true;
  else if (name == "EPSFitPage") o.epsFitPage = true;
  else if (name == "FirstPage") { if (!intValue(1, 1 << 30)) return false; o.firstPage = static_cast<int>(n); }
  else if (name == "LastPage") { if (!intValue(1, 1 << 30)) return false; o.lastPage = static_cast<int>(n); }
  else if (name == "FONTPATH") appendSearchPath(o.fontSearchPath, value);
  else if (name == "SAFER") o.safer = true;
  else if (name == "NOSAFER" || name == "DELAYSAFER") o.safer = false;
  else if (name == "QUIET") o.quiet = true;
  else if (name == "TextAlphaBits" || name == "GraphicsAlphaBits") {
    if (!intValue(1, 4)) return false;
    if (n == 1) o.antialias = false;
  } else if (name == "BATCH" || name == "NOPAUSE" || name == "NOPROMPT" || name == "NODISPLAY" ||
             name == "NOINTERPOLATE" || name == "Interpolate") {
  } else if (!hasValue) {
    // Unknown -dNAME switches are accepted, as Ghostscript defines them as names for programs.
  }
  return true;
}

}  // namespace

void printUsage() {
  std::puts(
      "usage: sinew [options] [FILE ...]\n"
      "Runs PostScript programs; skeletal strokes extend stroke (see docs/).\n"
      "  -o PATH, -sOutputFile=PATH   output (.png .exr .tif .jpg .gif .pdf .svg .eps; %d numbers pages)\n"
      "  -sDEVICE=NAME                format by device name (png16m, pngalpha, png48, gif, pdfwrite, svg, eps2write...)\n"
      "  -r DPI, -rXxY                resolution (default 72)\n"
      "  -gWxH                        page size in device pixels\n"
      "  -sPAPERSIZE=a4|letter|...    page size by name (default a4)\n"
      "  -dEPSCrop                    crop each page to the %%BoundingBox\n"
      "  -dEPSFitPage                 scale and centre each EPS file's %%BoundingBox on the page\n"
      "  -dFirstPage=N -dLastPage=N   write only those pages\n"
      "  -q                           quiet\n"
      "  -sFONTPATH=DIR:DIR, -IDIR    search these folders for fonts and Fontmap files first\n"
      "  -dSAFER (default) / -dNOSAFER file access policy\n"
      "  -dTextAlphaBits=N -dGraphicsAlphaBits=N   1 turns antialiasing off\n"
      "  --blend encoded|linear       blend edges in sRGB values (default) or linear light\n"
      "  --interactive                the interactive executive even when stdin is not a terminal\n"
      "  --draft                      draw skeletal strokes as their deformed reference rectangles\n"
      "  --no-embed-standard-fonts    PDF: name the standard 35 fonts instead of embedding them\n"
      "  --fps N                      frame rate of an animated GIF, 1 to 50 (default 12)\n"
      "  --threads N                  rendering threads (default: all cores)\n"
      "  --max-memory MB, --max-ops N, --timeout S   resource budgets (defaults 2048 MB,\n"
      "                               2e9 operations, 600 s; 0 ops or 0 s: unlimited)\n"
      "  -h, --help; --version");
}

size_t memoryLimitBytes(const Options& options) {
  const double bytes = options.maxMemoryMB * 1024 * 1024;
  // The largest double below 2^64 converts exactly; anything from 2^64 up would wrap.
  constexpr double kSaturated = 18446744073709549568.0;
  return bytes >= kSaturated ? SIZE_MAX : static_cast<size_t>(bytes);
}

std::optional<Options> parseOptions(int argc, char** argv, std::string& error) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&](std::string& out) {
      if (i + 1 >= argc) {
        error = "missing value after " + a;
        return false;
      }
      out = argv[++i];
      return true;
    };
    std::string v;
    double num = 0;
    long long n = 0;
    if (a == "-" ) o.files.push_back(a);
    else if (a == "-h" || a == "--help") o.help = true;
    else if (a == "--version") o.version = true;
    else if (a == "-q") o.quiet = true;
    else if (a == "-o") { if (!next(o.outputFile)) return std::nullopt; }
    else if (a.rfind("-I", 0) == 0) {
      // -Idir or -I dir, as in Ghostscript.
      std::string list = a.substr(2);
      if (list.empty() && !next(list)) return std::nullopt;
      appendSearchPath(o.fontSearchPath, list);
    }
    else if (a == "--blend") {
      if (!next(v)) return std::nullopt;
      if (v == "linear") o.linearBlend = true;
      else if (v == "encoded") o.linearBlend = false;
      else { error = "--blend takes encoded or linear"; return std::nullopt; }
    } else if (a == "--draft") o.draft = true;
    else if (a == "--no-embed-standard-fonts") o.embedStandardFonts = false;
    else if (a == "--interactive") o.interactive = true;
    else if (a == "--fps") {
      // GIF delays are whole hundredths of a second, and players show delays under 2/100 s
      // as 1/10 s: beyond 50 frames per second a GIF would play slower, not faster.
      if (!next(v)) return std::nullopt;
      if (!parseInt(v, n) || n < 1 || n > 50) {
        error = "bad value for --fps: " + v + " (a whole number of frames per second, 1 to 50)";
        return std::nullopt;
      }
      o.fps = static_cast<int>(n);
    } else if (a == "--threads" || a == "--max-ops") {
      if (!next(v) || !parseInt(v, n) || n < 0) {
        error = "bad value for " + a;
        return std::nullopt;
      }
      if (a == "--threads") o.threads = static_cast<int>(std::min<long long>(n, 256));
      else o.maxOperations = static_cast<unsigned long long>(n);
    } else if (a == "--max-memory" || a == "--timeout") {
      if (!next(v) || !parseNumber(v, num) || !(num > 0 || (a == "--timeout" && num == 0))) {
        error = "bad value for " + a;
        return std::nullopt;
      }
      if (a == "--max-memory") o.maxMemoryMB = num;
      else o.timeoutSeconds = num;
    } else if (a.rfind("-r", 0) == 0) {
      std::string spec = a.size() > 2 ? a.substr(2) : (next(v) ? v : "");
      size_t x = spec.find('x');
      double rx, ry;
      if (x == std::string::npos ? !(parseNumber(spec, rx) && (ry = rx, true))
                                 : !(parseNumber(spec.substr(0, x), rx) && parseNumber(spec.substr(x + 1), ry))) {
        error = "bad resolution " + spec;
        return std::nullopt;
      }
      if (!(rx > 0 && ry > 0 && rx <= 10000 && ry <= 10000)) {
        error = "resolution out of range: " + spec;
        return std::nullopt;
      }
      o.xResolution = rx;
      o.yResolution = ry;
    } else if (a.rfind("-g", 0) == 0) {
      std::string spec = a.substr(2);
      size_t x = spec.find('x');
      long long w, h;
      if (x == std::string::npos || !parseInt(spec.substr(0, x), w) || !parseInt(spec.substr(x + 1), h) ||
          w < 1 || h < 1 || w > 1 << 18 || h > 1 << 18) {
        error = "bad page size " + a;
        return std::nullopt;
      }
      o.widthPixels = static_cast<int>(w);
      o.heightPixels = static_cast<int>(h);
    } else if (a.rfind("-d", 0) == 0 || a.rfind("-s", 0) == 0) {
      std::string body = a.substr(2);
      size_t eq = body.find('=');
      std::string name = body.substr(0, eq), value = eq == std::string::npos ? "" : body.substr(eq + 1);
      if (name.empty()) { error = "bad switch " + a; return std::nullopt; }
      if (!applySwitch(o, name, value, eq != std::string::npos, error)) return std::nullopt;
      bool isString = a[1] == 's';
      o.definitions.push_back({name, eq == std::string::npos ? "true" : value, isString});
    } else if (a.size() > 1 && a[0] == '-') {
      error = "unknown option " + a;
      return std::nullopt;
    } else {
      o.files.push_back(a);
    }
  }
  return o;
}

}  // namespace sinew::cli
