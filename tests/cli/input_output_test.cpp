// Input and output conventions every command shares (FORMATS.md E1):
// standard output that cannot be written, slip grids, strict option
// parsing.

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "support/run_cli.hpp"
#include "support/temp_dir.hpp"

namespace terramob {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunCli;
using testing::RunCliRedirected;
using testing::TempDir;

// One quick run of every command that writes its result to standard output.
const std::vector<std::string>& StdoutRuns() {
  static const std::vector<std::string> runs = {
      "wheel --vehicle fed_alpha --terrain krc_cgs_dry_2018_06_05 --load-kN 13.9 --slip 0.2",
      "drawbar --vehicle fed_alpha --terrain krc_cgs_dry_2018_06_05 --slip-from 0.1 "
      "--slip-to 0.2 --slip-step 0.1",
      "grade --vehicle fed_alpha --terrain krc_cgs_dry_2018_06_05",
      "gonogo --vehicle fed_alpha --units tests/data/units_mixed.csv",
      "speed --vehicle fed_alpha --units tests/data/units_mixed.csv",
      "uq --vehicle fed_alpha --units tests/data/uncertainty_units.csv --samples 4 "
      "--uncertainty tests/data/uncertainty_cgs.csv",
      "doe --design factorial --ranges tests/data/ranges_cgs.csv --base-terrain "
      "krc_cgs_dry_2018_06_05",
      "terrains",
      "vehicle --vehicle fed_alpha",
      "fit pressure-sinkage --data tests/data/bevameter_cgs_dry_plates.csv",
  };
  return runs;
}

class StdoutFull : public ::testing::TestWithParam<std::string> {};

TEST_P(StdoutFull, ExitsThreeWithAMessage) {
  const auto ok = RunCli(GetParam());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  ASSERT_FALSE(ok.out.empty());
  const auto full = RunCliRedirected(GetParam(), ">/dev/full");
  EXPECT_EQ(full.exit_code, 3) << full.err;
  EXPECT_THAT(full.err, HasSubstr("output error"));
  EXPECT_THAT(full.err, HasSubstr("standard output"));
  const auto closed = RunCliRedirected(GetParam(), ">&-");
  EXPECT_EQ(closed.exit_code, 3) << closed.err;
  EXPECT_THAT(closed.err, HasSubstr("standard output"));
}

std::string CommandName(const ::testing::TestParamInfo<std::string>& info) {
  return info.param.substr(0, info.param.find(' '));
}

INSTANTIATE_TEST_SUITE_P(EveryCommand, StdoutFull, ::testing::ValuesIn(StdoutRuns()), CommandName);

TEST(StdoutFull, HelpToAFullDiskExitsThree) {
  for (const char* args : {"--help", "drawbar --help", "terrains --help", "vehicle --help",
                           "fit --help", "map --help"}) {
    const auto run = RunCliRedirected(args, ">/dev/full");
    EXPECT_EQ(run.exit_code, 3) << args << ": " << run.err;
  }
}

TEST(StdoutFull, AClosedStdoutIsNotTakenByTheOutputFile) {
  TempDir dir;
  const std::string out = dir.path() + "/drawbar.csv";
  const auto run = RunCliRedirected(
      "drawbar --vehicle fed_alpha --terrain krc_cgs_dry_2018_06_05 --slip-from 0.1 "
      "--slip-to 0.2 --slip-step 0.1 --out " +
          out,
      ">&-");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const std::string text = testing::ReadWholeFile(out);
  EXPECT_EQ(text.find("slip"), 0u) << text;
}

const std::string kDrawbar = "drawbar --vehicle fed_alpha --terrain krc_cgs_dry_2018_06_05 ";

TEST(SlipRange, InfiniteOrTinyStepsAreRefused) {
  for (const char* step : {"inf", "1e-300", "1e-7", "0", "-0.1", "nan"}) {
    const auto run = RunCli(kDrawbar + "--slip-step " + step);
    EXPECT_EQ(run.exit_code, 2) << step << ": " << run.err;
    EXPECT_THAT(run.out, Not(HasSubstr("nan"))) << step;
  }
  const auto tiny = RunCli(kDrawbar + "--slip-step 1e-300");
  EXPECT_THAT(tiny.err, HasSubstr("at most 1000000 slips"));
  const auto wheel = RunCli(
      "wheel --vehicle fed_alpha --terrain krc_cgs_dry_2018_06_05 --load-kN 13.9 "
      "--slip 0:1:1e-300");
  EXPECT_EQ(wheel.exit_code, 2) << wheel.err;
  EXPECT_THAT(wheel.err, HasSubstr("'0:1:1e-300'"));  // the text as written
}

TEST(SlipRange, TablesShowTheSlipsAsMeant) {
  const auto run = RunCli(kDrawbar + "--slip-from 0.1 --slip-to 0.3 --slip-step 0.1");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("\n0.3,"));
  EXPECT_THAT(run.out, Not(HasSubstr("0000000")));
  const auto wheel = RunCli(
      "wheel --vehicle fed_alpha --terrain krc_cgs_dry_2018_06_05 --load-kN 13.9 "
      "--slip 0.01:1:0.01");
  ASSERT_EQ(wheel.exit_code, 0) << wheel.err;
  EXPECT_THAT(wheel.out, HasSubstr("\n0.07,"));
  EXPECT_THAT(wheel.out, HasSubstr("\n0.29,"));
  EXPECT_THAT(wheel.out, Not(HasSubstr("0000000")));
}

