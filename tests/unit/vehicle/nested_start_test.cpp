// The nested start of a cold V3 solve (vehicle/nested_start.hpp, MODEL.md
// V3 "Nested start"): where it applies, the answer of the solve from
// nothing is that of the plain cold solve within the tolerances, in fewer
// residuals of the model; a coarse state that is not mobile leaves the
// plain solve.

#include "terramob/vehicle/nested_start.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/bundled_data.hpp"
#include "support/fixtures.hpp"
#include "terramob/io/vehicle_reader.hpp"
#include "terramob/vehicle/vehicle_solver.hpp"

namespace terramob {
namespace {

const std::string kSource = TERRAMOB_SOURCE_DIR;

VehicleParams FedAlpha() { return ReadVehicleFile(kSource + "/vehicles/fed_alpha.ini"); }
const TerrainDatabase& Db() { return testing::BundledTerrainDb(); }

VehicleOptions Plain() {
  VehicleOptions options;
  options.nested_start = false;
  return options;
}

TEST(NestedStart, AppliesToTwoDrivenAxlesOnQuadratureSoilsWithMoreThanFourGaussPoints) {
  const VehicleParams fed = FedAlpha();
  const TerrainParams& cgs = Db().Find("krc_cgs_dry_2018_06_05");
  const VehicleOptions on;
  EXPECT_TRUE(on.nested_start);  // the default
  EXPECT_TRUE(UsesNestedStart(fed, cgs, on));
  EXPECT_FALSE(UsesNestedStart(fed, cgs, Plain()));
  EXPECT_FALSE(UsesNestedStart(fed, Db().Find("krc_asphalt"), on));  // a hard surface
  EXPECT_FALSE(UsesNestedStart(fed, testing::FineConeIndexTerrain(800.0), on));
  VehicleOptions four = on;
  four.wheel.quadrature_points = 4;  // the coarse model would cost as much
  EXPECT_FALSE(UsesNestedStart(fed, cgs, four));
  four.wheel.quadrature_points = 5;
  EXPECT_TRUE(UsesNestedStart(fed, cgs, four));
  // A towed axle (free-rolling slip) or a third axle (V1's body balance).
  VehicleParams towed = fed;
  towed.axles[0].driven = false;
  EXPECT_FALSE(UsesNestedStart(towed, cgs, on));
  EXPECT_FALSE(UsesNestedStart(ReadVehicleFile(kSource + "/tests/data/three_axle.ini"), cgs, on));
}

TEST(NestedStart, TheCoarseModelHasFourPointsLooserTolerancesAndNoStartOfItsOwn) {
  VehicleOptions fine;
  fine.wheel.quadrature_points = 16;
  const VehicleOptions coarse = NestedStartOptions(fine);
  EXPECT_EQ(coarse.wheel.quadrature_points, 4);
  EXPECT_EQ(coarse.wheel.vertical_tolerance, 1e-3);
  EXPECT_EQ(coarse.drawbar_tolerance, 1e-2);
  EXPECT_FALSE(coarse.nested_start);
  EXPECT_EQ(coarse.multipass, fine.multipass);
  // A tolerance already looser than the coarse one stays.
  fine.drawbar_tolerance = 1e-2;
  fine.wheel.vertical_tolerance = 5e-3;
  EXPECT_EQ(NestedStartOptions(fine).wheel.vertical_tolerance, 5e-3);
  EXPECT_EQ(NestedStartOptions(fine).drawbar_tolerance, 1e-2);
}

class NestedStartOnKrc : public ::testing::TestWithParam<std::string> {};

// Every KRC soil, level and on a 20 % slope, at 20 % and 90 % slip: the same
// status, DP/W within two V3 tolerances (1e-6 W each), ruts within 1e-7 m,
// and fewer V3 residuals of the model itself than the plain cold solve
// (equal counts would mean the coarse start is not used). The coarse
// residuals are cheaper (4 Gauss points, looser tolerances); what the two
// cost in time is measured in docs/PERFORMANCE.md, "The nested start".
TEST_P(NestedStartOnKrc, SameAnswerAsThePlainColdSolveInFewerResiduals) {
  const TerrainParams& terrain = Db().Find(GetParam());
  const VehicleModel nested(FedAlpha(), terrain);
  const VehicleModel plain(FedAlpha(), terrain, Plain());
  int nested_residuals = 0, plain_residuals = 0;
  for (const double slope_rad : {0.0, std::atan(0.2)}) {
    for (const double slip : {0.2, 0.9}) {
      const VehicleState a = nested.Solve(slip, slope_rad);
      const VehicleState b = plain.Solve(slip, slope_rad);
      ASSERT_EQ(a.status, b.status) << slip << " " << slope_rad;
      if (b.status != VehicleStatus::kOk) continue;
      EXPECT_NEAR(a.DrawbarCoeff(), b.DrawbarCoeff(), 2e-6) << slip << " " << slope_rad;
      EXPECT_NEAR(a.rut_depth_m, b.rut_depth_m, 1e-7) << slip << " " << slope_rad;
      nested_residuals += a.iterations;
      plain_residuals += b.iterations;
      EXPECT_GT(a.wheel_evaluations, 0);
    }
  }
  ASSERT_GT(plain_residuals, 0);
  EXPECT_LT(nested_residuals, plain_residuals);
}

INSTANTIATE_TEST_SUITE_P(Soils, NestedStartOnKrc,
                         ::testing::Values("krc_fgs_dry_2018_06_05", "krc_fgs_wet_2018_06_05",
                                           "krc_cgs_dry_2018_06_05", "krc_2ns_sand_2018_06_01",
                                           "krc_fgs_dry_2018_06_29", "krc_fgs_wet_2018_06_29",
                                           "krc_cgs_dry_2018_06_29"));

TEST(NestedStart, ACoarseStateThatIsNotMobileLeavesThePlainColdSolve) {
  // A mud the FED-Alpha sinks into to its belly (the coarse model too): the
  // state is exactly the plain solve's, its work included.
  TerrainParams mud = testing::SandyLoam();
  mud.kc = 1.0;
  mud.kphi = 1e3;
  const VehicleState a = VehicleModel(FedAlpha(), mud).Solve(0.2, 0.0);
  const VehicleState b = VehicleModel(FedAlpha(), mud, Plain()).Solve(0.2, 0.0);
  EXPECT_EQ(a.status, VehicleStatus::kImmobilisedBelly);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.drawbar_N, b.drawbar_N);
  EXPECT_EQ(a.rut_depth_m, b.rut_depth_m);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.wheel_evaluations, b.wheel_evaluations);
}

