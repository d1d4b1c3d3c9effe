#include "mpi/mpi_study.hpp"

#include <fcntl.h>
#include <mpi.h>
#include <signal.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <list>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "command.hpp"
#include "io/block_bytes.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/atomic_output.hpp"

namespace terramob::cli {
namespace {

constexpr int kTagBlock = 1;   // rank 0 -> worker: block id, block bytes
constexpr int kTagResult = 2;  // worker -> rank 0: block id, result bytes
constexpr int kTagFailed = 3;  // worker -> rank 0: block id, error message
constexpr int kTagStop = 4;    // rank 0 -> worker: the job's exit code
// Blocks a rank holds at once: one being evaluated, one waiting, so a rank
// never waits for rank 0 between two blocks.
constexpr int kBlocksInFlightPerRank = 2;
// Rank 0's sleep when a round found nothing to do: 100 us, doubled after
// each idle round up to 1 ms (a default block is tens of milliseconds of
// work, and every rank holds a second one), so that the polling costs rank
// 0's evaluator, on the same core, little.
constexpr auto kIdleSleepMin = std::chrono::microseconds(100);
constexpr auto kIdleSleepMax = std::chrono::microseconds(1000);

// ---- signals on rank 0 --------------------------------------------------

char g_stop_message[2048];
char g_remove_on_stop[4096];
char g_remove_dir_on_stop[4096];

// Removes the files of the directory `path`, then the directory, with
// system calls alone (async-signal-safe): getdents64 lists it, unlinkat
// removes each entry, passes repeat until one finds nothing to remove
// (a listing need not show what follows an entry removed during it).
void RemoveDirectoryOfFiles(const char* path) {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buffer[8192];
  for (int pass = 0; pass < 16; ++pass) {
    bool removed = false;
    ::lseek(fd, 0, SEEK_SET);
    while (true) {
      const long bytes = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
      if (bytes <= 0) break;
      // struct linux_dirent64: u64 d_ino, s64 d_off, u16 d_reclen, u8 d_type, char d_name[].
      constexpr long kReclenAt = 16, kNameAt = 19;
      for (long at = 0; at < bytes;) {
        unsigned short reclen = 0;
        std::memcpy(&reclen, buffer + at + kReclenAt, sizeof reclen);
        const char* name = buffer + at + kNameAt;
        const bool dot = name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'));
        if (!dot && ::unlinkat(fd, name, 0) == 0) removed = true;
        at += reclen;
      }
    }
    if (!removed) break;
  }
  ::close(fd);
  ::rmdir(path);
}

// The notice goes out first: the launcher forwards a rank's standard error
// only while it is still running, and it kills a rank that outlives its
// SIGTERM by a second (Open MPI's odls_base_sigkill_timeout), so a notice
// written after a long removal could be lost.
extern "C" void OnStopSignal(int signal_number) {
  const ssize_t ignored = ::write(STDERR_FILENO, g_stop_message, std::strlen(g_stop_message));
  (void)ignored;
  if (g_remove_on_stop[0]) ::unlink(g_remove_on_stop);
  RemoveTemporaryOutputs();  // every other uncommitted output (uq --samples-out)
  if (g_remove_dir_on_stop[0]) RemoveDirectoryOfFiles(g_remove_dir_on_stop);
  ::_exit(128 + signal_number);
}

void CopyTruncated(const std::string& text, char* buffer, std::size_t size) {
  const std::size_t length = std::min(text.size(), size - 1);
  std::memcpy(buffer, text.data(), length);
  buffer[length] = '\0';
}

void InstallStopHandlers(const std::string& command, const StudyFeed& study) {
  CopyTruncated("\nterramob " + command +
                    ": error: the MPI job was stopped by a signal before the end (a rank failed "
                    "or the job was cancelled): " +
                    study.stop_notice + "\n",
                g_stop_message, sizeof g_stop_message);
  CopyTruncated(study.remove_on_stop, g_remove_on_stop, sizeof g_remove_on_stop);
  CopyTruncated(study.remove_dir_on_stop, g_remove_dir_on_stop, sizeof g_remove_dir_on_stop);
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  for (int signal_number : {SIGTERM, SIGINT, SIGHUP}) sigaction(signal_number, &action, nullptr);
}

// Once the output is final (or an error is on its way), a signal no longer
// needs the notice.
void RestoreStopHandlers() {
  for (int signal_number : {SIGTERM, SIGINT, SIGHUP}) ::signal(signal_number, SIG_DFL);
}

// ---- messages ------------------------------------------------------------

class MpiSession {
 public:
  MpiSession() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

int MessageCount(const std::string& bytes) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
    throw std::runtime_error("a block of " + std::to_string(bytes.size()) +
                             " bytes exceeds one MPI message (2 GiB): use a smaller block");
  }
  return static_cast<int>(bytes.size());
}

// A message whose probe matched `status`.
std::string Receive(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string bytes(static_cast<std::size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

// Waits for `request` without holding a core: Open MPI's blocking calls
// poll without pause, which on the other ranks would take a core from rank
// 0 while it reads or writes alone (map's passes over the rasters). Tests,
// then sleeps as rank 0 does when idle (kIdleSleepMin doubling to
// kIdleSleepMax).
void WaitIdly(MPI_Request* request) {
  auto idle_sleep = kIdleSleepMin;
  int done = 0;
  MPI_Test(request, &done, MPI_STATUS_IGNORE);
  while (!done) {
    std::this_thread::sleep_for(idle_sleep);
    idle_sleep = std::min(2 * idle_sleep, kIdleSleepMax);
    MPI_Test(request, &done, MPI_STATUS_IGNORE);
  }
}

// MPI_Probe for a message from rank 0, the same way.
void ProbeIdly(MPI_Status* status) {
  auto idle_sleep = kIdleSleepMin;
  int found = 0;
  MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &found, status);
  while (!found) {
    std::this_thread::sleep_for(idle_sleep);
    idle_sleep = std::min(2 * idle_sleep, kIdleSleepMax);
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &found, status);
  }
}

// MPI_Bcast from rank 0, waited for idly (every rank calls it: a
// nonblocking collective matches only nonblocking ones).
void BroadcastIdly(void* data, int count, MPI_Datatype type) {
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Ibcast(data, count, type, 0, MPI_COMM_WORLD, &request);
  WaitIdly(&request);
}

void Broadcast(std::string* bytes) {
  std::uint64_t size = bytes->size();
  BroadcastIdly(&size, 1, MPI_UINT64_T);
  bytes->resize(static_cast<std::size_t>(size));
  BroadcastIdly(bytes->data(), MessageCount(*bytes), MPI_CHAR);
}

// An id and bytes as one message.
std::string WithId(std::uint64_t id, const std::string& bytes) {
  ByteWriter message;
  message.PutU64(id);
  return message.Take() + bytes;
}

std::uint64_t IdOf(const std::string& message) {
  ByteReader reader(message);
  return reader.U64();
}

std::string BodyOf(const std::string& message) { return message.substr(sizeof(std::uint64_t)); }

int ExitCodeOf(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError&) {
    return kExitBadInput;
  } catch (const OutputError&) {
    return kExitOutput;
  } catch (...) {
    return kExitInternal;
  }
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// ---- the other ranks -------------------------------------------------------

int ServeBlocks(const std::string& command, const StudyJob& job, int rank) {
  std::string context;
  int setup = 0;
  BroadcastIdly(&setup, 1, MPI_INT);
  if (setup != 0) return setup;  // rank 0 failed before the work began and says why
  Broadcast(&context);
  BlockEvaluator evaluate;
  std::string setup_error;
  try {
    evaluate = job.make_evaluator(context);
  } catch (const std::exception& e) {
    setup_error = e.what();
  }
  std::string sending;
  MPI_Request pending = MPI_REQUEST_NULL;
  while (true) {
    MPI_Status status;
    ProbeIdly(&status);
    const std::string message = Receive(status);
    if (status.MPI_TAG == kTagStop) {
      MPI_Wait(&pending, MPI_STATUS_IGNORE);
      int code = kExitInternal;
      std::memcpy(&code, message.data(), std::min(message.size(), sizeof code));
      return code;
    }
    const std::uint64_t id = IdOf(message);
    std::string reply;
    int tag = kTagResult;
    try {
      if (!setup_error.empty()) throw std::runtime_error(setup_error);
      reply = WithId(id, evaluate(BodyOf(message)));
    } catch (const std::exception& e) {
      tag = kTagFailed;
      reply = WithId(
          id, "terramob " + command + " on MPI rank " + std::to_string(rank) + ": " + e.what());
    }
    MPI_Wait(&pending, MPI_STATUS_IGNORE);
    sending = std::move(reply);
    MPI_Isend(sending.data(), MessageCount(sending), MPI_CHAR, 0, tag, MPI_COMM_WORLD, &pending);
  }
}

// ---- rank 0 ------------------------------------------------------------------

// Rank 0's own evaluator, on a thread of its own (which never calls MPI).
class LocalEvaluator {
 public:
  struct Done {
    std::uint64_t id = 0;
    std::string result;
    std::exception_ptr error;
  };

