// Vehicle equilibrium (MODEL.md MP1, V1-V3) and the drawbar table (P1).

#include "terramob/vehicle/vehicle_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/bundled_data.hpp"
#include "support/fixtures.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/io/vehicle_reader.hpp"
#include "terramob/products/drawbar_table.hpp"
#include "terramob/products/slip_list.hpp"
#include "terramob/vehicle/axle_loads.hpp"

namespace terramob {
namespace {

const std::string kSource = TERRAMOB_SOURCE_DIR;

VehicleParams FedAlpha() { return ReadVehicleFile(kSource + "/vehicles/fed_alpha.ini"); }
const TerrainDatabase& Db() { return testing::BundledTerrainDb(); }

// Loads are balanced to the V3 tolerance (1e-7 W); these compare to 1e-6 W.
constexpr double kBalanceTol = 1e-6;

TEST(VehicleSolver, AxleLoadsShiftRearByDrawbarTimesHitchHeightOverWheelbase) {
  const VehicleParams v = FedAlpha();
  const VehicleModel model(v, Db().Find("krc_cgs_dry_2018_06_05"));
  const VehicleState zero = model.SolveAtDrawbar(0.2, 0.0, 0.0);
  EXPECT_NEAR(zero.axles[0].load_N, 27845.0, 1.0);  // NWVPM report Table Y-1
  EXPECT_NEAR(zero.axles[1].load_N, 25910.0, 1.0);
  const VehicleState s = model.Solve(0.2, 0.0);
  ASSERT_EQ(s.status, VehicleStatus::kOk);
  const double transfer = s.drawbar_N * v.hitch_height_m / v.Wheelbase();
  EXPECT_NEAR(s.axles[0].load_N, zero.axles[0].load_N - transfer, kBalanceTol * v.weight_N);
  EXPECT_NEAR(s.axles[1].load_N, zero.axles[1].load_N + transfer, kBalanceTol * v.weight_N);
}

TEST(VehicleSolver, SlopeLoadsFollowV1) {
  const VehicleParams v = FedAlpha();
  const VehicleModel model(v, Db().Find("krc_cgs_dry_2018_06_05"));
  const double alpha = std::atan(0.15);
  const VehicleState s = model.Solve(0.5, alpha);
  ASSERT_EQ(s.status, VehicleStatus::kOk);
  const double L = v.Wheelbase(), W = v.weight_N;
  const double front = (W * std::cos(alpha) * (L - v.cg_x_m) - W * std::sin(alpha) * v.cg_height_m -
                        s.drawbar_N * v.hitch_height_m) /
                       L;
  EXPECT_NEAR(s.axles[0].load_N, front, kBalanceTol * W);
  EXPECT_NEAR(s.axles[0].load_N + s.axles[1].load_N, W * std::cos(alpha), 1e-9 * W);
  // V3: DP = sum F - sum R - W sin(alpha)
  double net = 0.0;
  for (const AxleState& a : s.axles) net += a.tires * a.wheel.drawbar_N;
  EXPECT_NEAR(s.drawbar_N, net - W * std::sin(alpha), 1e-9 * W);
}

TEST(VehicleSolver, DrawbarIsThrustMinusResistanceAndEfficiencyIsBounded) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_cgs_dry_2018_06_29"));
  for (const VehicleState& s : ComputeDrawbarTable(model, MakeSlipRange(0.0, 1.0, 0.05), 0.0)) {
    EXPECT_NEAR(s.drawbar_N, s.thrust_N - s.resistance_N, 1e-9 * s.weight_N);
    EXPECT_GE(s.tractive_efficiency, 0.0);
    EXPECT_LE(s.tractive_efficiency, 1.0);
    if (s.slip > 0.0) {
      EXPECT_GE(s.torque_Nm, 0.0);
    }
  }
}

TEST(VehicleSolver, MultipassRearWheelRunsInTheFrontRut) {
  const TerrainParams& soil = Db().Find("krc_cgs_dry_2018_06_05");
  VehicleOptions on, off;
  off.multipass = false;
  const VehicleState with = VehicleModel(FedAlpha(), soil, on).Solve(0.2, 0.0);
  const VehicleState without = VehicleModel(FedAlpha(), soil, off).Solve(0.2, 0.0);
  EXPECT_EQ(with.axles[1].rut_from_axle, 0);
  EXPECT_EQ(without.axles[1].rut_from_axle, -1);
  // Per unit load, the rear wheel compacts less in the rut than on virgin soil.
  const auto rc_per_load = [](const AxleState& a) {
    return a.wheel.compaction_resistance_N / a.wheel.load_N;
  };
  EXPECT_LT(rc_per_load(with.axles[1]), rc_per_load(without.axles[1]));
  EXPECT_GE(with.axles[1].wheel.sinkage_m, with.axles[0].wheel.sinkage_m);
}

TEST(VehicleSolver, RutDepthGrowsWithTheNumberOfAxlesInOneTrack) {
  VehicleParams v = ReadVehicleFile(kSource + "/tests/data/three_axle.ini");
  const TerrainParams& soil = Db().Find("krc_cgs_dry_2018_06_05");
  const VehicleState s = VehicleModel(v, soil).Solve(0.2, 0.0);
  ASSERT_EQ(s.status, VehicleStatus::kOk);
  EXPECT_EQ(s.axles[2].rut_from_axle, 1);
  EXPECT_LE(s.axles[0].wheel.rut.zu_m, s.axles[1].wheel.rut.zu_m);
  EXPECT_LE(s.axles[1].wheel.rut.zu_m, s.axles[2].wheel.rut.zu_m);
  VehicleOptions off;
  off.multipass = false;
  const VehicleState single = VehicleModel(v, soil, off).Solve(0.2, 0.0);
  EXPECT_GT(s.rut_depth_m, single.rut_depth_m);
}

TEST(VehicleSolver, TowedAxleRollsFreelyAtZeroTorque) {
  const VehicleParams v = ReadVehicleFile(kSource + "/tests/data/towed_axle.ini");
  const VehicleModel model(v, Db().Find("krc_cgs_dry_2018_06_05"));
  const VehicleState s = model.Solve(0.3, 0.0);
  ASSERT_EQ(s.status, VehicleStatus::kOk);
  for (std::size_t k = 0; k < v.axles.size(); ++k) {
    if (v.axles[k].driven) {
      EXPECT_DOUBLE_EQ(s.axles[k].slip, 0.3);
    } else {
      EXPECT_LT(s.axles[k].slip, 0.0);  // a towed wheel on soil skids slightly
      EXPECT_NEAR(s.axles[k].wheel.torque_Nm, 0.0, 1e-6 * s.axles[k].wheel.load_N);
    }
  }
}

TEST(VehicleSolver, HardSurfaceDrawbarIsFrictionMinusRollingResistance) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_asphalt"));
  const VehicleState s = model.Solve(0.9, 0.0);
  ASSERT_EQ(s.status, VehicleStatus::kOk);
  EXPECT_NEAR(s.DrawbarCoeff(), 0.95 * (1.0 - std::exp(-0.9 / 0.05)) - 0.015, 1e-9);
}

