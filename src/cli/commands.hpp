// The `hexaglide` subcommands; each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace hexaglide::cli {

// The exit code of an internal error, for every command (sysexits' EX_SOFTWARE): a bug or an
// exhausted resource (memory), never bad input (2) nor a command's own outcome (1, 3), so that a CI
// can tell "the design fails its budget" from "the check could not run".
constexpr int kExitInternalError = 70;

int study_command(const std::vector<std::string>& args);
int ik_command(const std::vector<std::string>& args);
int fk_command(const std::vector<std::string>& args);
int geometry_command(const std::vector<std::string>& args);
int optimize_command(const std::vector<std::string>& args);
int serve_command(const std::vector<std::string>& args);
int health_command(const std::vector<std::string>& args);
int motion_command(const std::vector<std::string>& args);
int spiral_command(const std::vector<std::string>& args);
int map_command(const std::vector<std::string>& args);
int diagnose_command(const std::vector<std::string>& args);
int synth_command(const std::vector<std::string>& args);
// commissioning (issue 13)
int plan_command(const std::vector<std::string>& args);
int register_command(const std::vector<std::string>& args);
int compensate_command(const std::vector<std::string>& args);
int check_command(const std::vector<std::string>& args);
int recording_command(const std::vector<std::string>& args);
// shared job store workers (issue 16)
int worker_command(const std::vector<std::string>& args);


}  // namespace hexaglide::cli
