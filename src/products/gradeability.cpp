#include "terramob/products/gradeability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "core/number_format.hpp"
#include "products/zero_drawbar_grade.hpp"
#include "terramob/core/error.hpp"
#include "terramob/numerics/root_finding.hpp"

namespace terramob {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
// Value of D(alpha) where no state at slip <= limit is mobile: below any
// real DP/W, so the root search treats the slope as not climbable.
constexpr double kNotClimbable = -1.0;
// Secant extrapolation is lengthened by this factor (and at least
// kMinBracketStepRad) so that the bracket usually closes in one step.
constexpr double kBracketOvershoot = 1.25;
constexpr double kMinBracketStepRad = 0.5 / kRadToDeg;
constexpr int kMaxBracketSteps = 30;
constexpr int kMaxBrentEvaluations = 60;

// D(alpha) = best DP/W over a few slips (slope_hold.hpp), with the
// bookkeeping of the search: the steepest slope known climbable and the
// gentlest known not climbable.
class SlopeSearch {
 public:
  SlopeSearch(const VehicleModel& model, const GradeabilityOptions& options,
              const SlopeHoldLevel& level, int* solves)
      : model_(model), options_(options), level_(level), warm_(level.level), solves_(solves) {}

  double operator()(double alpha) {
    std::vector<double> guesses(warm_.size());
    for (std::size_t k = 0; k < warm_.size(); ++k) {
      guesses[k] =
          warm_[k].drawbar_N - warm_[k].weight_N * (std::sin(alpha) - std::sin(warm_[k].slope_rad));
    }
    std::vector<VehicleState> states;
    const SlopeHold hold =
        EvaluateSlopeHold(model_, level_, warm_, guesses, alpha, &states, solves_);
    for (std::size_t k = 0; k < states.size(); ++k) {
      if (states[k].status == VehicleStatus::kOk) warm_[k] = std::move(states[k]);
    }
    const double d = hold.mobile ? hold.dp_coeff : kNotClimbable;
    if (!hold.mobile) failure_status_ = hold.status;
    Record(alpha, d, hold.status);
    return d;
  }

  /// Records D(alpha) = d known without a solve (level ground).
  void Seed(double alpha, double d) { Record(alpha, d, VehicleStatus::kOk); }
  double climbable() const { return climbable_; }
  /// Status of the gentlest slope found not climbable; kOk: traction.
  VehicleStatus limit_status() const { return limit_status_; }
  /// Status of the last probe where no slip gave a mobile state.
  VehicleStatus failure_status() const { return failure_status_; }
  const GradeabilityOptions& options() const { return options_; }

 private:
  void Record(double alpha, double d, VehicleStatus status) {
    if (d >= 0.0) {
      climbable_ = std::max(climbable_, alpha);
    } else if (alpha < not_climbable_) {
      not_climbable_ = alpha;
      limit_status_ = status;
    }
  }

