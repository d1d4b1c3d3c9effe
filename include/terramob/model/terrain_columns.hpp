#pragma once
/// The terrain columns shared by every file that carries terrain values
/// (terrain_db/*.csv, inline terrains in units files, DOE points files).
/// Names carry the literature units; values are converted to SI once here.
/// The canonical order of the numeric columns is, bevameter soils and hard
/// surfaces first (MODEL.md T1-T8),
///   n, kc_kN_per_m^(n+1), kphi_kN_per_m^(n+2), keq_kN_per_m^(n+2), n1,
///   k0_kN_per_m^3, Au_kN_per_m^4, c_kPa, phi_deg, K_cm, ca_kPa,
///   phi_r_deg, K_r_cm, gamma_kN_per_m^3, mu, i0
/// then cone index (MODEL.md C1)
///   rci_kPa, ci_kPa, ri, G_kPa_per_m
/// Text columns of the record: id, description, source, date, note.
/// Text columns of the model (cone index, C1): soil_class, uscs.
///
/// Identifier aliases (FORMATS.md "Column names"): a numeric column whose
/// name is not an identifier ([A-Za-z_][A-Za-z0-9_]*) also answers to an
/// ASCII alias, `^(n+k)` written `_nk` and `^k` written `k`:
///   kc_kN_per_m_n1, kphi_kN_per_m_n2, keq_kN_per_m_n2, k0_kN_per_m3,
///   Au_kN_per_m4, gamma_kN_per_m3.
/// Every function below takes either spelling of a column.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "terramob/model/terrain.hpp"
#include "terramob/model/terrain_ranges.hpp"

namespace terramob {

/// Numeric terrain column names in canonical order (see above).
const std::vector<std::string>& TerrainNumericColumns();
/// The bevameter and hard-surface numeric columns (n .. i0), in order.
const std::vector<std::string>& BevameterNumericColumns();
/// The cone-index numeric columns (rci_kPa, ci_kPa, ri, G_kPa_per_m), in order.
const std::vector<std::string>& ConeIndexNumericColumns();
/// Text terrain column names: id, description, source, date, note.
const std::vector<std::string>& TerrainTextColumns();
/// Text columns of the terrain model: soil_class, uscs (MODEL.md C1).
const std::vector<std::string>& TerrainClassColumns();
/// True when `column` is a numeric, text or class terrain column (either spelling).
bool IsTerrainColumn(const std::string& column);

/// The literature name of a column: the column an identifier alias stands
/// for, otherwise `column` unchanged (also for names that are no terrain column).
std::string CanonicalTerrainColumn(const std::string& column);

/// How a writer spells the columns it writes (`--column-names`).
enum class ColumnNaming {
  kLiterature,  ///< the names with their literature units, e.g. kphi_kN_per_m^(n+2)
  kIdentifier,  ///< every column an ASCII identifier, e.g. kphi_kN_per_m_n2
};

/// `column` as `naming` spells it: a terrain column's identifier alias for
/// kIdentifier (its literature name for kLiterature); any other name unchanged.
std::string NamedColumn(const std::string& column, ColumnNaming naming);

/// Reads `--column-names`' value: "literature" or "identifier"; nullopt otherwise.
std::optional<ColumnNaming> ParseColumnNaming(const std::string& text);

/// Sets the field of `column` from its text in file units. An empty text
/// leaves an optional field unset (and is an error for `n`, `id`). Throws
/// InputError naming file, line, column, value and what was expected when
/// the text is not a finite number, not a soil class (fine, coarse) or
/// USCS symbol, or the column is unknown.
/// A number that is finite in file units but not in SI (1e308 kPa) is
/// such an error too, echoing the text as written.
void SetTerrainField(TerrainParams* terrain, const std::string& column, const std::string& text,
                     const std::string& file, long line);

/// A terrain column looked up once by either spelling of its name (a file's
/// header), for a reader that sets it row after row: Set is
/// SetTerrainField(terrain, column, text, file, line), the same checks and
/// messages, without looking the name up again. A name that is no terrain
/// column is accepted here and refused by Set, as SetTerrainField does.
class TerrainColumnRef {
 public:
  explicit TerrainColumnRef(const std::string& column);
  /// Returns the number set, in file units, for a numeric column given a
  /// number (so that a reader can check its range without parsing the
  /// text again); nullopt for a text or class column or an empty field.
  std::optional<double> Set(TerrainParams* terrain, const std::string& text,
                            const std::string& file, long line) const;
  /// The column's range (MODEL.md T8, terrain_ranges.hpp); nullptr for a
  /// column without one (text, class, unknown columns).
  const TerrainColumnRange* range() const { return range_; }

