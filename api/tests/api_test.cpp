// The public API (include/sinew/sinew.h) as a program that links libsinew sees it.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sinew/sinew.h"

namespace {

namespace fs = std::filesystem;

// One page 2 x 1 inches: the left inch blue, the right one white.
const char* const kBluePage = "<< /PageSize [144 72] >> setpagedevice 0 0 1 setrgbcolor 0 0 72 72 rectfill showpage";

fs::path freshFolder(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("sinew-api-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string fileStart(const fs::path& p, size_t n) {
  std::ifstream in(p, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  s.resize(static_cast<size_t>(in.gcount()));
  return s;
}

TEST(Api, RunCapturesStandardOutputAndError) {
  sinew::Interpreter interpreter;
  sinew::RunResult r = interpreter.runString("(hello) print 1 2 add = (%stderr) (w) file (note) writestring");
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.output, "hello3\n");
  EXPECT_EQ(r.messages, "note");
  EXPECT_FALSE(r.quit);
  EXPECT_STREQ(sinew::version(), "0.1.0");
}

TEST(Api, OutputCanBeStreamed) {
  sinew::Interpreter interpreter;
  std::string streamed;
  interpreter.streamOutputTo([&](std::string_view s) { streamed += s; });
  sinew::RunResult r = interpreter.runString("1 1 3 { = } for");
  EXPECT_EQ(streamed, "1\n2\n3\n");
  EXPECT_EQ(r.output, "");
}

TEST(Api, ErrorIsAValueAndEndsTheSession) {
  sinew::Interpreter interpreter;
  ASSERT_TRUE(interpreter.runString("/kept 1 def").ok());
  EXPECT_EQ(interpreter.runString("kept =").output, "1\n");  // runs share a session
  sinew::RunResult r = interpreter.runString("1 (a) /n nosuchname");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->name, "undefined");
  EXPECT_EQ(r.error->command, "nosuchname");
  EXPECT_EQ(r.error->operandStack, (std::vector<std::string>{"1", "(a)", "n"}));
  EXPECT_EQ(r.error->report.rfind("Error: /undefined in nosuchname\n", 0), 0u);
  EXPECT_NE(r.output.find("Error: /undefined in nosuchname"), std::string::npos);  // as gs prints it
  EXPECT_TRUE(r.quit);
  // The next run is a fresh session: what the ended one defined is gone.
  sinew::RunResult after = interpreter.runString("/kept where { pop (yes) } { (no) } ifelse print");
  EXPECT_EQ(after.output, "no");
}

TEST(Api, BudgetsEndEachRun) {
  sinew::Options options;
  options.budgets.maxOperations = 100000;
  sinew::Interpreter interpreter(options);
  sinew::RunResult r = interpreter.runString("{ } loop");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->name, "limitcheck");
  // The budget counts per run: a run after it has its own.
  EXPECT_TRUE(interpreter.runString("1 1 50000 { pop } for").ok());
  EXPECT_TRUE(interpreter.runString("1 1 50000 { pop } for").ok());

  options.budgets = {2048, 0, 0.2};
  sinew::Interpreter timed(options);
  r = timed.runString("{ } loop");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->name, "timeout");
}

TEST(Api, SaferKeepsFilesClosedUnlessPermitted) {
  fs::path dir = freshFolder("safer");
  std::ofstream(dir / "data.txt") << "secret";
  std::string read = "(" + (dir / "data.txt").string() + ") (r) file 100 string readstring pop print";
  sinew::Interpreter closed;
  sinew::RunResult r = closed.runString(read);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->name, "invalidfileaccess");
  sinew::Options options;
  options.readablePaths = {dir.string() + "/"};
  sinew::Interpreter open(options);
  EXPECT_EQ(open.runString(read).output, "secret");
  fs::remove_all(dir);
}

template <typename Sample>
const Sample* pixelAt(const sinew::Raster& r, int x, int y) {
  return reinterpret_cast<const Sample*>(r.bytes.data() + y * r.rowBytes()) + x * 4;
}

