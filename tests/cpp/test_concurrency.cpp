// Queries from many threads at once on shared prepared bodies, as a batch of pairs
// runs them (clearance-check --jobs): each body placed once, then only read. Every
// answer equals the serial run's, bit for bit, on the CPU backend and on PoCL.
// The thread pool those queries share: every index once, loops inside loops, loops
// from several threads at once, and a chunk's exception back at its caller.
// tools/tsan.sh runs this file under ThreadSanitizer.
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>

#include "brep/model_from_shape.h"
#include "clearance/devices.h"
#include "clearance/distance.h"
#include "compute/cpu/thread_pool.h"
#include "compute_util.h"

namespace clearance::test {

namespace {

struct Answer {
  double lower, upper;
  Vec3 p1, p2;
  bool operator==(const Answer& o) const {
    return lower == o.lower && upper == o.upper && p1.x == o.p1.x && p1.y == o.p1.y && p1.z == o.p1.z &&
           p2.x == o.p2.x && p2.y == o.p2.y && p2.z == o.p2.z;
  }
};

void run_batch(const std::string& device) {
  const TopoDS_Shape plate = BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 20, 20, 4).Shape(),
                                             BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(10, 10, -1), gp_Dir(0, 0, 1)), 3, 6).Shape()).Shape();
  std::vector<std::shared_ptr<Body>> bodies = {
      prepare_on(brep::model_from_shape(plate), device),
      prepare_on(brep::model_from_shape(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(10, 10, -2), gp_Dir(0, 0, 1)), 2.6, 8).Shape()), device),
      prepare_on(brep::model_from_shape(BRepPrimAPI_MakeSphere(gp_Pnt(25, 10, 2), 3).Shape()), device),
      prepare_on(brep::model_from_shape(BRepPrimAPI_MakeBox(gp_Pnt(0, 21, 0), 5, 5, 5).Shape()), device)};
  // Each body at its own placement, set once before the batch.
  set_placement(*bodies[3], {1, 0, 0, 0, 1, 0, 0, 0, 1, 0.5, 0.25, 0});
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) pairs.push_back({i, j});
  auto ask = [&](size_t k) {
    const DistanceResult r = distance(*bodies[pairs[k].first], *bodies[pairs[k].second]);
    return Answer{r.lower, r.upper, r.w1.point, r.w2.point};
  };
  std::vector<Answer> serial;
  for (size_t k = 0; k < pairs.size(); ++k) serial.push_back(ask(k));
  // Every pair three times over, on 6 threads taking the next query as they go.
  const size_t total = 3 * pairs.size();
  std::vector<Answer> together(total);
  std::atomic<size_t> next{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 6; ++t)
    threads.emplace_back([&] {
      for (size_t k; (k = next++) < total;) together[k] = ask(k % pairs.size());
    });
  for (auto& th : threads) th.join();
  for (size_t k = 0; k < total; ++k)
    EXPECT_TRUE(together[k] == serial[k % pairs.size()]) << device << " pair " << k % pairs.size();
  // The placement a body has, set again: nothing changes, nothing is refitted.
  const compute::Box* boxes = bodies[3]->hierarchy().placed.data();  // a refit would swap in new storage
  set_placement(*bodies[3], {1, 0, 0, 0, 1, 0, 0, 0, 1, 0.5, 0.25, 0});
  EXPECT_EQ(bodies[3]->hierarchy().placed.data(), boxes);
  EXPECT_TRUE(ask(5) == serial[5]);
}

}  // namespace

TEST(Concurrency, ThreadPoolRunsEveryIndexOnce) {
  EXPECT_GE(compute::pool_threads(), 1);
  auto check = [](int n, int grain) {
    std::vector<std::atomic<int>> hits(n);
    compute::run_chunks(n, grain, [&](int begin, int end) {
      EXPECT_LE(end - begin, grain);
      for (int i = begin; i < end; ++i) ++hits[i];
    });
    for (int i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "index " << i << " of " << n;
  };
  for (int n : {0, 1, 7, 64, 1000, 100003}) check(n, 8);
  // Back to back (the workers still spinning for the next loop) and after pauses
  // longer than their spin (asleep, woken): every loop runs whole.
  for (int k = 0; k < 200; ++k) {
    check(64, 2);
    if (k % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  // A loop inside a chunk, and loops from six threads at once: each runs to its end.
  std::vector<std::thread> threads;
  std::atomic<long> sum{0};
  for (int t = 0; t < 6; ++t)
    threads.emplace_back([&] {
      for (int k = 0; k < 50; ++k)
        compute::run_chunks(40, 4, [&](int begin, int end) {
          for (int i = begin; i < end; ++i) compute::run_chunks(10, 3, [&](int b, int e) { sum += e - b; });
        });
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(sum.load(), 6L * 50 * 40 * 10);
  // The first exception comes back; the pool serves the next loop as before.
  EXPECT_THROW(compute::run_chunks(1000, 10, [](int begin, int) { if (begin == 500) throw std::runtime_error("chunk"); }),
               std::runtime_error);
  check(1000, 10);
}

TEST(Concurrency, SharedBodiesGiveTheSerialAnswersOnTheCpuBackend) { run_batch("cpu"); }

TEST(Concurrency, SharedBodiesGiveTheSerialAnswersOnOpenCL) {
  if (std::getenv("CLEARANCE_TSAN")) GTEST_SKIP() << "PoCL's own threads are not instrumented";
  bool opencl = false;
  for (const DeviceInfo& d : list_devices().devices) opencl = opencl || d.platform != "CPU backend";
  if (!opencl) GTEST_SKIP() << "no OpenCL device";
  run_batch("opencl");
}

}  // namespace clearance::test
