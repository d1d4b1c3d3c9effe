// terramob map (MODEL.md M1-M6) on rasters made here with GDAL: a
// ramp of known slope across three KRC units with nodata holes. Every pixel
// against gonogo's verdict for its unit at its slope, the georeferencing of
// every output, nodata, the tables, p_go against uq, bad inputs (exit 2,
// nothing written) and an interrupted run (no directory).

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <thread>

#include "core/number_format.hpp"
#include "io/csv_text.hpp"
#include "support/bundled_data.hpp"
#include "support/rasters.hpp"
#include "support/run_cli.hpp"
#include "support/temp_dir.hpp"
#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/products/go_nogo.hpp"
#include "terramob/products/speed_made_good.hpp"
#include "terramob/studies/map_reason.hpp"

extern char** environ;

namespace terramob {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::ReadTestRaster;
using testing::RunCli;
using testing::TestRaster;

const std::string kSource = TERRAMOB_SOURCE_DIR;
constexpr double kDemNodata = -9999.0;
// [-] DP/W of margin.tif, and [km/h] speed_kmh.tif, against the
// solver's at the pixel's slope: the
// slope grid's interpolation error (docs/MODEL.md "Slope grid and the exact threshold").
constexpr double kMarginTol = 1e-4;
constexpr double kSpeedTolKmh = 0.5;

// The units of the test map, one per band of rows.
const char* const kTerrains[] = {"krc_fgs_dry_2018_06_05", "krc_fgs_wet_2018_06_05",
                                 "krc_2ns_sand_2018_06_01"};

const TerrainDatabase& Db() { return testing::BundledTerrainDb(); }

const VehicleParams& FedAlpha() { return testing::BundledFedAlpha(); }

const SpeedVehicle& FedAlphaSpeed() {
  static const SpeedVehicle v(FedAlpha());
  return v;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A 64 x 48 map of 10 m pixels: units 1, 2, 3 in bands of 16 rows, the
// DEM z = k x^2 + m y^2 (x east, y north of the origin), whose fall-line
// slope 100 hypot(2 k x, 2 m y) Horn's differences give exactly inside
// (central differences are exact on quadratics): 0 to 66 % across.
class MapTest : public ::testing::Test {
 protected:
  static constexpr double kK = 5.2e-4, kM = 3e-5;

  void SetUp() override {
    grid_.width = 64;
    grid_.height = 48;
    units_ = dir_.path() + "/units.tif";
    dem_ = dir_.path() + "/dem.tif";
    legend_ = dir_.Write("legend.csv",
                         "value,unit_id,terrain_id\n1,dry,krc_fgs_dry_2018_06_05\n"
                         "2,wet,krc_fgs_wet_2018_06_05\n3,sand,krc_2ns_sand_2018_06_01\n");
    out_ = dir_.path() + "/maps";
    std::vector<std::int32_t> units;
    std::vector<double> dem;
    for (int r = 0; r < grid_.height; ++r) {
      for (int c = 0; c < grid_.width; ++c) {
        units.push_back(1 + r / 16);
        dem.push_back(kK * X(c) * X(c) + kM * Y(r) * Y(r));
      }
    }
    units[At(10, 5)] = 0;  // units nodata
    units[At(40, 20)] = 0;
    for (int r = 30; r < 33; ++r) {
      for (int c = 50; c < 53; ++c) dem[At(c, r)] = kDemNodata;  // a DEM hole
    }
    testing::WriteTestRaster(units_, grid_, GDT_Int16, units, 0.0);
    testing::WriteTestRaster(dem_, grid_, GDT_Float32, dem, kDemNodata, "m");
  }

  static double X(int c) { return (c + 0.5) * 10.0; }
  double Y(int r) const { return (grid_.height - r - 0.5) * 10.0; }
  std::size_t At(int c, int r) const { return static_cast<std::size_t>(r * grid_.width + c); }

  std::string Inputs() const {
    return "--vehicle fed_alpha --units-raster " + units_ + " --legend " + legend_ + " --dem " +
           dem_ + " --out " + out_;
  }

  // Runs a command that must fail with exit 2 and write nothing.
  void ExpectRefused(const std::string& args, const std::vector<std::string>& message) {
    const testing::CliRun run = RunCli("map " + args);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    for (const std::string& part : message) EXPECT_THAT(run.err, HasSubstr(part));
    EXPECT_FALSE(fs::exists(out_)) << args;
    for (const auto& entry : fs::directory_iterator(dir_.path())) {
      EXPECT_THAT(entry.path().filename().string(), ::testing::Not(HasSubstr("partial")));
    }
  }

  testing::TempDir dir_;
  testing::TestGrid grid_;
  std::string units_, dem_, legend_, out_;
};

TEST_F(MapTest, EveryPixelIsItsUnitsGoNoGoAndSpeedAtItsSlope) {
  const testing::CliRun run = RunCli("map " + Inputs());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const TestRaster go = ReadTestRaster(out_ + "/go.tif");
  const TestRaster speed = ReadTestRaster(out_ + "/speed_kmh.tif");
  const TestRaster reason = ReadTestRaster(out_ + "/reason.tif");
  const TestRaster margin = ReadTestRaster(out_ + "/margin.tif");
  const TestRaster slope = ReadTestRaster(out_ + "/slope_pct.tif");
  std::vector<std::unique_ptr<VehicleModel>> models;
  std::vector<SlopeHoldLevel> levels;
  for (const char* id : kTerrains) {
    models.push_back(std::make_unique<VehicleModel>(FedAlpha(), Db().Find(id)));
    levels.push_back(SolveGoNoGoLevel(*models.back()));
  }
  SpeedOptions speed_options;
  speed_options.cutoff_m_per_s = 8.0 / 3.6;  // the map's default cut-off
  int go_pixels = 0, nogo_pixels = 0, exact_slopes = 0, below_cutoff = 0;
  for (int r = 0; r < grid_.height; ++r) {
    for (int c = 0; c < grid_.width; ++c) {
      const double s = slope.at(c, r);
      if (go.at(c, r) == 255) continue;  // nodata: below
      const std::size_t u = static_cast<std::size_t>(r / 16);
      const GoNoGoResult g = EvaluateGoNoGo(*models[u], levels[u], s);
      const SpeedResult v = ComputeSpeedMadeGood(*models[u], FedAlphaSpeed(), s, {}, speed_options);
      const bool expected_go = g.go_equilibrium && v.go;
      ASSERT_EQ(go.at(c, r), expected_go ? 1 : 0) << c << "," << r << " slope " << s;
      MapReason expected = MapReason::kGo;
      if (!g.go_equilibrium) {
        expected = NoGoReason(g.status_equilibrium);
      } else if (v.nogo) {
        expected = NoGoReason(v.limited_by);
      } else if (!v.go) {
        expected = MapReason::kBelowCutoff;
      }
      ASSERT_EQ(reason.at(c, r), static_cast<double>(expected)) << c << "," << r;
      ASSERT_NEAR(margin.at(c, r), g.dp_coeff_slope_equilibrium, kMarginTol) << c << "," << r;
      const double expected_speed = g.go_equilibrium && !v.nogo ? 3.6 * v.speed_m_per_s : 0.0;
      ASSERT_NEAR(speed.at(c, r), expected_speed, kSpeedTolKmh) << c << "," << r;
      go_pixels += expected_go;
      nogo_pixels += !expected_go;
      below_cutoff += expected == MapReason::kBelowCutoff;
      const bool inside = c > 0 && r > 0 && c + 1 < grid_.width && r + 1 < grid_.height &&
                          !(c >= 49 && c <= 53 && r >= 29 && r <= 33);
      if (inside) {
        const double known = 100.0 * std::hypot(2 * kK * X(c), 2 * kM * Y(r));
        ASSERT_NEAR(s, known, 1e-5 * known + 1e-6) << c << "," << r;  // Float32 of the exact slope
        ++exact_slopes;
      }
    }
  }
  EXPECT_GT(go_pixels, 1000);  // the ramp crosses the wet soil's and the sand's limits
  EXPECT_GT(nogo_pixels, 300);
  EXPECT_GT(exact_slopes, 2500);
  EXPECT_GT(below_cutoff, 10);
  EXPECT_THAT(run.err, HasSubstr("3061 of 3072 pixels mapped (11 nodata)"));
}

TEST_F(MapTest, GonogoAndSpeedGiveThePixelsVerdictsForTheirUnitAndSlope) {
  ASSERT_EQ(RunCli("map " + Inputs()).exit_code, 0);
  const TestRaster go = ReadTestRaster(out_ + "/go.tif");
  const TestRaster speed = ReadTestRaster(out_ + "/speed_kmh.tif");
  const TestRaster slope = ReadTestRaster(out_ + "/slope_pct.tif");
  std::string units = "unit_id,slope_pct,terrain_id\n";
  std::vector<std::pair<int, int>> pixels;
  for (int r = 1; r < grid_.height; r += 5) {
    for (int c = 0; c < grid_.width; c += 3) {
      if (go.at(c, r) == 255) continue;
      units += std::to_string(c) + "_" + std::to_string(r) + "," + FormatNumber(slope.at(c, r)) +
               "," + kTerrains[r / 16] + "\n";
      pixels.emplace_back(c, r);
    }
  }
  const std::string units_file = dir_.Write("units.csv", units);
  const testing::CliRun gonogo = RunCli("gonogo --vehicle fed_alpha --units " + units_file);
  const testing::CliRun speed_run =
      RunCli("speed --vehicle fed_alpha --cutoff-kmh 8 --units " + units_file);
  ASSERT_EQ(gonogo.exit_code, 0) << gonogo.err;
  ASSERT_EQ(speed_run.exit_code, 0) << speed_run.err;
  const std::vector<std::string> g_rows = Lines(gonogo.out), s_rows = Lines(speed_run.out);
  ASSERT_EQ(g_rows.size(), pixels.size() + 1);
  ASSERT_EQ(s_rows.size(), pixels.size() + 1);
  ASSERT_THAT(s_rows[0], ::testing::StartsWith(
                             "unit_id,terrain_id,slope_pct,direction,speed_kmh,limited_by,slip,"
                             "wheel_power_kW,go_speed"));
  int nogo = 0, slow = 0;
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    const auto [c, r] = pixels[k];
    const std::vector<std::string> g = SplitCsvLine(g_rows[k + 1], "gonogo", 0);
    const std::vector<std::string> v = SplitCsvLine(s_rows[k + 1], "speed", 0);
    const bool equilibrium = g[7] == "GO";  // go_equilibrium
    EXPECT_EQ(go.at(c, r), equilibrium && v[8] == "GO" ? 1.0 : 0.0) << s_rows[k + 1];
    double speed_kmh = 0.0;
    ASSERT_TRUE(ParseNumber(v[4], &speed_kmh));
    if (equilibrium) {
      EXPECT_NEAR(speed.at(c, r), speed_kmh, kSpeedTolKmh) << s_rows[k + 1];
    }
    nogo += go.at(c, r) == 0.0;
    slow += equilibrium && v[8] == "NOGO" && speed_kmh > 0.0;
  }
  EXPECT_GT(nogo, 10);
  EXPECT_GT(slow, 0);  // moving, below the cut-off
}

TEST_F(MapTest, OutputsKeepTheGeoreferencingAndNodata) {
  ASSERT_EQ(RunCli("map " + Inputs()).exit_code, 0);
  const TestRaster dem = ReadTestRaster(dem_);
  for (const char* name :
       {"go.tif", "speed_kmh.tif", "reason.tif", "margin.tif", "slope_pct.tif"}) {
    SCOPED_TRACE(name);
    const TestRaster r = ReadTestRaster(out_ + "/" + name);
    EXPECT_EQ(r.width, grid_.width);
    EXPECT_EQ(r.height, grid_.height);
    EXPECT_EQ(r.geotransform, grid_.geotransform);
    EXPECT_TRUE(testing::SameCrs(r.crs_wkt, dem.crs_wkt));
    EXPECT_EQ(r.block_x, 256);
    EXPECT_EQ(r.block_y, 256);
    EXPECT_EQ(r.compression, "DEFLATE");
    const bool byte = r.data_type == "Byte";
    EXPECT_EQ(r.nodata, byte ? 255.0 : kDemNodata);  // the DEM's own nodata for Float32
    const double nodata = *r.nodata;
    EXPECT_EQ(r.at(10, 5), nodata);  // units nodata
    EXPECT_EQ(r.at(40, 20), nodata);
    EXPECT_EQ(r.at(51, 31), nodata);  // DEM hole
    EXPECT_EQ(r.at(50, 30), nodata);
    EXPECT_NE(r.at(49, 31), nodata);  // its rim keeps a slope (one-sided differences)
    EXPECT_NE(r.at(11, 5), nodata);
    int count = 0;
    for (double v : r.values) count += v == nodata;
    EXPECT_EQ(count, 11);
  }
}

TEST_F(MapTest, TablesCountThePixels) {
  ASSERT_EQ(RunCli("map " + Inputs()).exit_code, 0);
  const TestRaster go = ReadTestRaster(out_ + "/go.tif");
  const TestRaster reason = ReadTestRaster(out_ + "/reason.tif");
  std::map<int, int> pixels, go_pixels, per_reason;
  for (int r = 0; r < grid_.height; ++r) {
    for (int c = 0; c < grid_.width; ++c) {
      ++per_reason[static_cast<int>(reason.at(c, r))];
      if (go.at(c, r) == 255) continue;
      ++pixels[1 + r / 16];
      go_pixels[1 + r / 16] += go.at(c, r) == 1;
    }
  }
  const std::vector<std::string> summary = Lines(testing::ReadWholeFile(out_ + "/summary.csv"));
  ASSERT_EQ(summary.size(), 5u);
  EXPECT_EQ(summary[0], "code,unit_id,pixels,area_km2,go_share,mean_speed_kmh,mean_speed_go_kmh");
  const char* const ids[] = {"dry", "wet", "sand"};
  for (int u = 1; u <= 3; ++u) {
    EXPECT_THAT(summary[static_cast<std::size_t>(u)],
                ::testing::StartsWith(
                    std::to_string(u) + "," + ids[u - 1] + "," + std::to_string(pixels[u]) + "," +
                    FormatSignificant(pixels[u] * 100.0 / 1e6, 12) + "," +
                    FormatNumber(static_cast<double>(go_pixels[u]) / pixels[u]) + ","));
  }
  EXPECT_THAT(summary[4], ::testing::StartsWith("all,all,3061,0.3061,"));
  const std::vector<std::string> codes = Lines(testing::ReadWholeFile(out_ + "/reason_codes.csv"));
  EXPECT_EQ(codes[0], "code,reason,pixels,meaning");
  for (const std::string& line : codes) {
    if (line == codes[0]) continue;
    const std::vector<std::string> f = SplitCsvLine(line, "reason_codes.csv", 0);
    EXPECT_EQ(f[2], std::to_string(per_reason[std::stoi(f[0])])) << line;
  }
  EXPECT_THAT(codes, ::testing::Contains(HasSubstr("1,traction,")));
  EXPECT_THAT(codes, ::testing::Contains(HasSubstr("255,nodata,11,")));
  // Every code has its row, in code order: the pixel counts sum to the raster.
  ASSERT_EQ(codes.size(), 13u);  // header, codes 0-10, nodata
  std::uint64_t counted = 0;
  for (std::size_t k = 1; k < codes.size(); ++k) {
    const std::vector<std::string> f = SplitCsvLine(codes[k], "reason_codes.csv", 0);
    EXPECT_EQ(f[0], k + 1 < codes.size() ? std::to_string(k - 1) : "255") << codes[k];
    counted += std::stoull(f[2]);
  }
  EXPECT_EQ(counted, static_cast<std::uint64_t>(grid_.width) * grid_.height);
  EXPECT_THAT(codes, ::testing::Contains(HasSubstr("10,cone-index,")));
  for (const char* name : {"/go.png", "/speed_kmh.png"}) {
    EXPECT_EQ(testing::ReadWholeFile(out_ + name).substr(1, 3), "PNG") << name;
  }
}

TEST_F(MapTest, ConeIndexUnitsBelowTheVehicleConeIndexAreNoGoAtEverySlope) {
  // FED-Alpha VCI1 163.9 kPa, VCI50 376.1 kPa (MODEL.md C3): 90 kPa of clay
  // is below both, 250 kPa only below VCI50; the sand keeps its verdicts.
  legend_ = dir_.Write("legend_ci.csv",
                       "value,unit_id,terrain_id,rci_kPa,soil_class\n1,soft,,90,fine\n"
                       "2,firm,,250,fine\n3,sand,krc_2ns_sand_2018_06_01,,\n");
  const auto reasons = [&](const std::string& passes) {
    fs::remove_all(out_);
    const testing::CliRun run = RunCli("map " + Inputs() + " --passes " + passes);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    std::map<int, std::set<int>> per_unit;  // unit -> reason codes of its pixels
    const TestRaster reason = ReadTestRaster(out_ + "/reason.tif");
    const TestRaster go = ReadTestRaster(out_ + "/go.tif");
    for (int r = 0; r < grid_.height; ++r) {
      for (int c = 0; c < grid_.width; ++c) {
        if (go.at(c, r) == 255) continue;
        per_unit[1 + r / 16].insert(static_cast<int>(reason.at(c, r)));
      }
    }
    return per_unit;
  };
  const auto one = reasons("1");
  EXPECT_EQ(one.at(1), std::set<int>{10});
  EXPECT_EQ(one.at(2).count(10), 0u);
  EXPECT_EQ(one.at(3).count(10), 0u);
  const auto fifty = reasons("50");
  EXPECT_EQ(fifty.at(1), std::set<int>{10});
  EXPECT_EQ(fifty.at(2), std::set<int>{10});
  EXPECT_EQ(fifty.at(3), one.at(3));
  fs::remove_all(out_);
  ExpectRefused(Inputs() + " --passes 7", {"--passes"});
}

TEST_F(MapTest, HeadingGivesTheSlopeAlongTravelAndItsCrossSlope) {
  // Travelling west on a slope that rises to the east: downhill along
  // travel; the cross slope is the north-south part, rising to the right
  // (north) as y grows.
  ASSERT_EQ(RunCli("map " + Inputs() + " --heading-deg 270").exit_code, 0);
  const TestRaster slope = ReadTestRaster(out_ + "/slope_pct.tif");
  const TestRaster cross = ReadTestRaster(out_ + "/cross_slope_pct.tif");
  for (int c : {5, 30, 60}) {
    const int r = 20;
    EXPECT_NEAR(slope.at(c, r), -100 * 2 * kK * X(c), 1e-4) << c;
    EXPECT_NEAR(cross.at(c, r), 100 * 2 * kM * Y(r), 1e-4) << c;
  }
}

TEST_F(MapTest, ThreadCountDoesNotChangeAnyPixel) {
  ASSERT_EQ(RunCli("map " + Inputs() + " --threads 1").exit_code, 0);
  const std::string one = out_ + "_1";
  fs::rename(out_, one);
  ASSERT_EQ(RunCli("map " + Inputs() + " --threads 2").exit_code, 0);
  for (const char* name :
       {"go.tif", "speed_kmh.tif", "reason.tif", "margin.tif", "slope_pct.tif"}) {
    EXPECT_EQ(ReadTestRaster(one + "/" + name).values, ReadTestRaster(out_ + "/" + name).values)
        << name;
  }
  EXPECT_EQ(testing::ReadWholeFile(one + "/summary.csv"),
            testing::ReadWholeFile(out_ + "/summary.csv"));
}

// The unit tables' profiles cut into blocks of any size (as an MPI job
// hands them out: docs/SCALING.md) give the same directory byte for byte.
TEST_F(MapTest, BlocksOfTableTasksDoNotChangeAnyByte) {
  const std::string uncertainty =
      dir_.Write("u.csv", "parameter,distribution,cv\nphi_deg,normal,0.1\nK_cm,lognormal,0.2\n");
  const std::string samples = " --samples 6 --uncertainty " + uncertainty + " --seed 2";
  ASSERT_EQ(RunCli("map " + Inputs() + samples + " --threads 2").exit_code, 0);
  const std::string automatic = out_ + "_automatic";
  fs::rename(out_, automatic);
  const testing::CliRun run = RunCli("map " + Inputs() + samples + " --threads 1 --block-tasks 1");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(automatic)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(testing::ReadWholeFile(entry.path().string()),
              testing::ReadWholeFile(out_ + "/" + name))
        << name;
    ++files;
  }
  EXPECT_EQ(files, static_cast<std::size_t>(
                       std::distance(fs::directory_iterator(out_), fs::directory_iterator())));
  EXPECT_GE(files, 15u);
  fs::remove_all(out_);
  ExpectRefused(Inputs() + " --block-tasks 1.5", {"--block-tasks", "1.5"});
}

