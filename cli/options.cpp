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

// Ghostscript's paper names and sizes in points, as gs_statd.ps defines them.
const PaperSize kPaperSizes[] = {
    {"11x17", 792, 1224},  {"a3", 842, 1191},      {"a4", 595, 842},       {"a4small", 595, 842},
    {"ledger", 1224, 792}, {"legal", 612, 1008},   {"letter", 612, 792},   {"lettersmall", 612, 792},
    {"note", 612, 792},    {"a0", 2384, 3370},     {"a1", 1684, 2384},     {"a2", 1191, 1684},
    {"a5", 420, 595},      {"a6", 297, 420},       {"a7", 210, 297},       {"a8", 148, 210},
    {"a9", 105, 148},      {"a10", 73, 105},       {"isob0", 2835, 4008},  {"b0", 2835, 4008},
    {"isob1", 2004, 2835}, {"b1", 2004, 2835},     {"isob2", 1417, 2004},  {"b2", 1417, 2004},
    {"isob3", 1001, 1417}, {"b3", 1001, 1417},     {"isob4", 709, 1001},   {"b4", 709, 1001},
    {"isob5", 499, 709},   {"b5", 499, 709},       {"isob6", 354, 499},    {"b6", 354, 499},
    {"jisb0", 2920, 4127}, {"jisb1", 2064, 2920},  {"jisb2", 1460, 2064},  {"jisb3", 1032, 1460},
    {"jisb4", 729, 1032},  {"jisb5", 516, 729},    {"jisb6", 363, 516},    {"c0", 2599, 3677},
    {"c1", 1837, 2599},    {"c2", 1298, 1837},     {"c3", 918, 1298},      {"c4", 649, 918},
    {"c5", 459, 649},      {"c6", 323, 459},       {"archE", 2592, 3456},  {"archD", 1728, 2592},
    {"archC", 1296, 1728}, {"archB", 864, 1296},   {"archA", 648, 864},    {"flsa", 612, 936},
    {"flse", 612, 936},    {"halfletter", 396, 612}, {"pa4", 595, 792},    {"hagaki", 283, 420},
    {"ANSI_A", 612, 792},  {"ANSI_B", 792, 1224},  {"tabloid", 792, 1224}, {"ANSI_C", 1224, 1585},
    {"ANSI_D", 1585, 2448}, {"ANSI_E", 2448, 3168}, {"ANSI_F", 2016, 2880},
};

// Ghostscript switches (Use.htm) that change what gs does and that sinew does not implement:
// each is named in a warning rather than silently accepted.
const char* const kUnimplementedSwitches[] = {
    "NOCACHE", "NOBIND", "DELAYBIND", "NOGC", "NOPLATFONTS", "NOFONTMAP", "NOFONTPATH",
    "NOCCFONTS", "NONATIVEFONTMAP", "DOINTERPOLATE", "NOTRANSPARENCY", "NOOUTERSAVE", "ORIENT1",
    "WRITESYSTEMDICT", "NOCIE", "NOSUBSTDEVICECOLORS", "NOMEDIAATTRS", "NOPSICC", "STRICT",
    "UseCropBox", "UseArtBox", "UseBleedBox", "UseTrimBox", "PDFFitPage", "PSFitPage", "FitPage",
    "Printed", "ShowAnnots", "ShowAcroForm", "CompatibilityLevel", "PDFSETTINGS",
    "AutoRotatePages", "ColorConversionStrategy", "ProcessColorModel", "UseCIEColor", "MaxBitmap",
    "BufferSpace", "BandHeight", "BandWidth", "BandBufferSpace", "NumRenderingThreads",
    "AlignToPixels", "GridFitTT", "UseFastColor", "SimulateOverprint", "Overprint", "BlackText",
    "BlackVector", "TextFormat", "PageList", "CenterPages", "QFactor", "MinFeatureSize",
    "SubsetFonts", "EmbedAllFonts", "ICCProfilesDir", "DefaultRGBProfile", "DefaultGrayProfile",
    "DefaultCMYKProfile", "OutputICCProfile", "FONTMAP", "SUBSTFONT", "GenericResourceDir",
    "FontResourceDir", "COLORSCREEN", "DITHERPPI", "MaxSeparations", "SeparationColorNames",
    "InterpolateControl", "DOPS", "NOPAGEPROMPT", "LOCALFONTS", "PDFPassword", "PDFSTOPONERROR",
    "FirstPageNumber"};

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

