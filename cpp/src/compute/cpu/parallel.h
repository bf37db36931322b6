// parallel_for over [0, n) on the process's thread pool (thread_pool.h), in chunks
// of `grain` indices: below a couple of chunks the loop runs on the caller alone.
#pragma once

#include "compute/cpu/thread_pool.h"

namespace clearance::compute {

template <class F>
void parallel_for(int n, F&& f, int grain = 1024) {
  if (n <= grain) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
  run_chunks(n, grain, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) f(i);
  });
}

}  // namespace clearance::compute