TEST_F(MapTest, SrunTasksWithoutAnMpiPluginAreRefused) {
  ::setenv("SLURM_STEP_NUM_TASKS", "3", 1);
  const testing::CliRun run = RunCli("map " + Inputs());
  ::unsetenv("SLURM_STEP_NUM_TASKS");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("srun --mpi=pmix"));
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(MapTest, ProbabilityOfGoIsUqsForAOneUnitOneSlopeMap) {
  // Every pixel unit 1 = the wet soil, at 44 % (near its limit).
  testing::TestGrid small;
  small.width = 5;
  small.height = 4;
  const std::string units = dir_.path() + "/one.tif", slope = dir_.path() + "/slope.tif";
  testing::WriteTestRaster(units, small, GDT_Byte, std::vector<std::int32_t>(20, 1));
  testing::WriteTestRaster(slope, small, GDT_Float32, std::vector<double>(20, 44.0));
  const std::string legend = dir_.Write("wet.csv", "value,terrain_id\n1,krc_fgs_wet_2018_06_05\n");
  const std::string uncertainty =
      dir_.Write("u.csv",
                 "parameter,distribution,cv\nphi_deg,normal,0.1\n"
                 "kphi_kN_per_m^(n+2),lognormal,0.3\nK_cm,lognormal,0.2\n");
  const testing::CliRun map =
      RunCli("map --vehicle fed_alpha --units-raster " + units + " --legend " + legend +
             " --slope-raster " + slope + " --samples 64 --uncertainty " + uncertainty +
             " --seed 5 --cutoff-kmh 0 --out " + out_);
  ASSERT_EQ(map.exit_code, 0) << map.err;
  const testing::CliRun uq =
      RunCli("uq --vehicle fed_alpha --units " +
             dir_.Write("one.csv", "unit_id,slope_pct,terrain_id\nu,44,krc_fgs_wet_2018_06_05\n") +
             " --samples 64 --uncertainty " + uncertainty + " --seed 5");
  ASSERT_EQ(uq.exit_code, 0) << uq.err;
  const std::vector<std::string> rows = Lines(uq.out);
  ASSERT_EQ(rows.size(), 2u);
  const std::vector<std::string> f = SplitCsvLine(rows[1], "uq", 0);
  double p = 0.0;
  ASSERT_TRUE(ParseNumber(f[3], &p)) << rows[0];  // p_go_equilibrium
  ASSERT_GT(p, 0.05);
  ASSERT_LT(p, 0.95);
  const TestRaster p_go = ReadTestRaster(out_ + "/p_go.tif");
  for (double v : p_go.values) ASSERT_EQ(v, static_cast<double>(static_cast<float>(p)));
  for (const auto& [tag, c] :
       std::vector<std::pair<std::string, double>>{{"c10", 0.1}, {"c50", 0.5}, {"c90", 0.9}}) {
    const TestRaster go = ReadTestRaster(out_ + "/go_" + tag + ".tif");
    EXPECT_EQ(go.values[0], p >= c ? 1.0 : 0.0) << tag;
  }
  for (const char* tag : {"c10", "c50", "c90"}) {
    const TestRaster speed = ReadTestRaster(out_ + "/speed_kmh_" + tag + ".tif");
    const TestRaster go = ReadTestRaster(out_ + "/go_" + tag + ".tif");
    EXPECT_EQ(speed.values[0] > 0.0, go.values[0] == 1.0) << tag;  // S7
  }
  EXPECT_TRUE(fs::exists(out_ + "/p_go.png"));
  const std::vector<std::string> summary = Lines(testing::ReadWholeFile(out_ + "/summary.csv"));
  EXPECT_EQ(summary[0],
            "code,unit_id,pixels,area_km2,go_share,mean_speed_kmh,mean_speed_go_kmh,"
            "p_go_mean,go_share_c10,mean_speed_kmh_c10,go_share_c50,"
            "mean_speed_kmh_c50,go_share_c90,mean_speed_kmh_c90");
}

