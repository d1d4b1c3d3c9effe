// Where an output path leads (io/output_target.hpp, FORMATS.md E1 "Output"):
// a path that is not a regular file is streamed into and never replaced, a
// symbolic link keeps its link, a directory or a link to nothing is refused.
// AtomicOutput on each kind of target.

#include "io/output_target.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "support/run_cli.hpp"
#include "support/temp_dir.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/atomic_output.hpp"

namespace terramob {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::ReadWholeFile;
using ::testing::ThrowsMessage;

// Reads a FIFO to its end on a thread, as the other end of a pipe would.
class FifoReader {
 public:
  explicit FifoReader(const std::string& path)
      : thread_([this, path] { text_ = ReadWholeFile(path); }) {}
  std::string Join() {
    thread_.join();
    return text_;
  }

 private:
  std::string text_;
  std::thread thread_;
};

bool IsFifo(const std::string& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0 && S_ISFIFO(info.st_mode);
}

TEST(OutputTarget, EachKindOfPath) {
  const testing::TempDir dir;
  EXPECT_EQ(ResolveOutputTarget("-").kind, OutputKind::kStdout);
  EXPECT_EQ(ResolveOutputTarget("").kind, OutputKind::kStdout);
  const std::string fresh = dir.path() + "/new.csv";
  EXPECT_EQ(ResolveOutputTarget(fresh).kind, OutputKind::kFile);
  EXPECT_EQ(ResolveOutputTarget(fresh).path, fresh);
  const std::string fifo = dir.path() + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(ResolveOutputTarget(fifo).kind, OutputKind::kStream);
  EXPECT_EQ(ResolveOutputTarget("/dev/null").kind, OutputKind::kStream);
  const std::string file = dir.path() + "/file.csv", link = dir.path() + "/link.csv";
  std::ofstream(file) << "old\n";
  fs::create_symlink(file, link);
  EXPECT_EQ(ResolveOutputTarget(link).kind, OutputKind::kFile);
  EXPECT_EQ(ResolveOutputTarget(link).path, fs::canonical(file).string());
  const std::string fifo_link = dir.path() + "/fifo_link";
  fs::create_symlink(fifo, fifo_link);
  EXPECT_EQ(ResolveOutputTarget(fifo_link).kind, OutputKind::kStream);
  EXPECT_THAT([&] { ResolveOutputTarget(dir.path()); },
              ThrowsMessage<InputError>(HasSubstr(": is a directory: expected an output file")));
  const std::string dangling = dir.path() + "/dangling";
  fs::create_symlink(dir.path() + "/nothing", dangling);
  EXPECT_THAT([&] { ResolveOutputTarget(dangling); },
              ThrowsMessage<InputError>(HasSubstr(": is a symbolic link to nothing")));
}

TEST(OutputTarget, AtomicOutputStreamsIntoAFifoAndLeavesItAFifo) {
  const testing::TempDir dir;
  const std::string fifo = dir.path() + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  FifoReader reader(fifo);
  {
    AtomicOutput out(fifo);
    EXPECT_TRUE(out.IsStream());
    EXPECT_EQ(out.temp_path(), "");
    out.stream() << "a,b\n1,2\n";
    out.Commit();
  }
  EXPECT_EQ(reader.Join(), "a,b\n1,2\n");
  EXPECT_TRUE(IsFifo(fifo));  // written into, not replaced
}

TEST(OutputTarget, AtomicOutputThroughASymbolicLinkReplacesItsFileAndKeepsTheLink) {
  const testing::TempDir dir;
  const std::string file = dir.path() + "/file.csv", link = dir.path() + "/link.csv";
  std::ofstream(file) << "old\n";
  fs::create_symlink(file, link);
  AtomicOutput out(link);
  out.stream() << "new\n";
  out.Commit();
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(ReadWholeFile(file), "new\n");
}

// What a terminating signal's handler removes: every temporary not yet
// committed, from the moment it exists; a failed open leaves nothing listed.
TEST(OutputTarget, RemoveTemporaryOutputsRemovesAnOpenTemporaryAndKeepsTheTarget) {
  const testing::TempDir dir;
  const std::string file = dir.path() + "/out.csv";
  std::ofstream(file) << "old\n";
  AtomicOutput out(file);
  out.stream() << "partial\n";
  ASSERT_TRUE(fs::exists(out.temp_path()));
  RemoveTemporaryOutputs();
  EXPECT_FALSE(fs::exists(out.temp_path()));
  EXPECT_EQ(ReadWholeFile(file), "old\n");
}

TEST(OutputTarget, AFailedOpenLeavesNoTemporaryListed) {
  const testing::TempDir dir;
  const std::string blocked = dir.path() + "/missing/out.csv";
  EXPECT_THROW(AtomicOutput{blocked}, OutputError);
  // A stale listing would let RemoveTemporaryOutputs() unlink through a freed
  // path; 64 failed opens would also use up every slot.
  for (int k = 0; k < 70; ++k) EXPECT_THROW(AtomicOutput{blocked}, OutputError);
  const std::string file = dir.path() + "/out.csv";
  AtomicOutput out(file);
  ASSERT_TRUE(fs::exists(out.temp_path()));
  RemoveTemporaryOutputs();
  EXPECT_FALSE(fs::exists(out.temp_path()));
}

}  // namespace
}  // namespace terramob
