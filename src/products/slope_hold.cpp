#include "terramob/products/slope_hold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace terramob {
namespace {

VehicleState SolveCounted(const VehicleModel& model, double slip, double alpha, double guess_N,
                          const VehicleState* warm, int* solves) {
  int calls = 0;
  VehicleState s = SolveWithoutHitchLiftOff(model, slip, alpha, guess_N, warm, &calls);
  if (solves) *solves += calls;
  return s;
}

// The check's V3 solve starts at DP(limit) from the limit's state, and its
// first residual g0 = g(DP(limit)) decides the check alone in the usual
// case (MODEL.md V3, "Slope hold's check"): g falls with DP, so g0 <= 0
// puts the equilibrium DP at the check slip at or below DP(limit); with
// dg/dDP <= -0.5 (the limit's own residual slope; -0.97 to -0.99 for the
// FED-Alpha) a converged solve, |g| within the V3 tolerance, lies at most
// twice that tolerance above the equilibrium: within drawbar_tolerance
// (1e-5 W against 1e-6 W) of DP(limit), so the check passes as the full
// solve's would. Otherwise (g0 > 0, a residual state that is not mobile, a
// limit state without such a slope, as the lift-off replacement, which
// has no V3, or a drawbar_tolerance below twice the V3 tolerance) the full
// solve decides, as before. One solve counted when tried.
bool CheckPassesAtFirstResidual(const VehicleModel& model, double check_slip,
                                const VehicleState& at_limit, const GradeabilityOptions& options,
                                int* solves) {
  if (!(at_limit.residual_slope <= kMaxBoundingResidualSlope) ||
      options.drawbar_tolerance < 2.0 * model.options().drawbar_tolerance) {
    return false;
  }
  const VehicleState first = model.SolveAtDrawbar(check_slip, 0.0, at_limit.drawbar_N, &at_limit);
  ++*solves;
  return first.status == VehicleStatus::kOk && first.drawbar_N <= at_limit.drawbar_N;
}

}  // namespace

VehicleState SolveWithoutHitchLiftOff(const VehicleModel& model, double slip, double slope_rad,
                                      double drawbar_guess_N, const VehicleState* previous,
                                      int* solves) {
  VehicleState s = model.Solve(slip, slope_rad, drawbar_guess_N, previous);
  int calls = 1;
  if (s.status == VehicleStatus::kAxleLiftOff) {
    s = model.SolveAtDrawbar(slip, slope_rad, 0.0);
    ++calls;
  }
  if (solves) *solves = calls;
  return s;
}

// See the header: the limit alone unless DP is larger just below it (slip
// sinkage) or the limit's state is not mobile; then the grid slips around
// the best mobile level state of the grid.
SlopeHoldLevel ChooseSlopeHoldSlips(const VehicleModel& model, const VehicleState& at_limit,
                                    const GradeabilityOptions& options) {
  const double slip_limit = at_limit.slip;
  const bool limit_mobile = at_limit.status == VehicleStatus::kOk;
  SlopeHoldLevel choice;
  choice.slip_limit = slip_limit;
  choice.at_limit = at_limit;
  choice.slips = {slip_limit};
  choice.level = {at_limit};
  if (limit_mobile) {
    const double check_slip = slip_limit - options.slip_check_step;
    if (check_slip <= 0.0) return choice;
    if (CheckPassesAtFirstResidual(model, check_slip, at_limit, options, &choice.solves))
      return choice;
    const VehicleState check =
        SolveCounted(model, check_slip, 0.0, at_limit.drawbar_N, &at_limit, &choice.solves);
    if (check.status != VehicleStatus::kOk ||
        check.DrawbarCoeff() <= at_limit.DrawbarCoeff() + options.drawbar_tolerance) {
      return choice;
    }
  }
  const int points = options.slip_grid_points;
  const double h = slip_limit / points;
  std::vector<VehicleState> grid;
  grid.reserve(static_cast<std::size_t>(points));
  std::size_t peak = 0;
  bool any_mobile = false;
  for (int k = 1; k <= points; ++k) {
    const VehicleState* warm = !grid.empty() && grid.back().status == VehicleStatus::kOk
                                   ? &grid.back()
                                   : (limit_mobile ? &at_limit : nullptr);
    grid.push_back(k == points ? at_limit
                               : SolveCounted(model, h * k, 0.0, warm ? warm->drawbar_N : 0.0, warm,
                                              &choice.solves));
    const VehicleState& s = grid.back();
    if (s.status == VehicleStatus::kOk &&
        (grid[peak].status != VehicleStatus::kOk || s.drawbar_N > grid[peak].drawbar_N)) {
      peak = grid.size() - 1;
    }
    any_mobile = any_mobile || s.status == VehicleStatus::kOk;
  }
  if (!any_mobile) return choice;  // no slip up to the limit is mobile
  choice.slips.clear();
  choice.level.clear();
  for (std::size_t k = peak == 0 ? 0 : peak - 1; k <= std::min(peak + 1, grid.size() - 1); ++k) {
    choice.slips.push_back(h * static_cast<double>(k + 1));
    choice.level.push_back(grid[k]);
  }
  return choice;
}

SlopeHold EvaluateSlopeHold(const VehicleModel& model, const SlopeHoldLevel& level,
                            const std::vector<VehicleState>& warm,
                            const std::vector<double>& drawbar_guess_N, double slope_rad,
                            std::vector<VehicleState>* states, int* solves) {
  SlopeHold out;
  double best = -std::numeric_limits<double>::infinity();
  if (states) states->resize(level.slips.size());
  for (std::size_t k = 0; k < level.slips.size(); ++k) {
    // Level ground: the level states themselves. A state that is not
    // mobile does not warm-start.
    const VehicleState* start = warm[k].status == VehicleStatus::kOk ? &warm[k] : nullptr;
    VehicleState s = slope_rad == 0.0 ? level.level[k]
                                      : SolveCounted(model, level.slips[k], slope_rad,
                                                     drawbar_guess_N[k], start, solves);
    if (s.status == VehicleStatus::kOk) {
      best = std::max(best, s.DrawbarCoeff());
    } else if (k == 0) {
      out.status = s.status;
      out.dp_coeff = s.DrawbarCoeff();
    }
    if (states) (*states)[k] = std::move(s);
  }
  out.mobile = std::isfinite(best);
  if (out.mobile) {
    out.dp_coeff = best;
    out.status = VehicleStatus::kOk;
  } else if (out.status == VehicleStatus::kOk) {
    out.status = VehicleStatus::kNotConverged;  // no slip at all: cannot happen with a limit
  }
  return out;
}

}  // namespace terramob