TEST(VehicleSolver, ImmobilisedIsAStatusNotACrash) {
  TerrainParams mud = testing::SandyLoam();
  mud.kc = 1.0;
  mud.kphi = 1e3;
  const VehicleState s = VehicleModel(FedAlpha(), mud).Solve(0.2, 0.0);
  EXPECT_EQ(s.status, VehicleStatus::kImmobilisedBelly);
  EXPECT_TRUE(std::isfinite(s.drawbar_N));
}

class KrcTable : public ::testing::TestWithParam<std::string> {};

TEST_P(KrcTable, CompleteFromOneToHundredPercentSlip) {
  for (bool multipass : {true, false}) {
    VehicleOptions options;
    options.multipass = multipass;
    const VehicleModel model(FedAlpha(), Db().Find(GetParam()), options);
    const std::vector<VehicleState> rows =
        ComputeDrawbarTable(model, MakeSlipRange(0.01, 1.0, 0.01), 0.0);
    ASSERT_EQ(rows.size(), 100u);
    EXPECT_DOUBLE_EQ(rows.back().slip, 1.0);
    for (const VehicleState& s : rows) {
      EXPECT_EQ(s.status, VehicleStatus::kOk) << s.slip;
      EXPECT_TRUE(std::isfinite(s.drawbar_N) && std::isfinite(s.rut_depth_m) &&
                  std::isfinite(s.tractive_efficiency))
          << s.slip;
    }
    // Thrust does not fall with slip on these frictional soils (no slip sinkage).
    for (std::size_t k = 1; k < rows.size(); ++k) {
      EXPECT_GE(rows[k].thrust_N, rows[k - 1].thrust_N - 1e-6 * rows[k].weight_N) << rows[k].slip;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllKrcSoils, KrcTable,
                         ::testing::Values("krc_fgs_dry_2018_06_05", "krc_fgs_wet_2018_06_05",
                                           "krc_cgs_dry_2018_06_05", "krc_2ns_sand_2018_06_01",
                                           "krc_fgs_dry_2018_06_29", "krc_fgs_wet_2018_06_29",
                                           "krc_cgs_dry_2018_06_29"));

// Three or more axles (MODEL.md V1 with the wheels' sinkage in series with
// the suspension, compliant_axle_loads.hpp): the state is an equilibrium.
// Loads >= 0; both balances; each loaded axle's spring force is its rate
// times the travel its sinkage leaves, N_k = a_k (u + theta x_k - z_k); an
// axle carrying nothing has its wheel centre at or above the soil it meets.
void ExpectMultiAxleEquilibrium(const VehicleParams& v, const VehicleState& s) {
  const double w = v.weight_N, alpha = s.slope_rad;
  const double moment = w * std::cos(alpha) * v.cg_x_m + w * std::sin(alpha) * v.cg_height_m +
                        s.drawbar_N * v.hitch_height_m;
  // Loads to a tenth of the V3 tolerance; the moment uses the final DP,
  // within the V3 tolerance of the one the loads were balanced for.
  const double tol = kBalanceTol * w;
  double sum = 0.0, sum_x = 0.0;
  ASSERT_TRUE(s.body.known);
  for (std::size_t k = 0; k < v.axles.size(); ++k) {
    const AxleState& a = s.axles[k];
    const double x = v.axles[k].position_m;
    EXPECT_GE(a.load_N, 0.0) << "axle " << k + 1;
    sum += a.load_N;
    sum_x += a.load_N * x;
    const double travel = s.body.heave_m + s.body.pitch_rad * x;
    const double rate = v.axles[k].tires * v.axles[k].suspension_stiffness_N_per_m;
    if (a.load_N > 0.0) {
      EXPECT_NEAR(a.load_N, rate * (travel - a.wheel.sinkage_m), tol) << "axle " << k + 1;
    } else {
      EXPECT_LE(travel, a.wheel.sinkage_m) << "axle " << k + 1 << " off the ground";
    }
  }
  EXPECT_NEAR(sum, w * std::cos(alpha), tol);
  EXPECT_NEAR(sum_x, moment, tol * v.Wheelbase());
  double net = 0.0;
  for (const AxleState& a : s.axles) net += a.tires * a.wheel.drawbar_N;
  EXPECT_NEAR(s.drawbar_N, net - w * std::sin(alpha), 1e-9 * w);  // V3
}

// The defect this fixes: the three-axle vehicle on 2NS sand was
// not-converged at every slip, and without multi-pass reported loads of
// -8.0 / 99.2 / -1.2 kN (axle-lift-off) on level ground at 1 % slip.
TEST(VehicleSolverMultiAxle, ThreeAxlesOn2nsSandConvergeWithLoadsOnEveryAxle) {
  const VehicleParams v = ReadVehicleFile(kSource + "/tests/data/three_axle.ini");
  for (bool multipass : {true, false}) {
    VehicleOptions options;
    options.multipass = multipass;
    const VehicleModel model(v, Db().Find("krc_2ns_sand_2018_06_01"), options);
    const std::vector<VehicleState> rows =
        ComputeDrawbarTable(model, MakeSlipRange(0.01, 1.0, 0.01), 0.0);
    for (const VehicleState& s : rows) {
      SCOPED_TRACE("multipass " + std::to_string(multipass) + " slip " + std::to_string(s.slip));
      ASSERT_EQ(s.status, VehicleStatus::kOk);
      for (const AxleState& a : s.axles) EXPECT_GT(a.load_N, 0.1 * v.weight_N / 3.0);
      ExpectMultiAxleEquilibrium(v, s);
    }
  }
}

// 3-, 4- and 6-axle vehicles (driven and towed axles, tandem bogies, duals,
// tracks in and out of the ruts) on every KRC terrain, with and without
// multi-pass, level and on slopes: never not-converged, never lift-off, an
// equilibrium every time.
using MultiAxleCase = std::tuple<std::string, std::string, bool>;
class MultiAxleOnKrc : public ::testing::TestWithParam<MultiAxleCase> {};

TEST_P(MultiAxleOnKrc, ConvergesToAnEquilibrium) {
  const auto& [vehicle, terrain, multipass] = GetParam();
  const VehicleParams v = ReadVehicleFile(kSource + "/tests/data/" + vehicle + ".ini");
  VehicleOptions options;
  options.multipass = multipass;
  const VehicleModel model(v, Db().Find(terrain), options);
  for (double slope_pct : {0.0, 20.0, -20.0}) {
    const std::vector<VehicleState> rows =
        ComputeDrawbarTable(model, {0.02, 0.2, 0.5, 0.9}, std::atan(slope_pct / 100.0));
    for (const VehicleState& s : rows) {
      SCOPED_TRACE("slope " + std::to_string(slope_pct) + " % slip " + std::to_string(s.slip));
      EXPECT_NE(s.status, VehicleStatus::kNotConverged);
      EXPECT_NE(s.status, VehicleStatus::kAxleLiftOff);
      ExpectMultiAxleEquilibrium(v, s);
    }
  }
}

std::string MultiAxleName(const ::testing::TestParamInfo<MultiAxleCase>& info) {
  return std::get<0>(info.param) + "_" + std::get<1>(info.param) +
         (std::get<2>(info.param) ? "_multipass" : "_virgin");
}

INSTANTIATE_TEST_SUITE_P(
    AllKrcTerrains, MultiAxleOnKrc,
    ::testing::Combine(::testing::Values("three_axle", "towed_axle", "four_axle", "six_axle"),
                       ::testing::Values("krc_fgs_dry_2018_06_05", "krc_fgs_wet_2018_06_05",
                                         "krc_cgs_dry_2018_06_05", "krc_2ns_sand_2018_06_01",
                                         "krc_fgs_dry_2018_06_29", "krc_fgs_wet_2018_06_29",
                                         "krc_cgs_dry_2018_06_29", "krc_asphalt",
                                         "krc_compacted_rock", "krc_gravel",
                                         "krc_rink_stability_compact"),
                       ::testing::Bool()),
    MultiAxleName);

// A 3-axle vehicle whose drawbar pull lifts the front axle tips about the
// rear axle: status axle-lift-off with the tipping-limit loads, never a
// negative one.
TEST(VehicleSolverMultiAxle, TippingIsAStatusWithNoNegativeLoad) {
  const VehicleParams v = ReadVehicleFile(kSource + "/tests/data/three_axle.ini");
  const VehicleModel model(v, Db().Find("krc_asphalt"));
  const double limit_N = v.weight_N * (3.0 - v.cg_x_m) / v.hitch_height_m;
  const VehicleState s = model.SolveAtDrawbar(0.9, 0.0, 1.2 * limit_N);
  EXPECT_EQ(s.status, VehicleStatus::kAxleLiftOff);
  EXPECT_EQ(s.axles[0].load_N, 0.0);
  EXPECT_EQ(s.axles[1].load_N, 0.0);
  EXPECT_DOUBLE_EQ(s.axles[2].load_N, v.weight_N);
}

TEST(SlipList, RangesAndLists) {
  EXPECT_EQ(MakeSlipRange(0.01, 1.0, 0.01).size(), 100u);
  EXPECT_EQ(MakeSlipRange(0.0, 1.0, 0.01).front(), 0.0);
  EXPECT_EQ(ParseSlipSpec("0.01,0.2,0.9"), (std::vector<double>{0.01, 0.2, 0.9}));
  EXPECT_EQ(ParseSlipSpec("0.1:0.3:0.1").size(), 3u);
  EXPECT_THROW(ParseSlipSpec("0.1,abc"), InputError);
  EXPECT_THROW(ParseSlipSpec("0.1:2:0.1"), InputError);
  EXPECT_THROW(MakeSlipRange(0.5, 0.1, 0.1), InputError);
}

TEST(VehicleSolverWarmStart, PreviousStateDoesNotChangeTheAnswer) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_fgs_wet_2018_06_05"));
  const VehicleState previous = model.Solve(0.30, 0.0);
  const VehicleState cold = model.Solve(0.31, 0.0);
  const VehicleState warm = model.Solve(0.31, 0.0, previous.drawbar_N, &previous);
  ASSERT_EQ(warm.status, VehicleStatus::kOk);
  EXPECT_NEAR(warm.DrawbarCoeff(), cold.DrawbarCoeff(), 2e-6);  // two V3 tolerances
  EXPECT_NEAR(warm.rut_depth_m, cold.rut_depth_m, 1e-6);
}

// SolveAtDrawbar from a nearby state: the wheels start from its unknowns,
// the loads are those of the given DP as without it; the same state to the
// wheels' vertical tolerance (1e-7 Wz), in fewer wheel evaluations.
TEST(VehicleSolverWarmStart, AtADrawbarFromANearbyStateIsTheSameStateInLessWork) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_cgs_dry_2018_06_05"));
  const VehicleState near = model.Solve(0.9, 0.0);
  ASSERT_EQ(near.status, VehicleStatus::kOk);
  const VehicleState cold = model.SolveAtDrawbar(0.88, 0.0, near.drawbar_N);
  const VehicleState warm = model.SolveAtDrawbar(0.88, 0.0, near.drawbar_N, &near);
  ASSERT_EQ(warm.status, VehicleStatus::kOk);
  for (std::size_t k = 0; k < warm.axles.size(); ++k) {
    EXPECT_EQ(warm.axles[k].load_N, cold.axles[k].load_N);  // the loads of that DP
  }
  EXPECT_NEAR(warm.DrawbarCoeff(), cold.DrawbarCoeff(), 1e-6);
  EXPECT_NEAR(warm.rut_depth_m, cold.rut_depth_m, 1e-6);
  EXPECT_LT(warm.wheel_evaluations, cold.wheel_evaluations);
  EXPECT_EQ(warm.iterations, 0);  // no V3 iteration
}

