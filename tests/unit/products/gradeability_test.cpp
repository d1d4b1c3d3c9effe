// Gradeability (FORMATS.md P2): the NWVPM rule and the slope equilibrium.

#include "terramob/products/gradeability.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "support/bundled_data.hpp"
#include "support/fixtures.hpp"
#include "support/run_cli.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/io/vehicle_reader.hpp"

namespace terramob {
namespace {

using ::testing::HasSubstr;

const std::string kSource = TERRAMOB_SOURCE_DIR;
constexpr double kRadToDeg = 180.0 / M_PI;

VehicleParams FedAlpha() { return ReadVehicleFile(kSource + "/vehicles/fed_alpha.ini"); }
const TerrainDatabase& Db() { return testing::BundledTerrainDb(); }

// The root search stops when |DP/W| <= GradeabilityOptions{}.drawbar_tolerance; with dD/dalpha
// about -1 per rad that is an angle error of about GradeabilityOptions{}.drawbar_tolerance rad.
constexpr double kGradeTolDeg = 2.0 * GradeabilityOptions{}.drawbar_tolerance * kRadToDeg;
// Hard-surface DP/W is independent of the load distribution, so V3 meets
// it to rounding.
constexpr double kHardSurfaceTol = 1e-9;

// T6 with friction only: each tire's thrust mu g(i) N_k and resistance
// f_rr N_k are proportional to its load, so whatever the load transfer,
// sum F - sum R = (mu g(i) - f_rr) sum N_k = (mu g(i) - f_rr) W cos(alpha).
// Level: DP/W = mu g(i) - f_rr. Slope at DP = 0: W cos(alpha) (mu g - f_rr)
// = W sin(alpha), so tan(alpha) = mu g(i) - f_rr = DP/W on level ground:
// (b) equals (a) exactly.
double HardSurfaceDrawbarCoeff(double mu, double i0, double slip, double f_rr) {
  return mu * (1.0 - std::exp(-slip / i0)) - f_rr;
}

class HardSurfaceGrade : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(HardSurfaceGrade, RuleIsDrawbarCoefficientAndEquilibriumIsItsArctangent) {
  const auto& [id, slip] = GetParam();
  const VehicleParams v = FedAlpha();
  const TerrainParams& surface = Db().Find(id);
  const VehicleModel model(v, surface);
  const GradeabilityResult g = ComputeGradeability(model, slip);
  ASSERT_EQ(g.status, VehicleStatus::kOk) << g.reason;
  EXPECT_EQ(g.reason, "traction");
  const double d = HardSurfaceDrawbarCoeff(*surface.mu, surface.hard_surface_i0, slip,
                                           v.axles[0].tire.rolling_resistance_hard);
  EXPECT_NEAR(g.grade_rule_pct, 100.0 * d, 100.0 * kHardSurfaceTol);
  EXPECT_NEAR(g.grade_rule_deg, std::atan(d) * kRadToDeg, kHardSurfaceTol * kRadToDeg);
  EXPECT_NEAR(g.grade_equilibrium_deg, std::atan(d) * kRadToDeg, kGradeTolDeg);
  EXPECT_NEAR(g.grade_equilibrium_pct, 100.0 * d, 100.0 * kGradeTolDeg / kRadToDeg * 2.0);
  // The rule's guess is the root: level, slip check, one slope probe.
  EXPECT_LE(g.solves, 3);
}

INSTANTIATE_TEST_SUITE_P(
    KrcSurfaces, HardSurfaceGrade,
    ::testing::Combine(::testing::Values("krc_asphalt", "krc_gravel", "krc_compacted_rock"),
                       ::testing::Values(0.001, 0.2, 0.9)),
    [](const auto& param_info) {
      return std::get<0>(param_info.param) + "_slip" +
             std::to_string(static_cast<int>(std::get<1>(param_info.param) * 1000)) + "permil";
    });

TEST(Gradeability, NegativeLevelDrawbarGivesADownhillEquilibrium) {
  // Gravel at 0.1 % slip: mu g(i) = 0.37 (1 - exp(-0.02)) < f_rr = 0.015.
  const GradeabilityResult g =
      ComputeGradeability(VehicleModel(FedAlpha(), Db().Find("krc_gravel")), 0.001);
  ASSERT_EQ(g.status, VehicleStatus::kOk);
  EXPECT_LT(g.grade_rule_pct, 0.0);
  EXPECT_LT(g.grade_equilibrium_deg, 0.0);
  EXPECT_NEAR(g.grade_equilibrium_deg, g.grade_rule_deg, kGradeTolDeg);
}

class KrcGrade : public ::testing::TestWithParam<std::string> {};

TEST_P(KrcGrade, EquilibriumIsTheSteepestSlopeWithDrawbarZero) {
  const VehicleModel model(FedAlpha(), Db().Find(GetParam()));
  for (double limit : {0.2, 0.9}) {
    const GradeabilityResult g = ComputeGradeability(model, limit);
    ASSERT_EQ(g.status, VehicleStatus::kOk) << limit;
    EXPECT_EQ(g.reason, "traction");
    EXPECT_GT(g.grade_rule_pct, 0.0);
    EXPECT_NEAR(g.grade_rule_pct, 100.0 * model.Solve(limit, 0.0).DrawbarCoeff(), 1e-4);
    // (b) is a root of DP(limit, alpha): DP = 0 there, < 0 just steeper, > 0 just gentler.
    const double alpha = g.grade_equilibrium_deg / kRadToDeg;
    EXPECT_NEAR(model.Solve(limit, alpha).DrawbarCoeff(), 0.0,
                2.0 * GradeabilityOptions{}.drawbar_tolerance)
        << limit;
    EXPECT_LT(model.Solve(limit, alpha + 0.002).DrawbarCoeff(), 0.0);
    EXPECT_GT(model.Solve(limit, alpha - 0.002).DrawbarCoeff(), 0.0);
    EXPECT_NEAR(g.grade_equilibrium_pct, 100.0 * std::tan(alpha), 1e-9);
    // Load transfer and sinkage on the slope move (b) away from (a), a little.
    EXPECT_NEAR(g.grade_equilibrium_deg, g.grade_rule_deg, 1.5);
    EXPECT_LE(g.solves, 7) << "a handful of solves per gradeability";
  }
}

INSTANTIATE_TEST_SUITE_P(AllKrcSoils, KrcGrade,
                         ::testing::Values("krc_fgs_dry_2018_06_05", "krc_fgs_wet_2018_06_05",
                                           "krc_cgs_dry_2018_06_05", "krc_2ns_sand_2018_06_01",
                                           "krc_fgs_dry_2018_06_29", "krc_fgs_wet_2018_06_29",
                                           "krc_cgs_dry_2018_06_29"));

// MODEL.md W9: with Hansen's slope factors the soil bears less on every
// slope, so the FED-Alpha climbs no steeper than without them (lower on
// every KRC soil); the rule (a), a level-ground quantity, is unchanged bit
// for bit.
TEST_P(KrcGrade, SlopeBearingNeverRaisesTheGradeability) {
  VehicleOptions with_factors;
  with_factors.wheel.slope_bearing = SlopeBearing::kHansen;
  const VehicleModel off(FedAlpha(), Db().Find(GetParam()));
  const VehicleModel on(FedAlpha(), Db().Find(GetParam()), with_factors);
  for (double limit : {0.2, 0.9}) {
    const GradeabilityResult a = ComputeGradeability(off, limit);
    const GradeabilityResult b = ComputeGradeability(on, limit);
    ASSERT_EQ(b.status, VehicleStatus::kOk) << limit;
    EXPECT_EQ(b.grade_rule_pct, a.grade_rule_pct);
    EXPECT_LT(b.grade_equilibrium_deg, a.grade_equilibrium_deg - 0.01) << limit;
    EXPECT_GT(b.grade_equilibrium_deg, 0.0) << limit;
    // (b) is still a root of DP(limit, alpha) of the model with the factors.
    const double alpha = b.grade_equilibrium_deg / kRadToDeg;
    EXPECT_NEAR(on.Solve(limit, alpha).DrawbarCoeff(), 0.0,
                2.0 * GradeabilityOptions{}.drawbar_tolerance)
        << limit;
  }
}

TEST(Gradeability, SlipSinkageSearchesSlipsBelowTheLimit) {
  // With n1 = 1 (T5) and bulldozing (W6) the level DP of the FED-Alpha on
  // CGS dry peaks near 35 % slip (DP/W 0.215) and falls towards 90 % (0.154):
  // the rut deepens with slip and the bulldozing resistance with it.
  TerrainParams soil = Db().Find("krc_cgs_dry_2018_06_05");
  soil.n1 = 1.0;
  VehicleOptions options;
  options.wheel.bulldozing = true;
  const VehicleModel model(FedAlpha(), soil, options);
  ASSERT_GT(model.Solve(0.5, 0.0).DrawbarCoeff(), model.Solve(0.9, 0.0).DrawbarCoeff() + 0.01);
  const GradeabilityResult g = ComputeGradeability(model, 0.9);
  ASSERT_EQ(g.status, VehicleStatus::kOk);
  // The rule stays at the limit; (b) uses the best slip, so it climbs more.
  EXPECT_NEAR(g.grade_rule_pct, 100.0 * model.Solve(0.9, 0.0).DrawbarCoeff(), 1e-4);
  EXPECT_GT(g.grade_equilibrium_pct, g.grade_rule_pct + 1.0);
  // At (b) the best DP over a fine slip grid <= 0.9 is 0, to the second-order
  // error of the 10-point grid around the peak.
  const double alpha = g.grade_equilibrium_deg / kRadToDeg;
  double best = -1.0;
  for (double slip = 0.30; slip <= 0.9; slip += 0.01) {
    best = std::max(best, model.Solve(slip, alpha).DrawbarCoeff());
  }
  EXPECT_NEAR(best, 0.0, 1e-3);
  // A larger limit allows every slip a smaller one does.
  EXPECT_GE(g.grade_equilibrium_deg, ComputeGradeability(model, 0.5).grade_equilibrium_deg - 0.05);
}

// The check below the limit (slope_hold.hpp) starts its V3 at DP(limit);
// where DP rises to the limit, the first residual g(DP(limit)) <= 0 already
// puts the check's DP below DP(limit) (g falls with DP, MODEL.md V3), and
// the choice is made with that one solve. The full solve agrees.
TEST(SlopeHoldCheck, PassesAtItsFirstResidualWhereDrawbarRisesToTheLimit) {
  for (const char* id :
       {"krc_fgs_wet_2018_06_29", "krc_cgs_dry_2018_06_05", "krc_2ns_sand_2018_06_01"}) {
    SCOPED_TRACE(id);
    const VehicleModel model(FedAlpha(), Db().Find(id));
    const VehicleState at_limit = SolveWithoutHitchLiftOff(model, 0.9, 0.0);
    ASSERT_EQ(at_limit.status, VehicleStatus::kOk);
    const SlopeHoldLevel hold = ChooseSlopeHoldSlips(model, at_limit, {});
    EXPECT_EQ(hold.solves, 1);
    EXPECT_EQ(hold.slips, std::vector<double>{0.9});
    const double check_slip = 0.9 - GradeabilityOptions{}.slip_check_step;
    const VehicleState first = model.SolveAtDrawbar(check_slip, 0.0, at_limit.drawbar_N, &at_limit);
    EXPECT_LE(first.drawbar_N, at_limit.drawbar_N);
    const VehicleState full = model.Solve(check_slip, 0.0, at_limit.drawbar_N, &at_limit);
    EXPECT_LE(full.DrawbarCoeff(), at_limit.DrawbarCoeff());
    EXPECT_LT(first.wheel_evaluations, full.wheel_evaluations);
  }
}

// Where DP peaks below the limit the first residual is positive, and the
// full solve at the check slip and the grid decide as before: the residual
// is one solve more. With a drawbar_tolerance below twice the V3 tolerance
// the residual cannot decide, and is not tried.
TEST(SlopeHoldCheck, APeakBelowTheLimitTakesTheFullCheckAndTheGrid) {
  TerrainParams soil = Db().Find("krc_cgs_dry_2018_06_05");
  soil.n1 = 1.0;  // slip sinkage (T5), as SlipSinkageSearchesSlipsBelowTheLimit
  VehicleOptions options;
  options.wheel.bulldozing = true;
  const VehicleModel model(FedAlpha(), soil, options);
  const VehicleState at_limit = SolveWithoutHitchLiftOff(model, 0.9, 0.0);
  ASSERT_EQ(at_limit.status, VehicleStatus::kOk);
  const GradeabilityOptions defaults;
  const SlopeHoldLevel hold = ChooseSlopeHoldSlips(model, at_limit, defaults);
  // the residual, the full check and the grid's 9 slips below the limit
  EXPECT_EQ(hold.solves, 1 + 1 + defaults.slip_grid_points - 1);
  EXPECT_EQ(hold.slips.size(), 3u);
  GradeabilityOptions tight;
  tight.drawbar_tolerance = 1.5 * options.drawbar_tolerance;
  const SlopeHoldLevel tight_hold = ChooseSlopeHoldSlips(model, at_limit, tight);
  EXPECT_EQ(tight_hold.solves, 1 + tight.slip_grid_points - 1);
  EXPECT_EQ(tight_hold.slips, hold.slips);
}

TEST(Gradeability, ImmobilisedOnLevelGroundHasGradeZero) {
  TerrainParams mud = testing::SandyLoam();
  mud.kc = 1.0;
  mud.kphi = 1e3;
  const GradeabilityResult g = ComputeGradeability(VehicleModel(FedAlpha(), mud), 0.9);
  EXPECT_EQ(g.status, VehicleStatus::kImmobilisedBelly);
  EXPECT_EQ(g.reason, "immobilised-belly");
  EXPECT_EQ(g.grade_rule_pct, 0.0);
  EXPECT_EQ(g.grade_rule_deg, 0.0);
  EXPECT_EQ(g.grade_equilibrium_pct, 0.0);
  EXPECT_EQ(g.grade_equilibrium_deg, 0.0);
}

TEST(Gradeability, ImmobilisedGoingDownhillBeforeDrawbarReachesZero) {
  // 2NS sand at 19.25 % of its moduli, every wheel on virgin soil, no hitch
  // load transfer: mobile on level ground with DP < 0 (front sinkage just
  // below the 40.6 cm clearance), and a downhill slope loads the front axle
  // into the belly before DP reaches 0.
  VehicleParams v = FedAlpha();
  v.hitch_height_m = 0.0;
  VehicleOptions options;
  options.multipass = false;
  TerrainParams sand = Db().Find("krc_2ns_sand_2018_06_01");
  sand.kc = *sand.kc * 0.1925;
  sand.kphi = *sand.kphi * 0.1925;
  const VehicleModel model(v, sand, options);
  const VehicleState level = model.Solve(0.9, 0.0);
  ASSERT_EQ(level.status, VehicleStatus::kOk);
  ASSERT_LT(level.drawbar_N, 0.0);
  const GradeabilityResult g = ComputeGradeability(model, 0.9);
  EXPECT_EQ(g.status, VehicleStatus::kImmobilisedBelly);
  EXPECT_EQ(g.reason, "immobilised-belly");
  EXPECT_NEAR(g.grade_rule_pct, 100.0 * level.DrawbarCoeff(), 1e-4);  // (a) as computed
  EXPECT_EQ(g.grade_equilibrium_deg, 0.0);
}

TEST(Gradeability, AxleLiftOffBeforeTractionLimitIsTheEdge) {
  // On asphalt (tan = 0.935) a CG 2 m high lifts the front axle at DP = 0
  // when tan(alpha) > (L - x_cg) / h_cg = 0.855 (V1): lift-off limits (b).
  VehicleParams v = FedAlpha();
  v.cg_height_m = 2.0;
  const GradeabilityResult g = ComputeGradeability(VehicleModel(v, Db().Find("krc_asphalt")), 0.9);
  ASSERT_EQ(g.status, VehicleStatus::kOk);
  EXPECT_EQ(g.reason, "axle-lift-off");
  const double edge_deg = std::atan((v.Wheelbase() - v.cg_x_m) / v.cg_height_m) * kRadToDeg;
  EXPECT_NEAR(g.grade_equilibrium_deg, edge_deg,
              2.0 * GradeabilityOptions{}.angle_tolerance_rad * kRadToDeg);
  EXPECT_LE(g.grade_equilibrium_deg, edge_deg + 1e-9);
  EXPECT_NEAR(g.grade_rule_pct, 93.5, 1e-4);  // the rule knows nothing of lift-off
}

TEST(Gradeability, DrawbarLiftOffOnLevelGroundStillClimbs) {
  // mu = 2: the level DP (1.985 W) at the 1.09 m hitch lifts the front axle;
  // at DP = 0 on the slope the hitch carries nothing, and the slope lifts the
  // front at tan(alpha) = (L - x_cg) / h_cg = 1.725 before traction (1.985).
  TerrainParams surface = Db().Find("krc_asphalt");
  surface.mu = 2.0;
  const VehicleParams v = FedAlpha();
  const VehicleModel model(v, surface);
  ASSERT_EQ(model.Solve(0.9, 0.0).status, VehicleStatus::kAxleLiftOff);
  const GradeabilityResult g = ComputeGradeability(model, 0.9);
  ASSERT_EQ(g.status, VehicleStatus::kOk);
  EXPECT_NEAR(g.grade_rule_pct, 100.0 * HardSurfaceDrawbarCoeff(2.0, 0.05, 0.9, 0.015), 1e-4);
  EXPECT_EQ(g.reason, "axle-lift-off");
  EXPECT_NEAR(g.grade_equilibrium_deg,
              std::atan((v.Wheelbase() - v.cg_x_m) / v.cg_height_m) * kRadToDeg,
              2.0 * GradeabilityOptions{}.angle_tolerance_rad * kRadToDeg);
}

TEST(Gradeability, NeverNaN) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_fgs_wet_2018_06_05"));
  for (double limit : {0.001, 0.01, 0.05, 0.5, 1.0}) {
    const GradeabilityResult g = ComputeGradeability(model, limit);
    EXPECT_TRUE(std::isfinite(g.grade_rule_pct) && std::isfinite(g.grade_rule_deg) &&
                std::isfinite(g.grade_equilibrium_pct) && std::isfinite(g.grade_equilibrium_deg))
        << limit;
    EXPECT_FALSE(g.reason.empty());
  }
}

TEST(Gradeability, SlipLimitOutsideZeroOneIsAnInputError) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_asphalt"));
  for (double bad : {0.0, -0.1, 1.5, std::nan("")}) {
    EXPECT_THAT([&] { ComputeGradeability(model, bad); },
                ::testing::ThrowsMessage<InputError>(HasSubstr("slip_limit")));
  }
}

