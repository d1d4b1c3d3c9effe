// The equilibrium gradeability with the slope as V3's unknown
// (products/zero_drawbar_grade.hpp; MODEL.md V3, "Gradeability with the
// slope as the unknown").

#include "products/zero_drawbar_grade.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "support/bundled_data.hpp"
#include "terramob/io/vehicle_reader.hpp"
#include "terramob/products/go_nogo.hpp"

namespace terramob {
namespace {

const VehicleParams& FedAlpha() { return testing::BundledFedAlpha(); }

// D(alpha) at the limit: the full V3 solve on the slope (gradeability.hpp).
double D(const VehicleModel& model, double slip, double alpha) {
  return SolveWithoutHitchLiftOff(model, slip, alpha).DrawbarCoeff();
}

// The root of D by bisection to 1e-12 rad, independent of both searches.
double RootOfD(const VehicleModel& model, double slip, double lo, double hi) {
  double d_lo = D(model, slip, lo);
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    const double d_mid = D(model, slip, mid);
    if ((d_mid >= 0.0) == (d_lo >= 0.0)) {
      lo = mid;
      d_lo = d_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

class ZeroDrawbarGrade : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

// On every KRC soil at the 20 % and 90 % limits it decides, its slope holds
// D within the search's tolerance, and it is the root of D found by
// bisection within the angle that tolerance allows (|dD/dalpha| is about 1
// per rad: 2e-5 rad for 1e-5 in D).
TEST_P(ZeroDrawbarGrade, FindsTheRootOfDOnTheKrcSoils) {
  const auto& [id, limit] = GetParam();
  const VehicleModel model(FedAlpha(), testing::BundledTerrainDb().Find(id));
  const GradeabilityOptions options;
  const SlopeHoldLevel level = SolveGoNoGoLevel(model, limit);
  ASSERT_EQ(level.slips.size(), 1u) << "the limit alone is searched on this soil";
  double alpha = 0.0;
  int solves = 0;
  ASSERT_TRUE(SolveGradeAtZeroDrawbar(model, level, options, &alpha, &solves));
  EXPECT_GE(solves, 1);
  EXPECT_LE(solves, 4);  // 3 on each of these
  EXPECT_LE(std::fabs(D(model, limit, alpha)), options.drawbar_tolerance);
  const double guess = std::atan(level.at_limit.DrawbarCoeff());
  const double root = RootOfD(model, limit, 0.5 * guess, std::min(1.5 * guess, 1.4));
  EXPECT_NEAR(alpha, root, 2.0 * options.drawbar_tolerance);
  // ComputeGradeability reports that slope (b) as the traction limit.
  const GradeabilityResult g = ComputeGradeability(model, level, options);
  EXPECT_EQ(g.status, VehicleStatus::kOk);
  EXPECT_EQ(g.reason, "traction");
  EXPECT_DOUBLE_EQ(g.grade_equilibrium_deg, alpha * 180.0 / M_PI);
}

INSTANTIATE_TEST_SUITE_P(
    KrcSoils, ZeroDrawbarGrade,
    ::testing::Combine(::testing::Values("krc_fgs_dry_2018_06_05", "krc_fgs_wet_2018_06_05",
                                         "krc_cgs_dry_2018_06_05", "krc_2ns_sand_2018_06_01",
                                         "krc_fgs_dry_2018_06_29", "krc_fgs_wet_2018_06_29",
                                         "krc_cgs_dry_2018_06_29"),
                       ::testing::Values(0.2, 0.9)));

// The compliant axle loads of three or more axles (V1) and a towed axle:
// the same root, within the tolerance, at every limit.
TEST(ZeroDrawbarGradeMultiAxle, HoldsDWithinTheToleranceAtItsSlope) {
  const std::string data = std::string(TERRAMOB_SOURCE_DIR) + "/tests/data/";
  for (const char* name : {"three_axle", "four_axle", "six_axle", "towed_axle"}) {
    const VehicleParams vehicle = ReadVehicleFile(data + name + ".ini");
    for (const char* id : {"krc_cgs_dry_2018_06_05", "krc_2ns_sand_2018_06_01"}) {
      const VehicleModel model(vehicle, testing::BundledTerrainDb().Find(id));
      for (double limit : {0.3, 0.9}) {
        SCOPED_TRACE(std::string(name) + " on " + id + " at " + std::to_string(limit));
        const SlopeHoldLevel level = SolveGoNoGoLevel(model, limit);
        double alpha = 0.0;
        int solves = 0;
        ASSERT_TRUE(SolveGradeAtZeroDrawbar(model, level, {}, &alpha, &solves));
        EXPECT_LE(std::fabs(D(model, limit, alpha)), GradeabilityOptions{}.drawbar_tolerance);
      }
    }
  }
}

SlopeHoldLevel CgsDryLevel(const VehicleModel& model) { return SolveGoNoGoLevel(model, 0.9); }

const VehicleModel& CgsDry() {
  static const VehicleModel model(FedAlpha(),
                                  testing::BundledTerrainDb().Find("krc_cgs_dry_2018_06_05"));
  return model;
}

// Where it cannot decide it says so, spends nothing, and leaves the
// bracketed search to decide.
TEST(ZeroDrawbarGradeDeclines, WhenMoreThanTheLimitIsSearched) {
  SlopeHoldLevel level = CgsDryLevel(CgsDry());
  level.slips = {0.7, 0.8, 0.9};
  level.level = {level.at_limit, level.at_limit, level.at_limit};
  double alpha = -1.0;
  int solves = 0;
  EXPECT_FALSE(SolveGradeAtZeroDrawbar(CgsDry(), level, {}, &alpha, &solves));
  EXPECT_EQ(solves, 0);
  EXPECT_EQ(alpha, -1.0);
}

TEST(ZeroDrawbarGradeDeclines, WhenTheLimitStateIsNotMobileOrHasNoResidualSlope) {
  for (int k = 0; k < 2; ++k) {
    SlopeHoldLevel level = CgsDryLevel(CgsDry());
    if (k == 0) level.at_limit.status = VehicleStatus::kImmobilisedHub;
    if (k == 1) level.at_limit.residual_slope = 0.0;  // the lift-off replacement has none
    double alpha = 0.0;
    int solves = 0;
    EXPECT_FALSE(SolveGradeAtZeroDrawbar(CgsDry(), level, {}, &alpha, &solves)) << k;
    EXPECT_EQ(solves, 0) << k;
  }
}

// A slope bound below the root: the bracketed search reports it.
TEST(ZeroDrawbarGradeDeclines, AtTheSlopeBound) {
  const SlopeHoldLevel level = CgsDryLevel(CgsDry());
  GradeabilityOptions options;
  options.max_slope_deg = 0.5 * std::atan(level.at_limit.DrawbarCoeff()) * 180.0 / M_PI;
  double alpha = 0.0;
  int solves = 0;
  EXPECT_FALSE(SolveGradeAtZeroDrawbar(CgsDry(), level, options, &alpha, &solves));
  const GradeabilityResult g = ComputeGradeability(CgsDry(), level, options);
  EXPECT_EQ(g.reason, "slope-bound");
  EXPECT_DOUBLE_EQ(g.grade_equilibrium_deg, options.max_slope_deg);
}

}  // namespace
}  // namespace terramob
