// `hexaglide motion`, `hexaglide spiral` and `hexaglide map`: motion quality from the command line.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/motion_json.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::cli {
namespace {

const char* kMotionHelp =
    "usage: hexaglide motion [--preset NAME | --geometry FILE] [--start X,Y,Z] [--start-rotation-deg RX,RY,RZ]\n"
    "                        --goal X,Y,Z [--goal-rotation-deg RX,RY,RZ] [--space joint|task]\n"
    "                        [--blend linear|smoothstep|equal_velocity] [--steps N] [--no-stroke-check]\n"
    "                        [--json]\n"
    "       hexaglide motion --request FILE [--json]\n"
    "\n"
    "One move from --start (default: the geometry's home) to --goal (mm, base frame; rotations in degrees,\n"
    "R = Rz(rz)Ry(ry)Rx(rx)). --space joint (default) interpolates the joints as a point-to-point\n"
    "controller does and solves each sample's platform pose by FK, continuing from the previous sample:\n"
    "  linear          q(s) = (1-s) q0 + s q1\n"
    "  smoothstep      the same with s -> 3s^2 - 2s^3 (same path, zero speed at both ends)\n"
    "  equal_velocity  every joint at the same speed, each stopping when it arrives\n"
    "--space task samples the straight line (and rotation geodesic) and solves the joints by IK.\n"
    "Prints every sample (s, position, distance from the straight start-goal segment, joints) and the\n"
    "largest deviation from the segment: its vector and where along the move. Defaults: --steps 50\n"
    "(intervals; 1..100000), --blend linear. Exit code 3 if the move cannot be made (an unreachable\n"
    "pose or FK not converging), with the reason. --request runs a motion request JSON.\n";

const char* kSpiralHelp =
    "usage: hexaglide spiral [--preset NAME | --geometry FILE] [--center X,Y,Z] [--rotation-deg RX,RY,RZ]\n"
    "                        --step-mm S --max-radius-mm R [--direction ccw|cw]\n"
    "                        [--start-direction +x|+y|-x|-y] [--yaw-deg A]\n"
    "                        [--blend linear|smoothstep|equal_velocity] [--steps-per-leg N]\n"
    "                        [--no-stroke-check] [--json]\n"
    "       hexaglide spiral --request FILE [--json]\n"
    "\n"
    "A rectangular spiral search around --center (default: home) in its horizontal plane: legs of\n"
    "1, 1, 2, 2, 3, 3, ... steps of --step-mm, each turning 90 degrees (--direction ccw, the default,\n"
    "turns left seen from above), the first along --start-direction (default +x) of the spiral frame,\n"
    "which is the base frame turned by --yaw-deg about z. The spiral closes the square |u|, |v| <= m S\n"
    "with m = floor(R / S) rings (4m + 1 legs). Each leg is one joint-space move (--blend, default\n"
    "linear; --steps-per-leg, default 20). Prints the corners, each leg's largest deviation from the\n"
    "ideal spiral and the worst one. Exit code 3 if a corner is unreachable or FK fails.\n";

const char* kMapHelp =
    "usage: hexaglide map --kind deviation|conditioning [--preset NAME | --geometry FILE]\n"
    "                     [--center X,Y,Z] [--rotation-deg RX,RY,RZ] [--half-width-mm W]\n"
    "                     [--grid-step-mm S] [--blend linear|smoothstep|equal_velocity|all]\n"
    "                     [--steps N] [--threads N] [--no-stroke-check] [--json]\n"
    "       hexaglide map --request FILE [--json]\n"
    "\n"
    "A map over the horizontal grid center +- W (x and y, step S) at the center's z and rotation\n"
    "(default: home, W = 30 mm, S = 1 mm: 61 x 61 points).\n"
    "--kind deviation: for every grid point as the goal, the joint-space move from the center (one\n"
    "  per --blend, default all) of --steps intervals (default 50) and its largest deviation from the\n"
    "  straight line. Prints max (and where), mean, and a coarse table of the map.\n"
    "--kind conditioning: at every point the condition number, manipulability, horizontal and\n"
    "  vertical amplification of joint errors, nonlinearity index and joint-line curvature (see\n"
    "  docs/method.md), and the global conditioning index (mean of 1/condition number).\n"
    "--threads 0 (default) uses all cores; the results do not depend on it. --json prints the map\n"
    "JSON (per-point arrays). --request runs a map request JSON.\n";

Pose pose_from(const Arguments& args, const char* position, const char* rotation, const Pose& fallback) {
  if (!args.has(position)) {
    if (args.has(rotation)) throw UsageError{std::string(rotation) + " needs " + position};
    return fallback;
  }
  const auto p = args.get_numbers(position, 3);
  const auto r = args.has(rotation) ? args.get_numbers(rotation, 3) : std::vector<double>{0, 0, 0};
  return Pose::from_euler(Vector3(p[0], p[1], p[2]), Vector3(r[0], r[1], r[2]) / kDegPerRad);
}

double positive_number(const Arguments& args, const char* name, double fallback) {
  if (!args.has(name)) return fallback;
  const double v = args.get_numbers(name, 1)[0];
  if (!(v > 0.0)) throw UsageError{std::string(name) + " " + args.get(name) + ": expected a positive number"};
  return v;
}

JointBlend blend_from(const Arguments& args) {
  return enum_option<JointBlend>(args, "--blend", "linear");
}

void reject_with_request(const Arguments& args, std::initializer_list<const char*> others) {
  for (const char* other : others) {
    if (args.has(other)) throw UsageError{std::string(other) + " cannot be combined with --request"};
  }
}

double elapsed_ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void print_deviation(const char* label, const PathDeviation& d) {
  std::printf("%s %.6f mm at sample %d (s = %.3f, %.3f of the way), vector [%.6f, %.6f, %.6f] mm\n", label,
              d.max_mm, d.sample, d.time_fraction, d.segment_fraction, d.vector_B_mm.x(), d.vector_B_mm.y(),
              d.vector_B_mm.z());
  std::printf("   largest horizontal %.6f mm, vertical %.6f mm, rotation %.6f deg\n", d.max_horizontal_mm,
              d.max_vertical_mm, d.max_rotation_rad * kDegPerRad);
}

// A coarse table of a per-point field over an nx × ny grid (at most 13 × 13 cells shown).
template <class Value>
void print_grid_table(const Workspace& ws, Value value) {
  if (ws.nz != 1 || ws.nx < 2 || ws.ny < 2 || ws.nx * ws.ny != static_cast<int>(ws.poses.size())) return;
  const int sx = std::max(1, (ws.nx - 1) / 12), sy = std::max(1, (ws.ny - 1) / 12);
  std::printf("   %9s", "y \\ x");
  for (int ix = 0; ix < ws.nx; ix += sx) std::printf(" %7.1f", ws.poses[ix].position_B_mm.x());
  std::printf("\n");
  for (int iy = ws.ny - 1; iy >= 0; iy -= sy) {
    std::printf("   %9.1f", ws.poses[iy * ws.nx].position_B_mm.y());
    for (int ix = 0; ix < ws.nx; ix += sx) {
      const double v = value(iy * ws.nx + ix);
      if (std::isfinite(v)) std::printf(" %7.3f", v);
      else std::printf(" %7s", "-");
    }
    std::printf("\n");
  }
}

}  // namespace

