#include "request_watch.hpp"

#include <poll.h>

#include <atomic>

namespace hexaglide::service {
namespace {

struct Watched {
  bool active = false;
  bool counted = false;
  int fd = -1;
  std::chrono::steady_clock::time_point deadline;
};
thread_local Watched watched;

std::atomic<std::uint64_t> client_gone_count{0};
std::atomic<std::uint64_t> deadline_count{0};

bool unwanted(std::atomic<std::uint64_t>& counter) noexcept {
  if (!watched.counted) {
    watched.counted = true;
    counter.fetch_add(1, std::memory_order_relaxed);
  }
  return false;
}

}  // namespace

bool request_still_wanted() noexcept {
  if (!watched.active) return true;
  if (std::chrono::steady_clock::now() >= watched.deadline) return unwanted(deadline_count);
  if (watched.fd < 0) return true;
  pollfd p{watched.fd, POLLRDHUP, 0};
  if (poll(&p, 1, 0) > 0 && (p.revents & (POLLRDHUP | POLLHUP | POLLERR))) return unwanted(client_gone_count);
  return true;
}

AbandonedRequests abandoned_requests() noexcept {
  return {client_gone_count.load(std::memory_order_relaxed), deadline_count.load(std::memory_order_relaxed)};
}

RequestWatch::RequestWatch(int fd, std::chrono::steady_clock::time_point deadline) noexcept {
  watched = {true, false, fd, deadline};
}

RequestWatch::~RequestWatch() { watched = {}; }

}  // namespace hexaglide::service
