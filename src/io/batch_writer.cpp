#include "terramob/io/batch_writer.hpp"

#include "io/csv_text.hpp"
#include "terramob/io/column_names.hpp"

namespace terramob {
namespace {

const char* Verdict(bool go) { return go ? "GO" : "NOGO"; }

}  // namespace

const std::vector<ResultColumn>& BatchOutcomeColumns() {
  static const std::vector<ResultColumn> columns = [] {
    std::vector<ResultColumn> out;
    for (const std::string& name : BatchResultColumns()) {
      const bool text = name == "go_rule" || name == "go_equilibrium" || name == "status" ||
                        name == "limited_by" || name == "reason";
      out.push_back({name, text ? ResultKind::kText : ResultKind::kNumber});
    }
    return out;
  }();
  return columns;
}

std::vector<ResultField> BatchOutcomeFields(const BatchOutcome& outcome) {
  return {NumberField(outcome.dp_coeff_20),
          NumberField(outcome.dp_coeff_90),
          NumberField(outcome.thrust_coeff_90),
          NumberField(outcome.resistance_coeff_90),
          NumberField(outcome.rut_depth_90_m),
          NumberField(outcome.grade_rule_90_pct),
          NumberField(outcome.grade_equilibrium_pct),
          TextField(Verdict(outcome.go_rule)),
          TextField(Verdict(outcome.go_equilibrium)),
          TextField(ToString(outcome.status)),
          NumberField(outcome.speed_kmh),
          TextField(outcome.limited_by),
          NumberField(outcome.dp_coeff_slope_equilibrium),
          NumberField(outcome.margin),
          TextField(outcome.reason)};
}

std::string BatchHeaderLine(const std::vector<std::string>& input_columns, ColumnNaming naming) {
  std::string line;
  for (const std::string& column : input_columns) {
    line += QuoteCsvField(WrittenColumnName(column, naming)) + ",";
  }
  return line + CsvHeaderText(BatchOutcomeColumns(), naming) + "\n";
}

std::string FormatBatchRow(const Point& point, const BatchOutcome& outcome) {
  // Appended in place: the input fields as read, then the results.
  constexpr std::size_t kCharsPerField = 24;
  std::string row;
  row.reserve(kCharsPerField * (point.fields.size() + BatchOutcomeColumns().size()));
  for (const std::string& field : point.fields) {
    AppendQuotedCsvField(field, &row);
    row += ',';
  }
  AppendCsvFields(BatchOutcomeColumns(), BatchOutcomeFields(outcome), &row);
  row += '\n';
  return row;
}

}  // namespace terramob
