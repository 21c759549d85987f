// cdpr::parallel_for (include/cdpr/parallel.hpp): every index exactly once for any thread count
// and grain, the first exception rethrown, and the workers stopped after it.
#include "cdpr/parallel.hpp"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace {

TEST(ParallelFor, EveryIndexOnceForAnyThreadsAndGrain) {
  for (const std::size_t n : {0UL, 1UL, 7UL, 256UL, 1001UL}) {
    for (const int threads : {-1, 0, 1, 2, 3, 8}) {
      for (const std::size_t grain : {0UL, 1UL, 5UL, 256UL, 5000UL}) {
        std::vector<std::atomic<int>> seen(n);
        cdpr::parallel_for(n, threads, grain, [&](std::size_t begin, std::size_t end) {
          ASSERT_LT(begin, end);
          ASSERT_LE(end, n);
          for (std::size_t i = begin; i < end; ++i) seen[i].fetch_add(1);
        });
        for (std::size_t i = 0; i < n; ++i) {
          ASSERT_EQ(seen[i].load(), 1)
              << "n " << n << " threads " << threads << " grain " << grain << " index " << i;
        }
      }
    }
  }
}

TEST(ParallelFor, RunsOnTheThreadsAsked) {
  // 4 chunks that each wait until 4 threads are inside: only 4 workers can pass
  std::atomic<int> inside{0};
  std::vector<std::thread::id> ids(4);
  cdpr::parallel_for(4, 4, 1, [&](std::size_t begin, std::size_t) {
    ids[begin] = std::this_thread::get_id();
    inside.fetch_add(1);
    while (inside.load() < 4) std::this_thread::yield();
  });
  for (std::size_t a = 0; a < 4; ++a) {
    for (std::size_t b = a + 1; b < 4; ++b) EXPECT_NE(ids[a], ids[b]);
  }
  EXPECT_GE(cdpr::default_concurrency(), 1);
  EXPECT_EQ(cdpr::thread_count(3), 3);
  EXPECT_EQ(cdpr::thread_count(0), cdpr::default_concurrency());
}

TEST(ParallelFor, RethrowsTheFirstErrorAndStopsTakingChunks) {
  const auto run = [](int threads, std::atomic<int>& ran, bool slow) {
    try {
      cdpr::parallel_for(10000, threads, 1, [&](std::size_t begin, std::size_t) {
        ran.fetch_add(1);
        if (slow) std::this_thread::sleep_for(std::chrono::microseconds(200));
        if (begin == 3) throw std::runtime_error("chunk 3");
      });
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "chunk 3");
      return true;
    }
    return false;
  };
  std::atomic<int> ran{0};
  EXPECT_TRUE(run(1, ran, false));
  EXPECT_EQ(ran.load(), 4);  // chunks 0..3 in order, none after the throw
  ran = 0;
  EXPECT_TRUE(run(2, ran, true));
  // the other worker finishes at most the chunk it holds: far from all 10000
  EXPECT_LT(ran.load(), 20);
}

}  // namespace
