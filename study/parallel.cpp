#include "study/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace vppsim {

unsigned resolveThreadCount(unsigned requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

void parallelFor(std::size_t n, unsigned threads,
                 const std::function<void(std::size_t index, unsigned worker)>& body,
                 const std::function<void(std::size_t done)>& on_done) {
  if (!body) throw std::invalid_argument("parallelFor: empty body");
  if (n == 0) return;
  const auto workers = static_cast<unsigned>(std::min<std::size_t>(resolveThreadCount(threads), n));

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards done, error, error_index and the on_done calls
  std::size_t done = 0;
  std::exception_ptr error;
  std::size_t error_index = n;

  auto work = [&](unsigned worker) {
    // stop is checked before taking an index, so the indices taken are
    // always a prefix of [0, n): the lowest-index rule relies on it.
    while (!stop.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        body(i, worker);
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        if (on_done) on_done(done);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
        }
        stop = true;
      }
    }
  };

  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  try {
    for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
  } catch (...) {
    // A thread could not be started: let the started ones stop before
    // reporting, so no worker outlives the captured locals.
    stop = true;
    for (auto& t : pool) t.join();
    throw;
  }
  work(0);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace vppsim
