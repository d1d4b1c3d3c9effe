#include "terramob/products/operating_point.hpp"

#include <algorithm>
#include <cmath>

#include "terramob/numerics/root_finding.hpp"

namespace terramob {
namespace {

// Brent on the slip: bracket narrower than 1e-9 ends the search (far below
// any effect on the speed); evaluations bounded for a status, not a hang.
constexpr double kSlipTol = 1e-9;
constexpr int kMaxEvaluations = 60;
// Secant steps tried from a nearby operating point before the full bracket.
constexpr int kWarmSteps = 3;
// [-] the first step below zero slip of the braking bracket, doubled to the
// skid limit (-0.05, -0.15, -0.35, -0.75, -1): the braking slips of the
// FED-Alpha on the KRC soils 5-30 % downhill are -0.01 to -0.16.
constexpr double kBrakingStep = 0.05;
// [-] the slip scale of the driving bracket's variable t = 1 - exp(-i / k).
// The mobilised shear 1 - exp(-j/K) (T3) with j growing like i x over the
// contact makes g(i) rise steeply at small slips and level off, like
// 1 - exp(-i / k) with k of order K / L (shear modulus over contact length,
// about 0.05-0.3 for the tires and soils here); in t that curve is close to
// a straight line, which Brent's secant and inverse quadratic steps follow
// in fewer solves. The root is the same (t is monotone); only the number of
// solves changes (measured: docs/PERFORMANCE.md).
constexpr double kSlipScale = 0.15;

double SlipScaleT(double slip) { return -std::expm1(-slip / kSlipScale); }
double SlipOfScaleT(double t) { return -kSlipScale * std::log1p(-t); }

// Halvings of the braking bracket's last step that look for a mobile
// state below the root when the step's end is not mobile (the step is at
// most 0.4, so to 0.4 / 2^8 = 1.6e-3 in slip).
constexpr int kMobileEdgeHalvings = 8;

// The braking step from b (mobile, g > 0) down to a met a state that is not
// mobile. Halving [a, b] for a mobile state with g <= 0: found, it is the
// new a (and *mobile is true again); a mobile state with g > 0 is the new
// b, one that is not mobile the new a. False (and *mobile false) when none
// is found: the vehicle stops being mobile before g reaches 0.
template <typename G>
bool BracketAboveNotMobile(G& g, bool* mobile, double* a, double* fa, double* b, double* fb) {
  double not_mobile = *a;
  for (int k = 0; k < kMobileEdgeHalvings; ++k) {
    const double mid = 0.5 * (not_mobile + *b);
    *mobile = true;
    const double f = g(mid);
    if (!*mobile) {
      not_mobile = mid;
    } else if (f <= 0.0) {
      *a = mid;
      *fa = f;
      return true;
    } else {
      *b = mid;
      *fb = f;
    }
  }
  *mobile = false;
  return false;
}

}  // namespace

double RequiredWheelForce(const VehicleModel& model, const VehicleState& state) {
  double force = 0.0;
  const std::vector<AxleParams>& axles = model.vehicle().axles;
  for (std::size_t k = 0; k < state.axles.size(); ++k) {
    force += state.axles[k].tires * state.axles[k].wheel.torque_Nm / axles[k].tire.rolling_radius_m;
  }
  return force;
}

OperatingPoint SolveOperatingPoint(const VehicleModel& model, double slope_rad, double drag_N,
                                   double drag_height_m, double slip_limit, VehicleState* work,
                                   const OperatingPoint* near, const double* drawbar_at_limit_N,
                                   double tolerance) {
  VehicleState local;
  VehicleState& s = work ? *work : local;
  OperatingPoint op;
  op.drag_N = drag_N;
  const double tol = tolerance * model.vehicle().weight_N;
  // The verdicts at the bracket's ends keep the full tolerance whatever the
  // root's: traction and braking do not move with `tolerance`.
  const double verdict_tol = std::min(tolerance, kOperatingPointTol) * model.vehicle().weight_N;
  bool mobile = true;
  double force = 0.0;  // F_req of the latest solve
  auto g = [&](double slip) {
    const double previous_x = s.slip, previous_g = s.drawbar_N, previous_force = force;
    const bool had = op.solves > 0;
    model.SolveWithPathForce(slip, slope_rad, drag_N, drag_height_m, &s);
    ++op.solves;
    op.wheel_work += s.wheel_evaluations;
    force = RequiredWheelForce(model, s);
    if (s.status != VehicleStatus::kOk && mobile) {
      mobile = false;
      op.vehicle_status = s.status;
    }
    if (had && slip != previous_x) {  // the secant over the last two solves
      const double secant = (s.drawbar_N - previous_g) / (slip - previous_x);
      if (secant > 0.0 && std::isfinite(secant)) {
        op.dg_dslip = secant;
        op.dforce_dslip = (force - previous_force) / (slip - previous_x);
      }
    }
    return s.drawbar_N;
  };
  const bool warm = near != nullptr && near->ok();
  auto finish = [&](OperatingPointStatus status) {
    op.status = mobile ? status : OperatingPointStatus::kNotMobile;
    op.slip = s.slip;
    op.wheel_force_N = force;
    if (op.dg_dslip == 0.0 && warm) {  // met at the first trial: the nearby root's
      op.dg_dslip = near->dg_dslip;
      op.dforce_dslip = near->dforce_dslip;
    }
    return op;
  };

  // From a nearby root: g(i_near) = F_a,near - F_a, so the Newton step on its
  // dg/di predicts the slip of this drag.
  double x0 = warm ? near->slip : 0.0;
  if (warm && near->dg_dslip > 0.0) x0 += (drag_N - near->drag_N) / near->dg_dslip;
  x0 = std::clamp(x0, kSkidSlip, slip_limit);
  double g0 = g(x0);
  if (!mobile) return finish(OperatingPointStatus::kNotMobile);
  if (std::fabs(g0) <= tol) return finish(OperatingPointStatus::kOk);
  // Warm: secant steps from the nearby root, with its dg/di to begin.
  double slope = warm ? near->dg_dslip : 0.0;
  for (int step = 0; slope > 0.0 && step < kWarmSteps; ++step) {
    const double x1 = std::clamp(x0 - g0 / slope, kSkidSlip, slip_limit);
    if (x1 == x0) break;
    const double g1 = g(x1);
    if (!mobile) return finish(OperatingPointStatus::kNotMobile);
    if (std::fabs(g1) <= tol) return finish(OperatingPointStatus::kOk);
    if ((g1 > 0.0) != (g0 > 0.0)) {
      const RootResult root = x0 < x1
                                  ? SolveBrent(g, x0, g0, x1, g1, tol, kSlipTol, kMaxEvaluations)
                                  : SolveBrent(g, x1, g1, x0, g0, tol, kSlipTol, kMaxEvaluations);
      if (mobile && s.slip != root.x) g(root.x);
      if (mobile && !root.converged) {
        mobile = false;
        op.vehicle_status = VehicleStatus::kNotConverged;
      }
      return finish(OperatingPointStatus::kOk);
    }
    slope = (g1 - g0) / (x1 - x0);
    x0 = x1;
    g0 = g1;
  }
  double a = x0, fa = g0, b = x0, fb = g0;
  if (g0 < 0.0) {  // more slip needed
    if (x0 >= slip_limit) return finish(OperatingPointStatus::kTraction);
    b = slip_limit;
    if (drawbar_at_limit_N != nullptr && !warm) {
      fb = *drawbar_at_limit_N;
      if (fb < 0.0) return finish(OperatingPointStatus::kTraction);
    } else {
      fb = g(b);
      if (!mobile) return finish(OperatingPointStatus::kNotMobile);
      if (fb < -verdict_tol) return finish(OperatingPointStatus::kTraction);
    }
  } else {  // less slip: try zero slip before the skid limit
    if (x0 > 0.0) {
      a = 0.0;
      fa = g(a);
      if (!mobile) return finish(OperatingPointStatus::kNotMobile);
    }
    // Then down in doubling steps to the skid limit, so that a root near
    // zero slip is bracketed without the states far below it (the vehicle
    // can be immobilised at the skid limit where it brakes at -0.2).
    for (double step = kBrakingStep; fa > 0.0; step *= 2.0) {
      b = a;
      fb = fa;
      if (a <= kSkidSlip) return finish(OperatingPointStatus::kBraking);
      a = std::max(kSkidSlip, a - step);
      fa = g(a);
      if (!mobile) {  // the root may lie above where the vehicle stops being mobile
        if (!BracketAboveNotMobile(g, &mobile, &a, &fa, &b, &fb)) {
          return finish(OperatingPointStatus::kNotMobile);
        }
        op.vehicle_status = VehicleStatus::kOk;
        break;
      }
      if (a == kSkidSlip) {  // within the tolerance of 0 there, the root is the skid
        if (fa > verdict_tol) return finish(OperatingPointStatus::kBraking);
        break;
      }
    }
  }
  RootResult root;
  if (a >= 0.0) {  // driving: Brent in t (SlipScaleT)
    const double ta = SlipScaleT(a), tb = SlipScaleT(b);
    auto g_t = [&](double t) { return g(t == ta ? a : t == tb ? b : SlipOfScaleT(t)); };
    // dt/di = exp(-i/k)/k is smallest at b: a t-width below this is a slip
    // width below kSlipTol.
    const double t_tol = kSlipTol * std::exp(-b / kSlipScale) / kSlipScale;
    root = SolveBrent(g_t, ta, fa, tb, fb, tol, t_tol, kMaxEvaluations);
    root.x = root.x == ta ? a : root.x == tb ? b : SlipOfScaleT(root.x);
  } else {
    root = SolveBrent(g, a, fa, b, fb, tol, kSlipTol, kMaxEvaluations);
  }
  if (!mobile) return finish(OperatingPointStatus::kNotMobile);
  if (s.slip != root.x) g(root.x);
  if (!mobile) return finish(OperatingPointStatus::kNotMobile);
  if (!root.converged) {
    mobile = false;
    op.vehicle_status = VehicleStatus::kNotConverged;
  }
  return finish(OperatingPointStatus::kOk);
}

}  // namespace terramob
