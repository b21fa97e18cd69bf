#include "job_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <malloc.h>
#include <unistd.h>

#include "hexaglide/invalid_input.hpp"

namespace hexaglide::service {

bool JobContext::report(double fraction, const std::string& stage, const nlohmann::json& best_so_far) {
  progress_.fraction = fraction;
  progress_.stage = stage;
  if (!best_so_far.is_null()) progress_.best_so_far = best_so_far;
  publish_(progress_);
  return !cancel_->load();
}

namespace {

struct JobOutcome {
  std::string state, result, error;
};

// A job that failed unexpectedly: its text is logged, never returned.
std::string internal_error_problem(const std::string& id, const std::exception& e) {
  std::fprintf(stderr, "hexaglide: job %s failed: %s\n", id.c_str(), e.what());
  return nlohmann::json{{"type", "/problems/internal-error"},
                        {"title", "Internal error"},
                        {"status", 500},
                        {"detail", "the job failed unexpectedly; the server log has the details"}}
      .dump();
}

// Runs the work and turns its end into a record's state: succeeded with the result, cancelled
// (or interrupted, when the process is stopping), failed with a problem object.
JobOutcome run_work(const std::string& id, const JobFunction& work, JobContext& context,
                    const std::shared_ptr<std::atomic<bool>>& cancel, const std::function<bool()>& process_stopping) {
  JobOutcome o;
  try {
    const nlohmann::json out = work(context);
    if (cancel->load()) {
      o.state = process_stopping() ? "interrupted" : "cancelled";
    } else {
      o.state = "succeeded";
      o.result = out.dump();
    }
  } catch (const InvalidInput& e) {
    o.state = "failed";
    o.error = nlohmann::json{{"type", "/problems/invalid-input"},
                             {"title", "Invalid input"},
                             {"status", 422},
                             {"detail", e.pointer() + ": " + e.reason()},
                             {"errors", {{{"pointer", e.pointer()}, {"value", e.value()}, {"reason", e.reason()}}}}}
                  .dump();
  } catch (const std::exception& e) {
    o.state = "failed";
    o.error = internal_error_problem(id, e);
  }
  return o;
}

}  // namespace

LocalJobRunner::LocalJobRunner(JobStore& store, int workers, int max_queued) : JobRunner(max_queued), store_(store) {
  for (int i = 0; i < workers; ++i) workers_.emplace_back([this] { work_loop(); });
}

LocalJobRunner::~LocalJobRunner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    for (auto& [id, flag] : running_) flag->store(true);
  }
  ready_.notify_all();
  for (auto& t : workers_) t.join();
  for (const Entry& e : queue_) store_.set_state(e.id, "interrupted");
}

bool LocalJobRunner::submit(JobRecord record, JobFunction work) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopping_ || static_cast<int>(queue_.size()) >= max_queued_) return false;
  record.state = "queued";
  store_.insert(record);
  live_[record.id] = LiveJob{"queued", JobProgress{}};
  queue_.push_back(Entry{record.id, std::move(work), std::make_shared<std::atomic<bool>>(false)});
  ready_.notify_one();
  return true;
}

std::optional<LiveJob> LocalJobRunner::live(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = live_.find(id);
  if (it == live_.end()) return std::nullopt;
  return it->second;
}

JobRunner::Cancel LocalJobRunner::cancel(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = queue_.begin(); it != queue_.end(); ++it) {
    if (it->id == id) {
      queue_.erase(it);
      live_.erase(id);
      store_.finish(id, "cancelled", "", "");
      return Cancel::cancelled;
    }
  }
  const auto running = running_.find(id);
  if (running != running_.end()) {
    running->second->store(true);
    return Cancel::cancelling;
  }
  return Cancel::not_active;
}

int LocalJobRunner::queued() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(queue_.size());
}

void LocalJobRunner::work_loop() {
  for (;;) {
    Entry entry;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      ready_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      entry = std::move(queue_.front());
      queue_.pop_front();
      running_[entry.id] = entry.cancel;
      live_[entry.id].state = "running";
      live_[entry.id].progress.stage = "starting";
    }
    store_.set_state(entry.id, "running");
    run(entry);
  }
}