bool setPaperSize(Options& o, const std::string& name, std::string& error) {
  for (const auto& p : kPaperSizes)
    if (name == p.name) {
      o.pageWidthPoints = p.width;
      o.pageHeightPoints = p.height;
      return true;
    }
  error = "unknown paper size " + name + " (sinew -h lists them)";
  return false;
}

bool isUnimplementedSwitch(const std::string& name) {
  for (const char* known : kUnimplementedSwitches)
    if (name == known) return true;
  return false;
}

// -dNAME=value and -sNAME=value switches that sinew acts on; the others only define NAME.
bool applySwitch(Options& o, const std::string& arg, const std::string& name, const std::string& value,
                 std::string& error) {
  long long n = 0;
  double number = 0;
  auto intValue = [&](long long lo, long long hi) {
    if (!parseInt(value, n) || n < lo || n > hi) {
      error = "bad value for " + name + ": " + value;
      return false;
    }
    return true;
  };
  auto pointsValue = [&](double& out) {
    if (!parseNumber(value, number) || !(number > 0 && number < 1e6)) {
      error = "bad value for " + name + ": " + value;
      return false;
    }
    out = number;
    o.widthPixels = o.heightPixels = 0;
    return true;
  };
  if (name == "OutputFile") o.outputFile = value;
  else if (name == "DEVICE") o.device = value;
  else if (name == "PAPERSIZE") return setPaperSize(o, value, error);
  else if (name == "EPSCrop") o.epsCrop = true;
  else if (name == "EPSFitPage") o.epsFitPage = true;
  else if (name == "FIXEDMEDIA") o.fixedMedia = true;
  else if (name == "DEVICEWIDTHPOINTS") return pointsValue(o.pageWidthPoints);
  else if (name == "DEVICEHEIGHTPOINTS") return pointsValue(o.pageHeightPoints);
  else if (name == "DEVICEXRESOLUTION" || name == "DEVICEYRESOLUTION") {
    if (!parseNumber(value, number) || !(number > 0 && number <= 10000)) {
      error = "bad value for " + name + ": " + value;
      return false;
    }
    (name == "DEVICEXRESOLUTION" ? o.xResolution : o.yResolution) = number;
    o.resolutionGiven = true;
  } else if (name == "JPEGQ") { if (!intValue(0, 100)) return false; o.jpegQuality = static_cast<int>(n); }
  else if (name == "PNGCompression") { if (!intValue(0, 9)) return false; o.pngCompression = static_cast<int>(n); }
  else if (name == "DownScaleFactor") { if (!intValue(1, 8)) return false; o.downScaleFactor = static_cast<int>(n); }
  else if (name == "FirstPage") { if (!intValue(1, 1 << 30)) return false; o.firstPage = static_cast<int>(n); }
  else if (name == "LastPage") { if (!intValue(1, 1 << 30)) return false; o.lastPage = static_cast<int>(n); }
  else if (name == "FONTPATH") appendSearchPath(o.fontSearchPath, value);
  else if (name == "SAFER" || name == "PARANOIDSAFER") o.safer = true;
  else if (name == "NOSAFER" || name == "DELAYSAFER") o.safer = false;
  else if (name == "QUIET") o.quiet = true;
  else if (name == "stdout") {
    if (value != "%stderr") { error = "-sstdout= takes only %stderr"; return false; }
    o.programOutputToStderr = true;
  } else if (name == "TextAlphaBits" || name == "GraphicsAlphaBits") {
    if (!intValue(1, 4)) return false;
    if (n == 1) o.antialias = false;
  } else if (isUnimplementedSwitch(name)) {
    o.warnings.push_back(arg + " is a Ghostscript switch sinew does not implement: ignored");
  }
  // Other names (BATCH, NOPAUSE, NOPROMPT, NODISPLAY, NOINTERPOLATE, a program's own) are only
  // defined in systemdict, as Ghostscript defines them.
  return true;
}

