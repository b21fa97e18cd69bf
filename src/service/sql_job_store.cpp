#include "sql_job_store.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <zlib.h>

namespace hexaglide::service {
namespace {

using V = SqlValue;

constexpr const char* kColumns =
    "id, kind, state, request, input_hash, seed, result, error, created_at, updated_at, owner, result_z, "
    "result_bytes, progress, attempts, cancel_requested, lease_owner, parent_id, shard_index, shard_count";

std::string text(const SqlRow& row, size_t col) { return row[col].value_or(std::string()); }
std::int64_t integer(const SqlRow& row, size_t col) {
  return row[col] && !row[col]->empty() ? std::stoll(*row[col]) : 0;
}

JobRecord read_record(const SqlRow& s) {
  JobRecord r;
  r.id = text(s, 0);
  r.kind = text(s, 1);
  r.state = text(s, 2);
  r.request_json = text(s, 3);
  r.input_hash = text(s, 4);
  r.seed = static_cast<std::uint64_t>(integer(s, 5));
  r.result_json = text(s, 6);
  r.error_json = text(s, 7);
  r.created_at = text(s, 8);
  r.updated_at = text(s, 9);
  r.owner = text(s, 10);
  r.result_deflated = text(s, 11);
  r.result_bytes = static_cast<std::uint64_t>(integer(s, 12));
  r.progress_json = text(s, 13);
  r.attempts = static_cast<int>(integer(s, 14));
  r.cancel_requested = integer(s, 15) != 0;
  r.lease_owner = text(s, 16);
  r.parent_id = text(s, 17);
  r.shard_index = static_cast<int>(integer(s, 18));
  r.shard_count = static_cast<int>(integer(s, 19));
  return r;
}

// Rolls the transaction back unless committed.
class Transaction {
 public:
  explicit Transaction(SqlConnection& db) : db_(db) { db_.begin(); }
  ~Transaction() {
    if (!done_) db_.rollback();
  }
  void commit() {
    db_.commit();
    done_ = true;
  }

 private:
  SqlConnection& db_;
  bool done_ = false;
};

std::string abandoned_problem(int attempts, const std::string& last_worker) {
  return nlohmann::json{{"type", "/problems/job-abandoned"},
                        {"title", "Job abandoned"},
                        {"status", 500},
                        {"detail", "the job's lease expired " + std::to_string(attempts) +
                                       " times (last held by worker " + last_worker +
                                       "): every worker that ran it stopped before finishing, so it is not retried again"}}
      .dump();
}

}  // namespace

std::string utc_now_rfc3339() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return buf;
}

std::string deflate_text(const std::string& text) {
  uLongf size = compressBound(static_cast<uLong>(text.size()));
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(text.data()),
                static_cast<uLong>(text.size()), 6) != Z_OK) {
    throw std::runtime_error("zlib: cannot compress a result");
  }
  out.resize(size);
  out.shrink_to_fit();
  return out;
}

std::string inflate_text(const std::string& deflated, std::uint64_t bytes) {
  std::string out(static_cast<size_t>(bytes), '\0');
  uLongf size = static_cast<uLongf>(bytes);
  if (uncompress(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(deflated.data()),
                 static_cast<uLong>(deflated.size())) != Z_OK ||
      size != bytes) {
    throw std::runtime_error("zlib: a stored result is corrupt");
  }
  return out;
}

SqlJobStore::SqlJobStore(std::unique_ptr<SqlConnection> connection) : db_(std::move(connection)) {}

template <class Fn>
auto SqlJobStore::run(Fn&& fn) -> decltype(fn()) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (int attempt = 0;; ++attempt) {
    try {
      return fn();
    } catch (const SqlTransientError& e) {
      if (attempt >= 120) throw std::runtime_error(std::string("job database: ") + e.what());
      std::this_thread::sleep_for(std::chrono::milliseconds(5 + 10 * (attempt % 5)));
    } catch (const SqlConnectionLost& e) {
      if (attempt >= 120) throw std::runtime_error(std::string("job database unreachable: ") + e.what());
      if (attempt == 0) std::fprintf(stderr, "hexaglide: job database connection lost (%s); reconnecting\n", e.what());
      std::this_thread::sleep_for(std::chrono::milliseconds(attempt < 4 ? 100 : 500));
      try {
        db_->reconnect();
      } catch (const SqlConnectionLost&) {
      }
    }
  }
}

