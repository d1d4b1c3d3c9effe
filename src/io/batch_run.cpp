#include "terramob/io/batch_run.hpp"

#include <algorithm>
#include <exception>
#include <memory>
#include <optional>
#include <vector>

#include "io/batch_blocks.hpp"
#include "io/block_bytes.hpp"
#include "io/input_file.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/batch_writer.hpp"
#include "terramob/numerics/parallel_for.hpp"
#include "terramob/studies/batch.hpp"

namespace terramob {
namespace {

// Rows read and checked together by the validation pass: enough to keep
// the threads busy, few enough to hold (a few MB of text).
constexpr std::size_t kValidationWave = 8192;
constexpr std::size_t kValidationBlock = 256;

// ParsePointRow of the first `count` of `lines` on `threads` threads;
// rethrows the error of the first bad row in file order, whatever the
// threads' timing.
void ValidateWave(const PointsReader& reader, const std::vector<PointLine>& lines,
                  std::size_t count, int threads, const TerrainDatabase* database) {
  std::vector<std::exception_ptr> first_error((count + kValidationBlock - 1) / kValidationBlock);
  ParallelForBlocks(count, kValidationBlock, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      try {
        ParsePointRow(reader.layout(), lines[k].text, reader.path(), lines[k].line, database);
      } catch (...) {
        first_error[begin / kValidationBlock] = std::current_exception();
        return;  // the block's later rows come after this one in the file
      }
    }
  });
  for (const std::exception_ptr& error : first_error) {
    if (error) std::rethrow_exception(error);
  }
}

// Every data row of the points file parsed and validated, in waves of rows
// checked on `threads` threads; the row count. A bad row is reported as a
// serial pass would: the first in file order (a line the reader refuses
// counts at its place).
std::uint64_t ValidatePoints(PointsReader* reader, const TerrainDatabase* database, int threads) {
  std::vector<PointLine> lines(kValidationWave);
  std::uint64_t rows = 0;
  for (;;) {
    std::size_t n = 0;
    std::exception_ptr read_error;
    try {
      while (n < lines.size() && reader->Next(&lines[n])) ++n;
    } catch (...) {
      read_error = std::current_exception();
    }
    ValidateWave(*reader, lines, n, threads, database);
    if (read_error) std::rethrow_exception(read_error);
    rows += n;
    if (n < lines.size()) return rows;
  }
}

// Parses and evaluates `lines` (rows of the points file `path` of columns
// `layout`) on `threads` threads, in blocks of at most `block` rows that
// taper at the end (ParallelForTapered: a row depends on itself alone);
// hands each to sink(k, point, outcome). `speed` (may be null) adds the
// speed columns.
template <typename Sink>
void EvaluateLines(const VehicleParams& vehicle, const VehicleOptions& model_options,
                   const SpeedVehicle* speed, double slip_limit, const PointsLayout& layout,
                   const std::string& path, const std::vector<PointLine>& lines, std::size_t block,
                   int threads, const TerrainDatabase* database, const Sink& sink) {
  ParallelForTapered(lines.size(), block, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const Point point = ParsePointRow(layout, lines[k].text, path, lines[k].line, database);
      sink(k, point,
           EvaluateBatchPoint(vehicle, model_options, point.terrain, point.slope_pct, speed,
                              slip_limit));
    }
  });
}

// The output rows of `lines`, in input order; counts the rows not "ok".
std::string FormatLines(const VehicleParams& vehicle, const VehicleOptions& model_options,
                        const SpeedVehicle* speed, double slip_limit, const PointsLayout& layout,
                        const std::string& path, const std::vector<PointLine>& lines,
                        std::size_t block, int threads, const TerrainDatabase* database,
                        std::uint64_t* not_ok) {
  std::vector<std::string> rows(lines.size());
  std::vector<char> ok(lines.size(), 1);
  EvaluateLines(vehicle, model_options, speed, slip_limit, layout, path, lines, block, threads,
                database, [&](std::size_t k, const Point& point, const BatchOutcome& outcome) {
                  ok[k] = outcome.status.ok();
                  rows[k] = FormatBatchRow(point, outcome);
                });
  std::string text;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    text += rows[k];
    *not_ok += ok[k] == 0;
  }
  return text;
}

// The speed columns need the powertrain; none without one.
std::optional<SpeedVehicle> MakeSpeedVehicle(const VehicleParams& vehicle) {
  return vehicle.powertrain ? std::optional<SpeedVehicle>(vehicle) : std::nullopt;
}

}  // namespace

std::string BatchPartialPath(const std::string& out_path) { return PartialPath(out_path); }