void LocalJobRunner::run(Entry& entry) {
  JobContext context(entry.cancel, [this, id = entry.id](const JobProgress& p) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = live_.find(id);
    if (it != live_.end()) it->second.progress = p;
  });
  JobOutcome outcome = run_work(entry.id, entry.work, context, entry.cancel, [this] {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopping_;
  });
  {
    // The job's end is stored and the job forgotten under one lock: a DELETE in between would
    // otherwise see a stored "succeeded" and still answer 202 "cancelling" (cancel() reads
    // running_ under the same lock).
    std::lock_guard<std::mutex> lock(mutex_);
    store_.finish(entry.id, outcome.state, outcome.result, outcome.error);
    running_.erase(entry.id);
    live_.erase(entry.id);
  }
  outcome.result.clear();
  outcome.result.shrink_to_fit();
  // A job's result document is millions of small allocations; give the freed heap back.
  malloc_trim(0);
}

bool SharedJobRunner::submit(JobRecord record, JobFunction) {
  if (store_.count_queued() >= max_queued_) return false;
  record.state = "queued";
  store_.insert(record);
  return true;
}

std::optional<LiveJob> SharedJobRunner::live(const std::string& id) {
  const std::optional<JobRecord> r = store_.find(id);
  if (!r || (r->state != "queued" && r->state != "running")) return std::nullopt;
  LiveJob live{r->state, JobProgress{}};
  if (r->state == "running") live.progress.stage = "starting";
  if (!r->progress_json.empty()) {
    const nlohmann::json p = nlohmann::json::parse(r->progress_json, nullptr, false);
    if (p.is_object()) {
      live.progress.fraction = p.value("fraction", 0.0);
      live.progress.stage = p.value("stage", live.progress.stage);
      if (p.contains("best_so_far")) live.progress.best_so_far = p["best_so_far"];
    }
  }
  return live;
}

JobRunner::Cancel SharedJobRunner::cancel(const std::string& id) {
  switch (store_.request_cancel(id)) {
    case CancelRequest::cancelled: return Cancel::cancelled;
    case CancelRequest::cancelling: return Cancel::cancelling;
    case CancelRequest::not_active: break;
  }
  return Cancel::not_active;
}

std::string default_worker_name() {
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  return std::string(host) + ":" + std::to_string(getpid());
}

JobWorkers::JobWorkers(JobStore& store, JobKinds kinds, WorkerOptions options)
    : store_(store), kinds_(std::move(kinds)), options_(std::move(options)) {
  for (int i = 0; i < options_.threads; ++i) threads_.emplace_back([this, i] { work_loop(i); });
}

JobWorkers::~JobWorkers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    for (const auto& flag : running_) flag->store(true);
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
}

void JobWorkers::work_loop(int index) {
  const std::string base = options_.name.empty() ? default_worker_name() : options_.name;
  const std::string name = options_.threads > 1 ? base + "#" + std::to_string(index) : base;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) return;
    }
    std::optional<JobRecord> job;
    try {
      job = store_.claim(name, options_.lease_s, options_.max_attempts);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hexaglide worker %s: cannot claim a job: %s\n", name.c_str(), e.what());
    }
    if (job) {
      run(*job, name);
      continue;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_for(lock, std::chrono::duration<double>(options_.poll_s), [this] { return stopping_; });
  }
}

