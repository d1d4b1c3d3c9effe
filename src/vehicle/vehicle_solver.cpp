#include "terramob/vehicle/vehicle_solver.hpp"

#include <algorithm>
#include <cmath>

#include "terramob/numerics/root_finding.hpp"
#include "terramob/vehicle/axle_loads.hpp"
#include "terramob/vehicle/nested_start.hpp"
#include "terramob/vehicle/track_overlap.hpp"

namespace terramob {
namespace {

// Free-rolling slip: torque balance to 1e-9 of the wheel's load times r_e,
// slip bracket to 1e-10 (both far below any measurable effect).
constexpr double kFreeRollingTorqueTol = 1e-9;
constexpr double kFreeRollingSlipTol = 1e-10;
constexpr int kFreeRollingMaxEvaluations = 60;

// A previous state's V3 residual slope dg/dDP is used for the first step
// only inside this range: g = DP(loads(DP)) - DP has slope -1 plus the load
// transfer's effect (-0.97 to -0.99 for the FED-Alpha); outside it the
// first step is the fixed-point step (slope -1).
constexpr double kResidualSlopeMin = -2.0;
constexpr double kResidualSlopeMax = -0.5;

// The axle loads of three or more axles are balanced to a tenth of the V3
// tolerance, so that their error does not show in DP.
constexpr double kLoadToleranceOfV3 = 0.1;

// The work budget of one state (MODEL.md V3, "Stopping rules of the nested
// solves"): wheel solves plus their contact-integral evaluations. The
// nested solves (V3, the body of V1, each axle's load, the free-rolling
// slip, the wheel's balance) each stop by their own iteration limit; the
// product of the limits is bounded but, where every level runs to its limit
// (a ground response with jumps, every root met at the bisection rate),
// astronomically large. Once the budget is spent every solve stops where it
// is and the state is not-converged (Dennis and Schnabel 1996, sect. 7.2: an
// iteration limit as the last stopping rule). The most any state of the
// bundled terrains and vehicles uses is 88,795, under a third of it; a
// state that spends it takes ~0.3 s in a Release build, ~3 s under the
// fuzz targets' sanitizers (their limit per input is 10 s).
constexpr long kMaxWheelEvaluations = 300000;

bool Exhausted(long work) { return work >= kMaxWheelEvaluations; }

// Adds a wheel solve to the work of its state.
void Count(const WheelResult& wheel, long* work) { *work += 1 + wheel.evaluations; }

double FirstStepSlope(const VehicleState* previous) {
  const double slope = previous ? previous->residual_slope : 0.0;
  return slope >= kResidualSlopeMin && slope <= kResidualSlopeMax ? slope : -1.0;
}

VehicleStatus FromWheel(WheelStatus status) {
  switch (status) {
    case WheelStatus::kOk:
      return VehicleStatus::kOk;
    case WheelStatus::kImmobilisedHub:
      return VehicleStatus::kImmobilisedHub;
    case WheelStatus::kImmobilisedBelly:
      return VehicleStatus::kImmobilisedBelly;
    case WheelStatus::kNotConverged:
      return VehicleStatus::kNotConverged;
  }
  return VehicleStatus::kNotConverged;
}

}  // namespace

const char* ToString(VehicleStatus status) {
  switch (status) {
    case VehicleStatus::kOk:
      return "ok";
    case VehicleStatus::kImmobilisedHub:
      return "immobilised-hub";
    case VehicleStatus::kImmobilisedBelly:
      return "immobilised-belly";
    case VehicleStatus::kNotConverged:
      return "not-converged";
    case VehicleStatus::kAxleLiftOff:
      return "axle-lift-off";
  }
  return "?";
}

VehicleModel::VehicleModel(const VehicleParams& vehicle, const TerrainParams& terrain,
                           const VehicleOptions& options)
    : vehicle_(vehicle), options_(options) {
  Validate(options);
  wheels_.reserve(vehicle.axles.size());
  rut_source_.assign(vehicle.axles.size(), -1);
  for (std::size_t k = 0; k < vehicle.axles.size(); ++k) {
    wheels_.push_back(MakeWheelTerrainModel(terrain, vehicle.axles[k].tire,
                                            vehicle.ground_clearance_m, options.wheel));
    // MODEL.md MP1: the nearest preceding axle whose track overlaps this one's.
    for (std::size_t j = k; j-- > 0;) {
      if (TracksOverlap(vehicle.axles[j], vehicle.axles[k])) {
        rut_source_[k] = static_cast<int>(j);
        break;
      }
    }
  }
  if (UsesNestedStart(vehicle, terrain, options)) {
    coarse_ = std::make_shared<const VehicleModel>(vehicle, terrain, NestedStartOptions(options));
  }
}

double VehicleModel::FreeRollingSlip(std::size_t axle, double load_N, const RutState& rut,
                                     double slip_max, double slope_rad, WheelResult* wheel,
                                     long* work) const {
  const WheelTerrainModel& model = *wheels_[axle];
  // With the work budget spent, T = 0 ends Brent's search at its next step
  // (the wheel then is not-converged, below).
  auto torque = [&](double slip) {
    if (Exhausted(*work)) return 0.0;
    const WheelResult previous = *wheel;
    *wheel = model.SolveOnSlope(load_N, slip, slope_rad, rut,
                                previous.load_N > 0.0 ? &previous : nullptr);
    Count(*wheel, work);
    return wheel->torque_Nm;
  };
  // A towed wheel on soil needs a slight skid: T(0) >= 0 > T(-1).
  const double hi = std::min(0.0, slip_max);
  const double t_hi = torque(hi);
  if (t_hi <= 0.0) return hi;
  const double lo = -1.0;
  const double t_lo = torque(lo);
  const double tol = kFreeRollingTorqueTol * std::max(load_N, 1.0) * model.tire().rolling_radius_m;
  const RootResult root =
      SolveBrent(torque, lo, t_lo, hi, t_hi, tol, kFreeRollingSlipTol, kFreeRollingMaxEvaluations);
  if (wheel->slip != root.x) {
    *wheel = model.SolveOnSlope(load_N, root.x, slope_rad, rut);
    Count(*wheel, work);
  }
  if ((!root.converged || Exhausted(*work)) && wheel->status == WheelStatus::kOk)
    wheel->status = WheelStatus::kNotConverged;
  return root.x;
}

RutState VehicleModel::RutMet(std::size_t axle, const VehicleState& state) const {
  const int source = options_.multipass ? rut_source_[axle] : -1;
  return source >= 0 ? state.axles[static_cast<std::size_t>(source)].wheel.rut : RutState{};
}

void VehicleModel::SolveAxle(std::size_t k, double slip, double load_N, const WheelResult* hint,
                             VehicleState* state) const {
  const AxleParams& axle = vehicle_.axles[k];
  AxleState& out = state->axles[k];
  out.load_N = load_N;
  out.tires = axle.tires;
  out.rut_from_axle = options_.multipass ? rut_source_[k] : -1;
  const RutState rut = RutMet(k, *state);
  const double tire_load = load_N / axle.tires;
  if (axle.driven) {
    out.slip = slip;
    out.wheel = wheels_[k]->SolveOnSlope(tire_load, slip, state->slope_rad, rut, hint);
    Count(out.wheel, &state->wheel_evaluations);
  } else {
    // FreeRollingSlip starts from the wheel it is given.
    if (hint != &out.wheel) out.wheel = hint ? *hint : WheelResult{};
    out.slip = FreeRollingSlip(k, tire_load, rut, slip, state->slope_rad, &out.wheel,
                               &state->wheel_evaluations);
  }
}

void VehicleModel::SolveWheels(double slip, const std::vector<double>& loads_N,
                               VehicleState* state) const {
  // Wheels already in the state (previous V3 iteration or previous slip)
  // warm-start the new solves.
  const bool have_hints = state->axles.size() == vehicle_.axles.size();
  state->axles.resize(vehicle_.axles.size());
  for (std::size_t k = 0; k < vehicle_.axles.size(); ++k) {
    SolveAxle(k, slip, loads_N[k], have_hints ? &state->axles[k].wheel : nullptr, state);
  }
}

/// The ground under the axles at one slip, for SolveCompliantAxleLoads: each
/// axle's tires solved in the ruts of the axles before it. The last solve
/// of an axle under load warm-starts the next (a solve at zero load, a wheel
/// off the ground, carries no hint).
class VehicleModel::Ground final : public AxleGround {
 public:
  Ground(const VehicleModel& model, double slip, VehicleState* state)
      : model_(model), slip_(slip), state_(state), hints_(state->axles.size()) {
    for (std::size_t k = 0; k < hints_.size(); ++k) hints_[k] = state->axles[k].wheel;
  }
  bool Exhausted() override { return terramob::Exhausted(state_->wheel_evaluations); }
  double ContactDepth(std::size_t axle) override {
    return model_.wheels_[axle]->ContactDepth(model_.RutMet(axle, *state_));
  }
  double Sinkage(std::size_t axle, double load_N) override {
    WheelResult& hint = hints_[axle];
    model_.SolveAxle(axle, slip_, load_N, Usable(hint) ? &hint : nullptr, state_);
    const WheelResult& wheel = state_->axles[axle].wheel;
    if (Usable(wheel)) hint = wheel;
    return wheel.sinkage_m;
  }

