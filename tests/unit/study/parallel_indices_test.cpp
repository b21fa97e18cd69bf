// detail::for_each_index: every index once, and an exception on any thread reaches the caller
// (after every thread has returned) instead of ending the process.
#include "detail/parallel_indices.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>

namespace hexaglide::detail {
namespace {

TEST(ParallelIndices, EveryIndexOnce) {
  std::vector<int> visits(1000, 0);
  EXPECT_TRUE(for_each_index(1000, 4, 7, [&](int k, int) { ++visits[k]; }));
  for (int v : visits) EXPECT_EQ(v, 1);
}

// Worker 0 (the caller's thread) waits until another worker has run, so that the throw is on a thread
// of the pool.
TEST(ParallelIndices, AnExceptionOnAPoolThreadIsRethrownOnTheCaller) {
  std::atomic<bool> pool_ran{false};
  auto fn = [&](int, int worker) {
    if (worker != 0) {
      pool_ran = true;
      throw std::runtime_error("out of memory on worker " + std::to_string(worker));
    }
    const auto start = std::chrono::steady_clock::now();
    while (!pool_ran && std::chrono::steady_clock::now() - start < std::chrono::seconds(10)) std::this_thread::yield();
  };
  try {
    for_each_index(100, 2, 1, fn);
    ADD_FAILURE() << "no exception reached the caller";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "out of memory on worker 1");
  }
  EXPECT_TRUE(pool_ran);
}

TEST(ParallelIndices, AnExceptionOnTheCallersThreadWaitsForThePoolAndIsRethrown) {
  std::atomic<int> running{0};
  auto fn = [&](int, int worker) {
    if (worker == 0) throw std::bad_alloc();
    ++running;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    --running;
  };
  EXPECT_THROW(for_each_index(400, 3, 1, fn), std::bad_alloc);
  EXPECT_EQ(running.load(), 0);  // every pool thread had returned
}

TEST(ParallelIndices, AProgressThatThrowsIsRethrown) {
  auto progress = [](int done, int) -> bool {
    if (done >= 10) throw std::runtime_error("progress failed");
    return true;
  };
  EXPECT_THROW(for_each_index(100, 2, 1, [](int, int) {}, progress), std::runtime_error);
}

}  // namespace
}  // namespace hexaglide::detail
