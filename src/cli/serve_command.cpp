// `hexaglide serve`: the HTTP design service (REST API under /api/v1 and the page at /).
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <optional>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "../service/access_control.hpp"
#include "../service/job_store.hpp"
#include "../service/service.hpp"
#include "arguments.hpp"
#include "commands.hpp"

namespace hexaglide::cli {
namespace {

service::Service* running_service = nullptr;

void on_signal(int) {
  if (running_service) running_service->stop();
}

// Beside the executable: <prefix>/bin/hexaglide → <prefix>/<relative>; build/hexaglide → <repo>/<relative>.
std::string installed_path(const std::string& relative) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  for (const auto& base : {exe.parent_path().parent_path(), exe.parent_path()}) {
    const auto candidate = base / relative;
    if (std::filesystem::exists(candidate)) return candidate.string();
  }
  return "";
}

const char* kHelp =
    "usage: hexaglide serve [--host 127.0.0.1] [--port 8080] [--threads N] [--data-dir DIR]\n"
    "                       [--web-dir DIR] [--job-workers N] [--max-queued-jobs N]\n"
    "                       [--token-file FILE] [--allowed-hosts NAME,...]\n"
    "                       [--job-store sqlite | postgresql://...] [--no-worker] [--lease-s S]\n"
    "                       [--max-attempts N] [--shard-candidates N]\n"
    "\n"
    "Serves the REST API under /api/v1 (contract: /api/v1/openapi.yaml) and the page at /.\n"
    "Jobs (studies, evaluations) are kept in DIR/jobs.sqlite3 (default ./hexaglide-data): finished\n"
    "results survive a restart; jobs that were queued or running are reported as interrupted.\n"
    "--port 0 picks a free port. Binds to 127.0.0.1 unless --host says otherwise. Stops on SIGINT/SIGTERM.\n"
    "API tokens (bearer, one per line in --token-file, else $HEXAGLIDE_API_TOKEN_FILE or $HEXAGLIDE_API_TOKEN)\n"
    "are required on every /api/ route but /api/v1/health when set, and must be set for a non-loopback --host.\n"
    "--allowed-hosts: Host names answered (default on loopback: localhost,127.0.0.1,::1; '*': any).\n"
    "--job-store (or $HEXAGLIDE_JOB_STORE): a postgresql:// URI shares the jobs with other servers and\n"
    "`hexaglide worker` processes; --job-workers threads of this server claim jobs unless --no-worker\n"
    "(an API-only replica). Lease, attempts and shards as for `hexaglide worker` (docs/scaling.md).\n";

}  // namespace

int serve_command(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--host", "--port", "--threads", "--data-dir", "--web-dir", "--job-workers",
                             "--max-queued-jobs", "--token-file", "--allowed-hosts", "--job-store", "--lease-s",
                             "--max-attempts", "--shard-candidates"},
                       {"--help", "--no-worker"});
  if (print_help_if_asked(args, kHelp)) return 0;
  service::ServiceConfig config;
  config.host = args.get("--host", config.host);
  config.port = static_cast<int>(args.get_integer("--port", config.port, 0, 65535));
  config.http_threads = static_cast<int>(args.get_integer("--threads", config.http_threads, 1, 1024));
  config.data_dir = args.get("--data-dir", config.data_dir);
  config.web_dir = args.has("--web-dir") ? args.get("--web-dir") : installed_path("web");
  config.openapi_path = installed_path("api/openapi.yaml");
  config.job_workers = static_cast<int>(args.get_integer("--job-workers", config.job_workers, 1, 64));
  config.max_queued_jobs = static_cast<int>(args.get_integer("--max-queued-jobs", config.max_queued_jobs, 1, 100000));

  // The shared job store (issue 16).
  config.job_store = args.get("--job-store", "");
  if (config.job_store.empty()) {
    if (const char* env = std::getenv("HEXAGLIDE_JOB_STORE")) config.job_store = env;
  }
  config.run_workers = !args.has("--no-worker");
  config.lease_s = static_cast<double>(args.get_integer("--lease-s", 15, 1, 3600));
  config.max_attempts = static_cast<int>(args.get_integer("--max-attempts", config.max_attempts, 1, 100));
  config.shard_candidates = static_cast<int>(args.get_integer("--shard-candidates", config.shard_candidates, 1, 4096));
  if (args.has("--no-worker") && !service::job_store_is_shared(config.job_store)) {
    throw UsageError{"--no-worker needs a shared --job-store postgresql://...: with SQLite nobody else runs the jobs"};
  }

  std::string hosts = args.get("--allowed-hosts", "");
  if (hosts.empty()) {
    if (const char* env = std::getenv("HEXAGLIDE_ALLOWED_HOSTS")) hosts = env;
  }
  for (size_t b = 0; b < hosts.size();) {
    size_t e = hosts.find(',', b);
    if (e == std::string::npos) e = hosts.size();
    if (e > b) config.allowed_hosts.push_back(hosts.substr(b, e - b));
    b = e + 1;
  }
  std::optional<service::Service> holder;
  try {
    config.api_tokens = service::load_api_tokens(args.get("--token-file", ""));
    holder.emplace(config);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "hexaglide serve: --job-store: %s\n", e.what());
    return 2;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "hexaglide serve: %s\n", e.what());
    return 2;
  }
  service::Service& server = *holder;
  if (server.bind() < 0) {
    std::fprintf(stderr, "hexaglide serve: cannot listen on %s:%d\n", config.host.c_str(), config.port);
    return 1;
  }
  running_service = &server;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::printf("hexaglide serve: listening on http://%s:%d/ (data in %s%s)\n", config.host.c_str(), server.port(),
              config.data_dir.c_str(),
              server.interrupted_at_start() > 0
                  ? (", " + std::to_string(server.interrupted_at_start()) + " jobs marked interrupted").c_str()
                  : "");
  std::fflush(stdout);
  const bool ok = server.listen();
  running_service = nullptr;
  std::printf("hexaglide serve: stopped\n");
  return ok ? 0 : 1;
}

}  // namespace hexaglide::cli
