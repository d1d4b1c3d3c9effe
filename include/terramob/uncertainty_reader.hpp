#pragma once
/// Reader of the uncertainty file of `terramob uq` (docs/FORMATS.md,
/// "Uncertainty file (uq)"): a CSV file with the header
/// `parameter,distribution,cv` (any order), one uncertain parameter per line.
/// Parameters are the numeric terrain columns (terrain_columns.hpp) and
/// `slope_pct`; `distribution` is `normal` or `lognormal`; `cv` is the
/// coefficient of variation (standard deviation / mean) about each unit's
/// own value. Same CSV dialect as the terrain database (SplitCsvLine); blank
/// lines are ignored.

#include <string>
#include <vector>

namespace terramob {

enum class Distribution {
  kNormal,     ///< value = v0 + cv |v0| z, z standard normal
  kLognormal,  ///< value = v0 exp(s z - s^2/2), s^2 = ln(1 + cv^2): mean v0, CV cv
};

/// "normal" or "lognormal".
const char* ToString(Distribution distribution);

struct ParameterUncertainty {
  std::string parameter;  ///< a numeric terrain column (file units) or "slope_pct"
  Distribution distribution = Distribution::kNormal;
  double cv = 0.0;   ///< [-] coefficient of variation, finite, >= 0
  std::string file;  ///< where it was read (messages)
  long line = 0;     ///< 1-based line in `file`
};

/// [-] largest cv accepted: beyond it a normal law about a positive value
/// is mostly truncated away and the "about the unit's value" reading is lost.
inline constexpr double kMaxCv = 10.0;

/// Reads and checks an uncertainty file. Throws InputError naming the file,
/// line, column and value for: a missing or unreadable file, an unknown,
/// repeated or missing header column, a wrong field count, an unknown or
/// repeated parameter, a distribution other than normal/lognormal, a cv that
/// is not a finite number in [0, kMaxCv], or a file without parameters.
std::vector<ParameterUncertainty> ReadUncertaintyFile(const std::string& path);

}  // namespace terramob
