// Slope Go/NoGo per terrain unit (FORMATS.md P3) and the gonogo command.

#include "terramob/products/go_nogo.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "support/bundled_data.hpp"
#include "support/fixtures.hpp"
#include "support/run_cli.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/io/vehicle_reader.hpp"
#include "terramob/products/gradeability.hpp"

namespace terramob {
namespace {

using ::testing::HasSubstr;

const std::string kSource = TERRAMOB_SOURCE_DIR;

VehicleParams FedAlpha() { return ReadVehicleFile(kSource + "/vehicles/fed_alpha.ini"); }
const TerrainDatabase& Db() { return testing::BundledTerrainDb(); }

TEST(GoNoGo, HardSurfaceVerdictsAgreeAndEquilibriumIsCosineTimesRule) {
  // T6 friction only: sum F - sum R = (mu g(i) - f_rr) W cos(alpha) whatever
  // the load transfer, so (DP/W)_slope = cos(alpha) (mu g - f_rr) - sin(alpha)
  // = cos(alpha) [(DP/W)_level - tan(alpha)] = cos(alpha) * rule coefficient.
  const VehicleModel model(FedAlpha(), Db().Find("krc_gravel"));
  const double level = 0.37 * (1.0 - std::exp(-0.9 / 0.05)) - 0.015;
  for (double slope = -50.0; slope <= 60.0; slope += 2.5) {
    const GoNoGoResult r = EvaluateGoNoGo(model, slope);
    const double alpha = std::atan(slope / 100.0);
    EXPECT_NEAR(r.dp_coeff_level, level, 1e-9);
    EXPECT_NEAR(r.dp_coeff_slope_rule, level - slope / 100.0, 1e-9);
    EXPECT_NEAR(r.dp_coeff_slope_equilibrium, std::cos(alpha) * r.dp_coeff_slope_rule, 1e-9)
        << slope;
    EXPECT_EQ(r.go_rule, r.go_equilibrium) << slope;
    EXPECT_EQ(r.go_rule, slope / 100.0 <= level) << slope;
    EXPECT_EQ(r.status, VehicleStatus::kOk);
    EXPECT_STREQ(r.reason, r.go_rule ? "" : "traction");
  }
}

TEST(GoNoGo, MonotoneInSlopeOnAKrcSoil) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_cgs_dry_2018_06_05"));
  const SlopeHoldLevel level = SolveGoNoGoLevel(model);
  GoNoGoResult previous = EvaluateGoNoGo(model, level, -30.0);
  ASSERT_TRUE(previous.go_rule && previous.go_equilibrium);
  bool seen_nogo_rule = false, seen_nogo_equilibrium = false;
  for (double slope = -28.0; slope <= 80.0; slope += 2.0) {
    const GoNoGoResult r = EvaluateGoNoGo(model, level, slope);
    EXPECT_EQ(r.dp_coeff_level, previous.dp_coeff_level);
    EXPECT_LT(r.dp_coeff_slope_rule, previous.dp_coeff_slope_rule) << slope;
    EXPECT_LT(r.dp_coeff_slope_equilibrium, previous.dp_coeff_slope_equilibrium) << slope;
    EXPECT_LT(r.margin, previous.margin) << slope;
    // Once NOGO, NOGO on every steeper slope.
    if (seen_nogo_rule) {
      EXPECT_FALSE(r.go_rule) << slope;
    }
    if (seen_nogo_equilibrium) {
      EXPECT_FALSE(r.go_equilibrium) << slope;
    }
    seen_nogo_rule = seen_nogo_rule || !r.go_rule;
    seen_nogo_equilibrium = seen_nogo_equilibrium || !r.go_equilibrium;
    EXPECT_EQ(r.margin > 0.0, r.go_rule && r.go_equilibrium) << slope;
    previous = r;
  }
  EXPECT_TRUE(seen_nogo_rule && seen_nogo_equilibrium);
}

TEST(GoNoGo, VerdictsSwitchAtTheGradeabilities) {
  // (DP/W)_slope,rule = 0 at the rule's grade and the equilibrium DP = 0 at
  // the equilibrium grade (both at the same 90 % slip limit).
  const VehicleModel model(FedAlpha(), Db().Find("krc_fgs_dry_2018_06_29"));
  const GradeabilityResult g = ComputeGradeability(model, kGoNoGoSlip);
  ASSERT_EQ(g.status, VehicleStatus::kOk);
  constexpr double kStepPct = 0.05;  // well above the grade tolerance (about 1e-3 %)
  EXPECT_TRUE(EvaluateGoNoGo(model, g.grade_rule_pct - kStepPct).go_rule);
  EXPECT_FALSE(EvaluateGoNoGo(model, g.grade_rule_pct + kStepPct).go_rule);
  EXPECT_TRUE(EvaluateGoNoGo(model, g.grade_equilibrium_pct - kStepPct).go_equilibrium);
  EXPECT_FALSE(EvaluateGoNoGo(model, g.grade_equilibrium_pct + kStepPct).go_equilibrium);
  EXPECT_NEAR(EvaluateGoNoGo(model, g.grade_equilibrium_pct).dp_coeff_slope_equilibrium, 0.0,
              2.0 * GradeabilityOptions{}.drawbar_tolerance);
}

// One definition of GO for the equilibrium verdict and the equilibrium
// gradeability (slope_hold.hpp): a slope is GO when some slip up to the
// limit holds it, so the verdict is GO exactly up to the gradeability. With
// slip sinkage (T5) DP peaks below the 90 % limit: judged at 90 % alone the
// verdict was NOGO on slopes the vehicle climbs at a lower slip.
TEST(GoNoGo, EquilibriumVerdictIsGoExactlyUpToTheEquilibriumGradeability) {
  constexpr double kBandPct = 0.01;  // well above the grade tolerance (about 1e-3 %)
  for (const char* id :
       {"krc_cgs_dry_2018_06_05", "krc_2ns_sand_2018_06_01", "krc_fgs_wet_2018_06_29"}) {
    for (double n1 : {0.0, 0.5, 2.0}) {
      TerrainParams soil = Db().Find(id);
      soil.n1 = n1;
      const VehicleModel model(FedAlpha(), soil);
      const SlopeHoldLevel level = SolveGoNoGoLevel(model);
      const GradeabilityResult g = ComputeGradeability(model, level);
      ASSERT_EQ(g.status, VehicleStatus::kOk) << id << " n1 " << n1;
      // The same answer as from the level state at the limit alone.
      EXPECT_EQ(g.grade_equilibrium_pct,
                ComputeGradeability(model, kGoNoGoSlip).grade_equilibrium_pct);
      std::vector<double> slopes = {0.0, g.grade_equilibrium_pct - kBandPct,
                                    g.grade_equilibrium_pct + kBandPct};
      for (double step = -20.0; step <= 20.0; step += 2.5) {
        slopes.push_back(g.grade_equilibrium_pct + step);
      }
      for (double slope : slopes) {
        if (std::fabs(slope - g.grade_equilibrium_pct) < 0.5 * kBandPct) continue;
        const GoNoGoResult r = EvaluateGoNoGo(model, level, slope);
        EXPECT_EQ(r.go_equilibrium, slope < g.grade_equilibrium_pct)
            << id << " n1 " << n1 << " slope " << slope << " grade " << g.grade_equilibrium_pct;
      }
    }
  }
}

// Slip sinkage strong enough (n1 = 6) to sink the FED-Alpha to its belly
// at 90 % slip on a soft sand, while it moves with DP/W near 0.18 at 30 %: the
// level slope is held at a lower slip (GO by the equilibrium verdict, a
// gradeability), while the NWVPM rule, taken at the limit, says
// immobilised.
TEST(GoNoGo, ImmobilisedAtTheLimitButHeldAtALowerSlipIsGo) {
  // CGS dry at 20 % of its moduli with n1 = 6 (T5): the rear rut reaches
  // the 40.64 cm clearance at about 43 % slip (39.7 cm at 30 %, 42.3 cm at 90 %).
  TerrainParams soil = Db().Find("krc_cgs_dry_2018_06_05");
  soil.kc = 0.2 * *soil.kc;
  soil.kphi = 0.2 * *soil.kphi;
  soil.n1 = 6.0;
  const VehicleModel model(FedAlpha(), soil);
  const SlopeHoldLevel level = SolveGoNoGoLevel(model);
  ASSERT_EQ(level.at_limit.status, VehicleStatus::kImmobilisedBelly);
  const GradeabilityResult g = ComputeGradeability(model, level);
  EXPECT_EQ(g.rule_status, VehicleStatus::kImmobilisedBelly);
  EXPECT_EQ(g.grade_rule_pct, 0.0);
  ASSERT_EQ(g.status, VehicleStatus::kOk);
  EXPECT_GT(g.grade_equilibrium_pct, 10.0);
  const GoNoGoResult flat = EvaluateGoNoGo(model, level, 0.0);
  EXPECT_TRUE(flat.go_equilibrium);
  EXPECT_FALSE(flat.go_rule);
  EXPECT_STREQ(flat.reason, "immobilised-belly");
  EXPECT_GT(flat.dp_coeff_slope_equilibrium, 0.15);
  EXPECT_FALSE(EvaluateGoNoGo(model, level, g.grade_equilibrium_pct + 1.0).go_equilibrium);
  EXPECT_TRUE(EvaluateGoNoGo(model, level, g.grade_equilibrium_pct - 1.0).go_equilibrium);
}

TEST(GoNoGo, ImmobilisedIsNoGoWithItsReason) {
  TerrainParams mud = testing::SandyLoam();
  mud.kc = 1.0;
  mud.kphi = 1e3;
  const GoNoGoResult r = EvaluateGoNoGo(VehicleModel(FedAlpha(), mud), 5.0);
  EXPECT_FALSE(r.go_rule);
  EXPECT_FALSE(r.go_equilibrium);
  EXPECT_STREQ(r.reason, "immobilised-belly");
  EXPECT_EQ(r.status, VehicleStatus::kImmobilisedBelly);
  EXPECT_LE(r.margin, 0.0);
  EXPECT_TRUE(std::isfinite(r.dp_coeff_level) && std::isfinite(r.dp_coeff_slope_equilibrium));
}

TEST(GoNoGo, DrawbarLiftOffOnLevelGroundIsNotANoGo) {
  // mu = 2: the level pull at the hitch would lift the front axle; taken at
  // DP = 0 (no hitch load) the vehicle has DP/W = 1.985 to spare.
  TerrainParams grip = Db().Find("krc_asphalt");
  grip.mu = 2.0;
  const GoNoGoResult r = EvaluateGoNoGo(VehicleModel(FedAlpha(), grip), 100.0);
  EXPECT_EQ(r.status, VehicleStatus::kOk);
  EXPECT_NEAR(r.dp_coeff_level, 2.0 * (1.0 - std::exp(-18.0)) - 0.015, 1e-9);
  EXPECT_TRUE(r.go_rule);
  EXPECT_TRUE(r.go_equilibrium);
}

TEST(GoNoGo, LevelStateOverloadGivesTheSameAnswer) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_fgs_wet_2018_06_05"));
  const SlopeHoldLevel level = SolveGoNoGoLevel(model, 0.5);
  for (double slope : {0.0, 12.5, 40.0}) {
    const GoNoGoResult a = EvaluateGoNoGo(model, slope, 0.5);
    const GoNoGoResult b = EvaluateGoNoGo(model, level, slope);
    EXPECT_EQ(a.dp_coeff_level, b.dp_coeff_level);
    EXPECT_EQ(a.dp_coeff_slope_equilibrium, b.dp_coeff_slope_equilibrium);
    EXPECT_EQ(a.margin, b.margin);
    EXPECT_STREQ(a.reason, b.reason);
  }
}

