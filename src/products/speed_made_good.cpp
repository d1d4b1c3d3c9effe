#include "terramob/products/speed_made_good.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/number_format.hpp"
#include "terramob/core/error.hpp"
#include "terramob/numerics/parallel_for.hpp"
#include "terramob/numerics/root_finding.hpp"
#include "terramob/products/aerodynamic_drag.hpp"

namespace terramob {
namespace {

constexpr int kMaxSpeedEvaluations = 60;
// Relative slack of the test v <= T(v) (round-off of (1 - i) V / (1 - i)).
constexpr double kFeasibleSlack = 1e-12;

double FirstDrivenRollingRadius(const VehicleParams& v) {
  for (const AxleParams& a : v.axles) {
    if (a.driven) return a.tire.rolling_radius_m;
  }
  return v.axles.front().tire.rolling_radius_m;
}

const PowertrainParams& RequirePowertrain(const VehicleParams& v) {
  if (!v.powertrain) {
    throw InputError(
        "vehicle '" + v.name +
        "': no [powertrain] section: expected a [powertrain] section (a force "
        "table or an engine curve with gears, vehicles/README.md) for speed-made-good");
  }
  return *v.powertrain;
}

SpeedLimit FromVehicleStatus(VehicleStatus status) {
  switch (status) {
    case VehicleStatus::kImmobilisedHub:
      return SpeedLimit::kImmobilisedHub;
    case VehicleStatus::kImmobilisedBelly:
      return SpeedLimit::kImmobilisedBelly;
    case VehicleStatus::kAxleLiftOff:
      return SpeedLimit::kAxleLiftOff;
    case VehicleStatus::kNotConverged:
    case VehicleStatus::kOk:
      break;
  }
  return SpeedLimit::kNotConverged;
}

SpeedLimit NoGoReason(const OperatingPoint& op) {
  switch (op.status) {
    case OperatingPointStatus::kTraction:
      return SpeedLimit::kTraction;
    case OperatingPointStatus::kBraking:
      return SpeedLimit::kBraking;
    case OperatingPointStatus::kNotMobile:
    case OperatingPointStatus::kOk:
      break;
  }
  return FromVehicleStatus(op.vehicle_status);
}

/// T(v) of the header for an operating point found at speed v: the largest
/// ground speed at which the envelope covers F_req at slip i*.
double TopGroundSpeed(const PowertrainEnvelope& envelope, const OperatingPoint& op) {
  if (!op.ok()) return 0.0;
  const double wheel_speed = envelope.TopSpeedFor(op.wheel_force_N);
  if (wheel_speed == PowertrainEnvelope::kNoSpeed) return PowertrainEnvelope::kNoSpeed;
  return (1.0 - op.slip) * wheel_speed;
}

void CheckSlope(double slope_pct) {
  if (!(std::fabs(slope_pct) < kMaxGoNoGoSlopePct)) {
    ThrowBadOption("slope_pct", FormatNumber(slope_pct),
                   "a slope in (-1000, 1000) % (100 tan(alpha), uphill positive)");
  }
}

/// The solves of one speed search and their wheel work.
struct SolveCount {
  int solves = 0;
  long wheel_work = 0;
  void Add(const OperatingPoint& op) {
    solves += op.solves;
    wheel_work += op.wheel_work;
  }
};

SpeedResult NoGo(SpeedLimit reason, const OperatingPoint& op, const SolveCount& count) {
  SpeedResult r;
  r.limited_by = reason;
  r.nogo = true;
  r.slip = op.slip;
  r.wheel_force_N = op.wheel_force_N;
  r.solves = count.solves;
  r.wheel_work = count.wheel_work;
  return r;
}

SpeedResult Moving(const SpeedVehicle& vehicle, double speed, SpeedLimit limit,
                   const OperatingPoint& op, const SolveCount& count, double cutoff) {
  SpeedResult r;
  r.speed_m_per_s = speed;
  r.limited_by = limit;
  r.nogo = false;
  r.go = speed > 0.0 && speed >= cutoff;
  r.slip = op.slip;
  r.wheel_force_N = op.wheel_force_N;
  const double wheel_speed = speed / (1.0 - op.slip);
  r.wheel_power_W = op.wheel_force_N * wheel_speed;
  r.envelope = vehicle.envelope().At(wheel_speed);
  r.solves = count.solves;
  r.wheel_work = count.wheel_work;
  return r;
}

/// The smallest of the limits other than the powertrain, and which it is.
void OtherLimits(const SpeedVehicle& vehicle, const UnitSpeedLimits& limits, double* cap,
                 SpeedLimit* which) {
  *cap = vehicle.top_speed_m_per_s();
  *which = SpeedLimit::kMaxSpeed;
  if (limits.ride_speed_m_per_s < *cap) {
    *cap = limits.ride_speed_m_per_s;
    *which = SpeedLimit::kRide;
  }
  if (limits.unit_speed_m_per_s < *cap) {
    *cap = limits.unit_speed_m_per_s;
    *which = SpeedLimit::kUnitLimit;
  }
}

}  // namespace

const char* ToString(SpeedLimit limit) {
  switch (limit) {
    case SpeedLimit::kTraction:
      return "traction";
    case SpeedLimit::kPowertrain:
      return "powertrain";
    case SpeedLimit::kRide:
      return "ride";
    case SpeedLimit::kUnitLimit:
      return "unit-limit";
    case SpeedLimit::kMaxSpeed:
      return "max-speed";
    case SpeedLimit::kBraking:
      return "braking";
    case SpeedLimit::kImmobilisedHub:
      return "immobilised-hub";
    case SpeedLimit::kImmobilisedBelly:
      return "immobilised-belly";
    case SpeedLimit::kAxleLiftOff:
      return "axle-lift-off";
    case SpeedLimit::kNotConverged:
      return "not-converged";
    case SpeedLimit::kConeIndex:
      return "cone-index";
  }
  return "?";
}

const char* GoSpeedReason(const SpeedResult& r) {
  if (r.nogo) return ToString(r.limited_by);
  return r.go ? "" : "below-cutoff";
}

const char* SpeedStatus(const SpeedResult& r) {
  switch (r.limited_by) {
    case SpeedLimit::kImmobilisedHub:
    case SpeedLimit::kImmobilisedBelly:
    case SpeedLimit::kAxleLiftOff:
    case SpeedLimit::kNotConverged:
      return ToString(r.limited_by);
    default:
      return "ok";
  }
}

const char* ToString(TravelDirection direction) {
  switch (direction) {
    case TravelDirection::kUp:
      return "up";
    case TravelDirection::kDown:
      return "down";
    case TravelDirection::kBoth:
      return "both";
  }
  return "?";
}

SpeedVehicle::SpeedVehicle(const VehicleParams& vehicle)
    : envelope_(RequirePowertrain(vehicle), FirstDrivenRollingRadius(vehicle)),
      drag_area_m2_(vehicle.powertrain->drag_area_m2),
      drag_height_m_(vehicle.powertrain->drag_height_m),
      top_speed_m_per_s_(
          vehicle.powertrain->max_speed_m_per_s.value_or(envelope_.top_speed_m_per_s())),
      ride_(vehicle.ride) {}

void Validate(const SpeedOptions& options) {
  if (!(options.slip_limit > 0.0 && options.slip_limit <= 1.0)) {
    ThrowBadOption("SpeedOptions::slip_limit", FormatNumber(options.slip_limit),
                   "a slip in (0, 1]");
  }
  if (!(options.cutoff_m_per_s >= 0.0 && std::isfinite(options.cutoff_m_per_s))) {
    ThrowBadOption("SpeedOptions::cutoff_m_per_s", FormatNumber(options.cutoff_m_per_s),
                   "a finite speed >= 0");
  }
  if (!(options.start_tolerance >= kOperatingPointTol &&
        options.start_tolerance <= kMaxWalkingStartTol)) {
    ThrowBadOption("SpeedOptions::start_tolerance", FormatNumber(options.start_tolerance),
                   "a tolerance in [1e-8, 1e-3]");
  }
}

namespace {

/// The fixed point of T predicted from one operating point `base` (at drag
/// base.drag_N) without a solve: i* and F_req linear in the drag,
///   i(F_a) = i_b + (F_a - F_b) / (dg/di),
///   F_req(F_a) = F_req,b + (F_a - F_b) (dF_req/di) / (dg/di),
/// and T_lin(v) = (1 - i(F_a(v))) V(F_req(F_a(v))) (0 beyond the slip limit),
/// non-increasing as T is; the root of v - T_lin(v) in [lo, hi] by Brent
/// (hi when T_lin(hi) >= hi). Its error is second order in the drag change,
/// so a prediction from an operating point near v^ is well within the speed
/// tolerance. `jump`: T_lin drops across the root (the slip limit, or a gap
/// of the envelope) instead of crossing v.
struct Prediction {
  double speed = 0.0;  ///< [m/s]
  bool jump = false;
};

std::optional<Prediction> PredictFixedPoint(const SpeedVehicle& vehicle, const OperatingPoint& base,
                                            double slip_limit, double lo, double hi) {
  if (!(base.dg_dslip > 0.0)) return std::nullopt;
  const double force_per_drag = base.dforce_dslip / base.dg_dslip;
  const auto h = [&](double v) {
    const double change = AerodynamicDrag_N(vehicle.drag_area_m2(), v) - base.drag_N;
    const double slip = base.slip + change / base.dg_dslip;
    if (slip > slip_limit) return v;  // T_lin = 0
    const double wheel_speed =
        vehicle.envelope().TopSpeedFor(base.wheel_force_N + change * force_per_drag);
    if (wheel_speed == PowertrainEnvelope::kNoSpeed) return v;
    return v - (1.0 - slip) * wheel_speed;
  };
  const double h_hi = h(hi);
  if (h_hi <= 0.0) return Prediction{hi, false};
  const double h_lo = h(lo);
  if (h_lo >= 0.0) return Prediction{lo, false};
  constexpr double kPredictTol = 0.01 * kSpeedTol;
  const double v =
      SolveBrent(h, lo, h_lo, hi, h_hi, kPredictTol, kPredictTol, kMaxSpeedEvaluations).x;
  // Smooth, h rises with slope 1 - T' >= 1: a quarter tolerance below the
  // root it is about a quarter tolerance below 0, not a whole one.
  const double below = std::max(lo, v - 0.25 * kSpeedTol);
  return Prediction{v, h(below) < -kSpeedTol};
}

/// A work state whose wheels (and body) warm-start the first solve of the
/// walking-speed operating point: those of `shared`, the Go/NoGo state on
/// this slope, else none (a cold solve). A start only: every solve still
/// ends on its own tolerances.
VehicleState WheelsToStartFrom(const VehicleState* shared) {
  VehicleState work;
  if (shared != nullptr) {
    work.axles = shared->axles;
    work.body = shared->body;
  }
  return work;
}

}  // namespace

SpeedResult ComputeSpeedMadeGood(const VehicleModel& model, const SpeedVehicle& vehicle,
                                 double slope_pct, const UnitSpeedLimits& limits,
                                 const SpeedOptions& options) {
  return ComputeSpeedMadeGood(model, vehicle, slope_pct, limits, options, nullptr);
}

SpeedResult ComputeSpeedMadeGood(const VehicleModel& model, const SpeedVehicle& vehicle,
                                 double slope_pct, const UnitSpeedLimits& limits,
                                 const SpeedOptions& options, const VehicleState* go_nogo_slope) {
  CheckSlope(slope_pct);
  Validate(options);
  const double alpha = std::atan(slope_pct / 100.0);
  const double h_a = vehicle.drag_height_m();
  const PowertrainEnvelope& envelope = vehicle.envelope();
  SolveCount count;

  // Walking speed: no drag; the NoGo verdicts of S6. The Go/NoGo state on
  // this slope at the slip limit, when given and mobile, has the sign of
  // g(limit) (docs/MODEL.md S3): traction NoGo without a solve, or the
  // bracket's end.
  const bool shared = go_nogo_slope != nullptr && go_nogo_slope->status == VehicleStatus::kOk &&
                      go_nogo_slope->slip == options.slip_limit &&
                      go_nogo_slope->slope_rad == alpha;
  if (shared && go_nogo_slope->drawbar_N < 0.0) {
    OperatingPoint at_limit;
    at_limit.status = OperatingPointStatus::kTraction;
    at_limit.slip = go_nogo_slope->slip;
    at_limit.wheel_force_N = RequiredWheelForce(model, *go_nogo_slope);
    return NoGo(SpeedLimit::kTraction, at_limit, SolveCount{});
  }
  // With drag, the point only starts the search (MODEL.md S5): solved to
  // options.start_tolerance, and refined to kOperatingPointTol (from
  // there) only where its own root decides the answer.
  const bool drag = vehicle.drag_area_m2() > 0.0;
  // Shared, the state also gives the first solve's wheels their warm starts
  // (MODEL.md S5, "The walking-speed point as a start").
  VehicleState work = WheelsToStartFrom(shared ? go_nogo_slope : nullptr);
  OperatingPoint op0 = SolveOperatingPoint(model, alpha, 0.0, h_a, options.slip_limit, &work,
                                           nullptr, shared ? &go_nogo_slope->drawbar_N : nullptr,
                                           drag ? options.start_tolerance : kOperatingPointTol);
  count.Add(op0);
  bool op0_refined = !drag;
  auto refine_op0 = [&] {
    if (op0_refined) return;
    op0_refined = true;
    const OperatingPoint start = op0;
    op0 = SolveOperatingPoint(model, alpha, 0.0, h_a, options.slip_limit, &work, &start);
    count.Add(op0);
  };
  if (!op0.ok()) return NoGo(NoGoReason(op0), op0, count);
  double t0 = TopGroundSpeed(envelope, op0);
  double cap = 0.0;
  SpeedLimit cap_limit = SpeedLimit::kMaxSpeed;
  OtherLimits(vehicle, limits, &cap, &cap_limit);
  // The start serves where the speed it predicts is a smooth crossing of
  // T and v; the powertrain verdict, a speed within the tolerance of 0, a
  // zero cap and a jump of T (the traction edge, a gap of the envelope,
  // where the prediction moves with the start's own error) are answers
  // from op0's root: at the full tolerance.
  std::optional<Prediction> first;  // the search's first prediction, from the start
  if (!op0_refined) {
    const bool answer = t0 == PowertrainEnvelope::kNoSpeed || t0 <= 2.0 * kSpeedTol || cap == 0.0;
    if (!answer) first = PredictFixedPoint(vehicle, op0, options.slip_limit, 0.0, cap);
    if (!first || first->jump) {
      first.reset();
      refine_op0();
      if (!op0.ok()) return NoGo(NoGoReason(op0), op0, count);
      t0 = TopGroundSpeed(envelope, op0);
    }
  }
  if (t0 == PowertrainEnvelope::kNoSpeed) return NoGo(SpeedLimit::kPowertrain, op0, count);

  const double cutoff = options.cutoff_m_per_s;
  // v^ <= T(0) since T does not increase: the top of the search where T(0)
  // is known to the full tolerance, else the cap.
  const double v_hi = op0_refined ? std::min(cap, t0) : cap;
  const SpeedLimit hi_limit = op0_refined && t0 < cap ? SpeedLimit::kPowertrain : cap_limit;
  if (!drag || v_hi == 0.0) return Moving(vehicle, v_hi, hi_limit, op0, count, cutoff);

  // With drag: the operating point at each trial speed, warm from the last.
  OperatingPoint last = op0;
  auto evaluate = [&](double v) {
    const OperatingPoint near = last.ok() ? last : op0;
    last = SolveOperatingPoint(model, alpha, AerodynamicDrag_N(vehicle.drag_area_m2(), v), h_a,
                               options.slip_limit, &work, &near);
    count.Add(last);
    return last;
  };
  // T(v) >= v exactly when v is feasible (header); T does not increase.
  auto top = [&](const OperatingPoint& op) { return std::max(TopGroundSpeed(envelope, op), 0.0); };
  // v^ lies in [lo, hi]: lo feasible (T(lo) >= lo), hi not, or hi = v_hi
  // not yet tried. Since T does not increase, v^ <= T(lo): the search ends
  // when min(T(lo), hi) - lo is below the tolerance (trying v_hi itself
  // first when it may be feasible). Trials, up to kMaxPredictions: the fixed
  // point predicted from the latest operating point (PredictFixedPoint),
  // 0.45 tolerance below it so that T(trial) - trial ends the search, or, at
  // a jump of T (the traction edge, a gap of the envelope) with a feasible
  // lo already within the tolerance, 0.45 above it so that hi - lo does;
  // v_hi itself when predicted feasible. Then the secant on
  // h(v) = v - T(v) between the bounds, and bisection whenever a secant step
  // did not halve the bracket or left it.
  constexpr int kMaxPredictions = 6;
  constexpr double kAim = 0.45 * kSpeedTol;
  double lo = 0.0, h_lo = -t0, hi = v_hi, h_hi = 0.0;
  bool hi_tried = false, bisect = false;
  int predictions = 0;
  OperatingPoint lo_op = op0, base = op0;
  SpeedLimit hi_limit_found = SpeedLimit::kPowertrain;
  for (int k = 0; k < kMaxSpeedEvaluations; ++k) {
    const double gap = std::min(lo - h_lo, hi) - lo;  // v^ - lo at most
    double trial = -1.0;
    bool predicted = false;
    if (gap <= kSpeedTol) {
      if (hi_tried || lo - h_lo < hi) break;
      trial = hi;  // v_hi may be feasible: show it or not
    } else if (predictions < kMaxPredictions) {
      // At k = 0 (lo 0, hi the cap, base the start) the one made above.
      std::optional<Prediction> p = k == 0 ? first : std::nullopt;
      if (!p) p = PredictFixedPoint(vehicle, base, options.slip_limit, lo, hi);
      if (p) {
        ++predictions;
        predicted = true;
        if (p->speed >= hi && !hi_tried) {
          trial = hi;
        } else if (p->jump && p->speed - lo <= kSpeedTol) {
          trial = p->speed + kAim;
        } else {
          trial = std::max(p->speed - kAim, lo + kAim);
        }
      }
    }
    if (trial < 0.0) {
      trial = hi_tried && !bisect ? lo - h_lo * (hi - lo) / (h_hi - h_lo) : 0.5 * (lo + hi);
      if (trial - lo < 0.1 * kSpeedTol) trial = lo + 0.5 * kSpeedTol;
    }
    if (!(trial > lo && trial <= hi) || (trial == hi && hi_tried)) trial = 0.5 * (lo + hi);
    const double width = hi - lo;
    const OperatingPoint op = evaluate(trial);
    const double t = top(op);
    if (op.ok() && trial <= t * (1.0 + kFeasibleSlack)) {
      if (trial == v_hi) return Moving(vehicle, v_hi, hi_limit, op, count, cutoff);
      lo = trial;
      h_lo = trial - t;
      lo_op = op;
    } else {
      hi = trial;
      h_hi = trial - t;
      hi_tried = true;
      hi_limit_found = op.ok() ? SpeedLimit::kPowertrain : SpeedLimit::kTraction;
    }
    if (!predicted) bisect = hi - lo > 0.5 * width;
    if (op.ok()) base = op;
  }
  // The walking-speed verdicts were GO, so some v > 0 is feasible (the drag
  // vanishes with v): when v^ lies below the tolerance, step down to one.
  for (int k = 0; lo == 0.0 && k < kMaxSpeedEvaluations; ++k) {
    hi *= 0.125;
    const OperatingPoint op = evaluate(hi);
    if (op.ok() && hi <= top(op) * (1.0 + kFeasibleSlack)) {
      lo = hi;
      lo_op = op;
    }
  }
  // None: the traction reserve at walking speed was within the operating
  // point's tolerance of 0 (the edge of the traction verdict); reported
  // from the walking-speed point at the full tolerance.
  if (lo == 0.0) {
    refine_op0();
    return NoGo(op0.ok() ? SpeedLimit::kTraction : NoGoReason(op0), op0, count);
  }
  // What fails just above lo: the speed tried there, or else (ended by
  // T(lo) - lo) the envelope.
  const SpeedLimit found =
      hi_tried && hi - lo <= kSpeedTol ? hi_limit_found : SpeedLimit::kPowertrain;
  return Moving(vehicle, lo, found, lo_op, count, cutoff);
}

SpeedResult CombineBothWays(const SpeedResult& up, const SpeedResult& down, double cutoff_m_per_s) {
  const bool up_slower = up.nogo || (!down.nogo && up.speed_m_per_s <= down.speed_m_per_s);
  SpeedResult r = up_slower ? up : down;
  r.solves = up.solves + down.solves;
  r.wheel_work = up.wheel_work + down.wheel_work;
  const double a = up.speed_m_per_s, b = down.speed_m_per_s;
  r.speed_m_per_s = (up.nogo || down.nogo || a <= 0.0 || b <= 0.0) ? 0.0 : 2.0 * a * b / (a + b);
  r.go = !r.nogo && r.speed_m_per_s > 0.0 && r.speed_m_per_s >= cutoff_m_per_s;
  return r;
}

SpeedResult ComputeSpeedMadeGood(const VehicleModel& model, const SpeedVehicle& vehicle,
                                 double slope_pct, TravelDirection direction,
                                 const UnitSpeedLimits& limits, const SpeedOptions& options) {
  switch (direction) {
    case TravelDirection::kUp:
      return ComputeSpeedMadeGood(model, vehicle, slope_pct, limits, options);
    case TravelDirection::kDown:
      return ComputeSpeedMadeGood(model, vehicle, -slope_pct, limits, options);
    case TravelDirection::kBoth:
      break;
  }
  const SpeedResult up = ComputeSpeedMadeGood(model, vehicle, slope_pct, limits, options);
  const SpeedResult down = ComputeSpeedMadeGood(model, vehicle, -slope_pct, limits, options);
  return CombineBothWays(up, down, options.cutoff_m_per_s);
}

void EvaluateSpeedBatch(const SpeedCase* cases, std::size_t count, const SpeedVehicle& vehicle,
                        TravelDirection direction, const SpeedOptions& options, int threads,
                        SpeedResult* results) {
  Validate(options);
  for (std::size_t k = 0; k < count; ++k) CheckSlope(cases[k].slope_pct);
  // Blocks of a few units: a unit costs 10-100 us, so the shared counter stays cold.
  constexpr std::size_t kBlock = 8;
  ParallelForBlocks(count, kBlock, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      results[k] = ComputeSpeedMadeGood(*cases[k].model, vehicle, cases[k].slope_pct, direction,
                                        cases[k].limits, options);
    }
  });
}

