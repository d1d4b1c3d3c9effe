// The start of a Monte Carlo sample's level state (studies/level_start.hpp,
// docs/MODEL.md V3, "Warm start from a nearby terrain").
#include "studies/level_start.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/bundled_data.hpp"
#include "support/fixtures.hpp"
#include "terramob/io/uncertainty_reader.hpp"
#include "terramob/model/terrain_columns.hpp"
#include "terramob/products/go_nogo.hpp"
#include "terramob/studies/uq.hpp"

namespace terramob {
namespace {

const std::string kSource = TERRAMOB_SOURCE_DIR;

const VehicleParams& FedAlpha() { return testing::BundledFedAlpha(); }

// phi, kphi and K drawn as in uq's test file (cv 0.1, 0.3, 0.2), and the slope.
const std::vector<ParameterUncertainty>& Uncertainties() {
  static const std::vector<ParameterUncertainty> u =
      ReadUncertaintyFile(kSource + "/tests/data/uncertainty_cgs.csv");
  return u;
}

struct Unit {
  TerrainParams terrain;
  VehicleState nominal;
  UnitSampler sampler;
  LevelStart start;
};

Unit MakeUnit(const TerrainParams& terrain) {
  const VehicleModel model(FedAlpha(), terrain);
  const VehicleState nominal = SolveGoNoGoLevel(model).at_limit;
  UnitSampler sampler(terrain, 20.0, Uncertainties());
  LevelStart start(FedAlpha(), {}, terrain, nominal, kGoNoGoSlip, sampler.TerrainSpreads());
  return {terrain, nominal, std::move(sampler), std::move(start)};
}

TEST(LevelStart, FollowsEveryDrawnTerrainParameter) {
  const Unit unit = MakeUnit(testing::KrcCgsDry0605());
  ASSERT_EQ(unit.nominal.status, VehicleStatus::kOk);
  EXPECT_EQ(unit.sampler.TerrainSpreads().size(), 3u);  // phi, kphi, K; not the slope
  EXPECT_EQ(unit.start.parameters(), 3u);
}

TEST(LevelStart, TheUnitsOwnTerrainStartsFromTheNominalState) {
  const Unit unit = MakeUnit(testing::KrcFgsWet0605());
  VehicleState start;
  unit.start.Predict(unit.terrain, &start);
  EXPECT_EQ(start.drawbar_N, unit.nominal.drawbar_N);
  ASSERT_EQ(start.axles.size(), unit.nominal.axles.size());
  for (std::size_t k = 0; k < start.axles.size(); ++k) {
    EXPECT_EQ(start.axles[k].load_N, unit.nominal.axles[k].load_N);
    EXPECT_EQ(start.axles[k].wheel.sinkage_m, unit.nominal.axles[k].wheel.sinkage_m);
    EXPECT_EQ(start.axles[k].wheel.deflection_m, unit.nominal.axles[k].wheel.deflection_m);
  }
}

// Over 150 draws per soil: the predicted start is nearer the sample's state
// than the nominal one, the state solved from it is the cold state within
// the V3 tolerance, and it takes fewer wheel solves and contact evaluations
// than the start from the nominal state. Measured (CGS dry, FGS dry, FGS
// wet of 5 June): the predicted DP off by 0.14, 0.015, 0.027 of the
// nominal's error, the work 0.82, 0.72, 0.66 of the nominal start's.
TEST(LevelStart, StartsNearerTheSampleAndSolvesItInLessWork) {
  for (const TerrainParams& soil :
       {testing::KrcCgsDry0605(), testing::KrcFgsDry0605(), testing::KrcFgsWet0605()}) {
    const Unit unit = MakeUnit(soil);
    std::mt19937_64 engine(7);
    long work_predicted = 0, work_nominal = 0;
    double error_predicted = 0.0, error_nominal = 0.0;
    for (int s = 0; s < 150; ++s) {
      TerrainParams drawn;
      double slope_pct = 0.0;
      std::string why;
      ASSERT_TRUE(unit.sampler.Draw(engine, &drawn, &slope_pct, &why)) << why;
      const VehicleModel model(FedAlpha(), drawn);
      VehicleState start;
      unit.start.Predict(drawn, &start);
      const VehicleState from_start = SolveGoNoGoLevel(model, kGoNoGoSlip, start).at_limit;
      const VehicleState from_nominal = SolveGoNoGoLevel(model, kGoNoGoSlip, unit.nominal).at_limit;
      const VehicleState cold = SolveGoNoGoLevel(model).at_limit;
      ASSERT_EQ(from_start.status, cold.status) << soil.id << " " << s;
      if (cold.status != VehicleStatus::kOk) continue;
      EXPECT_NEAR(from_start.DrawbarCoeff(), cold.DrawbarCoeff(),
                  2.0 * VehicleOptions().drawbar_tolerance);
      work_predicted += from_start.wheel_evaluations;
      work_nominal += from_nominal.wheel_evaluations;
      error_predicted += std::fabs(start.drawbar_N - cold.drawbar_N);
      error_nominal += std::fabs(unit.nominal.drawbar_N - cold.drawbar_N);
    }
    EXPECT_LT(error_predicted, 0.5 * error_nominal) << soil.id;
    EXPECT_LT(static_cast<double>(work_predicted), 0.9 * static_cast<double>(work_nominal))
        << soil.id;
  }
}

TEST(LevelStart, AValueTheModelRefusesLeavesItsParameterOut) {
  // phi 58 deg with cv 0.1: the law's value at the score +1 (63.8 deg) is
  // beyond the 60 deg the terrain allows (MODEL.md T8).
  TerrainParams terrain = testing::KrcCgsDry0605();
  terrain.friction_angle_rad = 58.0 * testing::kDeg;
  const VehicleModel model(FedAlpha(), terrain);
  const VehicleState nominal = SolveGoNoGoLevel(model).at_limit;
  ParameterUncertainty phi;
  phi.parameter = "phi_deg";
  phi.distribution = Distribution::kNormal;
  phi.cv = 0.1;
  const UnitSampler sampler(terrain, 20.0, {phi});
  ASSERT_EQ(sampler.TerrainSpreads().size(), 1u);
  EXPECT_GT(sampler.TerrainSpreads()[0].above, 60.0);
  const LevelStart start(FedAlpha(), {}, terrain, nominal, kGoNoGoSlip, sampler.TerrainSpreads());
  EXPECT_EQ(start.parameters(), 0u);
  VehicleState predicted;
  TerrainParams drawn = terrain;
  SetTerrainFieldValue(&drawn, "phi_deg", 55.0);
  start.Predict(drawn, &predicted);
  EXPECT_EQ(predicted.drawbar_N, nominal.drawbar_N);
}

TEST(LevelStart, ANominalStateThatIsNotMobileIsKeptAsItIs) {
  VehicleState stuck;
  stuck.status = VehicleStatus::kImmobilisedHub;
  const TerrainParams terrain = testing::KrcCgsDry0605();
  const UnitSampler sampler(terrain, 20.0, Uncertainties());
  const LevelStart start(FedAlpha(), {}, terrain, stuck, kGoNoGoSlip, sampler.TerrainSpreads());
  EXPECT_EQ(start.parameters(), 0u);
  VehicleState predicted;
  start.Predict(terrain, &predicted);
  EXPECT_EQ(predicted.status, VehicleStatus::kImmobilisedHub);  // SolveGoNoGoLevel then starts cold
}

}  // namespace
}  // namespace terramob
