// Durability: `hexaglide serve` killed with SIGKILL and started again on the same data dir
// still serves finished results and reports the interrupted job as interrupted.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include "api/test_server.hpp"

using nlohmann::json;

namespace {

// The CLI server as a child process; the port is read from its "listening on" line.
class ServerProcess {
 public:
  explicit ServerProcess(const std::string& data_dir) {
    int out[2];
    if (pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      close(out[1]);
      execl(HEXAGLIDE_CLI_PATH, HEXAGLIDE_CLI_PATH, "serve", "--port", "0", "--data-dir", data_dir.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    FILE* stream = fdopen(out[0], "r");
    char line[512];
    if (stream && std::fgets(line, sizeof line, stream)) {
      first_line_ = line;
      const char* p = std::strstr(line, "http://127.0.0.1:");
      if (p) port_ = std::atoi(p + std::strlen("http://127.0.0.1:"));
    }
    if (stream) std::fclose(stream);
  }
  ~ServerProcess() { kill_hard(); }
  void kill_hard() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
    }
  }
  int port() const { return port_; }
  const std::string& first_line() const { return first_line_; }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(30, 0);
    return c;
  }
  json get(const std::string& path) const {
    auto r = client().Get(path.c_str());
    return r ? json::parse(r->body) : json();
  }

 private:
  pid_t pid_ = -1;
  int port_ = -1;
  std::string first_line_;
};

json study(int samples) {
  return {{"preset", "paper-prototype"},
          {"tolerances", {{"bar_length_mm", 0.2}}},
          {"workspace", {{"grid", {{"x_mm", {{"min", -30}, {"max", 30}, {"step", 5}}},
                                   {"y_mm", {{"min", -30}, {"max", 30}, {"step", 5}}},
                                   {"z_mm", {{"min", 278.256}, {"max", 278.256}}}}}}},
          {"samples_per_pose", samples},
          {"seed", 11}};
}

}  // namespace

TEST(Restart, FinishedResultsSurviveKillAndInterruptedJobsSaySo) {
  const auto data = hexaglide::test::fresh_temp_dir("hexaglide-restart");
  std::string done_location, long_location;
  json done_result;
  {
    ServerProcess server(data.string());
    ASSERT_GT(server.port(), 0) << server.first_line();
    EXPECT_NE(server.first_line().find("127.0.0.1"), std::string::npos);  // loopback by default
    auto small = server.client().Post("/api/v1/studies", study(5).dump(), "application/json");
    ASSERT_TRUE(small);
    ASSERT_EQ(small->status, 202);
    done_location = small->get_header_value("Location");
    json status;
    for (int i = 0; i < 1000; ++i) {
      status = server.get(done_location);
      if (status["state"] == "succeeded") break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(status["state"], "succeeded");
    done_result = status["result"];
    auto big = server.client().Post("/api/v1/studies", study(500000).dump(), "application/json");
    ASSERT_EQ(big->status, 202);
    long_location = big->get_header_value("Location");
    for (int i = 0; i < 1000 && server.get(long_location)["state"] != "running"; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(server.get(long_location)["state"], "running");
    server.kill_hard();  // kill -9: no chance to clean up
  }
  {
    ServerProcess server(data.string());
    ASSERT_GT(server.port(), 0) << server.first_line();
    EXPECT_NE(server.first_line().find("1 jobs marked interrupted"), std::string::npos) << server.first_line();
    const json finished = server.get(done_location);
    EXPECT_EQ(finished["state"], "succeeded");
    EXPECT_EQ(finished["result"], done_result);
    const json interrupted = server.get(long_location);
    EXPECT_EQ(interrupted["state"], "interrupted");
    EXPECT_EQ(interrupted["request"], study(500000));  // the submitted work is kept, to resubmit
    EXPECT_FALSE(interrupted.contains("result"));
    const json list = server.get("/api/v1/studies");
    EXPECT_EQ(list["jobs"].size(), 2u);
  }
  std::filesystem::remove_all(data);
}
