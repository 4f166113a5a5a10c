// The command line of ../shared/spec/command-line.md, parsed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "files/output_file.h"

namespace sinew::cli {

// What the command line runs, in order: files (`-` is standard input) and `-c` code.
struct Input {
  enum class Kind { File, Code } kind = Kind::File;
  std::string text;  // the file name, or the PostScript code
};

// The names Ghostscript gives standard output as an output file (-o -, %stdout, %stdout%) all
// become this one, which files::OutputFile writes to file descriptor 1.
inline constexpr const char* kStandardOutputName = files::kStandardOutput;

struct Options {
  std::vector<Input> inputs;
  std::vector<std::string> arguments;  // after `-- FILE`: ARGUMENTS in userdict, as gs defines it
  std::string outputFile;  // kStandardOutputName for standard output
  std::string device;
  double xResolution = 72, yResolution = 72;
  bool resolutionGiven = false;  // -r: else the bbox device measures at 4000 dpi, as gs's
  int widthPixels = 0, heightPixels = 0;
  double pageWidthPoints = 595, pageHeightPoints = 842;
  bool epsCrop = false;
  bool epsFitPage = false;  // scale and centre each EPS file's bounding box on the page
  int firstPage = 1, lastPage = 0;  // 0: to the end
  bool fixedMedia = false;          // -dFIXEDMEDIA: setpagedevice cannot change the page size
  int jpegQuality = 92;             // -dJPEGQ
  int pngCompression = 6;           // -dPNGCompression: zlib level, 0 to 9
  int downScaleFactor = 1;          // -dDownScaleFactor: the output resolution is -r over it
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
  // -Idir and -P (the current folder first): where run and file look for relative names,
  // readable under SAFER, as Ghostscript's library path.
  std::vector<std::string> librarySearchPath;
  // --permit-file-read=, --permit-file-write=: paths (a folder when it ends in /) SAFER allows.
  std::vector<std::string> permitRead, permitWrite;
  // Ghostscript switches sinew accepts but does not implement: one warning line each.
  std::vector<std::string> warnings;
  bool programOutputToStderr = false;  // -sstdout=%stderr, and implied by output to stdout
  bool interactive = false;  // --interactive: the executive even without a terminal
  bool help = false, version = false;
  // -dNAME[=token] and -sNAME=string, defined in systemdict as Ghostscript does.
  struct Definition {
    std::string name, value;
    bool isString;
  };
  std::vector<Definition> definitions;
};

// The files named on the command line (standard input excluded).
std::vector<std::string> inputFiles(const Options& options);

// Parses argv; on a bad command line returns nullopt and sets `error`.
std::optional<Options> parseOptions(int argc, char** argv, std::string& error);

void printUsage();

}  // namespace sinew::cli
