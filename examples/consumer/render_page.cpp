// Renders a PostScript program given on the command line (or a built-in one), reports what it
// printed and the ink on each page, and writes the pages to the files named by the optional
// second argument (any format the sinew command writes: page-%d.png, doc.pdf, page-%d.tif...).
#include <cstdio>
#include <string>

#include <sinew/sinew.h>

int main(int argc, char** argv) {
  std::string program = argc > 1 ? argv[1] : "0 0 1 setrgbcolor 100 100 200 200 rectfill (drawn) print showpage";
  sinew::Options options;
  options.xResolution = options.yResolution = 50;
  sinew::Interpreter interpreter(options);
  interpreter.renderPagesTo(sinew::PixelFormat::RGBA8, [](sinew::Raster page) {
    size_t inked = 0;
    for (size_t i = 0; i < page.bytes.size(); i += 4) inked += page.bytes[i] != 255 || page.bytes[i + 1] != 255;
    std::printf("page %d: %d x %d, %zu inked pixels\n", page.pageNumber, page.width, page.height, inked);
  });
  sinew::RunResult result = interpreter.runString(program);
  std::printf("printed: %s\n", result.output.c_str());
  if (result.error) {
    std::printf("error: /%s in %s\n", result.error->name.c_str(), result.error->command.c_str());
    return 1;
  }
  if (argc > 2) {
    interpreter.writePagesTo(argv[2]);
    result = interpreter.runString(program);
    if (!result.ok()) {
      std::printf("cannot write %s: %s\n", argv[2], result.outputError.c_str());
      return 1;
    }
  }
  std::printf("sinew %s\n", sinew::version());
  return 0;
}
