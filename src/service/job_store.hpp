// The job-store interface: durable job records, and the shared queue workers claim them from.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hexaglide::service {

// States: queued, running, succeeded, failed, cancelled, interrupted (the server stopped while
// the job was queued or running; its request is kept; only the embedded, single-process store).
struct JobRecord {
  std::string id;
  std::string kind;  // "studies", "evaluations", ... ("evaluation-shards" for a part of one)
  std::string state;
  std::string request_json;
  std::string input_hash;  // SHA-256 of the canonical request JSON
  std::uint64_t seed = 0;
  std::string owner = "local";  // the caller that submitted it (AccessControl::caller)
  std::string result_json;  // when succeeded (records written before results were compressed)
  std::string result_deflated;  // when succeeded: the result JSON, zlib-compressed
  std::uint64_t result_bytes = 0;  // its size uncompressed
  std::string error_json;   // when failed: a problem object
  std::string created_at;   // RFC 3339, UTC
  std::string updated_at;
  // The shared queue (read by get and claim; ignored by insert unless said):
  std::string progress_json;    // {"fraction", "stage", "best_so_far"} written by the worker's heartbeat
  int attempts = 0;             // how many times a worker claimed it
  bool cancel_requested = false;
  std::string lease_owner;      // the worker holding it while running
  std::string parent_id;        // a shard: the job it is part of (insert writes it)
  int shard_index = -1;         // a shard: its place in the parent (insert writes it)
  int shard_count = 0;          // a parent: how many shards it was split into (0: none)
};

// What a worker holding a lease learns when it renews it.
struct LeaseStatus {
  bool held = false;             // false: the lease expired and another worker may hold the job
  bool cancel_requested = false;
};

enum class CancelRequest { cancelled, cancelling, not_active };

class JobStore {
 public:
  virtual ~JobStore() = default;

  // Marks every queued or running job as interrupted; returns how many. Called at start-up by
  // a server that is the only process using the store (the embedded SQLite default).
  virtual int mark_interrupted() = 0;
  // Writes a new record (its state as given); writing the same id again changes nothing.
  virtual void insert(const JobRecord& record) = 0;
  // The result is stored zlib-compressed (result_deflated, result_bytes of the record).
  virtual void finish(const std::string& id, const std::string& state, const std::string& result_json,
                      const std::string& error_json) = 0;
  virtual void set_state(const std::string& id, const std::string& state) = 0;
  virtual std::optional<JobRecord> get(const std::string& id, const std::string& kind) = 0;
  // The same by id alone, whatever its kind.
  virtual std::optional<JobRecord> find(const std::string& id) = 0;
  // Newest first, one owner's only, without the result and request bodies.
  virtual std::vector<JobRecord> list(const std::string& kind, const std::string& owner, int limit) = 0;

  // --- The shared queue: any number of processes, each with workers, against one store. ---
  // Jobs waiting for a worker (queued top-level jobs, shards excluded).
  virtual int count_queued() = 0;
  // Takes the oldest queued job, or a running one whose lease has expired, for `worker` with a
  // lease of lease_s seconds (the state becomes running, attempts + 1). A job whose lease expired
  // after max_attempts claims is failed instead, with the reason. nullopt: nothing to do.
  // (PostgreSQL: SELECT ... FOR UPDATE SKIP LOCKED, so concurrent workers never take one job.)
  virtual std::optional<JobRecord> claim(const std::string& worker, double lease_s, int max_attempts) = 0;
  // Extends the lease by lease_s seconds from now and stores the progress (JSON text).
  virtual LeaseStatus renew(const std::string& id, const std::string& worker, double lease_s,
                            const std::string& progress_json) = 0;
  // Finishes a job the worker still holds; false (nothing written) if its lease was lost. A
  // shard's end also settles its parent: the last succeeded shard queues the parent again (to
  // be assembled), a failed or cancelled shard ends the parent the same way.
  virtual bool finish_leased(const std::string& id, const std::string& worker, const std::string& state,
                             const std::string& result_json, const std::string& error_json) = 0;
  // A parent held by `worker` is split: its shards are inserted (queued; a shard given as
  // succeeded is stored with its result_json, a part the splitting worker computed) and the
  // parent waits (running, held by no worker) until they are done.
  virtual bool split(const std::string& parent_id, const std::string& worker, const std::vector<JobRecord>& shards) = 0;
  // The shards of a parent in shard order, with their results.
  virtual std::vector<JobRecord> shards_of(const std::string& parent_id) = 0;
  // A queued job (or shard) is cancelled at once; a running one is flagged, and its worker sees
  // the flag at its next heartbeat.
  virtual CancelRequest request_cancel(const std::string& id) = 0;
};

// "sqlite" (or empty: data_dir/jobs.sqlite3), "sqlite:PATH" or "postgresql://..." /
// "postgres://..." (a libpq connection URI). Throws std::runtime_error if it cannot be opened,
// std::invalid_argument for an unknown scheme.
std::unique_ptr<JobStore> open_job_store(const std::string& spec, const std::string& data_dir);
// True for a spec that names a store several processes share (PostgreSQL).
bool job_store_is_shared(const std::string& spec);

// The embedded store: data_dir/jobs.sqlite3 in WAL mode with synchronous=FULL, so a record is on
// disk before the call that wrote it returns. Throws std::runtime_error.
std::unique_ptr<JobStore> open_sqlite_job_store(const std::string& data_dir);
// The shared store: a libpq connection URI; reconnects (bounded retries) when the server restarts.
std::unique_ptr<JobStore> open_postgres_job_store(const std::string& uri);

std::string utc_now_rfc3339();

// zlib compression of a result (level 6); throws std::runtime_error on failure.
std::string deflate_text(const std::string& text);
// Its inverse; throws std::runtime_error on corrupt data.
std::string inflate_text(const std::string& deflated, std::uint64_t bytes);

}  // namespace hexaglide::service
