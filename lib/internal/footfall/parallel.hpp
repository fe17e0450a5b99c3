#pragma once
/// @file
/// Runs independent jobs on a few threads. Each job writes only its own
/// result slot, so the results do not depend on the thread count or order.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace footfall {

/// Calls job(i) for i in [0, n) on `threads` threads (at least one), then
/// on_done(done, n) after each, serialised. The first exception a job throws
/// is rethrown here once every thread has stopped; later jobs are skipped.
inline void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& job,
                         const std::function<void(int, int)>& on_done = {}) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::exception_ptr error;
  int done = 0;
  auto worker = [&] {
    for (std::size_t i = next++; i < n && !failed; i = next++) {
      try {
        job(i);
      } catch (...) {
        const std::scoped_lock lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      const std::scoped_lock lock(mutex);
      ++done;
      if (on_done) on_done(done, static_cast<int>(n));
    }
  };
  const int count = std::max(1, std::min<int>(threads, static_cast<int>(n)));
  {
    std::vector<std::jthread> pool;
    for (int t = 0; t < count; ++t) pool.emplace_back(worker);
  }  // joins
  if (error) std::rethrow_exception(error);
}

}  // namespace footfall
