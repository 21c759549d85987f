/// @file
/// The one index-parallel loop of cdprsim (the workspace grid, the choose tool's candidates, a
/// sweep's runs): [0, n) cut into chunks of `grain` indices, handed out in order from one atomic
/// counter to `threads` workers, the calling thread one of them. Every caller's work on an index
/// depends on that index only, so the split over threads cannot change a result.
///
/// Why not TBB, which did this until issue 10: linking libtbb.so, and with it libstdc++.so, cost
/// every cdprsim process about 1.1 ms of its start on a 2-core VM, a tenth of the paper case's
/// budget at 300x real time; these loops use nothing of TBB beyond a shared counter.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace cdpr {

/// The CPUs this process may run on (its affinity mask, as a job scheduler sets it), at least 1.
[[nodiscard]] int default_concurrency() noexcept;

/// The threads a loop asked for `requested` runs on: requested if > 0, else
/// default_concurrency(). What the callers report as their thread count.
[[nodiscard]] inline int thread_count(int requested) noexcept {
  return requested > 0 ? requested : default_concurrency();
}

/// Calls body(begin, end) for consecutive chunks [begin, end) covering [0, n), on min(threads,
/// chunks) threads (threads <= 0: default_concurrency()). The first exception a body throws
/// stops the workers from taking new chunks and is rethrown here once all have stopped; so is a
/// failure to start a thread.
template <typename Body>
void parallel_for(std::size_t n, int threads, std::size_t grain, Body&& body) {
  if (n == 0) return;
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t chunks = (n + grain - 1) / grain;
  const std::size_t workers = std::min(static_cast<std::size_t>(thread_count(threads)), chunks);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto fail = [&](std::exception_ptr e) {
    const std::lock_guard<std::mutex> lock(error_mutex);
    if (!error) error = std::move(e);
    failed.store(true, std::memory_order_relaxed);
  };
  const auto work = [&]() noexcept {
    while (!failed.load(std::memory_order_relaxed)) {
      const std::size_t chunk = next.fetch_add(1, std::memory_order_relaxed);
      if (chunk >= chunks) return;
      const std::size_t begin = chunk * grain;
      try {
        body(begin, std::min(n, begin + grain));
      } catch (...) {
        fail(std::current_exception());
      }
    }
  };
  {
    std::vector<std::jthread> pool;  // joined when this block ends, also on a throw below
    try {
      pool.reserve(workers - 1);
      for (std::size_t k = 1; k < workers; ++k) pool.emplace_back(work);
    } catch (...) {
      fail(std::current_exception());  // the started workers stop after their current chunk
    }
    work();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace cdpr
