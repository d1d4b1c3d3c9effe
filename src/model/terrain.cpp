#include "terramob/model/terrain.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "terramob/core/error.hpp"
#include "terramob/model/terrain_columns.hpp"
#include "terramob/model/terrain_ranges.hpp"

namespace terramob {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
constexpr double kRadPerDeg = M_PI / 180.0;    // as in terrain_columns.cpp
constexpr double kMaxFrictionAngleDeg = 60.0;  // MODEL.md T8: phi in [0, 60) deg
// Plausibility bound on the remolding index (MODEL.md C1): remolding rarely
// more than doubles a soil's strength.
constexpr double kMaxRemoldingIndex = 2.0;

std::string Format(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

[[noreturn]] void Fail(const TerrainParams& t, const std::string& column, double file_value,
                       const std::string& expected) {
  throw InputError("terrain '" + t.id +
                   "': " + DescribeInputError({}, column, Format(file_value), expected));
}

void CheckFiniteNonNegative(const TerrainParams& t, const std::optional<double>& v,
                            const char* column, double to_file) {
  if (v && !(std::isfinite(*v) && *v >= 0.0)) Fail(t, column, *v * to_file, "a finite value >= 0");
}

void CheckPositive(const TerrainParams& t, const std::optional<double>& v, const char* column,
                   double to_file) {
  if (v && !(std::isfinite(*v) && *v > 0.0)) Fail(t, column, *v * to_file, "a finite value > 0");
}

// The bound is compared in radians with the reader's deg -> rad factor, so
// that phi_deg = 60 (stored as 60 * pi/180) is rejected: converting it back to
// degrees gives 59.999999999999993, which a degree comparison would accept.
void CheckAngle(const TerrainParams& t, const std::optional<double>& v, const char* column) {
  if (!v) return;
  const double max_rad = kMaxFrictionAngleDeg * kRadPerDeg;
  if (!(std::isfinite(*v) && *v >= 0.0 && *v < max_rad)) {
    Fail(t, column, *v * kDegPerRad, "an angle in [0, 60) deg");
  }
}

bool HasBekkerPair(const TerrainParams& t) { return t.kc.has_value() || t.kphi.has_value(); }

std::string JoinNames(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

// The bevameter and hard-surface columns a row gives (n1 and i0 count when
// they differ from their defaults, the only way an unset plain value shows).
std::vector<std::string> GivenBevameterColumns(const TerrainParams& t) {
  const TerrainParams defaults;
  std::vector<std::string> given;
  const auto add = [&given](bool set, const char* column) {
    if (set) given.emplace_back(column);
  };
  add(t.n != defaults.n, "n");
  add(t.kc.has_value(), "kc_kN_per_m^(n+1)");
  add(t.kphi.has_value(), "kphi_kN_per_m^(n+2)");
  add(t.keq.has_value(), "keq_kN_per_m^(n+2)");
  add(t.n1 != defaults.n1, "n1");
  add(t.k0.has_value(), "k0_kN_per_m^3");
  add(t.Au.has_value(), "Au_kN_per_m^4");
  add(t.cohesion_Pa.has_value(), "c_kPa");
  add(t.friction_angle_rad.has_value(), "phi_deg");
  add(t.shear_modulus_K_m.has_value(), "K_cm");
  add(t.adhesion_ca_Pa.has_value(), "ca_kPa");
  add(t.rubber_friction_angle_rad.has_value(), "phi_r_deg");
  add(t.rubber_shear_modulus_K_m.has_value(), "K_r_cm");
  add(t.unit_weight_N_per_m3.has_value(), "gamma_kN_per_m^3");
  add(t.mu.has_value(), "mu");
  add(t.hard_surface_i0 != defaults.hard_surface_i0, "i0");
  return given;
}

std::vector<std::string> GivenConeIndexColumns(const TerrainParams& t) {
  std::vector<std::string> given;
  if (t.rci_Pa) given.emplace_back("rci_kPa");
  if (t.ci_Pa) given.emplace_back("ci_kPa");
  if (t.remolding_index) given.emplace_back("ri");
  if (t.ci_gradient_Pa_per_m) given.emplace_back("G_kPa_per_m");
  if (t.soil_class) given.emplace_back("soil_class");
  if (!t.uscs.empty()) given.emplace_back("uscs");
  return given;
}

// MODEL.md C1: a cone-index row carries no bevameter or hard-surface
// value; which model would hold is otherwise ambiguous.
void CheckNoMix(const TerrainParams& t) {
  const std::vector<std::string> bevameter = GivenBevameterColumns(t);
  if (bevameter.empty()) return;
  throw InputError("terrain '" + t.id + "': both cone-index columns (" +
                   JoinNames(GivenConeIndexColumns(t)) + ") and bevameter or hard-surface " +
                   "columns (" + JoinNames(bevameter) +
                   ") given: expected exactly one terrain description: bevameter (n with kc "
                   "and kphi or keq, shear c_kPa, phi_deg, K_cm, ...), cone index (rci_kPa, "
                   "or ci_kPa and ri, or G_kPa_per_m, with soil_class) or hard surface (mu)");
}

void CheckConeIndexValues(const TerrainParams& t) {
  const double to_file = 1e-3;  // Pa -> kPa, Pa/m -> kPa/m
  CheckPositive(t, t.rci_Pa, "rci_kPa", to_file);
  CheckPositive(t, t.ci_Pa, "ci_kPa", to_file);
  CheckPositive(t, t.ci_gradient_Pa_per_m, "G_kPa_per_m", to_file);
  if (t.remolding_index && !(std::isfinite(*t.remolding_index) && *t.remolding_index > 0.0 &&
                             *t.remolding_index <= kMaxRemoldingIndex)) {
    Fail(t, "ri", *t.remolding_index, "a remolding index in (0, 2]");
  }
  if (t.remolding_index && t.rci_Pa) {
    throw InputError("terrain '" + t.id +
                     "': both rci_kPa and ri given: expected rci_kPa alone, or ci_kPa and ri "
                     "(RCI = CI x RI, MODEL.md C1)");
  }
  if (t.remolding_index && !t.ci_Pa) {
    throw InputError("terrain '" + t.id +
                     "': ri given without ci_kPa: expected ci_kPa with ri (RCI = CI x RI), or "
                     "rci_kPa alone");
  }
}

void CheckSoilClass(const TerrainParams& t) {
  if (!t.soil_class) {
    throw InputError("terrain '" + t.id + "': cone-index columns (" +
                     JoinNames(GivenConeIndexColumns(t)) +
                     ") without soil_class: expected soil_class fine (rated by RCI) or coarse "
                     "(rated by CI or G), MODEL.md C1");
  }
  if (*t.soil_class == SoilClass::kFine && !t.RatingConeIndex()) {
    throw InputError("terrain '" + t.id +
                     "': soil_class fine without a rating cone index: expected rci_kPa, or "
                     "ci_kPa and ri (RCI = CI x RI rates fine-grained soils, MODEL.md C1)");
  }
  if (*t.soil_class == SoilClass::kCoarse && !t.rci_Pa && !t.ci_Pa && !t.ci_gradient_Pa_per_m) {
    throw InputError("terrain '" + t.id +
                     "': soil_class coarse without soil strength: expected ci_kPa, "
                     "G_kPa_per_m or rci_kPa (MODEL.md C1)");
  }
  if (t.uscs.empty()) return;
  const std::optional<UscsGrain> grain = ClassifyUscs(t.uscs);
  if (!grain) {
    throw InputError("terrain '" + t.id + "': " +
                     DescribeInputError({}, "uscs", t.uscs,
                                        "a USCS symbol (GW, GP, GM, GC, SW, SP, SM, SC, ML, CL, "
                                        "OL, MH, CH, OH, PT, or two joined by - or /)"));
  }
  if (!UscsAllowsSoilClass(*grain, *t.soil_class)) {
    const bool fine_grained = *grain == UscsGrain::kFineGrained;
    throw InputError("terrain '" + t.id + "': " +
                     DescribeInputError({}, "soil_class", ToString(*t.soil_class),
                                        std::string(fine_grained ? "fine" : "coarse") +
                                            " for uscs '" + t.uscs + "' (" +
                                            (fine_grained ? "a fine-grained" : "a clean coarse") +
                                            " soil; docs/MODEL.md, \"Soil class\")"));
  }
}

void CheckConeIndex(const TerrainParams& t) {
  CheckNoMix(t);
  CheckConeIndexValues(t);
  CheckSoilClass(t);
}

// MODEL.md T8: the Bekker modulus kc/b + kphi is least at the widest tire;
// there it must reach the least modulus (keq has the same bound as a range).
void CheckLeastBekkerModulus(const TerrainParams& t) {
  if (*t.kc / kWidestTire_m + *t.kphi >= kMinSinkageModulus_N_per_m_n2) return;
  const double to_file = 1e-3;  // N -> kN
  Fail(t, "kphi_kN_per_m^(n+2)", *t.kphi * to_file,
       "kc/b + kphi >= 1 kN/m^(n+2) at the widest tire, b = 5 m (here kc = " +
           Format(*t.kc * to_file) + " kN/m^(n+1); MODEL.md T8)");
}

void CheckPressureSinkage(const TerrainParams& t) {
  const bool any_soil = HasBekkerPair(t) || t.keq.has_value();
  if (!any_soil) {
    if (!t.mu) {
      throw InputError("terrain '" + t.id +
                       "': no pressure-sinkage data (kc and kphi, or keq), no hard-surface mu "
                       "and no cone index (rci_kPa, ci_kPa, G_kPa_per_m with soil_class): "
                       "expected exactly one pressure-sinkage form or a cone-index description");
    }
    return;
  }
  if (t.mu) {
    throw InputError("terrain '" + t.id +
                     "': both soil pressure-sinkage data and a hard-surface mu: expected "
                     "exactly one pressure-sinkage form");
  }
  if (!(std::isfinite(t.n) && t.n > 0.0)) Fail(t, "n", t.n, "a finite value > 0");
  const double to_file = 1e-3;  // N -> kN
  CheckFiniteNonNegative(t, t.keq, "keq_kN_per_m^(n+2)", to_file);
  if (t.keq && *t.keq <= 0.0) Fail(t, "keq_kN_per_m^(n+2)", *t.keq * to_file, "a value > 0");
  if (t.kc && !std::isfinite(*t.kc))
    Fail(t, "kc_kN_per_m^(n+1)", *t.kc * to_file, "a finite value");
  if (t.kphi && !std::isfinite(*t.kphi)) {
    Fail(t, "kphi_kN_per_m^(n+2)", *t.kphi * to_file, "a finite value");
  }
  if (HasBekkerPair(t)) {
    if (!t.kc || !t.kphi) {
      throw InputError("terrain '" + t.id + "': only one of kc_kN_per_m^(n+1) and " +
                       "kphi_kN_per_m^(n+2) given: expected both, or keq_kN_per_m^(n+2) alone");
    }
    const bool pair_usable = *t.kc >= 0.0 && *t.kphi > 0.0;
    if (pair_usable && t.keq) {
      throw InputError("terrain '" + t.id +
                       "': both a usable (kc, kphi) pair and keq given: expected exactly one "
                       "pressure-sinkage form (MODEL.md T1')");
    }
    if (!pair_usable && !t.keq) {
      // Name the offending modulus, with the value in file units.
      const bool kc_bad = *t.kc < 0.0;
      Fail(t, kc_bad ? "kc_kN_per_m^(n+1)" : "kphi_kN_per_m^(n+2)",
           (kc_bad ? *t.kc : *t.kphi) * to_file,
           std::string(kc_bad ? "kc >= 0" : "kphi > 0") +
               " for the Bekker form, or keq_kN_per_m^(n+2) for a fit with a non-positive "
               "modulus (Wong's rule, MODEL.md T1')");
    }
    if (pair_usable) CheckLeastBekkerModulus(t);
  }
}

void CheckShear(const TerrainParams& t) {
  CheckFiniteNonNegative(t, t.cohesion_Pa, "c_kPa", 1e-3);
  CheckAngle(t, t.friction_angle_rad, "phi_deg");
  CheckPositive(t, t.shear_modulus_K_m, "K_cm", 100.0);
  const int rubber_count = t.adhesion_ca_Pa.has_value() + t.rubber_friction_angle_rad.has_value() +
                           t.rubber_shear_modulus_K_m.has_value();
  if (rubber_count != 0 && rubber_count != 3) {
    throw InputError("terrain '" + t.id +
                     "': rubber-soil shear needs all of ca_kPa, phi_r_deg, K_r_cm or none");
  }
  CheckFiniteNonNegative(t, t.adhesion_ca_Pa, "ca_kPa", 1e-3);
  CheckAngle(t, t.rubber_friction_angle_rad, "phi_r_deg");
  CheckPositive(t, t.rubber_shear_modulus_K_m, "K_r_cm", 100.0);
}

// The columns with a range, looked up by name once (Validate runs for every
// Monte Carlo sample).
struct RangedColumn {
  std::size_t index;  ///< in TerrainNumericColumns()
  const TerrainColumnRange* range;
  double to_si;
};

const std::vector<RangedColumn>& RangedColumns() {
  static const std::vector<RangedColumn> columns = [] {
    std::vector<RangedColumn> out;
    const std::vector<std::string>& names = TerrainNumericColumns();
    for (std::size_t k = 0; k < names.size(); ++k) {
      const TerrainColumnRange* range = FindTerrainColumnRange(names[k]);
      if (range) out.push_back({k, range, FindTerrainColumnInfo(names[k])->to_si});
    }
    return out;
  }();
  return columns;
}

// MODEL.md T8: every value inside the physical range of its column
// (terrain_ranges.hpp), compared in SI with the column's factor.
void CheckRanges(const TerrainParams& t) {
  for (const RangedColumn& c : RangedColumns()) {
    const std::optional<double> si = GetTerrainFieldSiAt(t, c.index);
    if (si && !c.range->Contains(*si, c.to_si)) {
      Fail(t, TerrainNumericColumns()[c.index], *si / c.to_si, c.range->expected);
    }
  }
}

}  // namespace

const char* ToString(PressureSinkageForm form) {
  switch (form) {
    case PressureSinkageForm::kBekker:
      return "bekker";
    case PressureSinkageForm::kEquivalent:
      return "keq";
    case PressureSinkageForm::kHardSurface:
      return "hard-surface";
    case PressureSinkageForm::kConeIndex:
      return "cone-index";
  }
  return "?";
}

PressureSinkageForm TerrainParams::Form() const {
  if (HasConeIndexData()) return PressureSinkageForm::kConeIndex;
  if (mu && !keq && !kc && !kphi) return PressureSinkageForm::kHardSurface;
  if (kc && kphi && *kc > 0.0 && *kphi > 0.0 && !keq) return PressureSinkageForm::kBekker;
  return PressureSinkageForm::kEquivalent;
}

double TerrainParams::Modulus(double b_m) const {
  switch (Form()) {
    case PressureSinkageForm::kBekker:
      return *kc / b_m + *kphi;
    case PressureSinkageForm::kEquivalent:
      return keq ? *keq : *kphi;  // kc = 0: keq = kphi
    case PressureSinkageForm::kHardSurface:
    case PressureSinkageForm::kConeIndex:
      break;
  }
  return 0.0;
}

bool TerrainParams::HasConeIndexData() const {
  return rci_Pa || ci_Pa || remolding_index || ci_gradient_Pa_per_m || soil_class || !uscs.empty();
}

std::optional<double> TerrainParams::RatingConeIndex() const {
  if (rci_Pa) return rci_Pa;
  if (ci_Pa && remolding_index) return *ci_Pa * *remolding_index;
  return std::nullopt;
}

ShearLaw TerrainParams::SoilShear() const {
  const char* missing = !cohesion_Pa          ? "c_kPa"
                        : !friction_angle_rad ? "phi_deg"
                        : !shear_modulus_K_m  ? "K_cm"
                                              : nullptr;
  if (missing) {
    throw InputError("terrain '" + id + "': the soil shear law (MODEL.md T3) needs '" + missing +
                     "', which this terrain does not give: add it to the terrain row "
                     "(or an inline terrain in a units/points file)");
  }
  return ShearLaw{*cohesion_Pa, std::tan(*friction_angle_rad), *shear_modulus_K_m};
}

ShearLaw TerrainParams::RubberShear() const {
  return ShearLaw{*adhesion_ca_Pa, std::tan(*rubber_friction_angle_rad), *rubber_shear_modulus_K_m};
}

void Validate(const TerrainParams& t) {
  if (t.id.empty()) throw InputError("terrain with an empty id: expected a non-empty id");
  if (t.HasConeIndexData()) {
    CheckConeIndex(t);
    return;
  }
  CheckPressureSinkage(t);
  if (!(std::isfinite(t.n1) && t.n1 >= 0.0)) Fail(t, "n1", t.n1, "a finite value >= 0");
  CheckFiniteNonNegative(t, t.k0, "k0_kN_per_m^3", 1e-3);
  CheckFiniteNonNegative(t, t.Au, "Au_kN_per_m^4", 1e-3);
  if (t.k0.has_value() != t.Au.has_value()) {
    throw InputError("terrain '" + t.id +
                     "': only one of k0_kN_per_m^3 and Au_kN_per_m^4 given: expected both "
                     "(repetitive loading, MODEL.md T2) or neither (plastic unloading)");
  }
  if (t.k0 && *t.k0 == 0.0 && *t.Au == 0.0) {
    Fail(t, "Au_kN_per_m^4", 0.0, "k0 + Au > 0 (a zero unloading stiffness)");
  }
  CheckShear(t);
  CheckPositive(t, t.unit_weight_N_per_m3, "gamma_kN_per_m^3", 1e-3);
  if (t.mu && !FindTerrainColumnRange("mu")->Contains(*t.mu)) {
    Fail(t, "mu", *t.mu, FindTerrainColumnRange("mu")->expected);
  }
  if (!(std::isfinite(t.hard_surface_i0) && t.hard_surface_i0 > 0.0)) {
    Fail(t, "i0", t.hard_surface_i0, "a finite value > 0");
  }
  CheckRanges(t);
}

}  // namespace terramob
