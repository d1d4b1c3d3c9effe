#include "products/zero_drawbar_grade.hpp"

#include <cmath>
#include <utility>

namespace terramob {

bool SolveGradeAtZeroDrawbar(const VehicleModel& model, const SlopeHoldLevel& level,
                             const GradeabilityOptions& options, double* alpha_rad, int* solves) {
  constexpr int kMaxSteps = 8;
  const VehicleState& at_limit = level.at_limit;
  // Above that residual slope 2|r| no longer bounds |D| (slope_hold.hpp).
  if (level.slips.size() != 1 || at_limit.status != VehicleStatus::kOk ||
      !(at_limit.residual_slope <= kMaxBoundingResidualSlope)) {
    return false;
  }
  const double max_slope_rad = options.max_slope_deg * M_PI / 180.0;
  const double tolerance =
      -kMaxBoundingResidualSlope * options.drawbar_tolerance;  // 2|r| within it
  double a0 = 0.0, r0 = at_limit.DrawbarCoeff();
  double a1 = std::atan(r0);
  VehicleState last;  // the latest residual's state, the next one's warm start
  const VehicleState* warm = &at_limit;
  for (int step = 0; step < kMaxSteps; ++step) {
    if (!(std::fabs(a1) < max_slope_rad)) return false;
    VehicleState s = model.SolveAtDrawbar(at_limit.slip, a1, 0.0, warm);
    ++*solves;
    if (s.status != VehicleStatus::kOk) return false;
    const double r1 = s.drawbar_N / s.weight_N;
    if (std::fabs(r1) <= tolerance) {
      *alpha_rad = a1;
      return true;
    }
    const double slope = (r1 - r0) / (a1 - a0);  // r falls with alpha, as D does
    if (!(slope < 0.0)) return false;
    a0 = a1;
    r0 = r1;
    a1 -= r1 / slope;
    last = std::move(s);
    warm = &last;
  }
  return false;
}

}  // namespace terramob
