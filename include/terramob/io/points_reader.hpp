#pragma once
/// Streaming reader of points files (docs/FORMATS.md, "Points file (doe,
/// batch)"): a header naming `point_id`, `slope_pct`, optionally
/// `terrain_id` (a terrain of the database), and any subset of the terrain
/// columns (terrain_columns.hpp, file units; text columns allowed), then one
/// point per line. A row gives its terrain by a non-empty terrain_id (its
/// terrain columns then empty) or by its terrain columns. The file is read line by line, so memory
/// does not grow with its length. Same CSV dialect as the terrain database (SplitCsvLine); blank
/// lines are ignored.
///
/// A row that cannot be read (a wrong field count, a value that is not a
/// finite number, an empty point_id) or whose terrain fails Validate() is
/// bad input: an InputError naming the file, line, column and value. A
/// terrain that validates but that the model cannot use (e.g. K_cm missing)
/// is not an input error: batch reports it in the row's status.

#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "terramob/io/csv_text_source.hpp"
#include "terramob/model/terrain.hpp"
#include "terramob/model/terrain_columns.hpp"

namespace terramob {

/// The column of the point's name in points files.
inline constexpr const char* kPointIdColumn = "point_id";
/// The optional column naming a terrain of the database.
inline constexpr const char* kPointTerrainIdColumn = "terrain_id";

class TerrainDatabase;

/// What each column of a points file is.
class PointsLayout {
 public:
  /// From the header fields. Throws InputError naming `file` and `line` for
  /// an unknown or repeated column, or a missing point_id or slope_pct.
  PointsLayout(std::vector<std::string> columns, const std::string& file, long line);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t point_id_index() const { return point_id_index_; }
  std::size_t slope_index() const { return slope_index_; }
  /// The terrain_id column, or -1 without one.
  long terrain_id_index() const { return terrain_id_index_; }
  /// The u_PARAMETER columns of a doe file (checked as numbers in [0, 1] or
  /// empty, otherwise not read).
  const std::vector<std::size_t>& unit_coordinate_indices() const {
    return unit_coordinate_indices_;
  }
  bool is_unit_coordinate(std::size_t k) const {
    for (std::size_t index : unit_coordinate_indices_) {
      if (index == k) return true;
    }
    return false;
  }
  /// Each column as a terrain column, looked up once (set for terrain
  /// columns only; their ranges checked on the numbers Set returns).
  const std::vector<TerrainColumnRef>& terrain_columns() const { return terrain_columns_; }

 private:
  std::vector<std::string> columns_;
  std::vector<TerrainColumnRef> terrain_columns_;
  std::vector<std::size_t> unit_coordinate_indices_;
  std::size_t point_id_index_ = 0;
  std::size_t slope_index_ = 0;
  long terrain_id_index_ = -1;
};

/// One point of a points file, validated.
struct Point {
  std::string id;                   ///< point_id
  TerrainParams terrain;            ///< the row's terrain (unset columns stay unset), validated
  double slope_pct = 0.0;           ///< [%] uphill positive, in (-1000, 1000)
  std::vector<std::string> fields;  ///< the row's fields as read (unquoted, trimmed)
};

/// Parses and validates one data line. The terrain's id is the row's `id`
/// column when there is one, else the point_id; a row with a terrain_id has
/// the terrain of that id in `database` (which may be null only for files
/// without terrain_id). Throws InputError prefixed "FILE:LINE: " naming the
/// column and value (a terrain_id not in the database, a terrain_id and
/// terrain columns both given). Thread-safe.
Point ParsePointRow(const PointsLayout& layout, const std::string& text, const std::string& file,
                    long line, const TerrainDatabase* database = nullptr);

/// A data line of a points file and its 1-based line number.
struct PointLine {
  std::string text;
  long line = 0;
};

class PointsReader {
 public:
  /// Opens `path` and reads its header. Throws InputError for a missing or
  /// unreadable file, a file without a header, or a bad header.
  explicit PointsReader(const std::string& path);
  /// The same for a CSV held in memory (messages name source.name).
  explicit PointsReader(const CsvTextSource& source);

  /// The next non-blank data line; false at the end of the file. Throws
  /// InputError on a read error.
  bool Next(PointLine* line);

  const PointsLayout& layout() const { return layout_; }
  const std::string& path() const { return path_; }

 private:
  static PointsLayout ReadHeader(std::istream* in, const std::string& path, long* line);

  std::string path_;
  std::unique_ptr<std::istream> in_;
  long line_ = 0;
  PointsLayout layout_;
};

}  // namespace terramob
