// The geometric quantities a geometry optimization may change, their bounds, and the geometry they build.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "hexaglide/enum_names.hpp"
#include "hexaglide/kinematics/geometry.hpp"

namespace hexaglide {

// symmetric: three-fold symmetric pairs in the prototype's leg order. Pairs (0, 5), (1, 2), (3, 4)
// are centred at azimuth 90°, −30° and 210° (from the base x axis toward y); leg i sits at
// centre + σ_i·half-angle with σ = (−, +, −, +, −, +) for legs 0..5. Seven variables:
//   base_radius_mm, base_half_angle_deg, base_height_mm       S_i = (r cos θ_i, r sin θ_i, h)
//   platform_radius_mm, platform_half_angle_deg               P_i = (r cos θ_i, r sin θ_i, P_0z)
//   bar_length_mm (all six), home_elevation_mm                (the home pose's z)
// free: every coordinate of every S_i and P_i, every L_i, and the elevation (43 variables):
//   leg<i>.base_anchor_<x|y|z>_mm, leg<i>.platform_joint_<x|y|z>_mm, leg<i>.bar_length_mm (i = 0..5),
//   home_elevation_mm.
// In both, the axes s_i, strokes, IK branch, home x, y and rotation, and (symmetric) the platform
// joints' z come from the start geometry and do not change.
enum class Parameterization { symmetric, free };
template <>
struct EnumNames<Parameterization> {
  static constexpr EnumName<Parameterization> table[] = {
      {Parameterization::symmetric, "symmetric"},
      {Parameterization::free, "free"},
  };
  static constexpr const char* hint = "";
};
const char* to_string(Parameterization parameterization);

struct DesignVariable {
  std::string name;   // as listed above; the unit is in the name (mm or deg)
  double start = 0.0;  // value in the start geometry
  double min = 0.0;    // bounds, same unit; min <= max, both finite
  double max = 0.0;
  bool free = true;    // false: held at `start`
};

struct DesignSpace {
  Parameterization parameterization = Parameterization::symmetric;
  Geometry start;                         // the geometry the search starts from
  std::vector<DesignVariable> variables;  // every variable of the parameterization, order above
  int free_count() const;
  std::vector<int> free_indices() const;  // indices into `variables`
  Eigen::VectorXd start_values() const;   // all variables' start values
};

// Every variable of the parameterization, start values read off `start`, default bounds:
//   symmetric: radii 0.25..2 × start; base half-angle 0..60°, platform half-angle −60..60°;
//              base height fixed; bar length 0.25..2 × start; elevation start ± start bar length.
//   free: S_i and P_i coordinates start ± 50 mm, L_i 0.25..2 × start, elevation as symmetric;
//         all free.
// Throws InvalidInput("/design_space/parameterization", ...) if `symmetric` is asked for and the
// start geometry is not three-fold symmetric in that layout within kSymmetryToleranceMm.
DesignSpace default_design_space(const Geometry& start, Parameterization parameterization);

// The prototype's Table 1 coordinates are rounded to 1 µm; its radii differ by 2 µm.
constexpr double kSymmetryToleranceMm = 0.01;

// The geometry for the given values of all variables (size variables.size(), units as their
// names). Does not validate; a geometry with a non-positive bar length or coincident joints is
// returned as built (the optimizer's constraints keep it away from those).
Geometry design_geometry(const DesignSpace& space, const Eigen::VectorXd& values);

// Index of the variable with this name, −1 if none.
int find_variable(const DesignSpace& space, const std::string& name);

// The bounds rule of one variable: a free variable needs min < max. Throws InvalidInput(pointer,
// "[min, max]", ...); the JSON reader calls it with the pointer of the spec it applied (a group's).
void validate_variable_bounds(const DesignVariable& variable, const std::string& pointer);

// Checks that every bound is finite, min < max for a free variable (validate_variable_bounds), and that at least one
// variable is free (a fixed variable is held at its start value; its bounds are not used). Throws InvalidInput("/design_space/variables/<name>/...", ...).
void validate_design_space(const DesignSpace& space);

}  // namespace hexaglide
