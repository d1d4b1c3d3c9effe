#pragma once
/// The physical ranges of a row's terrain values (MODEL.md T8), checked
/// where the text is known: the readers of terrain database files and units
/// files (and map legends) call CheckRowTerrainRanges after setting a row's
/// fields and before Validate, and the points reader checks the numbers
/// TerrainColumnRef::Set returns and reports with ThrowOutsideTerrainRange,
/// so that a value out of range is named as the file writes it ('5e3',
/// '1E308', '0.0020'), not as Validate formats the number it holds.
/// Validate checks the same ranges on values set otherwise (Python, DOE),
/// where no text exists.

#include <string>
#include <vector>

#include "terramob/model/terrain.hpp"
#include "terramob/model/terrain_columns.hpp"

namespace terramob {

/// Throws InputError "terrain 'ID': field 'COLUMN' = 'TEXT': expected ..."
/// (Validate's form; the reader adds its file, line and unit as it does for
/// Validate's messages) for the first field of `fields` whose column has a
/// range (terrain_ranges.hpp; an identifier alias its literature column's)
/// and whose number lies outside it, the column named as `columns` names it
/// (the readers pass literature names). Empty
/// fields, columns without a range and columns that are no numeric terrain
/// column (point_id, slope_pct, ...) are skipped; `columns` and `fields`
/// have one entry per column of the row.
void CheckRowTerrainRanges(const TerrainParams& terrain, const std::vector<std::string>& columns,
                           const std::vector<std::string>& fields);

/// The InputError CheckRowTerrainRanges throws for `field` of `column`
/// outside `range`, for a reader that checked the number itself (the value
/// TerrainColumnRef::Set returns).
[[noreturn]] void ThrowOutsideTerrainRange(const TerrainParams& terrain, const std::string& column,
                                           const std::string& field,
                                           const TerrainColumnRange& range);

}  // namespace terramob
