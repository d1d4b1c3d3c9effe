#include "terramob/wheel/wheel_contact.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "terramob/numerics/vector_math.hpp"

namespace terramob {
namespace {

struct Sums {
  double vertical = 0.0, thrust = 0.0, compaction = 0.0, shear = 0.0;
};

/// Shear displacement along an arc from angle theta_a (where j = j_a) to
/// theta (W3): j = j_a + r[(theta_a - theta) - (1 - i)(sin theta_a - sin theta)].
inline double ArcShearDisplacement(double r, double slip, double theta_a, double sin_a, double j_a,
                                   double theta, double sin_theta) {
  return j_a + r * ((theta_a - theta) - (1.0 - slip) * (sin_a - sin_theta));
}

inline void AddArcPoint(Sums* s, double weight, double sigma, double tau, double cos_t,
                        double sin_t) {
  s->vertical += weight * (sigma * cos_t + tau * sin_t);
  s->thrust += weight * tau * cos_t;
  s->compaction += weight * sigma * sin_t;
  s->shear += weight * tau;
}

/// Points per segment at most (WheelOptions::quadrature_points <= 64).
constexpr std::size_t kMaxPoints = 64;

std::size_t PointsOf(const QuadratureRule& rule) {
  if (rule.nodes.size() > kMaxPoints || rule.weights.size() != rule.nodes.size()) {
    throw std::invalid_argument("IntegrateContact: a quadrature rule of 1 to 64 points");
  }
  return rule.nodes.size();
}

/// One value per point. g++ 12 warns (-Wmaybe-uninitialized) when such an
/// array, written by a loop over the n points, is passed on as const double*:
/// it cannot see that the loop ran. The readers read the same n values.
struct PointValues {
  double v[kMaxPoints];
};
#if defined(__GNUC__) && !defined(__clang__)
#define TERRAMOB_POINT_VALUES_BEGIN \
  _Pragma("GCC diagnostic push") _Pragma("GCC diagnostic ignored \"-Wmaybe-uninitialized\"")
#define TERRAMOB_POINT_VALUES_END _Pragma("GCC diagnostic pop")
#else
#define TERRAMOB_POINT_VALUES_BEGIN
#define TERRAMOB_POINT_VALUES_END
#endif

/// One segment's Gauss points, evaluated one quantity at a time over all
/// points (MODEL.md W8, "Vector evaluation"): the angles and weights, the
/// contour's sin and cos, the normal stress, the shear displacement, the
/// shear stress. On the stack: a contact evaluation allocates nothing.
struct SegmentPoints {
  std::size_t n = 0;
  double theta[kMaxPoints], weight[kMaxPoints], sin_t[kMaxPoints], cos_t[kMaxPoints];
  double sigma[kMaxPoints], j[kMaxPoints], tau[kMaxPoints];
};

void SinCos(bool vector, SegmentPoints* p) {
  if (vector) {
    VectorSinCos(p->theta, p->sin_t, p->cos_t, p->n);
    return;
  }
  for (std::size_t q = 0; q < p->n; ++q) {
    p->sin_t[q] = std::sin(p->theta[q]);
    p->cos_t[q] = std::cos(p->theta[q]);
  }
}

/// sigma[q] = path.Pressure(z[q]) (T1, T2). The vector path takes the
/// virgin curve's z^n of all points from VectorPow, then follows the same
/// branches as SoilPath::Pressure and VirginPressure.
void PathPressures(const SoilPath& path, bool vector, const double* z, double* sigma,
                   std::size_t n) {
  if (!vector) {
    for (std::size_t q = 0; q < n; ++q) sigma[q] = path.Pressure(z[q]);
    return;
  }
  double base[kMaxPoints], power[kMaxPoints];
  for (std::size_t q = 0; q < n; ++q) base[q] = z[q] > 0.0 ? z[q] : 1.0;
  VectorPow(base, path.n, power, n);
  for (std::size_t q = 0; q < n; ++q) {
    if (z[q] > path.rut.zu_m) {
      const double virgin = z[q] > path.knee_m ? path.Virgin(z[q])  // T5 beyond z = b
                            : z[q] > 0.0       ? path.k * power[q]
                                               : 0.0;
      sigma[q] = std::max(virgin, path.rut.pu_Pa);
    } else if (path.rut.IsVirgin()) {
      sigma[q] = 0.0;
    } else {
      sigma[q] = ReloadingPressure(path.rut, path.ku, path.plastic, z[q]);
    }
  }
}

/// The vector path's form of a shear law (T3).
Saturation SaturationOf(const ShearLaw& law) {
  return Saturation{law.cohesion_Pa, law.tan_friction, law.shear_modulus_K_m};
}

/// tau[q] = TreadShear(sigma[q], j[q]) (T3, T4). The vector path takes the
/// Janosi-Hanamoto shear copysign((c + sigma tan phi)(1 - exp(-|j|/K)), j)
/// of each law, and their lug-ratio mix a rubber + (1 - a) soil, in one
/// pass (VectorSaturation, VectorSaturationMix), with the mobilised
/// fraction from SLEEF's exp at every |j|/K. Its error is below 2^-52
/// absolute (1 - exp(-x) in [0, 1), exp within 1 ulp), so tau's is below
/// 2^-52 s_max: far below anything the integrals resolve. (The scalar law's
/// expm1 below x = 0.5 keeps the fraction's relative accuracy at tiny j,
/// which a sum of stresses does not need; MODEL.md W8.)
void TreadShears(const ContactSoil& soil, const double* sigma, const double* j, double* tau,
                 std::size_t n) {
  if (!soil.vector_math) {
    for (std::size_t q = 0; q < n; ++q) {
      tau[q] = TreadShear(soil.soil_shear, soil.rubber_shear, soil.lug_ratio, sigma[q], j[q]);
    }
    return;
  }
  if (soil.lug_ratio <= 0.0) {
    VectorSaturation(j, sigma, SaturationOf(soil.soil_shear), tau, n);
    return;
  }
  VectorSaturationMix(j, sigma, SaturationOf(soil.soil_shear), SaturationOf(soil.rubber_shear),
                      soil.lug_ratio, tau, n);
}

void AddArcPoints(Sums* s, const SegmentPoints& p) {
  for (std::size_t q = 0; q < p.n; ++q) {
    AddArcPoint(s, p.weight[q], p.sigma[q], p.tau[q], p.cos_t[q], p.sin_t[q]);
  }
}

/// Angles theta = lo + span t (or, with `singular_at_hi` / `singular_at_lo`,
/// the substitution t^2 from that end) and the weights of the points.
void PlaceOnArc(const QuadratureRule& rule, double r, double lo, double hi, bool singular_at_hi,
                bool singular_at_lo, SegmentPoints* p) {
  const double span = hi - lo;
  p->n = PointsOf(rule);
  for (std::size_t q = 0; q < p->n; ++q) {
    const double t = rule.nodes[q];
    if (singular_at_hi) {
      p->theta[q] = hi - span * t * t;
      p->weight[q] = rule.weights[q] * 2.0 * span * t * r;
    } else if (singular_at_lo) {
      p->theta[q] = lo + span * t * t;
      p->weight[q] = rule.weights[q] * 2.0 * span * t * r;
    } else {
      p->theta[q] = lo + span * t;
      p->weight[q] = rule.weights[q] * span * r;
    }
  }
}

/// Front arc segment [theta_lo, theta_hi] (theta_hi nearer the entry). With
/// `entry_singular` the substitution theta = theta_hi - (theta_hi - theta_lo) t^2
/// removes the z^n (n < 1) derivative singularity at the entry point.
void IntegrateFrontArc(Sums* s, const ContactSoil& soil, const QuadratureRule& rule, double r,
                       double slip, double cos_f, double z0, double theta_e, double sin_e,
                       double theta_lo, double theta_hi, bool entry_singular) {
  if (theta_hi - theta_lo <= 0.0) return;
  SegmentPoints p;
  PlaceOnArc(rule, r, theta_lo, theta_hi, entry_singular, false, &p);
  SinCos(soil.vector_math, &p);
  double z[kMaxPoints];
  for (std::size_t q = 0; q < p.n; ++q) z[q] = z0 - r * (cos_f - p.cos_t[q]);
  PathPressures(soil.path, soil.vector_math, z, p.sigma, p.n);
  for (std::size_t q = 0; q < p.n; ++q) {
    p.j[q] = ArcShearDisplacement(r, slip, theta_e, sin_e, 0.0, p.theta[q], p.sin_t[q]);
  }
  TreadShears(soil, p.sigma, p.j, p.tau, p.n);
  AddArcPoints(s, p);
}

/// Rear arc [theta_r, -theta_f]; sin_f = sin(theta_f), so that the arc's
/// start -theta_f has sine -sin_f (sin is odd, and so is the C library's).
void IntegrateRearArc(Sums* s, const ContactSoil& soil, const QuadratureRule& rule, double r,
                      double slip, double cos_f, double z0, double theta_f, double sin_f,
                      double j_f, const RutState& out, double ku_out, double theta_r) {
  const double theta_hi = -theta_f;
  if (theta_hi - theta_r <= 0.0) return;
  const double sin_a = -sin_f;
  SegmentPoints p;
  PlaceOnArc(rule, r, theta_r, theta_hi, false, false, &p);
  SinCos(soil.vector_math, &p);
  for (std::size_t q = 0; q < p.n; ++q) {
    const double z = z0 - r * (cos_f - p.cos_t[q]);
    p.sigma[q] = ReloadingPressure(out, ku_out, soil.path.plastic, z);
    p.j[q] = ArcShearDisplacement(r, slip, theta_hi, sin_a, j_f, p.theta[q], p.sin_t[q]);
  }
  TreadShears(soil, p.sigma, p.j, p.tau, p.n);
  AddArcPoints(s, p);
}

/// Rear region [lo, hi] of the Wong-Reece distribution on a rigid contour
/// (W2b): the stress of the front region at the equivalent angle, the shear
/// displacement of the actual angle. With `exit_singular` the substitution
/// theta = lo + (hi - lo) t^2 removes the z^n (n < 1) derivative singularity
/// at the exit theta_2, which the mapping sends to the entry.
void IntegrateWongReeceRear(Sums* s, const ContactSoil& soil, const QuadratureRule& rule, double r,
                            double slip, double z0, double theta_e, double sin_e, double theta_m,
                            double theta_2, double lo, double hi, bool exit_singular) {
  if (hi - lo <= 0.0) return;
  SegmentPoints p;
  PlaceOnArc(rule, r, lo, hi, false, exit_singular, &p);
  SinCos(soil.vector_math, &p);
  for (std::size_t q = 0; q < p.n; ++q) {
    p.sigma[q] = WongReeceNormalStress(soil.path, r, z0, theta_e, theta_m, theta_2, p.theta[q]);
    p.j[q] = ArcShearDisplacement(r, slip, theta_e, sin_e, 0.0, p.theta[q], p.sin_t[q]);
  }
  TreadShears(soil, p.sigma, p.j, p.tau, p.n);
  AddArcPoints(s, p);
}

// The integrals per unit width `s` times the width b [m], and the angles of
// the contact, into `out` (both distributions, W2 and W2b).
void StoreForces(const Sums& s, double b, double theta_e, double theta_r, ContactIntegrals* out) {
  out->vertical_N = b * s.vertical;
  out->thrust_N = b * s.thrust;
  out->compaction_N = b * s.compaction;
  out->shear_N = b * s.shear;
  out->entry_angle_rad = theta_e;
  out->rear_angle_rad = theta_r;
}

// The contour's angles (W2): theta_f where the flat ends (cos theta_f =
// (r - delta)/r), and where the contour circle is at the depths of the
// entry (the soil surface), the exit (the rebound depth) and the kink (the
// previous rut's bottom), each from cos = cos_f - (z0 - z)/r (pi/2 where
// the circle does not reach the depth above its centre), with
// the sines of theta_f and of the entry. The vector path takes the four
// arccosines in one call and each sine as sqrt((1 - c)(1 + c)), the same
// values to an ulp or two (MODEL.md W8, "Vector evaluation").
struct ContourAngles {
  double theta_f = 0.0, sin_f = 0.0;
  double theta_e = 0.0, sin_e = 0.0;  ///< the entry, at least theta_f
  bool hub_reached = false;           ///< the circle does not reach the surface
  double theta_r_abs = 0.0;           ///< the exit's |angle|, at least theta_f
  double theta_zu = 0.0;              ///< the kink (theta_f without one)
};

inline double CosAtDepth(double r, double cos_f, double z0, double z) {
  return cos_f - (z0 - z) / r;
}

// Sine of the angle of cosine c in [0, 1] (c <= 0: the angle pi/2).
inline double SineOfCosine(double c) { return c <= 0.0 ? 1.0 : std::sqrt((1.0 - c) * (1.0 + c)); }

ContourAngles FindContourAngles(bool vector, double r, double cos_f, double z0, double surface_m,
                                double exit_depth_m, bool kink, double zu_m) {
  ContourAngles a;
  const double c_f = std::min(cos_f, 1.0);
  const double c_e = CosAtDepth(r, cos_f, z0, surface_m);
  const double c_r = CosAtDepth(r, cos_f, z0, exit_depth_m);
  const double c_zu = kink ? CosAtDepth(r, cos_f, z0, zu_m) : c_f;
  a.hub_reached = c_e <= 0.0;
  double theta[4];
  if (vector) {
    // acos(0) = pi/2 stands in where c <= 0 (set exactly below)
    const double c[4] = {c_f, std::clamp(c_e, 0.0, 1.0), std::clamp(c_r, 0.0, 1.0),
                         std::clamp(c_zu, 0.0, 1.0)};
    VectorAcos(c, theta, 4);
  } else {
    theta[0] = std::acos(c_f);
    theta[1] = std::acos(std::min(c_e, 1.0));
    theta[2] = std::acos(std::min(c_r, 1.0));
    theta[3] = kink ? std::acos(std::min(c_zu, 1.0)) : theta[0];
  }
  a.theta_f = theta[0];
  a.sin_f = vector ? SineOfCosine(c_f) : std::sin(a.theta_f);
  const double theta_e = c_e <= 0.0 ? 0.5 * M_PI : theta[1];
  if (theta_e > a.theta_f) {
    a.theta_e = theta_e;
    a.sin_e = vector ? SineOfCosine(c_e) : std::sin(theta_e);
  } else {
    a.theta_e = a.theta_f;
    a.sin_e = vector ? a.sin_f : std::sin(a.theta_f);
  }
  a.theta_r_abs = std::max(c_r <= 0.0 ? 0.5 * M_PI : theta[2], a.theta_f);
  a.theta_zu = !kink ? a.theta_f : c_zu <= 0.0 ? 0.5 * M_PI : theta[3];
  return a;
}

}  // namespace

double WongReeceNormalStress(const SoilPath& path, double radius_m, double sinkage_m,
                             double theta_e_rad, double theta_m_rad, double theta_2_rad,
                             double theta_rad) {
  const double at = theta_rad >= theta_m_rad ? theta_rad
                                             : WongReeceEquivalentAngle(theta_rad, theta_e_rad,
                                                                        theta_m_rad, theta_2_rad);
  return path.Pressure(sinkage_m - radius_m * (1.0 - std::cos(at)));
}

TERRAMOB_POINT_VALUES_BEGIN
double FlatSectionThrust(const ContactSoil& soil, double width_m, double length_m,
                         double pressure_Pa, double j0_m, double slip, const QuadratureRule& rule) {
  const std::size_t n = PointsOf(rule);
  PointValues sigma, j, tau;
  for (std::size_t q = 0; q < n; ++q) {
    const double x = length_m * rule.nodes[q];
    sigma.v[q] = pressure_Pa;
    j.v[q] = j0_m + slip * x;
  }
  TreadShears(soil, sigma.v, j.v, tau.v, n);
  double sum = 0.0;
  for (std::size_t q = 0; q < n; ++q) sum += rule.weights[q] * tau.v[q];
  return width_m * length_m * sum;
}
TERRAMOB_POINT_VALUES_END

ContactIntegrals IntegrateContact(const ContactShape& shape, const ContactSoil& soil,
                                  const QuadratureRule& rule) {
  ContactIntegrals out;
  const double r = shape.radius_m, z0 = shape.sinkage_m, i = shape.slip;
  const double cos_f = (r - shape.deflection_m) / r;
  const SoilPath& path = soil.path;

  // Soil state left behind (T2): unloading begins at the deepest point.
  const double p0 = path.Pressure(z0);
  out.rut_out = z0 > path.rut.zu_m ? RutState{z0, p0} : path.rut;
  const double ku_out =
      path.plastic ? 0.0 : AdmissibleUnloadingStiffness(soil.k0, soil.Au, out.rut_out, soil.n_max);
  out.residual_rut_m = ReboundDepth(out.rut_out, ku_out, path.plastic);

  // Entry point (W2): where the contour meets the soil surface; exit: where
  // it leaves the rebound depth; the kink of the path at the previous rut
  // bottom, where there is one.
  const double zu_in = path.rut.zu_m;
  const bool kink = !path.rut.IsVirgin() && zu_in > path.surface_m && zu_in < z0;
  const ContourAngles angles =
      FindContourAngles(soil.vector_math, r, cos_f, z0, path.surface_m,
                        std::max(out.residual_rut_m, path.surface_m), kink, zu_in);
  const double theta_f = angles.theta_f, sin_f = angles.sin_f;
  const double theta_e = angles.theta_e, sin_e = angles.sin_e;
  const double theta_zu = angles.theta_zu;
  const double theta_r = -angles.theta_r_abs;
  const double l_f = 2.0 * r * sin_f;
  out.hub_reached = angles.hub_reached;

  Sums s;
  // Front arc down to theta_lo, split at the previous rut bottom where the
  // path has a kink (angle theta_zu; theta_lo when there is none).
  auto front_arc = [&](double theta_lo) {
    if (kink) {
      const double split = std::clamp(theta_zu, theta_lo, theta_e);
      IntegrateFrontArc(&s, soil, rule, r, i, cos_f, z0, theta_e, sin_e, split, theta_e, true);
      IntegrateFrontArc(&s, soil, rule, r, i, cos_f, z0, theta_e, sin_e, theta_lo, split, false);
    } else {
      IntegrateFrontArc(&s, soil, rule, r, i, cos_f, z0, theta_e, sin_e, theta_lo, theta_e, true);
    }
  };
  if (soil.wong_reece && shape.deflection_m <= 0.0) {
    // W2b: front region [theta_m, theta_e], rear region [theta_r, theta_m]
    // mapped onto it; the kink maps to theta_k (theta* (theta_k) = theta_zu).
    const double theta_m =
        WongReeceMaxStressAngle(soil.wong_reece_coefficients, i, theta_e, theta_r);
    front_arc(theta_m);
    double theta_k = theta_r;
    if (kink && theta_zu > theta_m && theta_zu < theta_e) {
      theta_k = theta_r + (theta_e - theta_zu) * (theta_m - theta_r) / (theta_e - theta_m);
    }
    IntegrateWongReeceRear(&s, soil, rule, r, i, z0, theta_e, sin_e, theta_m, theta_r, theta_r,
                           theta_k, true);
    IntegrateWongReeceRear(&s, soil, rule, r, i, z0, theta_e, sin_e, theta_m, theta_r, theta_k,
                           theta_m, theta_k <= theta_r);
    StoreForces(s, shape.width_m, theta_e, theta_r, &out);
    out.contact_length_m = r * (theta_e - theta_r);
    out.max_pressure_Pa = path.Pressure(z0 - r * (1.0 - std::cos(theta_m)));
    out.max_stress_angle_rad = theta_m;
    return out;
  }
  front_arc(theta_f);
  // Flat section (elastic mode): uniform pressure p(z0) = pg, j = j_B + i x.
  const double j_b = ArcShearDisplacement(r, i, theta_e, sin_e, 0.0, theta_f, sin_f);
  if (l_f > 0.0) {
    const double flat_thrust = FlatSectionThrust(soil, 1.0, l_f, p0, j_b, i, rule);
    s.vertical += p0 * l_f;
    s.thrust += flat_thrust;
    s.shear += flat_thrust;
  }
  IntegrateRearArc(&s, soil, rule, r, i, cos_f, z0, theta_f, sin_f, j_b + i * l_f, out.rut_out,
                   ku_out, theta_r);

  StoreForces(s, shape.width_m, theta_e, theta_r, &out);
  out.flat_length_m = l_f;
  out.contact_length_m = r * (theta_e - theta_f) + l_f + r * (-theta_f - theta_r);
  out.max_pressure_Pa = p0;
  return out;
}

}  // namespace terramob
