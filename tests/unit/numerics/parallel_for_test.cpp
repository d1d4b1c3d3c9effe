// The one parallel loop (numerics/parallel_for.hpp): every index once, in
// blocks of the asked size (or tapering at the end), on several threads at
// once, errors rethrown.

#include "terramob/numerics/parallel_for.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace terramob {
namespace {

TEST(ResolveThreads, PositiveAsGivenOtherwiseTheHardwares) {
  EXPECT_EQ(ResolveThreads(3), 3u);
  EXPECT_EQ(ResolveThreads(1), 1u);
  const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
  EXPECT_EQ(ResolveThreads(0), hardware);
  EXPECT_EQ(ResolveThreads(-2), hardware);
}

TEST(ParallelForBlocks, EveryIndexExactlyOnceInBlocksOfTheAskedSize) {
  for (std::size_t count : {0u, 1u, 7u, 64u, 1000u}) {
    for (std::size_t block : {1u, 3u, 64u, 5000u}) {
      for (int threads : {0, 1, 2, 5}) {
        std::vector<std::atomic<int>> hits(count);
        std::mutex mutex;
        std::vector<std::pair<std::size_t, std::size_t>> blocks;
        ParallelForBlocks(count, block, threads, [&](std::size_t begin, std::size_t end) {
          {
            const std::lock_guard<std::mutex> lock(mutex);
            blocks.emplace_back(begin, end);
          }
          for (std::size_t k = begin; k < end; ++k) ++hits[k];
        });
        for (std::size_t k = 0; k < count; ++k) {
          ASSERT_EQ(hits[k].load(), 1) << count << " " << block << " " << threads << " at " << k;
        }
        for (const auto& [begin, end] : blocks) {
          EXPECT_EQ(begin % block, 0u);
          EXPECT_EQ(end, std::min(begin + block, count));
        }
        EXPECT_EQ(blocks.size(), (count + block - 1) / block);
      }
    }
  }
}

TEST(ParallelForBlocks, RunsBlocksOnSeveralThreadsAtOnce) {
  // Four blocks that each wait until all four have started: only possible
  // when four threads run them at the same time (else the wait times out).
  std::atomic<int> started{0};
  std::atomic<bool> all_met{true};
  ParallelForBlocks(4, 1, 4, [&](std::size_t, std::size_t) {
    ++started;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (started.load() < 4) {
      if (std::chrono::steady_clock::now() > deadline) {
        all_met = false;
        return;
      }
      std::this_thread::yield();
    }
  });
  EXPECT_TRUE(all_met.load());
}

using ParallelLoop = void (*)(std::size_t, std::size_t, int,
                              const std::function<void(std::size_t, std::size_t)>&);

// The error of a body reaches the caller of `loop` (ParallelForBlocks or
// ParallelForTapered), and no block starts after it on one thread.
void ExpectRethrowsAndStops(ParallelLoop loop) {
  // On several threads: the first error reaches the caller (how many other
  // blocks ran before the others saw it depends on the scheduler).
  EXPECT_THROW(loop(10000, 4, 2,
                    [&](std::size_t begin, std::size_t end) {
                      if (begin <= 10 && 10 < end) throw std::runtime_error("index 10");
                    }),
               std::runtime_error);
  // On one thread the order is fixed: no block after the failing one runs.
  std::vector<std::size_t> ran;
  EXPECT_THROW(loop(5, 1, 1,
                    [&](std::size_t begin, std::size_t) {
                      ran.push_back(begin);
                      if (begin == 2) throw std::logic_error("serial");
                    }),
               std::logic_error);
  EXPECT_EQ(ran, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_THROW(loop(3, 0, 1, [](std::size_t, std::size_t) {}), std::invalid_argument);
}

TEST(ParallelForBlocks, RethrowsTheErrorOfABodyAndStopsHandingOutBlocks) {
  ExpectRethrowsAndStops(&ParallelForBlocks);
}

// The blocks ParallelForTapered ran, sorted by their first index.
std::vector<std::pair<std::size_t, std::size_t>> TaperedBlocks(
    std::size_t count, std::size_t block, int threads, std::vector<std::atomic<int>>* hits) {
  std::mutex mutex;
  std::vector<std::pair<std::size_t, std::size_t>> blocks;
  ParallelForTapered(count, block, threads, [&](std::size_t begin, std::size_t end) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      blocks.emplace_back(begin, end);
    }
    for (std::size_t k = begin; k < end; ++k) ++(*hits)[k];
  });
  std::sort(blocks.begin(), blocks.end());
  return blocks;
}

TEST(ParallelForTapered, EveryIndexOnceInBlocksThatShrinkToOneAtTheEnd) {
  for (std::size_t count : {0u, 1u, 7u, 64u, 512u, 1000u}) {
    for (std::size_t block : {1u, 3u, 64u, 5000u}) {
      for (int threads : {1, 2, 5}) {
        std::vector<std::atomic<int>> hits(count);
        const auto blocks = TaperedBlocks(count, block, threads, &hits);
        for (std::size_t k = 0; k < count; ++k) {
          ASSERT_EQ(hits[k].load(), 1) << count << " " << block << " " << threads << " at " << k;
        }
        const std::size_t workers =
            std::min<std::size_t>(static_cast<std::size_t>(threads), (count + block - 1) / block);
        std::size_t expected_begin = 0;
        for (const auto& [begin, end] : blocks) {
          ASSERT_EQ(begin, expected_begin);  // contiguous, in index order
          const std::size_t size = end - begin;
          EXPECT_GE(size, 1u);
          EXPECT_LE(size, block);
          if (workers > 1) {
            // The size is a function of where the block starts.
            EXPECT_EQ(size, TaperedBlockSize(count, begin, block, workers));
          } else {
            EXPECT_EQ(size, std::min(block, count - begin));  // one thread: plain blocks
          }
          expected_begin = end;
        }
        EXPECT_EQ(expected_begin, count);
        if (workers > 1) {
          EXPECT_EQ(blocks.back().second - blocks.back().first, 1u);
        }
      }
    }
  }
}

TEST(ParallelForTapered, FullBlocksWhileManyAreLeftThenHalfTheRemainderPerWorker) {
  // 512 rows in blocks of 64 on 2 workers (a batch wave): 64 while at least
  // 256 are left, then (left / 4), at least 1.
  EXPECT_EQ(TaperedBlockSize(512, 0, 64, 2), 64u);
  EXPECT_EQ(TaperedBlockSize(512, 256, 64, 2), 64u);
  EXPECT_EQ(TaperedBlockSize(512, 320, 64, 2), 48u);
  EXPECT_EQ(TaperedBlockSize(512, 508, 64, 2), 1u);
  EXPECT_EQ(TaperedBlockSize(512, 511, 64, 2), 1u);
  EXPECT_EQ(TaperedBlockSize(10, 9, 64, 8), 1u);
}

TEST(ParallelForTapered, RethrowsTheErrorOfABodyAndStopsHandingOutBlocks) {
  ExpectRethrowsAndStops(&ParallelForTapered);
}

TEST(ParallelFor, VisitsEachIndexOnce) {
  std::vector<std::atomic<int>> hits(257);
  ParallelFor(hits.size(), 3, [&](std::size_t k) { ++hits[k]; });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
}

}  // namespace
}  // namespace terramob