// A terrain near `t`: phi 8 % up, the modulus 30 % up, K 20 % down (the
// spread of a Monte Carlo sample, tests/data/uncertainty_cgs.csv).
TerrainParams Nearby(TerrainParams t) {
  t.friction_angle_rad = *t.friction_angle_rad * 1.08;
  if (t.kphi) t.kphi = *t.kphi * 1.3;
  if (t.keq) t.keq = *t.keq * 1.3;
  t.shear_modulus_K_m = *t.shear_modulus_K_m * 0.8;
  return t;
}

TEST(GoNoGo, LevelStartedFromANearbyTerrainIsTheColdLevelWithinTheTolerances) {
  // MODEL.md V3, "Warm start from a nearby terrain": the DP of each state is
  // a V3 root to 1e-6 W (VehicleOptions::drawbar_tolerance), so two roots
  // differ by at most twice that; the work is what the start saves.
  const double dp_tol = 2.0 * VehicleOptions().drawbar_tolerance;
  long cold_work = 0, warm_work = 0;
  for (const char* id :
       {"krc_cgs_dry_2018_06_05", "krc_fgs_dry_2018_06_05", "krc_fgs_wet_2018_06_05",
        "krc_2ns_sand_2018_06_01", "krc_fgs_dry_2018_06_29", "krc_fgs_wet_2018_06_29",
        "krc_cgs_dry_2018_06_29"}) {
    const VehicleState near = SolveGoNoGoLevel(VehicleModel(FedAlpha(), Db().Find(id))).at_limit;
    ASSERT_EQ(near.status, VehicleStatus::kOk) << id;
    const VehicleModel model(FedAlpha(), Nearby(Db().Find(id)));
    const SlopeHoldLevel cold = SolveGoNoGoLevel(model);
    const SlopeHoldLevel warm = SolveGoNoGoLevel(model, kGoNoGoSlip, near);
    ASSERT_EQ(warm.at_limit.status, cold.at_limit.status) << id;
    EXPECT_NEAR(warm.at_limit.DrawbarCoeff(), cold.at_limit.DrawbarCoeff(), dp_tol) << id;
    EXPECT_NEAR(warm.at_limit.rut_depth_m, cold.at_limit.rut_depth_m, 1e-7) << id;
    EXPECT_EQ(warm.slips, cold.slips) << id;
    ASSERT_EQ(warm.level.size(), cold.level.size()) << id;
    for (std::size_t k = 0; k < warm.level.size(); ++k) {
      EXPECT_NEAR(warm.level[k].DrawbarCoeff(), cold.level[k].DrawbarCoeff(), dp_tol) << id;
    }
    cold_work += cold.at_limit.wheel_evaluations;
    warm_work += warm.at_limit.wheel_evaluations;
  }
  EXPECT_LT(warm_work, cold_work * 8 / 10) << cold_work;  // at least a fifth saved
}

