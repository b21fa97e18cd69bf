// `hexaglide worker`: claims jobs from a shared (PostgreSQL) job store and runs them; no HTTP.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "../service/job_kinds.hpp"
#include "../service/job_runner.hpp"
#include "../service/job_store.hpp"
#include "../service/service.hpp"
#include "arguments.hpp"
#include "commands.hpp"

namespace hexaglide::cli {
namespace {

std::atomic<bool> stop_requested{false};

void on_signal(int) { stop_requested.store(true); }

const char* kHelp =
    "usage: hexaglide worker [--job-store postgresql://USER@HOST:PORT/DB] [--threads N] [--name NAME]\n"
    "                        [--lease-s S] [--max-attempts N] [--shard-candidates N]\n"
    "\n"
    "Claims queued jobs from a shared job store (default: $HEXAGLIDE_JOB_STORE) and runs them,\n"
    "N at a time (default 1), until SIGINT/SIGTERM. It holds each job under a lease of S seconds\n"
    "(default 15) renewed every S/5 s with its progress; a job whose worker dies is claimed again by\n"
    "another one after its lease runs out, at most N times (default 3), then it fails with the reason.\n"
    "Evaluations with more than --shard-candidates candidates (default 32) are split into shards that\n"
    "any worker runs; the result is assembled when all are done. On SIGTERM running jobs are given\n"
    "back at once. See docs/scaling.md.\n";

}  // namespace

int worker_command(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--job-store", "--threads", "--name", "--lease-s", "--max-attempts", "--shard-candidates"},
                       {"--help"});
  if (args.has("--help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  std::string spec = args.get("--job-store", "");
  if (spec.empty()) {
    if (const char* env = std::getenv("HEXAGLIDE_JOB_STORE")) spec = env;
  }
  if (!service::job_store_is_shared(spec)) {
    throw UsageError{"--job-store (or HEXAGLIDE_JOB_STORE) must be a postgresql:// URI shared with the API servers"};
  }
  service::ServiceConfig config;
  config.job_workers = static_cast<int>(args.get_integer("--threads", 1, 1, 64));
  config.lease_s = static_cast<double>(args.get_integer("--lease-s", 15, 1, 3600));
  config.max_attempts = static_cast<int>(args.get_integer("--max-attempts", 3, 1, 100));
  config.shard_candidates = static_cast<int>(args.get_integer("--shard-candidates", 32, 1, 4096));
  service::WorkerOptions options = service::worker_options(config);
  options.name = args.get("--name", service::default_worker_name());
  std::unique_ptr<service::JobStore> store;
  try {
    store = service::open_job_store(spec, "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexaglide worker: %s\n", e.what());
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::printf("hexaglide worker: %s claiming jobs (%d at a time, lease %.0f s)\n", options.name.c_str(),
              options.threads, options.lease_s);
  std::fflush(stdout);
  long finished = 0, lost = 0;
  {
    service::JobWorkers workers(*store, service::service_job_kinds(), options);
    while (!stop_requested.load()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    finished = workers.finished();
    lost = workers.lost();
  }
  std::printf("hexaglide worker: stopped (%ld jobs finished, %ld leases lost)\n", finished, lost);
  return 0;
}

}  // namespace hexaglide::cli
