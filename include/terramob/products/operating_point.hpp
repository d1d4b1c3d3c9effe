#pragma once
/// The operating point of a self-propelled vehicle on a slope at a given
/// aerodynamic drag (docs/MODEL.md S3): the slip i* at which the vehicle,
/// its hitch free, balances the drag F_a along the path,
///   g(i) = sum F - sum R - W sin(alpha) - F_a = 0
/// (VehicleModel::SolveWithPathForce), and the wheel force it needs there,
///   F_req = sum_k n_k T_k / r_e,k   (all tires; T_k the wheel torque).
/// g rises with slip (thrust does not fall with slip without slip sinkage,
/// docs/MODEL.md section 7), so i* is bracketed in [kSkidSlip, slip limit]:
///   - g(limit) < 0: no slip at or below the limit carries the drag:
///     traction-limited (the `traction` verdict at F_a = 0);
///   - g(kSkidSlip) > 0: downhill, the largest braking traction (the wheels
///     at the skid limit) cannot hold the vehicle: the `braking` verdict;
///   - otherwise Brent's method (root_finding.hpp) on g to
///     kOperatingPointTol W; on a bracket of positive slips in the variable
///     t = 1 - exp(-i / 0.15), in which g is nearly linear (fewer solves,
///     the same root). i* < 0 means the wheels brake (F_req < 0).
/// Below zero slip the bracket steps down (-0.05, -0.15, -0.35, -0.75, -1)
/// and halves a step that ends where the vehicle is not mobile toward the
/// last mobile state (docs/MODEL.md S5, "Downhill"). A state that is not
/// mobile at a slip the search needs (immobilised, axle lift-off, not
/// converged) ends the search with that status.
/// Thread-safe (the model is const); `work` carries the wheel states of the
/// last solve, which warm-start the next one (a value per thread).

#include "terramob/vehicle/vehicle_solver.hpp"

namespace terramob {

/// [-] the skid limit of braking: slip -1, the wheels turning at half the
/// ground speed (omega r_e = v / 2), the lower end of the free-rolling slip
/// search of the vehicle solver too.
inline constexpr double kSkidSlip = -1.0;
/// [-] tolerance on g / W at the operating point: 1e-8 W = 0.5 mN for the
/// FED-Alpha, so that F_req and the speed carry about 1e-7 relative error
/// even where F_req is only the rolling resistance (0.015 W).
inline constexpr double kOperatingPointTol = 1e-8;

enum class OperatingPointStatus {
  kOk,         ///< i* found in [kSkidSlip, slip limit]
  kTraction,   ///< g(slip limit) < 0
  kBraking,    ///< g(kSkidSlip) > 0
  kNotMobile,  ///< a state the search needed is not mobile: see `vehicle_status`
};

struct OperatingPoint {
  OperatingPointStatus status = OperatingPointStatus::kOk;
  VehicleStatus vehicle_status = VehicleStatus::kOk;  ///< of the state that ended the search
  double slip = 0.0;                                  ///< [-] i*
  double wheel_force_N = 0.0;                         ///< [N] F_req (negative: braking)
  double drag_N = 0.0;                                ///< [N] F_a balanced
  /// [N] dg/di near i* (the secant of the last two solves), for warm starts;
  /// 0 when unknown.
  double dg_dslip = 0.0;
  /// [N] dF_req/di over the same secant (0 when dg_dslip is unknown): with
  /// dg_dslip, how F_req follows the drag, dF_req/dF_a = dforce_dslip / dg_dslip.
  double dforce_dslip = 0.0;
  int solves = 0;  ///< SolveWithPathForce calls made
  /// Their wheel work: VehicleState::wheel_evaluations summed over them.
  long wheel_work = 0;

  bool ok() const { return status == OperatingPointStatus::kOk; }
};

/// The operating point at drag `drag_N` acting at `drag_height_m` on slope
/// `slope_rad` (uphill positive) with slips up to `slip_limit` in (0, 1].
/// `work` (optional) is reused between calls: pass the same state for a
/// sequence of nearby solves. `near` (optional), the operating point of a
/// nearby drag on the same slope: its slip is tried first and, with its
/// dg/di, up to three secant steps look for a bracket close to it before the
/// full one is searched; a warm solve met at its first trial keeps the
/// derivatives of `near`. `drawbar_at_limit_N` (optional), for a cold
/// search: a value with the sign of g(slip limit) that stands for it in the
/// bracket instead of a solve there (the DP of the V3 state at the limit on
/// this slope, which has that sign at zero drag: docs/MODEL.md S3; a
/// negative value means traction-limited). None of these changes the
/// answer beyond the tolerance. `tolerance` [-] is the one on g / W
/// (kOperatingPointTol unless the caller needs the point only as a start,
/// speed_made_good.cpp); the traction and braking verdicts compare the
/// bracket's ends with kOperatingPointTol whatever it is (a first trial
/// within `tolerance` of the root ends the search before them, which can
/// only hide a verdict where g is within `tolerance` of 0 at that slip).
OperatingPoint SolveOperatingPoint(const VehicleModel& model, double slope_rad, double drag_N,
                                   double drag_height_m, double slip_limit,
                                   VehicleState* work = nullptr,
                                   const OperatingPoint* near = nullptr,
                                   const double* drawbar_at_limit_N = nullptr,
                                   double tolerance = kOperatingPointTol);

/// F_req = sum_k n_k T_k / r_e,k [N] of a state.
double RequiredWheelForce(const VehicleModel& model, const VehicleState& state);

}  // namespace terramob
