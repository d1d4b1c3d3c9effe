#pragma once
/// The products of one batch point (FORMATS.md P4): a terrain and a slope through
/// the vehicle model (docs/FORMATS.md, "Points file (doe, batch)").
///
/// Per point, with the vehicle on the point's terrain (all solves from
/// SolveWithoutHitchLiftOff, as gradeability and Go/NoGo use them):
///   dp_coeff_20            DP/W on level ground at 20 % slip (V3, started
///                          from the 90 % state: SolveBatchLowSlipLevel)
///   dp_coeff_90            DP/W on level ground at 90 % slip
///   thrust_coeff_90        F/W there
///   resistance_coeff_90    R/W = (F - DP)/W there
///   rut_depth_90_m         [m] deepest sinkage under the last axle there
///   grade_rule_90_pct      [%] 100 dp_coeff_90 (FORMATS.md P2a)
///   grade_equilibrium_pct  [%] ComputeGradeability at the slip limit (FORMATS.md P2b)
///   go_rule                GO/NOGO, NWVPM rule at the point's slope (FORMATS.md P3)
///   go_equilibrium         GO/NOGO, V3 on the slope (FORMATS.md P3)
///   status                 "ok", or what went wrong (below)
///   speed_kmh              [km/h] speed-made-good uphill at the point's slope
///                          (docs/MODEL.md S5; 0 when NoGo), when the vehicle
///                          has a [powertrain]; empty otherwise; its walking-
///                          speed verdict shares go_equilibrium's slope state
///   limited_by             what binds it, or the NoGo reason (S5, S6)
///   dp_coeff_slope_equilibrium  [-] D(alpha) of the Go/NoGo verdict (go_nogo.hpp)
///   margin                 [-] the Go/NoGo margin (go_nogo.hpp)
///   reason                 why the first NOGO verdict, "" when both GO (go_nogo.hpp)
/// The last three are appended after limited_by so that readers of the
/// earlier columns keep working. The Go/NoGo part (grade_equilibrium_pct,
/// the verdicts, the last three columns and the speed) is at the slip limit
/// `slip_limit` (default kGoNoGoSlip = 0.9, as gonogo); the named level-ground
/// columns stay at their named slips 0.2 and 0.9 whatever the limit. At the
/// default limit the Go/NoGo part shares the 90 % level states (no solve twice).
/// A number whose state is not mobile (immobilised, axle lift-off, not
/// converged) is left empty and the status names it: a semicolon-separated
/// list of "PART:STATUS" for PART in slip20, slip90, grade, slope (the Go/NoGo
/// state on the slope), e.g. "slip90:immobilised-hub;grade:immobilised-hub".
/// A point whose terrain validates but that the model cannot use (e.g. no
/// K_cm: DOE points vary parameters, so this is a property of the point, not
/// of the file) gets "invalid-terrain: MESSAGE", every number empty and both
/// verdicts NOGO, reason "invalid-terrain". The run always goes on.
/// dp_coeff_slope_equilibrium is left empty when no slope state is mobile
/// (the batch rule above); margin is written whenever the model was built
/// (capped at 0 when a state is not mobile, as gonogo writes it).
///
/// Each point is solved on its own (no warm start from another point), so a
/// study's output does not depend on the order or the thread count.
/// io/batch_run.hpp runs a points file through it.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "terramob/model/terrain.hpp"
#include "terramob/model/vehicle.hpp"
#include "terramob/model/vehicle_options.hpp"
#include "terramob/products/go_nogo.hpp"
#include "terramob/products/speed_made_good.hpp"
#include "terramob/vehicle/vehicle_solver.hpp"

namespace terramob {

/// [-] slips of the level-ground coefficients; kBatchHighSlip is also the
/// default Go/NoGo slip limit (kGoNoGoSlip).
inline constexpr double kBatchLowSlip = 0.2;
inline constexpr double kBatchHighSlip = 0.9;

/// Throws InputError naming BatchOptions::slip_limit unless slip_limit is in (0, 1].
void CheckBatchSlipLimit(double slip_limit);

/// The result columns appended to the echoed input columns.
const std::vector<std::string>& BatchResultColumns();

/// The solves of one point whose state can fail to be mobile.
enum class BatchPart { kSlip20, kSlip90, kGrade, kSlope };
inline constexpr std::size_t kBatchPartCount = 4;
/// "slip20", "slip90", "grade", "slope" (the status text's PART).
const char* ToString(BatchPart part);

/// What went wrong at one point: the status of each part (VehicleStatus::kOk
/// when mobile), or the model's refusal of the point's terrain.
struct BatchStatus {
  std::array<VehicleStatus, kBatchPartCount> parts{};  ///< by BatchPart, all kOk by default
  std::string invalid_terrain;  ///< the refusal's message; empty when the model was built

  bool ok() const;
  VehicleStatus& operator[](BatchPart part) { return parts[static_cast<std::size_t>(part)]; }
  VehicleStatus operator[](BatchPart part) const { return parts[static_cast<std::size_t>(part)]; }
};
/// "ok", "invalid-terrain: MESSAGE", or the parts not mobile as
/// "PART:STATUS;PART:STATUS" in BatchPart order.
std::string ToString(const BatchStatus& status);

/// The products of one point; nullopt where the state is not mobile.
struct BatchOutcome {
  std::optional<double> dp_coeff_20;            ///< [-]
  std::optional<double> dp_coeff_90;            ///< [-]
  std::optional<double> thrust_coeff_90;        ///< [-]
  std::optional<double> resistance_coeff_90;    ///< [-]
  std::optional<double> rut_depth_90_m;         ///< [m]
  std::optional<double> grade_rule_90_pct;      ///< [%]
  std::optional<double> grade_equilibrium_pct;  ///< [%]
  bool go_rule = false;
  bool go_equilibrium = false;
  BatchStatus status;                                ///< see the header comment
  std::optional<double> speed_kmh;                   ///< [km/h] none without a powertrain
  const char* limited_by = "";                       ///< static string, "" without a powertrain
  std::optional<double> dp_coeff_slope_equilibrium;  ///< [-] nullopt when no slope state is mobile
  std::optional<double> margin;                      ///< [-] nullopt for an invalid terrain
  const char* reason = "";  ///< static string: GoNoGoResult::reason, or "invalid-terrain"
};

/// The level state at kBatchLowSlip of the dp_coeff_20 column:
/// SolveWithoutHitchLiftOff at that slip, its V3 started from `high` (the
/// level state at kBatchHighSlip of the same model) when that is mobile
/// (docs/MODEL.md V3, "Warm start of batch's 20 % state"), else cold. The
/// same equilibrium as the cold solve within the V3 tolerance. Thread-safe.
VehicleState SolveBatchLowSlipLevel(const VehicleModel& model, const VehicleState& high);

/// Evaluates one point. Never throws for a physical outcome or a terrain the
/// model refuses (status "invalid-terrain: ..."). Thread-safe.
/// `speed` (optional, built once from `vehicle`) adds the speed columns.
/// `slip_limit` is the Go/NoGo slip limit, in (0, 1] (throws InputError
/// naming slip_limit otherwise).
BatchOutcome EvaluateBatchPoint(const VehicleParams& vehicle, const VehicleOptions& options,
                                const TerrainParams& terrain, double slope_pct,
                                const SpeedVehicle* speed = nullptr,
                                double slip_limit = kBatchHighSlip);

}  // namespace terramob
