// Contour integrals (MODEL.md W2-W4) against closed forms of MODEL.md H1.

#include "terramob/wheel/wheel_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "support/fixtures.hpp"
#include "terramob/laws/pressure_sinkage.hpp"
#include "terramob/laws/repetitive_loading.hpp"
#include "terramob/numerics/vector_math.hpp"

namespace terramob {
namespace {

// With the entry substitution, 12 Gauss points integrate p dz = k z^n dz to
// better than 1e-5 relative for the exponents of the KRC soils.
constexpr double kQuadratureTol = 1e-5;

ContactSoil PlasticSoil(double k, double n) {
  ContactSoil soil;
  soil.path.k = k;
  soil.path.n = n;
  soil.path.plastic = true;  // no rebound: no rear arc, Rc is the front arc alone
  soil.soil_shear = ShearLaw{1e3, 0.6, 0.02};
  return soil;
}

class CompactionIdentity : public ::testing::TestWithParam<double> {};

TEST_P(CompactionIdentity, RigidFrontArcEqualsVirginWork) {
  const double n = GetParam();
  const double k = 2e6;
  const ContactSoil soil = PlasticSoil(k, n);
  const ContactShape shape{0.498, 0.335, 0.05, 0.0, 0.2};
  const ContactIntegrals c = IntegrateContact(shape, soil, GaussLegendreRule(12));
  const double exact = shape.width_m * VirginWorkPerArea(k, n, shape.sinkage_m);
  EXPECT_NEAR(c.compaction_N, exact, kQuadratureTol * exact);
  EXPECT_NEAR(c.rear_angle_rad, 0.0, 1e-12);
}

TEST_P(CompactionIdentity, ElasticFrontArcEqualsVirginWork) {
  const double n = GetParam();
  const double k = 2e6;
  const ContactSoil soil = PlasticSoil(k, n);
  const ContactShape shape{0.498, 0.335, 0.03, 0.01, 0.5};
  const ContactIntegrals c = IntegrateContact(shape, soil, GaussLegendreRule(12));
  const double exact = shape.width_m * VirginWorkPerArea(k, n, shape.sinkage_m);
  EXPECT_NEAR(c.compaction_N, exact, kQuadratureTol * exact);
  EXPECT_NEAR(c.flat_length_m, 2.0 * std::sqrt(0.498 * 0.498 - 0.488 * 0.488), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(KrcExponents, CompactionIdentity,
                         ::testing::Values(0.5, 0.6, 0.7, 1.09, 1.74, 3.3, 4.62));

TEST(WheelContact, FlatPatchThrustMatchesClosedForm) {
  // MODEL.md H1: l = 0.1896 m, K = 0.025 m, A c + W tan(phi) = 1635 N gives
  // 274 N at 5 % slip, 794 N at 20 %, 1366 N at 80 %. Here c = 0 and the
  // pressure is chosen so that W tan(phi) = 1635 N on b = 0.2 m.
  const double b = 0.2, l = 0.1896, K = 0.025, tan_phi = 0.5;
  const double pressure = 1635.0 / (tan_phi * b * l);
  ContactSoil soil;
  soil.soil_shear = ShearLaw{0.0, tan_phi, K};
  const QuadratureRule& rule = GaussLegendreRule(12);
  const struct { double slip, published; } cases[] = {{0.05, 274}, {0.2, 794}, {0.8, 1366}};
  for (const auto& c : cases) {
    const double closed = 1635.0 * (1.0 - K / (c.slip * l) * (1.0 - std::exp(-c.slip * l / K)));
    const double integrated = FlatSectionThrust(soil, b, l, pressure, 0.0, c.slip, rule);
    EXPECT_NEAR(integrated, closed, 1e-9 * closed) << "slip " << c.slip;
    EXPECT_NEAR(closed, c.published, 0.6) << "slip " << c.slip;  // MODEL.md H1 quotes whole newtons
  }
}

TEST(WheelContact, SinglePassRutHasPlasticOrElasticRebound) {
  ContactSoil soil = PlasticSoil(2e6, 0.8);
  const ContactShape shape{0.498, 0.335, 0.05, 0.0, 0.2};
  const ContactIntegrals plastic = IntegrateContact(shape, soil, GaussLegendreRule(12));
  EXPECT_DOUBLE_EQ(plastic.rut_out.zu_m, 0.05);
  EXPECT_DOUBLE_EQ(plastic.rut_out.pu_Pa, VirginPressure(2e6, 0.8, 0.05));
  EXPECT_DOUBLE_EQ(plastic.residual_rut_m, 0.05);
  soil.path.plastic = false;
  soil.k0 = 1e6;
  soil.Au = 1e8;
  const ContactIntegrals elastic = IntegrateContact(shape, soil, GaussLegendreRule(12));
  const double ku = 1e6 + 1e8 * 0.05;
  EXPECT_NEAR(elastic.residual_rut_m, 0.05 - elastic.rut_out.pu_Pa / ku, 1e-12);
  EXPECT_LT(elastic.rear_angle_rad, 0.0);
  // The rebounding soil pushes on the rear of the wheel: less net compaction.
  EXPECT_LT(elastic.compaction_N, plastic.compaction_N);
  EXPECT_GT(elastic.vertical_N, plastic.vertical_N);
}

// ---- Wong-Reece distribution on a rigid contour (MODEL.md W2b) ----

ContactSoil WongReeceSoil(double k, double n) {
  ContactSoil soil = PlasticSoil(k, n);
  soil.wong_reece = true;
  soil.wong_reece_coefficients = {0.43, 0.32};
  return soil;
}

class WongReeceDistribution : public ::testing::TestWithParam<double> {};

TEST_P(WongReeceDistribution, PeaksAtThetaMAndIsContinuousThere) {
  const double n = GetParam();
  const ContactSoil soil = WongReeceSoil(2e6, n);
  for (double slip : {0.0, 0.2, 0.6, 1.0}) {
    const ContactShape shape{0.498, 0.335, 0.08, 0.0, slip};
    const ContactIntegrals c = IntegrateContact(shape, soil, GaussLegendreRule(8));
    const double theta_e = c.entry_angle_rad, theta_2 = c.rear_angle_rad;
    const double theta_m = c.max_stress_angle_rad;
    EXPECT_NEAR(theta_e, std::acos(1.0 - 0.08 / 0.498), 1e-12);
    EXPECT_DOUBLE_EQ(theta_m, (0.43 + 0.32 * slip) * theta_e);
    auto sigma = [&](double theta) {
      return WongReeceNormalStress(soil.path, 0.498, 0.08, theta_e, theta_m, theta_2, theta);
    };
    const double peak = sigma(theta_m);
    EXPECT_DOUBLE_EQ(c.max_pressure_Pa, peak);
    EXPECT_NEAR(peak, VirginPressure(2e6, n, 0.08 - 0.498 * (1.0 - std::cos(theta_m))),
                1e-9 * peak);
    // The largest value over a fine grid is at theta_m; zero at entry and exit.
    for (int k = 0; k <= 2000; ++k) {
      const double theta = theta_2 + (theta_e - theta_2) * k / 2000.0;
      EXPECT_LE(sigma(theta), peak * (1.0 + 1e-12)) << "theta " << theta;
    }
    EXPECT_EQ(sigma(theta_e), 0.0);
    EXPECT_EQ(sigma(theta_2), 0.0);
    // Continuity: both sides approach the peak like the slope times the step.
    for (double eps : {1e-4, 1e-6, 1e-8}) {
      EXPECT_LT(peak - sigma(theta_m + eps), 50.0 * peak * eps);
      EXPECT_LT(peak - sigma(theta_m - eps), 50.0 * peak * eps);
    }
  }
}

// Independent integration of W2b: composite Simpson on t with theta = a + (b - a) t^2
// from the singular end, 20000 intervals per region, the stresses written out afresh.
struct HandIntegrals {
  double vertical = 0.0, thrust = 0.0, compaction = 0.0, shear = 0.0;
};

HandIntegrals HandWongReece(double k, double n, double r, double b, double z0, double slip,
                            double c1, double c2, const ShearLaw& shear) {
  const double theta_e = std::acos(1.0 - z0 / r);
  const double theta_m = (c1 + c2 * slip) * theta_e;
  auto j_at = [&](double th) {
    return r * ((theta_e - th) - (1.0 - slip) * (std::sin(theta_e) - std::sin(th)));
  };
  auto add_region = [&](HandIntegrals* h, double from, double to, auto sigma_of) {
    const int m = 20000;
    for (int q = 0; q <= m; ++q) {
      const double t = static_cast<double>(q) / m;
      const double w = (q == 0 || q == m) ? 1.0 : (q % 2 ? 4.0 : 2.0);
      const double th = from + (to - from) * t * t;
      const double jac = 2.0 * (to - from) * t;
      const double sigma = sigma_of(th);
      const double tau = shear.Stress(sigma, j_at(th));
      const double f = w * jac / (3.0 * m) * r * b;
      h->vertical += f * (sigma * std::cos(th) + tau * std::sin(th));
      h->thrust += f * tau * std::cos(th);
      h->compaction += f * sigma * std::sin(th);
      h->shear += f * tau;
    }
  };
  HandIntegrals h;
  // Front region from the entry (z^n singular there) down to theta_m (integrated
  // backwards: the sign of (to - from) makes it the forward integral).
  auto front = [&](double th) { return k * std::pow(r * (std::cos(th) - std::cos(theta_e)), n); };
  HandIntegrals f;
  add_region(&f, theta_e, theta_m, front);
  h.vertical -= f.vertical;
  h.thrust -= f.thrust;
  h.compaction -= f.compaction;
  h.shear -= f.shear;
  // Rear region from the exit theta_2 = 0 (mapped to the entry) up to theta_m.
  auto rear = [&](double th) {
    const double star = theta_e - th * (theta_e - theta_m) / theta_m;
    return k * std::pow(r * (std::cos(star) - std::cos(theta_e)), n);
  };
  add_region(&h, 0.0, theta_m, rear);
  return h;
}

TEST_P(WongReeceDistribution, IntegralsMatchAnIndependentHandIntegration) {
  const double n = GetParam();
  const ContactSoil soil = WongReeceSoil(2e6, n);
  for (double slip : {0.1, 0.5}) {
    const ContactShape shape{0.498, 0.335, 0.08, 0.0, slip};
    const HandIntegrals hand =
        HandWongReece(2e6, n, 0.498, 0.335, 0.08, slip, 0.43, 0.32, soil.soil_shear);
    for (int points : {8, 64}) {
      const ContactIntegrals c = IntegrateContact(shape, soil, GaussLegendreRule(points));
      const double tol = points == 8 ? 2e-4 : 1e-7;
      EXPECT_NEAR(c.vertical_N, hand.vertical, tol * hand.vertical) << points;
      EXPECT_NEAR(c.thrust_N, hand.thrust, tol * hand.thrust) << points;
      EXPECT_NEAR(c.compaction_N, hand.compaction, tol * hand.compaction) << points;
      EXPECT_NEAR(c.shear_N, hand.shear, tol * hand.shear) << points;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(KrcExponents, WongReeceDistribution,
                         ::testing::Values(0.3, 0.6, 1.15, 1.74, 3.3));

TEST(WongReeceDistribution, SlipMovesTheMaximumForwardAndLowersTheSupport) {
  const ContactSoil soil = WongReeceSoil(2e6, 0.8);
  const QuadratureRule& rule = GaussLegendreRule(8);
  const ContactIntegrals low = IntegrateContact({0.498, 0.335, 0.08, 0.0, 0.1}, soil, rule);
  const ContactIntegrals high = IntegrateContact({0.498, 0.335, 0.08, 0.0, 0.8}, soil, rule);
  EXPECT_GT(high.max_stress_angle_rad, low.max_stress_angle_rad);
  // The depth-based contour carries more at the same sinkage: its rear stress
  // rises to p(z0) at the bottom, Wong-Reece's falls from the peak to the exit.
  ContactSoil depth = soil;
  depth.wong_reece = false;
  const ContactIntegrals d = IntegrateContact({0.498, 0.335, 0.08, 0.0, 0.1}, depth, rule);
  EXPECT_GT(d.vertical_N, low.vertical_N);
  EXPECT_GT(d.max_pressure_Pa, low.max_pressure_Pa);
  EXPECT_EQ(d.max_stress_angle_rad, 0.0);
}

TEST(WongReeceDistribution, RearExitIsTheReboundAngleAndAnElasticContourIsUnchanged) {
  ContactSoil soil = WongReeceSoil(2e6, 0.8);
  soil.path.plastic = false;
  soil.k0 = 5e7;
  soil.Au = 1e9;
  const QuadratureRule& rule = GaussLegendreRule(8);
  const ContactIntegrals c = IntegrateContact({0.498, 0.335, 0.08, 0.0, 0.3}, soil, rule);
  EXPECT_LT(c.rear_angle_rad, 0.0);
  EXPECT_GT(c.residual_rut_m, 0.0);
  EXPECT_EQ(WongReeceNormalStress(soil.path, 0.498, 0.08, c.entry_angle_rad, c.max_stress_angle_rad,
                                  c.rear_angle_rad, c.rear_angle_rad),
            0.0);
  EXPECT_NEAR(c.contact_length_m, 0.498 * (c.entry_angle_rad - c.rear_angle_rad), 1e-12);
  // A deflected tire keeps the flat and arcs of W2 (MODEL.md W2b, elastic mode).
  ContactSoil depth = soil;
  depth.wong_reece = false;
  const ContactShape deflected{0.498, 0.335, 0.05, 0.01, 0.3};
  const ContactIntegrals e = IntegrateContact(deflected, soil, rule);
  const ContactIntegrals e_depth = IntegrateContact(deflected, depth, rule);
  EXPECT_EQ(e.vertical_N, e_depth.vertical_N);
  EXPECT_EQ(e.thrust_N, e_depth.thrust_N);
  EXPECT_EQ(e.compaction_N, e_depth.compaction_N);
}

TEST(WongReeceDistribution, InARutTheFrontRegionFollowsTheReloadingPath) {
  ContactSoil soil = WongReeceSoil(2e6, 0.8);
  soil.path.plastic = false;
  soil.k0 = 5e7;
  soil.Au = 1e9;
  soil.path.rut = RutState{0.06, VirginPressure(2e6, 0.8, 0.06)};
  soil.path.ku = UnloadingStiffness(soil.k0, soil.Au, 0.06);
  soil.path.surface_m = ReboundDepth(soil.path.rut, soil.path.ku, false);
  const ContactShape shape{0.498, 0.335, 0.08, 0.0, 0.3};
  const ContactIntegrals c = IntegrateContact(shape, soil, GaussLegendreRule(12));
  const ContactIntegrals fine = IntegrateContact(shape, soil, GaussLegendreRule(64));
  // The kink of the path at zu is a segment boundary on both regions: 12 points
  // are already at the 64-point value.
  EXPECT_NEAR(c.vertical_N, fine.vertical_N, 1e-6 * fine.vertical_N);
  EXPECT_NEAR(c.thrust_N, fine.thrust_N, 1e-6 * fine.thrust_N);
  // Entry at the rut's rebound depth; the peak is the path's pressure there.
  EXPECT_NEAR(c.entry_angle_rad, std::acos(1.0 - (0.08 - soil.path.surface_m) / 0.498), 1e-12);
  EXPECT_NEAR(c.max_pressure_Pa,
              soil.path.Pressure(0.08 - 0.498 * (1.0 - std::cos(c.max_stress_angle_rad))), 1e-6);
  EXPECT_EQ(c.rut_out.zu_m, 0.08);
  EXPECT_DOUBLE_EQ(c.rut_out.pu_Pa, VirginPressure(2e6, 0.8, 0.08));
}

// ---- Vector evaluation of the points (MODEL.md W8) ----

// Every segment kind (front arc with and without a rut's kink, flat, rear
// rebound, Wong-Reece rear regions), rubber shear, slip and skid, odd and
// even point counts: the vector path within 1e-12 relative of the scalar one
// (its functions are within a few ulps; the sums add no more).
TEST(WheelContactVectorMath, AgreesWithTheScalarPathOnEverySegmentKind) {
  if (!VectorMathAvailable()) GTEST_SKIP() << "built without TERRAMOB_VECTOR_MATH";
  ContactSoil soil = PlasticSoil(2e6, 0.8);
  soil.path.plastic = false;
  soil.k0 = 5e7;
  soil.Au = 1e9;
  soil.rubber_shear = ShearLaw{500.0, 0.5, 0.01};
  soil.lug_ratio = 0.2;
  const RutState virgin;
  const RutState rut{0.04, VirginPressure(2e6, 0.8, 0.04)};
  int compared = 0;
  for (const RutState& state : {virgin, rut}) {
    soil.path.rut = state;
    soil.path.ku = state.IsVirgin() ? 0.0 : UnloadingStiffness(soil.k0, soil.Au, state.zu_m);
    soil.path.surface_m = state.IsVirgin() ? 0.0 : ReboundDepth(state, soil.path.ku, false);
    for (bool wong_reece : {false, true}) {
      soil.wong_reece = wong_reece;
      soil.wong_reece_coefficients = {0.43, 0.32};
      for (double delta : {0.0, 0.012}) {
        for (double slip : {-0.3, 0.02, 0.5}) {
          for (int points : {3, 8, 13}) {
            const ContactShape shape{0.498, 0.335, 0.07, delta, slip};
            ContactSoil scalar = soil, vector = soil;
            scalar.vector_math = false;
            vector.vector_math = true;
            const QuadratureRule& rule = GaussLegendreRule(points);
            const ContactIntegrals a = IntegrateContact(shape, scalar, rule);
            const ContactIntegrals b = IntegrateContact(shape, vector, rule);
            for (auto [x, y] : {std::pair{a.vertical_N, b.vertical_N},
                                {a.thrust_N, b.thrust_N},
                                {a.compaction_N, b.compaction_N},
                                {a.shear_N, b.shear_N}}) {
              EXPECT_NEAR(y, x, 1e-12 * std::fabs(a.vertical_N))
                  << "rut " << state.zu_m << " wong-reece " << wong_reece << " delta " << delta
                  << " slip " << slip << " points " << points;
            }
            EXPECT_EQ(a.rut_out.zu_m, b.rut_out.zu_m);
            // the angles from SLEEF's acos: within an ulp or two
            EXPECT_NEAR(b.entry_angle_rad, a.entry_angle_rad, 1e-15);
            EXPECT_NEAR(b.rear_angle_rad, a.rear_angle_rad, 1e-15);
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_EQ(compared, 72);
}

// The flat section's thrust (MODEL.md H1) on both paths, down to slips
// where the mobilised fraction is tiny (expm1 against 1 - exp).
TEST(WheelContactVectorMath, FlatSectionThrustAgreesOnBothPaths) {
  if (!VectorMathAvailable()) GTEST_SKIP() << "built without TERRAMOB_VECTOR_MATH";
  ContactSoil soil;
  soil.soil_shear = ShearLaw{1e3, 0.5, 0.025};
  const QuadratureRule& rule = GaussLegendreRule(12);
  for (double slip : {1e-4, 0.05, 0.8}) {
    ContactSoil vector = soil;
    vector.vector_math = true;
    const double a = FlatSectionThrust(soil, 0.2, 0.19, 4e4, 0.0, slip, rule);
    const double b = FlatSectionThrust(vector, 0.2, 0.19, 4e4, 0.0, slip, rule);
    EXPECT_NEAR(b, a, 1e-13 * 0.2 * 0.19 * (1e3 + 4e4 * 0.5)) << slip;
  }
}

}  // namespace
}  // namespace terramob
