// Batch evaluation of points files (FORMATS.md P4): the products of one point,
// statuses, order and thread independence, streaming resume after SIGKILL.

#include "terramob/studies/batch.hpp"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "support/bundled_data.hpp"
#include "support/fixtures.hpp"
#include "support/run_cli.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/batch_run.hpp"
#include "terramob/io/batch_writer.hpp"
#include "terramob/io/points_reader.hpp"
#include "terramob/io/points_writer.hpp"
#include "terramob/io/ranges_reader.hpp"
#include "terramob/io/vehicle_reader.hpp"
#include "terramob/numerics/vector_math.hpp"
#include "terramob/products/go_nogo.hpp"
#include "terramob/products/gradeability.hpp"
#include "terramob/products/speed_made_good.hpp"
#include "terramob/vehicle/vehicle_solver.hpp"

namespace terramob {
namespace {

using testing::FileExists;
using ::testing::HasSubstr;
using testing::ReadWholeFile;
using testing::RunCli;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

const std::string kSource = TERRAMOB_SOURCE_DIR;
const std::string kVehicle = kSource + "/vehicles/fed_alpha.ini";

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "batch_" + std::to_string(::getpid()) + "_" + name;
}

void RemoveOutputs(const std::string& out) {
  std::remove(out.c_str());
  std::remove(BatchPartialPath(out).c_str());
}

// A point of a design, with its line as written (messages).
struct DesignPoint {
  Point point;
  std::string text;
};

// `points` of a Sobol design over tests/data/ranges_wide.csv (n 0.3-1.6,
// kc, kphi, c, K and Au over one to two decades, phi 15-45 deg, k0 0-300
// MN/m^3, slope -30..70 %) about the CGS dry terrain, written and read
// back as batch reads them.
std::vector<DesignPoint> WideDesign(const std::string& name, std::uint64_t points,
                                    std::uint64_t seed = 0) {
  const std::string path = TempPath(name);
  {
    std::ofstream out(path, std::ios::binary);
    DesignOptions options;
    options.kind = DesignKind::kSobol;
    options.points = points;
    options.seed = seed;
    WriteDoePoints(out, ReadRangesFile(kSource + "/tests/data/ranges_wide.csv"), options,
                   MakeDoeBase(testing::KrcCgsDry0605(), 0.0));
  }
  std::vector<DesignPoint> design;
  {
    PointsReader reader(path);
    PointLine line;
    while (reader.Next(&line)) {
      design.push_back({ParsePointRow(reader.layout(), line.text, path, line.line), line.text});
    }
  }
  std::remove(path.c_str());
  return design;
}

// Every number of a batch row is finite where it is written; a number is
// left out only when the status is not ok.
::testing::AssertionResult FiniteOrNotOk(const BatchOutcome& b) {
  for (const auto& value : {b.dp_coeff_20, b.dp_coeff_90, b.thrust_coeff_90, b.resistance_coeff_90,
                            b.rut_depth_90_m, b.grade_rule_90_pct, b.grade_equilibrium_pct}) {
    if (value && !std::isfinite(*value)) {
      return ::testing::AssertionFailure() << "a number is not finite: " << *value;
    }
    if (!value && b.status.ok()) return ::testing::AssertionFailure() << "an ok row lacks a number";
  }
  return ::testing::AssertionSuccess();
}

TEST(BatchColumns, TheDocumentedResultColumns) {
  const std::vector<std::string> expected = {"dp_coeff_20",
                                             "dp_coeff_90",
                                             "thrust_coeff_90",
                                             "resistance_coeff_90",
                                             "rut_depth_90_m",
                                             "grade_rule_90_pct",
                                             "grade_equilibrium_pct",
                                             "go_rule",
                                             "go_equilibrium",
                                             "status",
                                             "speed_kmh",
                                             "limited_by",
                                             "dp_coeff_slope_equilibrium",
                                             "margin",
                                             "reason"};
  EXPECT_EQ(BatchResultColumns(), expected);
  // gonogo's three columns come last, so readers of the earlier ones keep working.
  EXPECT_EQ(BatchHeaderLine({"point_id", "slope_pct"}),
            "point_id,slope_pct,dp_coeff_20,dp_coeff_90,thrust_coeff_90,resistance_coeff_90,"
            "rut_depth_90_m,grade_rule_90_pct,grade_equilibrium_pct,go_rule,go_equilibrium,"
            "status,speed_kmh,limited_by,dp_coeff_slope_equilibrium,margin,reason\n");
}

TEST(EvaluateBatchPoint, TheGoNoGoColumnsAreThoseOfGonogoAtTheSlipLimit) {
  const VehicleParams vehicle = ReadVehicleFile(kVehicle);
  const TerrainParams terrain = testing::KrcCgsDry0605();
  const VehicleModel model(vehicle, terrain);
  const VehicleState level90 = SolveGoNoGoLevel(model, 0.9).at_limit;
  for (const double limit : {0.9, 0.3}) {
    for (const double slope_pct : {0.0, 20.0, 45.0}) {
      const BatchOutcome b = EvaluateBatchPoint(vehicle, {}, terrain, slope_pct, nullptr, limit);
      const GoNoGoResult go = EvaluateGoNoGo(model, slope_pct, limit);
      SCOPED_TRACE(std::to_string(limit) + " " + std::to_string(slope_pct));
      ASSERT_TRUE(b.dp_coeff_slope_equilibrium.has_value());
      EXPECT_EQ(*b.dp_coeff_slope_equilibrium, go.dp_coeff_slope_equilibrium);
      ASSERT_TRUE(b.margin.has_value());
      EXPECT_EQ(*b.margin, go.margin);
      EXPECT_STREQ(b.reason, go.reason);
      EXPECT_EQ(b.go_rule, go.go_rule);
      EXPECT_EQ(b.go_equilibrium, go.go_equilibrium);
      EXPECT_EQ(*b.grade_equilibrium_pct, ComputeGradeability(model, limit).grade_equilibrium_pct);
      // The named level-ground columns stay at 90 % slip whatever the limit.
      EXPECT_EQ(*b.dp_coeff_90, level90.DrawbarCoeff());
    }
  }
  // 45 % is beyond the CGS soil's grade (about 40 %): NOGO by traction, by that margin.
  const BatchOutcome steep = EvaluateBatchPoint(vehicle, {}, terrain, 45.0);
  EXPECT_STREQ(steep.reason, "traction");
  EXPECT_LT(*steep.margin, 0.0);
  EXPECT_STREQ(EvaluateBatchPoint(vehicle, {}, terrain, 20.0).reason, "");
  // A lower limit climbs less: 0.3 holds a smaller grade than 0.9 here.
  EXPECT_LT(*EvaluateBatchPoint(vehicle, {}, terrain, 0.0, nullptr, 0.3).grade_equilibrium_pct,
            *EvaluateBatchPoint(vehicle, {}, terrain, 0.0).grade_equilibrium_pct);
  EXPECT_THAT([&] { EvaluateBatchPoint(vehicle, {}, terrain, 0.0, nullptr, 0.0); },
              ThrowsMessage<InputError>(HasSubstr("slip_limit")));
  EXPECT_THAT([&] { EvaluateBatchPoint(vehicle, {}, terrain, 0.0, nullptr, 1.5); },
              ThrowsMessage<InputError>(HasSubstr("slip_limit")));
}

TEST(BatchSpeed, TheSpeedColumnsAreTheUphillSpeedMadeGoodAtThePointsSlope) {
  const VehicleParams v =
      ReadVehicleFile(std::string(TERRAMOB_SOURCE_DIR) + "/vehicles/fed_alpha.ini");
  const SpeedVehicle speed(v);
  const TerrainParams soil = testing::KrcCgsDry0605();
  const BatchOutcome with = EvaluateBatchPoint(v, {}, soil, 12.0, &speed);
  // Exactly the speed computed with the point's Go/NoGo slope state shared,
  // and within the search tolerance of the speed computed on its own.
  const VehicleModel model(v, soil);
  VehicleState slope;
  EvaluateGoNoGo(model, SolveGoNoGoLevel(model, kBatchHighSlip), 12.0, &slope);
  const SpeedResult shared = ComputeSpeedMadeGood(model, speed, 12.0, {}, {}, &slope);
  const SpeedResult alone = ComputeSpeedMadeGood(model, speed, 12.0);
  ASSERT_TRUE(with.speed_kmh.has_value());
  EXPECT_EQ(*with.speed_kmh, shared.speed_m_per_s * 3.6);
  EXPECT_STREQ(with.limited_by, ToString(shared.limited_by));
  EXPECT_NEAR(*with.speed_kmh, alone.speed_m_per_s * 3.6, kSpeedTol * 3.6);
  EXPECT_STREQ(with.limited_by, ToString(alone.limited_by));
  // Without a SpeedVehicle the columns stay empty; the rest is unchanged.
  const BatchOutcome without = EvaluateBatchPoint(v, {}, soil, 12.0);
  EXPECT_FALSE(without.speed_kmh.has_value());
  EXPECT_STREQ(without.limited_by, "");
  EXPECT_EQ(without.dp_coeff_90, with.dp_coeff_90);
  EXPECT_EQ(without.go_equilibrium, with.go_equilibrium);
  // A NoGo point: 0 with the reason.
  const BatchOutcome steep = EvaluateBatchPoint(v, {}, soil, 60.0, &speed);
  EXPECT_EQ(*steep.speed_kmh, 0.0);
  EXPECT_STREQ(steep.limited_by, "traction");
}

TEST(EvaluateBatchPoint, EqualsTheProductsComputedOneByOne) {
  const VehicleParams vehicle = ReadVehicleFile(kVehicle);
  const TerrainParams terrain = testing::KrcCgsDry0605();
  for (const double slope_pct : {0.0, 20.0, 45.0}) {
    const BatchOutcome b = EvaluateBatchPoint(vehicle, {}, terrain, slope_pct);
    const VehicleModel model(vehicle, terrain);
    const VehicleState level90 = SolveGoNoGoLevel(model, 0.9).at_limit;
    const VehicleState level20 = SolveBatchLowSlipLevel(model, level90);
    const GradeabilityResult grade = ComputeGradeability(model, 0.9);
    const GoNoGoResult go = EvaluateGoNoGo(model, slope_pct, 0.9);
    EXPECT_TRUE(b.status.ok()) << ToString(b.status);
    EXPECT_EQ(*b.dp_coeff_20, level20.DrawbarCoeff());
    EXPECT_EQ(*b.dp_coeff_90, level90.DrawbarCoeff());
    EXPECT_EQ(*b.thrust_coeff_90, level90.ThrustCoeff());
    EXPECT_EQ(*b.resistance_coeff_90, level90.ResistanceCoeff());
    EXPECT_EQ(*b.rut_depth_90_m, level90.rut_depth_m);
    EXPECT_DOUBLE_EQ(*b.grade_rule_90_pct, grade.grade_rule_pct);
    EXPECT_EQ(*b.grade_equilibrium_pct, grade.grade_equilibrium_pct);
    EXPECT_EQ(b.go_rule, go.go_rule);
    EXPECT_EQ(b.go_equilibrium, go.go_equilibrium);
    // DP = F - R (MODEL.md H1), so the coefficients add up.
    EXPECT_NEAR(*b.thrust_coeff_90 - *b.resistance_coeff_90, *b.dp_coeff_90, 1e-12);
  }
  // The CGS soil climbs 20 % but not 45 % (grade about 40 %).
  EXPECT_TRUE(EvaluateBatchPoint(vehicle, {}, terrain, 20.0).go_rule);
  EXPECT_FALSE(EvaluateBatchPoint(vehicle, {}, terrain, 45.0).go_rule);
}

// Two converged V3 states at one slip both have |g| <= tol W, and g falls
// with DP at a slope of at most -0.5 (MODEL.md V3, kMaxBoundingResidualSlope),
// so their DP differ by at most 4 tol W: the bound on dp_coeff_20 against a
// cold solve.
double LowSlipBound(const VehicleModel& model) { return 4.0 * model.options().drawbar_tolerance; }

// MODEL.md V3, "Warm start of batch's 20 % state": the 20 % state started
// from the 90 % one is the cold equilibrium within the V3 tolerance, with
// the same status, and it takes less work on every KRC soil (it fails if
// the start is lost); from a state that is not mobile it is the cold solve.
TEST(SolveBatchLowSlipLevel, IsTheColdStateWithinTheToleranceForLessWork) {
  const VehicleParams vehicle = testing::BundledFedAlpha();
  for (const std::string& id : testing::KrcSoilIds()) {
    const TerrainParams& terrain = testing::BundledTerrainDb().Find(id);
    const VehicleModel model(vehicle, terrain);
    const VehicleState high = SolveGoNoGoLevel(model, kBatchHighSlip).at_limit;
    ASSERT_EQ(high.status, VehicleStatus::kOk) << terrain.id;
    const VehicleState cold = SolveWithoutHitchLiftOff(model, kBatchLowSlip, 0.0);
    const VehicleState warm = SolveBatchLowSlipLevel(model, high);
    ASSERT_EQ(warm.status, VehicleStatus::kOk) << terrain.id;
    EXPECT_EQ(warm.slip, kBatchLowSlip);
    EXPECT_NEAR(warm.DrawbarCoeff(), cold.DrawbarCoeff(), LowSlipBound(model)) << terrain.id;
    EXPECT_NEAR(warm.rut_depth_m, cold.rut_depth_m, 1e-7) << terrain.id;
    EXPECT_LT(warm.wheel_evaluations, cold.wheel_evaluations) << terrain.id;
    VehicleState stuck = high;
    stuck.status = VehicleStatus::kImmobilisedHub;
    const VehicleState from_stuck = SolveBatchLowSlipLevel(model, stuck);
    EXPECT_EQ(from_stuck.drawbar_N, cold.drawbar_N) << terrain.id;
    EXPECT_EQ(from_stuck.wheel_evaluations, cold.wheel_evaluations) << terrain.id;
  }
}

// The same on 512 points of the wide design: every status equal to the cold
// solve's, DP/W within the bound.
TEST(SolveBatchLowSlipLevel, AgreesWithTheColdSolveOnTheWideDesign) {
  const std::vector<DesignPoint> design = WideDesign("wide_low.csv", 512, 5);
  const VehicleParams vehicle = ReadVehicleFile(kVehicle);
  int compared = 0;
  for (const auto& [p, text] : design) {
    std::optional<VehicleModel> model;
    try {
      model.emplace(vehicle, p.terrain);
    } catch (const InputError&) {
      continue;  // invalid-terrain: no state at all
    }
    const VehicleState high = SolveGoNoGoLevel(*model, kBatchHighSlip).at_limit;
    const VehicleState cold = SolveWithoutHitchLiftOff(*model, kBatchLowSlip, 0.0);
    const VehicleState warm = SolveBatchLowSlipLevel(*model, high);
    ASSERT_EQ(warm.status, cold.status) << text;
    if (cold.status == VehicleStatus::kOk) {
      EXPECT_NEAR(warm.DrawbarCoeff(), cold.DrawbarCoeff(), LowSlipBound(*model)) << text;
      compared += high.status == VehicleStatus::kOk;
    }
  }
  EXPECT_GT(compared, 200);  // most from a mobile 90 % state
}

// docs/STUDIES.md: the level-ground columns are functions of the terrain
// alone, and the two verdicts are the gradeabilities compared with the slope.
TEST(EvaluateBatchPoint, TheLevelGroundColumnsDoNotDependOnTheSlope) {
  const VehicleParams vehicle = ReadVehicleFile(kVehicle);
  for (const TerrainParams& terrain : {testing::KrcCgsDry0605(), testing::KrcFgsWet0605()}) {
    const BatchOutcome level = EvaluateBatchPoint(vehicle, {}, terrain, 0.0);
    ASSERT_TRUE(level.grade_equilibrium_pct.has_value()) << terrain.id;
    for (const double slope_pct : {-30.0, -5.0, 12.5, 35.0, 60.0}) {
      const BatchOutcome b = EvaluateBatchPoint(vehicle, {}, terrain, slope_pct);
      EXPECT_EQ(b.dp_coeff_20, level.dp_coeff_20) << terrain.id << " " << slope_pct;
      EXPECT_EQ(b.dp_coeff_90, level.dp_coeff_90);
      EXPECT_EQ(b.thrust_coeff_90, level.thrust_coeff_90);
      EXPECT_EQ(b.resistance_coeff_90, level.resistance_coeff_90);
      EXPECT_EQ(b.rut_depth_90_m, level.rut_depth_90_m);
      EXPECT_EQ(b.grade_rule_90_pct, level.grade_rule_90_pct);
      EXPECT_EQ(b.grade_equilibrium_pct, level.grade_equilibrium_pct);
      EXPECT_EQ(b.go_rule, *level.grade_rule_90_pct >= slope_pct) << terrain.id << " " << slope_pct;
      EXPECT_EQ(b.go_equilibrium, slope_pct <= *level.grade_equilibrium_pct)
          << terrain.id << " " << slope_pct;
    }
  }
}

TEST(EvaluateBatchPoint, ATerrainTheModelRefusesIsAStatusNotAnError) {
  TerrainParams no_k = testing::SandyLoam();
  no_k.shear_modulus_K_m.reset();
  const BatchOutcome b = EvaluateBatchPoint(ReadVehicleFile(kVehicle), {}, no_k, 5.0);
  EXPECT_FALSE(b.status.ok());
  EXPECT_THAT(ToString(b.status), StartsWith("invalid-terrain: "));
  EXPECT_THAT(b.status.invalid_terrain, HasSubstr("K_cm"));
  EXPECT_FALSE(b.dp_coeff_90.has_value());
  EXPECT_FALSE(b.grade_equilibrium_pct.has_value());
  EXPECT_FALSE(b.go_rule);
  EXPECT_FALSE(b.go_equilibrium);
  EXPECT_FALSE(b.dp_coeff_slope_equilibrium.has_value());
  EXPECT_FALSE(b.margin.has_value());
  EXPECT_STREQ(b.reason, "invalid-terrain");
}

TEST(EvaluateBatchPoint, AnImmobilisedVehicleLeavesTheNumbersEmptyAndNamesTheParts) {
  TerrainParams soft = testing::SandyLoam();  // a soil far softer than any bog
  soft.n = 1.1;
  soft.kc = 0.5e3;
  soft.kphi = 20e3;
  const BatchOutcome b = EvaluateBatchPoint(ReadVehicleFile(kVehicle), {}, soft, 0.0);
  EXPECT_NE(b.status[BatchPart::kSlip90], VehicleStatus::kOk);
  EXPECT_THAT(ToString(b.status), HasSubstr("slip90:immobilised"));
  EXPECT_THAT(ToString(b.status), HasSubstr("grade:immobilised"));
  EXPECT_FALSE(b.dp_coeff_90.has_value());
  EXPECT_FALSE(b.go_rule);
  // As gonogo: the margin capped at 0, the reason the level state's status.
  EXPECT_FALSE(b.dp_coeff_slope_equilibrium.has_value());
  ASSERT_TRUE(b.margin.has_value());
  EXPECT_EQ(*b.margin, EvaluateGoNoGo(VehicleModel(ReadVehicleFile(kVehicle), soft), 0.0).margin);
  EXPECT_LE(*b.margin, 0.0);
  EXPECT_THAT(std::string(b.reason), StartsWith("immobilised"));
  const Point point{"soft", soft, 0.0, {"soft", "0"}};
  EXPECT_THAT(FormatBatchRow(point, b), StartsWith("soft,0,,,,,,,,NOGO,NOGO,slip20:immobilised"));
}

// A wide Sobol design (tests/data/ranges_wide.csv: n 0.3-1.6, kc, kphi, c,
// K and Au over one to two decades, phi 15-45 deg, k0 0-300 MN/m^3, slope
// -30..70 %): every point gets a status, every number written is finite,
// and both mobile and immobilised points occur.
TEST(EvaluateBatchPoint, AWideDesignGivesAStatusAndFiniteNumbersEverywhere) {
  const std::vector<DesignPoint> design = WideDesign("wide.csv", 512);
  const VehicleParams vehicle = ReadVehicleFile(kVehicle);
  int ok = 0, immobilised = 0;
  for (const auto& [p, text] : design) {
    const BatchOutcome b = EvaluateBatchPoint(vehicle, {}, p.terrain, p.slope_pct);
    ASSERT_TRUE(FiniteOrNotOk(b)) << text;
    ok += b.status.ok();
    immobilised += ToString(b.status).find("immobilised") != std::string::npos;
    if (b.status.ok()) {
      EXPECT_GE(*b.rut_depth_90_m, 0.0);
      EXPECT_LT(std::fabs(*b.dp_coeff_90), 1.0) << text;
      // No soil pushes the vehicle forward (admissible rebound, T2).
      EXPECT_GE(*b.resistance_coeff_90, 0.0) << text;
      EXPECT_LE(*b.dp_coeff_90, *b.thrust_coeff_90) << text;
    }
    if (b.grade_equilibrium_pct) {       // one definition of GO (slope_hold.hpp)
      constexpr double kBandPct = 0.01;  // well above the grade tolerance (about 1e-3 %)
      if (p.slope_pct < *b.grade_equilibrium_pct - kBandPct) {
        EXPECT_TRUE(b.go_equilibrium) << text;
      } else if (p.slope_pct > *b.grade_equilibrium_pct + kBandPct) {
        EXPECT_FALSE(b.go_equilibrium) << text;
      }
    }
    if (!b.dp_coeff_90) {  // no mobile level state: NOGO by both verdicts
      EXPECT_FALSE(b.go_rule) << text;
      EXPECT_FALSE(b.go_equilibrium) << text;
    }
  }
  EXPECT_GT(ok, 100);
  EXPECT_GT(immobilised, 10);
}

// The vector evaluation of the contact integrals (MODEL.md W8) against the
// scalar one on 256 points of the wide design, speed columns included:
// DP/W and the other coefficients within 1e-6, rut within 1e-7 m, the
// equilibrium gradeability within 1e-3 % (its search tolerance), the speed
// within its search tolerance kSpeedTol, and every status, verdict, reason
// and limit equal.
TEST(EvaluateBatchPoint, VectorAndScalarMathAgreeOnTheWideDesign) {
  if (!VectorMathAvailable()) GTEST_SKIP() << "built without TERRAMOB_VECTOR_MATH";
  const std::vector<DesignPoint> design = WideDesign("wide_vector.csv", 256, 3);
  const VehicleParams vehicle = ReadVehicleFile(kVehicle);
  const SpeedVehicle speed(vehicle);
  VehicleOptions scalar_options, vector_options;
  scalar_options.wheel.vector_math = false;
  vector_options.wheel.vector_math = true;
  int ok = 0, moving = 0;
  for (const auto& [p, text] : design) {
    const BatchOutcome a =
        EvaluateBatchPoint(vehicle, scalar_options, p.terrain, p.slope_pct, &speed);
    const BatchOutcome b =
        EvaluateBatchPoint(vehicle, vector_options, p.terrain, p.slope_pct, &speed);
    ASSERT_EQ(ToString(a.status), ToString(b.status)) << text;
    EXPECT_EQ(a.go_rule, b.go_rule) << text;
    EXPECT_EQ(a.go_equilibrium, b.go_equilibrium) << text;
    EXPECT_STREQ(a.reason, b.reason) << text;
    EXPECT_STREQ(a.limited_by, b.limited_by) << text;
    const auto near = [&](const std::optional<double>& x, const std::optional<double>& y,
                          double tol) {
      ASSERT_EQ(x.has_value(), y.has_value()) << text;
      if (x) {
        EXPECT_NEAR(*y, *x, tol) << text;
      }
    };
    near(a.dp_coeff_20, b.dp_coeff_20, 1e-6);
    near(a.dp_coeff_90, b.dp_coeff_90, 1e-6);
    near(a.thrust_coeff_90, b.thrust_coeff_90, 1e-6);
    near(a.resistance_coeff_90, b.resistance_coeff_90, 1e-6);
    near(a.dp_coeff_slope_equilibrium, b.dp_coeff_slope_equilibrium, 1e-6);
    near(a.margin, b.margin, 1e-6);
    near(a.rut_depth_90_m, b.rut_depth_90_m, 1e-7);
    near(a.grade_equilibrium_pct, b.grade_equilibrium_pct, 1e-3);
    near(a.speed_kmh, b.speed_kmh, 3.6 * kSpeedTol);  // the speed search's tolerance [km/h]
    ok += a.status.ok();
    moving += a.speed_kmh.value_or(0.0) > 0.0;
  }
  EXPECT_GT(ok, 50);  // both mobile and immobilised points were compared
  EXPECT_LT(ok, 256);
  EXPECT_GT(moving, 50);
}

// The same wide design with bulldozing on (MODEL.md W6, --bulldozing) and a
// unit weight on every point: a status and finite numbers everywhere, and
// bulldozing never adds pull (its R_b >= 0 only lowers DP at one slip).
TEST(EvaluateBatchPoint, AWideDesignWithBulldozingGivesAStatusAndFiniteNumbersEverywhere) {
  const std::vector<DesignPoint> design = WideDesign("wide_bulldozing.csv", 256);
  const VehicleParams vehicle = ReadVehicleFile(kVehicle);
  VehicleOptions bulldozing;
  bulldozing.wheel.bulldozing = true;
  int ok = 0, lowered = 0;
  for (const auto& [p, text] : design) {
    TerrainParams terrain = p.terrain;
    terrain.unit_weight_N_per_m3 = 14.5e3;  // MODEL.md T7, coarse-grained class value
    const BatchOutcome b = EvaluateBatchPoint(vehicle, bulldozing, terrain, p.slope_pct);
    ASSERT_TRUE(FiniteOrNotOk(b)) << text;
    if (!b.status.ok()) continue;
    ++ok;
    EXPECT_GE(*b.resistance_coeff_90, 0.0) << text;
    const BatchOutcome off = EvaluateBatchPoint(vehicle, {}, terrain, p.slope_pct);
    if (off.dp_coeff_90) lowered += *b.dp_coeff_90 < *off.dp_coeff_90 - 1e-6;
  }
  EXPECT_GT(ok, 50);
  EXPECT_GT(lowered, ok / 2);
}

// The wide design with slip sinkage acting (MODEL.md T5, n1 = 0.5 on every
// point, default options): a status and finite numbers everywhere, and on
// most points a deeper rut at 90 % slip than without it (z < b, T5).
TEST(EvaluateBatchPoint, AWideDesignWithSlipSinkageGivesAStatusAndFiniteNumbersEverywhere) {
  const std::vector<DesignPoint> design = WideDesign("wide_slip_sinkage.csv", 256);
  const VehicleParams vehicle = ReadVehicleFile(kVehicle);
  int ok = 0, deeper = 0;
  for (const auto& [p, text] : design) {
    TerrainParams terrain = p.terrain;
    terrain.n1 = 0.5;
    const BatchOutcome b = EvaluateBatchPoint(vehicle, {}, terrain, p.slope_pct);
    ASSERT_TRUE(FiniteOrNotOk(b)) << text;
    if (!b.status.ok()) continue;
    ++ok;
    EXPECT_GE(*b.resistance_coeff_90, 0.0) << text;
    const BatchOutcome off = EvaluateBatchPoint(vehicle, {}, p.terrain, p.slope_pct);
    if (off.rut_depth_90_m) deeper += *b.rut_depth_90_m > *off.rut_depth_90_m;
  }
  EXPECT_GT(ok, 50);
  EXPECT_GT(deeper, ok / 2);
}

// MODEL.md W9: the wide design with Hansen's slope factors: a status and
// finite numbers everywhere; the level-ground columns bit for bit those
// without the factors; the equilibrium gradeability lower on nearly every point.
TEST(EvaluateBatchPoint, AWideDesignWithSlopeBearingGivesAStatusAndFiniteNumbersEverywhere) {
  const std::vector<DesignPoint> design = WideDesign("wide_slope_bearing.csv", 256);
  const VehicleParams vehicle = ReadVehicleFile(kVehicle);
  VehicleOptions slope_bearing;
  slope_bearing.wheel.slope_bearing = SlopeBearing::kHansen;
  int ok = 0, lowered = 0, raised = 0;
  for (const auto& [p, text] : design) {
    const BatchOutcome b = EvaluateBatchPoint(vehicle, slope_bearing, p.terrain, p.slope_pct);
    ASSERT_TRUE(FiniteOrNotOk(b)) << text;
    const BatchOutcome off = EvaluateBatchPoint(vehicle, {}, p.terrain, p.slope_pct);
    EXPECT_EQ(b.dp_coeff_90, off.dp_coeff_90) << text;
    EXPECT_EQ(b.rut_depth_90_m, off.rut_depth_90_m) << text;
    EXPECT_EQ(b.grade_rule_90_pct, off.grade_rule_90_pct) << text;
    if (!b.status.ok()) continue;
    ++ok;
    EXPECT_GE(*b.resistance_coeff_90, 0.0) << text;
    if (b.grade_equilibrium_pct && off.grade_equilibrium_pct) {
      lowered += *b.grade_equilibrium_pct < *off.grade_equilibrium_pct - 0.1;
      raised += *b.grade_equilibrium_pct > *off.grade_equilibrium_pct + 1e-3;
    }
  }
  EXPECT_GT(ok, 50);
  // Lower on nearly every point (151 of 152 when written); a softer soil is
  // not weaker for a wheel everywhere (MODEL.md W9, "Effect").
  EXPECT_GT(lowered, 9 * ok / 10);
  EXPECT_LT(raised, ok / 10);
}

// MODEL.md T5, W2b, W6: the soft-soil options in every combination (slip
// sinkage n1 = 0.5, the Wong-Reece distribution, bulldozing with a unit
// weight) on 48 points of the wide design: a status and finite numbers
// everywhere, and where ok no negative resistance and DP <= F.
TEST(EvaluateBatchPoint, EveryCombinationOfTheSoftSoilOptionsGivesAStatusAndFiniteNumbers) {
  const std::vector<DesignPoint> design = WideDesign("wide_options.csv", 48, 5);
  const VehicleParams vehicle = ReadVehicleFile(kVehicle);
  for (int combination = 0; combination < 8; ++combination) {
    const bool slip_sinkage = combination & 1, wong_reece = combination & 2,
               bulldozing = combination & 4;
    VehicleOptions options;
    options.wheel.bulldozing = bulldozing;
    if (wong_reece) options.wheel.normal_stress = NormalStressDistribution::kWongReece;
    int ok = 0;
    for (const auto& [p, text] : design) {
      TerrainParams terrain = p.terrain;
      if (slip_sinkage) terrain.n1 = 0.5;
      terrain.unit_weight_N_per_m3 = 14.5e3;  // MODEL.md T7, coarse-grained class value
      const BatchOutcome b = EvaluateBatchPoint(vehicle, options, terrain, p.slope_pct);
      ASSERT_TRUE(FiniteOrNotOk(b)) << "combination " << combination << ": " << text;
      if (!b.status.ok()) continue;
      ++ok;
      EXPECT_GE(*b.resistance_coeff_90, 0.0) << combination << ": " << text;
      EXPECT_LE(*b.dp_coeff_90, *b.thrust_coeff_90) << combination << ": " << text;
    }
    EXPECT_GT(ok, 10) << "combination " << combination;  // mobile points were checked
  }
}

// A soil whose measured unloading line (k0 + Au zu) is flatter than its
// loading curve: the rebound must not return more than the loading did,
// so the motion resistance stays positive (it was R/W = -0.012 for the
// FED-Alpha, -0.016 with a rigid tire).
TEST(EvaluateBatchPoint, ASteepUnloadingLineNeverGivesANegativeResistance) {
  TerrainParams t = testing::KrcCgsDry0605();
  t.id = "inline";
  t.n = 1.5;
  t.kc = 0.0;
  t.kphi = 100000e3;
  t.k0 = 300e3;
  t.Au = 500000e3;
  t.cohesion_Pa = 1e3;
  t.friction_angle_rad = 30.0 * testing::kDeg;
  t.shear_modulus_K_m = 0.01;
  t.adhesion_ca_Pa.reset();
  t.rubber_friction_angle_rad.reset();
  t.rubber_shear_modulus_K_m.reset();
  const VehicleParams vehicle = ReadVehicleFile(kVehicle);
  for (bool rigid : {false, true}) {
    VehicleOptions options;
    if (rigid) options.wheel.mode_selection = TireModeSelection::kRigidOnly;
    const BatchOutcome b = EvaluateBatchPoint(vehicle, options, t, 0.0);
    ASSERT_TRUE(b.status.ok()) << ToString(b.status);
    EXPECT_GT(*b.resistance_coeff_90, 0.0) << "rigid " << rigid;
    EXPECT_LT(*b.dp_coeff_90, *b.thrust_coeff_90) << "rigid " << rigid;
  }
}

// ---- Resume after SIGKILL, through the CLI in a child process. ----

TEST(BatchStatus, OkOrTheRefusalOrThePartsInOrder) {
  BatchStatus status;
  EXPECT_TRUE(status.ok());
  EXPECT_EQ(ToString(status), "ok");
  status[BatchPart::kGrade] = VehicleStatus::kNotConverged;
  status[BatchPart::kSlip20] = VehicleStatus::kImmobilisedHub;
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(ToString(status), "slip20:immobilised-hub;grade:not-converged");
  status.invalid_terrain = "no K_cm";
  EXPECT_EQ(ToString(status), "invalid-terrain: no K_cm");
}

// A points file may name database terrains (terrain_id) beside inline ones:
// a database row gives the outcome of the same terrain given inline.
TEST(CliBatch, TerrainIdRowsUseTheDatabaseTerrain) {
  const std::string out = TempPath("cli_terrain_id.csv");
  RemoveOutputs(out);
  const auto run =
      RunCli("batch --vehicle fed_alpha --points tests/data/points_terrain_id.csv --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::istringstream rows(ReadWholeFile(out));
  std::string header, db, inline_row, asphalt;
  std::getline(rows, header);
  std::getline(rows, db);
  std::getline(rows, inline_row);
  std::getline(rows, asphalt);
  // The results after the 15 echoed fields are those of the inline copy.
  const auto results = [](const std::string& row) {
    std::size_t at = 0;
    for (int k = 0; k < 15; ++k) at = row.find(',', at) + 1;
    return row.substr(at);
  };
  EXPECT_THAT(db, StartsWith("db,20,krc_cgs_dry_2018_06_05,,"));
  EXPECT_EQ(results(db), results(inline_row));
  EXPECT_THAT(results(db), HasSubstr(",GO,GO,ok"));
  EXPECT_THAT(asphalt, HasSubstr(",ok"));
  RemoveOutputs(out);
  for (const auto& [file, message] :
       {std::pair<std::string, std::string>{
            "points_bad_terrain_id_both.csv",
            "points_bad_terrain_id_both.csv:3: field 'terrain_id' = 'krc_cgs_dry_2018_06_05': "
            "expected either a terrain_id or inline terrain columns, not both (inline column "
            "'phi_deg' = '30' is also given)"},
        {"points_bad_terrain_id_unknown.csv",
         "points_bad_terrain_id_unknown.csv:2: field 'terrain_id' = 'krc_cgs_dri_2018_06_05': "
         "expected an id of the terrain database (nearest of"}}) {
    const auto bad =
        RunCli("batch --vehicle fed_alpha --points tests/data/" + file + " --out " + out);
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_THAT(bad.err, HasSubstr(message));
    EXPECT_FALSE(FileExists(out));
  }
}

TEST(ParsePointRow, ATerrainIdNeedsADatabase) {
  PointsReader reader(kSource + "/tests/data/points_terrain_id.csv");
  PointLine line;
  ASSERT_TRUE(reader.Next(&line));
  EXPECT_THAT([&] { ParsePointRow(reader.layout(), line.text, "p", line.line); },
              ThrowsMessage<InputError>(HasSubstr("no terrain database")));
  const TerrainDatabase db = TerrainDatabase::LoadDirectory(kSource + "/terrain_db");
  const Point point = ParsePointRow(reader.layout(), line.text, "p", line.line, &db);
  EXPECT_EQ(point.terrain.id, "krc_cgs_dry_2018_06_05");
  EXPECT_EQ(point.terrain.n, db.Find("krc_cgs_dry_2018_06_05").n);
}

}  // namespace
}  // namespace terramob
