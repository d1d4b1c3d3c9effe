#include "terramob/products/drawbar_table.hpp"

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>

namespace terramob {
namespace {

// The V3 start of a table point (MODEL.md V3, "Warm start along a slip
// list"): the polynomial through the drawbar pulls of up to kGuessPoints
// previous converged points, evaluated at the new slip. On the KRC soils at a
// slip step of 0.01 the quartic (5 points) is within the V3 tolerance of the
// answer at 95 of 95 points, the line (2 points) at none; ChosenPointCount
// takes fewer where the points are so close that their own error dominates.
constexpr std::size_t kGuessPoints = 5;
// The polynomial is trusted only on a near-even grid: every step of the
// points used, and the step to the new slip, within this factor of the last step.
constexpr double kMaxStepRatio = 2.0;

bool UsableForGuess(const VehicleState& row) { return row.status == VehicleStatus::kOk; }

/// True when slips a -> b -> c step the same way, |b - a| and |c - b| within
/// kMaxStepRatio of each other.
bool EvenStep(double slip_a, double slip_b, double slip_c) {
  const double step_ab = slip_b - slip_a, step_bc = slip_c - slip_b;
  if (!(step_ab != 0.0 && step_bc != 0.0) || (step_ab > 0.0) != (step_bc > 0.0)) return false;
  const double ratio = std::fabs(step_bc / step_ab);
  return ratio <= kMaxStepRatio && ratio >= 1.0 / kMaxStepRatio;
}

/// How many of the last rows (at most kGuessPoints) carry the polynomial guess
/// at `slip`: converged, in the order of the list, evenly stepped up to slip.
std::size_t GuessPointCount(const std::vector<VehicleState>& rows, double slip) {
  const std::size_t n = rows.size();
  if (n == 0 || !UsableForGuess(rows[n - 1])) return 0;
  std::size_t count = 1;
  double next_slip = slip;
  while (count < kGuessPoints && count < n) {
    const VehicleState& older = rows[n - 1 - count];
    const VehicleState& newer = rows[n - count];
    if (!UsableForGuess(older) || !EvenStep(older.slip, newer.slip, next_slip)) break;
    next_slip = newer.slip;
    ++count;
  }
  return count;
}

/// Lagrange's polynomial through the last `count` rows at a new slip, as
/// weights on their values: value(slip) = sum_j weight[j] value(row j).
struct Extrapolation {
  std::size_t first = 0;  ///< index of the first row used
  std::size_t count = 0;  ///< rows used (0: none, 1: the last row's value)
  double weight[kGuessPoints] = {};
};

/// Lagrange's weights l_j(slip) = prod_{k != j} (slip - s_k) / (s_j - s_k) of
/// the last `count` rows (1 <= count <= kGuessPoints).
Extrapolation LagrangeWeights(const std::vector<VehicleState>& rows, std::size_t count,
                              double slip) {
  Extrapolation e;
  e.first = rows.size() - count;
  e.count = count;
  for (std::size_t j = 0; j < count; ++j) {
    const double slip_j = rows[e.first + j].slip;
    double numerator = 1.0, denominator = 1.0;
    for (std::size_t k = 0; k < count; ++k) {
      if (k == j) continue;
      const double slip_k = rows[e.first + k].slip;
      numerator *= slip - slip_k;
      denominator *= slip_j - slip_k;
    }
    e.weight[j] = numerator / denominator;
  }
  return e;
}

/// The extrapolated value of `value(row)` (count >= 1).
template <typename Value>
double Extrapolate(const Extrapolation& e, const std::vector<VehicleState>& rows, Value value) {
  double sum = 0.0;
  for (std::size_t j = 0; j < e.count; ++j) sum += e.weight[j] * value(rows[e.first + j]);
  return sum;
}

double Drawbar_N(const VehicleState& row) { return row.drawbar_N; }

/// The polynomial through `available` or fewer of the last rows
/// (GuessPointCount) to start `slip` from: the degree whose last correction,
/// the change from the polynomial one degree lower, is the smallest
/// (Neville's error estimate; a higher degree cuts the truncation error but
/// amplifies the points' own error).
Extrapolation ChosenExtrapolation(const std::vector<VehicleState>& rows, std::size_t available,
                                  double slip) {
  Extrapolation best;
  if (available == 0) return best;
  best = LagrangeWeights(rows, 1, slip);
  double lower_N = rows.back().drawbar_N;
  double best_change_N = std::numeric_limits<double>::infinity();
  for (std::size_t count = 2; count <= available; ++count) {
    const Extrapolation e = LagrangeWeights(rows, count, slip);
    const double value_N = Extrapolate(e, rows, Drawbar_N);
    const double change_N = std::fabs(value_N - lower_N);
    if (change_N < best_change_N) {
      best_change_N = change_N;
      best = e;
    }
    lower_N = value_N;
  }
  return best;
}

/// [N] the DP that starts V3: 0 without a converged previous point.
double DrawbarGuess_N(const Extrapolation& e, const std::vector<VehicleState>& rows) {
  return e.count == 0 ? 0.0 : Extrapolate(e, rows, Drawbar_N);
}

/// The extrapolated value when it is finite and positive (a load, a
/// sinkage, a deflection), else the last row's value.
template <typename Value>
double PositiveExtrapolate(const Extrapolation& e, const std::vector<VehicleState>& rows,
                           Value value) {
  const double guess = Extrapolate(e, rows, value);
  return std::isfinite(guess) && guess > 0.0 ? guess : value(rows.back());
}

/// True when axle k's tire is converged and in one mode in the last `count` rows.
bool OneWheelMode(const std::vector<VehicleState>& rows, std::size_t count, std::size_t k) {
  const WheelMode mode = rows.back().axles[k].wheel.mode;
  for (std::size_t j = rows.size() - count; j < rows.size(); ++j) {
    const WheelResult& wheel = rows[j].axles[k].wheel;
    if (wheel.status != WheelStatus::kOk || wheel.mode != mode || !(wheel.load_N > 0.0))
      return false;
  }
  return true;
}

/// The state the solve starts from (MODEL.md V3, "Warm start along a slip
/// list"): the last row, with each axle's load and, where its tire kept its
/// mode, the tire's load and unknown (z0 rigid, delta elastic) carried to the
/// new slip by the polynomial `e` (e.count >= 2).
void FillHint(const std::vector<VehicleState>& rows, const Extrapolation& e, VehicleState* hint) {
  *hint = rows.back();
  for (std::size_t k = 0; k < hint->axles.size(); ++k) {
    AxleState& axle = hint->axles[k];
    axle.load_N =
        PositiveExtrapolate(e, rows, [k](const VehicleState& r) { return r.axles[k].load_N; });
    if (!OneWheelMode(rows, e.count, k)) continue;
    WheelResult& wheel = axle.wheel;
    wheel.load_N = PositiveExtrapolate(
        e, rows, [k](const VehicleState& r) { return r.axles[k].wheel.load_N; });
    // The force the extrapolated unknown carries: each row's unknown and
    // force lie on that row's balance curve (W8, "Warm starts").
    wheel.vertical_N = PositiveExtrapolate(
        e, rows, [k](const VehicleState& r) { return r.axles[k].wheel.vertical_N; });
    if (wheel.mode == WheelMode::kRigid) {
      wheel.sinkage_m = PositiveExtrapolate(
          e, rows, [k](const VehicleState& r) { return r.axles[k].wheel.sinkage_m; });
    } else if (wheel.mode == WheelMode::kElastic) {
      wheel.deflection_m = PositiveExtrapolate(
          e, rows, [k](const VehicleState& r) { return r.axles[k].wheel.deflection_m; });
    }
  }
}

/// The row at `slip` after `rows` (of which only the last kGuessPoints are
/// read), started from them; `hint` is scratch space for the start.
VehicleState SolveNextRow(const VehicleModel& model, const std::vector<VehicleState>& rows,
                          double slip, double slope_rad, VehicleState* hint) {
  const Extrapolation e = ChosenExtrapolation(rows, GuessPointCount(rows, slip), slip);
  const VehicleState* previous = e.count >= 1 ? &rows.back() : nullptr;
  if (e.count >= 2) {
    FillHint(rows, e, hint);
    previous = hint;
  }
  return model.Solve(slip, slope_rad, DrawbarGuess_N(e, rows), previous);
}

}  // namespace

std::vector<VehicleState> ComputeDrawbarTable(const VehicleModel& model,
                                              const std::vector<double>& slips, double slope_rad) {
  std::vector<VehicleState> rows;
  rows.reserve(slips.size());
  VehicleState hint;
  for (double slip : slips) rows.push_back(SolveNextRow(model, rows, slip, slope_rad, &hint));
  return rows;
}

void ComputeDrawbarRows(const VehicleModel& model, const std::vector<double>& slips,
                        double slope_rad, const std::function<void(const VehicleState&)>& row) {
  // The rows the next one starts from (the last kGuessPoints, oldest first),
  // trimmed to those once every kRecentRows rows rather than at each row.
  constexpr std::size_t kRecentRows = 64;
  static_assert(kRecentRows > kGuessPoints);
  std::vector<VehicleState> recent;
  recent.reserve(kRecentRows);
  VehicleState hint;
  for (double slip : slips) {
    if (recent.size() == kRecentRows)
      recent.erase(recent.begin(), recent.end() - static_cast<std::ptrdiff_t>(kGuessPoints));
    recent.push_back(SolveNextRow(model, recent, slip, slope_rad, &hint));
    row(recent.back());
  }
}

}  // namespace terramob
