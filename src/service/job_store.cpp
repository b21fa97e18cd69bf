#include "job_store.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <sqlite3.h>
#include <stdexcept>

namespace hexaglide::service {
namespace {

class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      throw std::runtime_error(std::string("sqlite prepare: ") + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("sqlite step: ") + sqlite3_errmsg(db_));
  }
  std::string text(int col) {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
    return p ? std::string(p, static_cast<size_t>(sqlite3_column_bytes(stmt_, col))) : std::string();
  }
  std::int64_t integer(int col) { return sqlite3_column_int64(stmt_, col); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

constexpr const char* kColumns =
    "id, kind, state, request, input_hash, seed, result, error, created_at, updated_at";

JobRecord read_record(Statement& s) {
  JobRecord r;
  r.id = s.text(0);
  r.kind = s.text(1);
  r.state = s.text(2);
  r.request_json = s.text(3);
  r.input_hash = s.text(4);
  r.seed = static_cast<std::uint64_t>(s.integer(5));
  r.result_json = s.text(6);
  r.error_json = s.text(7);
  r.created_at = s.text(8);
  r.updated_at = s.text(9);
  return r;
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

JobStore::JobStore(const std::string& data_dir) {
  std::filesystem::create_directories(data_dir);
  const std::string path = (std::filesystem::path(data_dir) / "jobs.sqlite3").string();
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error("cannot open job database " + path + ": " + msg);
  }
  sqlite3_busy_timeout(db_, 5000);
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=FULL");
  exec(
      "CREATE TABLE IF NOT EXISTS jobs (id TEXT PRIMARY KEY, kind TEXT NOT NULL, state TEXT NOT NULL, "
      "request TEXT NOT NULL, input_hash TEXT NOT NULL, seed INTEGER NOT NULL, result TEXT, error TEXT, "
      "created_at TEXT NOT NULL, updated_at TEXT NOT NULL)");
  exec("CREATE INDEX IF NOT EXISTS jobs_kind_created ON jobs (kind, created_at)");
}

JobStore::~JobStore() { sqlite3_close(db_); }

void JobStore::exec(const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string msg = error ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error(std::string("sqlite: ") + msg);
  }
}

int JobStore::mark_interrupted() {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "UPDATE jobs SET state = 'interrupted', updated_at = ?1 WHERE state IN ('queued', 'running')");
  s.bind(1, utc_now_rfc3339()).step();
  return sqlite3_changes(db_);
}

void JobStore::insert(const JobRecord& r) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "INSERT INTO jobs (id, kind, state, request, input_hash, seed, created_at, updated_at) "
                   "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?7)");
  s.bind(1, r.id).bind(2, r.kind).bind(3, r.state).bind(4, r.request_json).bind(5, r.input_hash);
  s.bind(6, static_cast<std::int64_t>(r.seed)).bind(7, r.created_at).step();
}

void JobStore::finish(const std::string& id, const std::string& state, const std::string& result_json,
                      const std::string& error_json) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "UPDATE jobs SET state = ?2, result = ?3, error = ?4, updated_at = ?5 WHERE id = ?1");
  s.bind(1, id).bind(2, state).bind(3, result_json).bind(4, error_json).bind(5, utc_now_rfc3339()).step();
}

void JobStore::set_state(const std::string& id, const std::string& state) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "UPDATE jobs SET state = ?2, updated_at = ?3 WHERE id = ?1");
  s.bind(1, id).bind(2, state).bind(3, utc_now_rfc3339()).step();
}

std::optional<JobRecord> JobStore::get(const std::string& id, const std::string& kind) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, (std::string("SELECT ") + kColumns + " FROM jobs WHERE id = ?1 AND kind = ?2").c_str());
  s.bind(1, id).bind(2, kind);
  if (!s.step()) return std::nullopt;
  return read_record(s);
}

std::vector<JobRecord> JobStore::list(const std::string& kind, int limit) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement s(db_, "SELECT id, kind, state, '', input_hash, seed, '', '', created_at, updated_at FROM jobs "
                   "WHERE kind = ?1 ORDER BY created_at DESC LIMIT ?2");
  s.bind(1, kind).bind(2, static_cast<std::int64_t>(limit));
  std::vector<JobRecord> out;
  while (s.step()) out.push_back(read_record(s));
  return out;
}

}  // namespace hexaglide::service
