// The module's functions: each reads its arguments through the library's
// readers (columns become the CSV they stand for), runs the library's own
// product or study with the GIL released, and returns the columns of the
// CLI command's CSV output as arrays.

#include "functions.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "columns.hpp"
#include "core/number_format.hpp"
#include "model_objects.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/batch_run.hpp"
#include "terramob/io/batch_writer.hpp"
#include "terramob/io/drawbar_writer.hpp"
#include "terramob/io/gonogo_run.hpp"
#include "terramob/io/grade_writer.hpp"
#include "terramob/io/points_writer.hpp"
#include "terramob/io/problem_reader.hpp"
#include "terramob/io/ranges_reader.hpp"
#include "terramob/io/speed_run.hpp"
#include "terramob/io/speed_writer.hpp"
#include "terramob/io/uncertainty_reader.hpp"
#include "terramob/io/units_reader.hpp"
#include "terramob/io/uq_run.hpp"
#include "terramob/io/uq_writer.hpp"
#include "terramob/model/terrain_columns.hpp"
#include "terramob/products/drawbar_table.hpp"
#include "terramob/products/go_nogo.hpp"
#include "terramob/products/gradeability.hpp"
#include "terramob/products/slip_list.hpp"
#include "terramob/products/speed_made_good.hpp"
#include "terramob/studies/doe.hpp"

namespace py = pybind11;

