// `hexaglide ik` and `hexaglide fk`: single-pose kinematics.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/kinematics_json.hpp"
#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/kinematics/kinematics.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::cli {
namespace {

const char* kIkHelp =
    "usage: hexaglide ik [--preset NAME | --geometry FILE] --position X,Y,Z [--rotation-deg RX,RY,RZ]\n"
    "                    [--no-stroke-check] [--json]\n"
    "\n"
    "Closed-form inverse kinematics: the joint travel q (mm along each axis from its base anchor)\n"
    "that puts the platform origin at --position (mm, base frame) with R = Rz(rz)Ry(ry)Rx(rx).\n"
    "Also prints the pose's conditioning. Exit code 3 if the pose is unreachable or beyond a stroke.\n";

const char* kFkHelp =
    "usage: hexaglide fk [--preset NAME | --geometry FILE] --q Q1,...,Q6\n"
    "                    [--initial-position X,Y,Z] [--initial-rotation-deg RX,RY,RZ]\n"
    "                    [--max-iterations N] [--json]\n"
    "\n"
    "Forward kinematics by Newton's method from the initial pose (default: the geometry's home).\n"
    "Prints the status, iterations and residual (mm); a pose only if it converged (exit code 3 if not).\n";

void print_conditioning(const Conditioning& c) {
  std::printf("condition number %.3f, horizontal amplification %.3f mm/mm, translational gain %.3f mm/mm\n",
              c.condition_number, c.horizontal_amplification, c.translational_gain);
}

}  // namespace

int ik_command(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--preset", "--geometry", "--position", "--rotation-deg"},
                       {"--json", "--help", "--no-stroke-check"});
  if (print_help_if_asked(args, kIkHelp)) return 0;
  const Geometry geometry = load_geometry(args);
  const auto p = args.get_numbers("--position", 3);
  const auto r = args.has("--rotation-deg") ? args.get_numbers("--rotation-deg", 3) : std::vector<double>{0, 0, 0};
  const Pose X = Pose::from_euler(Vector3(p[0], p[1], p[2]), Vector3(r[0], r[1], r[2]) / kDegPerRad);
  const IkResult ik = inverse_kinematics(geometry, X, !args.has("--no-stroke-check"));
  if (args.has("--json")) {
    nlohmann::json out = io::ik_result_to_json(ik);
    out["pose"] = io::pose_to_json(X);
    if (ik.ok()) out["conditioning"] = io::conditioning_to_json(conditioning(geometry, X, ik.q_mm));
    std::puts(out.dump(2).c_str());
    return ik.ok() ? 0 : 3;
  }
  if (!ik.ok()) {
    std::printf("not reachable: %s\n", describe(*ik.failure).c_str());
    return 3;
  }
  std::printf("q_mm:");
  for (int i = 0; i < kLegCount; ++i) std::printf(" %.9f", ik.q_mm[i]);
  std::printf("\n");
  print_conditioning(conditioning(geometry, X, ik.q_mm));
  return 0;
}

int fk_command(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--preset", "--geometry", "--q", "--initial-position", "--initial-rotation-deg",
                             "--max-iterations"},
                       {"--json", "--help"});
  if (print_help_if_asked(args, kFkHelp)) return 0;
  const Geometry geometry = load_geometry(args);
  const auto q = args.get_numbers("--q", kLegCount);
  JointVector q_mm;
  for (int i = 0; i < kLegCount; ++i) q_mm[i] = q[i];
  Pose start = geometry.home;
  if (args.has("--initial-position")) {
    const auto p = args.get_numbers("--initial-position", 3);
    start.position_B_mm = Vector3(p[0], p[1], p[2]);
  }
  if (args.has("--initial-rotation-deg")) {
    const auto r = args.get_numbers("--initial-rotation-deg", 3);
    start.R_BP = rotation_from_euler(Vector3(r[0], r[1], r[2]) / kDegPerRad);
  }
  FkOptions options;
  options.max_iterations = static_cast<int>(args.get_integer("--max-iterations", options.max_iterations, 1, 1000));
  const FkResult fk = forward_kinematics(geometry, q_mm, start, options);
  if (args.has("--json")) {
    nlohmann::json out = io::fk_result_to_json(fk);
    if (fk.pose) out["conditioning"] = io::conditioning_to_json(conditioning(geometry, *fk.pose, q_mm));
    std::puts(out.dump(2).c_str());
    return fk.pose ? 0 : 3;
  }
  std::printf("status %s after %d iterations, residual %.3g mm\n", to_string(fk.status), fk.iterations,
              fk.residual_mm);
  if (!fk.pose) return 3;
  const Vector3 p = fk.pose->position_B_mm, e = fk.pose->euler_rad() * kDegPerRad;
  std::printf("position_mm: %.9f %.9f %.9f\nrotation_deg: %.9f %.9f %.9f\n", p.x(), p.y(), p.z(), e.x(), e.y(),
              e.z());
  print_conditioning(conditioning(geometry, *fk.pose, q_mm));
  return 0;
}

}  // namespace hexaglide::cli
