// The job store written once in SQL over a small connection interface (SQLite, PostgreSQL).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "job_store.hpp"

namespace hexaglide::service {

// A parameter bound to $1, $2, ... of a statement.
struct SqlValue {
  enum class Type { null, text, blob, integer, real };
  Type type = Type::null;
  std::string bytes;  // text or blob
  std::int64_t integer = 0;
  double real = 0.0;
  static SqlValue null() { return {}; }
  static SqlValue text(std::string v) { return {Type::text, std::move(v), 0, 0.0}; }
  static SqlValue blob(std::string v) { return {Type::blob, std::move(v), 0, 0.0}; }
  static SqlValue integer_value(std::int64_t v) { return {Type::integer, {}, v, 0.0}; }
  static SqlValue real_value(double v) { return {Type::real, {}, 0, v}; }
};

// Column values of one row as text (blobs as their raw bytes); nullopt for NULL.
using SqlRow = std::vector<std::optional<std::string>>;

// Thrown when the connection to the database server was lost: the store reconnects and runs
// the whole operation again.
struct SqlConnectionLost : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Thrown when the server aborted the transaction for a reason that goes away when it is run
// again (a deadlock between two transactions): the store runs the whole operation again.
struct SqlTransientError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class SqlConnection {
 public:
  virtual ~SqlConnection() = default;
  // Placeholders $1, $2, ...; returns the rows (RETURNING included). Throws std::runtime_error.
  virtual std::vector<SqlRow> query(const std::string& sql, const std::vector<SqlValue>& params = {}) = 0;
  virtual void begin() = 0;  // a write transaction
  virtual void commit() = 0;
  virtual void rollback() noexcept = 0;
  // Seconds since the epoch on the clock every process's leases are measured with.
  virtual double now_s() = 0;
  // Appended to a SELECT that takes rows for this transaction: skip_locked for a claim (the
  // rows other workers hold are passed over), else wait for them.
  virtual std::string lock_clause(bool skip_locked) const = 0;
  // After SqlConnectionLost: try to connect again (throws SqlConnectionLost if it cannot yet).
  virtual void reconnect() = 0;
};

class SqlJobStore : public JobStore {
 public:
  explicit SqlJobStore(std::unique_ptr<SqlConnection> connection);

  int mark_interrupted() override;
  void insert(const JobRecord& record) override;
  void finish(const std::string& id, const std::string& state, const std::string& result_json,
              const std::string& error_json) override;
  void set_state(const std::string& id, const std::string& state) override;
  std::optional<JobRecord> get(const std::string& id, const std::string& kind) override;
  std::optional<JobRecord> find(const std::string& id) override;
  std::vector<JobRecord> list(const std::string& kind, const std::string& owner, int limit) override;
  int count_queued() override;
  std::optional<JobRecord> claim(const std::string& worker, double lease_s, int max_attempts) override;
  LeaseStatus renew(const std::string& id, const std::string& worker, double lease_s,
                    const std::string& progress_json) override;
  bool finish_leased(const std::string& id, const std::string& worker, const std::string& state,
                     const std::string& result_json, const std::string& error_json) override;
  bool split(const std::string& parent_id, const std::string& worker, const std::vector<JobRecord>& shards) override;
  std::vector<JobRecord> shards_of(const std::string& parent_id) override;
  CancelRequest request_cancel(const std::string& id) override;

 private:
  // Runs fn under the store's lock; when the connection is lost, reconnects and runs it again
  // (for about 60 s), then throws std::runtime_error.
  template <class Fn>
  auto run(Fn&& fn) -> decltype(fn());
  // Inside a transaction: writes a job's end, settles its parent and siblings if it is a shard.
  void complete(const std::string& id, const std::string& state, const std::string& result_json,
                const std::string& error_json, double now_s);
  void insert_row(const JobRecord& record);
  std::optional<JobRecord> select_one(const std::string& where, const std::vector<SqlValue>& params);

  std::unique_ptr<SqlConnection> db_;
  std::mutex mutex_;
};

}  // namespace hexaglide::service
