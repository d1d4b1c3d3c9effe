#include "terramob/uncertainty_reader.hpp"

#include <fstream>
#include <map>

#include "terramob/csv_text.hpp"
#include "terramob/doe.hpp"
#include "terramob/error.hpp"
#include "terramob/number_format.hpp"
#include "terramob/terrain_columns.hpp"
#include "terramob/terrain_db_reader.hpp"

namespace terramob {
namespace {

const std::vector<std::string>& UncertaintyColumns() {
  static const std::vector<std::string> columns = {"parameter", "distribution", "cv"};
  return columns;
}

// Column name -> field index; all three columns required.
std::map<std::string, std::size_t> ParseHeader(const std::string& text, const std::string& file,
                                               long line) {
  const std::vector<std::string> names = SplitCsvLine(text, file, line);
  std::map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < names.size(); ++k) {
    bool known = false;
    for (const std::string& column : UncertaintyColumns()) known = known || column == names[k];
    if (!known) {
      throw InputError(FileLinePrefix(file, line) + "unknown column '" + names[k] +
                       "': expected parameter, distribution, cv");
    }
    if (!index.emplace(names[k], k).second) {
      throw InputError(FileLinePrefix(file, line) + "column '" + names[k] +
                       "' appears twice: expected each column once");
    }
  }
  for (const std::string& required : UncertaintyColumns()) {
    if (!index.count(required)) {
      throw InputError(FileLinePrefix(file, line) + "missing column '" + required +
                       "': expected the header parameter,distribution,cv");
    }
  }
  return index;
}

Distribution ParseDistribution(const std::string& text, const std::string& file, long line) {
  if (text == "normal") return Distribution::kNormal;
  if (text == "lognormal") return Distribution::kLognormal;
  ThrowInputError(file, line, "distribution", text, "normal or lognormal");
}

ParameterUncertainty ParseRow(const std::vector<std::string>& fields,
                              const std::map<std::string, std::size_t>& index,
                              const std::string& file, long line) {
  ParameterUncertainty u;
  u.file = file;
  u.line = line;
  u.parameter = fields[index.at("parameter")];
  if (!IsVariableParameter(u.parameter)) {
    std::string known;
    for (const std::string& name : TerrainNumericColumns()) known += name + ", ";
    ThrowInputError(file, line, "parameter", u.parameter,
                    "a numeric terrain column (" + known + "in file units) or slope_pct");
  }
  u.distribution = ParseDistribution(fields[index.at("distribution")], file, line);
  const std::string& cv = fields[index.at("cv")];
  if (!ParseNumber(cv, &u.cv) || u.cv < 0.0 || u.cv > kMaxCv) {
    ThrowInputError(file, line, "cv", cv,
                    "a coefficient of variation in [0, " + FormatNumber(kMaxCv) + "]");
  }
  return u;
}

}  // namespace

const char* ToString(Distribution distribution) {
  return distribution == Distribution::kLognormal ? "lognormal" : "normal";
}

std::vector<ParameterUncertainty> ReadUncertaintyFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be opened: expected a readable uncertainty CSV file");
  std::string text;
  long line = 0;
  std::map<std::string, std::size_t> index;
  std::vector<ParameterUncertainty> result;
  std::map<std::string, long> seen;  // parameter -> line
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (IsBlankLine(text)) continue;
    if (index.empty()) {
      index = ParseHeader(text, path, line);
      continue;
    }
    const std::vector<std::string> fields = SplitCsvLine(text, path, line);
    if (fields.size() != index.size()) {
      throw InputError(FileLinePrefix(path, line) + std::to_string(fields.size()) +
                       " fields: expected " + std::to_string(index.size()) +
                       ", one per header column");
    }
    ParameterUncertainty u = ParseRow(fields, index, path, line);
    const auto [it, inserted] = seen.emplace(u.parameter, line);
    if (!inserted) {
      ThrowInputError(path, line, "parameter", u.parameter,
                      "each parameter once (already at line " + std::to_string(it->second) + ")");
    }
    result.push_back(std::move(u));
  }
  if (in.bad()) throw InputError(path + ": read error: expected a readable uncertainty CSV file");
  if (result.empty()) {
    throw InputError(path +
                     ": no parameter: expected the header parameter,distribution,cv and "
                     "one line per uncertain parameter");
  }
  return result;
}

}  // namespace terramob