int motion_command(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--preset", "--geometry", "--start", "--start-rotation-deg", "--goal",
                             "--goal-rotation-deg", "--space", "--blend", "--steps", "--request"},
                       {"--json", "--help", "--no-stroke-check"});
  if (print_help_if_asked(args, kMotionHelp)) return 0;
  io::MotionRequest request;
  if (args.has("--request")) {
    reject_with_request(args, {"--preset", "--geometry", "--start", "--start-rotation-deg", "--goal",
                               "--goal-rotation-deg", "--space", "--blend", "--steps", "--no-stroke-check"});
    request = io::motion_request_from_json(io::parse_json_text(read_file(args.get("--request"))));
  } else {
    request.geometry = load_geometry(args);
    request.start = pose_from(args, "--start", "--start-rotation-deg", request.geometry.home);
    if (!args.has("--goal")) throw UsageError{"option --goal is required"};
    request.goal = pose_from(args, "--goal", "--goal-rotation-deg", request.geometry.home);
    request.space = enum_option<MoveSpace>(args, "--space", "joint");
    request.options.blend = blend_from(args);
    if (request.space == MoveSpace::task && request.options.blend == JointBlend::equal_velocity) {
      throw UsageError{"--blend equal_velocity applies to joint-space moves only"};
    }
    request.options.steps = static_cast<int>(args.get_integer("--steps", 50, 1, kMaxMotionSteps));
    request.options.check_stroke = !args.has("--no-stroke-check");
  }
  const auto t0 = std::chrono::steady_clock::now();
  const MoveEvaluation e = evaluate_move(request.geometry, request.start, request.goal, request.space, request.options);
  const double wall_ms = elapsed_ms(t0);
  if (args.has("--json")) {
    nlohmann::json out = io::motion_result_to_json(request, e);
    out["wall_ms"] = wall_ms;
    std::puts(out.dump(2).c_str());
    return e.path.ok() ? 0 : 3;
  }
  const Vector3& p0 = request.start.position_B_mm;
  const Vector3& p1 = request.goal.position_B_mm;
  std::printf("hexaglide motion: %s, %s-space %s move, %d steps, [%.3f, %.3f, %.3f] -> [%.3f, %.3f, %.3f] mm "
              "(%.3f mm), %.2f ms\n",
              request.geometry.name.c_str(), to_string(request.space), to_string(request.options.blend),
              request.options.steps, p0.x(), p0.y(), p0.z(), p1.x(), p1.y(), p1.z(), (p1 - p0).norm(), wall_ms);
  std::printf("   %4s %6s %11s %11s %11s %10s   %s\n", "k", "s", "x_mm", "y_mm", "z_mm", "dist_mm", "q_mm (legs 0-5)");
  for (size_t k = 0; k < e.path.samples.size(); ++k) {
    const MotionSample& s = e.path.samples[k];
    const Vector3& p = s.X_BP.position_B_mm;
    std::printf("   %4zu %6.3f %11.5f %11.5f %11.5f %10.6f  ", k, s.time_fraction, p.x(), p.y(), p.z(),
                deviation_from_segment(p, p0, p1).norm());
    for (int i = 0; i < kLegCount; ++i) std::printf(" %9.4f", s.q_mm[i]);
    std::printf("\n");
  }
  if (!e.path.ok()) {
    std::printf("move failed (%s): %s\n", to_string(e.path.failure->status),
                describe(*e.path.failure, request.options.steps).c_str());
    return 3;
  }
  print_deviation("largest deviation from the straight line:", *e.deviation);
  return 0;
}