void JobWorkers::run(const JobRecord& job, const std::string& name) {
  auto cancel = std::make_shared<std::atomic<bool>>(job.cancel_requested);
  auto lease_lost = std::make_shared<std::atomic<bool>>(false);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) cancel->store(true);
    running_.push_back(cancel);
  }
  struct Unregister {
    JobWorkers& self;
    const std::shared_ptr<std::atomic<bool>>& flag;
    ~Unregister() {
      std::lock_guard<std::mutex> lock(self.mutex_);
      self.running_.erase(std::find(self.running_.begin(), self.running_.end(), flag));
    }
  } unregister{*this, cancel};
  std::mutex progress_mutex;
  JobProgress progress;
  progress.stage = "starting";
  const auto progress_text = [&] {
    std::lock_guard<std::mutex> lock(progress_mutex);
    return nlohmann::json{{"fraction", progress.fraction}, {"stage", progress.stage}, {"best_so_far", progress.best_so_far}}
        .dump();
  };
  // The heartbeat: renews the lease, writes the progress, learns of a cancellation.
  std::mutex beat_mutex;
  std::condition_variable beat_wake;
  bool done = false;
  std::thread heartbeat([&] {
    std::unique_lock<std::mutex> lock(beat_mutex);
    for (;;) {
      if (beat_wake.wait_for(lock, std::chrono::duration<double>(options_.heartbeat_s), [&] { return done; })) return;
      lock.unlock();
      {
        std::lock_guard<std::mutex> stop_lock(mutex_);
        if (stopping_) cancel->store(true);
      }
      try {
        const LeaseStatus status = store_.renew(job.id, name, options_.lease_s, progress_text());
        if (!status.held) {
          lease_lost->store(true);
          cancel->store(true);
        }
        if (status.cancel_requested) cancel->store(true);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "hexaglide worker %s: heartbeat of job %s failed: %s\n", name.c_str(), job.id.c_str(),
                     e.what());
      }
      lock.lock();
    }
  });
  const auto stop_heartbeat = [&] {
    {
      std::lock_guard<std::mutex> lock(beat_mutex);
      done = true;
    }
    beat_wake.notify_all();
    heartbeat.join();
  };
  const auto process_stopping = [this] {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopping_;
  };

  // The parent's shards, numbered from `first` (state queued unless given).
  const auto shard_records = [&](std::vector<std::string>& requests, size_t first) {
    std::vector<JobRecord> shards;
    for (size_t k = 0; k < requests.size(); ++k) {
      JobRecord shard;
      shard.id = job.id + "-" + std::to_string(first + k);
      shard.kind = kinds_.shard_kind(job.kind);
      shard.state = "queued";
      shard.request_json = std::move(requests[k]);
      shard.input_hash = job.input_hash;
      shard.seed = job.seed;
      shard.owner = job.owner;
      shard.parent_id = job.id;
      shard.shard_index = static_cast<int>(first + k);
      shard.created_at = utc_now_rfc3339();
      shards.push_back(std::move(shard));
    }
    return shards;
  };
  const auto split = [&](const std::vector<JobRecord>& shards) {
    try {
      if (!store_.split(job.id, name, shards)) lost_.fetch_add(1);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hexaglide worker %s: cannot split job %s: %s\n", name.c_str(), job.id.c_str(), e.what());
    }
  };

  const bool is_shard = !job.parent_id.empty();
  JobFunction work;
  if (!is_shard && job.shard_count > 0) {
    // Every shard succeeded: the parent's result is assembled from theirs.
    work = [&](JobContext&) { return kinds_.assemble(job, store_.shards_of(job.id)); };
  } else if (!is_shard && kinds_.split) {
    std::vector<std::string> requests;
    try {
      requests = kinds_.split(job, options_.shard_candidates);
    } catch (const std::exception&) {
      // A request that cannot be split is run whole, and fails there with its reason.
    }
    if (!requests.empty()) {
      const std::vector<JobRecord> shards = shard_records(requests, 0);
      stop_heartbeat();
      split(shards);
      return;
    }
  }
  if (!work) {
    try {
      work = kinds_.work(job);
    } catch (...) {
      const std::exception_ptr error = std::current_exception();
      work = [error](JobContext&) -> nlohmann::json { std::rethrow_exception(error); };
    }
  }
  JobContext context(cancel, [&](const JobProgress& p) {
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress = p;
  });
  JobOutcome outcome = run_work(job.id, work, context, cancel, process_stopping);
  stop_heartbeat();
  if (lease_lost->load()) {
    lost_.fetch_add(1);
    return;
  }
  if (outcome.state == "succeeded" && !is_shard && job.shard_count == 0 && kinds_.split_after) {
    std::vector<std::string> requests;
    try {
      requests = kinds_.split_after(job, outcome.result);
    } catch (const std::exception& e) {
      outcome = JobOutcome{"failed", "", internal_error_problem(job.id, e)};
    }
    if (!requests.empty()) {
      std::vector<std::string> own{"{}"};
      std::vector<JobRecord> shards = shard_records(own, 0);
      shards[0].state = "succeeded";
      shards[0].result_json = std::move(outcome.result);
      for (JobRecord& shard : shard_records(requests, 1)) shards.push_back(std::move(shard));
      split(shards);
      return;
    }
  }
  if (outcome.state == "interrupted") {
    // This process is stopping: give the job back at once instead of letting its lease run out.
    try {
      store_.renew(job.id, name, -1.0, progress_text());
    } catch (const std::exception&) {
    }
    return;
  }
  try {
    if (store_.finish_leased(job.id, name, outcome.state, outcome.result, outcome.error)) finished_.fetch_add(1);
    else lost_.fetch_add(1);
  } catch (const std::exception& e) {
    // Unreachable database: the lease runs out and another worker runs the job again.
    std::fprintf(stderr, "hexaglide worker %s: cannot write job %s: %s\n", name.c_str(), job.id.c_str(), e.what());
  }
  outcome.result.clear();
  outcome.result.shrink_to_fit();
  malloc_trim(0);
}

}  // namespace hexaglide::service
