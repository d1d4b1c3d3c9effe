#include "terramob/batch.hpp"

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>
#include <utility>

#include "terramob/atomic_output.hpp"
#include "terramob/error.hpp"
#include "terramob/go_nogo.hpp"
#include "terramob/gradeability.hpp"
#include "terramob/number_format.hpp"
#include "terramob/terrain_db_reader.hpp"
#include "terramob/vehicle_solver.hpp"

namespace terramob {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kScanBlockBytes = 1 << 16;  // OUT.partial is scanned in blocks of 64 KiB

void AppendNumber(std::string* row, const std::optional<double>& value) {
  *row += ',';
  if (value) *row += FormatNumber(*value);
}

void NoteProblem(std::string* status, const char* part, VehicleStatus problem) {
  *status += (status->empty() ? "" : ";") + std::string(part) + ":" + ToString(problem);
}

// The products of a model that could be built.
void EvaluateModel(const VehicleModel& model, double slope_pct, BatchOutcome* out) {
  std::string problems;
  const VehicleState low = SolveWithoutHitchLiftOff(model, kBatchLowSlip, 0.0);
  if (low.status == VehicleStatus::kOk) {
    out->dp_coeff_20 = low.DrawbarCoeff();
  } else {
    NoteProblem(&problems, "slip20", low.status);
  }
  const VehicleState high = SolveGoNoGoLevel(model, kBatchHighSlip);
  const bool high_ok = high.status == VehicleStatus::kOk;
  if (high_ok) {
    out->dp_coeff_90 = high.DrawbarCoeff();
    out->thrust_coeff_90 = high.ThrustCoeff();
    out->resistance_coeff_90 = high.ResistanceCoeff();
    out->rut_depth_90_m = high.rut_depth_m;
    out->grade_rule_90_pct = 100.0 * high.DrawbarCoeff();  // SPEC P2a
  } else {
    NoteProblem(&problems, "slip90", high.status);
  }
  // From the 90 % level state already solved: one solve fewer, the same result.
  const GradeabilityResult grade = ComputeGradeability(model, high);
  if (grade.status == VehicleStatus::kOk) {
    out->grade_equilibrium_pct = grade.grade_equilibrium_pct;
  } else {
    NoteProblem(&problems, "grade", grade.status);
  }
  const GoNoGoResult go = EvaluateGoNoGo(model, high, slope_pct);
  out->go_rule = go.go_rule;
  out->go_equilibrium = go.go_equilibrium;
  // GoNoGoResult::status is the level state's when that is not mobile (noted above).
  if (high_ok && go.status != VehicleStatus::kOk) NoteProblem(&problems, "slope", go.status);
  out->status = problems.empty() ? "ok" : problems;
}

// Every data row of the points file parsed and validated; the row count.
std::uint64_t ValidatePointsFile(const std::string& path) {
  PointsReader reader(path);
  PointLine line;
  std::uint64_t rows = 0;
  while (reader.Next(&line)) {
    ParsePointRow(reader.layout(), line.text, reader.path(), line.line);
    ++rows;
  }
  return rows;
}

// What a scan of OUT.partial found.
struct PartialScan {
  std::uint64_t complete_bytes = 0;  ///< length up to and including the last '\n'
  std::uint64_t lines = 0;           ///< complete lines
  std::string first_line;            ///< the first line (with its '\n' when complete)
};

PartialScan ScanPartial(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw OutputError("cannot read '" + path + "' to resume it");
  PartialScan scan;
  std::vector<char> block(kScanBlockBytes);
  std::uint64_t offset = 0;
  bool first_done = false;
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    for (std::size_t k = 0; k < got; ++k) {
      if (!first_done) scan.first_line += block[k];
      if (block[k] != '\n') continue;
      first_done = true;
      ++scan.lines;
      scan.complete_bytes = offset + k + 1;
    }
    offset += got;
  }
  if (in.bad()) throw OutputError("read error in '" + path + "' while resuming it");
  return scan;
}

void WriteFreshPartial(const std::string& path, const std::string& header) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << header;
  out.flush();
  if (!out) throw OutputError("cannot write '" + path + "'");
}

// Prepares OUT.partial; returns the rows already in it (kept).
std::uint64_t PreparePartial(const std::string& path, const std::string& header, bool resume,
                             std::uint64_t total_rows) {
  std::error_code ec;
  if (!resume || !fs::exists(path, ec)) {
    WriteFreshPartial(path, header);
    return 0;
  }
  const PartialScan scan = ScanPartial(path);
  if (scan.lines == 0) {  // killed while the header was written
    WriteFreshPartial(path, header);
    return 0;
  }
  if (scan.first_line != header) {
    throw InputError(path + ": its header differs from this run's (" + header.substr(0, 80) +
                     "...): expected the OUT.partial of the same points file; remove it or run "
                     "without --resume");
  }
  const std::uint64_t rows = scan.lines - 1;
  if (rows > total_rows) {
    throw InputError(path + ": " + std::to_string(rows) + " rows but the points file has " +
                     std::to_string(total_rows) +
                     ": expected the OUT.partial of the same points file; remove it or run "
                     "without --resume");
  }
  fs::resize_file(path, scan.complete_bytes, ec);  // drop a row cut short by the kill
  if (ec) throw OutputError("cannot truncate '" + path + "': " + ec.message());
  return rows;
}

