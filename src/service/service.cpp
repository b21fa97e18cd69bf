// Eigen (through json_reader.hpp) before httplib.h, whose <resolv.h> defines `_res`.
#include "hexaglide/io/json_reader.hpp"
#include "service.hpp"

#include <cstdio>
#include <dirent.h>
#include <filesystem>
#include <malloc.h>
#include <httplib.h>
#include <sys/socket.h>
#include <netinet/in.h>

#include "access_control.hpp"
#include "bounded_thread_pool.hpp"
#include "fronted_server.hpp"
#include "job_kinds.hpp"
#include "job_runner.hpp"
#include "job_store.hpp"
#include "problem.hpp"
#include "routes.hpp"
#include "static_assets.hpp"

namespace hexaglide::service {
namespace {

// cpp-httplib 0.11 listens with a backlog of 5, which makes a burst of connections wait for SYN
// retransmits. Linux lets listen() be called again on the bound socket to enlarge the backlog.
void enlarge_listen_backlog(int port) {
  DIR* dir = opendir("/proc/self/fd");
  if (!dir) return;
  while (dirent* entry = readdir(dir)) {
    const int fd = std::atoi(entry->d_name);
    if (fd <= 2) continue;
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) continue;
    int bound_port = -1;
    if (address.ss_family == AF_INET) bound_port = ntohs(reinterpret_cast<sockaddr_in*>(&address)->sin_port);
    if (address.ss_family == AF_INET6) bound_port = ntohs(reinterpret_cast<sockaddr_in6*>(&address)->sin6_port);
    int accepting = 0;
    socklen_t option_length = sizeof accepting;
    if (bound_port == port && getsockopt(fd, SOL_SOCKET, SO_ACCEPTCONN, &accepting, &option_length) == 0 &&
        accepting) {
      ::listen(fd, 1024);
    }
  }
  closedir(dir);
}

}  // namespace

WorkerOptions worker_options(const ServiceConfig& config) {
  WorkerOptions options;
  options.threads = config.job_workers;
  options.lease_s = config.lease_s;
  options.heartbeat_s = config.lease_s / 5;
  options.max_attempts = config.max_attempts;
  options.shard_candidates = config.shard_candidates;
  return options;
}

