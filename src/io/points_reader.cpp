#include "terramob/io/points_reader.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/number_format.hpp"
#include "io/csv_text.hpp"
#include "io/input_file.hpp"
#include "io/row_terrain.hpp"
#include "io/row_terrain_ranges.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/column_names.hpp"
#include "terramob/io/points_writer.hpp"
#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/model/terrain_columns.hpp"
#include "terramob/studies/doe.hpp"

namespace terramob {
namespace {

constexpr double kMaxAbsSlopePct = 1000.0;  // as `drawbar --slope-pct`: (-1000, 1000) %

std::string KnownColumns() {
  std::string known =
      std::string(kPointIdColumn) + ", " + kSlopeColumn + ", " + kPointTerrainIdColumn;
  for (const std::string& name : TerrainTextColumns()) known += ", " + name;
  for (const std::string& name : TerrainNumericColumns()) known += ", " + name;
  for (const std::string& name : TerrainClassColumns()) known += ", " + name;
  return known + ", u_PARAMETER (a doe unit coordinate)";
}

double ParseSlope(const std::string& text, const std::string& file, long line) {
  double slope = 0.0;
  if (!ParseNumber(text, &slope) || !(std::fabs(slope) < kMaxAbsSlopePct)) {
    ThrowInputError({file, line}, kSlopeColumn, text, "a slope in (-1000, 1000) %");
  }
  return slope;
}

// Reads one line (without its '\n' or a trailing '\r'); false at the end.
bool ReadLine(std::istream* in, const std::string& path, std::string* text) {
  if (!std::getline(*in, *text)) {
    if (in->bad()) throw InputError(path + ": read error: expected a readable points file");
    return false;
  }
  if (!text->empty() && text->back() == '\r') text->pop_back();
  return true;
}

}  // namespace

PointsLayout::PointsLayout(std::vector<std::string> columns, const std::string& file, long line)
    : columns_(std::move(columns)) {
  CheckHeaderColumns(
      columns_,
      [](const std::string& name) {
        return name == kPointIdColumn || name == kSlopeColumn || name == kPointTerrainIdColumn ||
               IsTerrainColumn(name) || IsUnitCoordinateColumn(name);
      },
      {kPointIdColumn, kSlopeColumn}, KnownColumns(),
      "a header with point_id, slope_pct and terrain columns", file, line);
  for (std::string& column : columns_) column = CanonicalColumnName(column);
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (IsUnitCoordinateColumn(columns_[k])) unit_coordinate_indices_.push_back(k);
    if (columns_[k] == kPointIdColumn) point_id_index_ = k;
    if (columns_[k] == kSlopeColumn) slope_index_ = k;
    if (columns_[k] == kPointTerrainIdColumn) terrain_id_index_ = static_cast<long>(k);
    terrain_columns_.emplace_back(columns_[k]);
  }
}

Point ParsePointRow(const PointsLayout& layout, const std::string& text, const std::string& file,
                    long line, const TerrainDatabase* database) {
  Point point;
  point.fields = SplitCsvLine(text, file, line);
  const std::vector<std::string>& columns = layout.columns();
  if (point.fields.size() != columns.size()) {
    throw InputError(FileLinePrefix(file, line) + std::to_string(point.fields.size()) +
                     " fields: expected " + std::to_string(columns.size()) +
                     ", one per header column (enclose a field holding a comma in double quotes)");
  }
  point.id = point.fields[layout.point_id_index()];
  if (point.id.empty()) ThrowInputError({file, line}, kPointIdColumn, "", "a non-empty point id");
  point.slope_pct = ParseSlope(point.fields[layout.slope_index()], file, line);
  for (std::size_t k : layout.unit_coordinate_indices()) {
    double u = 0.0;
    const std::string& field = point.fields[k];
    if (!field.empty() && !(ParseNumber(field, &u) && u >= 0.0 && u <= 1.0)) {
      ThrowInputError({file, line}, columns[k], field,
                      "a unit-cube coordinate in [0, 1] (or empty); it is not read otherwise");
    }
  }
  const long terrain_id_index = layout.terrain_id_index();
  const std::string terrain_id =
      terrain_id_index < 0 ? "" : point.fields[static_cast<std::size_t>(terrain_id_index)];
  if (!terrain_id.empty()) {
    std::vector<std::size_t> terrain_columns;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (k != layout.point_id_index() && k != layout.slope_index() &&
          static_cast<long>(k) != terrain_id_index && !layout.is_unit_coordinate(k)) {
        terrain_columns.push_back(k);
      }
    }
    CheckNoInlineTerrain(terrain_id, columns, point.fields, terrain_columns, file, line);
    if (!database) {
      ThrowInputError({file, line}, kPointTerrainIdColumn, terrain_id,
                      "terrain columns (no terrain database is given to resolve terrain_id)");
    }
    point.terrain = FindRowTerrain(*database, terrain_id, file, line);
    return point;
  }
  // The first field outside its column's range (T8), checked on the number
  // Set parsed and reported after every field is set, as
  // CheckRowTerrainRanges reports it.
  std::optional<std::size_t> outside;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (k == layout.point_id_index() || k == layout.slope_index() ||
        static_cast<long>(k) == terrain_id_index || layout.is_unit_coordinate(k)) {
      continue;
    }
    // An empty field leaves the column unset (a hard surface has no n).
    if (point.fields[k].empty()) continue;
    const TerrainColumnRef& ref = layout.terrain_columns()[k];
    const std::optional<double> value = ref.Set(&point.terrain, point.fields[k], file, line);
    if (!outside && value && ref.range() && !ref.range()->Contains(*value)) outside = k;
  }
  if (point.terrain.id.empty()) point.terrain.id = point.id;
  try {
    if (outside) {
      ThrowOutsideTerrainRange(point.terrain, columns[*outside], point.fields[*outside],
                               *layout.terrain_columns()[*outside].range());
    }
    Validate(point.terrain);
  } catch (const InputError& e) {
    throw InputError(FileLinePrefix(file, line) + e.what());
  }
  return point;
}

PointsReader::PointsReader(const std::string& path)
    : path_(path),
      in_((OpenInputFile(path, "a readable points CSV file"),
           std::make_unique<std::ifstream>(path, std::ios::binary))),
      layout_(ReadHeader(in_.get(), path_, &line_)) {}

PointsReader::PointsReader(const CsvTextSource& source)
    : path_(source.name),
      in_(std::make_unique<std::istringstream>(source.text)),
      layout_(ReadHeader(in_.get(), path_, &line_)) {}

PointsLayout PointsReader::ReadHeader(std::istream* in, const std::string& path, long* line) {
  if (!*in) throw InputError(path + ": cannot be opened: expected a readable points CSV file");
  std::string text;
  while (ReadLine(in, path, &text)) {
    ++*line;
    RejectNulBytes(text, path, *line);
    if (*line == 1) StripByteOrderMark(&text);
    if (!IsBlankLine(text)) return PointsLayout(SplitCsvLine(text, path, *line), path, *line);
  }
  throw InputError(path +
                   ": empty file: expected a header line (point_id, slope_pct and terrain "
                   "columns) and one line per point");
}

bool PointsReader::Next(PointLine* line) {
  while (ReadLine(in_.get(), path_, &line->text)) {
    line->line = ++line_;
    RejectNulBytes(line->text, path_, line_);
    if (!IsBlankLine(line->text)) return true;
  }
  return false;
}

}  // namespace terramob