  const VehicleModel& model_;
  const GradeabilityOptions& options_;
  const SlopeHoldLevel& level_;
  std::vector<VehicleState> warm_;  ///< per slip: the last mobile state (warm start)
  int* solves_;
  double climbable_ = -std::numeric_limits<double>::infinity();
  double not_climbable_ = std::numeric_limits<double>::infinity();
  VehicleStatus limit_status_ = VehicleStatus::kOk;
  VehicleStatus failure_status_ = VehicleStatus::kOk;
};

double BestLevelCoeff(const SlopeHoldLevel& level) {
  double best = kNotClimbable;
  bool any = false;
  for (const VehicleState& s : level.level) {
    if (s.status != VehicleStatus::kOk) continue;
    best = any ? std::max(best, s.DrawbarCoeff()) : s.DrawbarCoeff();
    any = true;
  }
  return best;
}

void CheckLevelState(const VehicleState& level) {
  if (!(level.slip > 0.0 && level.slip <= 1.0) || level.slope_rad != 0.0) {
    ThrowBadOption(
        "level state",
        "slip " + FormatNumber(level.slip) + ", slope " + FormatNumber(level.slope_rad) + " rad",
        "a level-ground state (slope 0) at a slip limit in (0, 1]");
  }
}

// A bracket [lo, hi] of the root of D: D(lo) >= 0 > D(hi) (lo > hi when
// the root is downhill of the level), or how the search for one ended.
struct Bracket {
  enum Kind {
    kBracketed,  ///< lo, hi bracket the root
    kRoot,       ///< a probe hit the root: lo = hi = it
    kBound,      ///< D keeps its sign up to the slope bound lo = hi
    kNoMobile,   ///< downhill search: no mobile state before DP >= 0 (status)
    kExhausted,  ///< kMaxBracketSteps without a sign change
  } kind = kBracketed;
  double lo = 0.0, f_lo = 0.0, hi = 0.0, f_hi = 0.0;
};

// Starts from D(0) = d_level and the rule's guess atan(d_level); while D keeps
// its sign, extrapolates the secant past the root (towards steeper slopes
// when D > 0, downhill when D < 0).
Bracket FindBracket(SlopeSearch& search, double d_level) {
  Bracket b;
  double a0 = 0.0, f0 = d_level;
  const double max_slope_rad = search.options().max_slope_deg / kRadToDeg;
  const double tolerance = search.options().drawbar_tolerance;
  double a1 = std::clamp(std::atan(d_level), -max_slope_rad, max_slope_rad);
  for (int step = 0; step < kMaxBracketSteps; ++step) {
    const double f1 = search(a1);
    b.lo = b.hi = a1;
    b.f_lo = b.f_hi = f1;
    if (std::fabs(f1) <= tolerance) {
      b.kind = Bracket::kRoot;
      return b;
    }
    if ((f1 < 0.0) != (f0 < 0.0)) {
      b.lo = f1 < 0.0 ? a0 : a1;
      b.f_lo = f1 < 0.0 ? f0 : f1;
      b.hi = f1 < 0.0 ? a1 : a0;
      b.f_hi = f1 < 0.0 ? f1 : f0;
      return b;
    }
    if (f1 == kNotClimbable) {  // downhill into an immobilised region
      b.kind = Bracket::kNoMobile;
      return b;
    }
    const double direction = f1 > 0.0 ? 1.0 : -1.0;
    const double slope = (f1 - f0) / (a1 - a0);  // D falls with alpha: slope < 0
    const double newton = slope < 0.0 ? -f1 / slope * kBracketOvershoot : 0.0;
    const double next = std::clamp(a1 + direction * std::max(std::fabs(newton), kMinBracketStepRad),
                                   -max_slope_rad, max_slope_rad);
    if (next == a1) {
      b.kind = Bracket::kBound;
      return b;
    }
    a0 = a1;
    f0 = f1;
    a1 = next;
  }
  b.kind = Bracket::kExhausted;
  return b;
}

void SetEquilibriumGrade(double alpha, GradeabilityResult* out) {
  out->grade_equilibrium_deg = alpha * kRadToDeg;
  out->grade_equilibrium_pct = 100.0 * std::tan(alpha);
}

// Brent on the bracket. A root within the tolerance is the traction limit;
// otherwise D jumps (immobilised, lift-off, not converged) and the answer is
// the steepest slope proven climbable, the edge of that region to
// GradeabilityOptions::angle_tolerance_rad, with the reason of the region.
void SolveBracket(SlopeSearch& search, const Bracket& bracket, GradeabilityResult* out) {
  const GradeabilityOptions& o = search.options();
  const RootResult root =
      SolveBrent(search, bracket.lo, bracket.f_lo, bracket.hi, bracket.f_hi, o.drawbar_tolerance,
                 o.angle_tolerance_rad, kMaxBrentEvaluations);
  const bool traction_root = std::fabs(root.fx) <= o.drawbar_tolerance;
  SetEquilibriumGrade(traction_root ? root.x : search.climbable(), out);
  if (!traction_root && !root.converged) {
    out->status = VehicleStatus::kNotConverged;
    out->reason = ToString(out->status);
  } else if (!traction_root && search.limit_status() != VehicleStatus::kOk) {
    out->reason = ToString(search.limit_status());
    if (search.limit_status() == VehicleStatus::kNotConverged) out->status = search.limit_status();
  }
}

// (b): the bracketed root in slope of D (header), from the level states.
void SearchEquilibriumGrade(const VehicleModel& model, const SlopeHoldLevel& level,
                            const GradeabilityOptions& options, GradeabilityResult* out) {
  const double d_best = BestLevelCoeff(level);
  SlopeSearch search(model, options, level, &out->solves);
  search.Seed(0.0, d_best);
  out->reason = "traction";
  if (std::fabs(d_best) <= options.drawbar_tolerance) {
    SetEquilibriumGrade(0.0, out);
    return;
  }
  // The slope as V3's unknown first (zero_drawbar_grade.hpp); the bracket
  // of D where that cannot decide.
  double alpha = 0.0;
  if (SolveGradeAtZeroDrawbar(model, level, options, &alpha, &out->solves)) {
    SetEquilibriumGrade(alpha, out);
    return;
  }
  const Bracket bracket = FindBracket(search, d_best);
  switch (bracket.kind) {
    case Bracket::kRoot:
      SetEquilibriumGrade(bracket.lo, out);
      break;
    case Bracket::kBound:
      SetEquilibriumGrade(bracket.lo, out);
      out->reason = "slope-bound";
      break;
    case Bracket::kNoMobile:
      out->status = search.failure_status();
      out->reason = ToString(out->status);
      break;
    case Bracket::kExhausted:
      out->status = VehicleStatus::kNotConverged;
      out->reason = ToString(out->status);
      break;
    case Bracket::kBracketed:
      SolveBracket(search, bracket, out);
      break;
  }
}

}  // namespace