namespace terramob::python {
namespace {

// A list of slips as the CLI's list syntax "0.01,0.2,0.9", so that
// ParseSlipSpec checks it (and names `option`) exactly as a command line.
std::vector<double> CheckedSlips(const std::vector<double>& slips, const std::string& option) {
  std::string text;
  for (double slip : slips) text += (text.empty() ? "" : ",") + FormatNumber(slip);
  return ParseSlipSpec(text, option);
}

void CheckSlope(double slope_pct) {
  if (!(std::fabs(slope_pct) < kMaxGoNoGoSlopePct)) {
    ThrowBadOption("slope_pct", FormatNumber(slope_pct), "a slope in (-1000, 1000) %");
  }
}

std::uint64_t CheckedCount(long long value, const char* name) {
  if (value < 0) {
    ThrowBadOption(name, std::to_string(value), "a non-negative integer below 10^19");
  }
  return static_cast<std::uint64_t>(value);
}

py::dict Drawbar(const Vehicle& vehicle, py::handle terrain, const TerrainDatabase& db,
                 const std::optional<std::vector<double>>& slips, double slope_pct,
                 const VehicleOptions& options) {
  CheckSlope(slope_pct);
  const std::vector<double> list =
      slips ? CheckedSlips(*slips, "slips") : MakeSlipRange(0.01, 1.0, 0.01, "slips");
  const TerrainParams params = TerrainArgument(terrain, db);
  std::vector<VehicleState> rows;
  {
    py::gil_scoped_release release;
    const VehicleModel model(vehicle.params, params, options);
    rows = ComputeDrawbarTable(model, list, std::atan(slope_pct / 100.0));
  }
  ArrayColumns out(DrawbarResultColumns(vehicle.params.axles.size()));
  for (const VehicleState& s : rows) out.Add(DrawbarFields(s));
  return out.ToDict();
}

py::dict Grade(const Vehicle& vehicle, py::handle terrain, const TerrainDatabase& db,
               const std::vector<double>& slip_limits, const VehicleOptions& options) {
  const std::vector<double> limits = CheckedSlips(slip_limits, "slip_limits");
  const TerrainParams params = TerrainArgument(terrain, db);
  ArrayColumns out(GradeResultColumns());
  {
    py::gil_scoped_release release;
    const VehicleModel model(vehicle.params, params, options);
    for (double limit : limits) out.Add(GradeFields(ComputeGradeability(model, limit)));
  }
  return out.ToDict();
}

py::dict Evaluate(const Vehicle& vehicle, py::handle points, const TerrainDatabase& db, int threads,
                  double slip_limit, const VehicleOptions& options) {
  CheckThreads(threads);
  const CsvTextSource source = ColumnsToCsv(points, "points");
  ArrayColumns out(BatchOutcomeColumns());
  {
    py::gil_scoped_release release;
    for (const BatchOutcome& outcome :
         EvaluatePoints(vehicle.params, options, source, threads, &db, slip_limit)) {
      out.Add(BatchOutcomeFields(outcome));
    }
  }
  return out.ToDict();
}

py::dict GoNoGo(const Vehicle& vehicle, py::handle units, const TerrainDatabase& db,
                double slip_limit, int threads, const VehicleOptions& options) {
  CheckThreads(threads);
  if (!(slip_limit > 0.0 && slip_limit <= 1.0)) {
    ThrowBadOption("slip_limit", FormatNumber(slip_limit), "a slip in (0, 1]");
  }
  const CsvTextSource source = ColumnsToCsv(units, "units");
  ArrayColumns out(GoNoGoResultColumns());
  {
    py::gil_scoped_release release;
    UnitsReader reader(source, db);
    RunGoNoGo(vehicle.params, options, &reader, slip_limit, threads,
              [&](const TerrainUnit& unit, const GoNoGoResult& result) {
                out.Add(GoNoGoFields(unit, result));
              });
  }
  return out.ToDict();
}

// The uq table, and with keep_samples the samples file's columns (a tuple).
py::object Uq(const Vehicle& vehicle, py::handle units, py::handle uncertainty, long long samples,
              long long seed, int threads, double slip_limit, const std::vector<double>& confidence,
              bool keep_samples, const TerrainDatabase& db, const VehicleOptions& options) {
  UqOptions uq;
  uq.samples = CheckedCount(samples, "samples");
  uq.seed = CheckedCount(seed, "seed");
  uq.threads = CheckThreads(threads);
  uq.slip_limit = slip_limit;
  uq.confidences = confidence;
  uq.keep_samples = keep_samples;
  Validate(uq);
  // A path: a problem file (FORMATS.md "Problem file"); else the columns of an uncertainty file.
  const std::vector<ParameterUncertainty> uncertainties =
      py::isinstance<py::str>(uncertainty)
          ? ReadProblemFile(uncertainty.cast<std::string>())
          : ReadUncertaintyText(ColumnsToCsv(uncertainty, "uncertainty"));
  const CsvTextSource source = ColumnsToCsv(units, "units");
  ArrayColumns out(UqResultColumns(uq));                         // as the CLI without --speed
  ArrayColumns sample_rows(UqSampleColumns(uncertainties, uq));  // as --samples-out
  {
    py::gil_scoped_release release;
    RunUq(vehicle.params, options, source, db, uncertainties, uq,
          [&](const std::vector<UqResult>& results) {
            for (const UqResult& r : results) {
              out.Add(UqResultFields(r, uq));
              for (std::size_t k = 0; k < r.sample_details.size(); ++k) {
                sample_rows.Add(UqSampleFields(r, k, uncertainties, uq));
              }
            }
          });
  }
  if (!keep_samples) return out.ToDict();
  return py::make_tuple(out.ToDict(), sample_rows.ToDict());
}

py::dict Doe(const std::string& design, std::optional<long long> n, py::handle ranges,
             long long seed, py::handle base_terrain, double slope_pct, const TerrainDatabase& db,
             const std::string& scramble, const std::string& lhs_criterion,
             long long lhs_candidates) {
  DesignOptions options;
  options.kind = ParseDesignKind(design, "design");
  options.scramble = ParseSobolScramble(scramble, "scramble");
  options.lhs_criterion = ParseLhsCriterion(lhs_criterion, "lhs_criterion");
  if (lhs_candidates < 1 || lhs_candidates > 1000000) {
    ThrowBadOption("lhs_candidates", std::to_string(lhs_candidates),
                   "a number of candidates in [1, 10^6]");
  }
  options.lhs_candidates = static_cast<std::uint32_t>(lhs_candidates);
  options.points = n ? CheckedCount(*n, "n") : 0;
  options.seed = CheckedCount(seed, "seed");
  if (n && options.points == 0) {
    ThrowBadOption("n", "0", "a number of points >= 1");
  }
  CheckSlope(slope_pct);
  std::optional<TerrainParams> base_values;
  if (!base_terrain.is_none()) base_values = TerrainArgument(base_terrain, db);
  // A path: a problem file, its relative forms about the base terrain; else a ranges table.
  const std::vector<ParameterRange> range_list =
      py::isinstance<py::str>(ranges)
          ? DesignRanges(ReadProblemFile(ranges.cast<std::string>()),
                         [&](const std::string& parameter) -> std::optional<double> {
                           if (parameter == kSlopeColumn) return slope_pct;
                           if (!base_values) return std::nullopt;
                           return GetTerrainField(*base_values, parameter);
                         })
          : ReadRangesText(ColumnsToCsv(ranges, "ranges"));
  const DoeBase base = base_values ? MakeDoeBase(*base_values, slope_pct) : EmptyDoeBase(slope_pct);
  const DoeBase resolved = ResolveDoeBase(base, range_list);
  ArrayColumns out(DoePointsResultColumns(resolved, range_list));
  {
    py::gil_scoped_release release;
    ForEachDoePoint(range_list, options, resolved,
                    [&](std::uint64_t point_id, const std::vector<std::optional<double>>& values,
                        double slope, const std::vector<double>& unit) {
                      std::vector<ResultField> fields =
                          PointsRowFields(point_id, values, slope, resolved.class_texts);
                      for (double u : unit) fields.push_back(NumberField(u));
                      out.Add(fields);
                    });
  }
  return out.ToDict();
}

py::dict Speed(const Vehicle& vehicle, py::handle units, const TerrainDatabase& db,
               const std::string& direction_text, double cutoff_kmh, double slip_limit, int threads,
               const VehicleOptions& options) {
  CheckThreads(threads);
  const TravelDirection direction = ParseTravelDirection(direction_text, "direction");
  CheckSpeedVehicle(vehicle.params, vehicle.path);
  SpeedOptions speed_options;
  speed_options.slip_limit = slip_limit;
  speed_options.cutoff_m_per_s = cutoff_kmh / 3.6;  // km/h -> m/s
  Validate(speed_options);
  const CsvTextSource source = ColumnsToCsv(units, "units");
  ArrayColumns out(SpeedResultColumns());
  {
    py::gil_scoped_release release;
    const SpeedVehicle speed_vehicle(vehicle.params);
    UnitsReader reader(source, db);
    RunSpeed(vehicle.params, speed_vehicle, options, &reader, direction, speed_options, threads,
             [&](const TerrainUnit& unit, const SpeedResult& result) {
               out.Add(SpeedFields(unit, direction, result));
             });
  }
  return out.ToDict();
}

}  // namespace

void BindFunctions(py::module_& m) {
  // `options`: the model switches, from _model_options (model_objects.cpp).
  m.def("_drawbar", &Drawbar, py::arg("vehicle"), py::arg("terrain"), py::arg("db"),
        py::arg("slips"), py::arg("slope_pct"), py::arg("options"));
  m.def("_grade", &Grade, py::arg("vehicle"), py::arg("terrain"), py::arg("db"),
        py::arg("slip_limits"), py::arg("options"));
  m.def("_evaluate", &Evaluate, py::arg("vehicle"), py::arg("points"), py::arg("db"),
        py::arg("threads"), py::arg("slip_limit"), py::arg("options"));
  m.def("_gonogo", &GoNoGo, py::arg("vehicle"), py::arg("units"), py::arg("db"),
        py::arg("slip_limit"), py::arg("threads"), py::arg("options"));
  m.def("_uq", &Uq, py::arg("vehicle"), py::arg("units"), py::arg("uncertainty"),
        py::arg("samples"), py::arg("seed"), py::arg("threads"), py::arg("slip_limit"),
        py::arg("confidence"), py::arg("keep_samples"), py::arg("db"), py::arg("options"));
  m.def("_speed", &Speed, py::arg("vehicle"), py::arg("units"), py::arg("db"), py::arg("direction"),
        py::arg("cutoff_kmh"), py::arg("slip_limit"), py::arg("threads"), py::arg("options"));
  m.def("_doe", &Doe, py::arg("design"), py::arg("n"), py::arg("ranges"), py::arg("seed"),
        py::arg("base_terrain"), py::arg("slope_pct"), py::arg("db"), py::arg("scramble"),
        py::arg("lhs_criterion"), py::arg("lhs_candidates"));
  m.def(
      "slip_range",
      [](double from, double to, double step) {
        return MakeSlipRange(from, to, step, "slip_range");
      },
      py::arg("start"), py::arg("stop"), py::arg("step"),
      "Slips start, start + step, ..., stop (stop included when on the grid), as the CLI's "
      "--slip-from/--slip-to/--slip-step.");
}

}  // namespace terramob::python
