// parallel_for over [0, n) in contiguous chunks, one per hardware thread.
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace clearance::compute {

template <class F>
void parallel_for(int n, F&& f) {
  constexpr int kMinPerThread = 2048;  // below this a thread costs more than it saves
  const int threads = std::max(1, std::min<int>(std::thread::hardware_concurrency(), n / kMinPerThread));
  if (threads <= 1) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
  std::vector<std::thread> pool;
  const int chunk = (n + threads - 1) / threads;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      const int end = std::min(n, (t + 1) * chunk);
      for (int i = t * chunk; i < end; ++i) f(i);
    });
  for (auto& th : pool) th.join();
}

}  // namespace clearance::compute