TEST(Gradeability, FromALevelStateGivesTheSameAnswerWithOneSolveLess) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_fgs_wet_2018_06_29"));
  const GradeabilityResult a = ComputeGradeability(model, 0.9);
  const GradeabilityResult b =
      ComputeGradeability(model, SolveWithoutHitchLiftOff(model, 0.9, 0.0));
  EXPECT_EQ(a.grade_rule_pct, b.grade_rule_pct);
  EXPECT_EQ(a.grade_equilibrium_deg, b.grade_equilibrium_deg);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.solves, b.solves + 1);
  EXPECT_THAT([&] { ComputeGradeability(model, model.Solve(0.9, 0.1)); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("level-ground state")));
}

TEST(SolveWithoutHitchLiftOff, KeepsOrdinaryStatesAndReplacesDrawbarLiftOff) {
  const VehicleModel soil(FedAlpha(), Db().Find("krc_cgs_dry_2018_06_05"));
  int solves = 0;
  const VehicleState s = SolveWithoutHitchLiftOff(soil, 0.5, 0.1, 0.0, nullptr, &solves);
  EXPECT_EQ(solves, 1);
  EXPECT_DOUBLE_EQ(s.drawbar_N, soil.Solve(0.5, 0.1).drawbar_N);
  TerrainParams grip = Db().Find("krc_asphalt");
  grip.mu = 2.0;
  const VehicleModel model(FedAlpha(), grip);
  const VehicleState lifted = SolveWithoutHitchLiftOff(model, 0.9, 0.0, 0.0, nullptr, &solves);
  EXPECT_EQ(solves, 2);
  EXPECT_EQ(lifted.status, VehicleStatus::kOk);
  EXPECT_NEAR(lifted.DrawbarCoeff(), HardSurfaceDrawbarCoeff(2.0, 0.05, 0.9, 0.015), 1e-9);
}

