// Long work as jobs: queued, run by workers, with progress, cancellation and durable records.
// LocalJobRunner keeps the queue in this process (the embedded default); SharedJobRunner leaves it
// in a shared store, where JobWorkers in any process claim the jobs under a lease.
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
  friend class LocalJobRunner;
  friend class JobWorkers;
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
  virtual ~JobRunner() = default;
  // Records the job (state queued, durable) and queues it; false when the queue is full.
  virtual bool submit(JobRecord record, JobFunction work) = 0;
  virtual std::optional<LiveJob> live(const std::string& id) = 0;
  enum class Cancel { cancelled, cancelling, not_active };
  // not_active: not queued or running (finished, interrupted, or never existed).
  virtual Cancel cancel(const std::string& id) = 0;
  virtual int queued() const = 0;
  int max_queued() const { return max_queued_; }

 protected:
  explicit JobRunner(int max_queued) : max_queued_(max_queued) {}
  const int max_queued_;
};

// The in-process queue: jobs run on `workers` threads here; at shutdown running and queued jobs
// end as "interrupted".
class LocalJobRunner : public JobRunner {
 public:
  LocalJobRunner(JobStore& store, int workers, int max_queued);
  ~LocalJobRunner() override;
  LocalJobRunner(const LocalJobRunner&) = delete;
  LocalJobRunner& operator=(const LocalJobRunner&) = delete;

  bool submit(JobRecord record, JobFunction work) override;
  std::optional<LiveJob> live(const std::string& id) override;
  Cancel cancel(const std::string& id) override;
  int queued() const override;

 private:
  struct Entry {
    std::string id;
    JobFunction work;
    std::shared_ptr<std::atomic<bool>> cancel;
  };
  void work_loop();
  void run(Entry& entry);

  JobStore& store_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Entry> queue_;
  std::map<std::string, LiveJob> live_;
  std::map<std::string, std::shared_ptr<std::atomic<bool>>> running_;
  std::vector<std::thread> workers_;
  bool stopping_ = false;
};

// The API side of a shared store: submit writes a queued record (the work is rebuilt from the
// request by whichever worker claims it), state and progress are read from the store, and a
// cancellation is written there for the worker holding the job.
class SharedJobRunner : public JobRunner {
 public:
  SharedJobRunner(JobStore& store, int max_queued) : JobRunner(max_queued), store_(store) {}
  bool submit(JobRecord record, JobFunction work) override;
  std::optional<LiveJob> live(const std::string& id) override;
  Cancel cancel(const std::string& id) override;
  int queued() const override { return store_.count_queued(); }

 private:
  JobStore& store_;
};

// How a worker turns a stored job into work, per kind (job_kinds.hpp has the service's).
struct JobKinds {
  // The work of a job (or shard) from its kind and request; throws InvalidInput for a bad request.
  std::function<JobFunction(const JobRecord&)> work;
  // Before the work: the shards' request JSONs of a job worth splitting (empty: run it), each
  // run by work() as a record of kind shard_kind(job.kind).
  std::function<std::vector<std::string>(const JobRecord&, int shard_candidates)> split;
  // After the job's own work succeeded: the request JSONs of the shards that finish it, from its
  // result (empty: that result is the job's). The result is kept as shard 0 (succeeded); the
  // others are queued.
  std::function<std::vector<std::string>(const JobRecord&, const std::string& result_json)> split_after;
  // The result of a parent whose shards all succeeded, from their results (in shard order).
  std::function<nlohmann::json(const JobRecord& parent, const std::vector<JobRecord>& shards)> assemble;
  // The kind of a parent's shards.
  std::function<std::string(const std::string& parent_kind)> shard_kind;
};

struct WorkerOptions {
  std::string name;             // unique among workers: host:pid by default
  int threads = 1;              // jobs run at once by this process
  double lease_s = 15;          // a job whose lease is not renewed for this long is claimed again
  double heartbeat_s = 3;       // lease renewal and progress write interval (< lease_s)
  int max_attempts = 3;         // claims of one job before it is failed as abandoned
  double poll_s = 0.25;         // wait between claims when the queue is empty
  int shard_candidates = 32;    // evaluations with more candidates are split into shards of this many
};

// Workers of a shared store: each thread claims a job, runs it while a heartbeat renews its lease
// and writes its progress, and writes the result if it still holds the lease. A cancellation
// requested in the store stops the job at its next heartbeat. Stopping (destructor) abandons the
// running jobs' leases at once, so another worker takes them over.
class JobWorkers {
 public:
  JobWorkers(JobStore& store, JobKinds kinds, WorkerOptions options);
  ~JobWorkers();
  JobWorkers(const JobWorkers&) = delete;
  JobWorkers& operator=(const JobWorkers&) = delete;
  // Jobs this process finished (written), and claims whose lease was lost before the end.
  long finished() const { return finished_.load(); }
  long lost() const { return lost_.load(); }

 private:
  void work_loop(int index);
  void run(const JobRecord& job, const std::string& name);

  JobStore& store_;
  const JobKinds kinds_;
  const WorkerOptions options_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::vector<std::shared_ptr<std::atomic<bool>>> running_;  // the cancel flags of the jobs running here
  std::atomic<long> finished_{0}, lost_{0};
  std::vector<std::thread> threads_;
};

// The default worker name: "<host>:<pid>".
std::string default_worker_name();

}  // namespace hexaglide::service
