// `hexaglide`: command-line entry point; dispatches to the subcommands.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "hexaglide/invalid_input.hpp"

namespace {

const char* kUsage =
    "hexaglide " HEXAGLIDE_VERSION " - Hexaglide kinematics and tolerance studies\n"
    "\n"
    "usage: hexaglide <command> [options]    (hexaglide <command> --help for its options)\n"
    "\n"
    "commands:\n"
    "  study    Monte Carlo tolerance study and first-order bounds; the paper's Tables 3-6\n"
    "  ik       inverse kinematics of one pose\n"
    "  fk       forward kinematics of one joint vector\n"
    "  geometry validate a geometry and print its JSON (e.g. the paper-prototype preset)\n"
    "  optimize search a design space for the geometry with the least horizontal error\n"
    "  serve    the HTTP design service: REST API under /api/v1, page at /\n"
    "  health   ask a running service whether it is healthy (exit code 0 if so)\n"
    "  motion   one move (joint-interpolated or straight line) and its deviation from the line\n"
    "  spiral   a rectangular spiral search path executed as joint-space moves\n"
    "  map      deviation or conditioning map over a horizontal grid\n"
    "  diagnose a recording against the simulation: calibration and the missing physics\n"
    "  synth    a synthetic recording with hidden geometric errors and effects, and its truth\n"
    "  plan     which poses to measure for a calibration (D-optimal), with the predicted accuracy\n"
    "  register fit a laser tracker's frame and reflectors; write the base-frame recording\n"
    "  compensate corrected joint commands and controller compensation tables from a calibrated model\n"
    "  check    candidate geometries against an accuracy budget (CI gate: exit 0 pass, 1 broken, JUnit XML)\n"
    "  recording assemble: a joint trace and an instrument trace joined into a recording\n"
    "  worker   run jobs from a shared PostgreSQL job store (no HTTP; docs/scaling.md)\n"
    "\n"
    "exit codes: 0 done, 2 bad input (the field, its value and the reason), 70 an internal error (a bug\n"
    "or the machine out of memory); 1 and 3 are each command's own outcomes (see its --help).\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace hexaglide;
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (std::string(argv[1]) == "--version") {
    std::puts(HEXAGLIDE_VERSION);
    return 0;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "study") return cli::study_command(args);
    if (command == "ik") return cli::ik_command(args);
    if (command == "fk") return cli::fk_command(args);
    if (command == "geometry") return cli::geometry_command(args);
    if (command == "optimize") return cli::optimize_command(args);
    if (command == "serve") return cli::serve_command(args);
    if (command == "health") return cli::health_command(args);
    if (command == "motion") return cli::motion_command(args);
    if (command == "spiral") return cli::spiral_command(args);
    if (command == "map") return cli::map_command(args);
    if (command == "diagnose") return cli::diagnose_command(args);
    if (command == "synth") return cli::synth_command(args);
    if (command == "plan") return cli::plan_command(args);
    if (command == "register") return cli::register_command(args);
    if (command == "compensate") return cli::compensate_command(args);
    if (command == "check") return cli::check_command(args);
    if (command == "recording") return cli::recording_command(args);
    if (command == "worker") return cli::worker_command(args);
    std::fprintf(stderr, "hexaglide: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return 2;
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "hexaglide %s: %s (see hexaglide %s --help)\n", command.c_str(), e.message.c_str(),
                 command.c_str());
    return 2;
  } catch (const InvalidInput& e) {
    std::fprintf(stderr, "hexaglide %s: invalid input at '%s': %s (value: %s)\n", command.c_str(),
                 e.pointer().c_str(), e.reason().c_str(), e.value().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexaglide %s: internal error: %s\n", command.c_str(), e.what());
    return cli::kExitInternalError;
  }
}