namespace {

struct SideSearch {
  double end_pct = 0.0;
  SpeedLimit reason = SpeedLimit::kTraction;
};

/// The steepest GO slope on one side (sign +1 uphill, -1 downhill), level GO.
SideSearch SearchSide(const VehicleModel& model, const SpeedVehicle& vehicle,
                      const UnitSpeedLimits& limits, const SpeedOptions& options, double sign,
                      double max_slope_pct, double tol_pct, int* solves) {
  auto go_at = [&](double s, SpeedLimit* reason) {
    const SpeedResult r = ComputeSpeedMadeGood(model, vehicle, sign * s, limits, options);
    *solves += r.solves;
    *reason = r.limited_by;
    return r.go;
  };
  SideSearch out;
  double go = 0.0, nogo = -1.0;
  SpeedLimit reason = SpeedLimit::kTraction;
  for (double s = 10.0;; s = std::min(2.0 * s, max_slope_pct)) {  // bracket
    if (!go_at(s, &reason)) {
      nogo = s;
      out.reason = reason;
      break;
    }
    go = s;
    if (s >= max_slope_pct) break;
  }
  if (nogo < 0.0) {
    out.end_pct = go;
    return out;
  }
  while (nogo - go > tol_pct) {
    const double mid = 0.5 * (go + nogo);
    if (go_at(mid, &reason)) {
      go = mid;
    } else {
      nogo = mid;
      out.reason = reason;
    }
  }
  out.end_pct = go;
  return out;
}

}  // namespace

