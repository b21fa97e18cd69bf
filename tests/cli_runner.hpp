// Test support: run the built `hexaglide` binary and capture its exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace hexaglide::test {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// A fresh path in the test's temporary directory.
inline std::string temp_path(const std::string& stem) {
  static int counter = 0;
  return ::testing::TempDir() + "hexaglide_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) +
         "_" + stem;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Runs `hexaglide <args>` (HEXAGLIDE_CLI_PATH; args pass through the shell: keep them free of quotes).
// `shell_prefix` runs before it in the same shell, e.g. "ulimit -v 300000; " to limit its memory.
inline CliRun run_cli(const std::string& args, const std::string& shell_prefix = "") {
  const std::string out_path = temp_path("stdout"), err_path = temp_path("stderr");
  const std::string command = shell_prefix + "'" + HEXAGLIDE_CLI_PATH + "' " + args + " >'" + out_path + "' 2>'" +
                              err_path + "' </dev/null";
  const int status = std::system(command.c_str());
  CliRun run;
  if (status != -1 && WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  else if (status != -1 && WIFSIGNALED(status)) run.exit_code = 128 + WTERMSIG(status);
  run.out = slurp(out_path);
  run.err = slurp(err_path);
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  return run;
}

inline std::string describe(const CliRun& r) {
  return "exit " + std::to_string(r.exit_code) + "\n--- stdout:\n" + r.out + "\n--- stderr:\n" + r.err;
}

}  // namespace hexaglide::test
