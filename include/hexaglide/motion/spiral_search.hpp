// Rectangular spiral search paths (THT insertion) executed as joint-space moves between corners.
#pragma once

#include <optional>
#include <vector>

#include "hexaglide/enum_names.hpp"
#include "hexaglide/motion/path_deviation.hpp"

namespace hexaglide {

enum class SpiralTurn { counterclockwise, clockwise };  // seen from above (looking down −z of B)
template <>
struct EnumNames<SpiralTurn> {
  static constexpr EnumName<SpiralTurn> table[] = {
      {SpiralTurn::counterclockwise, "ccw"},
      {SpiralTurn::clockwise, "cw"},
  };
  static constexpr const char* hint = "";
};
const char* to_string(SpiralTurn turn);                 // "ccw", "cw"

enum class SpiralStart { plus_u, plus_v, minus_u, minus_v };  // the first leg's direction
template <>
struct EnumNames<SpiralStart> {
  static constexpr EnumName<SpiralStart> table[] = {
      {SpiralStart::plus_u, "+x"},
      {SpiralStart::plus_v, "+y"},
      {SpiralStart::minus_u, "-x"},
      {SpiralStart::minus_v, "-y"},
  };
  static constexpr const char* hint = "(axes of the spiral frame)";
};
const char* to_string(SpiralStart start);                     // "+x", "+y", "-x", "-y"

constexpr int kMaxSpiralLegs = 10000;
constexpr long long kMaxSpiralSamples = 1000000;  // legs × (steps per leg + 1)

// The spiral lies in the plane z = center z, in the spiral frame (u, v): B's (x, y) turned by
// yaw_rad about B's z, with its origin at the center. In units of step_mm, leg k (k = 0, 1, ...)
// has length floor(k/2) + 1 and turns 90° (left for counterclockwise, right for clockwise) from
// the previous leg. Corner k + 1 after leg k lies at Chebyshev radius floor(k/4) + 1. With
// m = floor(max_radius_mm / step_mm) rings, the spiral has 4m full legs (ending at Chebyshev
// radius m) and a final leg of length 2m along the last ring's fourth side, so the outer ring
// closes the square |u|, |v| ≤ m·step_mm. Counterclockwise from +u with m = 1: (0,0) → (1,0) →
// (1,1) → (−1,1) → (−1,−1) → (1,−1). The platform keeps the center pose's rotation.
struct SpiralOptions {
  double step_mm = 1.0;        // > 0: the spacing of the spiral's rings
  double max_radius_mm = 5.0;  // ≥ step_mm: the half-width of the square the spiral covers
  SpiralTurn turn = SpiralTurn::counterclockwise;
  SpiralStart start = SpiralStart::plus_u;
  double yaw_rad = 0.0;  // the spiral frame's rotation about B's z
  // Each leg is one joint-space move (steps, blend, stroke check, FK options as a single move).
  MotionOptions motion;
};

// Throws InvalidInput for non-finite or non-positive step_mm ("/step_mm"), max_radius_mm below
// step_mm or non-finite ("/max_radius_mm"), a non-finite yaw ("/yaw_deg"), more than
// kMaxSpiralLegs legs or kMaxSpiralSamples samples, motion.steps outside 1..kMaxMotionSteps
// ("/steps_per_leg") and bad FK options (as validate_motion_options).
void validate_spiral_options(const SpiralOptions& options);

// The ideal spiral's corners in B (mm), the center first. Throws as validate_spiral_options.
std::vector<Vector3> spiral_corners(const Vector3& center_B_mm, const SpiralOptions& options);

struct SpiralLeg {
  MotionPath path;           // the joint-space move from corner k to corner k + 1
  PathDeviation deviation;   // from the ideal leg (the segment between the two corners)
};

struct SpiralResult {
  std::vector<Vector3> corners_B_mm;  // the ideal spiral
  // The legs that were executed; all corners.size() − 1 when ok. A failed leg is the last
  // entry, with the samples before its failure.
  std::vector<SpiralLeg> legs;
  // The first failure: start_unreachable (the center), goal_unreachable (corner failed_leg + 1),
  // fk_failed (a sample of leg failed_leg). Empty when every leg ran.
  std::optional<MotionFailure> failure;
  int failed_leg = -1;
  // Over all executed legs: the largest deviation from the ideal spiral, its leg (−1 if none).
  int worst_leg = -1;
  PathDeviation worst;
  bool ok() const { return !failure.has_value(); }
};

// Executes the spiral around X_center (its position is the spiral's center, its rotation the
// platform's throughout): IK of every corner, then one joint-space move per leg, the next leg
// starting at the previous corner's joints. The deviation of a leg is measured from its own
// ideal segment. Failures are values; throws only for bad options.
SpiralResult spiral_search(const Geometry& geometry, const Pose& X_center, const SpiralOptions& options);

}  // namespace hexaglide
