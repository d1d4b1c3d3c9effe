#include "terramob/model/terrain_columns.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/number_format.hpp"
#include "core/text.hpp"
#include "terramob/core/error.hpp"
#include "terramob/model/terrain_ranges.hpp"

namespace terramob {
namespace {

// File units -> SI (MODEL.md N1: converted once at the boundary).
constexpr double kKiloToUnit = 1e3;           // kN -> N, kPa -> Pa
constexpr double kRadPerDeg = M_PI / 180.0;   // deg -> rad (same factor as Validate)
constexpr double kMetrePerCentimetre = 1e-2;  // cm -> m

// A numeric column: its info and the TerrainParams member it fills. Exactly
// one of `optional_member` / `plain_member` is set.
struct NumericColumn {
  TerrainColumnInfo info;
  std::optional<double> TerrainParams::*optional_member = nullptr;
  double TerrainParams::*plain_member = nullptr;
};

// The identifier alias of a column name (terrain_columns.hpp): `^(n+k)` ->
// `_nk`, `^k` -> `k`; a name that is an identifier is its own alias.
std::string IdentifierAlias(const std::string& name) {
  std::string alias;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name.compare(i, 4, "^(n+") == 0 && i + 5 < name.size() && name[i + 5] == ')') {
      alias += std::string("_n") + name[i + 4];
      i += 5;
    } else if (name[i] != '^') {
      alias += name[i];
    }
  }
  return alias;
}

NumericColumn Optional(const char* name, const char* file_unit, const char* si_unit, double to_si,
                       const char* meaning, std::optional<double> TerrainParams::*member) {
  return NumericColumn{
      {name, IdentifierAlias(name), file_unit, si_unit, to_si, meaning}, member, nullptr};
}

NumericColumn Plain(const char* name, const char* file_unit, const char* si_unit, double to_si,
                    const char* meaning, double TerrainParams::*member) {
  return NumericColumn{
      {name, IdentifierAlias(name), file_unit, si_unit, to_si, meaning}, nullptr, member};
}

