// Long work as jobs: a bounded queue, worker threads, progress, cancellation, durable records.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "job_store.hpp"

namespace hexaglide::service {

struct JobProgress {
  double fraction = 0.0;           // 0..1
  std::string stage = "queued";    // what is being computed
  nlohmann::json best_so_far;      // null until the job has a best candidate
};

// Handed to a running job: report progress, learn whether to stop.
class JobContext {
 public:
  // Returns false once the job is to stop (cancelled by the user or server shutdown).
  bool report(double fraction, const std::string& stage, const nlohmann::json& best_so_far = nullptr);
  bool stopping() const { return cancel_->load(); }

 private:
  friend class JobRunner;
  JobContext(std::shared_ptr<std::atomic<bool>> cancel, std::function<void(const JobProgress&)> publish)
      : cancel_(std::move(cancel)), publish_(std::move(publish)) {}
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::function<void(const JobProgress&)> publish_;
  JobProgress progress_;
};

// The work: returns the result JSON. Throwing InvalidInput fails the job with that problem; any
// other exception fails it as an internal error (its text is logged, never returned).
using JobFunction = std::function<nlohmann::json(JobContext&)>;

struct LiveJob {
  std::string state;  // queued or running
  JobProgress progress;
};

class JobRunner {
 public:
  JobRunner(JobStore& store, int workers, int max_queued);
  ~JobRunner();  // stops: running and queued jobs end as "interrupted"
  JobRunner(const JobRunner&) = delete;
  JobRunner& operator=(const JobRunner&) = delete;

  // Records the job (state queued, durable) and queues it; false when the queue is full.
  bool submit(JobRecord record, JobFunction work);

  std::optional<LiveJob> live(const std::string& id);

  enum class Cancel { cancelled, cancelling, not_active };
  // not_active: unknown to the runner (finished, interrupted, or never existed).
  Cancel cancel(const std::string& id);

  int queued() const;
  int max_queued() const { return max_queued_; }

 private:
  struct Entry {
    std::string id;
    JobFunction work;
    std::shared_ptr<std::atomic<bool>> cancel;
  };
  void work_loop();
  void run(Entry& entry);

  JobStore& store_;
  const int max_queued_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Entry> queue_;
  std::map<std::string, LiveJob> live_;
  std::map<std::string, std::shared_ptr<std::atomic<bool>>> running_;
  std::vector<std::thread> workers_;
  bool stopping_ = false;
};

}  // namespace hexaglide::service
