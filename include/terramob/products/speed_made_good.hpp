#pragma once
/// Speed-made-good of a terrain unit (docs/MODEL.md S3-S6): the largest
/// steady speed at which the vehicle crosses the unit, and what limits it.
///
/// v_smg = min(v_pt, v_ride, v_unit, v_max) (S5), with v_pt the largest
/// speed the powertrain and the soil allow together (S3):
///   at ground speed v the vehicle balances the drag F_a(v) at the slip
///   i*(v) with the wheel force F_req(v) (operating_point.hpp), and v is
///   feasible when i*(v) exists at or below the slip limit and
///   F_av(v / (1 - i*)) >= F_req (powertrain_envelope.hpp).
/// Search: with T(v) = (1 - i*(v)) V(F_req(v)), V(F) the largest wheel
/// speed at which the envelope reaches F (+inf for F <= 0) and T = 0 where
/// no i* exists, v is feasible exactly when v <= T(v): V is the largest
/// such wheel speed, so a v above T(v) needs more force than the envelope
/// gives at its wheel speed. i* and F_req grow with the drag, so T does not
/// increase with v and the feasible speeds are [0, v^] with v^ = T(v^),
/// whatever the shape of the envelope (gear gaps, a converter): the search
/// assumes no monotonicity of the envelope. Without drag T is one number
/// (one operating point). With drag v^ is bracketed by a feasible lo and
/// v^ <= T(lo): each trial speed is the fixed point of T predicted from the
/// latest operating point with i* and F_req linear in the drag (its dg/di
/// and dF_req/di), aimed just below it (or just above a jump of T: the
/// traction edge, a gap of the envelope), so that typically two operating
/// points end the search with min(T(lo), hi) - lo <= kSpeedTol; secant and
/// bisection steps when predictions stall. The speed reported is always one
/// shown feasible, within kSpeedTol below v^. v_pt is only searched up to
/// the other limits: their minimum is the answer when it is feasible.
///
/// NoGo (S6), speed 0 with the reason: `traction` (no slip <= limit drives
/// the vehicle at walking speed: the sign of gonogo's equilibrium
/// coefficient), `braking` (downhill, the wheels at the skid limit cannot
/// hold it), `powertrain` (the envelope nowhere reaches the force needed at
/// walking speed), or the state's status (immobilised-hub,
/// immobilised-belly, axle-lift-off, not-converged).
///
/// With drag the walking-speed point only starts the search, solved to
/// SpeedOptions::start_tolerance and refined where its root is the answer
/// (docs/MODEL.md S5, "The walking-speed point as a start").
///
/// Cost: one operating point without drag (typically 4-7 one-pass vehicle
/// solves, one fewer with the Go/NoGo state shared, none for a traction
/// NoGo then; with drag, 3-5 to the start tolerance) plus, with drag, 1-3
/// more warm-started ones (2-3 solves each). Thread-safe: every
/// function takes const models and keeps its state on the stack; a few
/// allocations per call (the vehicle states).

#include <cstddef>
#include <limits>
#include <optional>

#include "terramob/products/go_nogo.hpp"
#include "terramob/products/operating_point.hpp"
#include "terramob/products/powertrain_envelope.hpp"
#include "terramob/products/speed_limits.hpp"

namespace terramob {

/// What limits the speed of a GO unit, or why a unit is NoGo (S5, S6).
enum class SpeedLimit {
  kTraction,          ///< GO: the slip limit at the drag of higher speeds; NoGo: at walking speed
  kPowertrain,        ///< GO: the envelope; NoGo: not even at walking speed
  kRide,              ///< v_ride binds
  kUnitLimit,         ///< the unit's speed_limit binds
  kMaxSpeed,          ///< the vehicle's top speed binds
  kBraking,           ///< NoGo: downhill, braking traction too small
  kImmobilisedHub,    ///< NoGo: a wheel sinks to its hub
  kImmobilisedBelly,  ///< NoGo: a wheel sinks to the ground clearance
  kAxleLiftOff,       ///< NoGo: the slope lifts an axle
  kNotConverged,      ///< NoGo: the equilibrium did not converge
  kConeIndex,         ///< NoGo: RCI below the vehicle cone index (MODEL.md C3; vci_go_nogo.hpp)
};

/// "traction", "powertrain", "ride", "unit-limit", "max-speed", "braking",
/// "immobilised-hub", "immobilised-belly", "axle-lift-off", "not-converged",
/// "cone-index".
const char* ToString(SpeedLimit limit);

/// [m/s] tolerance of the speed search with drag (0.00036 km/h).
inline constexpr double kSpeedTol = 1e-4;

/// What the vehicle brings to every unit: its envelope, drag and top speed.
/// Built once per vehicle; immutable; shared by threads.
class SpeedVehicle {
 public:
  /// Throws InputError when the vehicle has no [powertrain]. The envelope's
  /// wheel speed uses the rolling radius of the first driven axle's tire.
  explicit SpeedVehicle(const VehicleParams& vehicle);