// Ghostscript's single-letter switches for its own debugging and memory (-Z, -K, -M, -N, -A,
// -E, -B, -u): accepted with a warning.
bool isUnimplementedLetterSwitch(const std::string& a) {
  return a.size() >= 2 && a[0] == '-' && std::strchr("ZKMNAEBu", a[1]) != nullptr;
}

}  // namespace

void printUsage() {
  std::puts(
      "usage: sinew [options] [FILE ...]      (FILE - is standard input)\n"
      "       sinew test [options] FILES|DIRS  (runs PostScript tests; sinew test --help)\n"
      "       sinew batch [options] FILES|DIRS (renders many files at once; sinew batch --help)\n"
      "       sinew serve [options]            (the browser editor on 127.0.0.1:8080; sinew serve --help)\n"
      "Runs PostScript programs; skeletal strokes extend stroke (see docs/).\n"
      "  -o PATH, -sOutputFile=PATH   output (.png .exr .tif .jpg .gif .pdf .svg .eps); %d numbers\n"
      "                               pages from 1, %% is %; - or %stdout: standard output\n"
      "  -sDEVICE=NAME                format by device name (png16m, pngalpha, png48, pnggray, pngmono,\n"
      "                               jpeg, jpeggray, tiff24nc, gif, pdfwrite, svg, eps2write, nullpage, bbox)\n"
      "  -c CODE...                   run PostScript given here (up to the next switch); -f FILE ends it\n"
      "  -- FILE ARGS...              run FILE with the rest in the array ARGUMENTS\n"
      "  -r DPI, -rXxY                resolution (default 72)\n"
      "  -gWxH                        page size in device pixels\n"
      "  -sPAPERSIZE=NAME             page size by name (default a4; names below)\n"
      "  -dDEVICEWIDTHPOINTS=W -dDEVICEHEIGHTPOINTS=H   page size in points\n"
      "  -dFIXEDMEDIA                 setpagedevice cannot change the page size\n"
      "  -dEPSCrop                    crop the page to the first file's %%BoundingBox\n"
      "  -dEPSFitPage                 scale and centre each EPS file's %%BoundingBox on the page\n"
      "  -dFirstPage=N -dLastPage=N   write only those pages\n"
      "  -dPNGCompression=0..9        zlib level of PNG files (default 6)\n"
      "  -dJPEGQ=0..100               JPEG quality (default 92)\n"
      "  -dDownScaleFactor=N          write at the resolution divided by N (1 to 8)\n"
      "  -q, -dQUIET                  quiet\n"
      "  -sFONTPATH=DIR:DIR           search these folders for fonts and Fontmap files first\n"
      "  -IDIR, -P                    search DIR (-P: the current folder first) for run and file,\n"
      "                               and for fonts\n"
      "  -dSAFER (default) / -dNOSAFER file access policy\n"
      "  --permit-file-read=PATH, --permit-file-write=PATH   under SAFER, allow PATH (DIR/: all in it)\n"
      "  -sstdout=%stderr             the program's own output (print, =) to standard error\n"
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
  std::string line = "Paper sizes:";
  for (const auto& p : kPaperSizes) {
    if (line.size() + std::strlen(p.name) + 1 > 78) {
      std::puts(line.c_str());
      line = " ";
    }
    line += " ";
    line += p.name;
  }
  std::puts(line.c_str());
}

namespace {

// What one argument is, for the loop below: a value it takes from the next argument is read
// through `next`.
class Parser {
 public:
  Parser(int argc, char** argv) : argc_(argc), argv_(argv) {}
  std::optional<Options> run(std::string& error);

 private:
  bool next(const std::string& a, std::string& out) {
    if (i_ + 1 >= argc_) {
      error_ = "missing value after " + a;
      return false;
    }
    out = argv_[++i_];
    return true;
  }
  bool longOption(const std::string& a);
  bool gsSwitch(const std::string& a);
  bool resolution(const std::string& a);
  bool pageSize(const std::string& a);

  int argc_;
  char** argv_;
  int i_ = 1;
  Options o_;
  std::string error_;
  bool inCode_ = false;  // after -c, until the next switch
};

bool Parser::longOption(const std::string& a) {
  std::string v;
  double num = 0;
  long long n = 0;
  if (a == "--help") o_.help = true;
  else if (a == "--version") o_.version = true;
  else if (a.rfind("--permit-file-read=", 0) == 0) appendSearchPath(o_.permitRead, a.substr(19));
  else if (a.rfind("--permit-file-write=", 0) == 0) appendSearchPath(o_.permitWrite, a.substr(20));
  else if (a.rfind("--permit-file-all=", 0) == 0) {
    appendSearchPath(o_.permitRead, a.substr(18));
    appendSearchPath(o_.permitWrite, a.substr(18));
  } else if (a == "--blend") {
    if (!next(a, v)) return false;
    if (v == "linear") o_.linearBlend = true;
    else if (v == "encoded") o_.linearBlend = false;
    else { error_ = "--blend takes encoded or linear"; return false; }
  } else if (a == "--draft") o_.draft = true;
  else if (a == "--no-embed-standard-fonts") o_.embedStandardFonts = false;
  else if (a == "--interactive") o_.interactive = true;
  else if (a == "--fps") {
    // GIF delays are whole hundredths of a second, and players show delays under 2/100 s
    // as 1/10 s: beyond 50 frames per second a GIF would play slower, not faster.
    if (!next(a, v)) return false;
    if (!parseInt(v, n) || n < 1 || n > 50) {
      error_ = "bad value for --fps: " + v + " (a whole number of frames per second, 1 to 50)";
      return false;
    }
    o_.fps = static_cast<int>(n);
  } else if (a == "--threads" || a == "--max-ops") {
    if (!next(a, v) || !parseInt(v, n) || n < 0) {
      error_ = "bad value for " + a;
      return false;
    }
    if (a == "--threads") o_.threads = static_cast<int>(std::min<long long>(n, 256));
    else o_.maxOperations = static_cast<unsigned long long>(n);
  } else if (a == "--max-memory" || a == "--timeout") {
    if (!next(a, v) || !parseNumber(v, num) || !(num > 0 || (a == "--timeout" && num == 0))) {
      error_ = "bad value for " + a;
      return false;
    }
    if (a == "--max-memory") o_.maxMemoryMB = num;
    else o_.timeoutSeconds = num;
  } else {
    error_ = "unknown option " + a;
    return false;
  }
  return true;
}

bool Parser::resolution(const std::string& a) {
  std::string v;
  std::string spec = a.size() > 2 ? a.substr(2) : (next(a, v) ? v : "");
  size_t x = spec.find('x');
  double rx, ry;
  if (x == std::string::npos ? !(parseNumber(spec, rx) && (ry = rx, true))
                             : !(parseNumber(spec.substr(0, x), rx) && parseNumber(spec.substr(x + 1), ry))) {
    error_ = "bad resolution " + spec;
    return false;
  }
  if (!(rx > 0 && ry > 0 && rx <= 10000 && ry <= 10000)) {
    error_ = "resolution out of range: " + spec;
    return false;
  }
  o_.xResolution = rx;
  o_.yResolution = ry;
  o_.resolutionGiven = true;
  return true;
}

bool Parser::pageSize(const std::string& a) {
  std::string spec = a.substr(2);
  size_t x = spec.find('x');
  long long w, h;
  if (x == std::string::npos || !parseInt(spec.substr(0, x), w) || !parseInt(spec.substr(x + 1), h) ||
      w < 1 || h < 1 || w > 1 << 18 || h > 1 << 18) {
    error_ = "bad page size " + a;
    return false;
  }
  o_.widthPixels = static_cast<int>(w);
  o_.heightPixels = static_cast<int>(h);
  return true;
}

// -dNAME[=value], -sNAME=value, and -DNAME, -SNAME as gs spells them too.
bool Parser::gsSwitch(const std::string& a) {
  std::string body = a.substr(2);
  size_t eq = body.find('=');
  if (eq == std::string::npos) eq = body.find('#');  // gs accepts -dNAME#value
  std::string name = body.substr(0, eq), value = eq == std::string::npos ? "" : body.substr(eq + 1);
  if (name.empty()) { error_ = "bad switch " + a; return false; }
  bool isString = a[1] == 's' || a[1] == 'S';
  if (isString && eq == std::string::npos) { error_ = "-s" + name + " needs =value"; return false; }
  if (!applySwitch(o_, a, name, value, error_)) return false;
  o_.definitions.push_back({name, eq == std::string::npos ? "true" : value, isString});
  return true;
}

std::optional<Options> Parser::run(std::string& error) {
  for (; i_ < argc_; ++i_) {
    std::string a = argv_[i_];
    bool isSwitch = a.size() > 1 && a[0] == '-';
    if (inCode_ && !isSwitch) {
      // -c: the arguments up to the next switch are PostScript, run as one piece.
      o_.inputs.back().text += " " + a;
      continue;
    }
    inCode_ = false;
    std::string v;
    bool ok = true;
    if (a == "-") o_.inputs.push_back({Input::Kind::File, a});
    else if (!isSwitch) o_.inputs.push_back({Input::Kind::File, a});
    else if (a == "-c") { o_.inputs.push_back({Input::Kind::Code, ""}); inCode_ = true; }
    else if (a == "-f") {}
    else if (a.rfind("-f", 0) == 0) o_.inputs.push_back({Input::Kind::File, a.substr(2)});
    else if (a == "--" || a == "-+") {
      // gs: the next argument is the file, the rest are its ARGUMENTS, whatever they look like.
      ok = next(a, v);
      o_.inputs.push_back({Input::Kind::File, v});
      for (++i_; i_ < argc_; ++i_) o_.arguments.push_back(argv_[i_]);
    } else if (a == "-h" || a == "-?") o_.help = true;
    else if (a == "-q") o_.quiet = true;
    else if (a == "-o") ok = next(a, o_.outputFile);
    else if (a == "-P") o_.librarySearchPath.insert(o_.librarySearchPath.begin(), ".");
    else if (a == "-P-") {}
    else if (a.rfind("-I", 0) == 0) {
      // -Idir or -I dir, as in Ghostscript: library files, and fonts.
      std::string list = a.substr(2);
      ok = !list.empty() || next(a, list);
      appendSearchPath(o_.fontSearchPath, list);
      appendSearchPath(o_.librarySearchPath, list);
    } else if (a.rfind("--", 0) == 0) ok = longOption(a);
    else if (a.rfind("-r", 0) == 0) ok = resolution(a);
    else if (a.rfind("-g", 0) == 0) ok = pageSize(a);
    else if (std::strchr("dDsS", a[1])) ok = gsSwitch(a);
    else if (isUnimplementedLetterSwitch(a)) {
      o_.warnings.push_back(a + " is a Ghostscript switch sinew does not implement: ignored");
      if (a.size() == 2 && a[1] == 'u') ++i_;  // -u NAME
    } else {
      error_ = "unknown option " + a;
      ok = false;
    }
    if (!ok) {
      error = error_;
      return std::nullopt;
    }
  }
  // Ghostscript's names for standard output become one.
  if (o_.outputFile == "-" || o_.outputFile == "%stdout" || o_.outputFile == "%stdout%")
    o_.outputFile = kStandardOutputName;
  if (o_.outputFile == kStandardOutputName) o_.programOutputToStderr = true;
  return o_;
}

}  // namespace

std::optional<Options> parseOptions(int argc, char** argv, std::string& error) {
  return Parser(argc, argv).run(error);
}

std::vector<std::string> inputFiles(const Options& options) {
  std::vector<std::string> files;
  for (const Input& input : options.inputs)
    if (input.kind == Input::Kind::File && input.text != "-") files.push_back(input.text);
  return files;
}

}  // namespace sinew::cli