 private:
  static bool Usable(const WheelResult& w) {
    return w.load_N > 0.0 && w.status == WheelStatus::kOk;
  }
  const VehicleModel& model_;
  double slip_;
  VehicleState* state_;
  std::vector<WheelResult> hints_;
};

CompliantLoadResult VehicleModel::SolveCompliantLoads(double slip, double slope_rad, double force_N,
                                                      double height_m, VehicleState* state) const {
  const std::size_t n = vehicle_.axles.size();
  state->axles.resize(n);
  std::vector<double> loads(n), compliance(n);
  for (std::size_t k = 0; k < n; ++k) {
    loads[k] = state->axles[k].load_N;
    compliance[k] = state->axles[k].compliance_m_per_N;
  }
  Ground ground(*this, slip, state);
  CompliantLoadOptions load_options;
  load_options.load_tolerance_N =
      kLoadToleranceOfV3 * options_.drawbar_tolerance * vehicle_.weight_N;
  const CompliantLoadResult result =
      SolveCompliantAxleLoads(vehicle_, slope_rad, force_N, height_m, ground, state->body,
                              load_options, &loads, &compliance);
  for (std::size_t k = 0; k < n; ++k) state->axles[k].compliance_m_per_N = compliance[k];
  if (!result.tipped) state->body = result.body;
  return result;
}

void VehicleModel::Summarise(VehicleState* s) const {
  double wheel_net = 0.0, thrust = 0.0, torque = 0.0, power_per_speed = 0.0;
  bool full_slip = false;
  s->status = VehicleStatus::kOk;
  for (std::size_t k = 0; k < s->axles.size(); ++k) {
    const AxleState& a = s->axles[k];
    const double n = a.tires;
    const double r_e = vehicle_.axles[k].tire.rolling_radius_m;
    thrust += n * a.wheel.thrust_N;
    wheel_net += n * a.wheel.drawbar_N;
    torque += n * a.wheel.torque_Nm;
    // omega_k / v = 1 / ((1 - i_k) r_e) (MODEL.md N1).
    if (a.slip >= 1.0) {
      full_slip = full_slip || a.wheel.torque_Nm != 0.0;
    } else {
      power_per_speed += n * a.wheel.torque_Nm / ((1.0 - a.slip) * r_e);
    }
    if (s->status == VehicleStatus::kOk) s->status = FromWheel(a.wheel.status);
  }
  s->thrust_N = thrust;
  s->drawbar_N = wheel_net - s->weight_N * std::sin(s->slope_rad);  // V3
  s->resistance_N = thrust - s->drawbar_N;
  s->torque_Nm = torque;
  // MODEL.md N1: eta = (DP + W sin alpha) v / sum(T omega), the wheels' own net
  // pull (DP on level ground); no useful work when it is <= 0 or v = 0.
  s->tractive_efficiency =
      (wheel_net > 0.0 && !full_slip && power_per_speed > 0.0) ? wheel_net / power_per_speed : 0.0;
  s->rut_depth_m = s->axles.back().wheel.sinkage_m;
}

VehicleState VehicleModel::SolveAtDrawbar(double slip, double slope_rad, double drawbar_N,
                                          const VehicleState* previous) const {
  VehicleState state;
  if (previous) {  // the wheels' warm starts, as in Solve
    state.axles = previous->axles;
    state.body = previous->body;
  }
  state.slip = slip;
  state.slope_rad = slope_rad;
  state.weight_N = vehicle_.weight_N;
  bool lift_off = false, loads_converged = true;
  if (vehicle_.axles.size() >= 3) {
    const CompliantLoadResult result =
        SolveCompliantLoads(slip, slope_rad, drawbar_N, vehicle_.hitch_height_m, &state);
    lift_off = result.tipped;
    loads_converged = result.converged;
  } else {
    std::vector<double> loads;
    lift_off = ComputeAxleLoads(vehicle_, slope_rad, drawbar_N, {}, &loads).lift_off;
    SolveWheels(slip, loads, &state);
  }
  Summarise(&state);
  if (lift_off) {
    state.status = VehicleStatus::kAxleLiftOff;
  } else if (!loads_converged && state.status == VehicleStatus::kOk) {
    state.status = VehicleStatus::kNotConverged;
  }
  return state;
}

void VehicleModel::SolveWithPathForce(double slip, double slope_rad, double force_N,
                                      double height_m, VehicleState* state) const {
  state->slip = slip;
  state->slope_rad = slope_rad;
  state->weight_N = vehicle_.weight_N;
  state->iterations = 0;
  state->wheel_evaluations = 0;
  state->residual_slope = 0.0;
  bool lift_off = false, converged = true;
  if (vehicle_.axles.size() >= 3) {
    // V1 with the sinkages in series with the springs (compliant_axle_loads.hpp).
    const CompliantLoadResult result =
        SolveCompliantLoads(slip, slope_rad, force_N, height_m, state);
    lift_off = result.tipped;
    converged = result.converged;
    state->iterations = result.evaluations;
  } else {
    std::vector<double> loads;
    lift_off = ComputeAxleLoads(vehicle_, slope_rad, force_N, height_m, {}, &loads).lift_off;
    SolveWheels(slip, loads, state);
    state->iterations = 1;
  }
  Summarise(state);
  state->drawbar_N -= force_N;
  state->resistance_N = state->thrust_N - state->drawbar_N;
  if (lift_off) {
    state->status = VehicleStatus::kAxleLiftOff;
  } else if (!converged && state->status == VehicleStatus::kOk) {
    state->status = VehicleStatus::kNotConverged;
  }
}

VehicleState VehicleModel::Solve(double slip, double slope_rad, double drawbar_guess_N,
                                 const VehicleState* previous) const {
  if (previous || !coarse_) return SolveFrom(slip, slope_rad, drawbar_guess_N, previous, 0);
  // The nested start (nested_start.hpp): the coarse model's state, when mobile.
  const VehicleState start = coarse_->Solve(slip, slope_rad, drawbar_guess_N);
  if (start.status != VehicleStatus::kOk)
    return SolveFrom(slip, slope_rad, drawbar_guess_N, nullptr, 0);
  return SolveFrom(slip, slope_rad, start.drawbar_N, &start, start.wheel_evaluations);
}

VehicleState VehicleModel::SolveFrom(double slip, double slope_rad, double drawbar_guess_N,
                                     const VehicleState* previous, long work_spent) const {
  VehicleState state;
  state.wheel_evaluations = work_spent;
  if (previous) {
    state.axles = previous->axles;
    state.body = previous->body;
  }
  state.slip = slip;
  state.slope_rad = slope_rad;
  state.weight_N = vehicle_.weight_N;
  const bool compliant = vehicle_.axles.size() >= 3;
  std::vector<double> loads(vehicle_.axles.size());
  bool lift_off = false, loads_converged = true;
  // g(DP) = DP delivered by the wheels under the loads of DP, minus DP.
  auto residual = [&](double dp) {
    if (compliant) {
      const CompliantLoadResult result =
          SolveCompliantLoads(slip, slope_rad, dp, vehicle_.hitch_height_m, &state);
      lift_off = result.tipped;
      loads_converged = result.converged;
    } else {
      lift_off = ComputeAxleLoads(vehicle_, slope_rad, dp, {}, &loads).lift_off;
      SolveWheels(slip, loads, &state);
    }
    Summarise(&state);
    ++state.iterations;
    return state.drawbar_N - dp;
  };
  const double tol = options_.drawbar_tolerance * vehicle_.weight_N;
  auto converged = [&](double g) { return std::fabs(g) <= tol && loads_converged; };
  // V3 by the secant method on g, started with a Newton step on the previous
  // state's residual slope (the fixed-point step dp + g without one).
  double dg_ddp = FirstStepSlope(previous);
  bool dg_ddp_measured = false;
  double dp0 = drawbar_guess_N, g0 = residual(dp0);
  bool done = converged(g0);
  double dp1 = dp0 - g0 / dg_ddp;
  // Stopping rule: |g| within the tolerance with converged loads; else
  // not-converged after max_iterations residuals or the work budget.
  while (!done && state.iterations < options_.max_iterations &&
         !Exhausted(state.wheel_evaluations)) {
    const double g1 = residual(dp1);
    const double secant = (g1 - g0) / (dp1 - dp0);
    if (secant != 0.0 && std::isfinite(secant)) {
      dg_ddp = secant;
      dg_ddp_measured = true;
    }
    if (converged(g1)) {
      done = true;
      break;
    }
    const double next = dg_ddp_measured ? dp1 - g1 / dg_ddp : dp1 + g1;
    dp0 = dp1;
    g0 = g1;
    dp1 = std::isfinite(next) ? next : dp1 + g1;
  }
  // Met at the first residual, the solve keeps the previous state's slope.
  state.residual_slope = dg_ddp_measured ? dg_ddp : (previous ? previous->residual_slope : 0.0);
  if (lift_off) {
    state.status = VehicleStatus::kAxleLiftOff;
  } else if (!done && state.status == VehicleStatus::kOk) {
    state.status = VehicleStatus::kNotConverged;
  }
  return state;
}

}  // namespace terramob
