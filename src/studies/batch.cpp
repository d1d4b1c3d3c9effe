#include "terramob/studies/batch.hpp"

#include <optional>
#include <string>

#include "terramob/core/error.hpp"
#include "terramob/products/go_nogo.hpp"
#include "terramob/products/gradeability.hpp"
#include "terramob/vehicle/vehicle_solver.hpp"

namespace terramob {
namespace {

// [-] the start of the 20 % state's V3 as a fraction of DP at 90 % (MODEL.md
// V3, "Warm start of batch's 20 % state"): DP(20 %)/DP(90 %) of the FED-Alpha
// lies in 0.72-0.80 about CGS dry and mostly in 0.6-0.97 over the wide
// design (1st-99th percentiles, docs/PERFORMANCE.md); a start within about
// 0.01 W of the answer saves one V3 residual. A start only: the solve ends
// on its own tolerance.
constexpr double kLowSlipDrawbarStart = 0.8;

// The products of a model that could be built, the Go/NoGo part at `slip_limit`.
void EvaluateModel(const VehicleModel& model, double slope_pct, const SpeedVehicle* speed,
                   double slip_limit, BatchOutcome* out) {
  // The level states at 90 % of the named columns; at the default limit the
  // gradeability and the Go/NoGo verdict share them.
  const SlopeHoldLevel hold90 = SolveGoNoGoLevel(model, kBatchHighSlip);
  const VehicleState& high = hold90.at_limit;
  const VehicleState low = SolveBatchLowSlipLevel(model, high);
  if (low.status == VehicleStatus::kOk) {
    out->dp_coeff_20 = low.DrawbarCoeff();
  } else {
    out->status[BatchPart::kSlip20] = low.status;
  }
  if (high.status == VehicleStatus::kOk) {
    out->dp_coeff_90 = high.DrawbarCoeff();
    out->thrust_coeff_90 = high.ThrustCoeff();
    out->resistance_coeff_90 = high.ResistanceCoeff();
    out->rut_depth_90_m = high.rut_depth_m;
    out->grade_rule_90_pct = 100.0 * high.DrawbarCoeff();  // FORMATS.md P2a
  } else {
    out->status[BatchPart::kSlip90] = high.status;
  }
  std::optional<SlopeHoldLevel> other;  // the level states at another limit
  if (slip_limit != kBatchHighSlip) other = SolveGoNoGoLevel(model, slip_limit);
  const SlopeHoldLevel& hold = other ? *other : hold90;
  const bool limit_ok = hold.at_limit.status == VehicleStatus::kOk;
  // From the level states at the limit: the same slips as Go/NoGo.
  const GradeabilityResult grade = ComputeGradeability(model, hold);
  if (grade.status == VehicleStatus::kOk) {
    out->grade_equilibrium_pct = grade.grade_equilibrium_pct;
  } else {
    out->status[BatchPart::kGrade] = grade.status;
  }
  VehicleState slope;  // the Go/NoGo state on the slope at the limit, shared with the speed
  const GoNoGoResult go = EvaluateGoNoGo(model, hold, slope_pct, &slope);
  out->go_rule = go.go_rule;
  out->go_equilibrium = go.go_equilibrium;
  // As gonogo writes them (go_nogo.hpp); D(alpha) only from a mobile slope state.
  if (go.status_equilibrium == VehicleStatus::kOk) {
    out->dp_coeff_slope_equilibrium = go.dp_coeff_slope_equilibrium;
  }
  out->margin = go.margin;
  out->reason = go.reason;
  // GoNoGoResult::status is the level state's when that is not mobile (noted above).
  if (limit_ok) out->status[BatchPart::kSlope] = go.status;
  if (speed) {  // S5 uphill at the point's slope
    SpeedOptions options;
    options.slip_limit = slip_limit;  // that of the Go/NoGo state shared
    // Shared only from a mobile level state (speed_made_good.hpp).
    const SpeedResult r =
        ComputeSpeedMadeGood(model, *speed, slope_pct, {}, options, limit_ok ? &slope : nullptr);
    out->speed_kmh = r.speed_m_per_s * 3.6;
    out->limited_by = ToString(r.limited_by);
  }
}

}  // namespace

VehicleState SolveBatchLowSlipLevel(const VehicleModel& model, const VehicleState& high) {
  if (high.status != VehicleStatus::kOk) return SolveWithoutHitchLiftOff(model, kBatchLowSlip, 0.0);
  return SolveWithoutHitchLiftOff(model, kBatchLowSlip, 0.0, kLowSlipDrawbarStart * high.drawbar_N,
                                  &high);
}

void CheckBatchSlipLimit(double slip_limit) {
  if (!(slip_limit > 0.0 && slip_limit <= 1.0)) {
    ThrowBadOption("BatchOptions::slip_limit", slip_limit, "a slip limit in (0, 1]");
  }
}

const char* ToString(BatchPart part) {
  switch (part) {
    case BatchPart::kSlip20:
      return "slip20";
    case BatchPart::kSlip90:
      return "slip90";
    case BatchPart::kGrade:
      return "grade";
    case BatchPart::kSlope:
      return "slope";
  }
  return "slope";
}

bool BatchStatus::ok() const {
  if (!invalid_terrain.empty()) return false;
  for (VehicleStatus part : parts) {
    if (part != VehicleStatus::kOk) return false;
  }
  return true;
}

std::string ToString(const BatchStatus& status) {
  if (!status.invalid_terrain.empty()) return "invalid-terrain: " + status.invalid_terrain;
  std::string text;
  for (std::size_t k = 0; k < kBatchPartCount; ++k) {
    if (status.parts[k] == VehicleStatus::kOk) continue;
    text += (text.empty() ? "" : ";") + std::string(ToString(static_cast<BatchPart>(k))) + ":" +
            ToString(status.parts[k]);
  }
  return text.empty() ? "ok" : text;
}

const std::vector<std::string>& BatchResultColumns() {
  static const std::vector<std::string> columns = {"dp_coeff_20",
                                                   "dp_coeff_90",
                                                   "thrust_coeff_90",
                                                   "resistance_coeff_90",
                                                   "rut_depth_90_m",
                                                   "grade_rule_90_pct",
                                                   "grade_equilibrium_pct",
                                                   "go_rule",
                                                   "go_equilibrium",
                                                   "status",
                                                   "speed_kmh",
                                                   "limited_by",
                                                   "dp_coeff_slope_equilibrium",
                                                   "margin",
                                                   "reason"};
  return columns;
}

BatchOutcome EvaluateBatchPoint(const VehicleParams& vehicle, const VehicleOptions& options,
                                const TerrainParams& terrain, double slope_pct,
                                const SpeedVehicle* speed, double slip_limit) {
  CheckBatchSlipLimit(slip_limit);
  BatchOutcome out;
  try {
    const VehicleModel model(vehicle, terrain, options);
    EvaluateModel(model, slope_pct, speed, slip_limit, &out);
  } catch (const InputError& e) {
    out = BatchOutcome{};
    out.status.invalid_terrain = e.what();
    out.reason = "invalid-terrain";
  }
  return out;
}

}  // namespace terramob
