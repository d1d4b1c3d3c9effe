// The drawbar table's warm start along the slip list (FORMATS.md P1, MODEL.md
// V3 "Warm start along a slip list"): each point started from the polynomial
// through the previous points gives the cold solve's answer to the solver
// tolerances, and saves V3 iterations and wheel evaluations.

#include "terramob/products/drawbar_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "support/bundled_data.hpp"
#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/io/vehicle_reader.hpp"
#include "terramob/products/slip_list.hpp"

namespace terramob {
namespace {

const std::string kSource = TERRAMOB_SOURCE_DIR;

const TerrainDatabase& Db() { return testing::BundledTerrainDb(); }

// The tolerances of "unchanged results" (docs/PERFORMANCE.md): DP/W within
// 1e-6 (the V3 tolerance), rut within 1e-7 m; axle loads within 1e-6 W.
constexpr double kCoeffTol = 1e-6;
constexpr double kRutTol_m = 1e-7;

// Every slip solved on its own: V3 from DP = 0, the wheels from scratch.
std::vector<VehicleState> ColdTable(const VehicleModel& model, const std::vector<double>& slips,
                                    double slope_rad) {
  std::vector<VehicleState> rows;
  for (double slip : slips) rows.push_back(model.Solve(slip, slope_rad));
  return rows;
}

void ExpectWarmEqualsCold(const VehicleModel& model, const std::vector<double>& slips,
                          double slope_rad, const std::string& what) {
  const std::vector<VehicleState> warm = ComputeDrawbarTable(model, slips, slope_rad);
  const std::vector<VehicleState> cold = ColdTable(model, slips, slope_rad);
  ASSERT_EQ(warm.size(), cold.size());
  for (std::size_t j = 0; j < warm.size(); ++j) {
    const VehicleState& w = warm[j];
    const VehicleState& c = cold[j];
    const std::string at = what + " slip " + std::to_string(slips[j]);
    EXPECT_EQ(w.slip, slips[j]) << at;
    ASSERT_EQ(w.status, c.status) << at;
    if (c.status != VehicleStatus::kOk) continue;
    EXPECT_NEAR(w.DrawbarCoeff(), c.DrawbarCoeff(), kCoeffTol) << at;
    EXPECT_NEAR(w.ThrustCoeff(), c.ThrustCoeff(), kCoeffTol) << at;
    EXPECT_NEAR(w.rut_depth_m, c.rut_depth_m, kRutTol_m) << at;
    EXPECT_NEAR(w.tractive_efficiency, c.tractive_efficiency, kCoeffTol) << at;
    ASSERT_EQ(w.axles.size(), c.axles.size());
    for (std::size_t k = 0; k < w.axles.size(); ++k) {
      EXPECT_NEAR(w.axles[k].load_N / w.weight_N, c.axles[k].load_N / c.weight_N, kCoeffTol)
          << at << " axle " << k;
      EXPECT_NEAR(w.axles[k].wheel.sinkage_m, c.axles[k].wheel.sinkage_m, kRutTol_m)
          << at << " axle " << k;
    }
  }
}

class WarmStartKrc : public ::testing::TestWithParam<std::string> {};

TEST_P(WarmStartKrc, TableEqualsColdSolvesPerSlip) {
  const VehicleParams fed_alpha = ReadVehicleFile(kSource + "/vehicles/fed_alpha.ini");
  const std::vector<double> slips = MakeSlipRange(0.01, 1.0, 0.01);
  for (bool multipass : {true, false}) {
    VehicleOptions options;
    options.multipass = multipass;
    const VehicleModel model(fed_alpha, Db().Find(GetParam()), options);
    const std::string what = GetParam() + (multipass ? "" : " no multi-pass");
    ExpectWarmEqualsCold(model, slips, 0.0, what + " level");
    ExpectWarmEqualsCold(model, slips, std::atan(0.2), what + " 20 %");
  }
}

INSTANTIATE_TEST_SUITE_P(AllKrcSoils, WarmStartKrc,
                         ::testing::Values("krc_fgs_dry_2018_06_05", "krc_fgs_wet_2018_06_05",
                                           "krc_cgs_dry_2018_06_05", "krc_2ns_sand_2018_06_01",
                                           "krc_fgs_dry_2018_06_29", "krc_fgs_wet_2018_06_29",
                                           "krc_cgs_dry_2018_06_29"));

TEST(WarmStart, UnevenListsEqualColdSolves) {
  // Reversals, repeats, jumps, skid and a fine run: the polynomial start is
  // used only on near-even steps; every point equals its cold solve.
  const std::vector<double> slips = {0.5,  0.3,  0.31, 0.31, 0.32,  0.9,  0.05,  -0.1, 0.02,
                                     0.04, 0.06, 0.08, 0.1,  0.12,  0.13, 0.5,   0.49, 0.48,
                                     0.47, 0.46, 0.2,  0.21, 0.215, 0.22, 0.225, 1.0};
  const VehicleParams fed_alpha = ReadVehicleFile(kSource + "/vehicles/fed_alpha.ini");
  for (const char* soil : {"krc_cgs_dry_2018_06_29", "krc_fgs_wet_2018_06_05"}) {
    ExpectWarmEqualsCold(VehicleModel(fed_alpha, Db().Find(soil)), slips, 0.0, soil);
  }
}

TEST(WarmStart, MultiAxleTablesEqualColdSolves) {
  // Three and more axles: the axle loads of V1 with the sinkages in series
  // with the springs start from the carried-forward loads.
  const std::vector<double> slips = MakeSlipRange(0.02, 1.0, 0.02);
  for (const char* file : {"three_axle.ini", "four_axle.ini", "towed_axle.ini"}) {
    const VehicleParams vehicle = ReadVehicleFile(kSource + "/tests/data/" + file);
    for (const char* soil : {"krc_cgs_dry_2018_06_05", "krc_fgs_wet_2018_06_29"}) {
      ExpectWarmEqualsCold(VehicleModel(vehicle, Db().Find(soil)), slips, 0.0,
                           std::string(file) + " " + soil);
    }
  }
}

TEST(WarmStart, SavesIterationsAndWheelEvaluations) {
  // FED-Alpha, 0.01..1 by 0.01 on CGS dry 29 June. Started from the previous
  // point's DP and wheels alone the table took 214 V3 iterations and 1,334
  // wheel solves plus contact evaluations; from the polynomial through up to
  // five points 110 and 654 (790 with the wheels of the previous point as
  // they are, 703 with the wheels carried by a line); with the force each
  // carried wheel unknown carries carried too (MODEL.md W8, "Warm starts"),
  // 583.
  const VehicleParams fed_alpha = ReadVehicleFile(kSource + "/vehicles/fed_alpha.ini");
  const VehicleModel model(fed_alpha, Db().Find("krc_cgs_dry_2018_06_29"));
  int iterations = 0;
  long work = 0;
  for (const VehicleState& row : ComputeDrawbarTable(model, MakeSlipRange(0.01, 1.0, 0.01), 0.0)) {
    iterations += row.iterations;
    work += row.wheel_evaluations;
  }
  EXPECT_LE(iterations, 130);
  EXPECT_LE(work, 620);
}

TEST(WarmStart, AFineSlipListTakesOneEvaluationPerWheelMostly) {
  // 0.5..0.6 by 1e-4 on CGS dry 29 June (the 10,000-slip run's step): one V3
  // residual per point; 5.5 wheel solves plus contact evaluations per point
  // with the wheels' load carried, 4.7 with the force their unknowns carry
  // (the least is 4: two wheel solves of one evaluation each).
  const VehicleParams fed_alpha = ReadVehicleFile(kSource + "/vehicles/fed_alpha.ini");
  const VehicleModel model(fed_alpha, Db().Find("krc_cgs_dry_2018_06_29"));
  const std::vector<VehicleState> rows =
      ComputeDrawbarTable(model, MakeSlipRange(0.5, 0.6, 1e-4), 0.0);
  long work = 0;
  for (const VehicleState& row : rows) work += row.wheel_evaluations;
  EXPECT_LT(static_cast<double>(work) / static_cast<double>(rows.size()), 5.0);
}

// Every field of two states, to the last bit.
void ExpectSameState(const VehicleState& a, const VehicleState& b, const std::string& at) {
  EXPECT_EQ(a.slip, b.slip) << at;
  EXPECT_EQ(a.slope_rad, b.slope_rad) << at;
  EXPECT_EQ(a.drawbar_N, b.drawbar_N) << at;
  EXPECT_EQ(a.thrust_N, b.thrust_N) << at;
  EXPECT_EQ(a.resistance_N, b.resistance_N) << at;
  EXPECT_EQ(a.torque_Nm, b.torque_Nm) << at;
  EXPECT_EQ(a.tractive_efficiency, b.tractive_efficiency) << at;
  EXPECT_EQ(a.rut_depth_m, b.rut_depth_m) << at;
  EXPECT_EQ(a.status, b.status) << at;
  EXPECT_EQ(a.iterations, b.iterations) << at;
  EXPECT_EQ(a.wheel_evaluations, b.wheel_evaluations) << at;
  EXPECT_EQ(a.residual_slope, b.residual_slope) << at;
  ASSERT_EQ(a.axles.size(), b.axles.size()) << at;
  for (std::size_t k = 0; k < a.axles.size(); ++k) {
    const AxleState& x = a.axles[k];
    const AxleState& y = b.axles[k];
    const std::string axle = at + " axle " + std::to_string(k);
    EXPECT_EQ(x.load_N, y.load_N) << axle;
    EXPECT_EQ(x.slip, y.slip) << axle;
    EXPECT_EQ(x.compliance_m_per_N, y.compliance_m_per_N) << axle;
    EXPECT_EQ(x.wheel.mode, y.wheel.mode) << axle;
    EXPECT_EQ(x.wheel.sinkage_m, y.wheel.sinkage_m) << axle;
    EXPECT_EQ(x.wheel.deflection_m, y.wheel.deflection_m) << axle;
    EXPECT_EQ(x.wheel.thrust_N, y.wheel.thrust_N) << axle;
    EXPECT_EQ(x.wheel.resistance_N, y.wheel.resistance_N) << axle;
    EXPECT_EQ(x.wheel.torque_Nm, y.wheel.torque_Nm) << axle;
    EXPECT_EQ(x.wheel.evaluations, y.wheel.evaluations) << axle;
  }
}

TEST(DrawbarRows, EqualTheTableToTheLastBit) {
  // Rows handed out one at a time, holding only the last few: the same
  // starts and solves as the whole table, for two, three and four axles,
  // lists shorter and longer than the rows kept (64 between trims, of which
  // the last 5 are read), even and uneven.
  const std::vector<std::vector<double>> lists = {
      {0.5},
      {0.1, 0.2, 0.3},
      MakeSlipRange(0.01, 1.0, 0.01),
      {0.5, 0.3, 0.31, 0.31, 0.32, 0.9, 0.05, -0.1, 0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.13}};
  for (const char* file :
       {"vehicles/fed_alpha.ini", "tests/data/three_axle.ini", "tests/data/four_axle.ini"}) {
    const VehicleParams vehicle = ReadVehicleFile(kSource + "/" + file);
    for (const char* soil : {"krc_cgs_dry_2018_06_29", "krc_fgs_wet_2018_06_05"}) {
      const VehicleModel model(vehicle, Db().Find(soil));
      for (std::size_t l = 0; l < lists.size(); ++l) {
        const std::vector<VehicleState> table = ComputeDrawbarTable(model, lists[l], 0.1);
        std::vector<VehicleState> rows;
        ComputeDrawbarRows(model, lists[l], 0.1,
                           [&rows](const VehicleState& row) { rows.push_back(row); });
        ASSERT_EQ(rows.size(), table.size());
        for (std::size_t j = 0; j < rows.size(); ++j) {
          ExpectSameState(rows[j], table[j],
                          std::string(file) + " " + soil + " list " + std::to_string(l) + " row " +
                              std::to_string(j));
        }
      }
    }
  }
}

}  // namespace
}  // namespace terramob
