#include "files/output_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sinew::files::OutputFile;
using sinew::files::resolveSymlinks;

namespace {

class OutputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/sinew-output-file.XXXXXX";
    ASSERT_NE(::mkdtemp(name), nullptr);
    directory_ = name;
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string path(const std::string& name) const { return (directory_ / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path directory_;
};

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream all;
  all << in.rdbuf();
  return all.str();
}

void writeAll(OutputFile& file, const std::string& bytes) {
  ASSERT_EQ(::write(file.descriptor(), bytes.data(), bytes.size()),
            static_cast<ssize_t>(bytes.size()));
}

TEST_F(OutputFileTest, NothingIsVisibleUntilCommit) {
  OutputFile file;
  ASSERT_EQ(file.open(path("out.txt")), "");
  EXPECT_FALSE(file.writesThrough());
  writeAll(file, "complete");
  EXPECT_TRUE(entries().empty());  // an unnamed temporary: not even a hidden name
  ASSERT_EQ(file.commit(), "");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.txt"});
  EXPECT_EQ(contents(path("out.txt")), "complete");
}

TEST_F(OutputFileTest, ReplacesAnExistingFileOnlyOnCommit) {
  std::ofstream(path("out.txt")) << "old";
  for (auto temporary : {OutputFile::Temporary::Unnamed, OutputFile::Temporary::Named}) {
    OutputFile file;
    ASSERT_EQ(file.open(path("out.txt"), temporary), "");
    writeAll(file, "new");
    EXPECT_EQ(contents(path("out.txt")), "old");
    ASSERT_EQ(file.commit(), "");
    EXPECT_EQ(contents(path("out.txt")), "new");
    EXPECT_EQ(entries(), std::vector<std::string>{"out.txt"});
    std::ofstream(path("out.txt")) << "old";
  }
}

TEST_F(OutputFileTest, AbandonLeavesNothing) {
  for (auto temporary : {OutputFile::Temporary::Unnamed, OutputFile::Temporary::Named}) {
    {
      OutputFile file;
      ASSERT_EQ(file.open(path("out.txt"), temporary), "");
      writeAll(file, "partial");
    }  // destroyed uncommitted
    EXPECT_TRUE(entries().empty());
  }
}

TEST_F(OutputFileTest, SymlinkStaysAndItsTargetGetsTheFile) {
  std::ofstream(path("real.txt")) << "old";
  fs::create_symlink("real.txt", path("link.txt"));
  fs::create_symlink("link.txt", path("link2.txt"));  // a chain, relative
  fs::create_symlink("new.txt", path("dangling.txt"));
  for (const char* name : {"link2.txt", "dangling.txt"}) {
    OutputFile file;
    ASSERT_EQ(file.open(path(name)), "");
    writeAll(file, name);
    ASSERT_EQ(file.commit(), "");
  }
  EXPECT_TRUE(fs::is_symlink(path("link.txt")));
  EXPECT_TRUE(fs::is_symlink(path("link2.txt")));
  EXPECT_TRUE(fs::is_symlink(path("dangling.txt")));
  EXPECT_EQ(contents(path("real.txt")), "link2.txt");
  EXPECT_EQ(contents(path("new.txt")), "dangling.txt");
  EXPECT_EQ(resolveSymlinks(path("link2.txt")), path("real.txt"));
}

TEST_F(OutputFileTest, SymlinkLoopIsRefused) {
  fs::create_symlink("b", path("a"));
  fs::create_symlink("a", path("b"));
  OutputFile file;
  EXPECT_NE(file.open(path("a")), "");
  EXPECT_TRUE(fs::is_symlink(path("a")));
}

TEST_F(OutputFileTest, FifoIsWrittenThroughToItsReader) {
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0600), 0);
  auto reader = std::async(std::launch::async, [&] { return contents(path("pipe")); });
  OutputFile file;
  ASSERT_EQ(file.open(path("pipe")), "");  // blocks until the reader opens it
  EXPECT_TRUE(file.writesThrough());
  writeAll(file, "through the pipe");
  ASSERT_EQ(file.commit(), "");
  EXPECT_EQ(reader.get(), "through the pipe");
  struct stat status;
  ASSERT_EQ(::lstat(path("pipe").c_str(), &status), 0);
  EXPECT_TRUE(S_ISFIFO(status.st_mode));
  EXPECT_EQ(entries(), std::vector<std::string>{"pipe"});
}

// A private null device (the same major and minor as /dev/null), so that a regression cannot
// replace the real one. Needs root; skipped otherwise.
TEST_F(OutputFileTest, DeviceNodeIsWrittenThroughNotReplaced) {
  if (::mknod(path("null").c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
    GTEST_SKIP() << "mknod needs root";
  }
  for (int run = 0; run < 2; ++run) {
    OutputFile file;
    ASSERT_EQ(file.open(path("null")), "");
    EXPECT_TRUE(file.writesThrough());
    writeAll(file, "discarded");
    ASSERT_EQ(file.commit(), "");
  }
  struct stat status;
  ASSERT_EQ(::lstat(path("null").c_str(), &status), 0);
  EXPECT_TRUE(S_ISCHR(status.st_mode));
  EXPECT_EQ(entries(), std::vector<std::string>{"null"});
}

TEST_F(OutputFileTest, FullDeviceReportsTheError) {
  fs::create_symlink("/dev/full", path("full.txt"));
  OutputFile file;
  ASSERT_EQ(file.open(path("full.txt")), "");
  EXPECT_TRUE(file.writesThrough());
  EXPECT_LT(::write(file.descriptor(), "x", 1), 0);
  EXPECT_EQ(errno, ENOSPC);
  EXPECT_TRUE(fs::is_symlink(path("full.txt")));
}

TEST_F(OutputFileTest, DirectoryIsRefused) {
  fs::create_directory(path("taken"));
  OutputFile file;
  EXPECT_NE(file.open(path("taken")), "");
  EXPECT_NE(OutputFile().open(path("missing/out.txt")), "");
  EXPECT_EQ(entries(), std::vector<std::string>{"taken"});
}

// kill -9 while writing: the unnamed temporary dies with the process.
TEST_F(OutputFileTest, KilledWriterLeavesNothing) {
  pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    OutputFile file;
    if (!file.open(path("out.txt")).empty()) ::_exit(1);
    (void)!::write(file.descriptor(), "partial", 7);
    ::raise(SIGKILL);
    ::_exit(2);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_TRUE(entries().empty());
}

// Where O_TMPFILE is refused, a named temporary is used; one left by a killed process is
// removed by the next run, a live process's is not.
TEST_F(OutputFileTest, StaleNamedTemporariesOfDeadProcessesAreRemoved) {
  pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    OutputFile file;
    if (!file.open(path("out.txt"), OutputFile::Temporary::Named).empty()) ::_exit(1);
    ::raise(SIGKILL);
    ::_exit(2);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_EQ(entries().size(), 1u);  // the dead child's temporary
  const std::string live = ".out.txt.sinew-1-0.tmp";  // pid 1 is alive
  std::ofstream(path(live)) << "x";
  OutputFile file;
  ASSERT_EQ(file.open(path("out.txt"), OutputFile::Temporary::Named), "");
  writeAll(file, "done");
  ASSERT_EQ(file.commit(), "");
  EXPECT_EQ(entries(), (std::vector<std::string>{live, "out.txt"}));
}

}  // namespace