  const PowertrainEnvelope& envelope() const { return envelope_; }
  double drag_area_m2() const { return drag_area_m2_; }
  double drag_height_m() const { return drag_height_m_; }
  /// [m/s] v_max: max_speed_kmh, or else the envelope's top wheel speed.
  double top_speed_m_per_s() const { return top_speed_m_per_s_; }
  const std::optional<RideParams>& ride() const { return ride_; }
  /// The limits of a unit with optional roughness rms_m [m] and speed limit [m/s].
  UnitSpeedLimits Limits(std::optional<double> rms_m,
                         std::optional<double> speed_limit_m_per_s) const {
    return MakeUnitSpeedLimits(ride_, rms_m, speed_limit_m_per_s);
  }

 private:
  PowertrainEnvelope envelope_;
  double drag_area_m2_ = 0.0;
  double drag_height_m_ = 0.0;
  double top_speed_m_per_s_ = 0.0;
  std::optional<RideParams> ride_;
};

/// [-] default tolerance on g / W of the walking-speed operating point when
/// drag acts, where that point only starts the search (docs/MODEL.md S5,
/// "The walking-speed point as a start"; measured: docs/PERFORMANCE.md).
inline constexpr double kWalkingStartTol = 1e-5;
/// [-] the largest start tolerance accepted.
inline constexpr double kMaxWalkingStartTol = 1e-3;

struct SpeedOptions {
  double slip_limit = kGoNoGoSlip;  ///< [-] slip limit of the operating point, (0, 1]
  /// [m/s] go_speed cut-off (S6): GO when v_smg >= cutoff (and > 0), >= 0.
  double cutoff_m_per_s = 0.0;
  /// [-] tolerance on g / W of the walking-speed point with drag, in
  /// [kOperatingPointTol, kMaxWalkingStartTol]; the answer stays within
  /// kSpeedTol of v^ whatever it is (only the work changes).
  double start_tolerance = kWalkingStartTol;
};

/// Throws InputError naming the field unless slip_limit is in (0, 1],
/// cutoff_m_per_s >= 0 (finite) and start_tolerance in its range.
void Validate(const SpeedOptions& options);

struct SpeedResult {
  double speed_m_per_s = 0.0;  ///< [m/s] v_smg; 0 when NoGo
  SpeedLimit limited_by = SpeedLimit::kTraction;
  bool nogo = true;            ///< NoGo by a verdict of S6 (then speed 0)
  bool go = false;             ///< go_speed: !nogo and speed >= cutoff and speed > 0
  double slip = 0.0;           ///< [-] i* at v_smg (at walking speed when NoGo)
  double wheel_force_N = 0.0;  ///< [N] F_req at v_smg (negative: braking)
  double wheel_power_W = 0.0;  ///< [W] F_req v_t at v_smg (negative: braking)
  EnvelopeValue envelope;      ///< F_av and the gear at v_t = v_smg / (1 - i*)
  int solves = 0;              ///< one-pass vehicle solves used
  long wheel_work = 0;         ///< their wheel work (OperatingPoint::wheel_work summed)
};

/// S6: a unit NoGo by the vehicle-cone-index verdict (MODEL.md C3,
/// vci_go_nogo.hpp) is NoGo (speed 0, limited_by kConeIndex, go_speed NOGO)
/// whatever the traction and the powertrain give; a unit NoGo by another
/// verdict keeps that reason, and a unit the verdict does not apply to is
/// unchanged.
void ApplyVciVerdict(const VciGoNoGoResult& vci, SpeedResult* speed);

/// The `reason` of a result (S6): "" when GO, the NoGo reason when NoGo,
/// "below-cutoff" when it moves slower than the cut-off. A static string.
const char* GoSpeedReason(const SpeedResult& result);
/// The `status` of a result: "ok", or the equilibrium's status when that is
/// the NoGo reason ("immobilised-hub", ..., "not-converged"). Static.
const char* SpeedStatus(const SpeedResult& result);

/// v_smg of the unit (terrain of `model`) at slope_pct [%] (uphill
/// positive, 100 tan(alpha)) with the unit's limits. Throws InputError for a
/// slope outside (-kMaxGoNoGoSlopePct, kMaxGoNoGoSlopePct) or bad options;
/// never for a physical outcome.
SpeedResult ComputeSpeedMadeGood(const VehicleModel& model, const SpeedVehicle& vehicle,
                                 double slope_pct, const UnitSpeedLimits& limits = {},
                                 const SpeedOptions& options = {});

/// The same sharing the Go/NoGo state of the unit: `go_nogo_slope` (may be
/// null), the V3 state on this slope at options.slip_limit that
/// EvaluateGoNoGo(model, level, slope_pct, &state) solves (go_nogo.hpp).
/// Its DP has the sign of the walking-speed g(limit) (docs/MODEL.md S3):
/// when it is mobile and its DP < 0 the unit is traction NoGo without a
/// solve (slip and wheel force then from that state, as gonogo's verdict);
/// otherwise its DP takes the place of the solve at the slip limit and its
/// wheels warm-start the walking-speed point's first solve. A state
/// that is not mobile, or at another slip or slope, is not used. The speed
/// is that of the call without it to the search tolerance. Pass it only
/// when the level state it was solved from is mobile too (batch and uq do
/// so): the sign argument needs the states between DP = 0 and V3's DP
/// mobile, and where the level state is immobilised the hitch-free state
/// at the limit can be immobilised while V3's is not (then the NoGo reason
/// would read `traction` instead of the status).
SpeedResult ComputeSpeedMadeGood(const VehicleModel& model, const SpeedVehicle& vehicle,
                                 double slope_pct, const UnitSpeedLimits& limits,
                                 const SpeedOptions& options, const VehicleState* go_nogo_slope);

enum class TravelDirection { kUp, kDown, kBoth };

/// "up", "down", "both".
const char* ToString(TravelDirection direction);

/// The same in a direction (S5): kUp the slope as given, kDown its
/// negative, kBoth the harmonic mean of the two (CombineBothWays).
SpeedResult ComputeSpeedMadeGood(const VehicleModel& model, const SpeedVehicle& vehicle,
                                 double slope_pct, TravelDirection direction,
                                 const UnitSpeedLimits& limits = {},
                                 const SpeedOptions& options = {});

/// There and back (S5): speed 2 v_up v_down / (v_up + v_down), 0 when
/// either is 0 (NoGo either way); every other field from the slower
/// direction (the NoGo one first); `solves` summed; go from the cut-off.
SpeedResult CombineBothWays(const SpeedResult& up, const SpeedResult& down, double cutoff_m_per_s);

/// One unit of a batch: its model (shared by the units on one terrain), its
/// slope and its limits.
struct SpeedCase {
  const VehicleModel* model = nullptr;
  double slope_pct = 0.0;  ///< [%] uphill positive
  UnitSpeedLimits limits;
};

/// Evaluates cases[k] into results[k], k < count, on `threads` threads (<= 0:
/// one per core), in blocks; results do not depend on the thread count.
/// Throws InputError as ComputeSpeedMadeGood (checked before any work).
void EvaluateSpeedBatch(const SpeedCase* cases, std::size_t count, const SpeedVehicle& vehicle,
                        TravelDirection direction, const SpeedOptions& options, int threads,
                        SpeedResult* results);

/// The GO interval of slopes of a unit in one direction of travel (for
/// maps): GO (S6 with the cut-off) for slope_pct in [-down_pct, up_pct].
struct GoSlopeInterval {
  bool empty = true;      ///< NoGo already on level ground
  double up_pct = 0.0;    ///< [%] steepest GO uphill slope (to the tolerance, GO there)
  double down_pct = 0.0;  ///< [%] steepest GO downhill slope, as a positive number
  SpeedLimit up_reason = SpeedLimit::kTraction;   ///< why one step steeper uphill is NoGo
  SpeedLimit down_reason = SpeedLimit::kBraking;  ///< why one step steeper downhill is NoGo
  int solves = 0;
};

/// [%] default slope tolerance of ComputeGoSlopeInterval.
inline constexpr double kGoSlopeTolPct = 0.01;

/// Bisection on the GO predicate of ComputeSpeedMadeGood (direction kUp of
/// the signed slope) from level ground outwards, each side searched up to
/// max_slope_pct (< kMaxGoNoGoSlopePct): assumes GO is one interval
/// containing 0 when level ground is GO (v_smg does not increase uphill,
/// braking fails only beyond a steepness). Each end is GO, the slope
/// tol_pct beyond it NoGo (or the end is max_slope_pct).
GoSlopeInterval ComputeGoSlopeInterval(const VehicleModel& model, const SpeedVehicle& vehicle,
                                       const UnitSpeedLimits& limits = {},
                                       const SpeedOptions& options = {},
                                       double max_slope_pct = 300.0,
                                       double tol_pct = kGoSlopeTolPct);

}  // namespace terramob