// The residual slope dg/dDP is -1 plus the load transfer's effect; a warm
// state's slope makes the first V3 step a Newton step: from the same first
// residual its trial lands far closer to the root than the fixed-point step
// (slope -1), and the solve takes one iteration fewer (on CGS dry from the
// level state at 90 %: at 2 to 8 deg; from 10 deg on, the first residual's
// error leaves both at three).
TEST(VehicleSolverWarmStart, ResidualSlopeStartsV3WithANewtonStep) {
  const VehicleModel model(FedAlpha(), Db().Find("krc_cgs_dry_2018_06_05"));
  const VehicleState level = model.Solve(0.9, 0.0);
  ASSERT_EQ(level.status, VehicleStatus::kOk);
  EXPECT_GT(level.residual_slope, -1.0);
  EXPECT_LT(level.residual_slope, -0.9);
  VehicleState without_slope = level;
  without_slope.residual_slope = 0.0;
  const double alpha = 6.0 * M_PI / 180.0;
  const double guess = level.drawbar_N - level.weight_N * std::sin(alpha);
  // The first residual and the two first steps, as Solve takes them.
  const double g0 = model.SolveAtDrawbar(0.9, alpha, guess, &level).drawbar_N - guess;
  const double newton_trial = guess - g0 / level.residual_slope;
  const double fixed_point_trial = guess + g0;
  const auto residual = [&](double dp) {
    return model.SolveAtDrawbar(0.9, alpha, dp, &level).drawbar_N - dp;
  };
  EXPECT_LT(std::fabs(residual(newton_trial)), 0.05 * std::fabs(residual(fixed_point_trial)));
  const VehicleState newton = model.Solve(0.9, alpha, guess, &level);
  const VehicleState fixed_point = model.Solve(0.9, alpha, guess, &without_slope);
  ASSERT_EQ(newton.status, VehicleStatus::kOk);
  EXPECT_LT(newton.iterations, fixed_point.iterations);
  EXPECT_NEAR(newton.DrawbarCoeff(), fixed_point.DrawbarCoeff(), 2e-6);  // two V3 tolerances
  EXPECT_NEAR(newton.residual_slope, level.residual_slope, 0.05);
}

}  // namespace
}  // namespace terramob

