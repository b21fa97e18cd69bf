#include "hexaglide/design/design_space.hpp"

#include <cmath>
#include <cstdio>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

// Pair centre azimuth (deg) and side σ of each leg in the symmetric layout.
constexpr double kPairCentreDeg[kLegCount] = {90.0, -30.0, -30.0, 210.0, 210.0, 90.0};
constexpr double kSide[kLegCount] = {-1.0, 1.0, -1.0, 1.0, -1.0, 1.0};

namespace symmetric {
enum : int { base_radius, base_half_angle, base_height, platform_radius, platform_half_angle, bar_length, elevation, count };
}
constexpr const char* kSymmetricNames[symmetric::count] = {
    "base_radius_mm",          "base_half_angle_deg", "base_height_mm", "platform_radius_mm",
    "platform_half_angle_deg", "bar_length_mm",       "home_elevation_mm"};

// Free layout: per leg 7 variables (S x y z, P x y z, L), then the elevation.
constexpr int kPerLeg = 7;
constexpr int kFreeCount = kPerLeg * kLegCount + 1;
constexpr const char* kAxisNames[3] = {"x", "y", "z"};

double wrap_deg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0.0) a += 360.0;
  return a - 180.0;
}

Vector3 on_circle(double radius_mm, double azimuth_deg, double z_mm) {
  const double a = azimuth_deg * kRadPerDeg;
  return {radius_mm * std::cos(a), radius_mm * std::sin(a), z_mm};
}

DesignVariable variable(std::string name, double start, double min, double max, bool free = true) {
  return {std::move(name), start, min, max, free};
}

}  // namespace

const char* to_string(Parameterization p) { return enum_name(p); }

int DesignSpace::free_count() const {
  int n = 0;
  for (const DesignVariable& v : variables) n += v.free ? 1 : 0;
  return n;
}

std::vector<int> DesignSpace::free_indices() const {
  std::vector<int> out;
  for (size_t k = 0; k < variables.size(); ++k) {
    if (variables[k].free) out.push_back(static_cast<int>(k));
  }
  return out;
}

Eigen::VectorXd DesignSpace::start_values() const {
  Eigen::VectorXd v(variables.size());
  for (size_t k = 0; k < variables.size(); ++k) v[k] = variables[k].start;
  return v;
}

DesignSpace default_design_space(const Geometry& start, Parameterization parameterization) {
  DesignSpace space;
  space.parameterization = parameterization;
  space.start = start;
  const double elevation_mm = start.home.position_B_mm.z();
  if (parameterization == Parameterization::symmetric) {
    double base_r = 0.0, base_a = 0.0, base_h = 0.0, platform_r = 0.0, platform_a = 0.0, bar = 0.0;
    for (int i = 0; i < kLegCount; ++i) {
      const Leg& leg = start.legs[i];
      const Vector3& S = leg.base_anchor_B_mm;
      const Vector3& P = leg.platform_joint_P_mm;
      base_r += S.head<2>().norm() / kLegCount;
      base_a += kSide[i] * wrap_deg(std::atan2(S.y(), S.x()) / kRadPerDeg - kPairCentreDeg[i]) / kLegCount;
      base_h += S.z() / kLegCount;
      platform_r += P.head<2>().norm() / kLegCount;
      platform_a += kSide[i] * wrap_deg(std::atan2(P.y(), P.x()) / kRadPerDeg - kPairCentreDeg[i]) / kLegCount;
      bar += leg.bar_length_mm / kLegCount;
    }
    space.variables = {
        variable(kSymmetricNames[symmetric::base_radius], base_r, 0.25 * base_r, 2.0 * base_r),
        variable(kSymmetricNames[symmetric::base_half_angle], base_a, 0.0, 60.0),
        variable(kSymmetricNames[symmetric::base_height], base_h, base_h - bar, base_h + bar, false),
        variable(kSymmetricNames[symmetric::platform_radius], platform_r, 0.25 * platform_r, 2.0 * platform_r),
        variable(kSymmetricNames[symmetric::platform_half_angle], platform_a, -60.0, 60.0),
        variable(kSymmetricNames[symmetric::bar_length], bar, 0.25 * bar, 2.0 * bar),
        variable(kSymmetricNames[symmetric::elevation], elevation_mm, elevation_mm - bar, elevation_mm + bar)};
    // The layout must reproduce the start geometry, or "before" and the search's start differ.
    const Geometry rebuilt = design_geometry(space, space.start_values());
    int worst_leg = 0;
    double worst = 0.0;
    const char* what = "base anchor";
    for (int i = 0; i < kLegCount; ++i) {
      const double d[3] = {(rebuilt.legs[i].base_anchor_B_mm - start.legs[i].base_anchor_B_mm).norm(),
                           (rebuilt.legs[i].platform_joint_P_mm - start.legs[i].platform_joint_P_mm).norm(),
                           std::abs(rebuilt.legs[i].bar_length_mm - start.legs[i].bar_length_mm)};
      const char* names[3] = {"base anchor", "platform joint", "bar length"};
      for (int k = 0; k < 3; ++k) {
        if (!(d[k] <= worst)) {
          worst = d[k];
          worst_leg = i;
          what = names[k];
        }
      }
    }
    if (!(worst <= kSymmetryToleranceMm)) {
      throw InvalidInput("/design_space/parameterization", "symmetric",
                         "the start geometry is not three-fold symmetric in the prototype's leg order: leg " +
                             std::to_string(worst_leg) + "'s " + what + " is " + value_text(worst) +
                             " mm from the best symmetric layout (tolerance 0.01 mm); use the free parameterization");
    }
    return space;
  }
  for (int i = 0; i < kLegCount; ++i) {
    const Leg& leg = start.legs[i];
    const std::string prefix = "leg" + std::to_string(i) + ".";
    for (int c = 0; c < 3; ++c) {
      const double s = leg.base_anchor_B_mm[c];
      space.variables.push_back(variable(prefix + "base_anchor_" + kAxisNames[c] + "_mm", s, s - 50.0, s + 50.0));
    }
    for (int c = 0; c < 3; ++c) {
      const double p = leg.platform_joint_P_mm[c];
      space.variables.push_back(variable(prefix + "platform_joint_" + kAxisNames[c] + "_mm", p, p - 50.0, p + 50.0));
    }
    const double L = leg.bar_length_mm;
    space.variables.push_back(variable(prefix + "bar_length_mm", L, 0.25 * L, 2.0 * L));
  }
  double bar = 0.0;
  for (const Leg& leg : start.legs) bar += leg.bar_length_mm / kLegCount;
  space.variables.push_back(variable("home_elevation_mm", elevation_mm, elevation_mm - bar, elevation_mm + bar));
  return space;
}

