#pragma once
/// Shear stress-displacement laws (SPEC T3, T4). SI: stresses [Pa], j [m].

#include <cmath>

namespace terramob {

/// Janosi-Hanamoto shear s = (c + p tan(phi)) (1 - exp(-|j|/K)) sign(j)
/// (SPEC T3; Janosi and Hanamoto 1961). The sign follows the shear
/// displacement so that a skidding wheel (j < 0) is braked.
/// c [Pa], tan_phi [-], K [m] > 0, p [Pa] >= 0.
inline double JanosiHanamotoShear(double c_Pa, double tan_phi, double K_m, double p_Pa,
                                  double j_m) {
  const double s_max = c_Pa + p_Pa * tan_phi;
  const double mobilised = -std::expm1(-std::fabs(j_m) / K_m);
  return std::copysign(s_max * mobilised, j_m);
}

/// Parameters of one Janosi-Hanamoto law.
struct ShearLaw {
  double cohesion_Pa = 0.0;      ///< [Pa] c (soil-soil) or ca (rubber-soil adhesion)
  double tan_friction = 0.0;     ///< [-] tan(phi) or tan(phi_r)
  double shear_modulus_K_m = 0;  ///< [m] K or K_r, > 0
  double Stress(double p_Pa, double j_m) const {
    return JanosiHanamotoShear(cohesion_Pa, tan_friction, shear_modulus_K_m, p_Pa, j_m);
  }
};

/// Tread shear s = a s_rubber + (1 - a) s_soil (SPEC T4), a = lug/carcass
/// area ratio in [0, 1]. Without rubber-soil data the caller passes a = 0.
inline double TreadShear(const ShearLaw& soil, const ShearLaw& rubber, double lug_ratio_a,
                         double p_Pa, double j_m) {
  const double s_soil = soil.Stress(p_Pa, j_m);
  if (lug_ratio_a <= 0.0) return s_soil;
  return lug_ratio_a * rubber.Stress(p_Pa, j_m) + (1.0 - lug_ratio_a) * s_soil;
}

}  // namespace terramob
