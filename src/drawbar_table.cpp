#include "terramob/drawbar_table.hpp"

#include <cmath>

namespace terramob {

std::vector<VehicleState> ComputeDrawbarTable(const VehicleModel& model,
                                              const std::vector<double>& slips, double slope_rad) {
  std::vector<VehicleState> rows;
  rows.reserve(slips.size());
  double guess = 0.0;
  for (double slip : slips) {
    rows.push_back(model.Solve(slip, slope_rad, guess));
    const double dp = rows.back().drawbar_N;
    guess = rows.back().status == VehicleStatus::kOk && std::isfinite(dp) ? dp : 0.0;
  }
  return rows;
}

}  // namespace terramob