// Canonical order, as documented in terrain_columns.hpp and terrain_db/README.md.
const std::vector<NumericColumn>& NumericTable() {
  static const std::vector<NumericColumn> table = {
      Plain("n", "-", "-", 1.0, "sinkage exponent (MODEL.md T1)", &TerrainParams::n),
      Optional("kc_kN_per_m^(n+1)", "kN/m^(n+1)", "N/m^(n+1)", kKiloToUnit,
               "cohesive modulus of deformation (MODEL.md T1)", &TerrainParams::kc),
      Optional("kphi_kN_per_m^(n+2)", "kN/m^(n+2)", "N/m^(n+2)", kKiloToUnit,
               "frictional modulus of deformation (MODEL.md T1)", &TerrainParams::kphi),
      Optional("keq_kN_per_m^(n+2)", "kN/m^(n+2)", "N/m^(n+2)", kKiloToUnit,
               "equivalent modulus, p = keq z^n (MODEL.md T1')", &TerrainParams::keq),
      Plain("n1", "-", "-", 1.0, "slip-sinkage coefficient, n_eff = n + n1 |i| (MODEL.md T5)",
            &TerrainParams::n1),
      Optional("k0_kN_per_m^3", "kN/m^3", "N/m^3", kKiloToUnit,
               "unloading/reloading stiffness at zu = 0, ku = k0 + Au zu (MODEL.md T2)",
               &TerrainParams::k0),
      Optional("Au_kN_per_m^4", "kN/m^4", "N/m^4", kKiloToUnit,
               "slope of the unloading/reloading stiffness with zu (MODEL.md T2)",
               &TerrainParams::Au),
      Optional("c_kPa", "kPa", "Pa", kKiloToUnit, "soil cohesion (MODEL.md T3)",
               &TerrainParams::cohesion_Pa),
      Optional("phi_deg", "deg", "rad", kRadPerDeg, "soil internal friction angle (MODEL.md T3)",
               &TerrainParams::friction_angle_rad),
      Optional("K_cm", "cm", "m", kMetrePerCentimetre,
               "soil shear deformation modulus (MODEL.md T3)", &TerrainParams::shear_modulus_K_m),
      Optional("ca_kPa", "kPa", "Pa", kKiloToUnit, "rubber-soil adhesion (MODEL.md T3, T4)",
               &TerrainParams::adhesion_ca_Pa),
      Optional("phi_r_deg", "deg", "rad", kRadPerDeg,
               "rubber-soil friction angle (MODEL.md T3, T4)",
               &TerrainParams::rubber_friction_angle_rad),
      Optional("K_r_cm", "cm", "m", kMetrePerCentimetre,
               "rubber-soil shear deformation modulus (MODEL.md T3, T4)",
               &TerrainParams::rubber_shear_modulus_K_m),
      Optional("gamma_kN_per_m^3", "kN/m^3", "N/m^3", kKiloToUnit,
               "soil unit weight, enables bulldozing (MODEL.md T7, W6)",
               &TerrainParams::unit_weight_N_per_m3),
      Optional("mu", "-", "-", 1.0, "tire-surface Coulomb friction of a hard surface (MODEL.md T6)",
               &TerrainParams::mu),
      Plain("i0", "-", "-", 1.0,
            "slip constant of the hard-surface curve 1 - exp(-i/i0) (MODEL.md T6)",
            &TerrainParams::hard_surface_i0),
      // Cone index (MODEL.md C1), after the bevameter and hard-surface columns.
      Optional("rci_kPa", "kPa", "Pa", kKiloToUnit,
               "rating cone index RCI = CI x RI in the critical layer (MODEL.md C1)",
               &TerrainParams::rci_Pa),
      Optional("ci_kPa", "kPa", "Pa", kKiloToUnit, "cone index CI (MODEL.md C1)",
               &TerrainParams::ci_Pa),
      Optional("ri", "-", "-", 1.0, "remolding index RI, RCI = CI x RI (MODEL.md C1)",
               &TerrainParams::remolding_index),
      Optional("G_kPa_per_m", "kPa/m", "Pa/m", kKiloToUnit,
               "cone-index gradient G of a sand (MODEL.md C1)",
               &TerrainParams::ci_gradient_Pa_per_m),
  };
  return table;
}

// Number of leading NumericTable() entries that describe bevameter soils and
// hard surfaces (n .. i0); the cone-index columns follow.
constexpr std::size_t kBevameterColumnCount = 16;

struct TextColumn {
  const char* name;
  std::string TerrainParams::*member;
};

const std::vector<TextColumn>& TextTable() {
  static const std::vector<TextColumn> table = {
      {"id", &TerrainParams::id},         {"description", &TerrainParams::description},
      {"source", &TerrainParams::source}, {"date", &TerrainParams::date},
      {"note", &TerrainParams::note},
  };
  return table;
}

// The text columns of the terrain model itself (MODEL.md C1), allowed
// wherever numeric terrain columns are (units, points, legends).
const std::vector<std::string>& ClassColumnNames() {
  static const std::vector<std::string> names = {"soil_class", "uscs"};
  return names;
}

bool IsClassColumn(const std::string& column) { return column == "soil_class" || column == "uscs"; }

void SetClassField(TerrainParams* terrain, const std::string& column, const std::string& value,
                   const std::string& text, const std::string& file, long line) {
  if (column == "soil_class") {
    if (value.empty()) {
      terrain->soil_class.reset();
      return;
    }
    terrain->soil_class = ParseSoilClass(value);
    if (!terrain->soil_class) {
      ThrowInputError({file, line}, column, text,
                      "fine or coarse (MODEL.md C1: fine soils are rated by RCI, coarse by "
                      "CI or its gradient G)");
    }
    return;
  }
  if (!value.empty() && !ClassifyUscs(value)) {
    ThrowInputError({file, line}, column, text,
                    "a USCS symbol (GW, GP, GM, GC, SW, SP, SM, SC, ML, CL, OL, MH, CH, OH, PT, "
                    "or two joined by - or /)");
  }
  terrain->uscs = value;
}

