// Whether the request a handler thread is working on is still wanted: its client still connected
// and its deadline not passed. Long parsing and synchronous work ask, and stop when it is not.
#pragma once

#include <chrono>
#include <cstdint>

namespace hexaglide::service {

// True when no request is being watched on this thread (tests, the CLI) or the watched one's
// client is connected and its deadline is ahead.
bool request_still_wanted() noexcept;

// Requests whose parsing or synchronous work stopped because they were no longer wanted, since
// the process started (each request counted once, by the first reason seen).
struct AbandonedRequests {
  std::uint64_t client_gone = 0;      // the client closed or half-closed its connection
  std::uint64_t deadline_passed = 0;  // the work time limit passed
};
AbandonedRequests abandoned_requests() noexcept;

// Watches one request on this thread for as long as it lives. fd < 0: only the deadline.
class RequestWatch {
 public:
  RequestWatch(int fd, std::chrono::steady_clock::time_point deadline) noexcept;
  ~RequestWatch();
  RequestWatch(const RequestWatch&) = delete;
  RequestWatch& operator=(const RequestWatch&) = delete;
};

}  // namespace hexaglide::service
