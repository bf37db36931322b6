// One pool of worker threads for the process, started on first use and kept:
// a query runs ten or more parallel loops of a fraction of a millisecond each,
// and starting threads for each (tens of microseconds per thread) cost as much
// as the loops saved. Between loops a worker spins a little before it sleeps, so
// that back-to-back loops find it awake (thread_pool.cpp, kSpin).
#pragma once

#include <functional>

namespace clearance::compute {

// Calls body(begin, end) over [0, n) in chunks of `grain` indices, handed out as
// they are asked for, on the pool's workers and the calling thread. One loop at a
// time: a call while another thread's loop runs (two queries at once), or from
// inside a chunk, runs its whole loop on its own thread. The first exception a
// chunk throws stops the handing out and is rethrown here, after every chunk that
// started has ended.
void run_chunks(int n, int grain, const std::function<void(int begin, int end)>& body);

// Threads a loop runs on: the workers and the caller.
int pool_threads();

}  // namespace clearance::compute
