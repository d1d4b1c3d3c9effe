#include "terramob/numerics/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace terramob {

std::size_t ResolveThreads(int threads) {
  if (threads > 0) return static_cast<std::size_t>(threads);
  return std::max(1u, std::thread::hardware_concurrency());
}

namespace {

using Body = std::function<void(std::size_t begin, std::size_t end)>;

// body over the ranges take(&begin, &end) hands out (false when none is
// left) on `workers` threads, the calling thread among them. After a body
// throws no range starts, the running ones finish, and the first
// exception is rethrown here.
template <typename Take>
void RunOnWorkers(std::size_t workers, const Take& take, const Body& body) {
  std::atomic<bool> stopped{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&]() {
    try {
      std::size_t begin = 0, end = 0;
      while (!stopped.load() && take(&begin, &end)) body(begin, end);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      stopped.store(true);
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
}

// Blocks of `block` (>= 1) indices that cover `count`, the last maybe shorter.
std::size_t BlockCount(std::size_t count, std::size_t block) {
  return count / block + (count % block != 0);
}

// The workers for `count` indices in blocks of at most `block` (>= 1).
std::size_t WorkersFor(std::size_t count, std::size_t block, int threads, const char* caller) {
  if (block == 0) throw std::invalid_argument(std::string(caller) + ": block must be >= 1");
  return std::min(ResolveThreads(threads), BlockCount(count, block));
}

void RunSerially(std::size_t count, std::size_t block, const Body& body) {
  for (std::size_t begin = 0; begin < count; begin += block) {
    body(begin, std::min(begin + block, count));
  }
}

}  // namespace

void ParallelForBlocks(std::size_t count, std::size_t block, int threads, const Body& body) {
  const std::size_t workers = WorkersFor(count, block, threads, "ParallelForBlocks");
  if (workers <= 1) return RunSerially(count, block, body);
  const std::size_t blocks = BlockCount(count, block);
  std::atomic<std::size_t> next{0};
  RunOnWorkers(
      workers,
      [&](std::size_t* begin, std::size_t* end) {
        const std::size_t b = next.fetch_add(1);
        if (b >= blocks) return false;
        *begin = b * block;
        *end = std::min((b + 1) * block, count);
        return true;
      },
      body);
}

std::size_t TaperedBlockSize(std::size_t count, std::size_t begin, std::size_t block,
                             std::size_t workers) {
  const std::size_t left = count - begin;
  return std::min(std::clamp<std::size_t>(left / (2 * workers), 1, block), left);
}

void ParallelForTapered(std::size_t count, std::size_t block, int threads, const Body& body) {
  const std::size_t workers = WorkersFor(count, block, threads, "ParallelForTapered");
  if (workers <= 1) return RunSerially(count, block, body);
  std::atomic<std::size_t> next{0};
  RunOnWorkers(
      workers,
      [&](std::size_t* begin, std::size_t* end) {
        std::size_t first = next.load();
        std::size_t size = 0;
        do {
          if (first >= count) return false;
          size = TaperedBlockSize(count, first, block, workers);
        } while (!next.compare_exchange_weak(first, first + size));
        *begin = first;
        *end = first + size;
        return true;
      },
      body);
}

}  // namespace terramob