  explicit LocalEvaluator(BlockEvaluator evaluate)
      : evaluate_(std::move(evaluate)), thread_([this] { Loop(); }) {}
  ~LocalEvaluator() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  LocalEvaluator(const LocalEvaluator&) = delete;
  LocalEvaluator& operator=(const LocalEvaluator&) = delete;

  void Push(std::uint64_t id, std::string block) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      todo_.emplace_back(id, std::move(block));
    }
    wake_.notify_one();
  }
  bool Pop(Done* done) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (done_.empty()) return false;
    *done = std::move(done_.front());
    done_.pop_front();
    return true;
  }

 private:
  void Loop() {
    while (true) {
      std::pair<std::uint64_t, std::string> block;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stop_ || !todo_.empty(); });
        if (stop_) return;
        block = std::move(todo_.front());
        todo_.pop_front();
      }
      Done done;
      done.id = block.first;
      try {
        done.result = evaluate_(block.second);
      } catch (...) {
        done.error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex_);
      done_.push_back(std::move(done));
    }
  }

  BlockEvaluator evaluate_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::pair<std::uint64_t, std::string>> todo_;
  std::deque<Done> done_;
  bool stop_ = false;
  std::thread thread_;  // last: starts once the members above exist
};

class Master {
 public:
  Master(BlockFeed* feed, LocalEvaluator* local, int ranks)
      : feed_(feed), local_(local), in_flight_(static_cast<std::size_t>(ranks), 0) {}

