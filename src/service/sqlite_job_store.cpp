// The embedded job store: one SQLite file, the default for a single `hexaglide serve`.
#include <chrono>
#include <filesystem>
#include <sqlite3.h>
#include <stdexcept>

#include "sql_job_store.hpp"

namespace hexaglide::service {
namespace {

class SqliteConnection : public SqlConnection {
 public:
  explicit SqliteConnection(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                        nullptr) != SQLITE_OK) {
      const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw std::runtime_error("cannot open job database " + path + ": " + msg);
    }
    sqlite3_busy_timeout(db_, 5000);
    query("PRAGMA journal_mode=WAL");
    query("PRAGMA synchronous=FULL");
    query("CREATE TABLE IF NOT EXISTS jobs (id TEXT PRIMARY KEY, kind TEXT NOT NULL, state TEXT NOT NULL, "
          "request TEXT NOT NULL, input_hash TEXT NOT NULL, seed INTEGER NOT NULL, result TEXT, error TEXT, "
          "created_at TEXT NOT NULL, updated_at TEXT NOT NULL)");
    query("CREATE INDEX IF NOT EXISTS jobs_kind_created ON jobs (kind, created_at)");
    // Columns added later; a database from an earlier version gains them (its jobs belong to "local").
    const char* added[][2] = {{"owner", "TEXT NOT NULL DEFAULT 'local'"},
                              {"result_z", "BLOB"},
                              {"result_bytes", "INTEGER NOT NULL DEFAULT 0"},
                              {"progress", "TEXT"},
                              {"attempts", "INTEGER NOT NULL DEFAULT 0"},
                              {"cancel_requested", "INTEGER NOT NULL DEFAULT 0"},
                              {"lease_owner", "TEXT"},
                              {"lease_expires", "REAL"},
                              {"parent_id", "TEXT"},
                              {"shard_index", "INTEGER NOT NULL DEFAULT -1"},
                              {"shard_count", "INTEGER NOT NULL DEFAULT 0"},
                              {"shards_done", "INTEGER NOT NULL DEFAULT 0"}};
    const auto columns = query("PRAGMA table_info(jobs)");
    for (const auto& [name, type] : added) {
      bool present = false;
      for (const SqlRow& c : columns) present = present || c[1].value_or("") == name;
      if (!present) query(std::string("ALTER TABLE jobs ADD COLUMN ") + name + " " + type);
    }
    query("CREATE INDEX IF NOT EXISTS jobs_state_created ON jobs (state, created_at)");
    query("CREATE INDEX IF NOT EXISTS jobs_parent ON jobs (parent_id)");
  }
  ~SqliteConnection() override { sqlite3_close(db_); }

  std::vector<SqlRow> query(const std::string& sql, const std::vector<SqlValue>& params = {}) override {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
      throw std::runtime_error(std::string("sqlite prepare: ") + sqlite3_errmsg(db_));
    }
    struct Finalize {
      sqlite3_stmt* s;
      ~Finalize() { sqlite3_finalize(s); }
    } finalize{stmt};
    for (size_t i = 0; i < params.size(); ++i) {
      const int index = sqlite3_bind_parameter_index(stmt, ("$" + std::to_string(i + 1)).c_str());
      if (index == 0) continue;
      const SqlValue& p = params[i];
      switch (p.type) {
        case SqlValue::Type::null: sqlite3_bind_null(stmt, index); break;
        case SqlValue::Type::text:
          sqlite3_bind_text(stmt, index, p.bytes.data(), static_cast<int>(p.bytes.size()), SQLITE_TRANSIENT);
          break;
        case SqlValue::Type::blob:
          sqlite3_bind_blob(stmt, index, p.bytes.data(), static_cast<int>(p.bytes.size()), SQLITE_TRANSIENT);
          break;
        case SqlValue::Type::integer: sqlite3_bind_int64(stmt, index, p.integer); break;
        case SqlValue::Type::real: sqlite3_bind_double(stmt, index, p.real); break;
      }
    }
    std::vector<SqlRow> rows;
    for (;;) {
      const int rc = sqlite3_step(stmt);
      if (rc == SQLITE_DONE) break;
      if (rc != SQLITE_ROW) throw std::runtime_error(std::string("sqlite step: ") + sqlite3_errmsg(db_));
      SqlRow row(static_cast<size_t>(sqlite3_column_count(stmt)));
      for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
        const int type = sqlite3_column_type(stmt, c);
        if (type == SQLITE_NULL) continue;
        const void* p = type == SQLITE_BLOB ? sqlite3_column_blob(stmt, c) : sqlite3_column_text(stmt, c);
        row[c] = std::string(static_cast<const char*>(p), static_cast<size_t>(sqlite3_column_bytes(stmt, c)));
      }
      rows.push_back(std::move(row));
    }
    return rows;
  }
  void begin() override { query("BEGIN IMMEDIATE", {}); }
  void commit() override { query("COMMIT", {}); }
  void rollback() noexcept override { sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr); }
  double now_s() override {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  }
  // BEGIN IMMEDIATE already holds the database's one write lock.
  std::string lock_clause(bool) const override { return ""; }
  void reconnect() override {}

 private:
  sqlite3* db_ = nullptr;
};

}  // namespace

std::unique_ptr<JobStore> open_sqlite_job_store(const std::string& data_dir) {
  std::filesystem::create_directories(data_dir);
  const std::string path = (std::filesystem::path(data_dir) / "jobs.sqlite3").string();
  return std::make_unique<SqlJobStore>(std::make_unique<SqliteConnection>(path));
}

}  // namespace hexaglide::service
