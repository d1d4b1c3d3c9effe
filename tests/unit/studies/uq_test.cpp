// Monte Carlo Go probability (FORMATS.md P3, P4): sampling laws and truncation,
// reproducibility independent of threads, the deterministic limit cv = 0,
// a probability with a closed form, the uncertainty file and the uq command.

#include "terramob/studies/uq.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/number_format.hpp"
#include "io/csv_text.hpp"
#include "support/bad_file.hpp"
#include "support/fixtures.hpp"
#include "support/run_cli.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/uncertainty_reader.hpp"
#include "terramob/io/uq_run.hpp"
#include "terramob/io/uq_writer.hpp"
#include "terramob/io/vehicle_reader.hpp"
#include "terramob/model/terrain_columns.hpp"
#include "terramob/products/go_nogo.hpp"
#include "terramob/products/gradeability.hpp"
#include "terramob/products/speed_made_good.hpp"
#include "terramob/studies/marginal.hpp"
#include "terramob/vehicle/vehicle_solver.hpp"

namespace terramob {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::ReadWholeFile;
using testing::RunCli;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

const std::string kSource = TERRAMOB_SOURCE_DIR;
const std::string kData = kSource + "/tests/data/";

// Monte Carlo estimates are checked to this many standard errors: a false
// failure has probability < 1e-4 per check.
constexpr double kStandardErrors = 4.0;

double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

ParameterUncertainty Uncertain(const std::string& parameter, Distribution distribution, double cv) {
  ParameterUncertainty u;
  u.parameter = parameter;
  u.distribution = distribution;
  u.cv = cv;
  return u;
}

std::string Rows(const std::vector<UqResult>& results) {
  std::string text;
  for (const UqResult& r : results) text += FormatUqRow(r);
  return text;
}

TEST(StandardNormal, HasMeanZeroAndVarianceOne) {
  std::mt19937_64 engine(1);
  constexpr int kDraws = 100000;
  double sum = 0.0, sum2 = 0.0;
  int below_one = 0;
  for (int k = 0; k < kDraws; ++k) {
    const double z = StandardNormal(engine);
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
    below_one += z < 1.0;
  }
  const double mean = sum / kDraws;
  EXPECT_NEAR(mean, 0.0, kStandardErrors / std::sqrt(kDraws));
  EXPECT_NEAR(sum2 / kDraws - mean * mean, 1.0, kStandardErrors * std::sqrt(2.0 / kDraws));
  const double p = Phi(1.0);
  EXPECT_NEAR(below_one / static_cast<double>(kDraws), p,
              kStandardErrors * std::sqrt(p * (1 - p) / kDraws));
}

TEST(SampleBlockEngine, OneStreamPerSeedUnitAndBlock) {
  std::mt19937_64 a = SampleBlockEngine(7, 3, 2), b = SampleBlockEngine(7, 3, 2);
  EXPECT_EQ(a(), b());
  const std::uint64_t first = SampleBlockEngine(7, 3, 2)();
  EXPECT_NE(first, SampleBlockEngine(8, 3, 2)());
  EXPECT_NE(first, SampleBlockEngine(7, 4, 2)());
  EXPECT_NE(first, SampleBlockEngine(7, 3, 3)());
  EXPECT_NE(SampleBlockEngine(0, 1, 0)(), SampleBlockEngine(0, 0, 1)());  // halves kept apart
}

TEST(SampleQuantile, Type7InterpolatesTheOrderStatistics) {
  const std::vector<double> x = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(*SampleQuantile(x, 0.1), 1.3);  // h = 0.3
  EXPECT_DOUBLE_EQ(*SampleQuantile(x, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(*SampleQuantile(x, 0.9), 3.7);
  EXPECT_EQ(*SampleQuantile(x, 0.0), 1.0);
  EXPECT_EQ(*SampleQuantile(x, 1.0), 4.0);
  EXPECT_EQ(*SampleQuantile({5.0}, 0.9), 5.0);
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> with_immobile = {-inf, -inf, 1, 2, 3};
  EXPECT_FALSE(SampleQuantile(with_immobile, 0.1).has_value());
  EXPECT_FALSE(SampleQuantile(with_immobile, 0.3).has_value());  // between -inf and 1
  EXPECT_EQ(*SampleQuantile(with_immobile, 0.5), 1.0);
}

TEST(UnitSampler, ZeroCvDrawsTheUnitsOwnValues) {
  const TerrainParams cgs = testing::KrcCgsDry0605();
  const UnitSampler sampler(cgs, 12.5,
                            {Uncertain("phi_deg", Distribution::kNormal, 0.0),
                             Uncertain("kphi_kN_per_m^(n+2)", Distribution::kLognormal, 0.0),
                             Uncertain("slope_pct", Distribution::kNormal, 0.0)});
  EXPECT_TRUE(sampler.terrain_varies());
  std::mt19937_64 engine(1);
  TerrainParams drawn;
  double slope = 0.0;
  std::string why;
  ASSERT_TRUE(sampler.Draw(engine, &drawn, &slope, &why));
  EXPECT_EQ(slope, 12.5);
  // v0 goes through file units and back: exact up to one rounding each way.
  EXPECT_NEAR(*drawn.friction_angle_rad, *cgs.friction_angle_rad, 1e-15);
  EXPECT_NEAR(*drawn.kphi, *cgs.kphi, 1e-9);
}

TEST(UnitSampler, AParameterTheUnitDoesNotGiveIsAnErrorOrWhenSaidSoNotDrawn) {
  std::vector<ParameterUncertainty> unused = {
      Uncertain("n", Distribution::kNormal, 0.2),
      Uncertain("k0_kN_per_m^3", Distribution::kLognormal, 0.2)};
  EXPECT_THROW(UnitSampler(testing::KrcAsphalt(), 10.0, unused), InputError);
  for (ParameterUncertainty& u : unused) u.skip_when_unused = true;
  const UnitSampler sampler(testing::KrcAsphalt(), 10.0, unused);
  EXPECT_FALSE(sampler.terrain_varies());
  std::mt19937_64 engine(1);
  TerrainParams drawn;
  double slope = 0.0;
  std::string why;
  ASSERT_TRUE(sampler.Draw(engine, &drawn, &slope, &why));
  EXPECT_EQ(drawn.n, 0.0);
  EXPECT_FALSE(drawn.k0.has_value());
}

// Spearman's rank correlation of paired samples without ties.
double SpearmanRank(const std::vector<double>& x, const std::vector<double>& y) {
  const auto ranks = [](const std::vector<double>& v) {
    std::vector<std::size_t> order(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    std::vector<double> rank(v.size());
    for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<double>(k);
    return rank;
  };
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double n = static_cast<double>(x.size()), mean = (n - 1.0) / 2.0;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += (rx[k] - mean) * (ry[k] - mean);
    sxx += (rx[k] - mean) * (rx[k] - mean);
  }
  return sxy / sxx;
}

// The rank correlation of a Gaussian copula's sample is within 3 standard
// errors of its target: atanh(rho_s) of n pairs has the standard error
// sqrt(1.06 / (n - 3)) (Fieller, Hartley and Pearson 1957, "Tests for rank
// correlation coefficients. I", Biometrika 44).
TEST(UnitSampler, ARankCorrelationIsReproducedWithinItsSamplingError) {
  const TerrainParams cgs = testing::KrcCgsDry0605();
  constexpr std::size_t kDraws = 4096;
  for (double target : {0.6, -0.8, 0.3}) {
    ParameterUncertainty phi = Uncertain("phi_deg", Distribution::kNormal, 0.05);
    ParameterUncertainty k = Uncertain("K_cm", Distribution::kLognormal, 0.3);
    ParameterUncertainty slope = Uncertain("slope_pct", Distribution::kTriangular, 0.0);
    slope.min = 2.0;
    slope.max = 20.0;
    slope.mode = 5.0;
    const double r = PearsonOfGaussianSpearman(target);
    phi.correlation = {1.0, r, 0.0};
    k.correlation = {r, 1.0, 0.0};
    slope.correlation = {0.0, 0.0, 1.0};
    const UnitSampler sampler(cgs, 10.0, {phi, k, slope});
    std::mt19937_64 engine(17);
    std::vector<double> phis, ks, slopes;
    TerrainParams drawn;
    double s = 0.0;
    std::string why;
    int rejected = 0, rejected_total = 0;
    for (std::size_t n = 0; n < kDraws; ++n) {
      ASSERT_TRUE(sampler.Draw(engine, &drawn, &s, &why, &rejected));
      rejected_total += rejected;
      phis.push_back(*GetTerrainField(drawn, "phi_deg"));
      ks.push_back(*GetTerrainField(drawn, "K_cm"));
      slopes.push_back(s);
    }
    EXPECT_EQ(rejected_total, 0);  // nothing truncated: the copula's sample as drawn
    const double se = std::sqrt(1.06 / (kDraws - 3.0));
    EXPECT_NEAR(std::atanh(SpearmanRank(phis, ks)), std::atanh(target), 3.0 * se) << target;
    EXPECT_NEAR(std::atanh(SpearmanRank(phis, slopes)), 0.0, 3.0 * se) << target;
    EXPECT_NEAR(std::atanh(SpearmanRank(ks, slopes)), 0.0, 3.0 * se) << target;
    EXPECT_GE(*std::min_element(slopes.begin(), slopes.end()), 2.0);
    EXPECT_LE(*std::max_element(slopes.begin(), slopes.end()), 20.0);
  }
}

TEST(UnitSampler, TheAbsoluteAndRelativeFormsDrawTheSameValues) {
  const TerrainParams cgs = testing::KrcCgsDry0605();
  const double phi0 = *GetTerrainField(cgs, "phi_deg"), k0 = *GetTerrainField(cgs, "K_cm");
  ParameterUncertainty phi_rel = Uncertain("phi_deg", Distribution::kNormal, 0.1);
  ParameterUncertainty k_rel = Uncertain("K_cm", Distribution::kLognormal, 0.2);
  ParameterUncertainty slope_rel = Uncertain("slope_pct", Distribution::kUniform, 0.0);
  slope_rel.pm_pct = 50.0;
  ParameterUncertainty phi_abs = Uncertain("phi_deg", Distribution::kNormal, 0.0);
  phi_abs.mean = phi0;
  phi_abs.sd = 0.1 * phi0;
  ParameterUncertainty k_abs = Uncertain("K_cm", Distribution::kLognormal, 0.0);
  k_abs.mean = k0;
  k_abs.sd = 0.2 * k0;
  ParameterUncertainty slope_abs = Uncertain("slope_pct", Distribution::kUniform, 0.0);
  slope_abs.min = 5.0;
  slope_abs.max = 15.0;
  const UnitSampler relative(cgs, 10.0, {phi_rel, k_rel, slope_rel});
  const UnitSampler absolute(cgs, 10.0, {phi_abs, k_abs, slope_abs});
  std::mt19937_64 a(3), b(3);
  TerrainParams ta, tb;
  double sa = 0.0, sb = 0.0;
  std::string why;
  for (int n = 0; n < 500; ++n) {
    ASSERT_TRUE(relative.Draw(a, &ta, &sa, &why));
    ASSERT_TRUE(absolute.Draw(b, &tb, &sb, &why));
    EXPECT_NEAR(*GetTerrainField(ta, "phi_deg"), *GetTerrainField(tb, "phi_deg"), 1e-12 * phi0);
    EXPECT_NEAR(*GetTerrainField(ta, "K_cm"), *GetTerrainField(tb, "K_cm"), 1e-12 * k0);
    EXPECT_NEAR(sa, sb, 1e-12 * 10.0);
  }
}

TEST(UnitSampler, ARelativeRangeAboutZeroOrAModeOutsideItsRangeNamesTheUnit) {
  ParameterUncertainty slope = Uncertain("slope_pct", Distribution::kUniform, 0.0);
  slope.pm_pct = 20.0;
  EXPECT_THAT(
      [&] { CheckUncertaintiesApply("unit 'flat'", testing::KrcCgsDry0605(), 0.0, {slope}); },
      ThrowsMessage<InputError>(
          AllOf(HasSubstr("unit 'flat'"), HasSubstr("pm_pct 20"), HasSubstr("is 0"))));
  ParameterUncertainty tri = Uncertain("slope_pct", Distribution::kTriangular, 0.0);
  tri.min = 0.0;
  tri.max = 5.0;  // mode: the unit's slope 10
  EXPECT_THAT(
      [&] { CheckUncertaintiesApply("unit 'steep'", testing::KrcCgsDry0605(), 10.0, {tri}); },
      ThrowsMessage<InputError>(AllOf(HasSubstr("unit 'steep'"), HasSubstr("'mode' = '10'"))));
  // An absolute spread about a zero slope is what the relative one could not say.
  ParameterUncertainty sd = Uncertain("slope_pct", Distribution::kNormal, 0.0);
  sd.sd = 2.0;
  EXPECT_NO_THROW(CheckUncertaintiesApply("unit 'flat'", testing::KrcCgsDry0605(), 0.0, {sd}));
}

TEST(UnitSampler, LognormalKeepsTheMeanAndTheCv) {
  const TerrainParams cgs = testing::KrcCgsDry0605();
  constexpr double kCv = 0.3;
  const UnitSampler sampler(cgs, 0.0, {Uncertain("K_cm", Distribution::kLognormal, kCv)});
  std::mt19937_64 engine(5);
  constexpr int kDraws = 40000;
  double sum = 0.0, sum2 = 0.0;
  TerrainParams drawn;
  double slope = 0.0;
  std::string why;
  for (int k = 0; k < kDraws; ++k) {
    ASSERT_TRUE(sampler.Draw(engine, &drawn, &slope, &why));
    const double v = *GetTerrainField(drawn, "K_cm");
    ASSERT_GT(v, 0.0);
    sum += v;
    sum2 += v * v;
  }
  const double v0 = 2.03, mean = sum / kDraws, sd = std::sqrt(sum2 / kDraws - mean * mean);
  EXPECT_NEAR(mean, v0, kStandardErrors * kCv * v0 / std::sqrt(kDraws));
  EXPECT_NEAR(sd / mean, kCv, 0.01);  // the sd of a lognormal's sd estimate is ~2 % of it here
}

TEST(UnitSampler, TruncatesToThePhysicalRangeByResampling) {
  // phi 50 deg with sd 15 deg: 25 % of the normal lies beyond the 60 deg bound.
  TerrainParams t = testing::KrcCgsDry0605();
  t.friction_angle_rad = 50.0 * testing::kDeg;
  const UnitSampler sampler(t, 0.0, {Uncertain("phi_deg", Distribution::kNormal, 0.3)});
  std::mt19937_64 engine(9);
  constexpr int kDraws = 20000;
  int below_mean = 0;
  TerrainParams drawn;
  double slope = 0.0;
  std::string why;
  for (int k = 0; k < kDraws; ++k) {
    ASSERT_TRUE(sampler.Draw(engine, &drawn, &slope, &why));
    const double phi = *GetTerrainField(drawn, "phi_deg");
    ASSERT_GE(phi, 0.0);
    ASSERT_LT(phi, 60.0);
    below_mean += phi < 50.0;
  }
  // Truncated normal on [0, 60): P(phi < 50) = (Phi(0) - Phi(-50/15)) / (Phi(10/15) - Phi(-50/15)).
  const double p = (0.5 - Phi(-50.0 / 15.0)) / (Phi(10.0 / 15.0) - Phi(-50.0 / 15.0));
  EXPECT_NEAR(below_mean / static_cast<double>(kDraws), p,
              kStandardErrors * std::sqrt(p * (1 - p) / kDraws));
  EXPECT_GT(p, 0.6);  // a clamp would have given 0.5 here and piled 25 % on 60 deg
}

TEST(UnitSampler, GivesUpWhenAlmostNoDrawIsValid) {
  // Values at the edge of their ranges with huge normal spreads: a draw is
  // valid with probability ~0.04 (phi) x 0.04 (phi_r) x 0.08 (slope) ~ 1e-4,
  // so 1000 draws in a row fail with probability ~0.9 per sample.
  TerrainParams t = testing::KrcCgsDry0605();
  t.friction_angle_rad = 59.9 * testing::kDeg;
  t.rubber_friction_angle_rad = 59.9 * testing::kDeg;
  const UnitSampler sampler(t, 999.0,
                            {Uncertain("phi_deg", Distribution::kNormal, kMaxCv),
                             Uncertain("phi_r_deg", Distribution::kNormal, kMaxCv),
                             Uncertain("slope_pct", Distribution::kNormal, kMaxCv)});
  std::mt19937_64 engine(2);
  TerrainParams drawn;
  double slope = 0.0;
  std::string why;
  int failures = 0;
  for (int k = 0; k < 10; ++k) failures += !sampler.Draw(engine, &drawn, &slope, &why);
  EXPECT_GT(failures, 0);
  EXPECT_THAT(why, HasSubstr("1000 draws in a row outside the physical range"));
}

ParameterUncertainty Spread(const std::string& parameter, double cv, bool skip = false) {
  ParameterUncertainty u;
  u.parameter = parameter;
  u.distribution = Distribution::kLognormal;
  u.cv = cv;
  u.skip_when_unused = skip;
  u.file = "u.csv";
  u.line = 2;
  return u;
}

TEST(FitUncertainty, AParameterTheTerrainDoesNotUseSaysWhatToUse) {
  std::string why;
  const TerrainParams keq = testing::KrcFgsDry0605();  // keq-form (MODEL.md T1')
  const TerrainParams bekker = testing::KrcCgsDry0605();
  const TerrainParams asphalt = testing::KrcAsphalt();
  EXPECT_EQ(FitUncertainty(keq, 10.0, Spread("kphi_kN_per_m^(n+2)", 0.3), &why),
            UncertaintyFit::kUnused);
  EXPECT_THAT(why, AllOf(HasSubstr("is keq-form"), HasSubstr("use keq_kN_per_m^(n+2)")));
  EXPECT_EQ(FitUncertainty(keq, 10.0, Spread("kc_kN_per_m^(n+1)", 0.3), &why),
            UncertaintyFit::kUnused);
  EXPECT_EQ(FitUncertainty(keq, 10.0, Spread("keq_kN_per_m^(n+2)", 0.3), &why),
            UncertaintyFit::kApplies);
  EXPECT_EQ(why, "");
  EXPECT_EQ(FitUncertainty(bekker, 10.0, Spread("keq_kN_per_m^(n+2)", 0.3), &why),
            UncertaintyFit::kUnused);
  EXPECT_THAT(why, HasSubstr("use kc_kN_per_m^(n+1) and kphi_kN_per_m^(n+2)"));
  EXPECT_EQ(FitUncertainty(bekker, 10.0, Spread("mu", 0.1), &why), UncertaintyFit::kUnused);
  EXPECT_EQ(FitUncertainty(bekker, 10.0, Spread("i0", 0.1), &why), UncertaintyFit::kUnused);
  EXPECT_THAT(why, HasSubstr("not a hard surface"));
  EXPECT_EQ(FitUncertainty(bekker, 10.0, Spread("rci_kPa", 0.1), &why), UncertaintyFit::kUnused);
  EXPECT_EQ(FitUncertainty(asphalt, 10.0, Spread("phi_deg", 0.1), &why), UncertaintyFit::kUnused);
  EXPECT_EQ(FitUncertainty(asphalt, 10.0, Spread("n1", 0.1), &why), UncertaintyFit::kUnused);
  EXPECT_EQ(FitUncertainty(asphalt, 10.0, Spread("mu", 0.1), &why), UncertaintyFit::kApplies);
  EXPECT_EQ(FitUncertainty(asphalt, 10.0, Spread("i0", 0.1), &why), UncertaintyFit::kApplies);
  const TerrainParams cone = testing::FineConeIndexTerrain(250.0);
  EXPECT_EQ(FitUncertainty(cone, 10.0, Spread("phi_deg", 0.1), &why), UncertaintyFit::kUnused);
  EXPECT_THAT(why, HasSubstr("cone-index terrain"));
  EXPECT_EQ(FitUncertainty(cone, 10.0, Spread("rci_kPa", 0.1), &why), UncertaintyFit::kApplies);
}

TEST(FitUncertainty, ARelativeSpreadAboutZeroIsAProblemANoneSpreadIsNot) {
  std::string why;
  TerrainParams sand = testing::KrcCgsDry0605();
  sand.cohesion_Pa = 0.0;
  EXPECT_EQ(FitUncertainty(sand, 0.0, Spread("slope_pct", 0.2), &why), UncertaintyFit::kZeroValue);
  EXPECT_THAT(why, HasSubstr("the unit's slope_pct is 0"));
  EXPECT_EQ(FitUncertainty(sand, 0.0, Spread("slope_pct", 0.0), &why), UncertaintyFit::kApplies);
  EXPECT_EQ(FitUncertainty(sand, 5.0, Spread("slope_pct", 0.2), &why), UncertaintyFit::kApplies);
  EXPECT_EQ(FitUncertainty(sand, 5.0, Spread("c_kPa", 0.2), &why), UncertaintyFit::kZeroValue);
  // Zero is an error even with when_unused = skip: the parameter is used.
  EXPECT_THROW(CheckUncertaintiesApply("unit 'x'", sand, 5.0, {Spread("c_kPa", 0.2, true)}),
               InputError);
}

TEST(CheckUncertaintiesApply, NamesTheUnitTheParameterAndWhyOrNotesASkip) {
  const TerrainParams keq = testing::KrcFgsDry0605();
  EXPECT_THAT(
      [&] {
        CheckUncertaintiesApply("units.csv:3: unit 'steep'", keq, 10.0,
                                {Spread("kphi_kN_per_m^(n+2)", 0.3)});
      },
      ThrowsMessage<InputError>(
          AllOf(StartsWith("units.csv:3: unit 'steep': u.csv:2: field 'parameter' = "
                           "'kphi_kN_per_m^(n+2)': expected a parameter the unit's terrain uses"),
                HasSubstr("use keq_kN_per_m^(n+2)"))));
  const std::vector<std::string> notes = CheckUncertaintiesApply(
      "unit 'steep'", keq, 10.0,
      {Spread("kphi_kN_per_m^(n+2)", 0.3, true), Spread("keq_kN_per_m^(n+2)", 0.3)});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_THAT(notes[0], StartsWith("u.csv:2: parameter 'kphi_kN_per_m^(n+2)' (when_unused = "
                                   "skip) not drawn: terrain '"));
  // The sampler refuses what would be lost, and skips only what is declared.
  EXPECT_THROW(UnitSampler(keq, 10.0, {Spread("kphi_kN_per_m^(n+2)", 0.3)}), InputError);
  EXPECT_FALSE(UnitSampler(keq, 10.0, {Spread("kphi_kN_per_m^(n+2)", 0.3, true)}).terrain_varies());
  EXPECT_TRUE(UnitSampler(keq, 10.0, {Spread("keq_kN_per_m^(n+2)", 0.3)}).terrain_varies());
}

// The terrain a kept sample drew: the unit's with the drawn values set.
TerrainParams DrawnTerrain(const TerrainParams& unit,
                           const std::vector<ParameterUncertainty>& uncertainties,
                           const UqSample& sample) {
  TerrainParams terrain = unit;
  for (std::size_t k = 0; k < uncertainties.size(); ++k) {
    if (sample.values[k] && uncertainties[k].parameter != "slope_pct") {
      SetTerrainFieldValue(&terrain, uncertainties[k].parameter, *sample.values[k]);
    }
  }
  return terrain;
}

class UqFixture : public ::testing::Test {
 protected:
  // The units' results with every sample kept (UqOptions::keep_samples).
  std::vector<UqResult> WithSamples(const std::vector<UqUnit>& units,
                                    const std::vector<ParameterUncertainty>& uncertainties,
                                    std::uint64_t samples, std::uint64_t seed) const {
    UqOptions options;
    options.samples = samples;
    options.seed = seed;
    options.keep_samples = true;
    return EvaluateUnitsUncertainty(vehicle_, {}, units, 0, uncertainties, options);
  }

  VehicleParams vehicle_ = ReadVehicleFile(kSource + "/vehicles/fed_alpha.ini");
};

TEST_F(UqFixture, SameSeedSameResultsWhateverTheThreads) {
  const std::vector<UqUnit> units = {{"a", testing::KrcCgsDry0605(), 36.0},
                                     {"b", testing::KrcAsphalt(), 85.0},
                                     {"c", testing::KrcFgsDry0605(), 20.0}};
  const auto uncertainties = ReadUncertaintyFile(kData + "uncertainty_cgs.csv");
  UqOptions options;
  options.samples = 600;  // three blocks, the last one partial
  options.seed = 17;
  std::string reference;
  for (const int threads : {1, 2, 3}) {
    options.threads = threads;
    const std::string rows =
        Rows(EvaluateUnitsUncertainty(vehicle_, {}, units, 0, uncertainties, options));
    if (reference.empty()) reference = rows;
    EXPECT_EQ(rows, reference) << threads << " threads";
  }
  options.seed = 18;
  EXPECT_NE(Rows(EvaluateUnitsUncertainty(vehicle_, {}, units, 0, uncertainties, options)),
            reference);
  // A unit's streams depend on its index, not on its neighbours.
  options.seed = 17;
  const auto alone = EvaluateUnitsUncertainty(vehicle_, {}, {units[1]}, 1, uncertainties, options);
  EXPECT_THAT(reference, HasSubstr(FormatUqRow(alone[0])));
}

// MODEL.md T5, W2b, W6: the soft-soil options together through uq (slip
// sinkage n1 = 0.5, the Wong-Reece distribution, bulldozing) on three KRC
// soils and slopes: every unit a status, its probabilities in [0, 1] and its
// quantiles finite and ordered.
TEST_F(UqFixture, TheSoftSoilOptionsTogetherGiveStatusesAndFiniteResults) {
  std::vector<UqUnit> units;
  for (TerrainParams terrain :
       {testing::KrcCgsDry0605(), testing::KrcFgsDry0605(), testing::KrcFgsWet0605()}) {
    terrain.n1 = 0.5;
    terrain.unit_weight_N_per_m3 = 14.5e3;  // MODEL.md T7 class value
    for (const double slope : {5.0, 20.0}) units.push_back({terrain.id, terrain, slope});
  }
  VehicleOptions model_options;
  model_options.wheel.bulldozing = true;
  model_options.wheel.normal_stress = NormalStressDistribution::kWongReece;
  UqOptions options;
  options.samples = 48;
  options.seed = 3;
  const std::vector<UqResult> results =
      EvaluateUnitsUncertainty(vehicle_, model_options, units, 0,
                               ReadUncertaintyFile(kData + "uncertainty_cgs.csv"), options);
  ASSERT_EQ(results.size(), units.size());
  int with_probability = 0;
  for (const UqResult& r : results) {
    const std::string row = FormatUqRow(r);
    for (const auto& p : {r.p_go_rule, r.p_go_equilibrium}) {
      if (!p) continue;
      EXPECT_GE(*p, 0.0) << row;
      EXPECT_LE(*p, 1.0) << row;
    }
    with_probability += r.p_go_equilibrium.has_value();
    if (r.dp_coeff_slope_q10 && r.dp_coeff_slope_q90) {
      EXPECT_TRUE(std::isfinite(*r.dp_coeff_slope_q10) && std::isfinite(*r.dp_coeff_slope_q90))
          << row;
      EXPECT_LE(*r.dp_coeff_slope_q10, *r.dp_coeff_slope_q90) << row;
    }
  }
  EXPECT_EQ(with_probability, static_cast<int>(units.size()));
}

TEST_F(UqFixture, KphiOnAKeqFormSoilIsAnInputErrorNotAProbabilityWithoutSpread) {
  // The row: kphi uncertainty on the KRC 29 June keq-form soil gave
  // p_go with no spread, silently.
  TerrainParams keq = testing::KrcFgsDry0605();
  keq.id = "krc_cgs_dry_2018_06_29";
  UqOptions options;
  options.samples = 16;
  EXPECT_THAT(
      [&] {
        EvaluateUnitsUncertainty(vehicle_, {}, {{"steep", keq, 10.0}}, 0,
                                 {Spread("kphi_kN_per_m^(n+2)", 0.3)}, options);
      },
      ThrowsMessage<InputError>(AllOf(StartsWith("unit 'steep': u.csv:2:"),
                                      HasSubstr("kphi_kN_per_m^(n+2)"), HasSubstr("is keq-form"))));
}

TEST_F(UqFixture, ZeroUncertaintyEqualsTheDeterministicVerdict) {
  const auto zero = ReadUncertaintyFile(kData + "uncertainty_zero.csv");
  std::vector<UqUnit> units;
  for (const double slope : {0.0, 10.0, 38.0, 41.0, 60.0}) {
    units.push_back({"cgs", testing::KrcCgsDry0605(), slope});
    units.push_back({"asphalt", testing::KrcAsphalt(), 10.0 * slope / 4.0});
  }
  UqOptions options;
  options.samples = 300;
  const std::vector<UqResult> results =
      EvaluateUnitsUncertainty(vehicle_, {}, units, 0, zero, options);
  bool some_go = false, some_nogo = false;
  for (std::size_t k = 0; k < units.size(); ++k) {
    const VehicleModel model(vehicle_, units[k].terrain);
    const GoNoGoResult go = EvaluateGoNoGo(model, units[k].slope_pct);
    const UqResult& r = results[k];
    EXPECT_TRUE(r.status.ok()) << ToString(r.status);
    EXPECT_EQ(*r.p_go_rule, go.go_rule ? 1.0 : 0.0)
        << units[k].unit_id << " " << units[k].slope_pct;
    EXPECT_EQ(*r.p_go_equilibrium, go.go_equilibrium ? 1.0 : 0.0) << k;
    EXPECT_EQ(*r.dp_coeff_slope_q10, go.dp_coeff_slope_rule) << k;
    EXPECT_EQ(*r.dp_coeff_slope_q50, go.dp_coeff_slope_rule) << k;
    EXPECT_EQ(*r.dp_coeff_slope_q90, go.dp_coeff_slope_rule) << k;
    some_go = some_go || go.go_rule;
    some_nogo = some_nogo || !go.go_rule;
  }
  EXPECT_TRUE(some_go);
  EXPECT_TRUE(some_nogo);
}

TEST_F(UqFixture, HardSurfaceGoProbabilityIsPhiOfTheSlopeMargin) {
  // On a hard surface with only the slope uncertain, Go depends only on the
  // slope: by the rule GO iff s <= s_crit = 100 (DP/W)_level, by the
  // equilibrium GO iff s <= the equilibrium gradeability. With s ~ N(s0, sigma):
  // P(go) = Phi((s_crit - s0) / sigma).
  const TerrainParams asphalt = testing::KrcAsphalt();
  const VehicleModel model(vehicle_, asphalt);
  const double s_rule = 100.0 * SolveGoNoGoLevel(model).at_limit.DrawbarCoeff();
  const double s_equilibrium = ComputeGradeability(model, kGoNoGoSlip).grade_equilibrium_pct;
  ASSERT_GT(s_rule, 50.0);
  constexpr double kSlope = 80.0, kCv = 0.2, kSigma = kSlope * kCv;
  UqOptions options;
  options.samples = 20000;
  options.seed = 4;
  const std::vector<UqResult> r =
      EvaluateUnitsUncertainty(vehicle_, {}, {{"asphalt", asphalt, kSlope}}, 0,
                               {Uncertain("slope_pct", Distribution::kNormal, kCv)}, options);
  ASSERT_TRUE(r[0].status.ok()) << ToString(r[0].status);
  const double n = static_cast<double>(options.samples);
  const double p_rule = Phi((s_rule - kSlope) / kSigma);
  const double p_equilibrium = Phi((s_equilibrium - kSlope) / kSigma);
  EXPECT_NEAR(*r[0].p_go_rule, p_rule, kStandardErrors * std::sqrt(p_rule * (1 - p_rule) / n));
  EXPECT_NEAR(*r[0].p_go_equilibrium, p_equilibrium,
              kStandardErrors * std::sqrt(p_equilibrium * (1 - p_equilibrium) / n));
  // The rule's coefficient is (DP/W)_level - s/100, so its median is at s0.
  EXPECT_NEAR(*r[0].dp_coeff_slope_q50, s_rule / 100.0 - kSlope / 100.0,
              kStandardErrors * 1.25 * kSigma / 100.0 / std::sqrt(n));
}

TEST_F(UqFixture, RefusedTerrainAndImmobileSamplesAreStatuses) {
  TerrainParams no_k = testing::SandyLoam();
  no_k.shear_modulus_K_m.reset();
  TerrainParams soft = testing::SandyLoam();
  soft.n = 1.1;
  soft.kc = 0.5e3;
  soft.kphi = 20e3;
  UqOptions options;
  options.samples = 10;
  const auto r =
      EvaluateUnitsUncertainty(vehicle_, {}, {{"no_k", no_k, 0.0}, {"soft", soft, 0.0}}, 0,
                               {Uncertain("phi_deg", Distribution::kNormal, 0.05)}, options);
  EXPECT_EQ(r[0].status.failure, UqFailure::kInvalidTerrain);
  EXPECT_THAT(ToString(r[0].status), AllOf(StartsWith("invalid-terrain: "), HasSubstr("K_cm")));
  EXPECT_EQ(r[0].samples, 0u);
  EXPECT_FALSE(r[0].p_go_rule.has_value());
  EXPECT_THAT(ToString(r[1].status), StartsWith("immobilised"));
  EXPECT_THAT(ToString(r[1].status), HasSubstr(":10"));
  EXPECT_EQ(*r[1].p_go_rule, 0.0);
  EXPECT_FALSE(r[1].dp_coeff_slope_q50.has_value());
  EXPECT_THAT(FormatUqRow(r[1]), StartsWith("soft,10,0,0,,,,immobilised"));
}

// --- Speed per sample (docs/MODEL.md S7) ---------------------------------

UqOptions WithSpeed(std::uint64_t samples, std::vector<double> confidences = {0.1, 0.5, 0.9}) {
  UqOptions options;
  options.samples = samples;
  options.speed = true;
  options.confidences = std::move(confidences);
  return options;
}

// The speed row is the row without the speed (its line end dropped) and
// more columns.
// The first eight fields of the speed row (the columns before the speed
// columns) are those of the row without the speed.
::testing::AssertionResult Extends(std::string speed_row, std::string plain_row) {
  for (std::string* row : {&speed_row, &plain_row}) {
    if (!row->empty() && row->back() == '\n') row->pop_back();
  }
  const std::vector<std::string> a = SplitCsvLine(speed_row, "speed", 1);
  const std::vector<std::string> b = SplitCsvLine(plain_row, "plain", 1);
  if (a.size() > 8 && b.size() > 8 && std::equal(b.begin(), b.begin() + 8, a.begin())) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "'" << speed_row << "' does not begin as '" << plain_row << "'";
}

TEST(ConfidenceRank, IsCeilOfCTimesMReadAsTheDecimalMeant) {
  EXPECT_EQ(ConfidenceRank(0.3, 10), 3u);  // 0.3 * 10 = 3.0000000000000004 in binary
  EXPECT_EQ(ConfidenceRank(0.25, 10), 3u);
  EXPECT_EQ(ConfidenceRank(0.1, 1), 1u);
  EXPECT_EQ(ConfidenceRank(0.001, 10), 1u);
  EXPECT_EQ(ConfidenceRank(1.0, 300), 300u);
  EXPECT_EQ(ConfidenceRank(0.9, 300), 270u);
  EXPECT_EQ(ConfidenceRank(0.3, 100000000), 30000000u);
  EXPECT_EQ(ConfidenceRank(0.7, 100000000), 70000000u);
  EXPECT_EQ(ConfidenceName(0.1), "10");
  EXPECT_EQ(ConfidenceName(0.5), "50");
  EXPECT_EQ(ConfidenceName(0.07), "7");
  EXPECT_EQ(ConfidenceName(0.975), "97.5");
  EXPECT_EQ(ConfidenceName(1.0), "100");
}

TEST_F(UqFixture, WithZeroUncertaintyEveryConfidenceSpeedIsTheDeterministicSpeed) {
  const auto zero = ReadUncertaintyFile(kData + "uncertainty_zero.csv");
  const SpeedVehicle speed(vehicle_);
  std::vector<UqUnit> units;
  for (const double slope : {0.0, 10.0, 25.0, 38.0, 60.0}) {
    units.push_back({"cgs", testing::KrcCgsDry0605(), slope});
    units.push_back({"asphalt", testing::KrcAsphalt(), 2.0 * slope});
  }
  units.push_back({"limited", testing::KrcAsphalt(), 5.0, std::nullopt, 30.0 / 3.6});
  UqOptions options = WithSpeed(40, {0.1, 0.5, 0.9, 1.0});
  options.cutoff_m_per_s = 8.0 / 3.6;
  const std::vector<UqResult> results =
      EvaluateUnitsUncertainty(vehicle_, {}, units, 0, zero, options);
  bool some_moving = false, some_nogo = false, some_below_cutoff = false;
  for (std::size_t k = 0; k < units.size(); ++k) {
    const VehicleModel model(vehicle_, units[k].terrain);
    const SlopeHoldLevel level = SolveGoNoGoLevel(model);
    VehicleState slope;
    EvaluateGoNoGo(model, level, units[k].slope_pct, &slope);
    SpeedOptions speed_options;
    speed_options.cutoff_m_per_s = options.cutoff_m_per_s;
    const UnitSpeedLimits limits = speed.Limits(std::nullopt, units[k].speed_limit_m_per_s);
    // Exactly the unit's speed with its Go/NoGo state shared, and within the
    // search tolerance of the speed on its own (the `speed` command's).
    const SpeedResult shared =
        ComputeSpeedMadeGood(model, speed, units[k].slope_pct, limits, speed_options, &slope);
    const SpeedResult alone =
        ComputeSpeedMadeGood(model, speed, units[k].slope_pct, limits, speed_options);
    const UqResult& r = results[k];
    ASSERT_TRUE(r.status.ok()) << ToString(r.status);
    ASSERT_EQ(r.speed_at_confidence_m_per_s.size(), 4u);
    for (double v : r.speed_at_confidence_m_per_s) {
      EXPECT_EQ(v, shared.speed_m_per_s) << units[k].unit_id << " " << units[k].slope_pct;
      EXPECT_NEAR(v, alone.speed_m_per_s, kSpeedTol) << k;
    }
    EXPECT_EQ(*r.p_go_speed, shared.go ? 1.0 : 0.0) << k;
    some_moving = some_moving || !shared.nogo;
    some_nogo = some_nogo || shared.nogo;
    some_below_cutoff = some_below_cutoff || (!shared.nogo && !shared.go);
  }
  EXPECT_TRUE(some_moving);
  EXPECT_TRUE(some_nogo);
  EXPECT_EQ(results.back().speed_at_confidence_m_per_s[0], 30.0 / 3.6);  // the unit's limit
}

TEST_F(UqFixture, SpeedOnAHardSurfaceIsTheOrderStatisticOfTheSampledSlopes) {
  // Asphalt with only the slope uncertain: one model, speed non-increasing
  // in the slope, so the k-th largest speed is the speed at the k-th
  // smallest sampled slope, and GO at the cut-off exactly below the slope
  // s_c where the speed falls under it. The slopes are redrawn here from
  // uq's streams (SampleBlockEngine, UnitSampler) and counted by hand.
  const TerrainParams asphalt = testing::KrcAsphalt();
  const std::vector<ParameterUncertainty> u = {Uncertain("slope_pct", Distribution::kNormal, 0.25)};
  constexpr double kSlope = 70.0;
  UqOptions options = WithSpeed(700, {0.05, 0.1, 0.3, 0.5, 0.7, 0.9});  // 3 blocks
  options.cutoff_m_per_s = 12.0 / 3.6;
  options.seed = 11;
  const std::uint64_t unit_index = 3;
  const std::vector<UqResult> r = EvaluateUnitsUncertainty(
      vehicle_, {}, {{"asphalt", asphalt, kSlope}}, unit_index, u, options);
  ASSERT_TRUE(r[0].status.ok()) << ToString(r[0].status);

  std::vector<double> slopes;
  const UnitSampler sampler(asphalt, kSlope, u);
  std::mt19937_64 engine;
  TerrainParams drawn;
  std::string why;
  for (std::uint64_t s = 0; s < options.samples; ++s) {
    if (s % kSampleBlock == 0)
      engine = SampleBlockEngine(options.seed, unit_index, s / kSampleBlock);
    double slope = 0.0;
    ASSERT_TRUE(sampler.Draw(engine, &drawn, &slope, &why));
    slopes.push_back(slope);
  }
  // s_c by bisection on the deterministic speed (GO at the cut-off below it).
  const SpeedVehicle speed(vehicle_);
  const VehicleModel model(vehicle_, asphalt);
  SpeedOptions at_cutoff;
  at_cutoff.cutoff_m_per_s = options.cutoff_m_per_s;
  double go = 0.0, nogo = 200.0;
  while (nogo - go > 1e-9) {
    const double mid = 0.5 * (go + nogo);
    (ComputeSpeedMadeGood(model, speed, mid, {}, at_cutoff).go ? go : nogo) = mid;
  }
  std::uint64_t count = 0;
  for (double s : slopes) {
    ASSERT_GT(std::fabs(s - go), 1e-6) << "a sample on the threshold: choose another seed";
    count += s <= go;
  }
  ASSERT_GT(count, 100u);
  ASSERT_LT(count, options.samples - 100);
  EXPECT_EQ(*r[0].p_go_speed, static_cast<double>(count) / static_cast<double>(options.samples));
  std::sort(slopes.begin(), slopes.end());
  const std::vector<double>& v = r[0].speed_at_confidence_m_per_s;
  for (std::size_t c = 0; c < options.confidences.size(); ++c) {
    const std::uint64_t k = ConfidenceRank(options.confidences[c], options.samples);
    const double slope_k = slopes[static_cast<std::size_t>(k - 1)];  // k-th smallest
    const SlopeHoldLevel level = SolveGoNoGoLevel(model);
    VehicleState slope;
    EvaluateGoNoGo(model, level, slope_k, &slope);
    const SpeedResult expected = ComputeSpeedMadeGood(model, speed, slope_k, {}, at_cutoff, &slope);
    EXPECT_EQ(v[c], expected.speed_m_per_s) << options.confidences[c];
    // >= the cut-off exactly when P(Go) >= c.
    EXPECT_EQ(v[c] >= options.cutoff_m_per_s, *r[0].p_go_speed >= options.confidences[c])
        << options.confidences[c];
    if (c > 0) {
      EXPECT_GE(v[c - 1], v[c]);  // higher confidence, lower speed
    }
  }
}

TEST_F(UqFixture, ConfidenceSpeedsAreOrderedAndPositiveExactlyWhenEnoughSamplesMove) {
  const std::vector<UqUnit> units = {{"flat", testing::KrcCgsDry0605(), 10.0},
                                     {"steep", testing::KrcCgsDry0605(), 36.0},
                                     {"too_steep", testing::KrcCgsDry0605(), 52.0}};
  const auto uncertainties = ReadUncertaintyFile(kData + "uncertainty_cgs.csv");
  std::vector<double> levels;
  for (int k = 1; k <= 20; ++k) levels.push_back(0.05 * k);
  UqOptions options = WithSpeed(400, levels);
  options.seed = 5;
  const std::vector<UqResult> results =
      EvaluateUnitsUncertainty(vehicle_, {}, units, 0, uncertainties, options);
  int mixed = 0;
  for (const UqResult& r : results) {
    ASSERT_TRUE(r.status.ok()) << ToString(r.status);
    // The cut-off is 0: GO is moving, and speed_c > 0 exactly when at least
    // ceil(c M) samples move, i.e. when P(Go) >= c.
    const auto moving = static_cast<std::uint64_t>(std::llround(*r.p_go_speed * 400.0));
    mixed += moving > 0 && moving < 400;
    for (std::size_t c = 0; c < levels.size(); ++c) {
      EXPECT_EQ(r.speed_at_confidence_m_per_s[c] > 0.0, moving >= ConfidenceRank(levels[c], 400))
          << r.unit_id << " " << levels[c];
      if (c > 0) {
        EXPECT_GE(r.speed_at_confidence_m_per_s[c - 1], r.speed_at_confidence_m_per_s[c])
            << r.unit_id << " " << levels[c];
      }
    }
    // The row's speed columns: c05 ... c100 in the order given, km/h.
    const std::string row = FormatUqRow(r, options);
    EXPECT_THAT(row, HasSubstr("," + FormatNumber(r.speed_at_confidence_m_per_s[0] * 3.6) + ","));
  }
  EXPECT_GE(mixed, 2);
  // The speed draws nothing: the other columns are those of a run without it.
  UqOptions plain = options;
  plain.speed = false;
  const std::vector<UqResult> without =
      EvaluateUnitsUncertainty(vehicle_, {}, units, 0, uncertainties, plain);
  for (std::size_t k = 0; k < units.size(); ++k) {
    EXPECT_TRUE(Extends(FormatUqRow(results[k], options), FormatUqRow(without[k], plain)));
    // The same numbers as at the default levels; the levels set only the verdict columns.
    UqOptions default_levels = plain;
    default_levels.confidences = UqOptions{}.confidences;
    EXPECT_EQ(FormatUqRow(without[k], default_levels), FormatUqRow(without[k]));
    EXPECT_FALSE(without[k].p_go_speed.has_value());
  }
}

TEST_F(UqFixture, SpeedColumnsDoNotDependOnTheThreads) {
  const std::vector<UqUnit> units = {{"a", testing::KrcCgsDry0605(), 30.0},
                                     {"b", testing::KrcAsphalt(), 85.0},
                                     {"c", testing::KrcFgsDry0605(), 20.0}};
  const auto uncertainties = ReadUncertaintyFile(kData + "uncertainty_cgs.csv");
  UqOptions options = WithSpeed(300, {0.9, 0.2});
  options.seed = 3;
  options.cutoff_m_per_s = 8.0 / 3.6;
  std::string reference;
  for (const int threads : {1, 2, 3}) {
    options.threads = threads;
    std::string rows;
    for (const UqResult& r :
         EvaluateUnitsUncertainty(vehicle_, {}, units, 0, uncertainties, options)) {
      rows += FormatUqRow(r, options);
    }
    if (reference.empty()) reference = rows;
    EXPECT_EQ(rows, reference) << threads << " threads";
  }
}

TEST(WilsonInterval, MatchesTheScoreIntervalAndKeepsTheEnds) {
  // Wilson (1927) at z = 1.96: 8 of 10 gives [0.4902, 0.9433] (the
  // formula evaluated independently in double precision); 0 or 100 of 100
  // keep the end they sit on exactly.
  const auto [lo, hi] = WilsonInterval(0.8, 10, kZ95);
  EXPECT_NEAR(lo, 0.49016247153664, 1e-12);
  EXPECT_NEAR(hi, 0.94331784854562, 1e-12);
  EXPECT_EQ(WilsonInterval(0.0, 100, kZ95).first, 0.0);
  EXPECT_NEAR(WilsonInterval(0.0, 100, kZ95).second, 0.03699349820699, 1e-12);
  EXPECT_NEAR(WilsonInterval(1.0, 100, kZ95).first, 0.96300650179301, 1e-12);
  EXPECT_EQ(WilsonInterval(1.0, 100, kZ95).second, 1.0);
  // Symmetric about 1/2 and narrowing as 1/sqrt(n).
  const auto half = WilsonInterval(0.5, 300, kZ95);
  EXPECT_NEAR(half.first + half.second, 1.0, 1e-15);
  const auto wide = WilsonInterval(0.5, 75, kZ95);
  const double ratio = (wide.second - wide.first) / (half.second - half.first);
  EXPECT_GT(ratio, 1.9);  // 1.963: a little below 2, from the z^2/n terms
  EXPECT_LT(ratio, 2.0);
}

TEST_F(UqFixture, EverySampleIsTheGoNoGoOfItsTerrainWithinTheSolverTolerance) {
  // A sample's level state starts from its unit's nominal state (MODEL.md V3,
  // "Warm start from a nearby terrain"): its verdicts and coefficients are
  // those of gonogo on the drawn terrain, solved cold, to the V3 tolerance.
  const auto uncertainties = ReadUncertaintyFile(kData + "uncertainty_cgs.csv");
  const std::vector<UqUnit> units = {{"cgs", testing::KrcCgsDry0605(), 30.0},
                                     {"fgs", testing::KrcFgsWet0605(), 12.0}};
  const std::vector<UqResult> results = WithSamples(units, uncertainties, 150, 8);
  const double tol = 2.0 * VehicleOptions().drawbar_tolerance;
  int compared = 0, go = 0;
  for (std::size_t u = 0; u < units.size(); ++u) {
    ASSERT_TRUE(results[u].status.ok()) << ToString(results[u].status);
    for (const UqSample& s : results[u].sample_details) {
      const TerrainParams terrain = DrawnTerrain(units[u].terrain, uncertainties, s);
      const GoNoGoResult cold = EvaluateGoNoGo(VehicleModel(vehicle_, terrain), s.slope_pct);
      EXPECT_EQ(s.status, cold.status);
      ASSERT_TRUE(s.dp_coeff_slope_rule && s.dp_coeff_slope_equilibrium);
      EXPECT_NEAR(*s.dp_coeff_slope_rule, cold.dp_coeff_slope_rule, tol);
      EXPECT_NEAR(*s.dp_coeff_slope_equilibrium, cold.dp_coeff_slope_equilibrium, tol);
      if (std::fabs(cold.dp_coeff_slope_rule) > tol) {
        EXPECT_EQ(s.go_rule, cold.go_rule);
      }
      if (std::fabs(cold.dp_coeff_slope_equilibrium) > tol) {
        EXPECT_EQ(s.go_equilibrium, cold.go_equilibrium);
      }
      ++compared;
      go += s.go_rule;
    }
  }
  EXPECT_EQ(compared, 300);
  EXPECT_GT(go, 0);
  EXPECT_LT(go, compared);  // both verdicts among the samples
}

TEST_F(UqFixture, FewSamplesStartFromTheNominalStateItself) {
  // 20 samples of 3 drawn terrain parameters, below the 10 per parameter
  // from which the predicted start pays (uq.cpp): each sample's level state
  // is the one started from the unit's nominal state, to the last bit.
  const auto uncertainties = ReadUncertaintyFile(kData + "uncertainty_cgs.csv");
  const std::vector<UqUnit> units = {{"cgs", testing::KrcCgsDry0605(), 30.0}};
  const std::vector<UqResult> results = WithSamples(units, uncertainties, 20, 8);
  ASSERT_TRUE(results[0].status.ok()) << ToString(results[0].status);
  const VehicleState nominal = SolveGoNoGoLevel(VehicleModel(vehicle_, units[0].terrain)).at_limit;
  for (const UqSample& s : results[0].sample_details) {
    const VehicleModel model(vehicle_, DrawnTerrain(units[0].terrain, uncertainties, s));
    const GoNoGoResult from_nominal =
        EvaluateGoNoGo(model, SolveGoNoGoLevel(model, kGoNoGoSlip, nominal), s.slope_pct);
    ASSERT_TRUE(s.dp_coeff_slope_rule);
    EXPECT_EQ(*s.dp_coeff_slope_rule, from_nominal.dp_coeff_slope_rule);
  }
  EXPECT_EQ(results[0].sample_details.size(), 20u);
}

TEST_F(UqFixture, TheNewSummaryColumnsAreThoseOfTheSamples) {
  // phi 55 deg with cv 0.1 on one unit: about 1/3 of the draws beyond 60
  // deg are drawn again; the slope spread makes some samples NOGO.
  TerrainParams steep_phi = testing::KrcCgsDry0605();
  steep_phi.friction_angle_rad = 55.0 * testing::kDeg;
  const std::vector<UqUnit> units = {{"a", testing::KrcCgsDry0605(), 30.0, {}, {}, "cgs"},
                                     {"b", steep_phi, 35.0, {}, {}, "inline"}};
  const std::vector<ParameterUncertainty> uncertainties = {
      Uncertain("phi_deg", Distribution::kNormal, 0.1),
      Uncertain("slope_pct", Distribution::kNormal, 0.3)};
  const std::vector<UqResult> results = WithSamples(units, uncertainties, 300, 4);
  UqOptions options;
  options.samples = 300;
  options.seed = 4;
  const std::vector<UqResult> plain =
      EvaluateUnitsUncertainty(vehicle_, {}, units, 0, uncertainties, options);
  ASSERT_EQ(results.size(), 2u);
  for (std::size_t u = 0; u < results.size(); ++u) {
    const UqResult& r = results[u];
    EXPECT_EQ(FormatUqRow(r), FormatUqRow(plain[u]));  // keeping the samples changes nothing
    EXPECT_TRUE(plain[u].sample_details.empty());
    EXPECT_EQ(r.terrain_id, units[u].terrain_id);
    EXPECT_EQ(r.slope_pct, units[u].slope_pct);
    ASSERT_EQ(r.sample_details.size(), 300u);
    std::uint64_t go_rule = 0, go_equilibrium = 0, not_mobile = 0, resampled = 0, rejected = 0;
    std::vector<double> dp_equilibrium;
    for (const UqSample& s : r.sample_details) {
      go_rule += s.go_rule;
      go_equilibrium += s.go_equilibrium;
      not_mobile += s.status != VehicleStatus::kOk;
      resampled += s.rejected > 0;
      rejected += static_cast<std::uint64_t>(s.rejected);
      dp_equilibrium.push_back(s.dp_coeff_slope_equilibrium.value_or(-INFINITY));
      ASSERT_EQ(s.values.size(), 2u);
      ASSERT_TRUE(s.values[0] && s.values[1]);
      EXPECT_LT(*s.values[0], 60.0);
      EXPECT_EQ(*s.values[1], s.slope_pct);
    }
    EXPECT_EQ(*r.p_go_rule, static_cast<double>(go_rule) / 300.0);
    EXPECT_EQ(*r.p_go_equilibrium, static_cast<double>(go_equilibrium) / 300.0);
    std::uint64_t status_count = 0;
    for (std::uint64_t c : r.status.not_mobile) status_count += c;
    EXPECT_EQ(status_count, not_mobile);
    EXPECT_EQ(*r.samples_resampled, resampled);
    EXPECT_EQ(*r.draws_rejected, rejected);
    std::sort(dp_equilibrium.begin(), dp_equilibrium.end());
    EXPECT_EQ(r.dp_coeff_slope_equilibrium_q50, SampleQuantile(dp_equilibrium, 0.5));
    EXPECT_EQ(r.dp_coeff_slope_equilibrium_q10, SampleQuantile(dp_equilibrium, 0.1));
    EXPECT_EQ(r.dp_coeff_slope_equilibrium_q90, SampleQuantile(dp_equilibrium, 0.9));
  }
  EXPECT_EQ(*results[0].samples_resampled, 0u);  // phi 29 deg +- 10 % stays below 60
  // phi 55 +- 5.5 deg: P(phi >= 60) = 1 - Phi(5/5.5) = 0.18 per draw.
  const double p_reject = 1.0 - Phi(5.0 / 5.5);
  EXPECT_NEAR(static_cast<double>(*results[1].samples_resampled) / 300.0, p_reject,
              kStandardErrors * std::sqrt(p_reject * (1 - p_reject) / 300.0));
  EXPECT_GT(*results[0].p_go_equilibrium, 0.0);
  EXPECT_LT(*results[0].p_go_equilibrium, 1.0);
}

TEST(UqWriter, SpeedColumnsFollowTheLevelsWithTheStandardErrors) {
  UqOptions options;
  options.speed = true;
  options.confidences = {0.9, 0.25};
  EXPECT_EQ(UqHeaderLine(options),
            "unit_id,samples,p_go_rule,p_go_equilibrium,dp_coeff_slope_q10,dp_coeff_slope_q50,"
            "dp_coeff_slope_q90,status,p_go_rule_se,p_go_equilibrium_se,p_go_speed,"
            "p_go_speed_se,speed_kmh_c90,speed_kmh_c25,terrain_id,slope_pct,p_go_rule_lo95,"
            "p_go_rule_hi95,p_go_equilibrium_lo95,p_go_equilibrium_hi95,p_go_speed_lo95,"
            "p_go_speed_hi95,dp_coeff_slope_equilibrium_q10,dp_coeff_slope_equilibrium_q50,"
            "dp_coeff_slope_equilibrium_q90,go_at_confidence_c90,go_at_confidence_c25,"
            "samples_not_mobile,samples_resampled,draws_rejected\n");
  UqOptions plain;
  plain.confidences = {0.5};
  EXPECT_EQ(UqHeaderLine(plain),
            "unit_id,samples,p_go_rule,p_go_equilibrium,dp_coeff_slope_q10,dp_coeff_slope_q50,"
            "dp_coeff_slope_q90,status,terrain_id,slope_pct,p_go_rule_se,p_go_equilibrium_se,"
            "p_go_rule_lo95,p_go_rule_hi95,p_go_equilibrium_lo95,p_go_equilibrium_hi95,"
            "dp_coeff_slope_equilibrium_q10,dp_coeff_slope_equilibrium_q50,"
            "dp_coeff_slope_equilibrium_q90,go_at_confidence_c50,samples_not_mobile,"
            "samples_resampled,draws_rejected\n");
  EXPECT_EQ(UqHeaderLine(), UqHeaderLine(UqOptions{}));
  UqResult r;
  r.unit_id = "u";
  r.samples = 100;
  r.p_go_rule = 0.5;
  r.p_go_equilibrium = 1.0;
  r.p_go_speed = 0.36;
  r.speed_at_confidence_m_per_s = {0.0, 5.0};
  // sqrt(0.25 / 100) = 0.05, sqrt(0 / 100) = 0, sqrt(0.36 * 0.64 / 100) = 0.048.
  r.terrain_id = "inline";
  r.slope_pct = 12.5;
  r.samples_resampled = 3;
  r.draws_rejected = 7;
  const auto wilson = [](double p) {
    const std::pair<double, double> w = WilsonInterval(p, 100, kZ95);
    return FormatNumber(w.first) + "," + FormatNumber(w.second);
  };
  // sqrt(0.25 / 100) = 0.05, sqrt(0 / 100) = 0, sqrt(0.36 * 0.64 / 100) = 0.048;
  // p_go_equilibrium = 1 is GO at both levels (100 >= ceil(0.9 x 100)).
  EXPECT_EQ(FormatUqRow(r, options), "u,100,0.5,1,,,,ok,0.05,0,0.36," +
                                         FormatNumber(std::sqrt(0.36 * 0.64 / 100.0)) +
                                         ",0,18,inline,12.5," + wilson(0.5) + "," + wilson(1.0) +
                                         "," + wilson(0.36) + ",,,,GO,GO,0,3,7\n");
  r.p_go_equilibrium = 0.89;  // 89 < ceil(0.9 x 100) = 90 <= ...; 89 >= 25
  EXPECT_THAT(FormatUqRow(r, options), HasSubstr(",,,,NOGO,GO,0,3,7\n"));
  UqResult failed;
  failed.unit_id = "f";
  failed.status.failure = UqFailure::kInvalidTerrain;
  failed.status.message = "x";
  EXPECT_EQ(FormatUqRow(failed, options), "f,0,,,,,,invalid-terrain: x,,,,,,,,0,,,,,,,,,,,,,,\n");
  // Bad levels and cut-offs are input errors naming the option.
  options.confidences = {0.1, 0.10000000000001};
  EXPECT_THAT([&] { Validate(options); },
              ThrowsMessage<InputError>(HasSubstr("'UqOptions::confidences'")));
  options.confidences = {0.0};
  EXPECT_THAT([&] { Validate(options); }, ThrowsMessage<InputError>(HasSubstr("(0, 1]")));
  options.confidences = {0.5};
  options.cutoff_m_per_s = -1.0;
  EXPECT_THAT([&] { Validate(options); },
              ThrowsMessage<InputError>(HasSubstr("'UqOptions::cutoff_m_per_s'")));
}

class BadUncertainty : public ::testing::TestWithParam<testing::BadFileCase> {};

}  // namespace
}  // namespace terramob
