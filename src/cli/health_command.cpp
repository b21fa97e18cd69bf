// `hexaglide health`: asks a running service whether it is healthy (for container HEALTHCHECKs).
#include <cstdio>

#include "arguments.hpp"
#include "commands.hpp"
// After the Eigen headers (arguments.hpp): <resolv.h>, included by httplib.h, defines `_res`.
#include <httplib.h>

namespace hexaglide::cli {

int health_command(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--host", "--port", "--timeout-s"}, {"--help"});
  if (args.has("--help")) {
    std::fputs("usage: hexaglide health [--host 127.0.0.1] [--port 8080] [--timeout-s 3]\n"
               "\nGET /api/v1/health on a running `hexaglide serve`; exit code 0 if it answers 200, else 1.\n",
               stdout);
    return 0;
  }
  httplib::Client client(args.get("--host", "127.0.0.1"), static_cast<int>(args.get_integer("--port", 8080, 1, 65535)));
  const auto timeout_s = static_cast<time_t>(args.get_integer("--timeout-s", 3, 1, 600));
  client.set_connection_timeout(timeout_s, 0);
  client.set_read_timeout(timeout_s, 0);
  const auto response = client.Get("/api/v1/health");
  if (!response || response->status != 200) {
    std::fprintf(stderr, "hexaglide health: %s\n",
                 response ? ("status " + std::to_string(response->status)).c_str() : httplib::to_string(response.error()).c_str());
    return 1;
  }
  std::puts(response->body.c_str());
  return 0;
}

}  // namespace hexaglide::cli
