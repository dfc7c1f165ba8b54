#pragma once
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace dacrt {

template <class Body>
void for_blocks(size_t n, int threads, const Body& body) {
  constexpr size_t kBlock = 65536;
  if (threads <= 1 || n <= kBlock) {
    body(size_t(0), n);
    return;
  }
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, kBlock),
                      [&](const tbb::blocked_range<size_t>& r) { body(r.begin(), r.end()); });
  });
}

}  // namespace dacrt
