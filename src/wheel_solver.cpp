#include "terramob/wheel_solver.hpp"

#include <algorithm>
#include <cmath>

#include "terramob/bulldozing.hpp"
#include "terramob/error.hpp"
#include "terramob/root_finding.hpp"

namespace terramob {
namespace {

// Relative bracket width below which a root is accepted whatever f says
// (the contact integrals are smooth; this only stops a stalled search).
constexpr double kRootXTol = 1e-13;  // [m]

}  // namespace

const char* ToString(WheelMode mode) {
  switch (mode) {
    case WheelMode::kRigid:
      return "rigid";
    case WheelMode::kElastic:
      return "elastic";
    case WheelMode::kHardSurface:
      return "hard-surface";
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
  Validate(options);
  rule_ = &GaussLegendreRule(options.quadrature_points);
  if (terrain.Form() == PressureSinkageForm::kHardSurface) {
    hard_surface_ = true;
    mu_ = *terrain.mu;
    hard_i0_ = terrain.hard_surface_i0;
    notes_.push_back("terrain '" + terrain.id +
                     "' is a hard surface (SPEC T6): thrust mu Wz (1 - exp(-i/i0)), mu = " +
                     std::to_string(mu_) + ", i0 = " + std::to_string(hard_i0_) +
                     "; resistance f_rr Wz");
    return;
  }
  k_ = terrain.Modulus(tire.width_m);
  n_ = terrain.n;
  n1_ = options.slip_sinkage ? terrain.n1 : 0.0;
  soil_shear_ = terrain.SoilShear();
  cohesion_Pa_ = *terrain.cohesion_Pa;
  friction_angle_rad_ = *terrain.friction_angle_rad;
  plastic_ = !terrain.HasRepetitiveLoading();
  if (plastic_) {
    notes_.push_back("terrain '" + terrain.id +
                     "' has no repetitive-loading data (k0, Au): unloading is treated as "
                     "perfectly plastic, no rebound (SPEC T2)");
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
                     "(SPEC T4)");
  }
  if (options.bulldozing) {
    if (terrain.unit_weight_N_per_m3) {
      bulldozing_ = true;
      gamma_ = *terrain.unit_weight_N_per_m3;
    } else {
      notes_.push_back("terrain '" + terrain.id +
                       "' has no unit weight gamma: no bulldozing resistance (SPEC T7)");
    }
  }
}

ContactSoil WheelModel::MakeSoil(double slip, const RutState& rut) const {
  ContactSoil soil;
  soil.path.k = k_;
  soil.path.n = SlipSinkageExponent(n_, n1_, slip);
  soil.path.rut = rut;
  soil.path.plastic = plastic_;
  soil.path.ku = plastic_ ? 0.0 : UnloadingStiffness(k0_, Au_, rut.zu_m);
  soil.path.surface_m = rut.IsVirgin() ? 0.0 : ReboundDepth(rut, soil.path.ku, plastic_);
  soil.k0 = k0_;
  soil.Au = Au_;
  soil.soil_shear = soil_shear_;
  soil.rubber_shear = rubber_shear_;
  soil.lug_ratio = lug_ratio_;
  return soil;
}

ContactIntegrals WheelModel::Integrate(const ContactSoil& soil, double z0, double delta,
                                       double slip) const {
  ContactShape shape{tire_.radius_m, tire_.width_m, z0, delta, slip};
  return IntegrateContact(shape, soil, *rule_);
}

WheelResult WheelModel::Solve(double load_N, double slip, const RutState& rut) const {
  if (hard_surface_) return SolveHardSurface(load_N, slip);
  const ContactSoil soil = MakeSoil(slip, rut);
  const double surface = soil.path.surface_m;
  const double r = tire_.radius_m;
  if (!(load_N > 0.0)) {
    ContactIntegrals none;
    none.rut_out = rut;
    none.residual_rut_m = surface;
    return Finish(0.0, slip, surface, surface, 0.0, none, 0, true);
  }
  const double hub_depth = surface + r * (1.0 - 1e-9);  // theta_e = 90 deg
  if (options_.mode_selection == TireModeSelection::kRigidOnly) {
    const ContactIntegrals at_hub = Integrate(soil, hub_depth, 0.0, slip);
    if (at_hub.vertical_N < load_N) {
      WheelResult out = Finish(load_N, slip, surface, hub_depth, 0.0, at_hub, 1, true);
      out.status = ImmobilisedStatus();
      return out;
    }
    return SolveRigid(load_N, slip, soil, hub_depth, at_hub.vertical_N - load_N, 1);
  }
  // W1: the rigid solution stays rigid iff it carries Wz before its deepest
  // (largest) pressure exceeds pg, i.e. iff Fz_rigid(z(pg)) >= Wz, since Fz
  // rises with z0 and the largest pressure p(z0) rises with z0. A rigid
  // contour cannot go below the hub.
  const double z_pg = std::max(soil.path.Sinkage(tire_.ground_pressure_Pa), surface);
  const double z_rigid_max = std::min(z_pg, hub_depth);
  const ContactIntegrals rigid_at_max = Integrate(soil, z_rigid_max, 0.0, slip);
  const double f = rigid_at_max.vertical_N - load_N;
  if (f >= 0.0) return SolveRigid(load_N, slip, soil, z_rigid_max, f, 1);
  if (z_pg >= hub_depth) {
    WheelResult out = Finish(load_N, slip, surface, hub_depth, 0.0, rigid_at_max, 1, true);
    out.status = ImmobilisedStatus();
    return out;
  }
  return SolveElastic(load_N, slip, soil, z_pg, f, 1);
}

WheelResult WheelModel::SolveRigid(double load_N, double slip, const ContactSoil& soil,
                                   double z_max, double f_at_z_max, int evaluations) const {
  ContactIntegrals last;
  double last_x = -1.0;
  auto f = [&](double z0) {
    last = Integrate(soil, z0, 0.0, slip);
    last_x = z0;
    return last.vertical_N - load_N;
  };
  double lo = soil.path.surface_m, f_lo = -load_N, hi = z_max, f_hi = f_at_z_max;
  const RootResult root = SolveBrent(f, lo, f_lo, hi, f_hi, options_.vertical_tolerance * load_N,
                                     kRootXTol, options_.max_evaluations);
  const bool reuse = root.x == last_x;
  const ContactIntegrals c = reuse ? last : Integrate(soil, root.x, 0.0, slip);
  return Finish(load_N, slip, soil.path.surface_m, root.x, 0.0, c,
                evaluations + root.evaluations + (reuse ? 0 : 1), root.converged);
}

WheelResult WheelModel::SolveElastic(double load_N, double slip, const ContactSoil& soil, double z0,
                                     double f_at_zero, int evaluations) const {
  const double r = tire_.radius_m;
  // The contour centre must stay above the soil surface: delta < r - (z0 - surface).
  const double delta_hub = (r - (z0 - soil.path.surface_m)) * (1.0 - 1e-9);
  ContactIntegrals last;
  double last_x = -1.0;
  auto f = [&](double delta) {
    last = Integrate(soil, z0, delta, slip);
    last_x = delta;
    return last.vertical_N - load_N;
  };
  double lo = 0.0, f_lo = f_at_zero;
  // The flat alone carrying Wz bounds delta from above (the arcs add support).
  double hi = std::min(HardSurfaceDeflection(tire_, load_N), delta_hub);
  double f_hi = f(hi);
  ++evaluations;
  while (f_hi < 0.0 && hi < delta_hub) {
    lo = hi;
    f_lo = f_hi;
    hi = std::min(2.0 * hi, delta_hub);
    f_hi = f(hi);
    ++evaluations;
  }
  if (f_hi < 0.0) {
    WheelResult out = Finish(load_N, slip, soil.path.surface_m, z0, hi,
                             Integrate(soil, z0, hi, slip), evaluations + 1, true);
    out.status = ImmobilisedStatus();
    return out;
  }
  const RootResult root = SolveBrent(f, lo, f_lo, hi, f_hi, options_.vertical_tolerance * load_N,
                                     kRootXTol, options_.max_evaluations);
  const bool reuse = root.x == last_x;
  const ContactIntegrals c = reuse ? last : Integrate(soil, z0, root.x, slip);
  return Finish(load_N, slip, soil.path.surface_m, z0, root.x, c,
                evaluations + root.evaluations + (reuse ? 0 : 1), root.converged);
}

WheelResult WheelModel::Finish(double load_N, double slip, double surface_m, double z0,
                               double delta, const ContactIntegrals& c, int evaluations,
                               bool converged) const {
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
  // The lower of the two reaches the soil first (SPEC section 3).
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