  // Runs every block; returns the blocks evaluated. Throws the first error
  // (the feed's, or a rank's) once no rank holds a block any more.
  std::uint64_t Run() {
    auto idle_sleep = kIdleSleepMin;
    while (!Finished()) {
      bool busy = false;
      try {
        if (!error_) busy |= HandOut();
        busy |= Collect();
        TestSends();
        if (!error_) busy |= WriteInOrder();
      } catch (...) {
        if (!error_) error_ = std::current_exception();
        input_done_ = true;
      }
      if (busy) {
        idle_sleep = kIdleSleepMin;
      } else {
        std::this_thread::sleep_for(idle_sleep);
        idle_sleep = std::min(2 * idle_sleep, kIdleSleepMax);
      }
    }
    while (!sends_.empty()) TestSends();
    if (error_) std::rethrow_exception(error_);
    return next_id_;
  }

  // Tells the other ranks to exit with `code`.
  void StopWorkers(int code) {
    for (std::size_t rank = 1; rank < in_flight_.size(); ++rank) {
      MPI_Send(&code, 1, MPI_INT, static_cast<int>(rank), kTagStop, MPI_COMM_WORLD);
    }
  }

 private:
  struct Send {
    MPI_Request request = MPI_REQUEST_NULL;
    std::string bytes;
  };

  bool Finished() const {
    if (!input_done_) return false;
    for (int held : in_flight_) {
      if (held) return false;
    }
    return error_ || results_.empty();
  }