// The numeric column of either spelling of its name.
const NumericColumn* FindNumeric(const std::string& column) {
  for (const NumericColumn& c : NumericTable()) {
    if (c.info.name == column || c.info.identifier == column) return &c;
  }
  return nullptr;
}

const TextColumn* FindText(const std::string& column) {
  for (const TextColumn& c : TextTable()) {
    if (column == c.name) return &c;
  }
  return nullptr;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

[[noreturn]] void ThrowUnknownColumn(const std::string& column, const std::string& value,
                                     const std::string& file, long line) {
  ThrowInputError({file, line}, column, value,
                  "a terrain column (" + JoinNames(TerrainTextColumns()) + ", " +
                      JoinNames(TerrainNumericColumns()) + ", " + JoinNames(TerrainClassColumns()) +
                      ")");
}

[[noreturn]] void ThrowNotNumeric(const std::string& column, const std::string& value) {
  ThrowBadOption(column, value,
                 "a numeric terrain column (" + JoinNames(TerrainNumericColumns()) + ")");
}

[[noreturn]] void ThrowNotText(const std::string& column) {
  ThrowBadOption(column, "", "a text terrain column (" + JoinNames(TerrainTextColumns()) + ")");
}

// "inf" / "nan" parse with strtod but are not accepted values.
bool IsNonFiniteNumber(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && !std::isfinite(value);
}

void SetNumericSi(TerrainParams* terrain, const NumericColumn& column, double si_value) {
  if (column.optional_member) {
    terrain->*column.optional_member = si_value;
  } else {
    terrain->*column.plain_member = si_value;
  }
}

// The TerrainParams default of a plain column (empty text in a file).
void ResetPlainToDefault(TerrainParams* terrain, const NumericColumn& column) {
  const TerrainParams defaults;
  terrain->*column.plain_member = defaults.*column.plain_member;
}

}  // namespace

const std::vector<std::string>& TerrainNumericColumns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const NumericColumn& c : NumericTable()) out.push_back(c.info.name);
    return out;
  }();
  return names;
}

const std::vector<std::string>& BevameterNumericColumns() {
  static const std::vector<std::string> names(
      TerrainNumericColumns().begin(),
      TerrainNumericColumns().begin() + static_cast<long>(kBevameterColumnCount));
  return names;
}

const std::vector<std::string>& ConeIndexNumericColumns() {
  static const std::vector<std::string> names(
      TerrainNumericColumns().begin() + static_cast<long>(kBevameterColumnCount),
      TerrainNumericColumns().end());
  return names;
}

const std::vector<std::string>& TerrainClassColumns() { return ClassColumnNames(); }

const std::vector<std::string>& TerrainTextColumns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const TextColumn& c : TextTable()) out.emplace_back(c.name);
    return out;
  }();
  return names;
}

bool IsTerrainColumn(const std::string& column) {
  return FindNumeric(column) != nullptr || FindText(column) != nullptr || IsClassColumn(column);
}

std::string CanonicalTerrainColumn(const std::string& column) {
  const NumericColumn* numeric = FindNumeric(column);
  return numeric ? numeric->info.name : column;
}

std::string NamedColumn(const std::string& column, ColumnNaming naming) {
  const NumericColumn* numeric = FindNumeric(column);
  if (!numeric) return column;
  return naming == ColumnNaming::kIdentifier ? numeric->info.identifier : numeric->info.name;
}

std::optional<ColumnNaming> ParseColumnNaming(const std::string& text) {
  if (text == "literature") return ColumnNaming::kLiterature;
  if (text == "identifier") return ColumnNaming::kIdentifier;
  return std::nullopt;
}

namespace {}  // namespace

void SetTerrainField(TerrainParams* terrain, const std::string& column, const std::string& text,
                     const std::string& file, long line) {
  TerrainColumnRef(column).Set(terrain, text, file, line);
}