TEST(Api, PagesAsRastersInEachFormat) {
  sinew::Options options;
  options.xResolution = options.yResolution = 36;
  sinew::Interpreter interpreter(options);
  std::vector<sinew::Raster> pages;
  for (auto format : {sinew::PixelFormat::RGBA8, sinew::PixelFormat::RGBA16, sinew::PixelFormat::RGBAFloat32}) {
    interpreter.renderPagesTo(format, [&](sinew::Raster page) { pages.push_back(std::move(page)); });
    EXPECT_EQ(interpreter.runString(kBluePage).pages, 1);
  }
  ASSERT_EQ(pages.size(), 3u);
  for (const auto& p : pages) {
    EXPECT_EQ(p.width, 72);
    EXPECT_EQ(p.height, 36);
    EXPECT_EQ(p.pageNumber, 1);
    EXPECT_EQ(p.bytes.size(), p.rowBytes() * 36);
  }
  EXPECT_EQ(std::vector<int>(pixelAt<uint8_t>(pages[0], 10, 10), pixelAt<uint8_t>(pages[0], 10, 10) + 4),
            (std::vector<int>{0, 0, 255, 255}));
  EXPECT_EQ(pixelAt<uint8_t>(pages[0], 60, 10)[0], 255);
  EXPECT_EQ(pixelAt<uint16_t>(pages[1], 10, 10)[2], 65535);
  EXPECT_EQ(pixelAt<uint16_t>(pages[1], 10, 10)[0], 0);
  const float* blue = pixelAt<float>(pages[2], 10, 10);
  EXPECT_FLOAT_EQ(blue[0], 0);
  EXPECT_FLOAT_EQ(blue[2], 1);
  EXPECT_FLOAT_EQ(blue[3], 1);
  EXPECT_FLOAT_EQ(pixelAt<float>(pages[2], 60, 10)[1], 1);
}

TEST(Api, PageRangeChoosesWhatIsDelivered) {
  sinew::Options options;
  options.xResolution = options.yResolution = 10;
  options.firstPage = options.lastPage = 2;
  sinew::Interpreter interpreter(options);
  std::vector<int> numbers;
  interpreter.renderPagesTo(sinew::PixelFormat::RGBA8, [&](sinew::Raster page) { numbers.push_back(page.pageNumber); });
  sinew::RunResult r = interpreter.runString("showpage showpage showpage");
  EXPECT_EQ(r.pages, 3);
  EXPECT_EQ(numbers, std::vector<int>{2});
}