  // Gives every rank with room a block, the ranks in turn from a rotating start.
  bool HandOut() {
    bool busy = false;
    const std::size_t ranks = in_flight_.size();
    for (std::size_t turn = 0; turn < ranks && !input_done_; ++turn) {
      const std::size_t rank = (first_rank_ + turn) % ranks;
      while (in_flight_[rank] < kBlocksInFlightPerRank && !input_done_) {
        std::string block;
        if (!feed_->Next(&block)) {
          input_done_ = true;
          break;
        }
        const std::uint64_t id = next_id_++;
        if (rank == 0) {
          local_->Push(id, std::move(block));
        } else {
          sends_.emplace_back();
          Send& send = sends_.back();
          send.bytes = WithId(id, block);
          MPI_Isend(send.bytes.data(), MessageCount(send.bytes), MPI_CHAR, static_cast<int>(rank),
                    kTagBlock, MPI_COMM_WORLD, &send.request);
        }
        ++in_flight_[rank];
        busy = true;
      }
    }
    first_rank_ = (first_rank_ + 1) % ranks;
    return busy;
  }

  bool Collect() {
    bool busy = false;
    LocalEvaluator::Done done;
    while (local_->Pop(&done)) {
      --in_flight_[0];
      busy = true;
      if (done.error) {
        if (!error_) error_ = done.error;
        input_done_ = true;
      } else {
        results_.emplace(done.id, std::move(done.result));
      }
    }
    while (true) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) break;
      const std::string message = Receive(status);
      --in_flight_[static_cast<std::size_t>(status.MPI_SOURCE)];
      busy = true;
      if (status.MPI_TAG == kTagFailed) {
        if (!error_) error_ = std::make_exception_ptr(std::runtime_error(BodyOf(message)));
        input_done_ = true;
      } else {
        results_.emplace(IdOf(message), BodyOf(message));
      }
    }
    return busy;
  }

  void TestSends() {
    for (auto send = sends_.begin(); send != sends_.end();) {
      int flag = 0;
      MPI_Test(&send->request, &flag, MPI_STATUS_IGNORE);
      send = flag ? sends_.erase(send) : std::next(send);
    }
  }

  bool WriteInOrder() {
    bool busy = false;
    for (auto next = results_.find(next_write_); next != results_.end();
         next = results_.find(next_write_)) {
      feed_->Write(next->second);
      results_.erase(next);
      ++next_write_;
      busy = true;
    }
    return busy;
  }

  BlockFeed* feed_;
  LocalEvaluator* local_;
  std::vector<int> in_flight_;  ///< blocks each rank holds
  std::size_t first_rank_ = 0;
  std::uint64_t next_id_ = 0;
  std::uint64_t next_write_ = 0;
  bool input_done_ = false;
  std::map<std::uint64_t, std::string> results_;  ///< done, waiting for their turn
  std::list<Send> sends_;
  std::exception_ptr error_;
};

StudyRunInfo LeadBlocks(const std::string& command, const StudyJob& job, int ranks) {
  const double cpu_start = ThreadCpuSeconds();
  StudyFeed study;
  std::string context;
  BlockEvaluator evaluate;
  std::exception_ptr setup_error;
  try {
    study = job.make_feed(ranks);
    context = study.feed->Context();
    evaluate = job.make_evaluator(context);
  } catch (...) {
    setup_error = std::current_exception();
  }
  int setup = setup_error ? ExitCodeOf(setup_error) : 0;
  BroadcastIdly(&setup, 1, MPI_INT);
  if (setup_error) std::rethrow_exception(setup_error);
  Broadcast(&context);
  InstallStopHandlers(command, study);

  StudyRunInfo info;
  info.over_mpi = true;
  info.ranks = ranks;
  std::exception_ptr error;
  {
    LocalEvaluator local(std::move(evaluate));
    Master master(study.feed.get(), &local, ranks);
    try {
      info.blocks = master.Run();
      study.feed->Commit();
    } catch (...) {
      error = std::current_exception();
    }
    RestoreStopHandlers();
    master.StopWorkers(error ? ExitCodeOf(error) : kExitOk);
  }
  info.rank0_io_cpu_s = ThreadCpuSeconds() - cpu_start;
  if (error) std::rethrow_exception(error);
  return info;
}

}  // namespace

StudyRunInfo RunStudyOverMpi(const std::string& command, const StudyJob& job) {
  const MpiSession mpi;
  if (mpi.rank() != 0) {
    StudyRunInfo info;
    info.over_mpi = true;
    info.wrote_output = false;
    info.ranks = mpi.size();
    info.exit_code = ServeBlocks(command, job, mpi.rank());
    return info;
  }
  return LeadBlocks(command, job, mpi.size());
}

}  // namespace terramob::cli
