#include "compute/cpu/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace clearance::compute {

namespace {

thread_local bool in_chunk = false;  // a loop started from inside a chunk runs inline

struct Loop {
  const std::function<void(int, int)>* body;
  int n, grain;
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;

  void work() {
    in_chunk = true;
    for (int begin; (begin = next.fetch_add(grain)) < n;) {
      try {
        (*body)(begin, std::min(n, begin + grain));
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;  // hand out nothing more
      }
    }
    in_chunk = false;
  }
};

// Workers that have just run a loop wait for the next one spinning for a while
// (kSpin) before they sleep: a query hands out loops back to back, tens of
// microseconds apart, and a sleeping worker takes longer than that to wake (a
// futex wake-up and a reschedule), so a loop of a few dozen pairs would finish on
// the caller alone and pay the hand-over. The caller, likewise, waits for the
// workers still in its loop by spinning: their chunks are short.
constexpr auto kSpin = std::chrono::microseconds(200);

class Pool {
 public:
  Pool() {
    const unsigned hw = std::thread::hardware_concurrency();
    for (unsigned i = 1; i < hw; ++i) workers_.emplace_back([this] { serve(); });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
  }

  int threads() const { return int(workers_.size()) + 1; }

  // False when another loop holds the pool: the caller runs its loop itself.
  bool run(Loop& loop) {
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (!busy) return false;
    bool sleeping;
    {
      std::lock_guard<std::mutex> lock(m_);
      loop_ = &loop;
      generation_.fetch_add(1, std::memory_order_release);
      sleeping = sleepers_ > 0;
    }
    if (sleeping) wake_.notify_all();
    loop.work();
    // Workers that have not picked the loop up by now never will: only those
    // still in it are waited for (a worker that comes late finds no loop).
    {
      std::lock_guard<std::mutex> lock(m_);
      loop_ = nullptr;
    }
    for (int spins = 0; running_.load(std::memory_order_acquire) > 0; ++spins)
      if (spins > 64) std::this_thread::yield();
    return true;
  }

 private:
  // Takes the current loop if it is new to this worker (under m_): true with `loop` set.
  bool take(long& seen, Loop*& loop) {
    if (!loop_ || generation_.load(std::memory_order_relaxed) == seen) return false;
    seen = generation_.load(std::memory_order_relaxed);
    loop = loop_;
    running_.fetch_add(1, std::memory_order_relaxed);
    return true;
  }

  void serve() {
    long seen = 0;
    for (;;) {
      Loop* loop = nullptr;
      // Spin a while for the next loop, then sleep until one comes.
      for (auto until = std::chrono::steady_clock::now() + kSpin; !loop;) {
        if (stop_.load(std::memory_order_relaxed)) return;
        if (generation_.load(std::memory_order_acquire) != seen) {
          std::lock_guard<std::mutex> lock(m_);
          if (take(seen, loop)) break;
        }
        if (std::chrono::steady_clock::now() > until) break;
      }
      if (!loop) {
        std::unique_lock<std::mutex> lock(m_);
        ++sleepers_;
        wake_.wait(lock, [&] { return stop_ || (loop_ && generation_.load(std::memory_order_relaxed) != seen); });
        --sleepers_;
        if (stop_) return;
        take(seen, loop);
      }
      loop->work();
      running_.fetch_sub(1, std::memory_order_release);
    }
  }

  std::vector<std::thread> workers_;
  std::mutex busy_;  // held by the thread whose loop the pool runs
  std::mutex m_;     // guards loop_ and sleepers_, and every change of generation_
  std::condition_variable wake_;
  Loop* loop_ = nullptr;
  std::atomic<long> generation_{0};  // counts loops handed out; read unlocked by the spinning workers
  std::atomic<int> running_{0};      // workers inside a loop
  int sleepers_ = 0;                 // workers waiting on wake_
  std::atomic<bool> stop_{false};
};

Pool& pool() {
  static Pool p;
  return p;
}

}  // namespace

int pool_threads() { return pool().threads(); }

void run_chunks(int n, int grain, const std::function<void(int, int)>& body) {
  if (n <= 0) return;
  grain = std::max(1, grain);
  Loop loop;
  loop.body = &body;
  loop.n = n;
  loop.grain = grain;
  // One chunk, one thread, or called from a chunk: no hand-over is worth it.
  if (n <= grain || in_chunk || pool().threads() == 1 || !pool().run(loop)) {
    const bool nested = in_chunk;
    loop.work();
    in_chunk = nested;
  }
  if (loop.error) std::rethrow_exception(loop.error);
}

}  // namespace clearance::compute