TEST(Api, WritesTheCommandLinesFormats) {
  fs::path dir = freshFolder("files");
  sinew::Options options;
  options.xResolution = options.yResolution = 20;
  sinew::Interpreter interpreter(options);
  interpreter.writePagesTo((dir / "page-%d.png").string());
  EXPECT_TRUE(interpreter.runString("showpage showpage").ok());
  EXPECT_EQ(fileStart(dir / "page-1.png", 4), "\x89PNG");
  EXPECT_EQ(fileStart(dir / "page-2.png", 4), "\x89PNG");
  interpreter.writePagesTo((dir / "all.pdf").string());
  EXPECT_TRUE(interpreter.runString(kBluePage).ok());
  EXPECT_EQ(fileStart(dir / "all.pdf", 5), "%PDF-");
  interpreter.writePagesTo((dir / "page.svg").string(), "svg");
  EXPECT_TRUE(interpreter.runString(kBluePage).ok());
  EXPECT_EQ(fileStart(dir / "page.svg", 5), "<?xml");
  EXPECT_THROW(interpreter.writePagesTo((dir / "page.xyz").string()), std::invalid_argument);
  EXPECT_THROW(interpreter.writePagesTo("x.png", "nosuchdevice"), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(Api, EncodesPagesIntoMemory) {
  sinew::Options options;
  options.xResolution = options.yResolution = 20;
  options.firstPage = options.lastPage = 2;
  sinew::Interpreter interpreter(options);
  std::vector<std::pair<int, std::string>> files;
  interpreter.encodePagesTo("png", [&](int page, std::string bytes) { files.emplace_back(page, std::move(bytes)); });
  EXPECT_TRUE(interpreter.runString("showpage showpage showpage").ok());
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].first, 2);
  EXPECT_EQ(files[0].second.substr(0, 4), "\x89PNG");
  // The bytes are those writePagesTo writes.
  fs::path dir = freshFolder("memory");
  interpreter.writePagesTo((dir / "page-%d.png").string());
  EXPECT_TRUE(interpreter.runString("showpage showpage").ok());
  EXPECT_EQ(fileStart(dir / "page-2.png", 1 << 20), files[0].second);
  for (const char* format : {"pdf", "svg", "pdfwrite"}) {
    files.clear();
    interpreter.encodePagesTo(format, [&](int page, std::string bytes) { files.emplace_back(page, std::move(bytes)); });
    EXPECT_TRUE(interpreter.runString(std::string(kBluePage) + " showpage").ok());
    ASSERT_EQ(files.size(), 1u) << format;
    EXPECT_EQ(files[0].first, std::string(format) == "svg" ? 2 : 0) << format;
    EXPECT_EQ(files[0].second.substr(0, 5), std::string(format) == "svg" ? "<?xml" : "%PDF-") << format;
  }
  EXPECT_THROW(interpreter.encodePagesTo("xyz", {}), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(Api, ErrorNamesItsLine) {
  sinew::Interpreter interpreter;
  sinew::RunResult r = interpreter.runString("1 2 add\n\n  foo\n3");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->line, 3);
  r = interpreter.runString("/p { 1 0 div } def\r\n\r\np");  // CR LF is one line end
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->line, 3);
  r = interpreter.runString("1\n(unterminated\n\n");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->name, "syntaxerror");
  EXPECT_EQ(r.error->line, 3);
  sinew::Options budget;
  budget.budgets.maxOperations = 100000;
  sinew::Interpreter limited(budget);
  r = limited.runString("%!\n{ 1 pop } loop\n");  // a budget runs out: at the loop's line
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->name, "limitcheck");
  EXPECT_EQ(r.error->line, 2);
  fs::path dir = freshFolder("line");
  std::ofstream(dir / "inner.ps") << "\n\nfoo\n";
  std::ofstream(dir / "outer.ps") << "\n(" << (dir / "inner.ps").string() << ") run\n";
  sinew::Options options;
  options.readablePaths = {dir.string() + "/"};
  sinew::Interpreter files(options);
  r = files.runFile((dir / "outer.ps").string());
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->line, 0);  // in a file the program ran, not in the program
  r = files.runFile((dir / "inner.ps").string());
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->line, 3);
  fs::remove_all(dir);
}

TEST(Api, ResourceFoldersAreSearched) {
  fs::path dir = freshFolder("resources");
  fs::create_directories(dir / "strokes");
  std::ofstream(dir / "strokes" / "mine.ps") << "/fromresource 7 def";
  sinew::Options options;
  options.resourceFolders = {dir.string()};
  sinew::Interpreter interpreter(options);
  EXPECT_EQ(interpreter.runString("(strokes/mine.ps) run fromresource =").output, "7\n");
  sinew::Interpreter without;
  sinew::RunResult r = without.runString("(strokes/mine.ps) run");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->name, "invalidfileaccess");
  fs::remove_all(dir);
}

TEST(Api, RunsFilesAndStreams) {
  fs::path dir = freshFolder("run");
  std::ofstream(dir / "job.ps") << "(from a file) print";
  sinew::Interpreter interpreter;
  EXPECT_EQ(interpreter.runFile((dir / "job.ps").string()).output, "from a file");
  sinew::RunResult missing = interpreter.runFile((dir / "missing.ps").string());
  ASSERT_TRUE(missing.error);
  EXPECT_EQ(missing.error->name, "undefinedfilename");
  EXPECT_EQ(missing.error->command, "(" + (dir / "missing.ps").string() + ")");
  // An EPS file runs inside a save and shows its page, as from disk.
  std::istringstream eps("%!PS-Adobe-3.0 EPSF-3.0\n%%BoundingBox: 0 0 10 10\n/inside 1 def (eps) print\n");
  sinew::RunResult r = interpreter.runStream(eps, "figure.eps");
  EXPECT_EQ(r.output, "eps");
  EXPECT_EQ(r.pages, 1);
  EXPECT_EQ(interpreter.runString("/inside where { pop (kept) } { (undone) } ifelse print").output, "undone");
  fs::remove_all(dir);
}

}  // namespace
