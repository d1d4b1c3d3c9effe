#include "terramob/products/go_nogo.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "core/number_format.hpp"
#include "terramob/core/error.hpp"
#include "terramob/numerics/parallel_for.hpp"
#include "terramob/products/gradeability.hpp"

namespace terramob {
namespace {

// Units handed to a thread at a time: large enough to keep the shared
// counter cold, small enough to balance units of very different cost.
constexpr std::size_t kBatchBlock = 8;

void CheckSlipLimit(double slip_limit) {
  if (!(slip_limit > 0.0 && slip_limit <= 1.0)) {
    ThrowBadOption("slip_limit", FormatNumber(slip_limit), "a slip in (0, 1]");
  }
}

void CheckSlope(double slope_pct) {
  if (!(std::fabs(slope_pct) < kMaxGoNoGoSlopePct)) {
    ThrowBadOption("slope_pct", FormatNumber(slope_pct),
                   "a slope in (-1000, 1000) % (100 tan(alpha), uphill positive)");
  }
}

}  // namespace

SlopeHoldLevel SolveGoNoGoLevel(const VehicleModel& model, double slip_limit) {
  CheckSlipLimit(slip_limit);
  return ChooseSlopeHoldSlips(model, SolveWithoutHitchLiftOff(model, slip_limit, 0.0));
}

SlopeHoldLevel SolveGoNoGoLevel(const VehicleModel& model, double slip_limit,
                                const VehicleState& near) {
  CheckSlipLimit(slip_limit);
  const VehicleState* warm = near.status == VehicleStatus::kOk ? &near : nullptr;
  return ChooseSlopeHoldSlips(
      model, SolveWithoutHitchLiftOff(model, slip_limit, 0.0, warm ? warm->drawbar_N : 0.0, warm));
}

GoNoGoResult EvaluateGoNoGo(const VehicleModel& model, double slope_pct, double slip_limit) {
  CheckSlope(slope_pct);
  return EvaluateGoNoGo(model, SolveGoNoGoLevel(model, slip_limit), slope_pct);
}

GoNoGoResult EvaluateGoNoGo(const VehicleModel& model, const SlopeHoldLevel& hold,
                            double slope_pct) {
  VehicleState slope;
  return EvaluateGoNoGo(model, hold, slope_pct, &slope);
}

GoNoGoResult EvaluateGoNoGo(const VehicleModel& model, const SlopeHoldLevel& hold, double slope_pct,
                            VehicleState* slope_state) {
  CheckSlope(slope_pct);
  const VehicleState& level = hold.at_limit;
  GoNoGoResult r;
  const bool level_mobile = level.status == VehicleStatus::kOk;
  r.dp_coeff_level = level.DrawbarCoeff();
  r.dp_coeff_slope_rule = r.dp_coeff_level - slope_pct / 100.0;  // NWVPM (FORMATS.md P3)
  r.go_rule = level_mobile && r.dp_coeff_slope_rule >= 0.0;

  // Equilibrium: some slip up to the limit holds the slope (slope_hold.hpp).
  const double alpha = std::atan(slope_pct / 100.0);
  // DP on the slope ~ DP_level cos(alpha) - W sin(alpha) starts V3 close.
  std::vector<double> guesses(hold.level.size());
  for (std::size_t k = 0; k < guesses.size(); ++k) {
    const VehicleState& s = hold.level[k];
    guesses[k] = s.drawbar_N * std::cos(alpha) - s.weight_N * std::sin(alpha);
  }
  std::vector<VehicleState> states;
  const SlopeHold held = EvaluateSlopeHold(model, hold, hold.level, guesses, alpha, &states);
  // The state at the limit itself when it was searched (speed shares it).
  slope_state->status = VehicleStatus::kNotConverged;
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (hold.slips[k] == hold.slip_limit) *slope_state = std::move(states[k]);
  }
  r.dp_coeff_slope_equilibrium = held.dp_coeff;
  r.go_equilibrium = held.held();
  const bool slope_mobile = held.mobile;

  r.margin = std::min(r.dp_coeff_slope_rule, r.dp_coeff_slope_equilibrium);
  if (!level_mobile || !slope_mobile) r.margin = std::min(r.margin, 0.0);
  if (!r.go_rule) {
    r.reason = level_mobile ? "traction" : ToString(level.status);
  } else if (!r.go_equilibrium) {
    r.reason = slope_mobile ? "traction" : ToString(held.status);
  }
  r.status = !level_mobile ? level.status : held.status;
  r.status_equilibrium = held.status;
  return r;
}

void EvaluateGoNoGoBatch(const GoNoGoCase* cases, std::size_t count, double slip_limit, int threads,
                         GoNoGoResult* results) {
  CheckSlipLimit(slip_limit);
  // Distinct models, in order of first use, and each case's model index.
  std::vector<const VehicleModel*> models;
  std::vector<std::size_t> model_of(count);
  std::unordered_map<const VehicleModel*, std::size_t> index;
  for (std::size_t k = 0; k < count; ++k) {
    CheckSlope(cases[k].slope_pct);
    const auto [it, added] = index.emplace(cases[k].model, models.size());
    if (added) models.push_back(cases[k].model);
    model_of[k] = it->second;
  }
  std::vector<SlopeHoldLevel> levels(models.size());
  ParallelForBlocks(models.size(), kBatchBlock, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t m = begin; m < end; ++m) levels[m] = SolveGoNoGoLevel(*models[m], slip_limit);
  });
  ParallelForBlocks(count, kBatchBlock, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      results[k] = EvaluateGoNoGo(*cases[k].model, levels[model_of[k]], cases[k].slope_pct);
    }
  });
}

}  // namespace terramob