TEST(OverflowingInputs, WheelOptionsHavePhysicalRangesShownAsWritten) {
  const std::string wheel =
      "wheel --vehicle fed_alpha --terrain krc_cgs_dry_2018_06_05 --slip 0.2 ";
  for (const char* load : {"1e308", "1e5", "-1", "inf", "+-10"}) {
    const auto run = RunCli(wheel + "--load-kN " + load);
    EXPECT_EQ(run.exit_code, 2) << load << ": " << run.out;
    EXPECT_THAT(run.err, HasSubstr(std::string("'--load-kN' = '") + load + "'"));
    EXPECT_THAT(run.out, Not(HasSubstr("inf")));
  }
  EXPECT_EQ(RunCli(wheel + "--load-kN 13.9 --rut-zu-m 1e300 --rut-pu-kPa 200").exit_code, 2);
  EXPECT_EQ(RunCli(wheel + "--load-kN 13.9 --rut-zu-m 0.05 --rut-pu-kPa 1e300").exit_code, 2);
  EXPECT_EQ(RunCli(wheel + "--load-kN 13.9 --rut-zu-m 0.05 --rut-pu-kPa 209").exit_code, 0);
}

TEST(OverflowingInputs, BevameterPressuresHavePhysicalRanges) {
  TempDir dir;
  const std::string plates = dir.Write(
      "plates.csv",
      "plate_radius_m,sinkage_m,pressure_kPa\n0.05,0.01,50\n0.05,0.02,1e308\n0.05,0.03,90\n");
  const auto run = RunCli("fit pressure-sinkage --data " + plates);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr(plates + ":3: field 'pressure_kPa' = '1e308'"));
}

TEST(StrictOptions, PrefixesOfOptionsAreRefused) {
  const auto run = RunCli("drawbar --veh fed_alpha --terrain krc_cgs_dry_2018_06_05");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr("--veh"));
  EXPECT_EQ(RunCli("terrains --form csv").exit_code, 2);
  EXPECT_EQ(RunCli("vehicle --veh fed_alpha").exit_code, 2);
  EXPECT_EQ(RunCli("fit pressure-sinkage --dat tests/data/bevameter_cgs_dry_plates.csv").exit_code,
            2);
}

TEST(StrictOptions, StrayPositionalArgumentsAreRefused) {
  const auto run = RunCli(kDrawbar + "--slip-from 0.1 --slip-to 0.2 --slip-step 0.1 extra1 extra2");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr("extra1"));
  EXPECT_EQ(RunCli("terrains extra").exit_code, 2);
  EXPECT_EQ(RunCli("vehicle --vehicle fed_alpha extra").exit_code, 2);
  EXPECT_EQ(
      RunCli("fit pressure-sinkage extra --data tests/data/bevameter_cgs_dry_plates.csv").exit_code,
      2);
}