TEST_F(MapTest, AProblemFileGivesUqsProbabilityAndAnUncertaintyFileThereItsOwnMaps) {
  testing::TestGrid small;
  small.width = 4;
  small.height = 3;
  const std::string units = dir_.path() + "/one.tif", slope = dir_.path() + "/slope.tif";
  testing::WriteTestRaster(units, small, GDT_Byte, std::vector<std::int32_t>(12, 1));
  testing::WriteTestRaster(slope, small, GDT_Float32, std::vector<double>(12, 44.0));
  const std::string legend = dir_.Write("wet.csv", "value,terrain_id\n1,krc_fgs_wet_2018_06_05\n");
  const std::string problem = dir_.Write("p.csv",
                                         "parameter,distribution,mean,sd,cv,min,max\n"
                                         "phi_deg,truncated-normal,,3,,20,40\n"
                                         "kphi_kN_per_m^(n+2),lognormal,,,0.3,,\n"
                                         "K_cm,uniform,,,,2,4\n"
                                         "rank_correlation,phi_deg,kphi_kN_per_m^(n+2)\n"
                                         "phi_deg,1,0.5\nkphi_kN_per_m^(n+2),0.5,1\n");
  const std::string base = "map --vehicle fed_alpha --units-raster " + units + " --legend " +
                           legend + " --slope-raster " + slope +
                           " --samples 64 --seed 5 --cutoff-kmh 0 --out ";
  const testing::CliRun map = RunCli(base + out_ + " --problem " + problem);
  ASSERT_EQ(map.exit_code, 0) << map.err;
  const testing::CliRun uq =
      RunCli("uq --vehicle fed_alpha --units " +
             dir_.Write("one.csv", "unit_id,slope_pct,terrain_id\nu,44,krc_fgs_wet_2018_06_05\n") +
             " --samples 64 --problem " + problem + " --seed 5");
  ASSERT_EQ(uq.exit_code, 0) << uq.err;
  const std::vector<std::string> rows = Lines(uq.out);
  ASSERT_EQ(rows.size(), 2u);
  double p = 0.0;
  ASSERT_TRUE(ParseNumber(SplitCsvLine(rows[1], "uq", 0)[3], &p)) << rows[0];
  const TestRaster p_go = ReadTestRaster(out_ + "/p_go.tif");
  for (double v : p_go.values) ASSERT_EQ(v, static_cast<double>(static_cast<float>(p)));
  // An uncertainty file read through --problem gives the directory of --uncertainty.
  const std::string uncertainty =
      dir_.Write("u.csv", "parameter,distribution,cv\nphi_deg,normal,0.1\nK_cm,lognormal,0.2\n");
  const std::string a = dir_.path() + "/a", b = dir_.path() + "/b";
  ASSERT_EQ(RunCli(base + a + " --uncertainty " + uncertainty).exit_code, 0);
  ASSERT_EQ(RunCli(base + b + " --problem " + uncertainty).exit_code, 0);
  for (const char* file : {"p_go.tif", "summary.csv", "go_c50.tif"}) {
    EXPECT_EQ(testing::ReadWholeFile(a + "/" + file), testing::ReadWholeFile(b + "/" + file))
        << file;
  }
  const testing::CliRun both =
      RunCli(base + dir_.path() + "/c --problem " + problem + " --uncertainty " + uncertainty);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_THAT(both.err, HasSubstr("either --uncertainty FILE or --problem FILE"));
}

