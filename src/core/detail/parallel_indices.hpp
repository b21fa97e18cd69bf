// Internal: run fn(index, worker) for indices 0..count-1 on std::threads, with progress and cancel.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hexaglide::detail {

// The number of threads for `requested` (0: all cores; at least 1).
inline int thread_count(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// The number of workers for `requested` (0: all cores) and `count` work items (at least 1).
inline int worker_count(int requested, int count) { return std::max(1, std::min(thread_count(requested), count)); }

// Hands out indices in chunks of `chunk` to `workers` threads (the caller's thread is worker 0).
// fn(index, worker) must write only to storage owned by its index or its worker, so that the
// result does not depend on the scheduling. progress(done, count), if set, is called under a
// mutex after every chunk; returning false stops handing out work. Returns false if cancelled.
// An exception from fn or progress on any worker (std::bad_alloc, say), or a thread that cannot be
// started, stops handing out work; once every started thread has returned, the first one is
// rethrown on the caller's thread (never std::terminate).
template <class Fn>
bool for_each_index(int count, int workers, int chunk, Fn&& fn,
                    const std::function<bool(int, int)>& progress = nullptr) {
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::atomic<bool> cancel{false};
  std::mutex progress_mutex, error_mutex;
  std::exception_ptr error;
  auto fail = [&](std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (!error) error = e;
    cancel = true;
  };
  auto work = [&](int worker) {
    try {
      while (!cancel.load(std::memory_order_relaxed)) {
        const int begin = next.fetch_add(chunk);
        if (begin >= count) return;
        const int end = std::min(count, begin + chunk);
        for (int k = begin; k < end; ++k) fn(k, worker);
        const int finished = done.fetch_add(end - begin) + (end - begin);
        if (progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          if (!progress(finished, count)) cancel = true;
        }
      }
    } catch (...) {
      fail(std::current_exception());
    }
  };
  std::vector<std::thread> pool;
  try {
    pool.reserve(workers > 1 ? workers - 1 : 0);
    for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  } catch (...) {
    fail(std::current_exception());
  }
  work(0);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return !cancel.load();
}

}  // namespace hexaglide::detail
