#pragma once
/// The state of one wheel at steady state (MODEL.md W7) and its status.

#include "terramob/laws/repetitive_loading.hpp"

namespace terramob {

/// The tire's mode (MODEL.md W1, T6).
enum class WheelMode {
  kRigid,        ///< undeformed circle: largest pressure <= pg
  kElastic,      ///< deflected, flat section at pressure pg
  kHardSurface,  ///< rigid surface (T6): no sinkage
  kConeIndex,    ///< closed-form cone-index relation (MODEL.md C4), no contact integrals
};

/// A physical outcome, never an exception (MODEL.md W1-W7).
enum class WheelStatus {
  kOk,
  kImmobilisedHub,    ///< sinkage reached the hub (>= r) before the load was carried
  kImmobilisedBelly,  ///< sinkage reached the ground clearance
  kNotConverged,      ///< the vertical balance was not met within the iteration limit
};

const char* ToString(WheelMode mode);
const char* ToString(WheelStatus status);

struct WheelResult {
  WheelMode mode = WheelMode::kRigid;
  WheelStatus status = WheelStatus::kOk;
  double load_N = 0.0;            ///< [N] vertical load Wz
  double slip = 0.0;              ///< [-] slip i
  double sinkage_m = 0.0;         ///< [m] z0, deepest point below the original surface
  double entry_angle_rad = 0.0;   ///< [rad] theta_e (W2)
  double rear_angle_rad = 0.0;    ///< [rad] theta_r <= 0, where the rebounding soil leaves the tire
  double contact_length_m = 0.0;  ///< [m] length of the contact along the contour
  double deflection_m = 0.0;      ///< [m] tire deflection delta (0 when rigid)
  double thrust_N = 0.0;          ///< [N] F = b int tau cos(beta) ds (W4)
  double compaction_resistance_N = 0.0;  ///< [N] Rc = b int sigma sin(beta) ds (W4)
  double flexing_resistance_N = 0.0;     ///< [N] R_f (W5); hard surface: f_rr Wz
  double bulldozing_resistance_N = 0.0;  ///< [N] R_b (W6)
  double resistance_N = 0.0;             ///< [N] R = Rc + R_f + R_b
  double drawbar_N = 0.0;                ///< [N] DP_w = F - R
  double torque_Nm = 0.0;                ///< [N m] T = r_e b int tau ds (W4)
  double max_pressure_Pa = 0.0;          ///< [Pa] largest normal pressure on the contact
  RutState rut;                          ///< (zu, pu) left for the next wheel (W7)
  double residual_rut_m = 0.0;           ///< [m] ze, rut depth after rebound (T2)
  int evaluations = 0;                   ///< contact integral evaluations used
  /// [N/m] dFz/d(unknown) at the solution (unknown: z0 rigid, delta elastic),
  /// for warm starts; 0 when unknown.
  double balance_slope = 0.0;
  /// [N] Fz, the vertical force the contact carries at the solution: Wz
  /// within the vertical tolerance. A warm start from this wheel takes its
  /// Newton step from Fz, not Wz (MODEL.md W8, "Warm starts").
  double vertical_N = 0.0;
};

}  // namespace terramob
