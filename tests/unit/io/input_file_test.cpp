// One dialect for every reader (io/input_file.hpp, FORMATS.md E1): a UTF-8
// byte order mark is skipped, a NUL byte is an error naming file and line,
// a directory is named as such, and no output replaces an input.

#include "io/input_file.hpp"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/atomic_output.hpp"
#include "terramob/io/bevameter_reader.hpp"
#include "terramob/io/points_reader.hpp"
#include "terramob/io/ranges_reader.hpp"
#include "terramob/io/resumable_output.hpp"
#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/io/uncertainty_reader.hpp"
#include "terramob/io/units_reader.hpp"
#include "terramob/io/vehicle_reader.hpp"

namespace terramob {
namespace {

using ::testing::HasSubstr;
using testing::TempDir;

const std::string kSource = TERRAMOB_SOURCE_DIR;

std::string FileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const TerrainDatabase& Database() {
  static const TerrainDatabase database = TerrainDatabase::LoadDirectory(kSource + "/terrain_db");
  return database;
}

// A reader, a valid file for it, and a line (1-based) of that file that is data.
struct ReaderCase {
  std::string name;
  std::string file;  // under the source tree
  long data_line;
  std::function<std::size_t(const std::string&)> read;  // returns how many records
};

std::vector<ReaderCase> Readers() {
  return {
      {"terrain", "terrain_db/krc_2018.csv", 3,
       [](const std::string& p) { return TerrainDatabase::LoadFile(p).records().size(); }},
      {"units", "tests/data/units_mixed.csv", 3,
       [](const std::string& p) {
         UnitsReader reader(p, Database());
         TerrainUnit unit;
         std::size_t count = 0;
         while (reader.Next(&unit)) ++count;
         return count;
       }},
      {"points", "tests/data/ranges_cgs.csv", 0, nullptr},  // replaced below
      {"ranges", "tests/data/ranges_cgs.csv", 3,
       [](const std::string& p) { return ReadRangesFile(p).size(); }},
      {"uncertainty", "tests/data/uncertainty_cgs.csv", 3,
       [](const std::string& p) { return ReadUncertaintyFile(p).size(); }},
      {"bevameter", "tests/data/bevameter_cgs_dry_plates.csv", 6,
       [](const std::string& p) { return ReadPressureSinkageData(p).points.size(); }},
      {"vehicle", "vehicles/fed_alpha.ini", 23,
       [](const std::string& p) { return ReadVehicleFile(p).axles.size(); }},
  };
}

std::vector<ReaderCase> AllReaders() {
  std::vector<ReaderCase> readers = Readers();
  for (ReaderCase& r : readers) {
    if (r.name != "points") continue;
    r.file = "tests/data/points_subset.csv";
    r.data_line = 2;
    r.read = [](const std::string& p) {
      PointsReader reader(p);
      PointLine line;
      std::size_t count = 0;
      while (reader.Next(&line)) ++count;
      return count;
    };
  }
  return readers;
}

std::string InsertAtLine(const std::string& text, long line, const std::string& bytes) {
  std::size_t at = 0;
  for (long k = 1; k < line; ++k) at = text.find('\n', at) + 1;
  const std::size_t comma = text.find_first_of(",=", at);
  return text.substr(0, comma + 1) + bytes + text.substr(comma + 1);
}

TEST(InputFile, EveryReaderSkipsAByteOrderMark) {
  TempDir dir;
  for (const ReaderCase& r : AllReaders()) {
    SCOPED_TRACE(r.name);
    const std::string plain = kSource + "/" + r.file;
    const std::string bom =
        dir.Write(r.name + "_bom" + std::filesystem::path(r.file).extension().string(),
                  "\xEF\xBB\xBF" + FileText(plain));
    std::size_t expected = 0;
    ASSERT_NO_THROW(expected = r.read(plain));
    try {
      EXPECT_EQ(r.read(bom), expected);
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

TEST(InputFile, EveryReaderRefusesANulByteNamingFileAndLine) {
  TempDir dir;
  for (const ReaderCase& r : AllReaders()) {
    SCOPED_TRACE(r.name);
    const std::string text = FileText(kSource + "/" + r.file);
    const std::string path =
        dir.Write(r.name + "_nul.txt", InsertAtLine(text, r.data_line, std::string("2\0", 2)));
    try {
      r.read(path);
      ADD_FAILURE() << "no error for a NUL byte";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path + ":" + std::to_string(r.data_line) + ":"));
      EXPECT_THAT(e.what(), HasSubstr("NUL byte"));
    }
  }
}

// The number of each reader given as "+-X": no number (a sign twice).
TEST(InputFile, EveryReaderRefusesPlusMinus) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> edits = {
      {"terrain", ",1.74,"},   {"units", "u2,20,"},      {"points", ",0.7,"},
      {"ranges", ",500,"},     {"uncertainty", ",0.3,"}, {"bevameter", ",0.005,"},
      {"vehicle", "= 1.5916"},
  };
  for (const ReaderCase& r : AllReaders()) {
    SCOPED_TRACE(r.name);
    std::string text = FileText(kSource + "/" + r.file);
    std::string find;
    for (const auto& [name, bytes] : edits) find = name == r.name ? bytes : find;
    const std::size_t at = text.find(find);
    ASSERT_NE(at, std::string::npos) << find;
    const std::size_t digit = text.find_first_of("0123456789", at + (r.name == "units" ? 3 : 0));
    text.insert(digit, "+-");
    const std::string path = dir.Write(r.name + "_sign.txt", text);
    if (r.name == "points") {
      // PointsReader gives the lines; their numbers are read by the batch's row parser.
      PointsReader reader(path);
      PointLine line;
      ASSERT_TRUE(reader.Next(&line));
      EXPECT_THROW(ParsePointRow(reader.layout(), line.text, path, line.line), InputError);
      continue;
    }
    EXPECT_THROW(r.read(path), InputError);
  }
}

TEST(InputFile, EveryReaderSaysADirectoryIsADirectory) {
  TempDir dir;
  for (const ReaderCase& r : AllReaders()) {
    SCOPED_TRACE(r.name);
    try {
      r.read(dir.path());
      ADD_FAILURE() << "no error for a directory";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(dir.path() + ": is a directory"));
    }
  }
}

TEST(InputFile, AMissingFileIsNamedAsSuch) {
  for (const ReaderCase& r : AllReaders()) {
    SCOPED_TRACE(r.name);
    try {
      r.read("/no/such/input.csv");
      ADD_FAILURE() << "no error for a missing file";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("/no/such/input.csv: no such file"));
    }
  }
}