TerrainColumnRef::TerrainColumnRef(const std::string& column)
    : given_(column), canonical_(CanonicalTerrainColumn(column)) {
  if (const TextColumn* text = FindText(canonical_)) {
    text_index_ = static_cast<int>(text - TextTable().data());
  } else if (IsClassColumn(canonical_)) {
    class_column_ = true;
  } else if (const NumericColumn* numeric = FindNumeric(canonical_)) {
    numeric_index_ = static_cast<int>(numeric - NumericTable().data());
    range_ = FindTerrainColumnRange(canonical_);
  }
}

// SetTerrainField; the readers check the ranges on the text as written
// (io/row_terrain_ranges), Validate on the values.
std::optional<double> TerrainColumnRef::Set(TerrainParams* terrain, const std::string& text,
                                            const std::string& file, long line) const {
  std::string scratch;
  const std::string& value = TrimBlanks(text, &scratch);
  if (text_index_ >= 0) {
    if (canonical_ == "id" && value.empty()) {
      ThrowInputError({file, line}, given_, text, "a non-empty terrain id");
    }
    terrain->*TextTable()[static_cast<std::size_t>(text_index_)].member = value;
    return std::nullopt;
  }
  if (class_column_) {
    SetClassField(terrain, canonical_, value, text, file, line);
    return std::nullopt;
  }
  if (numeric_index_ < 0) ThrowUnknownColumn(given_, text, file, line);
  const NumericColumn& numeric = NumericTable()[static_cast<std::size_t>(numeric_index_)];
  if (value.empty()) {
    if (canonical_ == "n") ThrowInputError({file, line}, given_, text, "a number (n is required)");
    if (numeric.optional_member) {
      (terrain->*numeric.optional_member).reset();
    } else {
      ResetPlainToDefault(terrain, numeric);
    }
    return std::nullopt;
  }
  double file_value = 0.0;
  if (!ParseNumber(value, &file_value)) {
    ThrowInputError({file, line}, given_, text,
                    IsNonFiniteNumber(value) ? "a finite number" : "a number");
  }
  const double si_value = file_value * numeric.info.to_si;
  if (!std::isfinite(si_value)) {
    // 1e308 kPa is a finite number of kPa but no finite number of Pa.
    ThrowInputError({file, line}, given_, text,
                    range_ ? range_->expected : "a number of a physical size (finite in SI units)");
  }
  SetNumericSi(terrain, numeric, si_value);
  return file_value;
}

std::optional<double> GetTerrainField(const TerrainParams& terrain, const std::string& column) {
  const std::optional<double> si = GetTerrainFieldSi(terrain, column);
  if (!si) return std::nullopt;
  return *si / FindNumeric(column)->info.to_si;
}

namespace {

std::optional<double> FieldSi(const TerrainParams& terrain, const NumericColumn& numeric) {
  if (numeric.optional_member) return terrain.*numeric.optional_member;
  const double value = terrain.*numeric.plain_member;
  if (numeric.plain_member == &TerrainParams::n && value == 0.0) {
    return std::nullopt;  // n > 0 for every soil
  }
  return value;
}

}  // namespace

std::optional<double> GetTerrainFieldSi(const TerrainParams& terrain, const std::string& column) {
  const NumericColumn* numeric = FindNumeric(column);
  if (!numeric) ThrowNotNumeric(column, "");
  return FieldSi(terrain, *numeric);
}

std::size_t TerrainNumericColumnIndex(const std::string& column) {
  const NumericColumn* numeric = FindNumeric(column);
  if (!numeric) ThrowNotNumeric(column, "");
  return static_cast<std::size_t>(numeric - NumericTable().data());
}

std::optional<double> GetTerrainFieldSiAt(const TerrainParams& terrain, std::size_t index) {
  return FieldSi(terrain, NumericTable()[index]);
}

void SetTerrainFieldValue(TerrainParams* terrain, const std::string& column, double file_value) {
  const NumericColumn* numeric = FindNumeric(column);
  if (!numeric) ThrowNotNumeric(column, FormatNumber(file_value));
  SetNumericSi(terrain, *numeric, file_value * numeric->info.to_si);
}