void Validate(const GradeabilityOptions& o) {
  if (!(o.max_slope_deg > 0.0 && o.max_slope_deg < 90.0)) {
    ThrowBadOption("GradeabilityOptions::max_slope_deg", o.max_slope_deg,
                   "an angle in (0, 90) deg");
  }
  if (!(o.slip_check_step > 0.0 && o.slip_check_step < 1.0)) {
    ThrowBadOption("GradeabilityOptions::slip_check_step", o.slip_check_step,
                   "a slip step in (0, 1)");
  }
  if (o.slip_grid_points < 2 || o.slip_grid_points > 1000) {
    ThrowBadOption("GradeabilityOptions::slip_grid_points", std::to_string(o.slip_grid_points),
                   "an integer in [2, 1000]");
  }
  if (!(o.drawbar_tolerance > 0.0 && o.drawbar_tolerance < 0.1)) {
    ThrowBadOption("GradeabilityOptions::drawbar_tolerance", o.drawbar_tolerance,
                   "a DP/W tolerance in (0, 0.1)");
  }
  if (!(o.angle_tolerance_rad > 0.0 && o.angle_tolerance_rad < 0.1)) {
    ThrowBadOption("GradeabilityOptions::angle_tolerance_rad", o.angle_tolerance_rad,
                   "an angle tolerance in (0, 0.1) rad");
  }
}

GradeabilityResult ComputeGradeability(const VehicleModel& model, double slip_limit,
                                       const GradeabilityOptions& options) {
  if (!(slip_limit > 0.0 && slip_limit <= 1.0)) {
    ThrowBadOption("slip_limit", slip_limit, "a slip in (0, 1]");
  }
  int solves = 0;
  const VehicleState level =
      SolveWithoutHitchLiftOff(model, slip_limit, 0.0, 0.0, nullptr, &solves);
  GradeabilityResult out = ComputeGradeability(model, level, options);
  out.solves += solves;
  return out;
}

GradeabilityResult ComputeGradeability(const VehicleModel& model, const VehicleState& level,
                                       const GradeabilityOptions& options) {
  Validate(options);
  CheckLevelState(level);
  const SlopeHoldLevel hold = ChooseSlopeHoldSlips(model, level, options);
  GradeabilityResult out = ComputeGradeability(model, hold, options);
  out.solves += hold.solves;
  return out;
}

GradeabilityResult ComputeGradeability(const VehicleModel& model, const SlopeHoldLevel& hold,
                                       const GradeabilityOptions& options) {
  Validate(options);
  const VehicleState& level = hold.at_limit;
  CheckLevelState(level);
  GradeabilityResult out;
  out.slip_limit = level.slip;
  // (a) the NWVPM rule at the limit; (b) the equilibrium on the slope at
  // the slips of the slope-hold definition.
  if (level.status == VehicleStatus::kOk) {
    const double d_level = level.DrawbarCoeff();
    out.grade_rule_pct = 100.0 * d_level;
    out.grade_rule_deg = std::atan(d_level) * kRadToDeg;
  } else {
    out.rule_status = level.status;
  }
  const bool any_mobile =
      std::any_of(hold.level.begin(), hold.level.end(),
                  [](const VehicleState& s) { return s.status == VehicleStatus::kOk; });
  if (!any_mobile) {
    out.status = level.status;
    out.reason = ToString(level.status);
    return out;
  }
  SearchEquilibriumGrade(model, hold, options, &out);
  return out;
}

}  // namespace terramob
