#pragma once
/// `batch` over a points file: streaming, multithreaded, order-stable and
/// resumable (studies/batch.hpp evaluates each point; this file reads the
/// points, hands them to ParallelForTapered in waves of chunk_rows x
/// chunks_per_thread x threads rows, and appends each wave's rows, in input
/// order, to a ResumableOutput).
///
/// Resume: rows go to OUT.partial, a wave at a time, in input order,
/// flushed after each wave; OUT.partial is renamed to OUT at the end. With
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
#include <string>
#include <vector>

#include "terramob/io/csv_text_source.hpp"
#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/model/terrain_columns.hpp"
#include "terramob/model/vehicle.hpp"
#include "terramob/model/vehicle_options.hpp"
#include "terramob/studies/batch.hpp"

namespace terramob {

/// Progress of a run: rows written so far (resumed rows included) of the total.
using BatchProgress = std::function<void(std::uint64_t rows_done, std::uint64_t rows_total)>;

struct BatchOptions {
  int threads = 0;      ///< worker threads; <= 0: std::thread::hardware_concurrency()
  bool resume = false;  ///< continue OUT.partial (see the header comment)
  /// Rows per chunk handed to a worker, >= 1 (at most; fewer at the end of
  /// a wave, where the chunks taper: ParallelForTapered).
  std::size_t chunk_rows = 64;
  /// Chunks in flight per worker (read, being solved, or waiting to be written), >= 1.
  std::size_t chunks_per_thread = 4;
  BatchProgress progress;  ///< called by the writer after each chunk (may be empty)
  /// Resolves a points file's terrain_id column; may be null for files without one.
  const TerrainDatabase* database = nullptr;
  /// [-] Go/NoGo slip limit of every point (EvaluateBatchPoint), in (0, 1].
  double slip_limit = kBatchHighSlip;
  /// Spelling of the header's terrain columns, whatever the points file used.
  ColumnNaming column_naming = ColumnNaming::kLiterature;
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

/// The outcomes of every point of a points CSV held in memory (messages name
/// points.name), as RunBatch computes them: every row read and validated
/// before any is evaluated, then blocks of BatchOptions::chunk_rows rows on
/// `threads` threads (<= 0: one per hardware thread), terrain_id resolved
/// in `database` (may be null for points without one), the Go/NoGo part at
/// `slip_limit`. In input order; they do not depend on `threads`. Throws
/// InputError for a bad row or a slip limit outside (0, 1].
std::vector<BatchOutcome> EvaluatePoints(const VehicleParams& vehicle,
                                         const VehicleOptions& model_options,
                                         const CsvTextSource& points, int threads,
                                         const TerrainDatabase* database = nullptr,
                                         double slip_limit = kBatchHighSlip);

}  // namespace terramob
