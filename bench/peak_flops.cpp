// This machine's single-precision arithmetic peak, measured: independent FMA
// chains wide enough to fill the vector units, on every hardware thread.
#include <chrono>
#include <thread>
#include <vector>

namespace clearance::bench {

namespace {
constexpr int kLanes = 16 * 8;  // 8 independent chains of 16 floats (one AVX-512 register each)

float fma_loop(long iterations) {
  float acc[kLanes], mul[kLanes], add[kLanes];
  for (int i = 0; i < kLanes; ++i) { acc[i] = 1.0f + i * 1e-3f; mul[i] = 0.999999f; add[i] = 1e-7f; }
  for (long it = 0; it < iterations; ++it)
#pragma GCC unroll 8
    for (int i = 0; i < kLanes; ++i) acc[i] = acc[i] * mul[i] + add[i];
  float s = 0;
  for (int i = 0; i < kLanes; ++i) s += acc[i];
  return s;
}
}  // namespace

// Floating-point operations per second (an FMA counts 2), all threads together.
double measure_peak_flops() {
  const int threads = std::max(1u, std::thread::hardware_concurrency());
  const long iterations = 4'000'000;
  std::vector<std::thread> pool;
  std::vector<float> sink(threads);
  const auto t0 = std::chrono::steady_clock::now();
  for (int t = 0; t < threads; ++t) pool.emplace_back([&, t] { sink[t] = fma_loop(iterations); });
  for (auto& th : pool) th.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  volatile float keep = sink[0];
  (void)keep;
  return 2.0 * kLanes * double(iterations) * threads / s;
}

}  // namespace clearance::bench
