#pragma once
/// When a vehicle holds a slope (FORMATS.md P2b, P3): the one definition behind
/// the equilibrium gradeability (gradeability.hpp) and the equilibrium
/// Go/NoGo verdict (go_nogo.hpp).
///
///   A slope alpha is held (GO) when some slip up to the limit holds it: a
///   V3 equilibrium on the slope at a slip <= the limit is mobile (status
///   kOk) with DP >= 0.
///
/// D(alpha) = max over slips i <= limit of DP(i, alpha)/W over the mobile
/// states is the margin of that definition: held iff D(alpha) >= 0. The
/// equilibrium gradeability is the largest alpha with D(alpha) >= 0, so a
/// slope is GO exactly when it is not steeper than the equilibrium
/// gradeability (where D falls with alpha; see gradeability.hpp).
///
/// Slips searched. Without slip sinkage (T5, n1 = 0) thrust does not fall
/// with slip (MODEL.md H1, tested for the KRC soils) and DP peaks at the limit,
/// so D is DP at the limit. The model does not expose n1, so this is checked
/// on level ground with one more solve at limit - slip_check_step (decided
/// in the usual case by that solve's first V3 residual, MODEL.md V3, "Slope
/// hold's check"): if DP there is larger by more than drawbar_tolerance, DP
/// peaks below the limit (slip sinkage) and a grid of slip_grid_points
/// slips in (0, limit] finds the level peak i*; on a slope D is then the
/// best DP of the grid slips i* - h, i*, i* + h (h the grid step). DP is flat at its peak, so the
/// peak slip moving within one step changes D only to second order in h. When the level state at
/// the limit is not mobile (immobilised, e.g. by slip sinkage at high slip), the grid is searched
/// the same way: a slope the vehicle holds at a lower slip is held. With no mobile grid state the
/// limit alone is kept (nothing holds any slope).
///
/// Drawbar lift-off: a V3 state whose drawbar pull lifts an axle through the
/// hitch (DP h_d large, e.g. mu > 1.5 on pavement) is replaced by the state
/// with the axle loads taken at DP = 0 (SolveWithoutHitchLiftOff): at the
/// DP = 0 equilibrium that holding a slope needs, the hitch carries nothing.

#include <vector>

#include "terramob/vehicle/vehicle_solver.hpp"

namespace terramob {

/// The tuning of the slope search (the slips searched here; the root in
/// slope of gradeability.hpp), with its defaults.
struct GradeabilityOptions {
  /// [deg] slopes searched for the equilibrium gradeability:
  /// [-max_slope_deg, max_slope_deg]; the answer "slope-bound" when D keeps
  /// its sign up to it.
  double max_slope_deg = 85.0;
  /// [-] slip step below the limit used to detect a DP peak below the limit.
  double slip_check_step = 0.02;
  /// Slips of the grid (0, limit] searched when DP peaks below the limit or
  /// the limit's state is not mobile.
  int slip_grid_points = 10;
  /// [-] tolerance on D(alpha) = DP/W at the root: 1e-5, i.e. a grade error
  /// of about 1e-3 % (dD/dalpha is about -1 per rad); ten times the V3
  /// tolerance.
  double drawbar_tolerance = 1e-5;
  /// [rad] bracket width at which the root search for alpha stops.
  double angle_tolerance_rad = 1e-6;
};

/// Throws InputError naming the field (GradeabilityOptions::max_slope_deg,
/// ...) when an option is out of range.
void Validate(const GradeabilityOptions& options);

/// The level-ground states a slope is judged from at one slip limit (one
/// per model, shared by every slope on it).
struct SlopeHoldLevel {
  double slip_limit = 0.0;          ///< [-] the limit
  VehicleState at_limit;            ///< the level state at the limit (the NWVPM rule's)
  std::vector<double> slips;        ///< [-] the slips D is evaluated at (the limit alone, or 3)
  std::vector<VehicleState> level;  ///< their level-ground states (warm starts)
  int solves = 0;  ///< VehicleModel::Solve / SolveAtDrawbar calls made for the choice
};

/// [-] The largest V3 residual slope dg/dDP at which one residual g(DP)
/// bounds the equilibrium: |DP_eq - DP| = |g| / |dg/dDP| <= 2 |g| (MODEL.md
/// V3, "Slope hold's check" and "Gradeability with the slope as the
/// unknown"), the limit state's own slope standing for the slope near it.
/// The slope-hold check and the zero-drawbar gradeability
/// (products/zero_drawbar_grade.hpp) are taken only below it.
constexpr double kMaxBoundingResidualSlope = -0.5;

/// Chooses the slips (header) from the level state at the limit, as
/// SolveWithoutHitchLiftOff(model, limit, 0) gives it. Pre:
/// at_limit.slope_rad == 0. Cost: one solve (the check) when DP peaks at the
/// limit; 10 more when it peaks below it or the limit's state is not mobile.
SlopeHoldLevel ChooseSlopeHoldSlips(const VehicleModel& model, const VehicleState& at_limit,
                                    const GradeabilityOptions& options = {});

/// D(alpha) and what it comes from.
struct SlopeHold {
  double dp_coeff = 0.0;  ///< [-] D(alpha); with no mobile state: that of the limit's state
  bool mobile = false;    ///< some slip gave a mobile (kOk) state
  /// kOk when mobile, else the status of the first slip's state (the limit's
  /// when it is searched alone).
  VehicleStatus status = VehicleStatus::kOk;
  bool held() const { return mobile && dp_coeff >= 0.0; }  ///< GO
};

/// D(alpha) on the slope alpha [rad] over level.slips. `drawbar_guess_N[k]`
/// starts V3 at slip k from the state `warm[k]` (a nearby slope's state at
/// that slip; level.level when none); `states` (optional) receives the
/// state of every slip. `solves` (optional) is incremented by the calls made.
SlopeHold EvaluateSlopeHold(const VehicleModel& model, const SlopeHoldLevel& level,
                            const std::vector<VehicleState>& warm,
                            const std::vector<double>& drawbar_guess_N, double slope_rad,
                            std::vector<VehicleState>* states = nullptr, int* solves = nullptr);

/// VehicleModel::Solve(slip, slope_rad, drawbar_guess_N, previous), except
/// that a state with status kAxleLiftOff is replaced by
/// SolveAtDrawbar(slip, slope_rad, 0): the wheels' net force with the axle
/// loads taken at DP = 0, so that an axle lifted by the drawbar pull at the
/// hitch does not hide a climbable slope; it is still kAxleLiftOff when the
/// slope alone tips the vehicle. The same V3 equilibrium where DP = 0.
/// `solves` (optional) receives the number of model calls made (1 or 2).
VehicleState SolveWithoutHitchLiftOff(const VehicleModel& model, double slip, double slope_rad,
                                      double drawbar_guess_N = 0.0,
                                      const VehicleState* previous = nullptr,
                                      int* solves = nullptr);

}  // namespace terramob