void SqlJobStore::insert_row(const JobRecord& r) {
  db_->query(
      "INSERT INTO jobs (id, kind, state, request, input_hash, seed, created_at, updated_at, owner, parent_id, "
      "shard_index) VALUES ($1, $2, $3, $4, $5, $6, $7, $7, $8, $9, $10) ON CONFLICT (id) DO NOTHING",
      {V::text(r.id), V::text(r.kind), V::text(r.state), V::text(r.request_json), V::text(r.input_hash),
       V::integer_value(static_cast<std::int64_t>(r.seed)), V::text(r.created_at), V::text(r.owner),
       r.parent_id.empty() ? V::null() : V::text(r.parent_id), V::integer_value(r.shard_index)});
}

std::optional<JobRecord> SqlJobStore::select_one(const std::string& where, const std::vector<SqlValue>& params) {
  const auto rows = db_->query(std::string("SELECT ") + kColumns + " FROM jobs WHERE " + where, params);
  if (rows.empty()) return std::nullopt;
  return read_record(rows[0]);
}

int SqlJobStore::mark_interrupted() {
  return run([&] {
    const auto rows = db_->query(
        "UPDATE jobs SET state = 'interrupted', updated_at = $1 WHERE state IN ('queued', 'running') RETURNING id",
        {V::text(utc_now_rfc3339())});
    return static_cast<int>(rows.size());
  });
}

void SqlJobStore::insert(const JobRecord& r) {
  run([&] { insert_row(r); });
}

void SqlJobStore::finish(const std::string& id, const std::string& state, const std::string& result_json,
                         const std::string& error_json) {
  const std::string deflated = result_json.empty() ? std::string() : deflate_text(result_json);
  run([&] {
    db_->query("UPDATE jobs SET state = $2, result = NULL, result_z = $3, result_bytes = $4, error = $5, "
               "updated_at = $6 WHERE id = $1",
               {V::text(id), V::text(state), deflated.empty() ? V::null() : V::blob(deflated),
                V::integer_value(static_cast<std::int64_t>(result_json.size())), V::text(error_json),
                V::text(utc_now_rfc3339())});
  });
}

void SqlJobStore::set_state(const std::string& id, const std::string& state) {
  run([&] {
    db_->query("UPDATE jobs SET state = $2, updated_at = $3 WHERE id = $1",
               {V::text(id), V::text(state), V::text(utc_now_rfc3339())});
  });
}

std::optional<JobRecord> SqlJobStore::get(const std::string& id, const std::string& kind) {
  return run([&] { return select_one("id = $1 AND kind = $2", {V::text(id), V::text(kind)}); });
}

std::optional<JobRecord> SqlJobStore::find(const std::string& id) {
  return run([&] { return select_one("id = $1", {V::text(id)}); });
}

std::vector<JobRecord> SqlJobStore::list(const std::string& kind, const std::string& owner, int limit) {
  return run([&] {
    const auto rows = db_->query(
        "SELECT id, kind, state, '', input_hash, seed, '', '', created_at, updated_at, owner, NULL, result_bytes, "
        "progress, attempts, cancel_requested, lease_owner, parent_id, shard_index, shard_count FROM jobs "
        "WHERE kind = $1 AND owner = $3 ORDER BY created_at DESC LIMIT $2",
        {V::text(kind), V::integer_value(limit), V::text(owner)});
    std::vector<JobRecord> out;
    for (const SqlRow& row : rows) out.push_back(read_record(row));
    return out;
  });
}

int SqlJobStore::count_queued() {
  return run([&] {
    const auto rows = db_->query("SELECT COUNT(*) FROM jobs WHERE state = 'queued' AND parent_id IS NULL");
    return static_cast<int>(integer(rows.at(0), 0));
  });
}