BatchFeed::BatchFeed(const std::string& points_path, const std::string& out_path,
                     const BatchOptions& options)
    : options_(options) {
  CheckBatchSlipLimit(options.slip_limit);
  if (out_path.empty()) {
    ThrowBadOption("--out", out_path,
                   "an output file (batch writes OUT.partial, then OUT) or - for standard output");
  }
  options_.chunk_rows = std::max<std::size_t>(1, options.chunk_rows);
  options_.chunks_per_thread = std::max<std::size_t>(1, options.chunks_per_thread);
  wave_rows_ = options_.chunk_rows * options_.chunks_per_thread * ResolveThreads(options.threads);
  // "-": standard input, read once and kept, since the rows are read twice.
  const std::optional<CsvTextSource> stdin_points =
      points_path == "-" ? std::optional<CsvTextSource>({"stdin", ReadStandardInput()})
                         : std::nullopt;
  const auto open_points = [&] {
    return stdin_points ? std::make_unique<PointsReader>(*stdin_points)
                        : std::make_unique<PointsReader>(points_path);
  };
  summary_.rows = ValidatePoints(open_points().get(), options.database, options.threads);
  reader_ = open_points();
  out_ = std::make_unique<ResumableOutput>(
      out_path, BatchHeaderLine(reader_->layout().columns(), options.column_naming), options.resume,
      summary_.rows);
  partial_path_ = out_->partial_path();
  summary_.resumed_rows = out_->kept_rows();
  PointLine line;
  for (std::uint64_t k = 0; k < summary_.resumed_rows; ++k) reader_->Next(&line);
  rows_done_ = summary_.resumed_rows;
  if (options_.progress) options_.progress(rows_done_, summary_.rows);
}

std::string BatchFeed::Context() const {
  ByteWriter context;
  context.PutString(reader_->path());
  context.PutU64(reader_->layout().columns().size());
  for (const std::string& column : reader_->layout().columns()) context.PutString(column);
  return context.Take();
}

bool BatchFeed::Next(std::string* block) {
  std::vector<PointLine> lines;
  PointLine line;
  while (lines.size() < wave_rows_ && reader_->Next(&line)) lines.push_back(line);
  if (lines.empty()) return false;
  ByteWriter bytes;
  bytes.PutU64(lines.size());
  for (const PointLine& l : lines) {
    bytes.PutU64(static_cast<std::uint64_t>(l.line));
    bytes.PutString(l.text);
  }
  *block = bytes.Take();
  return true;
}

void BatchFeed::Write(const std::string& result) {
  ByteReader bytes(result);
  const std::uint64_t rows = bytes.U64();
  summary_.not_ok_rows += bytes.U64();
  out_->Append(bytes.String());
  rows_done_ += rows;
  if (options_.progress) options_.progress(rows_done_, summary_.rows);
}

void BatchFeed::Commit() { out_->Commit(); }

BlockEvaluator MakeBatchEvaluator(const VehicleParams& vehicle, const VehicleOptions& model_options,
                                  const std::string& context, const BatchOptions& options) {
  ByteReader bytes(context);
  const std::string path = bytes.String();
  std::vector<std::string> columns(static_cast<std::size_t>(bytes.U64()));
  for (std::string& column : columns) column = bytes.String();
  const PointsLayout layout(columns, path, 1);
  const std::size_t chunk_rows = std::max<std::size_t>(1, options.chunk_rows);
  const int threads = options.threads;
  const TerrainDatabase* database = options.database;
  const double slip_limit = options.slip_limit;
  CheckBatchSlipLimit(slip_limit);
  const std::shared_ptr<const SpeedVehicle> speed =
      vehicle.powertrain ? std::make_shared<const SpeedVehicle>(vehicle) : nullptr;
  return [vehicle, model_options, speed, slip_limit, layout, path, chunk_rows, threads,
          database](const std::string& block) {
    ByteReader in(block);
    std::vector<PointLine> lines(static_cast<std::size_t>(in.U64()));
    for (PointLine& line : lines) {
      line.line = static_cast<long>(in.U64());
      line.text = in.String();
    }
    std::uint64_t not_ok = 0;
    const std::string rows = FormatLines(vehicle, model_options, speed.get(), slip_limit, layout,
                                         path, lines, chunk_rows, threads, database, &not_ok);
    ByteWriter result;
    result.PutU64(lines.size());
    result.PutU64(not_ok);
    result.PutString(rows);
    return result.Take();
  };
}

BatchSummary RunBatch(const VehicleParams& vehicle, const VehicleOptions& model_options,
                      const std::string& points_path, const std::string& out_path,
                      const BatchOptions& options) {
  BatchFeed feed(points_path, out_path, options);
  RunBlocksHere(&feed, MakeBatchEvaluator(vehicle, model_options, feed.Context(), options));
  return feed.summary();
}

std::vector<BatchOutcome> EvaluatePoints(const VehicleParams& vehicle,
                                         const VehicleOptions& model_options,
                                         const CsvTextSource& points, int threads,
                                         const TerrainDatabase* database, double slip_limit) {
  CheckBatchSlipLimit(slip_limit);
  PointsReader reader(points);
  std::vector<PointLine> lines;
  for (PointLine line; reader.Next(&line);) {
    ParsePointRow(reader.layout(), line.text, reader.path(), line.line, database);
    lines.push_back(line);
  }
  const std::optional<SpeedVehicle> speed = MakeSpeedVehicle(vehicle);
  std::vector<BatchOutcome> outcomes(lines.size());
  EvaluateLines(
      vehicle, model_options, speed ? &*speed : nullptr, slip_limit, reader.layout(), reader.path(),
      lines, BatchOptions{}.chunk_rows, threads, database,
      [&](std::size_t k, const Point&, BatchOutcome outcome) { outcomes[k] = std::move(outcome); });
  return outcomes;
}

}  // namespace terramob