TEST(GoNoGo, ANearbyStateThatIsNotMobileIsNotUsed) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_cgs_dry_2018_06_05"));
  VehicleState near = SolveGoNoGoLevel(model).at_limit;
  near.status = VehicleStatus::kImmobilisedHub;
  near.drawbar_N = 1e9;  // a start that would not converge
  const SlopeHoldLevel cold = SolveGoNoGoLevel(model);
  const SlopeHoldLevel from = SolveGoNoGoLevel(model, kGoNoGoSlip, near);
  EXPECT_EQ(from.at_limit.drawbar_N, cold.at_limit.drawbar_N);
  EXPECT_EQ(from.at_limit.wheel_evaluations, cold.at_limit.wheel_evaluations);
}

TEST(GoNoGo, BatchMatchesSingleCallsInOrderOnAnyThreadCount) {
  const VehicleParams v = FedAlpha();
  const VehicleModel soil(v, Db().Find("krc_cgs_dry_2018_06_05"));
  const VehicleModel sand(v, Db().Find("krc_2ns_sand_2018_06_01"));
  const VehicleModel road(v, Db().Find("krc_asphalt"));
  std::vector<GoNoGoCase> cases;
  for (int k = 0; k < 60; ++k) {
    const VehicleModel* model = k % 3 == 0 ? &soil : (k % 3 == 1 ? &sand : &road);
    cases.push_back({model, -10.0 + 1.5 * k});
  }
  for (int threads : {1, 2, 3}) {
    std::vector<GoNoGoResult> results(cases.size());
    EvaluateGoNoGoBatch(cases.data(), cases.size(), 0.9, threads, results.data());
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const GoNoGoResult single = EvaluateGoNoGo(*cases[k].model, cases[k].slope_pct, 0.9);
      EXPECT_EQ(results[k].dp_coeff_slope_equilibrium, single.dp_coeff_slope_equilibrium)
          << threads << " " << k;
      EXPECT_EQ(results[k].go_rule, single.go_rule);
      EXPECT_EQ(results[k].go_equilibrium, single.go_equilibrium);
      EXPECT_STREQ(results[k].reason, single.reason);
    }
  }
}