TEST(SameFileInAndOut, IsRefusedAndTheInputKept) {
  TempDir dir;
  const std::string units = dir.Write(
      "units.csv",
      testing::ReadWholeFile(std::string(TERRAMOB_SOURCE_DIR) + "/tests/data/units_mixed.csv"));
  const std::string ranges = dir.Write(
      "ranges.csv",
      testing::ReadWholeFile(std::string(TERRAMOB_SOURCE_DIR) + "/tests/data/ranges_cgs.csv"));
  const std::string points = dir.Write(
      "points.csv",
      testing::ReadWholeFile(std::string(TERRAMOB_SOURCE_DIR) + "/tests/data/points_subset.csv"));
  const std::string plates =
      dir.Write("plates.csv", testing::ReadWholeFile(std::string(TERRAMOB_SOURCE_DIR) +
                                                     "/tests/data/bevameter_cgs_dry_plates.csv"));
  const std::string vehicle = dir.Write(
      "vehicle.ini",
      testing::ReadWholeFile(std::string(TERRAMOB_SOURCE_DIR) + "/vehicles/fed_alpha.ini"));
  // An uncertainty every unit of units_mixed.csv takes (none about a zero value).
  const std::string phi_only =
      dir.Write("phi_only.csv", "parameter,distribution,cv,when_unused\nphi_deg,normal,0.1,skip\n");
  const std::string link = dir.path() + "/units_link.csv";
  std::filesystem::create_hard_link(units, link);
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"gonogo --vehicle fed_alpha --units " + units + " --out " + units, units},
      {"gonogo --vehicle fed_alpha --units " + units + " --out " + link, units},
      {"gonogo --vehicle fed_alpha --units " + units + " --out " + dir.path() + "/./units.csv",
       units},
      {"speed --vehicle fed_alpha --units " + units + " --out " + units, units},
      {"uq --vehicle fed_alpha --units " + units + " --samples 4 --uncertainty " + phi_only +
           " --out " + units,
       units},
      {"doe --design factorial --base-terrain krc_cgs_dry_2018_06_05 --ranges " + ranges +
           " --out " + ranges,
       ranges},
      {"batch --vehicle fed_alpha --points " + points + " --out " + points, points},
      {"fit pressure-sinkage --data " + plates + " --out " + plates, plates},
      {"drawbar --vehicle " + vehicle + " --terrain krc_cgs_dry_2018_06_05 --out " + vehicle,
       vehicle},
  };
  for (const auto& [args, input] : runs) {
    const std::string before = testing::ReadWholeFile(input);
    const auto run = RunCli(args);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.err;
    EXPECT_THAT(run.err, HasSubstr("is the input file")) << args;
    EXPECT_EQ(testing::ReadWholeFile(input), before) << args;
  }
}

TEST(DirectoryAsInput, SaysItIsADirectory) {
  TempDir dir;
  for (const std::string& args :
       {"gonogo --vehicle fed_alpha --units " + dir.path(),
        "fit pressure-sinkage --data " + dir.path(),
        "doe --design factorial --ranges " + dir.path(),
        "uq --vehicle fed_alpha --units tests/data/units_mixed.csv --samples 4 --uncertainty " +
            dir.path(),
        "batch --vehicle fed_alpha --out " + dir.path() + "/o.csv --points " + dir.path(),
        "drawbar --terrain krc_cgs_dry_2018_06_05 --vehicle " + dir.path()}) {
    const auto run = RunCli(args);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_THAT(run.err, HasSubstr(dir.path() + ": is a directory")) << args;
  }
}

pid_t SpawnCli(const std::vector<std::string>& args) {
  std::vector<std::string> all = {TERRAMOB_CLI_PATH};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addchdir_np(&actions, TERRAMOB_SOURCE_DIR);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, all[0].c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

TEST(InterruptedRun, LeavesNoTemporaryFile) {
  TempDir dir;
  const std::string out = dir.path() + "/uq.csv";
  const std::string phi_only =
      dir.Write("phi_only.csv", "parameter,distribution,cv,when_unused\nphi_deg,normal,0.1,skip\n");
  const std::vector<std::string> args = {"uq",
                                         "--vehicle",
                                         "fed_alpha",
                                         "--units",
                                         "tests/data/units_mixed.csv",
                                         "--samples",
                                         "100000",
                                         "--uncertainty",
                                         phi_only,
                                         "--threads",
                                         "1",
                                         "--out",
                                         out};
  // The signal is sent the moment the temporary appears, found by polling
  // without a pause. Were the temporary listed for the handler only after it
  // is created, about 6 % of such runs would leave it behind.
  constexpr int kRunsPerSignal = 30;
  for (int run = 0; run < 3 * kRunsPerSignal; ++run) {
    const int signal = std::array<int, 3>{SIGINT, SIGTERM, SIGHUP}[run % 3];
    SCOPED_TRACE("signal " + std::to_string(signal) + ", run " + std::to_string(run));
    const pid_t pid = SpawnCli(args);
    ASSERT_GT(pid, 0);
    const std::string temporary = out + ".tmp." + std::to_string(pid);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!std::filesystem::exists(temporary) && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::yield();
    }
    ASSERT_TRUE(std::filesystem::exists(temporary));
    ::kill(pid, signal);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before the signal";
    EXPECT_EQ(WTERMSIG(status), signal);
    EXPECT_FALSE(std::filesystem::exists(temporary));
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

}  // namespace
}  // namespace terramob
