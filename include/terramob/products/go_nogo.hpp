#pragma once
/// Slope Go/NoGo per terrain unit (FORMATS.md P3): a terrain unit is a
/// terrain and a slope. Two verdicts side by side:
///   - rule (NWVPM): (DP/W)_slope = (DP/W)_level,i - slope/100, with
///     (DP/W)_level,i the V3 coefficient on level ground at the slip limit i
///     (default 90 %); GO when >= 0 and that level state is mobile;
///   - equilibrium: GO when some slip up to the limit holds the slope
///     (slope_hold.hpp, the definition the equilibrium gradeability uses):
///     (DP/W)_slope is D(alpha), the largest DP/W over the slips searched of
///     the V3 states on the slope itself (load transfer, sinkage and ruts
///     recomputed there); GO when >= 0 and some such state is mobile. So a
///     slope is GO by this verdict exactly when it is not steeper than the
///     equilibrium gradeability at the same limit (gradeability.hpp).
/// Both coefficients come from SolveWithoutHitchLiftOff (slope_hold.hpp):
/// a pull that would lift an axle through the hitch is taken with the axle
/// loads at DP = 0, so a surplus of traction is never reported as NoGo.
/// The verdicts are independent: the rule uses the level state at the limit
/// only, the equilibrium the slope states only.
///
/// margin [-] = min(dp_coeff_slope_rule, dp_coeff_slope_equilibrium), capped
/// at 0 when either state is not mobile: margin > 0 means both verdicts are
/// GO with that DP/W to spare; margin < 0 means at least one is NOGO, by
/// that DP/W; margin = 0 with an immobilised or not-converged unit.
///
/// Cost: the level states once per terrain (SolveGoNoGoLevel: the solve at
/// the limit and one at limit - 0.02 that finds whether DP peaks below the
/// limit, plus a slip grid when it does), then one VehicleModel::Solve per
/// slip searched on the slope (one, unless DP peaks below the limit), warm
/// started from the level states. No allocation besides the solves' own;
/// the reason is a static string. Thread-safe.

#include <cstddef>

#include "terramob/products/slope_hold.hpp"
#include "terramob/products/vci_go_nogo.hpp"
#include "terramob/vehicle/vehicle_solver.hpp"

namespace terramob {

/// [-] default slip limit of the NWVPM Go/NoGo rule (FORMATS.md P3: 90 % slip).
inline constexpr double kGoNoGoSlip = 0.9;

struct GoNoGoResult {
  double dp_coeff_level = 0;              ///< [-] DP/W on level ground at the slip limit
  double dp_coeff_slope_rule = 0;         ///< [-] NWVPM: dp_coeff_level - slope/100
  bool go_rule = false;                   ///< rule coefficient >= 0 and level state mobile
  double dp_coeff_slope_equilibrium = 0;  ///< [-] D(alpha): best DP/W on the slope (slope_hold.hpp)
  bool go_equilibrium = false;            ///< some slip up to the limit holds the slope
  double margin = 0;                      ///< [-] see the header comment
  /// "" when both verdicts are GO; otherwise why the first NOGO (rule, then
  /// equilibrium): "immobilised-hub", "immobilised-belly", "axle-lift-off"
  /// (the slope itself lifts an axle), "not-converged", or "traction" (a
  /// negative coefficient). A static string: never freed, never allocated.
  const char* reason = "";
  /// The first non-kOk status of the level state at the limit (rule) and
  /// of the slope states (equilibrium: kOk when some slip is mobile); kOk
  /// when both are mobile.
  VehicleStatus status = VehicleStatus::kOk;
  /// The vehicle-cone-index verdict of the unit (MODEL.md C3), a verdict of
  /// its own that enters neither margin nor reason nor status. Filled by a
  /// run over units that knows the vehicle's mobility index (RunGoNoGo,
  /// io/gonogo_run.hpp); EvaluateGoNoGo leaves it not applicable.
  VciGoNoGoResult vci;
  /// The slope state's own status (the equilibrium verdict's), also when
  /// the level state is not mobile.
  VehicleStatus status_equilibrium = VehicleStatus::kOk;
};

/// The level-ground states at `slip_limit` that every unit of one terrain
/// shares (ChooseSlopeHoldSlips from the state at the limit). Pre:
/// slip_limit in (0, 1].
SlopeHoldLevel SolveGoNoGoLevel(const VehicleModel& model, double slip_limit = kGoNoGoSlip);

/// The same, started from `near`: a mobile level state of the same vehicle
/// at the same slip on a nearby terrain (a Monte Carlo sample starts from
/// its unit's nominal state). Its DP and V3 slope start V3, its wheels start
/// the wheel solves (MODEL.md V3, "Warm start from a nearby terrain"): the
/// same states within the V3 and vertical tolerances, in fewer evaluations.
/// A `near` that is not mobile is not used.
SlopeHoldLevel SolveGoNoGoLevel(const VehicleModel& model, double slip_limit,
                                const VehicleState& near);

/// Go/NoGo of the unit (terrain of `model`, slope_pct [%], uphill positive,
/// 100 tan(alpha)) at `slip_limit`. Throws InputError unless slip_limit is in
/// (0, 1] and |slope_pct| < kMaxGoNoGoSlopePct.
GoNoGoResult EvaluateGoNoGo(const VehicleModel& model, double slope_pct,
                            double slip_limit = kGoNoGoSlip);

/// The same with the level states given (from SolveGoNoGoLevel on the same
/// model, at the slip limit wanted): one Solve per slip searched.
GoNoGoResult EvaluateGoNoGo(const VehicleModel& model, const SlopeHoldLevel& level,
                            double slope_pct);

/// The same, also giving in *slope_state the V3 state on the slope at the
/// slip limit (the level state itself on level ground) when the limit is
/// among the slips searched; otherwise a state with status kNotConverged.
/// ComputeSpeedMadeGood takes it for its walking-speed verdict
/// (speed_made_good.hpp), so that the two share one solve.
GoNoGoResult EvaluateGoNoGo(const VehicleModel& model, const SlopeHoldLevel& level,
                            double slope_pct, VehicleState* slope_state);

/// [%] bound on |slope_pct|: 1000 % = 84.3 deg.
inline constexpr double kMaxGoNoGoSlopePct = 1000.0;

/// One unit of a batch: a model (shared by all units on one terrain) and a slope.
struct GoNoGoCase {
  const VehicleModel* model = nullptr;
  double slope_pct = 0.0;  ///< [%] uphill positive
};

/// Evaluates cases[k] into results[k], k < count, on `threads` std::threads
/// (<= 0: std::thread::hardware_concurrency()). The level state is solved
/// once per distinct model. Results are in the order of the cases and do not
/// depend on the thread count. Pre: every model non-null and alive for the
/// call; results has room for count. Throws InputError as EvaluateGoNoGo.
void EvaluateGoNoGoBatch(const GoNoGoCase* cases, std::size_t count, double slip_limit, int threads,
                         GoNoGoResult* results);

}  // namespace terramob
