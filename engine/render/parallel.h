#pragma once
// Deterministic data parallelism for the shading passes: loops over fixed-size blocks (so per-block partial
// results never depend on the thread count) and a stable compaction (the kept elements keep their order).
// With one thread everything runs on the calling thread, without TBB. Every block first polls the render's
// cancel flag, so a cancelled render leaves any loop within one block.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "render/cancellation.h"

namespace dacrt {

class ParallelRunner {
 public:
  /// Elements per block: large enough to amortise scheduling, small enough to balance 16M-path waves.
  static constexpr size_t kBlock = 4096;

  /// `cancel`: the render's cancel flag (nullptr: none), polled before every block.
  explicit ParallelRunner(int threads, const std::atomic<bool>* cancel = nullptr)
      : threads_(threads < 1 ? 1 : threads), cancel_(cancel), arena_(threads_) {}

  int threads() const { return threads_; }

  /// body(begin, end) over [0, n) in blocks of kBlock (the last may be shorter), in any order across threads.
  /// Throws RenderCancelled (from whichever thread sees it first; TBB carries it to the caller) once the
  /// cancel flag is raised; the blocks not yet started are then skipped.
  template <typename Body>
  void for_blocks(size_t n, const Body& body) {
    if (n == 0) return;
    if (threads_ == 1) {
      for (size_t b = 0; b < n; b += kBlock) {
        throw_if_cancelled(cancel_);
        body(b, b + kBlock < n ? b + kBlock : n);
      }
      return;
    }
    const size_t blocks = (n + kBlock - 1) / kBlock;
    arena_.execute([&] {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, blocks, 1), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t b = r.begin(); b != r.end(); ++b) {
          throw_if_cancelled(cancel_);
          const size_t begin = b * kBlock;
          body(begin, begin + kBlock < n ? begin + kBlock : n);
        }
      });
    });
  }

  /// Stable in-place compaction of [0, n): keeps the elements with keep[i] != 0 in their order, calling
  /// move(from, to) (to < from) to shift them; returns how many were kept. Every block compacts itself in
  /// parallel, then one pass moves each block's run behind the previous one: a move only ever overwrites
  /// elements already moved or dropped.
  template <typename Move>
  size_t compact_in_place(const std::vector<uint8_t>& keep, size_t n, const Move& move) {
    const size_t blocks = (n + kBlock - 1) / kBlock;
    std::vector<size_t> counts(blocks, 0);
    for_blocks(n, [&](size_t begin, size_t end) {
      size_t at = begin;
      for (size_t i = begin; i < end; ++i) {
        if (!keep[i]) continue;
        if (at != i) move(i, at);
        ++at;
      }
      counts[begin / kBlock] = at - begin;
    });
    size_t total = 0;
    for (size_t b = 0; b < blocks; ++b) {
      const size_t begin = b * kBlock;
      if (total != begin) {
        for (size_t k = 0; k < counts[b]; ++k) move(begin + k, total + k);
      }
      total += counts[b];
    }
    return total;
  }

  /// The indices i in [0, n) with keep[i] != 0, in increasing order, written to `out` (resized).
  void kept_indices(const std::vector<uint8_t>& keep, size_t n, std::vector<uint32_t>& out) {
    const size_t blocks = (n + kBlock - 1) / kBlock;
    std::vector<uint32_t> offsets(blocks + 1, 0);
    for_blocks(n, [&](size_t begin, size_t end) {
      uint32_t c = 0;
      for (size_t i = begin; i < end; ++i) c += keep[i] != 0;
      offsets[begin / kBlock + 1] = c;
    });
    for (size_t b = 0; b < blocks; ++b) offsets[b + 1] += offsets[b];
    out.resize(offsets[blocks]);
    for_blocks(n, [&](size_t begin, size_t end) {
      uint32_t at = offsets[begin / kBlock];
      for (size_t i = begin; i < end; ++i) {
        if (keep[i]) out[at++] = static_cast<uint32_t>(i);
      }
    });
  }

 private:
  int threads_;
  const std::atomic<bool>* cancel_;
  tbb::task_arena arena_;
};

}  // namespace dacrt
