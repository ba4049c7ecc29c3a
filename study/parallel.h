// A deterministic parallel loop for sweeps and analyses (docs/architecture.md,
// "Studies at scale"): every index of [0, n) is run once, on a fixed pool of
// worker threads. No equations; the assumptions are the contract below.
//
// Determinism: indices are handed out by an atomic counter in increasing
// order (dynamic load balance, since sweep points differ a lot in cost), and
// the caller stores each result by its index, so the stored outcome does not
// depend on the thread count or on scheduling. The exception rule is
// deterministic too: because indices are handed out in order, when any index
// k throws, every index below k has already been started and runs to its end,
// so the exception rethrown is always the one of the lowest index that
// throws, whatever the thread count.
#pragma once

#include <cstddef>
#include <functional>

namespace vppsim {

// Runs body(index, worker) for every index in [0, n) on
// min(resolveThreadCount(threads), n) workers; the calling thread is worker
// 0, so worker is in [0, resolveThreadCount(threads)) and the caller can keep
// per-worker state (each worker builds its own Simbody system once).
//
// on_done(done) is called after each finished index, under a mutex, from the
// worker thread that finished it (the calling thread when threads == 1), with
// done = 1, 2, ... in increasing order; it may be empty. An exception thrown
// by on_done counts as thrown by that index.
//
// If a body throws, the other workers finish their current index and stop
// taking new ones, and the exception of the lowest throwing index is rethrown
// here once every worker has stopped. Throws std::invalid_argument for an
// empty body.
void parallelFor(std::size_t n, unsigned threads,
                 const std::function<void(std::size_t index, unsigned worker)>& body,
                 const std::function<void(std::size_t done)>& on_done = {});

// 0 -> std::thread::hardware_concurrency(), at least 1; otherwise requested.
unsigned resolveThreadCount(unsigned requested);

}  // namespace vppsim