void SqlJobStore::complete(const std::string& id, const std::string& state, const std::string& result_json,
                           const std::string& error_json, double now_s) {
  const std::string deflated = result_json.empty() ? std::string() : deflate_text(result_json);
  const auto rows = db_->query(
      "UPDATE jobs SET state = $2, result = NULL, result_z = $3, result_bytes = $4, error = $5, updated_at = $6, "
      "lease_owner = NULL, lease_expires = NULL WHERE id = $1 RETURNING parent_id",
      {V::text(id), V::text(state), deflated.empty() ? V::null() : V::blob(deflated),
       V::integer_value(static_cast<std::int64_t>(result_json.size())), V::text(error_json),
       V::text(utc_now_rfc3339())});
  if (rows.empty() || !rows[0][0]) return;
  const std::string parent = *rows[0][0];
  if (state == "succeeded") {
    const auto counts = db_->query(
        "UPDATE jobs SET shards_done = shards_done + 1, updated_at = $2 WHERE id = $1 AND state = 'running' "
        "RETURNING shards_done, shard_count",
        {V::text(parent), V::text(utc_now_rfc3339())});
    if (counts.empty()) return;  // the parent already ended (cancelled, failed)
    const std::int64_t done = integer(counts[0], 0), total = integer(counts[0], 1);
    const nlohmann::json progress = {{"fraction", total > 0 ? 0.99 * static_cast<double>(done) / total : 0.0},
                                     {"stage", std::to_string(done) + " of " + std::to_string(total) + " shards done"},
                                     {"best_so_far", nullptr}};
    // The last shard queues the parent again: any worker assembles its result.
    db_->query(done >= total ? "UPDATE jobs SET progress = $2, state = 'queued', attempts = 0 WHERE id = $1"
                             : "UPDATE jobs SET progress = $2 WHERE id = $1",
               {V::text(parent), V::text(progress.dump())});
    return;
  }
  // A shard that failed or was cancelled ends its parent the same way, and its siblings.
  const auto parent_state = db_->query("SELECT state FROM jobs WHERE id = $1", {V::text(parent)});
  if (!parent_state.empty() && (text(parent_state[0], 0) == "running" || text(parent_state[0], 0) == "queued")) {
    complete(parent, state, "", error_json, now_s);
  }
  db_->query("UPDATE jobs SET state = 'cancelled', updated_at = $2 WHERE parent_id = $1 AND state = 'queued'",
             {V::text(parent), V::text(utc_now_rfc3339())});
  db_->query("UPDATE jobs SET cancel_requested = 1 WHERE parent_id = $1 AND state = 'running'", {V::text(parent)});
}

std::optional<JobRecord> SqlJobStore::claim(const std::string& worker, double lease_s, int max_attempts) {
  return run([&]() -> std::optional<JobRecord> {
    Transaction tx(*db_);
    const double now = db_->now_s();
    // Expired leases of jobs that were cancelled meanwhile or have used up their attempts end here.
    const auto ended = db_->query(
        "SELECT id, attempts, lease_owner, cancel_requested FROM jobs WHERE state = 'running' AND lease_expires < $1 "
        "AND (attempts >= $2 OR cancel_requested = 1)" + db_->lock_clause(true),
        {V::real_value(now), V::integer_value(max_attempts)});
    for (const SqlRow& row : ended) {
      if (integer(row, 3) != 0) complete(text(row, 0), "cancelled", "", "", now);
      else complete(text(row, 0), "failed", "", abandoned_problem(static_cast<int>(integer(row, 1)), text(row, 2)), now);
    }
    const auto next = db_->query(
        "SELECT id FROM jobs WHERE state = 'queued' OR (state = 'running' AND lease_expires < $1) "
        "ORDER BY created_at, id LIMIT 1" + db_->lock_clause(true),
        {V::real_value(now)});
    if (next.empty()) {
      tx.commit();
      return std::nullopt;
    }
    const std::string id = text(next[0], 0);
    db_->query("UPDATE jobs SET state = 'running', lease_owner = $2, lease_expires = $3, attempts = attempts + 1, "
               "updated_at = $4 WHERE id = $1",
               {V::text(id), V::text(worker), V::real_value(now + lease_s), V::text(utc_now_rfc3339())});
    std::optional<JobRecord> record = select_one("id = $1", {V::text(id)});
    tx.commit();
    return record;
  });
}

LeaseStatus SqlJobStore::renew(const std::string& id, const std::string& worker, double lease_s,
                               const std::string& progress_json) {
  return run([&] {
    Transaction tx(*db_);
    const double now = db_->now_s();
    const auto rows = db_->query(
        "UPDATE jobs SET lease_expires = $3, progress = $4 WHERE id = $1 AND lease_owner = $2 AND state = 'running' "
        "RETURNING cancel_requested",
        {V::text(id), V::text(worker), V::real_value(now + lease_s), V::text(progress_json)});
    tx.commit();
    LeaseStatus status;
    status.held = !rows.empty();
    status.cancel_requested = status.held && integer(rows[0], 0) != 0;
    return status;
  });
}

bool SqlJobStore::finish_leased(const std::string& id, const std::string& worker, const std::string& state,
                                const std::string& result_json, const std::string& error_json) {
  return run([&] {
    Transaction tx(*db_);
    const auto rows = db_->query("SELECT state, lease_owner FROM jobs WHERE id = $1" + db_->lock_clause(false),
                                 {V::text(id)});
    if (rows.empty() || text(rows[0], 0) != "running" || text(rows[0], 1) != worker) return false;
    complete(id, state, result_json, error_json, db_->now_s());
    tx.commit();
    return true;
  });
}

