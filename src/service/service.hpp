// The HTTP design service: configuration, set-up of routes and hardening, run and stop.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace httplib {
class Server;
}

namespace hexaglide::service {

class JobStore;
class JobRunner;
class JobWorkers;
class AccessControl;
class FrontedServer;
class StaticAssets;
struct RouteContext;
class RouteTable;

struct RouteEntry {
  std::string method;
  std::string openapi_path;
};

struct ServiceConfig {
  std::string host = "127.0.0.1";
  int port = 8080;              // 0: any free port (see Service::port())
  int http_threads = 32;        // connection-serving threads (an idle connection holds one ~1 s)
  int max_queued_connections = 512;  // accepted, waiting for a thread; beyond: kernel backlog
  std::string data_dir = "hexaglide-data";  // jobs.sqlite3 lives here
  std::string web_dir;          // static page served at /, empty: none
  std::string openapi_path;     // api/openapi.yaml served at /api/v1/openapi.yaml, empty: none
  int job_workers = 1;          // jobs run one at a time by default; each study uses all cores
  int max_queued_jobs = 16;     // beyond this POST gets 503 with Retry-After
  size_t payload_max_bytes = 8u << 20;
  int keep_alive_timeout_s = 1;
  int read_timeout_s = 10;      // the whole request (line, headers, body) must arrive within this
  int write_timeout_s = 5;
  int max_json_depth = 64;
  // Hardening (docs/security.md): every request, whatever its route, passes these.
  size_t max_header_count = 100;              // beyond: 431
  size_t max_header_bytes = 16384;            // request line + headers; beyond: 431
  size_t max_unfinished_per_client = 64;      // requests still arriving from one address; beyond: oldest 429
  double work_time_limit_s = 60;              // parsing and synchronous work of one request
  size_t max_result_bytes = 64u << 20;        // a job whose result would be larger is refused at POST (422)
  std::vector<std::string> api_tokens;        // bearer tokens; required when host is not loopback
  std::vector<std::string> allowed_hosts;     // Host names answered; empty: see AccessControl
  // The job store (issue 16): "" or "sqlite" (data_dir/jobs.sqlite3, this process only) or a
  // postgresql:// URI shared by API replicas and workers (docs/scaling.md).
  std::string job_store;
  bool run_workers = true;      // shared store: job_workers threads of this process claim jobs
  double lease_s = 15;          // shared store: a worker's lease on a job, renewed every lease_s / 5
  int max_attempts = 3;         // shared store: claims of a job before it fails as abandoned
  int shard_candidates = 32;    // shared store: evaluations with more candidates run as shards
};

class Service {
 public:
  // Opens the job store (marking jobs left queued or running by a previous process as
  // interrupted) and registers every route. Throws std::runtime_error if the data dir fails.
  explicit Service(ServiceConfig config);
  ~Service();  // only after listen() has returned; running jobs end as interrupted

  // Binds; returns the bound port, or -1 (address in use, permission).
  int bind();
  // Serves until stop(); returns false if the server could not listen.
  bool listen();
  void stop();
  int port() const { return port_; }
  int interrupted_at_start() const { return interrupted_at_start_; }
  // Every API route, as (method, OpenAPI path).
  const std::vector<RouteEntry>& routes() const;
  // One request as raw bytes through every check, the routing and the error handling, in this
  // thread, without a socket; returns the response bytes (the HTTP fuzz target drives this).
  std::string serve_bytes(const std::string& raw);
  size_t connections_held() const;

 private:
  ServiceConfig config_;
  std::unique_ptr<JobStore> store_;
  std::unique_ptr<JobRunner> runner_;
  std::unique_ptr<JobWorkers> workers_;  // a shared store's workers in this process
  std::unique_ptr<RouteTable> routes_;
  std::unique_ptr<RouteContext> context_;
  std::unique_ptr<AccessControl> access_;
  std::unique_ptr<StaticAssets> assets_;  // the page (web_dir), when set
  std::unique_ptr<FrontedServer> server_;
  int port_ = -1;
  int interrupted_at_start_ = 0;
};

}  // namespace hexaglide::service