Geometry design_geometry(const DesignSpace& space, const Eigen::VectorXd& v) {
  Geometry g = space.start;
  if (space.parameterization == Parameterization::symmetric) {
    for (int i = 0; i < kLegCount; ++i) {
      Leg& leg = g.legs[i];
      leg.base_anchor_B_mm = on_circle(v[symmetric::base_radius],
                                       kPairCentreDeg[i] + kSide[i] * v[symmetric::base_half_angle],
                                       v[symmetric::base_height]);
      leg.platform_joint_P_mm = on_circle(v[symmetric::platform_radius],
                                          kPairCentreDeg[i] + kSide[i] * v[symmetric::platform_half_angle],
                                          space.start.legs[0].platform_joint_P_mm.z());
      leg.bar_length_mm = v[symmetric::bar_length];
    }
    g.home.position_B_mm.z() = v[symmetric::elevation];
    return g;
  }
  for (int i = 0; i < kLegCount; ++i) {
    Leg& leg = g.legs[i];
    for (int c = 0; c < 3; ++c) {
      leg.base_anchor_B_mm[c] = v[kPerLeg * i + c];
      leg.platform_joint_P_mm[c] = v[kPerLeg * i + 3 + c];
    }
    leg.bar_length_mm = v[kPerLeg * i + 6];
  }
  g.home.position_B_mm.z() = v[kFreeCount - 1];
  return g;
}

int find_variable(const DesignSpace& space, const std::string& name) {
  for (size_t k = 0; k < space.variables.size(); ++k) {
    if (space.variables[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

void validate_variable_bounds(const DesignVariable& v, const std::string& pointer) {
  if (v.free && !(v.min < v.max)) {
    throw InvalidInput(pointer, "[" + value_text(v.min) + ", " + value_text(v.max) + "]",
                       "a free variable needs min < max (fix it instead to hold it at one value)");
  }
}

void validate_design_space(const DesignSpace& space) {
  const size_t expected = space.parameterization == Parameterization::symmetric ? symmetric::count : kFreeCount;
  if (space.variables.size() != expected) {
    throw InvalidInput("/design_space/variables", std::to_string(space.variables.size()),
                       std::string("the ") + to_string(space.parameterization) + " parameterization has " +
                           std::to_string(expected) + " variables");
  }
  for (const DesignVariable& v : space.variables) {
    const std::string pointer = "/design_space/variables/" + v.name;
    if (!std::isfinite(v.start)) throw InvalidInput(pointer, value_text(v.start), "start value must be finite");
    if (!std::isfinite(v.min)) throw InvalidInput(pointer + "/min", value_text(v.min), "bound must be finite");
    if (!std::isfinite(v.max)) throw InvalidInput(pointer + "/max", value_text(v.max), "bound must be finite");
    validate_variable_bounds(v, pointer);
  }
  if (space.free_count() == 0) {
    throw InvalidInput("/design_space/variables", "all fixed", "at least one design variable must be free");
  }
}

}  // namespace hexaglide
