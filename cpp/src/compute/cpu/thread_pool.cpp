#include "compute/cpu/thread_pool.h"

#include <algorithm>
#include <atomic>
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
    {
      std::lock_guard<std::mutex> lock(m_);
      loop_ = &loop;
      ++generation_;
    }
    wake_.notify_all();
    loop.work();
    // Workers that have not picked the loop up by now never will: only those
    // still in it are waited for (a worker that wakes late finds no loop).
    std::unique_lock<std::mutex> lock(m_);
    loop_ = nullptr;
    done_.wait(lock, [&] { return running_ == 0; });
    return true;
  }

 private:
  void serve() {
    std::unique_lock<std::mutex> lock(m_);
    long seen = 0;
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || (loop_ && generation_ != seen); });
      if (stop_) return;
      seen = generation_;
      Loop* loop = loop_;
      ++running_;
      lock.unlock();
      loop->work();
      lock.lock();
      if (--running_ == 0) done_.notify_all();
    }
  }

  std::vector<std::thread> workers_;
  std::mutex busy_;  // held by the thread whose loop the pool runs
  std::mutex m_;     // guards the fields below
  std::condition_variable wake_, done_;
  Loop* loop_ = nullptr;
  long generation_ = 0;
  int running_ = 0;
  bool stop_ = false;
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