TEST(NestedStart, AVehicleItDoesNotApplyToSolvesAsWithoutIt) {
  const VehicleParams three = ReadVehicleFile(kSource + "/tests/data/three_axle.ini");
  const TerrainParams& terrain = Db().Find("krc_2ns_sand_2018_06_01");
  const VehicleState a = VehicleModel(three, terrain).Solve(0.3, 0.0);
  const VehicleState b = VehicleModel(three, terrain, Plain()).Solve(0.3, 0.0);
  ASSERT_EQ(a.status, VehicleStatus::kOk);
  EXPECT_EQ(a.drawbar_N, b.drawbar_N);
  EXPECT_EQ(a.wheel_evaluations, b.wheel_evaluations);
}

TEST(NestedStart, AWarmSolveDoesNotUseIt) {
  // With a previous state the solve is the same with and without the option.
  const TerrainParams& terrain = Db().Find("krc_fgs_wet_2018_06_29");
  const VehicleModel nested(FedAlpha(), terrain);
  const VehicleModel plain(FedAlpha(), terrain, Plain());
  const VehicleState near = plain.Solve(0.5, 0.0);
  ASSERT_EQ(near.status, VehicleStatus::kOk);
  const VehicleState a = nested.Solve(0.55, 0.0, near.drawbar_N, &near);
  const VehicleState b = plain.Solve(0.55, 0.0, near.drawbar_N, &near);
  EXPECT_EQ(a.drawbar_N, b.drawbar_N);
  EXPECT_EQ(a.wheel_evaluations, b.wheel_evaluations);
}

}  // namespace
}  // namespace terramob
