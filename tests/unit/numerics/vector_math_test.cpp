// Vector elementary functions (numerics/vector_math.hpp, MODEL.md W8):
// every length (whole blocks and padded tails), against the C library to
// the stated bounds, NaN and infinity propagated, in place allowed.

#include "terramob/numerics/vector_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace terramob {
namespace {

// Distance in units in the last place of the reference.
double Ulps(double value, double reference) {
  if (value == reference) return 0.0;
  const double ulp = std::nextafter(std::fabs(reference), INFINITY) - std::fabs(reference);
  return std::fabs(value - reference) / ulp;
}

class VectorMath : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!VectorMathAvailable()) GTEST_SKIP() << "built without TERRAMOB_VECTOR_MATH";
  }
};

TEST_F(VectorMath, UsesFourOrTwoLanes) {
  const int lanes = VectorMathLanes();
  EXPECT_TRUE(lanes == 4 || lanes == 2) << lanes;
}

// TERRAMOB_VECTOR_LANES=2 selects the 2-lane kernels (the CTest
// vector_math_two_lanes runs this suite and the vector/scalar agreement
// tests so, on a processor with AVX too).
TEST_F(VectorMath, TwoLanesWhenTheEnvironmentAsks) {
  const char* text = std::getenv("TERRAMOB_VECTOR_LANES");
  if (text == nullptr || std::string(text) != "2") GTEST_SKIP() << "TERRAMOB_VECTOR_LANES != 2";
  EXPECT_EQ(VectorMathLanes(), 2);
}

TEST_F(VectorMath, SinCosWithinTwoUlpsAtEveryLength) {
  for (std::size_t n = 1; n <= 17; ++n) {
    std::vector<double> x(n), s(n, -9.0), c(n, -9.0);
    for (std::size_t q = 0; q < n; ++q) x[q] = -1.6 + 3.3 * static_cast<double>(q) / 17.0;
    VectorSinCos(x.data(), s.data(), c.data(), n);
    for (std::size_t q = 0; q < n; ++q) {
      EXPECT_LE(Ulps(s[q], std::sin(x[q])), 2.0) << "n " << n << " x " << x[q];
      EXPECT_LE(Ulps(c[q], std::cos(x[q])), 2.0) << "n " << n << " x " << x[q];
    }
  }
}

TEST_F(VectorMath, PowWithinItsBoundOverTheContactsSinkagesAndExponents) {
  // MODEL.md W8: relative error below (|y log x| + 2) 2^-52.
  std::vector<double> x;
  for (double z = 5e-4; z < 1.0; z *= 1.37) x.push_back(z);
  std::vector<double> out(x.size());
  for (double y : {0.05, 0.3, 0.63, 1.0, 1.09, 1.74, 3.3, 4.62}) {
    VectorPow(x.data(), y, out.data(), x.size());
    for (std::size_t q = 0; q < x.size(); ++q) {
      const double reference = std::pow(x[q], y);
      const double bound = (std::fabs(y * std::log(x[q])) + 2.0) * 0x1p-52;
      EXPECT_LE(std::fabs(out[q] - reference), bound * reference) << x[q] << "^" << y;
    }
  }
}

TEST_F(VectorMath, ExpWithinOneUlpInPlace) {
  std::vector<double> x;
  for (double v = -40.0; v <= 5.0; v += 0.731) x.push_back(v);
  std::vector<double> out = x;
  VectorExp(out.data(), out.data(), out.size());
  for (std::size_t q = 0; q < x.size(); ++q) EXPECT_LE(Ulps(out[q], std::exp(x[q])), 1.0) << x[q];
}

TEST_F(VectorMath, AcosWithinOneUlpAtEveryLengthInPlace) {
  for (std::size_t n = 1; n <= 9; ++n) {
    std::vector<double> x(n);
    for (std::size_t q = 0; q < n; ++q) x[q] = -1.0 + 2.0 * static_cast<double>(q) / 8.0;
    x[0] = n % 2 ? 1.0 : 1.0 - 1e-12;  // the end where a rigid contour's angles lie
    std::vector<double> out(x);
    VectorAcos(out.data(), out.data(), n);
    for (std::size_t q = 0; q < n; ++q) {
      EXPECT_LE(Ulps(out[q], std::acos(x[q])), 1.0) << "n " << n << " x " << x[q];
    }
  }
  const double one = 1.0;
  double zero_angle = -1.0;
  VectorAcos(&one, &zero_angle, 1);
  EXPECT_EQ(zero_angle, 0.0);  // a rigid contour: no flat, theta_f = 0 exactly
}

// S(x, y) computed value by value with VectorExp's exp (the shear law of
// MODEL.md T3 on the vector path).
double ExpectedSaturation(double x, double y, const Saturation& law) {
  double e = -(std::fabs(x) / law.k);
  VectorExp(&e, &e, 1);
  return std::copysign((law.a + y * law.b) * (1.0 - e), x);
}

// Bit for bit that expression, and the mix of two laws, at every length,
// both signs and zero of x.
TEST_F(VectorMath, SaturationAndItsMixAreTheExpressionBitForBit) {
  const Saturation soil{1380.0, 0.661, 0.0203}, rubber{0.0, 0.503, 0.0102};
  const double w = 0.3;
  for (std::size_t n = 1; n <= 17; ++n) {
    std::vector<double> x(n), y(n), one(n, -9.0), mix(n, -9.0);
    for (std::size_t q = 0; q < n; ++q) {
      x[q] = (q % 3 == 0 ? -1.0 : 1.0) * 0.013 * static_cast<double>(q);  // x[0] = -0
      y[q] = 1.0e3 + 4.1e4 * static_cast<double>(q);
    }
    VectorSaturation(x.data(), y.data(), soil, one.data(), n);
    VectorSaturationMix(x.data(), y.data(), soil, rubber, w, mix.data(), n);
    for (std::size_t q = 0; q < n; ++q) {
      const double s1 = ExpectedSaturation(x[q], y[q], soil);
      const double s2 = ExpectedSaturation(x[q], y[q], rubber);
      EXPECT_EQ(one[q], s1) << "n " << n << " q " << q;
      EXPECT_EQ(std::signbit(one[q]), std::signbit(x[q]));
      EXPECT_EQ(mix[q], w * s2 + (1.0 - w) * s1) << "n " << n << " q " << q;
    }
  }
}

TEST_F(VectorMath, NanAndInfinityPropagate) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double x[3] = {nan, INFINITY, 0.5};
  double e[3], p[3], s[3], c[3];
  VectorExp(x, e, 3);
  VectorPow(x, 0.7, p, 3);
  VectorSinCos(x, s, c, 3);
  double a[3];
  VectorAcos(x, a, 3);
  EXPECT_TRUE(std::isnan(a[0]) && std::isnan(a[1]));  // acos(inf) is NaN, as in C
  EXPECT_TRUE(std::isnan(e[0]));
  EXPECT_EQ(e[1], INFINITY);
  EXPECT_TRUE(std::isnan(p[0]));
  EXPECT_EQ(p[1], INFINITY);
  EXPECT_TRUE(std::isnan(s[0]) && std::isnan(c[0]));
  EXPECT_TRUE(std::isnan(s[1]) && std::isnan(c[1]));  // sin(inf) is NaN, as in C
  EXPECT_LE(Ulps(p[2], std::pow(0.5, 0.7)), 4.0);
}

}  // namespace
}  // namespace terramob