void SetTerrainFieldValueAt(TerrainParams* terrain, std::size_t index, double file_value) {
  const NumericColumn& numeric = NumericTable()[index];
  SetNumericSi(terrain, numeric, file_value * numeric.info.to_si);
}

const TerrainColumnInfo* FindTerrainColumnInfo(const std::string& column) {
  const NumericColumn* numeric = FindNumeric(column);
  return numeric ? &numeric->info : nullptr;
}

std::string MissingTerrainFieldMeaning(const TerrainParams& terrain, const std::string& given) {
  if (GetTerrainFieldSi(terrain, given)) return "";
  const std::string column = CanonicalTerrainColumn(given);
  const PressureSinkageForm form = terrain.Form();
  const bool cone_column =
      std::find(ConeIndexNumericColumns().begin(), ConeIndexNumericColumns().end(), column) !=
      ConeIndexNumericColumns().end();
  if (form != PressureSinkageForm::kConeIndex && cone_column) {
    return "not a cone-index terrain (MODEL.md C1 not used)";
  }
  if (form == PressureSinkageForm::kConeIndex) {
    if (!cone_column) return "not used by a cone-index terrain (MODEL.md C1)";
    if (column == "rci_kPa") {
      return terrain.RatingConeIndex() ? "not given: RCI = ci_kPa x ri (MODEL.md C1)"
                                       : "not given: no RCI, so no Go/NoGo by vehicle cone index";
    }
    if (column == "ri") return "not given: no RCI from CI x RI";
    if (column == "ci_kPa") return "not given: the cone-index relations use RCI or G instead";
    if (column == "G_kPa_per_m") return "not given";
  }
  const bool hard = form == PressureSinkageForm::kHardSurface;
  if (hard && (column == "n" || column == "kc_kN_per_m^(n+1)" || column == "kphi_kN_per_m^(n+2)" ||
               column == "keq_kN_per_m^(n+2)")) {
    return "hard surface: no sinkage, no compaction resistance (MODEL.md T6)";
  }
  if (column == "kc_kN_per_m^(n+1)" || column == "kphi_kN_per_m^(n+2)") {
    return "not given: p = keq z^n (MODEL.md T1')";
  }
  if (column == "keq_kN_per_m^(n+2)") {
    return terrain.Form() == PressureSinkageForm::kBekker
               ? "not given: Bekker form p = (kc/b + kphi) z^n (MODEL.md T1)"
               : "not given: kc = 0, so keq = kphi (MODEL.md T1')";
  }
  if (hard) return "not used on a hard surface (MODEL.md T6)";
  if (column == "k0_kN_per_m^3" || column == "Au_kN_per_m^4") {
    return "no repetitive-loading data: unloading treated as perfectly plastic (MODEL.md T2)";
  }
  if (column == "c_kPa" || column == "phi_deg" || column == "K_cm") {
    return "not given: the wheel model refuses this terrain until " + column +
           " is supplied (soil shear, MODEL.md T3)";
  }
  if (column == "ca_kPa" || column == "phi_r_deg" || column == "K_r_cm") {
    return "no rubber-soil data: soil-soil shear over the whole contact (MODEL.md T4)";
  }
  if (column == "gamma_kN_per_m^3")
    return "unit weight unknown: no bulldozing resistance (MODEL.md T7)";
  if (column == "mu") return "not a hard surface (MODEL.md T6 not used)";
  return "not given";
}

std::string GetTerrainClassText(const TerrainParams& terrain, const std::string& column) {
  if (column == "soil_class") return terrain.soil_class ? ToString(*terrain.soil_class) : "";
  if (column == "uscs") return terrain.uscs;
  ThrowBadOption(column, "", "a terrain class column (" + JoinNames(ClassColumnNames()) + ")");
}

const std::string& GetTerrainText(const TerrainParams& terrain, const std::string& column) {
  const TextColumn* text_column = FindText(column);
  if (!text_column) ThrowNotText(column);
  return terrain.*text_column->member;
}

}  // namespace terramob