Service::Service(ServiceConfig config) : config_(std::move(config)) {
  // A fixed mmap threshold: buffers of 1 MiB and more (results, their compressed forms, request
  // bodies) are mapped and unmapped, instead of glibc raising the threshold after the first big
  // free and keeping later big buffers on a heap that is never given back.
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  // Few malloc arenas: with one per handler thread each keeps its own high-water mark, and the
  // resident size creeps up as more threads happen to serve a large request.
  mallopt(M_ARENA_MAX, 2);
  access_ = std::make_unique<AccessControl>(config_.api_tokens, config_.allowed_hosts, config_.host);
  store_ = open_job_store(config_.job_store, config_.data_dir);
  if (job_store_is_shared(config_.job_store)) {
    // Other processes share the queue: nothing is "interrupted" by this one starting.
    runner_ = std::make_unique<SharedJobRunner>(*store_, config_.max_queued_jobs);
    if (config_.run_workers) workers_ = std::make_unique<JobWorkers>(*store_, service_job_kinds(), worker_options(config_));
  } else {
    interrupted_at_start_ = store_->mark_interrupted();
    runner_ = std::make_unique<LocalJobRunner>(*store_, config_.job_workers, config_.max_queued_jobs);
  }
  FrontedServer::Options front;
  front.limits.request_timeout_s = config_.read_timeout_s;
  front.limits.keep_alive_timeout_s = config_.keep_alive_timeout_s;
  front.limits.max_header_bytes = config_.max_header_bytes;
  front.limits.max_header_count = config_.max_header_count;
  front.limits.payload_max_bytes = config_.payload_max_bytes;
  front.limits.max_unfinished_per_client = config_.max_unfinished_per_client;
  front.handler_threads = config_.http_threads;
  front.write_timeout_s = config_.write_timeout_s;
  front.work_time_limit_s = config_.work_time_limit_s;
  server_ = std::make_unique<FrontedServer>(front);
  httplib::Server& s = *server_;

  // Accepted connections only pass through this pool on their way to the request reader.
  const int queued = config_.max_queued_connections;
  s.new_task_queue = [queued] { return new BoundedThreadPool(2, static_cast<size_t>(queued)); };
  s.set_payload_max_length(config_.payload_max_bytes);
  s.set_keep_alive_timeout(config_.keep_alive_timeout_s);  // what the Keep-Alive header announces
  s.set_keep_alive_max_count(100);
  s.set_tcp_nodelay(true);  // without it, small responses wait ~40 ms for delayed ACKs

  // Framing, limits and UTF-8 of the request line and headers were checked by the request
  // reader before this runs; here, for every route alike: Host and API token.
  const AccessControl& access = *access_;
  s.set_pre_routing_handler([&access](const httplib::Request& req, httplib::Response& res) {
    using R = httplib::Server::HandlerResponse;
    if (const std::optional<AccessRefusal> refusal = access.check(req)) {
      if (refusal->status == 401) res.set_header("WWW-Authenticate", "Bearer");
      send_problem(req, res, refusal->status, refusal->title, refusal->detail);
      return R::Handled;
    }
    return R::Unhandled;
  });

  s.set_exception_handler([](const httplib::Request& req, httplib::Response& res, std::exception_ptr ep) {
    try {
      if (ep) std::rethrow_exception(ep);
    } catch (const io::RequestAbandoned&) {
      res.set_header("Connection", "close");
      send_problem(req, res, 503, "Request abandoned",
                   "the client went away or the request's work time limit passed before it was answered");
      return;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hexaglide serve: %s %s: %s\n", req.method.c_str(), req.path.c_str(), e.what());
    } catch (...) {
      std::fprintf(stderr, "hexaglide serve: %s %s: unknown exception\n", req.method.c_str(), req.path.c_str());
    }
    send_problem(req, res, 500, "Internal error", "the request failed unexpectedly; the server log has the details");
  });

  // Every error without a body of its own (unknown route, 413 from the library, ...) becomes a problem.
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    try {
    const char* title = res.status == 404   ? "Not found"
                        : res.status == 405 ? "Method not allowed"
                        : res.status == 413 ? "Payload too large"
                        : res.status == 414 ? "URI too long"
                        : res.status == 400 ? "Bad request"
                                            : "Error";
    send_problem(req, res, res.status, title,
                 res.status == 404 ? "no resource at " + req.path : std::string(title));
    } catch (...) {
      send_problem(req, res, res.status, "Error", "");
    }
  });

  s.set_default_headers({{"X-Content-Type-Options", "nosniff"}, {"Cache-Control", "no-store"}});
  if (!config_.web_dir.empty() && !std::filesystem::is_directory(config_.web_dir)) {
    throw std::runtime_error("web directory not found: " + config_.web_dir);
  }

  // Handlers capture the context by reference: it lives as long as the server.
  routes_ = std::make_unique<RouteTable>(s);
  context_ = std::make_unique<RouteContext>(RouteContext{config_, *store_, *runner_, *routes_, *access_});
  register_kinematics_routes(*context_);
  register_job_routes(*context_);
  register_motion_routes(*context_);
  register_commissioning_routes(*context_);
  register_recording_routes(*context_);
  // The page's files (issue 14): after the API routes, which match first; compressed once, ETags.
  if (!config_.web_dir.empty()) {
    assets_ = std::make_unique<StaticAssets>(config_.web_dir);
    StaticAssets& assets = *assets_;
    s.Get("/.*", [&assets](const httplib::Request& req, httplib::Response& res) { assets.serve(req, res); });
  }
}

Service::~Service() {
  stop();
  workers_.reset();  // before the store they use
}

int Service::bind() {
  port_ = config_.port == 0 ? server_->bind_to_any_port(config_.host) : (server_->bind_to_port(config_.host, config_.port) ? config_.port : -1);
  if (port_ > 0) enlarge_listen_backlog(port_);
  return port_;
}

const std::vector<RouteEntry>& Service::routes() const { return routes_->entries(); }

void RouteTable::add(const std::string& method, const std::string& openapi_path, httplib::Server::Handler handler) {
  std::string pattern;
  for (size_t i = 0; i < openapi_path.size(); ++i) {
    if (openapi_path[i] == '{') {
      i = openapi_path.find('}', i);
      pattern += "([^/]+)";
    } else {
      if (std::string(".+*?()[]^$|\\").find(openapi_path[i]) != std::string::npos) pattern += '\\';
      pattern += openapi_path[i];
    }
  }
  if (method == "GET") server_.Get(pattern, std::move(handler));
  else if (method == "POST") server_.Post(pattern, std::move(handler));
  else if (method == "DELETE") server_.Delete(pattern, std::move(handler));
  else throw std::logic_error("unsupported method " + method);
  entries_.push_back({method, openapi_path});
}

bool Service::listen() {
  server_->start();
  const bool ok = server_->listen_after_bind();
  server_->shut_down();
  return ok;
}

std::string Service::serve_bytes(const std::string& raw) { return server_->serve_bytes(raw); }

size_t Service::connections_held() const { return server_->connections_held(); }

void Service::stop() {
  if (server_) server_->stop();
}

}  // namespace hexaglide::service