struct Chunk {
  std::uint64_t index = 0;
  std::vector<PointLine> lines;
  std::string text;  ///< the output rows
  std::uint64_t not_ok = 0;
};

// Reader (the calling thread) -> workers -> writer, with a bounded number of
// chunks in flight and the writer emitting chunks in input order.
class Pipeline {
 public:
  Pipeline(const VehicleParams& vehicle, const VehicleOptions& model_options,
           const PointsLayout& layout, const std::string& points_path, const BatchOptions& options,
           std::ofstream* out, const std::string& out_name, std::uint64_t rows_done,
           std::uint64_t rows_total)
      : vehicle_(vehicle),
        model_options_(model_options),
        layout_(layout),
        points_path_(points_path),
        options_(options),
        out_(out),
        out_name_(out_name),
        rows_done_(rows_done),
        rows_total_(rows_total) {}

  /// Runs the pipeline over `reader`'s remaining rows; rethrows the first error.
  std::uint64_t Run(PointsReader* reader, std::size_t threads) {
    max_in_flight_ = std::max<std::size_t>(1, options_.chunks_per_thread) * threads;
    std::vector<std::thread> workers;
    for (std::size_t t = 0; t < threads; ++t) workers.emplace_back([this] { Work(); });
    std::thread writer([this] { Write(); });
    try {
      Read(reader);
    } catch (...) {
      Fail(std::current_exception());
    }
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      reading_done_ = true;
    }
    work_ready_.notify_all();
    chunk_done_.notify_all();
    for (std::thread& worker : workers) worker.join();
    writer.join();
    if (error_) std::rethrow_exception(error_);
    return not_ok_;
  }

 private:
  void Read(PointsReader* reader) {
    const std::size_t chunk_rows = std::max<std::size_t>(1, options_.chunk_rows);
    while (true) {
      Chunk chunk;
      PointLine line;
      while (chunk.lines.size() < chunk_rows && reader->Next(&line)) chunk.lines.push_back(line);
      if (chunk.lines.empty()) return;
      std::unique_lock<std::mutex> lock(mutex_);
      space_free_.wait(lock, [this] { return abort_ || chunks_read_ - written_ < max_in_flight_; });
      if (abort_) return;
      chunk.index = chunks_read_++;
      work_.push_back(std::move(chunk));
      lock.unlock();
      work_ready_.notify_one();
    }
  }

  void Work() {
    while (true) {
      Chunk chunk;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        work_ready_.wait(lock, [this] { return abort_ || !work_.empty() || reading_done_; });
        if (abort_ || work_.empty()) return;
        chunk = std::move(work_.front());
        work_.pop_front();
      }
      try {
        Evaluate(&chunk);
      } catch (...) {
        Fail(std::current_exception());
        return;
      }
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        finished_.emplace(chunk.index, std::move(chunk));
      }
      chunk_done_.notify_all();
    }
  }

  void Evaluate(Chunk* chunk) const {
    for (const PointLine& line : chunk->lines) {
      const Point point = ParsePointRow(layout_, line.text, points_path_, line.line);
      const BatchOutcome outcome =
          EvaluateBatchPoint(vehicle_, model_options_, point.terrain, point.slope_pct);
      chunk->not_ok += outcome.status != "ok";
      chunk->text += FormatBatchRow(point, outcome);
    }
    chunk->lines.clear();
    chunk->lines.shrink_to_fit();
  }

  void Write() {
    while (true) {
      Chunk chunk;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        chunk_done_.wait(lock, [this] {
          return abort_ || finished_.count(written_) || (reading_done_ && written_ == chunks_read_);
        });
        if (abort_ || !finished_.count(written_)) return;
        auto node = finished_.extract(written_);
        chunk = std::move(node.mapped());
      }
      // Rows of a chunk, counted from the text (lines were released by the worker).
      const auto rows =
          static_cast<std::uint64_t>(std::count(chunk.text.begin(), chunk.text.end(), '\n'));
      out_->write(chunk.text.data(), static_cast<std::streamsize>(chunk.text.size()));
      out_->flush();  // whole rows reach the file in order: what --resume relies on
      if (!*out_) {
        Fail(std::make_exception_ptr(OutputError("error while writing '" + out_name_ + "'")));
        return;
      }
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        ++written_;
        rows_done_ += rows;
        not_ok_ += chunk.not_ok;
      }
      space_free_.notify_one();
      if (options_.progress) options_.progress(rows_done_, rows_total_);
    }
  }

  void Fail(std::exception_ptr error) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::move(error);
      abort_ = true;
    }
    work_ready_.notify_all();
    chunk_done_.notify_all();
    space_free_.notify_all();
  }

  const VehicleParams& vehicle_;
  const VehicleOptions& model_options_;
  const PointsLayout& layout_;
  const std::string& points_path_;
  const BatchOptions& options_;
  std::ofstream* out_;
  const std::string& out_name_;

  std::mutex mutex_;
  std::condition_variable work_ready_;  ///< workers: a chunk to solve, or the end
  std::condition_variable chunk_done_;  ///< writer: a chunk solved, or the end
  std::condition_variable space_free_;  ///< reader: a chunk written
  std::deque<Chunk> work_;
  std::map<std::uint64_t, Chunk> finished_;  ///< solved chunks waiting for their turn
  std::uint64_t chunks_read_ = 0;
  std::uint64_t written_ = 0;  ///< chunks written = index of the next one to write
  std::size_t max_in_flight_ = 1;
  bool reading_done_ = false;
  bool abort_ = false;
  std::exception_ptr error_;
  std::uint64_t rows_done_;
  const std::uint64_t rows_total_;
  std::uint64_t not_ok_ = 0;
};