 private:
  std::string given_;                          ///< the name as the header spells it
  std::string canonical_;                      ///< its literature name (CanonicalTerrainColumn)
  int text_index_ = -1;                        ///< a text column (id, description, ...): its index
  bool class_column_ = false;                  ///< soil_class or uscs
  int numeric_index_ = -1;                     ///< a numeric column: its index
  const TerrainColumnRange* range_ = nullptr;  ///< the numeric column's range (T8)
};

/// Value of a numeric column in file units, or nullopt when unset.
/// `n` = 0 (a hard surface has no n) counts as unset; `n1` and `i0` always
/// have a value (their defaults 0 and 0.05 when not given).
std::optional<double> GetTerrainField(const TerrainParams& terrain, const std::string& column);

/// Sets a numeric column from a value in file units (used by DOE / UQ to
/// vary a parameter). Throws InputError for an unknown column.
void SetTerrainFieldValue(TerrainParams* terrain, const std::string& column, double file_value);
/// The same for the column TerrainNumericColumns()[index], without the look-up
/// by name (for a per-sample draw). Pre: index < TerrainNumericColumns().size().
void SetTerrainFieldValueAt(TerrainParams* terrain, std::size_t index, double file_value);

/// Unit and meaning of a numeric terrain column (listings, `terrains --show`).
struct TerrainColumnInfo {
  std::string name;  ///< file column name, e.g. "phi_deg"
  std::string
      identifier;  ///< its identifier alias, e.g. "kphi_kN_per_m_n2"; `name` when that is one
  std::string file_unit;  ///< unit in files, e.g. "deg"; "-" when unitless
  std::string si_unit;    ///< unit inside the library, e.g. "rad"; "-" when unitless
  double to_si = 1.0;     ///< [SI unit / file unit] SI value = file value * to_si
  std::string meaning;    ///< one line, with its label (docs/MODEL.md)
};

/// Column info of a numeric column; nullptr for a text or unknown column.
const TerrainColumnInfo* FindTerrainColumnInfo(const std::string& column);

/// Value of a numeric column in SI units (see TerrainColumnInfo::si_unit), or
/// nullopt when unset. Throws InputError for an unknown column.
std::optional<double> GetTerrainFieldSi(const TerrainParams& terrain, const std::string& column);

/// The index in TerrainNumericColumns() of a numeric column (either
/// spelling). Throws InputError for a column that is not numeric.
std::size_t TerrainNumericColumnIndex(const std::string& column);

/// The same for the column TerrainNumericColumns()[index], without the look-up
/// by name (for a per-sample check). Pre: index < TerrainNumericColumns().size().
std::optional<double> GetTerrainFieldSiAt(const TerrainParams& terrain, std::size_t index);

/// What an unset numeric column implies for `terrain` (a validated terrain),
/// e.g. for k0_kN_per_m^3: "no repetitive-loading data: unloading treated as
/// perfectly plastic (MODEL.md T2)". Empty when the column is set. Throws
/// InputError for an unknown column.
std::string MissingTerrainFieldMeaning(const TerrainParams& terrain, const std::string& column);

/// Text of a class column as a file gives it: soil_class "fine", "coarse"
/// or "", uscs as given. Throws InputError for another column.
std::string GetTerrainClassText(const TerrainParams& terrain, const std::string& column);

/// Text of a text column (id, description, source, date, note). Throws
/// InputError for an unknown column.
const std::string& GetTerrainText(const TerrainParams& terrain, const std::string& column);

}  // namespace terramob