GoSlopeInterval ComputeGoSlopeInterval(const VehicleModel& model, const SpeedVehicle& vehicle,
                                       const UnitSpeedLimits& limits, const SpeedOptions& options,
                                       double max_slope_pct, double tol_pct) {
  if (!(max_slope_pct > 0.0 && max_slope_pct < kMaxGoNoGoSlopePct)) {
    ThrowBadOption("max_slope_pct", FormatNumber(max_slope_pct), "a slope in (0, 1000) %");
  }
  if (!(tol_pct > 0.0 && std::isfinite(tol_pct))) {
    ThrowBadOption("tol_pct", FormatNumber(tol_pct), "a finite tolerance > 0");
  }
  GoSlopeInterval out;
  const SpeedResult level = ComputeSpeedMadeGood(model, vehicle, 0.0, limits, options);
  out.solves = level.solves;
  if (!level.go) {
    out.up_reason = out.down_reason = level.limited_by;
    return out;
  }
  out.empty = false;
  const SideSearch up =
      SearchSide(model, vehicle, limits, options, 1.0, max_slope_pct, tol_pct, &out.solves);
  const SideSearch down =
      SearchSide(model, vehicle, limits, options, -1.0, max_slope_pct, tol_pct, &out.solves);
  out.up_pct = up.end_pct;
  out.up_reason = up.reason;
  out.down_pct = down.end_pct;
  out.down_reason = down.reason;
  return out;
}

void ApplyVciVerdict(const VciGoNoGoResult& vci, SpeedResult* speed) {
  if (!vci.applies || vci.go || speed->nogo) return;
  speed->nogo = true;
  speed->go = false;
  speed->limited_by = SpeedLimit::kConeIndex;
  speed->speed_m_per_s = 0.0;
  speed->wheel_force_N = 0.0;
  speed->wheel_power_W = 0.0;
}

}  // namespace terramob
