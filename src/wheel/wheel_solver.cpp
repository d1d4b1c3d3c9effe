#include "terramob/wheel/wheel_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/number_format.hpp"
#include "terramob/core/error.hpp"
#include "terramob/laws/bulldozing.hpp"
#include "terramob/laws/slip_sinkage.hpp"
#include "terramob/laws/slope_bearing.hpp"
#include "terramob/numerics/root_finding.hpp"
#include "terramob/numerics/vector_math.hpp"

namespace terramob {
namespace {

// Relative bracket width below which a root is accepted whatever f says
// (the contact integrals are smooth; this only stops a stalled search).
constexpr double kRootXTol = 1e-13;  // [m]
// The path's pressure at z(pg) must be pg to this fraction (rounding of
// z = (p/k)^(1/n) and back is far smaller; an underflow gives 0).
constexpr double kPressureReproduction = 1.0 - 1e-6;
// Doublings of the elastic bracket before the hub (SolveElastic).
constexpr int kMaxBracketDoublings = 64;

/// Fz(x) - Wz for the unknown x of one mode (z0 rigid, delta elastic). It
/// keeps the last two evaluations: the integrals of the root are reused,
/// and their secant is dFz/dx for the next warm start.
template <typename IntegrateAt>
class VerticalBalance {
 public:
  VerticalBalance(IntegrateAt integrate, double load_N) : integrate_(integrate), load_N_(load_N) {}
  double operator()(double x) {
    prev_x_ = x_;
    prev_f_ = f_;
    last_ = integrate_(x);
    x_ = x;
    f_ = last_.vertical_N - load_N_;
    ++evaluations_;
    return f_;
  }
  const ContactIntegrals& IntegralsAt(double x) {
    if (x != x_) (*this)(x);
    return last_;
  }
  /// [N/m] secant of the last two evaluations, 0 when unknown.
  double Slope() const {
    const double dx = x_ - prev_x_;
    return std::isfinite(dx) && dx != 0.0 ? (f_ - prev_f_) / dx : 0.0;
  }
  int evaluations() const { return evaluations_; }