int spiral_command(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--preset", "--geometry", "--center", "--rotation-deg", "--step-mm", "--max-radius-mm",
                             "--direction", "--start-direction", "--yaw-deg", "--blend", "--steps-per-leg",
                             "--request"},
                       {"--json", "--help", "--no-stroke-check"});
  if (print_help_if_asked(args, kSpiralHelp)) return 0;
  io::SpiralRequest request;
  if (args.has("--request")) {
    reject_with_request(args, {"--preset", "--geometry", "--center", "--rotation-deg", "--step-mm", "--max-radius-mm",
                               "--direction", "--start-direction", "--yaw-deg", "--blend", "--steps-per-leg",
                               "--no-stroke-check"});
    request = io::spiral_request_from_json(io::parse_json_text(read_file(args.get("--request"))));
  } else {
    request.geometry = load_geometry(args);
    request.center = pose_from(args, "--center", "--rotation-deg", request.geometry.home);
    SpiralOptions& o = request.options;
    if (!args.has("--step-mm")) throw UsageError{"option --step-mm is required"};
    if (!args.has("--max-radius-mm")) throw UsageError{"option --max-radius-mm is required"};
    o.step_mm = positive_number(args, "--step-mm", 1.0);
    o.max_radius_mm = positive_number(args, "--max-radius-mm", 5.0);
    if (o.max_radius_mm < o.step_mm) throw UsageError{"--max-radius-mm must be at least --step-mm"};
    o.turn = enum_option<SpiralTurn>(args, "--direction", "ccw");
    o.start = enum_option<SpiralStart>(args, "--start-direction", "+x");
    if (args.has("--yaw-deg")) o.yaw_rad = args.get_numbers("--yaw-deg", 1)[0] / kDegPerRad;
    o.motion.blend = blend_from(args);
    o.motion.steps = static_cast<int>(args.get_integer("--steps-per-leg", 20, 1, kMaxMotionSteps));
    o.motion.check_stroke = !args.has("--no-stroke-check");
  }
  const auto t0 = std::chrono::steady_clock::now();
  const SpiralResult result = spiral_search(request.geometry, request.center, request.options);
  const double wall_ms = elapsed_ms(t0);
  if (args.has("--json")) {
    nlohmann::json out = io::spiral_result_to_json(request, result);
    out["wall_ms"] = wall_ms;
    std::puts(out.dump(2).c_str());
    return result.ok() ? 0 : 3;
  }
  const SpiralOptions& o = request.options;
  std::printf("hexaglide spiral: %s, step %.4g mm, max radius %.4g mm, %s from %s, yaw %.4g deg, %s legs of %d steps;"
              " %zu corners, %.2f ms\n",
              request.geometry.name.c_str(), o.step_mm, o.max_radius_mm, to_string(o.turn), to_string(o.start),
              o.yaw_rad * kDegPerRad, to_string(o.motion.blend), o.motion.steps, result.corners_B_mm.size(), wall_ms);
  std::printf("   %4s %24s %24s %9s %11s %6s\n", "leg", "from_mm (x, y)", "to_mm (x, y)", "length", "max_dev_mm", "at s");
  for (size_t k = 0; k < result.legs.size(); ++k) {
    const Vector3& a = result.corners_B_mm[k];
    const Vector3& b = result.corners_B_mm[k + 1];
    const PathDeviation& d = result.legs[k].deviation;
    std::printf("   %4zu   (%9.4f, %9.4f)   (%9.4f, %9.4f) %9.4f %11.6f %6.3f\n", k, a.x(), a.y(), b.x(), b.y(),
                (b - a).norm(), d.max_mm, d.time_fraction);
  }
  if (result.worst_leg >= 0) {
    std::printf("worst leg %d: ", result.worst_leg);
    print_deviation("largest deviation from the ideal spiral", result.worst);
    const Vector3& p = result.worst.position_B_mm;
    std::printf("   at [%.6f, %.6f, %.6f] mm\n", p.x(), p.y(), p.z());
  }
  if (!result.ok()) {
    std::printf("spiral stopped at leg %d (%s): %s\n", result.failed_leg, to_string(result.failure->status),
                describe(*result.failure, o.motion.steps).c_str());
    return 3;
  }
  return 0;
}

