#include "io/row_terrain_ranges.hpp"

#include "core/number_format.hpp"
#include "core/text.hpp"
#include "terramob/core/error.hpp"
#include "terramob/model/terrain_columns.hpp"
#include "terramob/model/terrain_ranges.hpp"

namespace terramob {

void CheckRowTerrainRanges(const TerrainParams& terrain, const std::vector<std::string>& columns,
                           const std::vector<std::string>& fields) {
  for (std::size_t k = 0; k < columns.size() && k < fields.size(); ++k) {
    // An identifier alias (kphi_kN_per_m_n2) has its literature column's range.
    const TerrainColumnRange* range = TerrainColumnRef(columns[k]).range();
    if (range == nullptr) continue;
    std::string scratch;  // trimmed as the field was when it was set
    const std::string& text = TrimBlanks(fields[k], &scratch);
    double value = 0.0;
    // A text that is no number was refused when the field was set.
    if (text.empty() || !ParseNumber(text, &value)) continue;
    if (!range->Contains(value)) ThrowOutsideTerrainRange(terrain, columns[k], fields[k], *range);
  }
}

void ThrowOutsideTerrainRange(const TerrainParams& terrain, const std::string& column,
                              const std::string& field, const TerrainColumnRange& range) {
  throw InputError("terrain '" + terrain.id +
                   "': " + DescribeInputError({}, column, field, range.expected));
}

}  // namespace terramob
