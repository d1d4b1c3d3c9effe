#pragma once
/// The one parallel loop of the studies and products that evaluate many
/// independent cases (gonogo, uq, batch, speed, map): a parallel-for over
/// index blocks on std::threads (blocks of one size, or tapering at the end
/// for batch), with one thread-count rule for every `threads` option.

#include <cstddef>
#include <functional>

namespace terramob {

/// Worker threads for a `threads` option: the value itself when > 0, the
/// hardware's concurrency (at least 1) when <= 0 (every option's default, 0).
std::size_t ResolveThreads(int threads);

/// Runs body(begin, end) for the blocks [0, b), [b, 2b), ... of [0, count)
/// with b = `block` (>= 1; the last block may be shorter) on
/// min(ResolveThreads(threads), blocks) threads, the calling thread among
/// them. Blocks are handed out one at a time in index order (dynamic
/// scheduling: a slow block does not hold the others). Every block runs
/// exactly once unless a body throws: then no new block starts, the running
/// ones finish, and the first exception is rethrown in the caller.
void ParallelForBlocks(std::size_t count, std::size_t block, int threads,
                       const std::function<void(std::size_t begin, std::size_t end)>& body);

/// ParallelForBlocks with blocks that taper at the end, so that the
/// threads finish together: a block starting at `begin` has
/// TaperedBlockSize(count, begin, block, workers) indices, `block` while at
/// least 2 x block x workers indices are left, then half the remainder
/// shared among the workers (at least one), with workers =
/// min(ResolveThreads(threads), count / block rounded up). With blocks of
/// `block` alone, the last of a pass waits on average half a block for the
/// slowest; batch's waves of 512 rows in blocks of 64 on 2 threads kept
/// 1.94 of 2 CPUs busy, and tapering gained about 1 % (docs/PERFORMANCE.md,
/// "Blocks that taper"). Blocks
/// are handed out in index order; the partition depends on (count, block,
/// workers) alone, not on the threads' timing. Errors as ParallelForBlocks.
void ParallelForTapered(std::size_t count, std::size_t block, int threads,
                        const std::function<void(std::size_t begin, std::size_t end)>& body);

/// The size of ParallelForTapered's block starting at `begin` < `count`.
std::size_t TaperedBlockSize(std::size_t count, std::size_t begin, std::size_t block,
                             std::size_t workers);

/// ParallelForBlocks with blocks of one index: body(k) for k < count.
template <typename Body>
void ParallelFor(std::size_t count, int threads, const Body& body) {
  ParallelForBlocks(count, 1, threads, [&body](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) body(k);
  });
}

}  // namespace terramob