TEST_F(MapTest, BadInputsExitTwoNamingTheFileAndWriteNothing) {
  const std::string base =
      "--vehicle fed_alpha --units-raster " + units_ + " --legend " + legend_ + " --out " + out_;
  testing::TestGrid g = grid_;
  std::vector<double> flat(static_cast<std::size_t>(g.width * g.height), 10.0);
  std::vector<std::int32_t> ones(flat.size(), 1);

  g.epsg = 4326;  // geographic, aligned with a geographic units raster
  g.geotransform = {-88.5, 1e-4, 0, 47.2, 0, -1e-4};
  const std::string geo_dem = dir_.path() + "/geo_dem.tif", geo_units = dir_.path() + "/geo_u.tif";
  testing::WriteTestRaster(geo_dem, g, GDT_Float32, flat);
  testing::WriteTestRaster(geo_units, g, GDT_Int16, ones);
  ExpectRefused("--vehicle fed_alpha --units-raster " + geo_units + " --legend " + legend_ +
                    " --dem " + geo_dem + " --out " + out_,
                {"geo_dem.tif: CRS 'WGS 84' is geographic", "projected CRS in metres"});

  g = grid_;
  g.geotransform[0] += 10.0;  // one pixel east
  const std::string shifted = dir_.path() + "/shifted.tif";
  testing::WriteTestRaster(shifted, g, GDT_Float32, flat);
  ExpectRefused(base + " --dem " + shifted,
                {"units.tif and " + shifted + " do not align: geotransform", "500000", "500010"});

  g = grid_;
  g.height -= 1;
  const std::string shorter = dir_.path() + "/short.tif";
  testing::WriteTestRaster(shorter, g, GDT_Float32,
                           std::vector<double>(static_cast<std::size_t>(g.width * g.height), 1.0));
  ExpectRefused(base + " --dem " + shorter, {"do not align: size 64 x 48 vs 64 x 47 pixels"});

  g = grid_;
  g.epsg = 32617;
  const std::string other_crs = dir_.path() + "/utm17.tif";
  testing::WriteTestRaster(other_crs, g, GDT_Float32, flat);
  ExpectRefused(base + " --dem " + other_crs,
                {"do not align: CRS 'WGS 84 / UTM zone 16N' vs 'WGS 84 / UTM zone 17N'"});

  const std::string feet = dir_.path() + "/feet.tif";
  testing::WriteTestRaster(feet, grid_, GDT_Float32, flat, std::nullopt, "ft");
  ExpectRefused(base + " --dem " + feet,
                {"feet.tif: elevation unit 'ft': expected elevations in metres"});

  const std::string two = dir_.Write("two.csv", "value,terrain_id\n1,krc_asphalt\n2,krc_gravel\n");
  ExpectRefused("--vehicle fed_alpha --units-raster " + units_ + " --legend " + two + " --dem " +
                    dem_ + " --out " + out_,
                {"units.tif: code 3 at pixel (col 0, row 32, from 0) has no row in " + two,
                 "(its codes: 1, 2)"});

  const std::string bad = dir_.Write("bad.csv",
                                     "value,terrain_id,n,keq_kN_per_m^(n+2),c_kPa,phi_deg,K_cm\n"
                                     "1,krc_asphalt,,,,,\n2,,0.8,1000,1,65,2\n3,krc_gravel,,,,,\n");
  ExpectRefused("--vehicle fed_alpha --units-raster " + units_ + " --legend " + bad + " --dem " +
                    dem_ + " --out " + out_,
                {"bad.csv:3: code 2: inline terrain", "phi_deg"});

  const std::string float_units = dir_.path() + "/float_units.tif";
  testing::WriteTestRaster(float_units, grid_, GDT_Float32, flat);
  ExpectRefused("--vehicle fed_alpha --units-raster " + float_units + " --legend " + legend_ +
                    " --dem " + dem_ + " --out " + out_,
                {"float_units.tif: band 1 is Float32: expected an integer band"});

  ExpectRefused(base + " --slope-raster " + dem_ + " --heading-deg 10",
                {"--heading-deg needs --dem"});
  ExpectRefused(base, {"expected one of --dem FILE and --slope-raster FILE"});
  ExpectRefused(base + " --dem " + dem_ + " --samples 4 --uncertainty " +
                    dir_.Write("s.csv", "parameter,distribution,cv\nslope_pct,normal,0.1\n"),
                {"s.csv:2: field 'parameter' = 'slope_pct'"});
  // No silent loss, as uq: kphi on the keq-form unit 'dry' (KRC 5 June FGS).
  ExpectRefused(base + " --dem " + dem_ + " --samples 4 --uncertainty " +
                    dir_.Write("k.csv",
                               "parameter,distribution,cv\n"
                               "kphi_kN_per_m^(n+2),lognormal,0.3\n"),
                {"unit 'dry': ", "k.csv:2: field 'parameter' = 'kphi_kN_per_m^(n+2)'",
                 "terrain 'krc_fgs_dry_2018_06_05' is keq-form", "use keq_kN_per_m^(n+2)"});
  ExpectRefused(base + " --dem " + dem_ + " --direction sideways",
                {"--direction", "up, down or both"});

  fs::create_directory(out_);
  std::ofstream(out_ + "/keep.txt") << "mine";
  const testing::CliRun run = RunCli("map " + base + " --dem " + dem_);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("directory exists and is not empty"));
  EXPECT_EQ(testing::ReadWholeFile(out_ + "/keep.txt"), "mine");
  EXPECT_EQ(RunCli("map " + base + " --dem " + dem_ + " --overwrite").exit_code, 0);
  EXPECT_FALSE(fs::exists(out_ + "/keep.txt"));
  EXPECT_TRUE(fs::exists(out_ + "/go.tif"));
}