std::size_t ThreadCount(int threads) {
  if (threads > 0) return static_cast<std::size_t>(threads);
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace

const std::vector<std::string>& BatchResultColumns() {
  static const std::vector<std::string> columns = {"dp_coeff_20",           "dp_coeff_90",
                                                   "thrust_coeff_90",       "resistance_coeff_90",
                                                   "rut_depth_90_m",        "grade_rule_90_pct",
                                                   "grade_equilibrium_pct", "go_rule",
                                                   "go_equilibrium",        "status"};
  return columns;
}

BatchOutcome EvaluateBatchPoint(const VehicleParams& vehicle, const VehicleOptions& options,
                                const TerrainParams& terrain, double slope_pct) {
  BatchOutcome out;
  try {
    const VehicleModel model(vehicle, terrain, options);
    EvaluateModel(model, slope_pct, &out);
  } catch (const InputError& e) {
    out = BatchOutcome{};
    out.status = std::string("invalid-terrain: ") + e.what();
  }
  return out;
}

std::string BatchHeaderLine(const std::vector<std::string>& input_columns) {
  std::string line;
  for (const std::string& column : input_columns) line += QuoteCsvField(column) + ",";
  for (const std::string& column : BatchResultColumns()) line += column + ",";
  line.back() = '\n';
  return line;
}

std::string FormatBatchRow(const Point& point, const BatchOutcome& outcome) {
  std::string row;
  for (std::size_t k = 0; k < point.fields.size(); ++k) {
    if (k) row += ',';
    row += QuoteCsvField(point.fields[k]);
  }
  AppendNumber(&row, outcome.dp_coeff_20);
  AppendNumber(&row, outcome.dp_coeff_90);
  AppendNumber(&row, outcome.thrust_coeff_90);
  AppendNumber(&row, outcome.resistance_coeff_90);
  AppendNumber(&row, outcome.rut_depth_90_m);
  AppendNumber(&row, outcome.grade_rule_90_pct);
  AppendNumber(&row, outcome.grade_equilibrium_pct);
  row += outcome.go_rule ? ",GO" : ",NOGO";
  row += outcome.go_equilibrium ? ",GO," : ",NOGO,";
  row += QuoteCsvField(outcome.status);
  row += '\n';
  return row;
}

std::string BatchPartialPath(const std::string& out_path) { return out_path + ".partial"; }

BatchSummary RunBatch(const VehicleParams& vehicle, const VehicleOptions& model_options,
                      const std::string& points_path, const std::string& out_path,
                      const BatchOptions& options) {
  if (out_path.empty() || out_path == "-") {
    ThrowInputError("", 0, "--out", out_path,
                    "an output file (batch writes OUT.partial, then OUT)");
  }
  BatchSummary summary;
  summary.rows = ValidatePointsFile(points_path);
  PointsReader reader(points_path);
  const std::string partial = BatchPartialPath(out_path);
  const std::string header = BatchHeaderLine(reader.layout().columns());
  summary.resumed_rows = PreparePartial(partial, header, options.resume, summary.rows);
  PointLine skipped;
  for (std::uint64_t k = 0; k < summary.resumed_rows; ++k) reader.Next(&skipped);

  std::ofstream out(partial, std::ios::binary | std::ios::app);
  if (!out) throw OutputError("cannot open '" + partial + "' for appending");
  if (options.progress) options.progress(summary.resumed_rows, summary.rows);
  Pipeline pipeline(vehicle, model_options, reader.layout(), points_path, options, &out, partial,
                    summary.resumed_rows, summary.rows);
  summary.not_ok_rows = pipeline.Run(&reader, ThreadCount(options.threads));
  out.close();
  if (!out) throw OutputError("error while closing '" + partial + "'");
  if (std::rename(partial.c_str(), out_path.c_str()) != 0) {
    throw OutputError("cannot rename '" + partial + "' to '" + out_path + "'");
  }
  return summary;
}

}  // namespace terramob