 private:
  IntegrateAt integrate_;
  double load_N_;
  ContactIntegrals last_;
  double x_ = std::numeric_limits<double>::quiet_NaN(), f_ = 0.0;
  double prev_x_ = std::numeric_limits<double>::quiet_NaN(), prev_f_ = 0.0;
  int evaluations_ = 0;
};

/// [N] Wz - Fz(x0) for a warm start at `load_N` from `hint`: the load change
/// from the force the hint's unknown x0 carries (its load within the
/// vertical tolerance), so that the first trial is the Newton step onto the
/// new load whatever the hint's own residual. A hint without that force (a
/// result built by hand) steps from its load.
double HintForceChange(double load_N, const WheelResult& hint) {
  return load_N - (hint.vertical_N > 0.0 ? hint.vertical_N : hint.load_N);
}

/// Secant steps from a previous solution x0 with its slope dFz/dx, staying
/// inside the mode's domain (lo, hi); Brent once the root is bracketed.
/// x0 carried the force Fz(x0) (HintForceChange), so the first trial is its
/// Newton step onto the new load, x0 + (Wz - Fz(x0)) / slope (x0 itself if
/// that leaves the domain).
/// False when a step leaves the domain (the mode may have changed) or the
/// search stalls: the caller then solves from scratch.
template <typename F>
bool WarmSolve(F& f, double x0, double slope, double force_change_N, double lo, double hi,
               double f_tol, int max_evaluations, RootResult* out) {
  constexpr int kMaxSecantSteps = 4;
  if (!(x0 > lo && x0 < hi)) return false;
  const double predicted = x0 + force_change_N / slope;
  double xa = predicted > lo && predicted < hi ? predicted : x0;
  double fa = f(xa);
  if (std::fabs(fa) <= f_tol) {
    *out = {xa, fa, 1, true};
    return true;
  }
  for (int step = 0; step < kMaxSecantSteps; ++step) {
    const double xb = xa - fa / slope;
    if (!(xb > lo && xb < hi)) return false;
    const double fb = f(xb);
    if (std::fabs(fb) <= f_tol) {
      *out = {xb, fb, step + 2, true};
      return true;
    }
    if ((fa < 0.0) != (fb < 0.0)) {
      *out = SolveBrent(f, xa, fa, xb, fb, f_tol, kRootXTol, max_evaluations);
      return out->converged;
    }
    slope = (fb - fa) / (xb - xa);
    if (!(slope > 0.0)) return false;
    xa = xb;
    fa = fb;
  }
  return false;
}

}  // namespace

const char* ToString(WheelMode mode) {
  switch (mode) {
    case WheelMode::kRigid:
      return "rigid";
    case WheelMode::kElastic:
      return "elastic";
    case WheelMode::kHardSurface:
      return "hard-surface";
    case WheelMode::kConeIndex:
      return "cone-index";
  }
  return "?";
}

const char* ToString(WheelStatus status) {
  switch (status) {
    case WheelStatus::kOk:
      return "ok";
    case WheelStatus::kImmobilisedHub:
      return "immobilised-hub";
    case WheelStatus::kImmobilisedBelly:
      return "immobilised-belly";
    case WheelStatus::kNotConverged:
      return "not-converged";
  }
  return "?";
}

double HardSurfaceDeflection(const TireParams& tire, double load_N) {
  const double r = tire.radius_m;
  const double half = 0.5 * load_N / (tire.ground_pressure_Pa * tire.width_m);
  if (half >= r) return r;
  return r - std::sqrt(r * r - half * half);
}

WheelModel::WheelModel(const TerrainParams& terrain, const TireParams& tire,
                       double ground_clearance_m, const WheelOptions& options)
    : tire_(tire), options_(options), ground_clearance_m_(ground_clearance_m) {
  if (terrain.Form() == PressureSinkageForm::kConeIndex) {
    throw std::invalid_argument(
        "WheelModel: terrain '" + terrain.id +
        "' is a cone-index terrain (MakeWheelTerrainModel chooses its model)");
  }
  Validate(options);
  rule_ = &GaussLegendreRule(options.quadrature_points);
  if (terrain.Form() == PressureSinkageForm::kHardSurface) {
    hard_surface_ = true;
    mu_ = *terrain.mu;
    hard_i0_ = terrain.hard_surface_i0;
    notes_.push_back("terrain '" + terrain.id +
                     "' is a hard surface (MODEL.md T6): thrust mu Wz (1 - exp(-i/i0)), mu = " +
                     FormatNumber(mu_) + ", i0 = " + FormatNumber(hard_i0_) +
                     "; resistance f_rr Wz");
    if (options.slope_bearing != SlopeBearing::kNone) {
      notes_.push_back(
          "terrain '" + terrain.id + "' is a hard surface: the slope bearing factors (" +
          std::string(ToString(options.slope_bearing)) + ", MODEL.md W9) do not apply");
    }
    return;
  }
  k_ = terrain.Modulus(tire.width_m);
  if (terrain.Form() == PressureSinkageForm::kBekker) {
    k_cohesive_ = *terrain.kc / tire.width_m;
    k_frictional_ = *terrain.kphi;
  } else {  // T1': keq (or kphi with kc = 0) is the frictional term alone (W9)
    k_frictional_ = k_;
  }
  slope_bearing_ = options.slope_bearing == SlopeBearing::kHansen;
  n_ = terrain.n;
  n1_ = options.slip_sinkage ? terrain.n1 : 0.0;
  soil_shear_ = terrain.SoilShear();
  cohesion_Pa_ = *terrain.cohesion_Pa;
  friction_angle_rad_ = *terrain.friction_angle_rad;
  plastic_ = !terrain.HasRepetitiveLoading();
  if (plastic_) {
    notes_.push_back("terrain '" + terrain.id +
                     "' has no repetitive-loading data (k0, Au): unloading is treated as "
                     "perfectly plastic, no rebound (MODEL.md T2)");
  } else {
    k0_ = *terrain.k0;
    Au_ = *terrain.Au;
  }
  if (terrain.HasRubberShear()) {
    rubber_shear_ = terrain.RubberShear();
    lug_ratio_ = tire.lug_ratio;
  } else {
    notes_.push_back("terrain '" + terrain.id +
                     "' has no rubber-soil shear data: soil-soil shear over the whole contact "
                     "(MODEL.md T4)");
  }
  if (options.bulldozing) {
    if (terrain.unit_weight_N_per_m3) {
      bulldozing_ = true;
      gamma_ = *terrain.unit_weight_N_per_m3;
    } else {
      notes_.push_back("terrain '" + terrain.id +
                       "' has no unit weight gamma: no bulldozing resistance (MODEL.md T7)");
    }
  }
}

double WheelModel::SlopeModulus(double slope_rad) const {
  if (!slope_bearing_ || slope_rad == 0.0) return k_;
  return SlopeBearingModulus(k_cohesive_, k_frictional_, HansenGroundFactors(slope_rad));  // W9
}

ContactSoil WheelModel::MakeSoil(double slip, const RutState& rut, double slope_rad) const {
  ContactSoil soil;
  ApplySlipSinkage(SlopeModulus(slope_rad), n_, n1_, slip, tire_.width_m, &soil.path);  // W9, T5
  soil.path.rut = rut;
  soil.path.plastic = plastic_;
  soil.n_max = n_ + n1_;  // |i| <= 1 (T5)
  soil.path.ku = plastic_ ? 0.0 : AdmissibleUnloadingStiffness(k0_, Au_, rut, soil.n_max);
  soil.path.surface_m = rut.IsVirgin() ? 0.0 : ReboundDepth(rut, soil.path.ku, plastic_);
  soil.k0 = k0_;
  soil.Au = Au_;
  soil.soil_shear = soil_shear_;
  soil.rubber_shear = rubber_shear_;
  soil.lug_ratio = lug_ratio_;
  soil.wong_reece = options_.normal_stress == NormalStressDistribution::kWongReece;
  soil.wong_reece_coefficients = options_.wong_reece;
  soil.vector_math = options_.vector_math && VectorMathAvailable();
  return soil;
}

double WheelModel::ContactDepth(const RutState& rut) const {
  if (hard_surface_ || rut.IsVirgin()) return 0.0;
  return MakeSoil(0.0, rut, 0.0).path.surface_m;
}

ContactIntegrals WheelModel::Integrate(const ContactSoil& soil, double z0, double delta,
                                       double slip) const {
  ContactShape shape{tire_.radius_m, tire_.width_m, z0, delta, slip};
  return IntegrateContact(shape, soil, *rule_);
}

WheelResult WheelModel::SolveWheel(double load_N, double slip, double slope_rad,
                                   const RutState& rut, const WheelResult* hint) const {
  if (hard_surface_) return SolveHardSurface(load_N, slip);
  const ContactSoil soil = MakeSoil(slip, rut, slope_rad);
  const double surface = soil.path.surface_m;
  const double r = tire_.radius_m;
  if (!(load_N > 0.0)) {
    ContactIntegrals none;
    none.rut_out = rut;
    none.residual_rut_m = surface;
    return Finish(0.0, slip, surface, surface, 0.0, none, 0, true, 0.0);
  }
  const double f_tol = options_.vertical_tolerance * load_N;
  const double hub_depth = surface + r * (1.0 - 1e-9);  // theta_e = 90 deg
  if (slope_bearing_ && !(soil.path.k > 0.0)) {
    // W9: a slope whose factors leave the soil no bearing (Hansen's g_gamma
    // is 0 at tan(beta) >= 2 on a soil without kc): the tire sinks to its hub.
    ContactIntegrals none;
    none.rut_out = rut;
    none.residual_rut_m = surface;
    WheelResult out = Finish(load_N, slip, surface, hub_depth, 0.0, none, 0, true, 0.0);
    out.status = ImmobilisedStatus();
    return out;
  }
  const bool rigid_only = options_.mode_selection == TireModeSelection::kRigidOnly;
  // W1: the rigid solution stays rigid iff it carries Wz before its deepest
  // (largest) pressure exceeds pg, i.e. iff Fz_rigid(z(pg)) >= Wz, since Fz
  // rises with z0 and the largest pressure p(z0) rises with z0. A rigid
  // contour cannot go below the hub.
  const double z_pg =
      rigid_only ? hub_depth : std::max(soil.path.Sinkage(tire_.ground_pressure_Pa), surface);
  // The soil law must give pg back at z(pg): a pressure-sinkage law whose
  // sinkage (pg/k)^(1/n) underflows (a soil the doubles cannot represent at
  // this pressure) is a numerical failure, never a verdict such as
  // immobilised (MODEL.md T8, W1).
  const double pg_back_Pa = soil.path.Pressure(z_pg);
  if (!rigid_only && !(pg_back_Pa >= kPressureReproduction * tire_.ground_pressure_Pa)) {
    ContactIntegrals none;
    none.rut_out = rut;
    none.residual_rut_m = surface;
    return Finish(load_N, slip, surface, surface, 0.0, none, 0, false, 0.0);
  }
  const double z_rigid_max = std::min(z_pg, hub_depth);
  // The contour centre must stay above the soil surface: delta < r - (z0 - surface).
  const double delta_hub = (r - (z_pg - surface)) * (1.0 - 1e-9);
  auto rigid_at = [&](double z0) { return Integrate(soil, z0, 0.0, slip); };
  auto elastic_at = [&](double delta) { return Integrate(soil, z_pg, delta, slip); };
  VerticalBalance rigid(rigid_at, load_N);
  VerticalBalance elastic(elastic_at, load_N);
  if (soil.wong_reece) {
    return SolveWongReece(load_N, slip, soil, z_pg, hub_depth, delta_hub, hint, rigid, elastic);
  }

  // Warm start: a root found inside one mode's domain proves that mode,
  // since Fz is monotone in the unknown (no mode test needed).
  RootResult root;
  if (hint && hint->status == WheelStatus::kOk && hint->balance_slope > 0.0) {
    const double force_change = HintForceChange(load_N, *hint);
    // Converged at the first trial, a solve has no secant of its own: the
    // hint's slope stays the estimate for the next warm start.
    auto keep_slope = [&](WheelResult out) {
      if (out.balance_slope == 0.0) out.balance_slope = hint->balance_slope;
      return out;
    };
    if (hint->mode == WheelMode::kRigid &&
        WarmSolve(rigid, hint->sinkage_m, hint->balance_slope, force_change, surface, z_rigid_max,
                  f_tol, options_.max_evaluations, &root)) {
      return keep_slope(FinishMode(load_N, slip, surface, root.x, 0.0, rigid, true));
    }
    if (hint->mode == WheelMode::kElastic && z_pg < hub_depth &&
        WarmSolve(elastic, hint->deflection_m, hint->balance_slope, force_change, 0.0, delta_hub,
                  f_tol, options_.max_evaluations, &root)) {
      return keep_slope(FinishMode(load_N, slip, surface, z_pg, root.x, elastic, true));
    }
  }

  const double f_rigid_max = rigid(z_rigid_max);
  if (f_rigid_max >= 0.0) {
    root = SolveBrent(rigid, surface, -load_N, z_rigid_max, f_rigid_max, f_tol, kRootXTol,
                      options_.max_evaluations);
    return FinishMode(load_N, slip, surface, root.x, 0.0, rigid, root.converged);
  }
  if (z_pg >= hub_depth) {
    WheelResult out = FinishMode(load_N, slip, surface, z_rigid_max, 0.0, rigid, true);
    out.status = ImmobilisedStatus();
    return out;
  }
  return SolveElastic(load_N, slip, surface, z_pg, delta_hub, f_rigid_max, elastic);
}

template <typename Rigid, typename Elastic>
WheelResult WheelModel::SolveWongReece(double load_N, double slip, const ContactSoil& soil,
                                       double z_pg, double hub_depth, double delta_hub,
                                       const WheelResult* hint, Rigid& rigid,
                                       Elastic& elastic) const {
  // W2b: the distribution of a rigid wheel. The mode is decided as in W1,
  // on the depth-based contour (one evaluation at z(pg)); an elastic tire
  // keeps the flat and arcs of W2 (MODEL.md W2b, "Elastic mode").
  const double surface = soil.path.surface_m;
  const double f_tol = options_.vertical_tolerance * load_N;
  const bool rigid_only = options_.mode_selection == TireModeSelection::kRigidOnly;
  double f_depth_rigid = 0.0;
  if (!rigid_only) {
    ContactSoil depth_soil = soil;
    depth_soil.wong_reece = false;
    const double z_rigid_max = std::min(z_pg, hub_depth);
    f_depth_rigid = Integrate(depth_soil, z_rigid_max, 0.0, slip).vertical_N - load_N;
  }
  if (!rigid_only && f_depth_rigid < 0.0) {
    if (z_pg >= hub_depth) {
      WheelResult out = FinishMode(load_N, slip, surface, hub_depth, 0.0, rigid, true);
      out.status = ImmobilisedStatus();
      return out;
    }
    RootResult root;
    if (hint && hint->status == WheelStatus::kOk && hint->balance_slope > 0.0 &&
        hint->mode == WheelMode::kElastic &&
        WarmSolve(elastic, hint->deflection_m, hint->balance_slope, HintForceChange(load_N, *hint),
                  0.0, delta_hub, f_tol, options_.max_evaluations, &root)) {
      WheelResult out = FinishMode(load_N, slip, surface, z_pg, root.x, elastic, true);
      if (out.balance_slope == 0.0) out.balance_slope = hint->balance_slope;
      return out;
    }
    return SolveElastic(load_N, slip, surface, z_pg, delta_hub, f_depth_rigid, elastic);
  }
  // Rigid: Fz rises with z0 up to the hub (theta_e = 90 deg).
  RootResult root;
  if (hint && hint->status == WheelStatus::kOk && hint->balance_slope > 0.0 &&
      hint->mode == WheelMode::kRigid &&
      WarmSolve(rigid, hint->sinkage_m, hint->balance_slope, HintForceChange(load_N, *hint),
                surface, hub_depth, f_tol, options_.max_evaluations, &root)) {
    WheelResult out = FinishMode(load_N, slip, surface, root.x, 0.0, rigid, true);
    if (out.balance_slope == 0.0) out.balance_slope = hint->balance_slope;
    return out;
  }
  const double f_hub = rigid(hub_depth);
  if (f_hub < 0.0) {
    WheelResult out = FinishMode(load_N, slip, surface, hub_depth, 0.0, rigid, true);
    out.status = ImmobilisedStatus();
    return out;
  }
  root = SolveBrent(rigid, surface, -load_N, hub_depth, f_hub, f_tol, kRootXTol,
                    options_.max_evaluations);
  return FinishMode(load_N, slip, surface, root.x, 0.0, rigid, root.converged);
}

template <typename Elastic>
WheelResult WheelModel::SolveElastic(double load_N, double slip, double surface, double z_pg,
                                     double delta_hub, double f_rigid_max, Elastic& elastic) const {
  const double f_tol = options_.vertical_tolerance * load_N;
  // Elastic: Fz(delta = 0) is the rigid contour at z(pg), known < Wz. The
  // flat alone carrying Wz bounds delta from above (the arcs add support).
  // Where that bound does not hold, the bracket is widened by doubling up
  // to delta_hub (MODEL.md W8, "Bracket expansion"): started no lower than
  // delta_hub 2^-kMaxBracketDoublings, the doubling reaches delta_hub within
  // kMaxBracketDoublings steps. (The flat-alone deflection r - sqrt(r^2 -
  // a^2) rounds to 0 below a load of about 1e-4 N; doubling 0 never ended.)
  double lo = 0.0, f_lo = f_rigid_max;
  double hi = std::min(
      std::max(HardSurfaceDeflection(tire_, load_N), std::ldexp(delta_hub, -kMaxBracketDoublings)),
      delta_hub);
  double f_hi = elastic(hi);
  for (int step = 0; step < kMaxBracketDoublings && f_hi < 0.0 && hi < delta_hub; ++step) {
    lo = hi;
    f_lo = f_hi;
    hi = std::min(2.0 * hi, delta_hub);
    f_hi = elastic(hi);
  }
  if (f_hi < 0.0) {
    WheelResult out = FinishMode(load_N, slip, surface, z_pg, hi, elastic, true);
    out.status = ImmobilisedStatus();
    return out;
  }
  const RootResult root =
      SolveBrent(elastic, lo, f_lo, hi, f_hi, f_tol, kRootXTol, options_.max_evaluations);
  return FinishMode(load_N, slip, surface, z_pg, root.x, elastic, root.converged);
}

template <typename Balance>
WheelResult WheelModel::FinishMode(double load_N, double slip, double surface_m, double z0,
                                   double delta, Balance& balance, bool converged) const {
  const double x = delta > 0.0 ? delta : z0;
  const ContactIntegrals& c = balance.IntegralsAt(x);
  return Finish(load_N, slip, surface_m, z0, delta, c, balance.evaluations(), converged,
                balance.Slope());
}

WheelResult WheelModel::Finish(double load_N, double slip, double surface_m, double z0,
                               double delta, const ContactIntegrals& c, int evaluations,
                               bool converged, double balance_slope) const {
  WheelResult out;
  out.mode = delta > 0.0 ? WheelMode::kElastic : WheelMode::kRigid;
  out.load_N = load_N;
  out.slip = slip;
  out.sinkage_m = z0;
  out.entry_angle_rad = c.entry_angle_rad;
  out.rear_angle_rad = c.rear_angle_rad;
  out.contact_length_m = c.contact_length_m;
  out.deflection_m = delta;
  out.thrust_N = c.thrust_N;
  out.compaction_resistance_N = c.compaction_N;
  if (delta > 0.0) {  // W5: flexing scaled by the deflection relative to a rigid surface
    const double delta_hard = HardSurfaceDeflection(tire_, load_N);
    out.flexing_resistance_N =
        delta_hard > 0.0 ? tire_.rolling_resistance_hard * load_N * delta / delta_hard : 0.0;
  }
  if (bulldozing_) {
    out.bulldozing_resistance_N = BulldozingResistance(tire_.width_m, z0 - surface_m, cohesion_Pa_,
                                                       friction_angle_rad_, gamma_);
  }
  out.resistance_N =
      out.compaction_resistance_N + out.flexing_resistance_N + out.bulldozing_resistance_N;
  out.drawbar_N = out.thrust_N - out.resistance_N;
  out.torque_Nm = tire_.rolling_radius_m * c.shear_N;
  out.max_pressure_Pa = c.max_pressure_Pa;
  out.rut = c.rut_out;
  out.residual_rut_m = c.residual_rut_m;
  out.evaluations = evaluations;
  out.balance_slope = balance_slope;
  out.vertical_N = c.vertical_N;
  if (!converged) {
    out.status = WheelStatus::kNotConverged;
  } else if (c.hub_reached || z0 >= tire_.radius_m) {
    out.status = ImmobilisedStatus();
  } else if (z0 >= ground_clearance_m_) {
    out.status = WheelStatus::kImmobilisedBelly;
  }
  return out;
}

WheelStatus WheelModel::ImmobilisedStatus() const {
  // The lower of the two reaches the soil first (MODEL.md W1-W7).
  return ground_clearance_m_ < tire_.radius_m ? WheelStatus::kImmobilisedBelly
                                              : WheelStatus::kImmobilisedHub;
}

WheelResult WheelModel::SolveHardSurface(double load_N, double slip) const {
  WheelResult out;
  out.mode = WheelMode::kHardSurface;
  out.load_N = std::max(load_N, 0.0);
  out.slip = slip;
  const double w = out.load_N;
  // T6: available thrust mu Wz times the slip curve 1 - exp(-|i|/i0), signed with i.
  out.thrust_N = std::copysign(mu_ * w * -std::expm1(-std::fabs(slip) / hard_i0_), slip);
  out.flexing_resistance_N = tire_.rolling_resistance_hard * w;
  out.resistance_N = out.flexing_resistance_N;
  out.drawbar_N = out.thrust_N - out.resistance_N;
  out.torque_Nm = tire_.rolling_radius_m * out.thrust_N;
  out.deflection_m = HardSurfaceDeflection(tire_, w);
  out.contact_length_m = w / (tire_.ground_pressure_Pa * tire_.width_m);
  out.max_pressure_Pa = w > 0.0 ? tire_.ground_pressure_Pa : 0.0;
  return out;
}

}  // namespace terramob