namespace terramob {
namespace {

TEST(VehicleSolverPathForce, DragActsAlongThePathAtItsHeightWithNoNormalComponent) {
  // docs/MODEL.md S2: the drag is parallel to the slope, so the axle loads
  // still sum to W cos(alpha), and its moment F h_a moves F h_a / L from
  // the front axle to the rear one; the hitch carries nothing.
  const VehicleParams v = FedAlpha();
  const VehicleModel model(v, Db().Find("krc_cgs_dry_2018_06_05"));
  const double alpha = std::atan(0.2), W = v.weight_N, L = v.Wheelbase();
  const double drag = 1500.0, height = 1.3;
  VehicleState none, with;
  model.SolveWithPathForce(0.4, alpha, 0.0, height, &none);
  model.SolveWithPathForce(0.4, alpha, drag, height, &with);
  ASSERT_EQ(with.status, VehicleStatus::kOk);
  EXPECT_NEAR(with.axles[0].load_N + with.axles[1].load_N, W * std::cos(alpha), 1e-9 * W);
  const double front =
      (W * std::cos(alpha) * (L - v.cg_x_m) - W * std::sin(alpha) * v.cg_height_m - drag * height) /
      L;
  EXPECT_NEAR(with.axles[0].load_N, front, 1e-9 * W);
  EXPECT_NEAR(none.axles[0].load_N - with.axles[0].load_N, drag * height / L, 1e-9 * W);
  double net = 0.0;
  for (const AxleState& a : with.axles) net += a.tires * a.wheel.drawbar_N;
  EXPECT_NEAR(with.drawbar_N, net - W * std::sin(alpha) - drag, 1e-9 * W);
  // With no force the loads are V3's at DP = 0 (the hitch carries nothing).
  const VehicleState at_zero = model.SolveAtDrawbar(0.4, alpha, 0.0);
  EXPECT_NEAR(none.axles[0].load_N, at_zero.axles[0].load_N, 1e-9 * W);
  EXPECT_NEAR(none.drawbar_N, at_zero.drawbar_N, 1e-9 * W);
}

TEST(VehicleSolverPathForce, ThreeAxlesBalanceWithTheirSinkages) {
  const VehicleParams v = ReadVehicleFile(kSource + "/tests/data/three_axle.ini");
  const VehicleModel model(v, Db().Find("krc_cgs_dry_2018_06_05"));
  VehicleState s;
  model.SolveWithPathForce(0.3, 0.1, 500.0, 1.0, &s);
  ASSERT_EQ(s.status, VehicleStatus::kOk);
  EXPECT_GT(s.iterations, 1);  // body positions evaluated
  // The loads are those of V1 at the sinkages found.
  std::vector<double> loads, sinkage;
  for (const AxleState& a : s.axles) sinkage.push_back(a.wheel.sinkage_m);
  ComputeAxleLoads(v, 0.1, 500.0, 1.0, sinkage, &loads);
  for (std::size_t k = 0; k < loads.size(); ++k) {
    EXPECT_NEAR(s.axles[k].load_N, loads[k], 1e-6 * v.weight_N) << k;
  }
}

}  // namespace
}  // namespace terramob