// ----------------------------------------------------------------- CLI

using testing::RunCli;

TEST(GradeabilityOptions, ValidateNamesEachFieldOutOfRange) {
  EXPECT_NO_THROW(Validate(GradeabilityOptions{}));
  const auto expect_refused = [](GradeabilityOptions o, const char* field) {
    EXPECT_THAT([&] { Validate(o); }, ::testing::ThrowsMessage<InputError>(HasSubstr(field)));
  };
  GradeabilityOptions o;
  o.max_slope_deg = 90.0;
  expect_refused(o, "GradeabilityOptions::max_slope_deg");
  o = {};
  o.slip_check_step = 0.0;
  expect_refused(o, "GradeabilityOptions::slip_check_step");
  o = {};
  o.slip_grid_points = 1;
  expect_refused(o, "GradeabilityOptions::slip_grid_points");
  o = {};
  o.drawbar_tolerance = -1e-5;
  expect_refused(o, "GradeabilityOptions::drawbar_tolerance");
  o = {};
  o.angle_tolerance_rad = 0.0;
  expect_refused(o, "GradeabilityOptions::angle_tolerance_rad");
}

TEST(GradeabilityOptions, TheSearchBoundIsTheOptions) {
  // On asphalt the FED-Alpha climbs about 37 deg; searched only up to 20 deg
  // the answer is that bound, reported as such.
  const VehicleModel model(FedAlpha(), Db().Find("krc_asphalt"), {});
  const GradeabilityResult free = ComputeGradeability(model, 0.9);
  ASSERT_GT(free.grade_equilibrium_deg, 20.0);
  GradeabilityOptions bounded;
  bounded.max_slope_deg = 20.0;
  const GradeabilityResult g = ComputeGradeability(model, 0.9, bounded);
  EXPECT_NEAR(g.grade_equilibrium_deg, 20.0, 1e-9);
  EXPECT_EQ(g.reason, "slope-bound");
}

}  // namespace
}  // namespace terramob