TEST(GoNoGo, BadSlopeOrSlipIsAnInputError) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_asphalt"));
  EXPECT_THAT([&] { EvaluateGoNoGo(model, 1000.0); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("slope_pct")));
  EXPECT_THAT([&] { EvaluateGoNoGo(model, std::nan("")); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("slope_pct")));
  EXPECT_THAT([&] { EvaluateGoNoGo(model, 10.0, 0.0); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("slip_limit")));
  const GoNoGoCase bad{&model, -2000.0};
  GoNoGoResult result;
  EXPECT_THAT([&] { EvaluateGoNoGoBatch(&bad, 1, 0.9, 2, &result); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("-2000")));
}

// ----------------------------------------------------------------- CLI

using testing::FileExists;
using testing::ReadWholeFile;
using testing::RunCli;

constexpr const char* kHeader =
    "unit_id,terrain_id,slope_pct,dp_coeff_level,dp_coeff_slope_rule,go_rule,"
    "dp_coeff_slope_equilibrium,go_equilibrium,margin,reason,status,rci_kPa,vci_kPa,go_vci\n";

struct BadUnits {
  const char* file;
  std::vector<const char*> message;
};

class CliGoNoGoBadUnits : public ::testing::TestWithParam<BadUnits> {};

}  // namespace
}  // namespace terramob
