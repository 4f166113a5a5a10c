// The command line of ../shared/spec/command-line.md, parsed.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace sinew::cli {

struct Options {
  std::vector<std::string> files;
  std::string outputFile;
  std::string device;
  double xResolution = 72, yResolution = 72;
  int widthPixels = 0, heightPixels = 0;
  double pageWidthPoints = 595, pageHeightPoints = 842;
  bool epsCrop = false;
  bool epsFitPage = false;  // scale and centre each EPS file's bounding box on the page
  int firstPage = 1, lastPage = 0;  // 0: to the end
  bool quiet = false;
  bool safer = true;
  bool antialias = true;
  bool linearBlend = false;
  bool draft = false;
  bool embedStandardFonts = true;  // PDF: embed the standard 35 (subset), or name them only
  int fps = 12;
  int threads = 0;
  // Safe defaults for untrusted documents: every job ends. A runaway loop runs about 2e9
  // operations (tens of seconds) before limitcheck; 0 turns the operation budget or the
  // timeout off.
  double maxMemoryMB = 2048;
  unsigned long long maxOperations = 2'000'000'000;
  double timeoutSeconds = 600;
  // -sFONTPATH=dir1:dir2 and -Idir: searched for fonts and Fontmap files, in that order, before
  // the fonts installed on the system.
  std::vector<std::string> fontSearchPath;
  bool interactive = false;  // --interactive: the executive even without a terminal
  bool help = false, version = false;
  // -dNAME[=token] and -sNAME=string, defined in systemdict as Ghostscript does.
  struct Definition {
    std::string name, value;
    bool isString;
  };
  std::vector<Definition> definitions;
};

// --max-memory in bytes; a budget too large for size_t (2^44 MB or more) saturates to no limit
// rather than wrapping.
size_t memoryLimitBytes(const Options& options);

// Parses argv; on a bad command line returns nullopt and sets `error`.
std::optional<Options> parseOptions(int argc, char** argv, std::string& error);

void printUsage();

}  // namespace sinew::cli
