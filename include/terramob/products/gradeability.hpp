#pragma once
/// Gradeability of a vehicle on a terrain (FORMATS.md P2), two ways side by side:
///
/// (a) the NWVPM rule: the drawbar-pull coefficient DP/W on level ground at
///     slip i is the steepest grade (tan alpha) climbable at that slip, so
///     grade = 100 DP/W [%], alpha = atan(DP/W). Reported as computed, also
///     when negative (DP < 0 on level ground: the vehicle needs a downhill
///     of that grade to hold the slip).
/// (b) the equilibrium gradeability: the largest slope alpha (uphill
///     positive) at which the V3 equilibrium with DP = 0 exists at a slip
///     <= the limit, with load transfer, sinkage and multi-pass ruts
///     recomputed on the slope (VehicleModel::Solve(slip, alpha)). When
///     DP < 0 on level ground this slope is negative (downhill): it is still
///     "the largest slope", so (a) and (b) keep the same sign.
///
/// Search for (b). D(alpha) = max over slips i <= limit of DP(i, alpha)/W
/// (slope_hold.hpp: the slips searched, and the one definition of holding a
/// slope that Go/NoGo shares) falls with alpha (the grade resistance
/// W sin(alpha) grows, the normal load W cos(alpha) shrinks), so the
/// gradeability is the root of D: the rule's atan(DP/W) is the first guess
/// (exact on a hard surface with friction only, where load transfer does
/// not change the sum of the wheel loads: see tests/gradeability_test.cpp);
/// while D keeps its sign, the secant through (0, D(0)) and the last probe
/// is extrapolated a little past the root; the bracket is then solved with
/// Brent's method (root_finding.hpp). A slope at which no slip <= limit is
/// mobile (immobilised, axle lift-off by the slope itself, not converged)
/// counts as not climbable, so when such a region begins before the
/// traction limit the answer is its edge (to angle_tolerance_rad) and
/// `reason` names it. Before that search, where the limit alone is searched
/// and its state is mobile, the slope itself is taken as V3's unknown with
/// the drawbar held at 0 (products/zero_drawbar_grade.hpp; docs/MODEL.md V3,
/// "Gradeability with the slope as the unknown"): one residual a step,
/// usually 3, instead of a V3 solve a probe; the search above decides
/// wherever that cannot.
/// Cost: 2 Solve calls on level ground plus typically 3 SolveAtDrawbar
/// residuals on slopes (2-3 Solve calls where the bracketed search
/// decides), warm started from the nearest state; 3 calls in all on a
/// friction-only hard surface (one residual on the slope). The edge of an
/// immobilised or lift-off region costs about 20 more (bisection across
/// the jump of D). Thread-safe (the model is const).

#include <string>

#include "terramob/products/slope_hold.hpp"
#include "terramob/vehicle/vehicle_solver.hpp"

namespace terramob {

struct GradeabilityResult {
  double slip_limit = 0;             ///< [-] the slip limit asked for
  double grade_rule_pct = 0;         ///< [%] (a) 100 DP/W on level ground at the slip limit
  double grade_rule_deg = 0;         ///< [deg] (a) atan(DP/W)
  double grade_equilibrium_pct = 0;  ///< [%] (b) 100 tan(alpha) of the steepest slope
  double grade_equilibrium_deg = 0;  ///< [deg] (b) alpha, uphill positive
  /// The status of (b): kOk when it is an answer. Otherwise (b) is 0: no
  /// slip up to the limit is mobile on level ground (the status of the
  /// level state at the limit: immobilised, not converged), or a vehicle
  /// mobile on level ground with DP < 0 becomes immobilised going downhill
  /// before DP reaches 0 (the immobilised status), or a slope solve did not
  /// converge (kNotConverged).
  VehicleStatus status = VehicleStatus::kOk;
  /// The status of (a), the level state at the slip limit: kOk when it is
  /// an answer, else (a) is 0. It may fail while (b) is an answer: a vehicle
  /// immobilised at the limit slip by slip sinkage (T5) that moves at a
  /// lower slip holds a slope by (b) (slope_hold.hpp).
  VehicleStatus rule_status = VehicleStatus::kOk;
  /// What limits (b): "traction" (DP reaches 0 at the slip limit),
  /// "immobilised-hub", "immobilised-belly", "axle-lift-off" (that state
  /// begins on a gentler slope than the traction limit), "not-converged",
  /// or "slope-bound" (D keeps its sign up to +-GradeabilityOptions::max_slope_deg, the search
  /// range, which is then the reported grade).
  std::string reason;
  int solves = 0;  ///< VehicleModel::Solve / SolveAtDrawbar calls used
};

/// Both gradeabilities at `slip_limit` (FORMATS.md P2). Throws InputError unless
/// slip_limit is in (0, 1]. Never throws for a physical outcome and never
/// returns NaN: the status and reason say what happened.
GradeabilityResult ComputeGradeability(const VehicleModel& model, double slip_limit,
                                       const GradeabilityOptions& options = {});

/// The same from the level-ground state at the slip limit, as
/// SolveGoNoGoLevel (go_nogo.hpp) or SolveWithoutHitchLiftOff(model, limit,
/// 0) gives it (saves that solve when the caller has it; `solves` then
/// counts only the further calls). Throws InputError unless level.slope_rad
/// is 0 and level.slip is in (0, 1].
GradeabilityResult ComputeGradeability(const VehicleModel& model, const VehicleState& level,
                                       const GradeabilityOptions& options = {});

/// The same from the level states of the slope-hold definition (from
/// ChooseSlopeHoldSlips or SolveGoNoGoLevel, go_nogo.hpp, on the same model
/// with the same options), so that the gradeability and the Go/NoGo
/// verdicts of one terrain judge slopes from the same states. `solves`
/// counts only the further calls.
GradeabilityResult ComputeGradeability(const VehicleModel& model, const SlopeHoldLevel& level,
                                       const GradeabilityOptions& options = {});

}  // namespace terramob