namespace terramob {
namespace {

// The two solves fuzz_solvers found that did not end (docs/FUZZING.md,
// corpus/solvers/solvers_six_axle_hang and solvers_slow_seed1), on the
// terrains of tests/data/solver_termination_db/. Each ends with a status and
// finite numbers; an ok state is an equilibrium. The CTest TIMEOUT of the
// *Termination suites (60 s) fails a hang, no assertion times anything.
void ExpectFiniteState(const VehicleState& s) {
  EXPECT_TRUE(s.status == VehicleStatus::kOk || s.status == VehicleStatus::kImmobilisedHub ||
              s.status == VehicleStatus::kImmobilisedBelly ||
              s.status == VehicleStatus::kNotConverged || s.status == VehicleStatus::kAxleLiftOff);
  for (double v : {s.drawbar_N, s.thrust_N, s.resistance_N, s.torque_Nm, s.tractive_efficiency,
                   s.rut_depth_m}) {
    EXPECT_TRUE(std::isfinite(v)) << v;
  }
  for (const AxleState& a : s.axles) {
    EXPECT_TRUE(std::isfinite(a.load_N) && std::isfinite(a.slip) &&
                std::isfinite(a.wheel.sinkage_m) && std::isfinite(a.wheel.thrust_N) &&
                std::isfinite(a.wheel.resistance_N) && std::isfinite(a.wheel.torque_Nm))
        << "axle load " << a.load_N << " N";
  }
}

const TerrainDatabase& TerminationDb() {
  static const TerrainDatabase db =
      TerrainDatabase::LoadDirectory(kSource + "/tests/data/solver_termination_db");
  return db;
}

// Down a 45 deg slope at slip -1 on a stiff cohesive soil: a wheel solve at
// ~2e-5 N inside the axle loads' Newton steps doubled an elastic bracket of
// 0 for ever (MODEL.md W8, "Bracket expansion").
TEST(VehicleSolverTermination, SixAxlesDownA45DegreeSlopeAtFullSkidEnd) {
  const VehicleParams v = ReadVehicleFile(kSource + "/tests/data/six_axle.ini");
  const VehicleModel model(v, TerminationDb().Find("stiff_cohesive"));
  const VehicleState s = model.Solve(-1.0, std::atan(-1.0));
  ExpectFiniteState(s);
  if (s.status == VehicleStatus::kOk) ExpectMultiAxleEquilibrium(v, s);
}

// The same elastic bracket on a bundled terrain: a towed axle's
// free-rolling search of the four-axle vehicle down a 45 % slope on
// au_fgs_wet_2 (`terramob drawbar --vehicle tests/data/four_axle.ini
// --terrain au_fgs_wet_2 --slope-pct -45` did not end).
TEST(VehicleSolverTermination, FourAxlesDownA45PercentSlopeOnAuFgsWet2End) {
  const VehicleParams v = ReadVehicleFile(kSource + "/tests/data/four_axle.ini");
  const VehicleModel model(v, Db().Find("au_fgs_wet_2"));
  const std::vector<VehicleState> rows =
      ComputeDrawbarTable(model, MakeSlipRange(0.01, 1.0, 0.01), std::atan(-0.45));
  ASSERT_EQ(rows.size(), 100u);
  for (const VehicleState& s : rows) {
    SCOPED_TRACE("slip " + std::to_string(s.slip));
    ExpectFiniteState(s);
    EXPECT_EQ(s.status, VehicleStatus::kOk);
    ExpectMultiAxleEquilibrium(v, s);
  }
}

// Up a 43.8 deg slope at slip -0.104 on a rigid-plastic soil (phi = 0,
// K = 1.8e-12 m: the shear stress jumps between -c and c along the
// contact): every nested solve met its roots at the bisection rate and the
// solve had not ended after two minutes; the work budget (MODEL.md V3) ends it.
TEST(VehicleSolverTermination, SixAxlesUpASteepSlopeOnARigidPlasticSoilEnd) {
  const VehicleParams v = ReadVehicleFile(kSource + "/tests/data/six_axle.ini");
  const VehicleModel model(v, TerminationDb().Find("rigid_plastic"));
  const VehicleState s = model.Solve(-0.103698, 0.764295);
  ExpectFiniteState(s);
  if (s.status == VehicleStatus::kOk) ExpectMultiAxleEquilibrium(v, s);
}

// tests/fuzz/corpus/solvers/hard_surface_denormal_mu (docs/FUZZING.md): on
// the most slippery surface the ranges admit (mu = 0.01, MODEL.md T8), at
// nearly full slip down a 45 deg slope, every number of the state is finite
// (with mu = 4.9e-324 the tractive efficiency was inf).
TEST(VehicleSolver, EfficiencyOnTheMostSlipperySurfaceIsFinite) {
  TerrainParams ice;
  ice.id = "ice";
  ice.mu = 0.01;
  ASSERT_NO_THROW(Validate(ice));
  for (const char* file : {"/vehicles/fed_alpha.ini", "/tests/data/three_axle.ini"}) {
    const VehicleModel model(ReadVehicleFile(kSource + file), ice);
    for (double slip : {0.5, 0.997486, 1.0}) {
      const VehicleState s = model.Solve(slip, std::atan(-1.0));
      EXPECT_TRUE(std::isfinite(s.tractive_efficiency)) << file << " slip " << slip;
      EXPECT_TRUE(std::isfinite(s.drawbar_N) && std::isfinite(s.thrust_N) &&
                  std::isfinite(s.torque_Nm))
          << file << " slip " << slip;
    }
  }
}

// MODEL.md N1: on a slope the running gear's output is its net pull DP +
// W sin(alpha) (V3), not DP alone: downhill, gravity pulls and DP / sum(T
// omega) exceeded 1 (3.74 on FGS dry at -30 %), uphill it counted only the
// drawbar share. eta = (DP + W sin alpha) (1 - i) r_e / sum(T) with one slip
// and one r_e, in [0, 1], and nearly the level value on either slope.
TEST(VehicleSolver, EfficiencyOnASlopeIsTheNetPullPowerOverTheWheelPower) {
  const VehicleParams v = FedAlpha();
  const double r_e = v.axles[0].tire.rolling_radius_m;
  ASSERT_EQ(r_e, v.axles[1].tire.rolling_radius_m);
  const VehicleModel model(v, Db().Find("krc_fgs_dry_2018_06_05"));
  const std::vector<double> slips = MakeSlipRange(0.05, 0.95, 0.05);
  const std::vector<VehicleState> level = ComputeDrawbarTable(model, slips, 0.0);
  for (double slope_pct : {-30.0, 30.0}) {
    const double alpha = std::atan(slope_pct / 100.0);
    const std::vector<VehicleState> table = ComputeDrawbarTable(model, slips, alpha);
    for (std::size_t k = 0; k < table.size(); ++k) {
      const VehicleState& s = table[k];
      ASSERT_EQ(s.status, VehicleStatus::kOk) << slope_pct << " " << s.slip;
      const double net_pull = s.drawbar_N + s.weight_N * std::sin(alpha);
      ASSERT_GT(net_pull, 0.0);
      EXPECT_NEAR(s.tractive_efficiency, net_pull * (1.0 - s.slip) * r_e / s.torque_Nm, 1e-12)
          << slope_pct << " " << s.slip;
      EXPECT_GE(s.tractive_efficiency, 0.0);
      EXPECT_LE(s.tractive_efficiency, 1.0) << slope_pct << " " << s.slip;
      EXPECT_NEAR(s.tractive_efficiency, level[k].tractive_efficiency, 0.05)
          << slope_pct << " " << s.slip;
    }
  }
}

// tests/fuzz/corpus/solvers/denormal_keq_efficiency (docs/FUZZING.md): at
// slip -1 down a 45 deg slope on the softest soil the ranges admit (keq =
// 1 kN/m^(n+2), MODEL.md T8) the braked wheels do no work and the belly
// rests on the soil: eta is 0, not the 1176 of DP / sum(T omega) (inf with
// keq = 4.9e-324).
TEST(VehicleSolver, NoEfficiencyWhenGravityAloneDrives) {
  TerrainParams soil;
  soil.id = "softest";
  soil.n = 0.05;
  soil.keq = 1e3;  // [N/m^(n+2)]
  soil.cohesion_Pa = 0.0;
  soil.friction_angle_rad = 9.5 * M_PI / 180.0;
  soil.shear_modulus_K_m = 0.01;
  ASSERT_NO_THROW(Validate(soil));
  const VehicleState s = VehicleModel(FedAlpha(), soil).Solve(-1.0, std::atan(-1.0));
  EXPECT_GT(s.drawbar_N, 0.0);  // gravity's pull down the slope
  EXPECT_LT(s.drawbar_N + s.weight_N * std::sin(std::atan(-1.0)), 0.0);
  EXPECT_EQ(s.tractive_efficiency, 0.0);
}

}  // namespace
}  // namespace terramob
