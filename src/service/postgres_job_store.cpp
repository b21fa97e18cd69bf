// The shared job store: PostgreSQL through libpq, for API replicas and workers on many machines.
#include <chrono>
#include <cstdio>
#include <libpq-fe.h>
#include <stdexcept>
#include <string>
#include <thread>

#include "sql_job_store.hpp"

namespace hexaglide::service {
namespace {

constexpr unsigned kByteaOid = 17;

class PostgresConnection : public SqlConnection {
 public:
  explicit PostgresConnection(std::string uri) : uri_(std::move(uri)) {
    // A database that is still starting (compose, Kubernetes) is waited for, about 30 s.
    for (int attempt = 0;; ++attempt) {
      conn_ = PQconnectdb(uri_.c_str());
      if (PQstatus(conn_) == CONNECTION_OK) break;
      const std::string msg = PQerrorMessage(conn_);
      PQfinish(conn_);
      conn_ = nullptr;
      if (attempt >= 60) throw std::runtime_error("cannot connect to the job database: " + msg);
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    query("SET client_min_messages = warning");
    // Several processes may start at once: one creates the schema, the others wait for its lock.
    begin();
    query("SELECT pg_advisory_xact_lock(727716)");
    query("CREATE TABLE IF NOT EXISTS jobs (id TEXT PRIMARY KEY, kind TEXT NOT NULL, state TEXT NOT NULL, "
          "request TEXT NOT NULL, input_hash TEXT NOT NULL, seed BIGINT NOT NULL, result TEXT, error TEXT, "
          "created_at TEXT NOT NULL, updated_at TEXT NOT NULL, owner TEXT NOT NULL DEFAULT 'local', result_z BYTEA, "
          "result_bytes BIGINT NOT NULL DEFAULT 0, progress TEXT, attempts INTEGER NOT NULL DEFAULT 0, "
          "cancel_requested INTEGER NOT NULL DEFAULT 0, lease_owner TEXT, lease_expires DOUBLE PRECISION, "
          "parent_id TEXT, shard_index INTEGER NOT NULL DEFAULT -1, shard_count INTEGER NOT NULL DEFAULT 0, "
          "shards_done INTEGER NOT NULL DEFAULT 0)");
    query("CREATE INDEX IF NOT EXISTS jobs_kind_created ON jobs (kind, created_at)");
    query("CREATE INDEX IF NOT EXISTS jobs_state_created ON jobs (state, created_at)");
    query("CREATE INDEX IF NOT EXISTS jobs_parent ON jobs (parent_id)");
    commit();
  }
  ~PostgresConnection() override {
    if (conn_) PQfinish(conn_);
  }

  std::vector<SqlRow> query(const std::string& sql, const std::vector<SqlValue>& params = {}) override {
    if (!conn_ || PQstatus(conn_) != CONNECTION_OK) throw SqlConnectionLost("not connected");
    std::vector<std::string> texts(params.size());
    std::vector<const char*> values(params.size());
    std::vector<int> lengths(params.size()), formats(params.size());
    for (size_t i = 0; i < params.size(); ++i) {
      const SqlValue& p = params[i];
      switch (p.type) {
        case SqlValue::Type::null: values[i] = nullptr; continue;
        case SqlValue::Type::text: texts[i] = p.bytes; break;
        case SqlValue::Type::blob:
          values[i] = p.bytes.data();
          lengths[i] = static_cast<int>(p.bytes.size());
          formats[i] = 1;  // binary
          continue;
        case SqlValue::Type::integer: texts[i] = std::to_string(p.integer); break;
        case SqlValue::Type::real: {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.17g", p.real);
          texts[i] = buf;
          break;
        }
      }
      values[i] = texts[i].c_str();
      lengths[i] = static_cast<int>(texts[i].size());
    }
    PGresult* res = PQexecParams(conn_, sql.c_str(), static_cast<int>(params.size()), nullptr, values.data(),
                                 lengths.data(), formats.data(), 0);
    const ExecStatusType status = PQresultStatus(res);
    if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
      const std::string msg = PQerrorMessage(conn_);
      const char* state = PQresultErrorField(res, PG_DIAG_SQLSTATE);
      const std::string sqlstate = state ? state : "";
      PQclear(res);
      if (PQstatus(conn_) != CONNECTION_OK) throw SqlConnectionLost(msg);
      // deadlock_detected, serialization_failure: the transaction is run again.
      if (sqlstate == "40P01" || sqlstate == "40001") throw SqlTransientError(msg);
      // The server is shutting down or restarting (admin shutdown, crash recovery): also lost.
      if (msg.find("terminating connection") != std::string::npos ||
          msg.find("the database system is") != std::string::npos) {
        throw SqlConnectionLost(msg);
      }
      throw std::runtime_error("postgresql: " + msg);
    }
    std::vector<SqlRow> rows(static_cast<size_t>(PQntuples(res)));
    const int columns = PQnfields(res);
    for (size_t r = 0; r < rows.size(); ++r) {
      rows[r].resize(static_cast<size_t>(columns));
      for (int c = 0; c < columns; ++c) {
        if (PQgetisnull(res, static_cast<int>(r), c)) continue;
        const char* v = PQgetvalue(res, static_cast<int>(r), c);
        if (PQftype(res, c) == kByteaOid) {
          size_t n = 0;
          unsigned char* bytes = PQunescapeBytea(reinterpret_cast<const unsigned char*>(v), &n);
          if (!bytes) {
            PQclear(res);
            throw std::runtime_error("postgresql: cannot decode a bytea value");
          }
          rows[r][c] = std::string(reinterpret_cast<const char*>(bytes), n);
          PQfreemem(bytes);
        } else {
          rows[r][c] = std::string(v, static_cast<size_t>(PQgetlength(res, static_cast<int>(r), c)));
        }
      }
    }
    PQclear(res);
    return rows;
  }
  void begin() override { query("BEGIN"); }
  void commit() override { query("COMMIT"); }
  void rollback() noexcept override {
    if (conn_ && PQstatus(conn_) == CONNECTION_OK) PQclear(PQexec(conn_, "ROLLBACK"));
  }
  double now_s() override {
    const auto rows = query("SELECT extract(epoch FROM clock_timestamp())::double precision");
    return std::stod(rows.at(0).at(0).value());
  }
  std::string lock_clause(bool skip_locked) const override {
    return skip_locked ? " FOR UPDATE SKIP LOCKED" : " FOR UPDATE";
  }
  void reconnect() override {
    if (!conn_) conn_ = PQconnectdb(uri_.c_str());
    else PQreset(conn_);
    if (PQstatus(conn_) != CONNECTION_OK) throw SqlConnectionLost(PQerrorMessage(conn_));
    std::fprintf(stderr, "hexaglide: job database connection re-established\n");
  }

 private:
  std::string uri_;
  PGconn* conn_ = nullptr;
};

}  // namespace

std::unique_ptr<JobStore> open_postgres_job_store(const std::string& uri) {
  return std::make_unique<SqlJobStore>(std::make_unique<PostgresConnection>(uri));
}

}  // namespace hexaglide::service