int map_command(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--preset", "--geometry", "--kind", "--center", "--rotation-deg", "--half-width-mm",
                             "--grid-step-mm", "--blend", "--steps", "--threads", "--request"},
                       {"--json", "--help", "--no-stroke-check"});
  if (print_help_if_asked(args, kMapHelp)) return 0;
  io::MapRequest request;
  if (args.has("--request")) {
    reject_with_request(args, {"--preset", "--geometry", "--kind", "--center", "--rotation-deg", "--half-width-mm",
                               "--grid-step-mm", "--blend", "--steps", "--threads", "--no-stroke-check"});
    request = io::map_request_from_json(io::parse_json_text(read_file(args.get("--request"))));
  } else {
    if (!args.has("--kind")) throw UsageError{"option --kind is required (deviation or conditioning)"};
    request.kind = enum_option<io::MapKind>(args, "--kind", "");
    if (request.kind == io::MapKind::conditioning) {
      for (const char* other : {"--blend", "--steps"}) {
        if (args.has(other)) throw UsageError{std::string(other) + " applies to --kind deviation only"};
      }
    }
    request.geometry = load_geometry(args);
    const Pose center = pose_from(args, "--center", "--rotation-deg", request.geometry.home);
    const double half_width_mm = positive_number(args, "--half-width-mm", 30.0);
    const double step_mm = positive_number(args, "--grid-step-mm", 1.0);
    WorkspaceGrid grid;
    const Vector3& c = center.position_B_mm;
    grid.x = {c.x() - half_width_mm, c.x() + half_width_mm, step_mm};
    grid.y = {c.y() - half_width_mm, c.y() + half_width_mm, step_mm};
    grid.z = {c.z(), c.z(), 1.0};
    grid.rotation_rad = center.euler_rad();
    request.workspace = workspace_from_grid(grid);
    request.start = center;
    const int threads = threads_option(args, 0);
    const bool check_stroke = !args.has("--no-stroke-check");
    request.deviation.threads = request.conditioning.threads = threads;
    request.deviation.check_stroke = request.conditioning.check_stroke = check_stroke;
    if (args.has("--blend") && args.get("--blend") != "all") request.deviation.blends = {blend_from(args)};
    request.deviation.steps = static_cast<int>(args.get_integer("--steps", 50, 1, kMaxMotionSteps));
    if (request.kind == io::MapKind::deviation) {
      validate_deviation_map_options(request.deviation, request.workspace.poses.size());
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Workspace& ws = request.workspace;
  if (request.kind == io::MapKind::deviation) {
    const DeviationMap map = deviation_map(request.geometry, request.start, ws, request.deviation);
    const double wall_ms = elapsed_ms(t0);
    if (args.has("--json")) {
      nlohmann::json out = io::deviation_map_to_json(request, map);
      out["wall_ms"] = wall_ms;
      std::puts(out.dump(2).c_str());
      return map.start_failure ? 3 : 0;
    }
    const Vector3& p = request.start.position_B_mm;
    std::printf("hexaglide map --kind deviation: %s, start [%.3f, %.3f, %.3f] mm, %zu goals, %d steps per move, "
                "%.1f ms\n",
                request.geometry.name.c_str(), p.x(), p.y(), p.z(), ws.poses.size(), request.deviation.steps, wall_ms);
    if (map.start_failure) {
      std::printf("start pose unreachable: %s\n", describe(*map.start_failure).c_str());
      return 3;
    }
    for (size_t b = 0; b < map.blends.size(); ++b) {
      const DeviationSummary& s = map.summaries[b];
      std::printf("\n== %s: %d moves, %d failed; mean of the largest deviation %.6f mm, max %.6f mm", to_string(map.blends[b]),
                  s.ok_points + s.failed_points, s.failed_points, s.mean_mm, s.max_mm);
      if (s.max_index >= 0) {
        const Vector3& g = ws.poses[s.max_index].position_B_mm;
        std::printf(" (goal [%.3f, %.3f, %.3f] mm)", g.x(), g.y(), g.z());
      }
      std::printf("\n   largest horizontal %.6f mm, vertical %.6f mm; largest deviation (mm) per goal:\n",
                  s.max_horizontal_mm, s.max_vertical_mm);
      const std::vector<DeviationMapPoint>& points = map.points[b];
      print_grid_table(ws, [&](int k) { return points[k].ok() ? points[k].deviation.max_mm : NAN; });
    }
    return 0;
  }
  const ConditioningMap map = conditioning_map(request.geometry, ws, request.conditioning);
  const double wall_ms = elapsed_ms(t0);
  if (args.has("--json")) {
    nlohmann::json out = io::conditioning_map_to_json(request, map);
    out["wall_ms"] = wall_ms;
    std::puts(out.dump(2).c_str());
    return 0;
  }
  std::printf("hexaglide map --kind conditioning: %s, %zu points (%d reachable), %.1f ms\n",
              request.geometry.name.c_str(), ws.poses.size(), map.reachable_points, wall_ms);
  std::printf("global conditioning index (mean of 1/condition number): %.6f\n", map.global_conditioning_index);
  std::printf("   %-26s %12s %12s %12s\n", "", "min", "mean", "max");
  for (const MotionQualityField& f : kMotionQualityFields) {
    const FieldRange r = field_range(map, f.member);
    std::printf("   %-26s %12.6g %12.6g %12.6g\n", f.name, r.min, r.mean, r.max);
  }
  std::printf("condition number per point:\n");
  print_grid_table(ws, [&](int k) { return map.points[k].ok() ? map.points[k].quality.condition_number : NAN; });
  return 0;
}

}  // namespace hexaglide::cli