TEST(InputFile, NoOutputReplacesAnInput) {
  TempDir dir;
  const std::string input =
      dir.Write("ranges.csv", FileText(kSource + "/tests/data/ranges_cgs.csv"));
  const std::string link = dir.path() + "/hard_link.csv";
  ASSERT_EQ(::link(input.c_str(), link.c_str()), 0);
  const std::string symlink = dir.path() + "/symlink.csv";
  std::filesystem::create_symlink(input, symlink);
  const std::string other = dir.path() + "/./ranges.csv";
  ASSERT_EQ(ReadRangesFile(input).size(), 3u);
  for (const std::string& out : {input, link, symlink, other}) {
    SCOPED_TRACE(out);
    EXPECT_THAT([&] { AtomicOutput o(out); },
                ::testing::ThrowsMessage<InputError>(HasSubstr("is the input file")));
    EXPECT_THROW(ResumableOutput(out, "h", false, 1), InputError);
  }
  EXPECT_EQ(FileText(input), FileText(kSource + "/tests/data/ranges_cgs.csv"));
  AtomicOutput fresh(dir.path() + "/out.csv");
  fresh.stream() << "x\n";
  EXPECT_NO_THROW(fresh.Commit());
}

TEST(InputFile, AnOutputMadeAnInputWhileWritingIsRefusedAtCommit) {
  TempDir dir;
  const std::string path = dir.Write("late.csv", FileText(kSource + "/tests/data/ranges_cgs.csv"));
  const std::string moved = dir.path() + "/moved.csv";
  AtomicOutput out(moved);  // does not exist yet
  std::filesystem::rename(path, moved);
  ASSERT_EQ(ReadRangesFile(moved).size(), 3u);
  out.stream() << "x\n";
  EXPECT_THROW(out.Commit(), InputError);
  EXPECT_EQ(ReadRangesFile(moved).size(), 3u);
}

TEST(InputFile, TheSameFileIsTheSameDeviceInodeAndBirthTime) {
  FileIdentity a;
  a.device = 7;
  a.inode = 42;
  a.birth = std::make_pair(1000LL, 5L);
  FileIdentity b = a;
  EXPECT_TRUE(SameFile(a, b));
  b.birth = std::make_pair(1000LL, 6L);  // a later file in the same inode
  EXPECT_FALSE(SameFile(a, b));
  b.birth.reset();  // no birth time recorded: device and inode decide
  EXPECT_TRUE(SameFile(a, b));
  b = a;
  b.inode = 43;
  EXPECT_FALSE(SameFile(a, b));
  b = a;
  b.device = 8;
  EXPECT_FALSE(SameFile(a, b));
}

// A file created after an input was deleted may be given the input's inode
// (ext4 reuses a freed inode at once): it is not the input, and an output
// may replace it.
TEST(InputFile, ANewFileInADeletedInputsInodeIsNotThatInput) {
  TempDir dir;
  const std::string input = dir.Write("gone.csv", FileText(kSource + "/tests/data/ranges_cgs.csv"));
  struct stat before {};
  ASSERT_EQ(::stat(input.c_str(), &before), 0);
  ASSERT_EQ(ReadRangesFile(input).size(), 3u);
  ASSERT_EQ(std::remove(input.c_str()), 0);
  std::string reused;
  for (int k = 0; k < 16 && reused.empty(); ++k) {
    const std::string path = dir.Write("new" + std::to_string(k) + ".csv", "x\n");
    struct stat info {};
    ASSERT_EQ(::stat(path.c_str(), &info), 0);
    if (info.st_ino == before.st_ino && info.st_dev == before.st_dev) reused = path;
  }
  if (reused.empty()) GTEST_SKIP() << "the file system gave no new file the deleted inode";
  struct statx extended {};
  if (::statx(AT_FDCWD, reused.c_str(), 0, STATX_BTIME, &extended) != 0 ||
      (extended.stx_mask & STATX_BTIME) == 0) {
    GTEST_SKIP() << "the file system records no birth time";
  }
  AtomicOutput out(reused);
  out.stream() << "y\n";
  EXPECT_NO_THROW(out.Commit());
  EXPECT_EQ(FileText(reused), "y\n");
}

TEST(InputFile, NulBytesAreFoundOnTheirLine) {
  const std::string text = std::string("a\nb\nc\0d\n", 8);
  EXPECT_THAT([&] { RejectNulBytes(text, "f.csv", 1); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("f.csv:3:")));
  EXPECT_NO_THROW(RejectNulBytes(std::string("a\nb\n"), "f.csv", 1));
  std::string bom = "\xEF\xBB\xBFid";
  EXPECT_TRUE(StripByteOrderMark(&bom));
  EXPECT_EQ(bom, "id");
  EXPECT_FALSE(StripByteOrderMark(&bom));
}

}  // namespace
}  // namespace terramob