// Starts `terramob-map map ARGS` in the background; returns its pid.
pid_t Spawn(const std::vector<std::string>& args) {
  const std::string helper = (fs::path(TERRAMOB_CLI_PATH).parent_path() / "terramob-map").string();
  std::vector<std::string> all = {helper, "map"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, helper.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

TEST_F(MapTest, AnInterruptedRunLeavesNoDirectory) {
  // Enough realisations to take seconds; stopped after a moment.
  const std::string uncertainty =
      dir_.Write("u.csv", "parameter,distribution,cv\nphi_deg,normal,0.1\nK_cm,lognormal,0.2\n");
  const std::vector<std::string> args = {"--vehicle",      kSource + "/vehicles/fed_alpha.ini",
                                         "--units-raster", units_,
                                         "--legend",       legend_,
                                         "--dem",          dem_,
                                         "--samples",      "5000",
                                         "--uncertainty",  uncertainty,
                                         "--out",          out_};
  for (int signal : {SIGINT, SIGTERM, SIGKILL}) {
    SCOPED_TRACE(signal);
    const pid_t pid = Spawn(args);
    ASSERT_GT(pid, 0);
    // Mid-run: once the partial directory exists (the inputs are read).
    const std::string partial = out_ + ".partial-" + std::to_string(pid);
    for (int k = 0; k < 1000 && !fs::exists(partial); ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(fs::exists(partial));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ::kill(pid, signal);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before the signal";
    EXPECT_EQ(WTERMSIG(status), signal);
    EXPECT_FALSE(fs::exists(out_));
    // A stop the process sees removes its partial directory; SIGKILL cannot.
    EXPECT_EQ(fs::exists(partial), signal == SIGKILL);
    fs::remove_all(partial);
  }
}

}  // namespace
}  // namespace terramob