bool SqlJobStore::split(const std::string& parent_id, const std::string& worker, const std::vector<JobRecord>& shards) {
  return run([&] {
    Transaction tx(*db_);
    const auto rows = db_->query("SELECT state, lease_owner FROM jobs WHERE id = $1" + db_->lock_clause(false),
                                 {V::text(parent_id)});
    if (rows.empty() || text(rows[0], 0) != "running" || text(rows[0], 1) != worker) return false;
    std::int64_t done = 0;
    for (const JobRecord& shard : shards) {
      insert_row(shard);
      if (shard.state != "succeeded") continue;
      // A part the splitting worker has computed already: stored with its result.
      const std::string deflated = deflate_text(shard.result_json);
      db_->query("UPDATE jobs SET result_z = $2, result_bytes = $3 WHERE id = $1",
                 {V::text(shard.id), V::blob(deflated),
                  V::integer_value(static_cast<std::int64_t>(shard.result_json.size()))});
      ++done;
    }
    const auto total = static_cast<std::int64_t>(shards.size());
    const nlohmann::json progress = {{"fraction", 0.99 * static_cast<double>(done) / static_cast<double>(total)},
                                     {"stage", std::to_string(done) + " of " + std::to_string(total) + " shards done"},
                                     {"best_so_far", nullptr}};
    db_->query(std::string("UPDATE jobs SET shard_count = $2, shards_done = $5, lease_owner = NULL, lease_expires = NULL, "
                           "progress = $3, updated_at = $4") +
                   (done >= total ? ", state = 'queued', attempts = 0" : "") + " WHERE id = $1",
               {V::text(parent_id), V::integer_value(total), V::text(progress.dump()), V::text(utc_now_rfc3339()),
                V::integer_value(done)});
    tx.commit();
    return true;
  });
}

std::vector<JobRecord> SqlJobStore::shards_of(const std::string& parent_id) {
  return run([&] {
    const auto rows = db_->query(std::string("SELECT ") + kColumns + " FROM jobs WHERE parent_id = $1 ORDER BY shard_index",
                                 {V::text(parent_id)});
    std::vector<JobRecord> out;
    for (const SqlRow& row : rows) out.push_back(read_record(row));
    return out;
  });
}

CancelRequest SqlJobStore::request_cancel(const std::string& id) {
  return run([&] {
    Transaction tx(*db_);
    const auto rows = db_->query("SELECT state, lease_owner, shard_count FROM jobs WHERE id = $1" + db_->lock_clause(false),
                                 {V::text(id)});
    if (rows.empty()) return CancelRequest::not_active;
    const std::string state = text(rows[0], 0);
    CancelRequest outcome = CancelRequest::not_active;
    if (state == "queued" || (state == "running" && !rows[0][1] && integer(rows[0], 2) > 0)) {
      // Waiting for a worker, or a parent waiting for its shards (held by none): cancelled now.
      complete(id, "cancelled", "", "", db_->now_s());
      db_->query("UPDATE jobs SET state = 'cancelled', updated_at = $2 WHERE parent_id = $1 AND state = 'queued'",
                 {V::text(id), V::text(utc_now_rfc3339())});
      db_->query("UPDATE jobs SET cancel_requested = 1 WHERE parent_id = $1 AND state = 'running'", {V::text(id)});
      outcome = CancelRequest::cancelled;
    } else if (state == "running") {
      db_->query("UPDATE jobs SET cancel_requested = 1 WHERE id = $1", {V::text(id)});
      outcome = CancelRequest::cancelling;
    }
    tx.commit();
    return outcome;
  });
}

std::unique_ptr<JobStore> open_job_store(const std::string& spec, const std::string& data_dir) {
  if (spec.empty() || spec == "sqlite") return open_sqlite_job_store(data_dir);
  if (spec.rfind("sqlite:", 0) == 0) return open_sqlite_job_store(spec.substr(7));
  if (job_store_is_shared(spec)) return open_postgres_job_store(spec);
  throw std::invalid_argument("unknown job store '" + spec +
                              "': expected sqlite, sqlite:DIR or a postgresql://user@host:port/database URI");
}

bool job_store_is_shared(const std::string& spec) {
  return spec.rfind("postgresql://", 0) == 0 || spec.rfind("postgres://", 0) == 0;
}

}  // namespace hexaglide::service
