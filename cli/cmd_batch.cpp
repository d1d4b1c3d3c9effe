// terramob batch: every point of a points file through the vehicle model
// (FORMATS.md P4), multithreaded, streaming, order-stable and resumable.

#include <unistd.h>

#include <boost/program_options.hpp>
#include <iostream>

#include "command.hpp"
#include "core/number_format.hpp"
#include "io/batch_blocks.hpp"
#include "model_options.hpp"
#include "progress_bar.hpp"
#include "study_run.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/batch_run.hpp"
#include "terramob/io/batch_writer.hpp"
#include "terramob/io/vehicle_reader.hpp"
#include "terramob/studies/batch.hpp"

namespace po = boost::program_options;

namespace terramob::cli {
namespace {

// --block-rows: a block of work holds N x 4 x threads rows in memory.
constexpr std::int64_t kMaxBlockRows = 65536;

// How the summary names the output.
std::string OutputName(const std::string& out_path) {
  return out_path == "-" ? std::string("standard output") : out_path;
}

int RunBatchCommand(int argc, char** argv) {
  std::string vehicle_path, points_path, out_path;
  BatchOptions batch;
  bool quiet = false;
  ModelOptionValues model;
  po::options_description options("terramob batch options");
  options.add_options()("help,h", "print this help")(
      "vehicle", po::value(&vehicle_path)->required()->value_name("FILE"), "vehicle file (.ini)")(
      "points", po::value(&points_path)->required()->value_name("FILE"),
      "points file: point_id, slope_pct and terrain columns (e.g. from terramob doe) or "
      "terrain_id; - reads standard input")(
      "out", po::value(&out_path)->required()->value_name("FILE"),
      "output CSV; rows go to FILE.partial, renamed to FILE at the end; - (standard output) or "
      "a path that is not a regular file (a FIFO, /dev/stdout) is streamed into, in order, "
      "without --resume")("threads", ThreadsOption(&batch.threads)->value_name("N"),
                          "worker threads in [0, 1024] (0: one per hardware thread)")(
      "resume", po::bool_switch(&batch.resume),
      "continue FILE.partial of an interrupted run (same points file and options)")(
      "block-rows",
      IntegerOption(&batch.chunk_rows, "--block-rows", "a row count", 1, kMaxBlockRows)
          ->value_name("N"),
      "rows in [1, 65536] a thread evaluates at a time (fewer at the end of a block of work, so "
      "that the threads finish together); a block of work (and under MPI a message) is "
      "N x 4 x threads rows; the output does not depend on it")(
      "slip-limit", SlipLimitOption(&batch.slip_limit, "--slip-limit")->value_name("S"),
      "Go/NoGo slip limit in (0, 1] of grade_equilibrium_pct, the verdicts, "
      "dp_coeff_slope_equilibrium, margin, reason and the speed (FORMATS.md P3: 0.9); the "
      "*_90 columns stay at 90 % slip")(
      "quiet,q", po::bool_switch(&quiet),
      "no summary and no progress bar on stderr (errors are still reported)");
  std::string column_names;
  AddColumnNamesOption(&options, &column_names);
  AddModelOptions(&options, &model, true);
  po::variables_map vm;
  if (!ParseCommandLine(argc, argv, options,
                        "usage: terramob batch --vehicle FILE --points FILE|- --out FILE|- "
                        "[--slip-limit 0.9] [--threads N] [--resume] [--block-rows N] "
                        "[--column-names literature|identifier] [--quiet]\n"
                        "       mpirun -n P terramob batch ... (the same options; "
                        "docs/SCALING.md)\n\n"
                        "Evaluates every point (terrain + slope): level-ground DP/W at 20 % and "
                        "90 % slip, gradeability (rule and equilibrium), Go/NoGo at the point's "
                        "slope at the slip limit, with gonogo's dp_coeff_slope_equilibrium, "
                        "margin and reason, and, for a vehicle with a [powertrain], the "
                        "speed-made-good uphill at that slope (speed_kmh, limited_by; empty "
                        "without one). Output in input order, byte for byte the same "
                        "whatever the threads, block size or MPI ranks; a summary on stderr at "
                        "the end, and a progress bar when stderr is a terminal (--quiet: "
                        "neither).",
                        &vm)) {
    return kExitOk;
  }
  batch.column_naming = ParseColumnNamesOption(column_names);
  const VehicleParams vehicle = ReadVehicleFile(ResolveVehicleFile(vehicle_path));
  const VehicleOptions vehicle_options = MakeVehicleOptions(model);
  ProgressBar bar;
  CheckBatchSlipLimit(batch.slip_limit);
  if (!quiet && ::isatty(STDERR_FILENO)) {
    batch.progress = [&bar](std::uint64_t done, std::uint64_t total) { bar.Update(done, total); };
  }
  const TerrainDatabase db = LoadTerrainDatabase(model);
  batch.database = &db;
  std::unique_ptr<BatchFeed> feed;  // rank 0's; kept for the summary after RunStudy
  StudyJob job;
  job.make_feed = [&](int) {
    feed = std::make_unique<BatchFeed>(points_path, out_path, batch);
    StudyFeed study;
    study.stop_notice =
        feed->partial_path().empty()
            ? "the stream " + OutputName(out_path) + " holds the rows done so far, in order"
            : out_path + " was not written; " + feed->partial_path() +
                  " keeps the rows done so far: run the same command with --resume to finish it";
    study.feed = BorrowFeed(feed.get());
    return study;
  };
  job.make_evaluator = [&](const std::string& context) {
    return MakeBatchEvaluator(vehicle, vehicle_options, context, batch);
  };
  const StudyRunInfo run = RunStudy("batch", job);
  if (!run.wrote_output) return run.exit_code;
  if (!quiet) {
    const BatchSummary& summary = feed->summary();
    std::cerr << "terramob batch: " << summary.rows << " rows in " << OutputName(out_path);
    if (summary.resumed_rows) std::cerr << " (" << summary.resumed_rows << " resumed)";
    std::cerr << ", " << summary.not_ok_rows << " computed rows with a status other than ok\n";
    PrintMpiSummary("batch", run);
  }
  return kExitOk;
}

}  // namespace
}  // namespace terramob::cli

TERRAMOB_REGISTER_COMMAND(
    "batch", "evaluate every point of a points file: DP/W, grades, Go/NoGo (FORMATS.md P4)",
    terramob::cli::RunBatchCommand);
