#pragma once
/// Batch evaluation of a points file (SPEC P4): every point (terrain + slope)
/// through the vehicle model, one output row per input row with the input
/// fields echoed and the products of the point appended (docs/FORMATS.md,
/// "Points file (doe, batch)").
///
/// Per point, with the vehicle on the point's terrain (all solves from
/// SolveWithoutHitchLiftOff, as gradeability and Go/NoGo use them):
///   dp_coeff_20            DP/W on level ground at 20 % slip (V3)
///   dp_coeff_90            DP/W on level ground at 90 % slip
///   thrust_coeff_90        F/W there
///   resistance_coeff_90    R/W = (F - DP)/W there
///   rut_depth_90_m         [m] deepest sinkage under the last axle there
///   grade_rule_90_pct      [%] 100 dp_coeff_90 (SPEC P2a)
///   grade_equilibrium_pct  [%] ComputeGradeability at slip limit 0.9 (SPEC P2b)
///   go_rule                GO/NOGO, NWVPM rule at the point's slope (SPEC P3)
///   go_equilibrium         GO/NOGO, V3 on the slope (SPEC P3)
///   status                 "ok", or what went wrong (below)
/// A number whose state is not mobile (immobilised, axle lift-off, not
/// converged) is left empty and the status names it: a semicolon-separated
/// list of "PART:STATUS" for PART in slip20, slip90, grade, slope (the Go/NoGo
/// state on the slope), e.g. "slip90:immobilised-hub;grade:immobilised-hub".
/// A point whose terrain validates but that the model cannot use (e.g. no
/// K_cm: DOE points vary parameters, so this is a property of the point, not
/// of the file) gets "invalid-terrain: MESSAGE", every number empty and both
/// verdicts NOGO. The run always goes on.
///
/// Streaming and order: the input is read in chunks of rows handed to worker
/// std::threads; a bounded number of chunks is in flight, so memory does
/// not depend on the number of rows; a writer emits the chunks in input
/// order. Each point is solved on its own (no warm start from another
/// point), so the output does not depend on the thread count.
///
/// Resume: rows go to OUT.partial, whole chunks at a time, in input order,
/// flushed after each chunk; OUT.partial is renamed to OUT at the end. With
/// `resume`, an existing OUT.partial (left by a run killed at any moment, even
/// with SIGKILL) is truncated after its last complete line, its header is
/// checked against this run's, its rows are counted and as many input rows
/// are skipped; the rest is appended. The final OUT is then byte for byte
/// the file of an uninterrupted run. Without `resume` OUT.partial is
/// started anew.
///
/// Bad input: before anything is written, every input row is read and
/// validated (ParsePointRow), so a malformed row is an InputError naming
/// file, line, column and value and no output (not even OUT.partial) is
/// touched.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "terramob/points_reader.hpp"
#include "terramob/vehicle.hpp"
#include "terramob/vehicle_options.hpp"

namespace terramob {

/// [-] slips of the level-ground coefficients and the Go/NoGo slip limit.
inline constexpr double kBatchLowSlip = 0.2;
inline constexpr double kBatchHighSlip = 0.9;

/// The result columns appended to the echoed input columns.
const std::vector<std::string>& BatchResultColumns();

/// The products of one point; nullopt where the state is not mobile.
struct BatchOutcome {
  std::optional<double> dp_coeff_20;            ///< [-]
  std::optional<double> dp_coeff_90;            ///< [-]
  std::optional<double> thrust_coeff_90;        ///< [-]
  std::optional<double> resistance_coeff_90;    ///< [-]
  std::optional<double> rut_depth_90_m;         ///< [m]
  std::optional<double> grade_rule_90_pct;      ///< [%]
  std::optional<double> grade_equilibrium_pct;  ///< [%]
  bool go_rule = false;
  bool go_equilibrium = false;
  std::string status = "ok";  ///< see the header comment
};

/// Evaluates one point. Never throws for a physical outcome or a terrain the
/// model refuses (status "invalid-terrain: ..."). Thread-safe.
BatchOutcome EvaluateBatchPoint(const VehicleParams& vehicle, const VehicleOptions& options,
                                const TerrainParams& terrain, double slope_pct);

/// The output header line (with '\n'): the input columns, then BatchResultColumns().
std::string BatchHeaderLine(const std::vector<std::string>& input_columns);
/// One output line (with '\n'): the point's fields as read, then the outcome.
std::string FormatBatchRow(const Point& point, const BatchOutcome& outcome);

/// Progress of a run: rows written so far (resumed rows included) of the total.
using BatchProgress = std::function<void(std::uint64_t rows_done, std::uint64_t rows_total)>;

struct BatchOptions {
  int threads = 0;              ///< worker threads; <= 0: std::thread::hardware_concurrency()
  bool resume = false;          ///< continue OUT.partial (see the header comment)
  std::size_t chunk_rows = 64;  ///< rows per chunk handed to a worker, >= 1
  /// Chunks in flight per worker (read, being solved, or waiting to be written), >= 1.
  std::size_t chunks_per_thread = 4;
  BatchProgress progress;  ///< called by the writer after each chunk (may be empty)
};

struct BatchSummary {
  std::uint64_t rows = 0;          ///< data rows in the input
  std::uint64_t resumed_rows = 0;  ///< rows found in OUT.partial and kept
  std::uint64_t not_ok_rows = 0;   ///< rows computed in this run whose status is not "ok"
};

/// OUT.partial for `out_path`.
std::string BatchPartialPath(const std::string& out_path);

/// Runs the batch (see the header comment). Throws InputError for a bad
/// points file, bad options or an OUT.partial that does not belong to this
/// run (other header, more rows than the input), OutputError when the output
/// cannot be written.
BatchSummary RunBatch(const VehicleParams& vehicle, const VehicleOptions& model_options,
                      const std::string& points_path, const std::string& out_path,
                      const BatchOptions& options);

}  // namespace terramob
