// The open grid of the discovery dictionary (grid_families.hpp): the coverage audit, the generic
// matched-filter pre-scan over every gap cell, its second order (a signal times a gain: a sign, a
// covariate or its square, a change point in stop order) and the term of a cell.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <iterator>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hexaglide/diagnosis/geometry_signal_families.hpp"
#include "hexaglide/diagnosis/grid_families.hpp"
#include "hexaglide/diagnosis/signal_families.hpp"
#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/number_text.hpp"

namespace hexaglide {

const char* to_string(GridTargetKind t) {
  switch (t) {
    case GridTargetKind::joint: return "joint";
    case GridTargetKind::joint_all: return "all_joints";
    case GridTargetKind::dimension: return "dimension";
    case GridTargetKind::dimension_all: return "all_legs_dimension";
    case GridTargetKind::translation: return "translation";
    case GridTargetKind::platform_rotation: return "platform_rotation";
    case GridTargetKind::instrument_rotation: return "instrument_rotation";
  }
  return "joint";
}

const char* to_string(GridDimension d) {
  switch (d) {
    case GridDimension::base_radial: return "base_radial";
    case GridDimension::base_tangential: return "base_tangential";
    case GridDimension::axis_tilt_1: return "axis_tilt_t1";
    case GridDimension::axis_tilt_2: return "axis_tilt_t2";
    case GridDimension::platform_x: return "platform_joint_x";
    case GridDimension::platform_y: return "platform_joint_y";
    case GridDimension::platform_z: return "platform_joint_z";
    case GridDimension::bar_length: return "bar_length";
  }
  return "base_radial";
}

const char* to_string(GridSignal s) {
  switch (s) {
    case GridSignal::time: return "time";
    case GridSignal::stop: return "stop_index";
    case GridSignal::temperature: return "temperature";
    case GridSignal::load: return "load";
    case GridSignal::pose: return "pose";
    case GridSignal::move_sign: return "move_sign";
    case GridSignal::move_size: return "move";
    case GridSignal::leg_force: return "leg_force";
    case GridSignal::direction: return "direction";
    case GridSignal::reversal_travel: return "reversal_travel";
    case GridSignal::travel: return "travel";
    case GridSignal::usage: return "usage";
  }
  return "time";
}

const char* to_string(GridShape s) {
  switch (s) {
    case GridShape::linear: return "linear";
    case GridShape::quadratic: return "quadratic";
    case GridShape::sine: return "sine";
    case GridShape::step: return "step";
    case GridShape::ramp: return "ramp";
    case GridShape::bump: return "bump";
    case GridShape::saturating: return "saturating";
  }
  return "linear";
}

const char* to_string(GridGain g) {
  switch (g) {
    case GridGain::none: return "none";
    case GridGain::sign_or_linear: return "linear";
    case GridGain::quadratic: return "quadratic";
    case GridGain::from_stop: return "from_stop";
    case GridGain::until_stop: return "until_stop";
  }
  return "none";
}

namespace {

using S = GridShape;
using G = GridSignal;

bool one_of(S s, std::initializer_list<S> list) { return std::find(list.begin(), list.end(), s) != list.end(); }

// The coverage of one leg's joint (discovery_dictionary.hpp, local_bases.hpp, time_onset_families.hpp,
// the library): `all` for the all-legs (common_) forms.
bool joint_covered(bool all, G signal, S shape) {
  switch (signal) {
    case G::travel: return one_of(shape, {S::linear, S::quadratic, S::step, S::ramp, S::bump}) || (!all && shape == S::sine);
    case G::direction: return true;  // backlash, common_dead_band
    case G::reversal_travel: return one_of(shape, {S::saturating, S::step, S::ramp, S::bump});
    case G::usage: return one_of(shape, {S::saturating, S::step, S::ramp, S::bump});
    case G::leg_force: return shape == S::linear;  // compliance, common_compliance
    case G::load: return one_of(shape, {S::linear, S::step, S::ramp, S::bump, S::saturating});
    case G::temperature: return one_of(shape, {S::linear, S::step, S::ramp, S::bump});
    case G::time: return one_of(shape, {S::linear, S::saturating, S::step, S::ramp, S::bump});
    case G::stop: return shape == S::step && !all;  // leg_step_in_order
    case G::pose: return one_of(shape, {S::step, S::ramp, S::bump});
    case G::move_sign:
    case G::move_size: return false;
  }
  return false;
}

// A leg's geometric dimension (geometry_signal_families.hpp, dimension_along_travel, single_bar_growth).
bool dimension_covered(bool all, GridDimension d, G signal, S shape) {
  const bool bar = d == GridDimension::bar_length;
  if (signal == G::travel) {
    if (bar) return one_of(shape, {S::linear, S::quadratic});
    if (d == GridDimension::base_radial || d == GridDimension::base_tangential) return shape == S::quadratic;
    return false;
  }
  if (all) {
    // bar_growth, base_radius_growth, platform_radius_growth (temperature, time), bar onsets in time
    const bool grows = bar || d == GridDimension::base_radial || d == GridDimension::platform_x || d == GridDimension::platform_y;
    if (signal == G::temperature) return grows && shape == S::linear;
    if (signal == G::time) return (grows && one_of(shape, {S::linear, S::saturating})) || (bar && one_of(shape, {S::step, S::ramp}));
    return false;
  }
  if (bar) return (signal == G::temperature || signal == G::time) && shape == S::linear;  // single_bar_growth
  switch (signal) {
    case G::direction: return true;
    case G::reversal_travel: return shape == S::saturating;
    case G::temperature:
    case G::leg_force:
    case G::time:
    case G::usage: return shape == S::linear;
    default: return false;
  }
}

// The measured position along one axis: the platform's or the instrument's zero (the pose sites
// of discovery_dictionary.hpp, local_bases.hpp, time_onset_families.hpp).
bool translation_covered(int axis, G signal, S shape) {
  switch (signal) {
    case G::time: return true;  // drift, periodic_in_time, bump_in_time, onsets, local shapes
    case G::stop: return shape == S::step;  // instrument_frame_step
    case G::temperature: return one_of(shape, {S::step, S::ramp, S::bump});
    // platform_sag_under_load is along z only; the instrument's local shapes of the load on x, y, z
    case G::load: return one_of(shape, {S::step, S::ramp, S::bump, S::saturating}) || (axis == 2 && shape == S::linear);
    case G::pose: return one_of(shape, {S::linear, S::quadratic, S::sine, S::step, S::ramp, S::bump});
    case G::move_sign: return true;   // platform_play_with_move_direction
    case G::move_size: return shape == S::linear;  // measurement_lag
    default: return false;
  }
}

// The platform's or the instrument frame's rotation (rotation_families.hpp, local_bases.hpp).
bool rotation_covered(bool platform, G signal, S shape) {
  switch (signal) {
    case G::time: return one_of(shape, {S::linear, S::saturating, S::sine, S::step, S::ramp}) || (platform && shape == S::bump);
    case G::temperature: return shape == S::linear || (platform && one_of(shape, {S::step, S::ramp, S::bump}));
    case G::load:
    case G::pose: return one_of(shape, {S::linear, S::step}) || (platform && one_of(shape, {S::ramp, S::bump}));
    case G::move_sign: return true;
    case G::move_size: return one_of(shape, {S::linear, S::step});
    default: return false;
  }
}

}  // namespace

bool grid_cell_covered(GridTargetKind target, int index, GridSignal signal, int, GridShape shape) {
  switch (target) {
    case GridTargetKind::joint: return joint_covered(false, signal, shape);
    case GridTargetKind::joint_all: return joint_covered(true, signal, shape);
    case GridTargetKind::dimension: return dimension_covered(false, static_cast<GridDimension>(index), signal, shape);
    case GridTargetKind::dimension_all: return dimension_covered(true, static_cast<GridDimension>(index), signal, shape);
    case GridTargetKind::translation: return translation_covered(index, signal, shape);
    case GridTargetKind::platform_rotation: return rotation_covered(true, signal, shape);
    case GridTargetKind::instrument_rotation: return rotation_covered(false, signal, shape);
  }
  return false;
}

bool grid_product_covered(GridTargetKind target, int, GridSignal a, int a_index, GridSignal b, int, GridGain gain) {
  const bool change = gain == GridGain::from_stop || gain == GridGain::until_stop;
  const bool plain = gain == GridGain::sign_or_linear;
  auto either = [&](G x, G y) { return plain && ((a == x && b == y) || (a == y && b == x)); };
  switch (target) {
    case GridTargetKind::joint:
    case GridTargetKind::joint_all: {
      // signal_product (direction, load, time, travel P1 pairwise), dead_band_along_travel
      // (direction × travel), compliance_along_travel (force × travel), thermal_along_travel
      // (temperature × travel), direction_times_usage (local_bases.hpp).
      for (G x : {G::direction, G::load, G::time, G::travel}) {
        for (G y : {G::direction, G::load, G::time, G::travel}) {
          if (x != y && either(x, y)) return true;
        }
      }
      return either(G::leg_force, G::travel) || either(G::temperature, G::travel) || either(G::direction, G::usage);
    }
    case GridTargetKind::translation:
    case GridTargetKind::platform_rotation:
    case GridTargetKind::instrument_rotation:
      // The pose products (a pose component times the load or the temperature response).
      if (a == G::pose && plain && (b == G::load || b == G::temperature)) return true;
      // The measurement lag's part (measurement_lag_families.hpp): with the load, the temperature,
      // and a step from one stop on, read along the last move of the same component.
      if (target == GridTargetKind::translation && a == G::move_size && a_index < 3 &&
          ((plain && (b == G::load || b == G::temperature)) || (change && b == G::stop)))
        return true;
      return false;
    case GridTargetKind::dimension:
    case GridTargetKind::dimension_all: return false;
  }
  return false;
}

namespace {

bool per_leg(G s) {
  return s == G::leg_force || s == G::direction || s == G::reversal_travel || s == G::travel || s == G::usage;
}

}  // namespace

std::string grid_product_coverage_table() {
  struct Row {
    const char* name;
    GridTargetKind kind;
    int index;
  };
  const Row rows[] = {{"leg i joint", GridTargetKind::joint, 0},
                      {"all joints", GridTargetKind::joint_all, 0},
                      {"leg i dimension (each)", GridTargetKind::dimension, 0},
                      {"all legs dimension (each)", GridTargetKind::dimension_all, 0},
                      {"platform / instrument x, y, z", GridTargetKind::translation, 0},
                      {"platform rx, ry, rz", GridTargetKind::platform_rotation, 0},
                      {"instrument frame rx, ry, rz", GridTargetKind::instrument_rotation, 0}};
  struct Column {
    const char* name;
    G signal;
    GridGain gain;
  };
  const Column columns[] = {{"× direction (sign)", G::direction, GridGain::sign_or_linear},
                            {"× sign of a move", G::move_sign, GridGain::sign_or_linear},
                            {"× load", G::load, GridGain::sign_or_linear},
                            {"× load²", G::load, GridGain::quadratic},
                            {"× temperature", G::temperature, GridGain::sign_or_linear},
                            {"× temperature²", G::temperature, GridGain::quadratic},
                            {"from / until a change point", G::stop, GridGain::from_stop}};
  const std::pair<G, char> signals[] = {{G::time, 't'},     {G::stop, 'o'},          {G::temperature, 'T'},
                                        {G::load, 'L'},     {G::pose, 'p'},          {G::move_sign, 's'},
                                        {G::move_size, 'm'}, {G::leg_force, 'f'},    {G::direction, 'd'},
                                        {G::reversal_travel, 'r'}, {G::travel, 'q'}, {G::usage, 'u'}};
  std::string out = "| target \\ gain B |";
  for (const Column& c : columns) out += std::string(" ") + c.name + " |";
  out += "\n|---|";
  for (size_t k = 0; k < std::size(columns); ++k) out += "---|";
  out += "\n";
  for (const Row& r : rows) {
    const bool leg_row = r.kind == GridTargetKind::joint || r.kind == GridTargetKind::dimension;
    out += std::string("| ") + r.name + " |";
    for (const Column& c : columns) {
      if (per_leg(c.signal) && !leg_row) {
        out += " — |";
        continue;
      }
      std::string covered, scanned;
      for (const auto& [a, letter] : signals) {
        if (per_leg(a) && !leg_row) continue;
        if (a == c.signal && a != G::move_sign) continue;  // one signal (the sign of another component's move is another)
        if (c.signal == G::stop && (a == G::time || a == G::stop)) continue;
        const bool cov = grid_product_covered(r.kind, r.index, a, 0, c.signal, 0, c.gain) &&
                         (c.signal != G::stop || grid_product_covered(r.kind, r.index, a, 0, c.signal, 0, GridGain::until_stop));
        (cov ? covered : scanned) += letter;
      }
      out += " " + (covered.empty() ? std::string("·") : covered) + " / **" + (scanned.empty() ? std::string("·") : scanned) + "** |";
    }
    out += "\n";
  }
  return out;
}

namespace {

constexpr int kMinStops = 50;
constexpr double kGate = 40.0;
constexpr double kCollinear = 0.995;  // |Pearson r| of time and stop order above which the order is not scanned
constexpr double kSameColumn = 0.98;  // |cos| of two targets' columns above which they are one column
constexpr int kCoveredKept = 3;   // the strongest covered readings a gap cell must add to
constexpr int kGapsJudged = 300;  // the strongest gap cells judged beyond them
constexpr int kProductsJudged = 60;  // the strongest product cells judged beyond their factors
constexpr int kDimensionCount = 8;
const char* const kAxis[6] = {"x", "y", "z", "rx", "ry", "rz"};

// The dimension's direction in the parameter space (geometric_parameters.hpp): the geometry
// family's (geometry_dimension_direction), and the bar's length.
ParameterVector dimension_direction(const Geometry& g, int leg, GridDimension d) {
  switch (d) {
    case GridDimension::base_radial: return geometry_dimension_direction(g, leg, GeometryDimension::base_radial);
    case GridDimension::base_tangential: return geometry_dimension_direction(g, leg, GeometryDimension::base_tangential);
    case GridDimension::axis_tilt_1: return geometry_dimension_direction(g, leg, GeometryDimension::axis_tilt_1);
    case GridDimension::axis_tilt_2: return geometry_dimension_direction(g, leg, GeometryDimension::axis_tilt_2);
    case GridDimension::platform_x: return geometry_dimension_direction(g, leg, GeometryDimension::platform_x);
    case GridDimension::platform_y: return geometry_dimension_direction(g, leg, GeometryDimension::platform_y);
    case GridDimension::platform_z: return geometry_dimension_direction(g, leg, GeometryDimension::platform_z);
    case GridDimension::bar_length: break;
  }
  ParameterVector v = ParameterVector::Zero();
  v[param::bar_length + leg] = 1.0;
  return v;
}

// A signal's value at every stop (the leg's for a per-leg signal); empty where the recording lacks it.
std::vector<double> signal_series(const EffectSignals& s, G sig, int index, double lag_s, int leg, const Vector6& home) {
  const int n = s.stop_count();
  std::vector<double> x;
  const bool has_time = static_cast<int>(s.time_s.size()) == n;
  switch (sig) {
    case G::time:
      if (has_time) for (int k = 0; k < n; ++k) x.push_back((s.time_s[k] - s.time_s[0]) / 3600.0);
      break;
    case G::stop:
      for (int k = 0; k < n; ++k) x.push_back(k);
      break;
    case G::temperature:
      if (static_cast<int>(s.temperature_C.size()) == n && n > 0) {
        x = lag_s > 0.0 && has_time ? first_order_lag(s.temperature_C, s.time_s, lag_s) : s.temperature_C;
        const double x0 = x[0];
        for (double& v : x) v -= x0;
      }
      break;
    case G::load:
      if (static_cast<int>(s.load_N.size()) == n) x = s.load_N;
      break;
    case G::pose:
    case G::move_sign:
    case G::move_size:
      if (static_cast<int>(s.nominal_poses.size()) == n) {
        for (int k = 0; k < n; ++k) {
          const double now = s.nominal_poses[k].components()[index];
          if (sig == G::pose) {
            x.push_back(now);
            continue;
          }
          const double d = now - (k > 0 ? s.nominal_poses[k - 1].components()[index] : home[index]);
          x.push_back(sig == G::move_size ? d : (d > 1e-9 ? 1.0 : (d < -1e-9 ? -1.0 : 0.0)));
        }
      }
      break;
    case G::leg_force:
      if (static_cast<int>(s.load_N.size()) == n && static_cast<int>(s.force_per_load.size()) == n) {
        for (int k = 0; k < n; ++k) x.push_back(s.force_per_load[k][leg] * s.load_N[k]);
      }
      break;
    case G::direction:
      if (static_cast<int>(s.history.direction.size()) == n) for (int k = 0; k < n; ++k) x.push_back(s.history.direction[k][leg]);
      break;
    case G::reversal_travel:
      if (static_cast<int>(s.history.travel_since_reversal_mm.size()) == n) {
        for (int k = 0; k < n; ++k) x.push_back(s.history.travel_since_reversal_mm[k][leg]);
      }
      break;
    case G::travel:
      for (int k = 0; k < n; ++k) x.push_back(s.q_mm[k][leg]);
      break;
    case G::usage: {
      double a = 0.0;
      for (int k = 0; k < n; ++k) {
        if (k > 0) a += std::abs(s.q_mm[k][leg] - s.q_mm[k - 1][leg]);
        x.push_back(a);
      }
      break;
    }
  }
  return x;
}

double shape_value(S shape, double x, double lo, double hi, double c, double w, bool cosine = false) {
  switch (shape) {
    case S::linear: return x;
    case S::quadratic: {
      const double u = 2.0 * (x - lo) / (hi - lo) - 1.0;
      return u * u;
    }
    case S::sine: {
      const double phase = 2.0 * M_PI * (x - lo) / c;
      return cosine ? std::cos(phase) : std::sin(phase);
    }
    case S::step: {
      const double z = (x - c) / w;
      const double t = 1.0 - 2.0 / (std::exp(2.0 * std::abs(z)) + 1.0);
      return z < 0.0 ? -t : t;
    }
    case S::ramp: {
      const double z = (x - c) / w;
      return w * (z > 0.0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z)));
    }
    case S::bump: {
      const double z = (x - c) / w;
      return std::exp(-z * z);
    }
    case S::saturating: return 1.0 - std::exp(-(x - lo) / c);
  }
  return x;
}

struct ShapeSpec {
  S shape;
  double c, w;
  int constants;
};

// The shapes scanned along a signal spanning lo..hi (a sign: the linear shape only).
std::vector<ShapeSpec> shape_grid(double lo, double hi, bool sign_like) {
  std::vector<ShapeSpec> out = {{S::linear, 0.0, 0.0, 0}};
  const double range = hi - lo;
  if (sign_like || !(range > 0.0)) return out;
  out.push_back({S::quadratic, 0.0, 0.0, 0});
  for (double cycles : {1.0, 2.0, 3.0, 4.0, 6.0, 8.0}) out.push_back({S::sine, range / cycles, 0.0, 1});
  for (double w : {0.03, 0.12}) {
    for (int j = 0; j < 7; ++j) {
      const double c = lo + range * (0.125 + 0.125 * j);
      out.push_back({S::step, c, w * range, 2});
      out.push_back({S::ramp, c, w * range, 2});
    }
  }
  for (double w : {0.04, 0.1}) {
    for (int j = 0; j < 9; ++j) out.push_back({S::bump, lo + range * (0.1 + 0.1 * j), w * range, 2});
  }
  for (double f : {0.05, 0.15, 0.5, 1.5}) out.push_back({S::saturating, f * range, 0.0, 1});
  return out;
}

struct Target {
  GridTargetKind kind;
  int leg;    // joint, dimension; −1 otherwise
  int index;  // dimension, axis
};

// The target's column in the measured pose at one stop (the all-legs targets: every leg's, summed).
Vector6 target_column(const Target& t, const ParameterJacobian& J, const std::vector<ParameterVector>& dirs,
                      const Vector3& lever_mm) {
  Vector6 a = Vector6::Zero();
  switch (t.kind) {
    case GridTargetKind::joint: a = J.col(param::joint_offset + t.leg); break;
    case GridTargetKind::joint_all:
      for (int i = 0; i < kLegCount; ++i) a += J.col(param::joint_offset + i);
      break;
    case GridTargetKind::dimension:
    case GridTargetKind::dimension_all:
      // The directions are sparse (one to three parameters): J's columns weighted.
      for (int i = 0; i < kLegCount; ++i) {
        if (t.kind == GridTargetKind::dimension && i != t.leg) continue;
        const ParameterVector& d = dirs[i * kDimensionCount + t.index];
        for (int p = 0; p < param::count; ++p) {
          if (d[p] != 0.0) a += J.col(p) * d[p];
        }
      }
      break;
    case GridTargetKind::translation: a[t.index] = 1.0; break;
    case GridTargetKind::platform_rotation: a[3 + t.index] = 1.0; break;
    case GridTargetKind::instrument_rotation: {
      const Vector3 dp = Vector3::Unit(t.index).cross(lever_mm);
      for (int c = 0; c < 3; ++c) a[c] = dp[c];
      a[3 + t.index] = 1.0;
      break;
    }
  }
  return a;
}

// One scanned series: the signal, its leg (−1: recording-wide) and its values at the scanned stops.
struct Series {
  G signal;
  int index;
  double lag_s;
  int leg;
  std::vector<double> x;
};

// One column of the scan: its series, its shape and whether it is a sine's cosine half.
struct Column {
  int series;
  ShapeSpec spec;
  bool cosine;
  double lo, hi;
};

}  // namespace

std::vector<GridCell> grid_candidates(const EffectSignals& s, const Geometry& g, int count, int product_count) {
  const int n = s.stop_count();
  if (count <= 0 || static_cast<int>(s.geometry_residual.size()) != n || static_cast<int>(s.nominal_poses.size()) != n) return {};
  std::vector<int> stops;
  for (int k = 0; k < n; ++k) {
    if (s.geometry_residual[k].head<3>().allFinite()) stops.push_back(k);
  }
  const int m = static_cast<int>(stops.size());
  if (m < kMinStops) return {};
  // The residual's scale per kind (position, rotation): its variance about the mean.
  Vector6 mean = Vector6::Zero();
  Eigen::Matrix<double, 6, 1> seen = Eigen::Matrix<double, 6, 1>::Zero();
  for (int k : stops) {
    for (int c = 0; c < 6; ++c) {
      if (std::isfinite(s.geometry_residual[k][c])) {
        mean[c] += s.geometry_residual[k][c];
        seen[c] += 1.0;
      }
    }
  }
  for (int c = 0; c < 6; ++c) mean[c] = seen[c] > 0 ? mean[c] / seen[c] : 0.0;
  double var_p = 0.0, var_r = 0.0, n_r = 0.0;
  for (int k : stops) {
    for (int c = 0; c < 6; ++c) {
      const double r = s.geometry_residual[k][c];
      if (!std::isfinite(r)) continue;
      (c < 3 ? var_p : var_r) += (r - mean[c]) * (r - mean[c]);
      if (c >= 3) n_r += 1.0;
    }
  }
  var_p /= 3.0 * m;
  const bool rotations = n_r >= 3.0 * kMinStops;
  var_r = rotations ? var_r / n_r : 0.0;
  if (!(var_p > 0.0)) return {};

  // The targets.
  std::vector<Target> targets;
  for (int i = 0; i < kLegCount; ++i) targets.push_back({GridTargetKind::joint, i, 0});
  targets.push_back({GridTargetKind::joint_all, -1, 0});
  for (int i = 0; i < kLegCount; ++i) {
    for (int d = 0; d < kDimensionCount; ++d) targets.push_back({GridTargetKind::dimension, i, d});
  }
  // Every platform joint moving alike along one platform axis is the platform's own translation
  // (at the small rotations of a recording): read at the translation row, not twice.
  for (int d = 0; d < kDimensionCount; ++d) {
    const GridDimension dim = static_cast<GridDimension>(d);
    if (dim == GridDimension::platform_x || dim == GridDimension::platform_y || dim == GridDimension::platform_z) continue;
    targets.push_back({GridTargetKind::dimension_all, -1, d});
  }
  for (int c = 0; c < 3; ++c) targets.push_back({GridTargetKind::translation, -1, c});
  if (rotations) {
    for (int c = 0; c < 3; ++c) targets.push_back({GridTargetKind::platform_rotation, -1, c});
  }
  for (int c = 0; c < 3; ++c) targets.push_back({GridTargetKind::instrument_rotation, -1, c});
  const int nt = static_cast<int>(targets.size());
  std::vector<ParameterVector> dirs(kLegCount * kDimensionCount);
  for (int i = 0; i < kLegCount; ++i) {
    for (int d = 0; d < kDimensionCount; ++d) dirs[i * kDimensionCount + d] = dimension_direction(g, i, static_cast<GridDimension>(d));
  }
  // The whitened residual R (per stop, per component: unit noise per kind, 0 where not measured)
  // and each target's whitened column A; P(i, t) = a·r and W(i, t) = |a|².
  std::vector<float> R(static_cast<size_t>(m) * 6, 0.0f), A(static_cast<size_t>(m) * nt * 6, 0.0f);
  std::vector<float> Jw(static_cast<size_t>(m) * nt * 6, 0.0f);
  std::vector<double> aj(nt, 0.0), jj(nt, 0.0);
  Eigen::MatrixXf P(m, nt), W(m, nt);
  const Vector3 home_p = g.home.position_B_mm;
  ParameterJacobian J;
  for (int i = 0; i < m; ++i) {
    const int k = stops[i];
    const bool ok = jacobian_x_params(g, s.nominal_poses[k], s.q_mm[k], J);
    const Vector3 lever = s.nominal_poses[k].position_B_mm - home_p;
    Vector6 scale = Vector6::Zero(), r = Vector6::Zero();
    for (int c = 0; c < 6; ++c) {
      const double v = s.geometry_residual[k][c];
      if (!std::isfinite(v) || (c >= 3 && !rotations)) continue;
      scale[c] = 1.0 / std::sqrt(c < 3 ? var_p : var_r);
      r[c] = (v - mean[c]) * scale[c];
      R[static_cast<size_t>(i) * 6 + c] = static_cast<float>(r[c]);
    }
    std::vector<Vector6> joint_w(kLegCount + 1, Vector6::Zero());
    if (ok) {
      for (int leg = 0; leg < kLegCount; ++leg) {
        joint_w[leg] = J.col(param::joint_offset + leg).cwiseProduct(scale);
        joint_w[kLegCount] += joint_w[leg];
      }
    }
    for (int t = 0; t < nt; ++t) {
      const GridTargetKind kind = targets[t].kind;
      const bool needs_j = kind == GridTargetKind::joint || kind == GridTargetKind::joint_all ||
                           kind == GridTargetKind::dimension || kind == GridTargetKind::dimension_all;
      Vector6 a = Vector6::Zero();
      if (ok || !needs_j) a = target_column(targets[t], J, dirs, lever).cwiseProduct(scale);
      if (kind == GridTargetKind::dimension || kind == GridTargetKind::dimension_all) {
        const Vector6& j = joint_w[kind == GridTargetKind::dimension ? targets[t].leg : kLegCount];
        aj[t] += a.dot(j);
        jj[t] += j.squaredNorm();
        for (int c = 0; c < 6; ++c) Jw[(static_cast<size_t>(i) * nt + t) * 6 + c] = static_cast<float>(j[c]);
      }
      for (int c = 0; c < 6; ++c) A[(static_cast<size_t>(i) * nt + t) * 6 + c] = static_cast<float>(a[c]);
    }
  }
  // A dimension's column less its least-squares share α of its leg's joint column (all legs: of
  // the joints' sum), over the recording: what the joint moving gives is the joint's reading.
  for (int t = 0; t < nt; ++t) {
    const double alpha = jj[t] > 0.0 ? aj[t] / jj[t] : 0.0;
    for (int i = 0; i < m; ++i) {
      double p = 0.0, w = 0.0;
      for (int c = 0; c < 6; ++c) {
        const size_t q = (static_cast<size_t>(i) * nt + t) * 6 + c;
        A[q] -= static_cast<float>(alpha) * Jw[q];
        p += static_cast<double>(A[q]) * R[static_cast<size_t>(i) * 6 + c];
        w += static_cast<double>(A[q]) * A[q];
      }
      P(i, t) = static_cast<float>(p);
      W(i, t) = static_cast<float>(w);
    }
  }

  // The series.
  const Vector6 home = g.home.components();
  std::vector<Series> series;
  auto add_series = [&](G sig, int index, double lag_s, int leg) {
    std::vector<double> full = signal_series(s, sig, index, lag_s, leg, home);
    if (static_cast<int>(full.size()) != n) return;
    Series ser{sig, index, lag_s, leg, std::vector<double>(m)};
    for (int i = 0; i < m; ++i) ser.x[i] = full[stops[i]];
    series.push_back(std::move(ser));
  };
  add_series(G::time, 0, 0.0, -1);
  add_series(G::stop, 0, 0.0, -1);
  // The stop order read where the running time is not (stops at an even pace: the two are one
  // signal, and the time's cells are the covered ones).
  if (series.size() == 2) {
    const std::vector<double>& a = series[0].x;
    const std::vector<double>& b = series[1].x;
    double ma = 0.0, mb = 0.0;
    for (int i = 0; i < m; ++i) ma += a[i] / m, mb += b[i] / m;
    double ab = 0.0, aa = 0.0, bb = 0.0;
    for (int i = 0; i < m; ++i) ab += (a[i] - ma) * (b[i] - mb), aa += (a[i] - ma) * (a[i] - ma), bb += (b[i] - mb) * (b[i] - mb);
    if (aa > 0.0 && bb > 0.0 && ab * ab > kCollinear * kCollinear * aa * bb) series.pop_back();
  }
  const double span_s = static_cast<int>(s.time_s.size()) == n && n > 1 ? s.time_s[n - 1] - s.time_s[0] : 0.0;
  add_series(G::temperature, 0, 0.0, -1);
  if (span_s > 0.0) {
    add_series(G::temperature, 0, 0.06 * span_s, -1);
    add_series(G::temperature, 0, 0.25 * span_s, -1);
  }
  add_series(G::load, 0, 0.0, -1);
  for (int c = 0; c < 6; ++c) {
    add_series(G::pose, c, 0.0, -1);
    add_series(G::move_sign, c, 0.0, -1);
    add_series(G::move_size, c, 0.0, -1);
  }
  for (int leg = 0; leg < kLegCount; ++leg) {
    for (G sig : {G::leg_force, G::direction, G::reversal_travel, G::travel, G::usage}) add_series(sig, 0, 0.0, leg);
  }

  // The columns, one matrix for the recording-wide series and one per leg.
  struct Block {
    std::vector<Column> columns;
    std::vector<int> targets;  // indices into `targets`
  };
  std::vector<Block> blocks(1 + kLegCount);
  for (int t = 0; t < nt; ++t) blocks[0].targets.push_back(t);
  for (int leg = 0; leg < kLegCount; ++leg) {
    for (int t = 0; t < nt; ++t) {
      if (targets[t].leg == leg) blocks[1 + leg].targets.push_back(t);
    }
  }
  for (int si = 0; si < static_cast<int>(series.size()); ++si) {
    const std::vector<double>& x = series[si].x;
    const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
    const double lo = *lo_it, hi = *hi_it;
    if (!(hi - lo > 1e-12 * std::max(1.0, std::abs(hi)))) continue;
    std::vector<double> distinct;
    for (double v : x) {
      if (std::find(distinct.begin(), distinct.end(), v) == distinct.end()) distinct.push_back(v);
      if (distinct.size() > 3) break;
    }
    Block& b = blocks[series[si].leg < 0 ? 0 : 1 + series[si].leg];
    for (const ShapeSpec& spec : shape_grid(lo, hi, distinct.size() <= 3)) {
      b.columns.push_back({si, spec, false, lo, hi});
      if (spec.shape == S::sine) b.columns.push_back({si, spec, true, lo, hi});
    }
  }

  // Scores per (block, column, target) and the covered references per target.
  struct Scored {
    int block, column, target;
    double T;
  };
  std::vector<Scored> gaps, covered;
  std::vector<Eigen::MatrixXf> shapes(blocks.size());
  std::vector<double> reference(nt, 0.0);
  // Each series' first-order linear and quadratic T at every target (a product's factors).
  std::vector<double> first_linear(series.size() * nt, 0.0), first_quadratic(series.size() * nt, 0.0);
  for (int bi = 0; bi < static_cast<int>(blocks.size()); ++bi) {
    const Block& b = blocks[bi];
    const int nc = static_cast<int>(b.columns.size()), nb = static_cast<int>(b.targets.size());
    if (nc == 0 || nb == 0) continue;
    Eigen::MatrixXf& X = shapes[bi];
    X.resize(m, nc);
    // The shape columns in single precision with Eigen's vectorised functions (the term's own
    // basis is shape_value, in double: the same shapes).
    std::vector<Eigen::ArrayXf> xs(series.size());
    for (int j = 0; j < nc; ++j) {
      const Column& col = b.columns[j];
      Eigen::ArrayXf& x = xs[col.series];
      if (x.size() != m) {
        x.resize(m);
        for (int i = 0; i < m; ++i) x[i] = static_cast<float>(series[col.series].x[i] - col.lo);
      }
      const float c = static_cast<float>(col.spec.c - (col.spec.shape == S::sine || col.spec.shape == S::saturating ? 0.0 : col.lo));
      const float w = static_cast<float>(col.spec.w);
      auto out = X.col(j).array();
      switch (col.spec.shape) {
        case S::linear: out = x; break;
        case S::quadratic: out = (2.0f * x / static_cast<float>(col.hi - col.lo) - 1.0f).square(); break;
        case S::sine: {
          const Eigen::ArrayXf phase = x * static_cast<float>(2.0 * M_PI / col.spec.c);
          if (col.cosine) out = phase.cos();
          else out = phase.sin();
          break;
        }
        case S::step: out = ((x - c) / w).tanh(); break;
        case S::ramp: {
          const Eigen::ArrayXf z = (x - c) / w;
          out = w * (z.max(0.0f) + (1.0f + (-z.abs()).exp()).log());
          break;
        }
        case S::bump: out = (-((x - c) / w).square()).exp(); break;
        case S::saturating: out = 1.0f - (-x / c).exp(); break;
      }
      out -= out.mean();
    }
    Eigen::MatrixXf Pb(m, nb), Wb(m, nb);
    for (int t = 0; t < nb; ++t) {
      Pb.col(t) = P.col(b.targets[t]);
      Wb.col(t) = W.col(b.targets[t]);
    }
    const Eigen::MatrixXf H = X.transpose() * Pb;
    const Eigen::MatrixXf Gm = X.array().square().matrix().transpose() * Wb;
    for (int j = 0; j < nc; ++j) {
      const Column& col = b.columns[j];
      if (col.cosine) continue;  // scored with its sine
      const Series& ser = series[col.series];
      for (int t = 0; t < nb; ++t) {
        auto score = [&](int jj) {
          const double gg = Gm(jj, t);
          return gg > 1e-20 ? static_cast<double>(H(jj, t)) * H(jj, t) / gg : 0.0;
        };
        double T = score(j);
        if (col.spec.shape == S::sine) T += score(j + 1);
        const int target = b.targets[t];
        const Target& tg = targets[target];
        if (col.spec.shape == S::linear) first_linear[col.series * nt + target] = T;
        if (col.spec.shape == S::quadratic) first_quadratic[col.series * nt + target] = T;
        if (grid_cell_covered(tg.kind, tg.index, ser.signal, ser.index, col.spec.shape)) {
          reference[target] = std::max(reference[target], T);
          covered.push_back({bi, j, target, T});
        } else if (T > kGate) {
          gaps.push_back({bi, j, target, T});
        }
      }
    }
  }
  // Targets whose columns are one over the recording (|cos| > kSameColumn: on fixed vertical axes
  // every joint alike is the platform's z translation) share their covered references, so the
  // grid does not read again at one of them what a family reads at the other.
  {
    std::vector<double> shared = reference;
    auto column_cos = [&](int a, int b) {
      double ab = 0.0, aa = 0.0, bb = 0.0;
      for (int i = 0; i < m; ++i) {
        for (int c = 0; c < 6; ++c) {
          const double x = A[(static_cast<size_t>(i) * nt + a) * 6 + c], y = A[(static_cast<size_t>(i) * nt + b) * 6 + c];
          ab += x * y, aa += x * x, bb += y * y;
        }
      }
      return aa > 0.0 && bb > 0.0 ? ab / std::sqrt(aa * bb) : 0.0;
    };
    for (int u = 0; u < nt; ++u) {
      const GridTargetKind k = targets[u].kind;
      if (k == GridTargetKind::joint || k == GridTargetKind::dimension) continue;  // one leg's: not a shared site
      for (int v = 0; v < nt; ++v) {
        if (v == u || std::abs(column_cos(u, v)) <= kSameColumn) continue;
        shared[u] = std::max(shared[u], reference[v]);
        shared[v] = std::max(shared[v], reference[u]);
      }
    }
    reference = shared;
  }
  // What a gap cell adds beyond the strongest covered readings (anywhere: a joint's backlash is
  // read through the poses' moves at the other legs too): its column made orthogonal to those of
  // the kCoveredKept strongest covered cells (distinct targets and signals) that score more than
  // it does, T of what is left (a gap cell that reads the residual better than every covered one
  // keeps its T: the covered readings are then its shadow).
  std::sort(covered.begin(), covered.end(), [](const Scored& a, const Scored& b) { return a.T > b.T; });
  std::vector<std::vector<float>> basis;  // orthonormal, m × 6 each
  auto cell_column = [&](int block, int column, int target) {
    std::vector<float> v(static_cast<size_t>(m) * 6);
    const Eigen::MatrixXf& X = shapes[block];
    for (int i = 0; i < m; ++i) {
      const float x = X(i, column);
      for (int c = 0; c < 6; ++c) v[static_cast<size_t>(i) * 6 + c] = x * A[(static_cast<size_t>(i) * nt + target) * 6 + c];
    }
    return v;
  };
  std::vector<double> basis_T;  // the covered cell's T of each basis vector
  auto orthogonalise = [&](std::vector<float>& v, double above_T) {
    for (size_t b = 0; b < basis.size(); ++b) {
      if (!(basis_T[b] > above_T)) break;
      const std::vector<float>& e = basis[b];
      double d = 0.0;
      for (size_t q = 0; q < v.size(); ++q) d += static_cast<double>(v[q]) * e[q];
      for (size_t q = 0; q < v.size(); ++q) v[q] -= static_cast<float>(d) * e[q];
    }
  };
  auto power = [&](const std::vector<float>& v) {
    double h = 0.0, gg = 0.0;
    for (size_t q = 0; q < v.size(); ++q) {
      h += static_cast<double>(v[q]) * R[q];
      gg += static_cast<double>(v[q]) * v[q];
    }
    return gg > 1e-20 ? h * h / gg : 0.0;
  };
  {
    std::vector<std::pair<int, int>> taken;  // (target, series)
    for (const Scored& sc : covered) {
      if (static_cast<int>(basis.size()) >= kCoveredKept || !(sc.T > kGate)) break;
      const std::pair<int, int> key{sc.target, blocks[sc.block].columns[sc.column].series};
      if (std::find(taken.begin(), taken.end(), key) != taken.end()) continue;
      taken.push_back(key);
      const bool sine = blocks[sc.block].columns[sc.column].spec.shape == S::sine;
      for (int half = 0; half < (sine ? 2 : 1); ++half) {
        std::vector<float> v = cell_column(sc.block, sc.column + half, sc.target);
        orthogonalise(v, -1.0);
        double nn = 0.0;
        for (float f : v) nn += static_cast<double>(f) * f;
        if (!(nn > 1e-12)) continue;
        for (float& f : v) f = static_cast<float>(f / std::sqrt(nn));
        basis.push_back(std::move(v));
        basis_T.push_back(sc.T);
      }
    }
  }
  std::sort(gaps.begin(), gaps.end(), [](const Scored& a, const Scored& b) { return a.T > b.T; });
  if (static_cast<int>(gaps.size()) > kGapsJudged) gaps.resize(kGapsJudged);
  for (Scored& sc : gaps) {
    if (!(sc.T > reference[sc.target])) {
      sc.T = 0.0;
      continue;
    }
    const bool sine = blocks[sc.block].columns[sc.column].spec.shape == S::sine;
    double T = 0.0;
    for (int half = 0; half < (sine ? 2 : 1); ++half) {
      std::vector<float> v = cell_column(sc.block, sc.column + half, sc.target);
      orthogonalise(v, sc.T);
      T += power(v);
    }
    sc.T = T;
  }
  std::vector<GridCell> cells;
  std::vector<Scored> cell_sources;  // the (block, column, target) of each cell
  for (const Scored& sc : gaps) {
    if (!(sc.T > kGate)) continue;
    const Column& col = blocks[sc.block].columns[sc.column];
    const Series& ser = series[col.series];
    const Target& tg = targets[sc.target];
    GridCell c;
    c.target = tg.kind;
    c.leg = tg.leg >= 0 ? tg.leg : ser.leg;
    c.index = tg.index;
    c.signal = ser.signal;
    c.signal_index = ser.index;
    c.lag_s = ser.lag_s;
    c.shape = col.spec.shape;
    c.centre = col.spec.c;
    c.width = col.spec.w;
    c.lo = col.lo;
    c.hi = col.hi;
    c.statistic = sc.T;
    c.constants = col.spec.constants + (ser.lag_s > 0.0 ? 1 : 0);
    // The best cell per (target, signal).
    bool replaced = false, worse = false;
    for (GridCell& o : cells) {
      if (o.target == c.target && o.leg == c.leg && o.index == c.index && o.signal == c.signal &&
          o.signal_index == c.signal_index) {
        if (c.statistic > o.statistic) o = c, cell_sources[&o - cells.data()] = sc, replaced = true;
        else worse = true;
        break;
      }
    }
    if (!replaced && !worse) cells.push_back(c), cell_sources.push_back(sc);
  }
  {
    std::vector<int> order(cells.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return cells[a].statistic > cells[b].statistic; });
    if (static_cast<int>(order.size()) > count) order.resize(count);
    std::vector<GridCell> kept;
    std::vector<Scored> kept_sources;
    for (int i : order) kept.push_back(cells[i]), kept_sources.push_back(cell_sources[i]);
    cells = std::move(kept);
    cell_sources = std::move(kept_sources);
  }
  if (product_count <= 0) return cells;

  // ---- The second order: A (linear) × a gain of B, on the same precomputed columns. ----
  // A's de-meaned values per series (its first-order linear column), and the gains.
  std::vector<std::vector<float>> centred(series.size());
  std::vector<double> centre_of(series.size(), 0.0);
  std::vector<bool> varies(series.size(), false);
  for (size_t si = 0; si < series.size(); ++si) {
    const std::vector<double>& x = series[si].x;
    double mu = 0.0;
    for (double v : x) mu += v / m;
    centre_of[si] = mu;
    centred[si].resize(m);
    double ss = 0.0;
    for (int i = 0; i < m; ++i) centred[si][i] = static_cast<float>(x[i] - mu), ss += (x[i] - mu) * (x[i] - mu);
    varies[si] = ss > 1e-20 * std::max(1.0, mu * mu) * m;
  }
  struct Gain {
    int series;
    GridGain kind;
    std::vector<float> g;  // per scanned stop (a covariate's and a quadratic's less their mean)
    double mean, lo, hi;
  };
  std::vector<Gain> gains;
  for (size_t si = 0; si < series.size(); ++si) {
    const Series& ser = series[si];
    if (!varies[si]) continue;
    const bool sign = ser.signal == G::move_sign || ser.signal == G::direction;
    const bool covariate = ser.signal == G::load || (ser.signal == G::temperature && ser.lag_s == 0.0);
    if (!sign && !covariate) continue;
    const auto [lo_it, hi_it] = std::minmax_element(ser.x.begin(), ser.x.end());
    const double lo = *lo_it, hi = *hi_it;
    Gain gl{static_cast<int>(si), GridGain::sign_or_linear, std::vector<float>(m), sign ? 0.0 : centre_of[si], lo, hi};
    for (int i = 0; i < m; ++i) gl.g[i] = static_cast<float>(ser.x[i] - gl.mean);
    gains.push_back(std::move(gl));
    if (covariate) {
      Gain gq{static_cast<int>(si), GridGain::quadratic, std::vector<float>(m), 0.0, lo, hi};
      double mu = 0.0;
      for (int i = 0; i < m; ++i) {
        const double u = 2.0 * (ser.x[i] - lo) / (hi - lo) - 1.0;
        mu += u * u / m;
      }
      gq.mean = mu;
      for (int i = 0; i < m; ++i) {
        const double u = 2.0 * (ser.x[i] - lo) / (hi - lo) - 1.0;
        gq.g[i] = static_cast<float>(u * u - mu);
      }
      gains.push_back(std::move(gq));
    }
  }
  auto same_signal = [&](int a, int b) {
    return series[a].signal == series[b].signal && series[a].index == series[b].index && series[a].leg == series[b].leg;
  };
  // The targets a pair reads: a per-leg A or gain at that leg's targets only (two legs' never).
  auto pair_targets = [&](int a, int gain_series) -> const std::vector<int>* {
    const int la = series[a].leg, lb = gain_series >= 0 ? series[gain_series].leg : -1;
    if (la >= 0 && lb >= 0 && la != lb) return nullptr;
    const int leg = std::max(la, lb);
    return &blocks[leg < 0 ? 0 : 1 + leg].targets;
  };
  struct ProductScored {
    int a_series, gain, target;  // gain: index into gains, −1 a change point
    int change;                  // the change point (scanned index), until: before it
    bool until;
    double T;
  };
  std::vector<ProductScored> products;
  auto passes_first = [&](const ProductScored& p) {
    if (!(p.T > kGate) || !(p.T > reference[p.target])) return false;
    if (!(p.T > first_linear[p.a_series * nt + p.target])) return false;
    if (p.gain >= 0) {
      const Gain& gn = gains[p.gain];
      const double f = gn.kind == GridGain::quadratic ? first_quadratic[gn.series * nt + p.target] : first_linear[gn.series * nt + p.target];
      if (!(p.T > f)) return false;
    }
    return true;
  };
  // The products with a sign or a covariate: one matrix product per block of targets.
  for (int bi = 0; bi < static_cast<int>(blocks.size()); ++bi) {
    std::vector<std::pair<int, int>> pairs;  // (A series, gain)
    for (int a = 0; a < static_cast<int>(series.size()); ++a) {
      if (!varies[a]) continue;
      for (int gi = 0; gi < static_cast<int>(gains.size()); ++gi) {
        const int b = gains[gi].series;
        if (same_signal(a, b)) continue;
        if (series[a].signal == G::temperature && series[b].signal == G::temperature) continue;  // its lags: one signal
        const std::vector<int>* tl = pair_targets(a, b);
        if (tl != &blocks[bi].targets) continue;
        const GridGain kind = gains[gi].kind;
        bool all_covered = true;
        for (int t : *tl) {
          if (!grid_product_covered(targets[t].kind, targets[t].index, series[a].signal, series[a].index, series[b].signal,
                                    series[b].index, kind)) {
            all_covered = false;
            break;
          }
        }
        if (!all_covered) pairs.emplace_back(a, gi);
      }
    }
    const std::vector<int>& tl = blocks[bi].targets;
    const int np = static_cast<int>(pairs.size()), nb = static_cast<int>(tl.size());
    if (np == 0 || nb == 0) continue;
    Eigen::MatrixXf X(m, np);
    for (int j = 0; j < np; ++j) {
      const std::vector<float>& xa = centred[pairs[j].first];
      const std::vector<float>& g = gains[pairs[j].second].g;
      float mu = 0.0f;
      for (int i = 0; i < m; ++i) X(i, j) = xa[i] * g[i], mu += X(i, j);
      X.col(j).array() -= mu / m;
    }
    Eigen::MatrixXf Pb(m, nb), Wb(m, nb);
    for (int t = 0; t < nb; ++t) Pb.col(t) = P.col(tl[t]), Wb.col(t) = W.col(tl[t]);
    const Eigen::MatrixXf H = X.transpose() * Pb;
    const Eigen::MatrixXf Gm = X.array().square().matrix().transpose() * Wb;
    for (int j = 0; j < np; ++j) {
      const int a = pairs[j].first, gi = pairs[j].second;
      const Series& sb = series[gains[gi].series];
      for (int t = 0; t < nb; ++t) {
        const double gg = Gm(j, t);
        const double T = gg > 1e-20 ? static_cast<double>(H(j, t)) * H(j, t) / gg : 0.0;
        const Target& tg = targets[tl[t]];
        if (grid_product_covered(tg.kind, tg.index, series[a].signal, series[a].index, sb.signal, sb.index, gains[gi].kind)) continue;
        const ProductScored p{a, gi, tl[t], -1, false, T};
        if (passes_first(p)) products.push_back(p);
      }
    }
  }
  // The change points: for each (target, A) the product A·[stop ≥ c] (and A·[stop < c]) at every
  // c of the middle 90 % by running sums: with v = A − Ā, u = v·1[k ≥ c], ū = Σ_{k≥c} v/m,
  // H = Σ_{k≥c} v·P − ū·ΣP and G = Σ_{k≥c} v²·W − 2ū·Σ_{k≥c} v·W + ū²·ΣW (the same T as a column).
  const int edge = std::max(10, m / 20);
  if (m > 2 * edge + 2) {
    std::vector<double> sv(m + 1), svp(m + 1), svw(m + 1), svvw(m + 1);
    for (int a = 0; a < static_cast<int>(series.size()); ++a) {
      if (!varies[a] || series[a].signal == G::time || series[a].signal == G::stop) continue;
      const std::vector<int>* tl = pair_targets(a, -1);
      const std::vector<float>& v = centred[a];
      for (int t : *tl) {
        const Target& tg = targets[t];
        const bool covered_up = grid_product_covered(tg.kind, tg.index, series[a].signal, series[a].index, G::stop, 0, GridGain::from_stop);
        const bool covered_down = grid_product_covered(tg.kind, tg.index, series[a].signal, series[a].index, G::stop, 0, GridGain::until_stop);
        if (covered_up && covered_down) continue;
        double total_p = 0.0, total_w = 0.0;
        sv[m] = svp[m] = svw[m] = svvw[m] = 0.0;
        for (int i = m - 1; i >= 0; --i) {
          const double p = P(i, t), w = W(i, t), x = v[i];
          total_p += p, total_w += w;
          sv[i] = sv[i + 1] + x;
          svp[i] = svp[i + 1] + x * p;
          svw[i] = svw[i + 1] + x * w;
          svvw[i] = svvw[i + 1] + x * x * w;
        }
        ProductScored best{a, -1, t, -1, false, 0.0};
        for (int c = edge; c <= m - edge; ++c) {
          for (int until = 0; until < 2; ++until) {
            if (until ? covered_down : covered_up) continue;
            // until: the prefix sums are the totals less the suffix ones.
            const double s_v = until ? sv[0] - sv[c] : sv[c];
            const double s_vp = until ? svp[0] - svp[c] : svp[c];
            const double s_vw = until ? svw[0] - svw[c] : svw[c];
            const double s_vvw = until ? svvw[0] - svvw[c] : svvw[c];
            const double ub = s_v / m;
            const double h = s_vp - ub * total_p;
            const double gg = s_vvw - 2.0 * ub * s_vw + ub * ub * total_w;
            const double T = gg > 1e-20 ? h * h / gg : 0.0;
            if (T > best.T) best = {a, -1, t, c, until == 1, T};
          }
        }
        if (best.change >= 0 && passes_first(best)) products.push_back(best);
      }
    }
  }
  // What each product adds beyond its factors, the covered references and the first-order cells
  // kept that score more: its column made orthogonal to them, T of what is left.
  auto gain_values = [&](const ProductScored& p) {
    std::vector<float> g(m);
    if (p.gain >= 0) return gains[p.gain].g;
    for (int i = 0; i < m; ++i) g[i] = (i >= p.change) != p.until ? 1.0f : 0.0f;
    return g;
  };
  auto times_target = [&](const std::vector<float>& x, int target) {
    double mu = 0.0;
    for (float f : x) mu += f;
    mu /= m;
    std::vector<float> out(static_cast<size_t>(m) * 6);
    for (int i = 0; i < m; ++i) {
      const float xi = static_cast<float>(x[i] - mu);
      for (int c = 0; c < 6; ++c) out[static_cast<size_t>(i) * 6 + c] = xi * A[(static_cast<size_t>(i) * nt + target) * 6 + c];
    }
    return out;
  };
  auto remove = [](std::vector<float>& v, std::vector<float> e, std::vector<std::vector<float>>& local) {
    for (const std::vector<float>& b : local) {
      double d = 0.0;
      for (size_t q = 0; q < e.size(); ++q) d += static_cast<double>(e[q]) * b[q];
      for (size_t q = 0; q < e.size(); ++q) e[q] -= static_cast<float>(d) * b[q];
    }
    double nn = 0.0;
    for (float f : e) nn += static_cast<double>(f) * f;
    if (!(nn > 1e-12)) return;
    for (float& f : e) f = static_cast<float>(f / std::sqrt(nn));
    double d = 0.0;
    for (size_t q = 0; q < e.size(); ++q) d += static_cast<double>(v[q]) * e[q];
    for (size_t q = 0; q < e.size(); ++q) v[q] -= static_cast<float>(d) * e[q];
    local.push_back(std::move(e));
  };
  std::sort(products.begin(), products.end(), [](const ProductScored& a, const ProductScored& b) { return a.T > b.T; });
  if (static_cast<int>(products.size()) > kProductsJudged) products.resize(kProductsJudged);
  std::vector<GridCell> second;
  for (ProductScored& p : products) {
    const std::vector<float> g = gain_values(p);
    std::vector<float> x(m);
    for (int i = 0; i < m; ++i) x[i] = centred[p.a_series][i] * g[i];
    std::vector<float> v = times_target(x, p.target);
    std::vector<std::vector<float>> local;
    // The covered references that score more (orthonormal already), then the factors and the
    // first-order cells kept that score more, each made orthogonal to what came before.
    for (size_t b = 0; b < basis.size(); ++b) {
      if (basis_T[b] > p.T) local.push_back(basis[b]);
    }
    for (std::vector<float>& e : local) {
      double d = 0.0;
      for (size_t q = 0; q < v.size(); ++q) d += static_cast<double>(v[q]) * e[q];
      for (size_t q = 0; q < v.size(); ++q) v[q] -= static_cast<float>(d) * e[q];
    }
    remove(v, times_target(centred[p.a_series], p.target), local);
    remove(v, times_target(g, p.target), local);
    for (size_t k = 0; k < cells.size(); ++k) {
      if (!(cells[k].statistic > p.T)) continue;
      const Scored& sc = cell_sources[k];
      const bool sine = blocks[sc.block].columns[sc.column].spec.shape == S::sine;
      for (int half = 0; half < (sine ? 2 : 1); ++half) remove(v, cell_column(sc.block, sc.column + half, sc.target), local);
    }
    const double T = power(v);
    if (!(T > kGate)) continue;
    const Series& sa = series[p.a_series];
    const Target& tg = targets[p.target];
    GridCell c;
    c.target = tg.kind;
    c.leg = tg.leg;
    c.index = tg.index;
    c.signal = sa.signal;
    c.signal_index = sa.index;
    c.lag_s = sa.lag_s;
    c.shape = S::linear;
    const auto [lo_it, hi_it] = std::minmax_element(sa.x.begin(), sa.x.end());
    c.lo = *lo_it;
    c.hi = *hi_it;
    c.statistic = T;
    c.a_mean = centre_of[p.a_series];
    c.constants = sa.lag_s > 0.0 ? 1 : 0;
    if (p.gain >= 0) {
      const Gain& gn = gains[p.gain];
      const Series& sb = series[gn.series];
      c.gain = gn.kind;
      c.gain_signal = sb.signal;
      c.gain_index = sb.index;
      c.gain_mean = gn.mean;
      c.gain_lo = gn.lo;
      c.gain_hi = gn.hi;
      if (c.leg < 0) c.leg = sb.leg;
    } else {
      c.gain = p.until ? GridGain::until_stop : GridGain::from_stop;
      c.gain_signal = G::stop;
      c.change_stop = stops[p.change];
      c.constants += 1;
    }
    if (c.leg < 0) c.leg = sa.leg;
    bool replaced = false, worse = false;
    for (GridCell& o : second) {
      if (o.target == c.target && o.leg == c.leg && o.index == c.index && o.signal == c.signal && o.signal_index == c.signal_index &&
          o.lag_s == c.lag_s && o.gain_signal == c.gain_signal && o.gain_index == c.gain_index) {
        if (c.statistic > o.statistic) o = c, replaced = true;
        else worse = true;
        break;
      }
    }
    if (!replaced && !worse) second.push_back(c);
  }
  std::sort(second.begin(), second.end(), [](const GridCell& a, const GridCell& b) { return a.statistic > b.statistic; });
  if (static_cast<int>(second.size()) > product_count) second.resize(product_count);
  cells.insert(cells.end(), second.begin(), second.end());
  return cells;
}

namespace {

std::string signal_label(const GridCell& c) {
  switch (c.signal) {
    case G::time: return "running time";
    case G::stop: return "the stop order";
    case G::temperature: return c.lag_s > 0.0 ? "the temperature, lagged by " + format_number("%.3g", c.lag_s) + " s" : "the temperature";
    case G::load: return "the load";
    case G::pose: return std::string("the commanded pose's ") + kAxis[c.signal_index];
    case G::move_sign: return std::string("the direction of the last move in ") + kAxis[c.signal_index];
    case G::move_size: return std::string("the size of the last move in ") + kAxis[c.signal_index];
    case G::leg_force: return "leg " + std::to_string(c.leg + 1) + "'s axial force";
    case G::direction: return "leg " + std::to_string(c.leg + 1) + "'s direction of travel";
    case G::reversal_travel: return "leg " + std::to_string(c.leg + 1) + "'s travel since its last reversal";
    case G::travel: return "leg " + std::to_string(c.leg + 1) + "'s travel";
    case G::usage: return "leg " + std::to_string(c.leg + 1) + "'s accumulated travel";
  }
  return "";
}

bool environment_signal(G s) { return s == G::time || s == G::stop || s == G::temperature; }

std::string target_label(const GridCell& c) {
  const std::string i = std::to_string(c.leg + 1);
  switch (c.target) {
    case GridTargetKind::joint: return "leg " + i + "'s joint travel";
    case GridTargetKind::joint_all: return "every leg's joint travel alike";
    case GridTargetKind::dimension: return "leg " + i + "'s " + to_string(static_cast<GridDimension>(c.index));
    case GridTargetKind::dimension_all: return std::string("every leg's ") + to_string(static_cast<GridDimension>(c.index));
    case GridTargetKind::translation:
      return std::string(environment_signal(c.signal) ? "the instrument's zero (or the platform)" : "the platform") +
             " along " + kAxis[c.index];
    case GridTargetKind::platform_rotation: return std::string("the platform's rotation about ") + kAxis[c.index];
    case GridTargetKind::instrument_rotation: return std::string("the instrument's frame, turning about ") + kAxis[c.index];
  }
  return "";
}

std::string shape_reading(const GridCell& c) {
  switch (c.shape) {
    case S::linear: return "in proportion to";
    case S::quadratic: return "with the square of";
    case S::sine: return "periodically with";
    case S::step: return "with a step along";
    case S::ramp: return "with a ramp (a change of slope) along";
    case S::bump: return "with a bump (a change that comes and goes) along";
    case S::saturating: return "with a saturating response to";
  }
  return "with";
}

std::string shape_physics(const GridCell& c) {
  switch (c.shape) {
    case S::linear: return "a part that yields or grows in proportion";
    case S::quadratic: return "a part that bends or grows with the square";
    case S::sine: return "a cyclic error (a bearing, a screw, a scale repeating)";
    case S::step: return "a part that slips or switches over from one state to another";
    case S::ramp: return "a part that starts to yield or drift from some point on";
    case S::bump: return "a local disturbance (a defect, a passing draught) that comes and goes";
    case S::saturating:
      return environment_signal(c.signal) ? "a part warming or settling toward a steady state"
                                          : "a part taking up a preload or a play and then holding";
  }
  return "";
}

std::string x_text(const GridCell& c) {
  switch (c.signal) {
    case G::time: return "(t - t0)/h";
    case G::stop: return "stop";
    case G::temperature: return c.lag_s > 0.0 ? "lag(temp_C, " + format_number("%.4g", c.lag_s) + " s) - temp_C_0" : "(temp_C - temp_C_0)";
    case G::load: return "load_N";
    case G::pose: return std::string("pose_") + kAxis[c.signal_index];
    case G::move_sign: return std::string("sign(move_") + kAxis[c.signal_index] + ")";
    case G::move_size: return std::string("move_") + kAxis[c.signal_index];
    case G::leg_force: return "tau_i";
    case G::direction: return "direction_i";
    case G::reversal_travel: return "s_i";
    case G::travel: return "q_i";
    case G::usage: return "A_i";
  }
  return "x";
}

// A product's factor text: (A − Ā) · gain.
std::string product_text(const GridCell& c) {
  const auto f = [](double v) { return format_number("%.4g", v); };
  GridCell b = c;
  b.signal = c.gain_signal;
  b.signal_index = c.gain_index;
  b.lag_s = 0.0;
  const std::string a = "(" + x_text(c) + " - " + f(c.a_mean) + ")";
  switch (c.gain) {
    case GridGain::none: return a;
    case GridGain::sign_or_linear:
      return a + " * " + (c.gain_mean != 0.0 ? "(" + x_text(b) + " - " + f(c.gain_mean) + ")" : x_text(b));
    case GridGain::quadratic:
      return a + " * (u^2 - " + f(c.gain_mean) + "), u = 2*(" + x_text(b) + " - " + f(c.gain_lo) + ")/" + f(c.gain_hi - c.gain_lo) + " - 1";
    case GridGain::from_stop: return a + " * [stop >= " + std::to_string(c.change_stop) + "]";
    case GridGain::until_stop: return a + " * [stop < " + std::to_string(c.change_stop) + "]";
  }
  return a;
}

std::string shape_text(const GridCell& c) {
  const std::string x = x_text(c);
  const auto f = [](double v) { return format_number("%.4g", v); };
  switch (c.shape) {
    case S::linear: return x;
    case S::quadratic: return "u^2, u = 2*(" + x + " - " + f(c.lo) + ")/" + f(c.hi - c.lo) + " - 1";
    case S::sine: return "(a*sin, b*cos)(2*pi*(" + x + " - " + f(c.lo) + ")/" + f(c.centre) + ")";
    case S::step: return "tanh((" + x + " - " + f(c.centre) + ")/" + f(c.width) + ")";
    case S::ramp: return f(c.width) + "*ln(1 + exp((" + x + " - " + f(c.centre) + ")/" + f(c.width) + "))";
    case S::bump: return "exp(-((" + x + " - " + f(c.centre) + ")/" + f(c.width) + ")^2)";
    case S::saturating: return "(1 - exp(-(" + x + " - " + f(c.lo) + ")/" + f(c.centre) + "))";
  }
  return x;
}

class GridEffect final : public PhysicsEffect {
 public:
  GridEffect(const EffectSignals& s, const Geometry& g, const GridCell& c) : c_(c), home_(g.home.components()) {
    name_ = std::string("grid_") + to_string(c.target);
    if (c.target == GridTargetKind::dimension || c.target == GridTargetKind::dimension_all) {
      name_ += std::string("_") + to_string(static_cast<GridDimension>(c.index));
    } else if (c.target != GridTargetKind::joint && c.target != GridTargetKind::joint_all) {
      name_ += std::string("_") + kAxis[c.index];
    }
    name_ += std::string("_with_") + to_string(c.signal);
    if (c.signal == G::pose || c.signal == G::move_sign || c.signal == G::move_size) name_ += std::string("_") + kAxis[c.signal_index];
    if (c.gain == GridGain::none) {
      name_ += std::string("_") + to_string(c.shape);
    } else {
      name_ += std::string("_times_") + to_string(c.gain_signal);
      if (c.gain_signal == G::move_sign) name_ += std::string("_") + kAxis[c.gain_index];
      if (c.gain == GridGain::quadratic || c.gain == GridGain::from_stop || c.gain == GridGain::until_stop) {
        name_ += std::string("_") + to_string(c.gain);
      }
      const int gain_legs = per_leg(c.gain_signal) ? kLegCount : 1;
      for (int leg = 0; leg < gain_legs; ++leg) {
        if (c.gain == GridGain::sign_or_linear || c.gain == GridGain::quadratic) {
          gx_.push_back(signal_series(s, c.gain_signal, c.gain_index, 0.0, leg, home_));
        }
      }
    }
    for (int i = 0; i < kLegCount; ++i) dirs_.push_back(dimension_direction(g, i, static_cast<GridDimension>(c.index)));
    // The series, per leg for a per-leg signal (precomputed: the shapes read them at any stop).
    const int legs = per_leg(c.signal) ? kLegCount : 1;
    for (int leg = 0; leg < legs; ++leg) x_.push_back(signal_series(s, c.signal, c.signal_index, c.lag_s, leg, home_));
  }
  const char* name() const override { return name_.c_str(); }
  bool library() const override { return false; }
  ModelSite site() const override {
    switch (c_.target) {
      case GridTargetKind::joint: return ModelSite::leg;
      case GridTargetKind::joint_all: return ModelSite::all_legs;
      case GridTargetKind::dimension:
      case GridTargetKind::dimension_all: return ModelSite::geometry;
      case GridTargetKind::translation: return environment_signal(c_.signal) ? ModelSite::measurement : ModelSite::platform;
      case GridTargetKind::platform_rotation: return ModelSite::platform;
      case GridTargetKind::instrument_rotation: return ModelSite::measurement;
    }
    return ModelSite::platform;
  }
  int parameters_per_leg() const override { return c_.shape == S::sine ? 2 : 1; }
  bool applicable(const EffectSignals& s, std::string* why_not) const override {
    for (const std::vector<double>& x : x_) {
      if (static_cast<int>(x.size()) != s.stop_count()) {
        if (why_not) *why_not = std::string("the recording lacks the signal ") + to_string(c_.signal);
        return false;
      }
    }
    for (const std::vector<double>& x : gx_) {
      if (static_cast<int>(x.size()) != s.stop_count()) {
        if (why_not) *why_not = std::string("the recording lacks the signal ") + to_string(c_.gain_signal);
        return false;
      }
    }
    return true;
  }
  void basis(const EffectSignals&, int stop, int leg, double* b) const override {
    const bool joint = c_.target == GridTargetKind::joint || c_.target == GridTargetKind::joint_all;
    const int legs = parameters_per_leg();
    if (!joint) {
      for (int k = 0; k < legs; ++k) b[k] = 0.0;
      return;
    }
    value(stop, leg, b);
  }
  void pose_basis(const EffectSignals&, int stop, const ParameterJacobian& J, double* a) const override {
    const int p = parameters_per_leg();
    for (int k = 0; k < 6 * p; ++k) a[k] = 0.0;
    switch (c_.target) {
      case GridTargetKind::joint:
      case GridTargetKind::joint_all: return;
      case GridTargetKind::dimension:
      case GridTargetKind::dimension_all: {
        for (int i = 0; i < kLegCount; ++i) {
          if (c_.target == GridTargetKind::dimension && i != c_.leg) continue;
          double v[2] = {0.0, 0.0};
          value(stop, i, v);
          const Vector6 col = J * dirs_[i];
          for (int k = 0; k < p; ++k) {
            for (int r = 0; r < 6; ++r) a[6 * k + r] += col[r] * v[k];
          }
        }
        return;
      }
      default: break;
    }
    double v[2] = {0.0, 0.0};
    value(stop, c_.leg, v);
    Vector6 col = Vector6::Zero();
    if (c_.target == GridTargetKind::translation) col[c_.index] = 1.0;
    if (c_.target == GridTargetKind::platform_rotation) col[3 + c_.index] = 1.0;
    if (c_.target == GridTargetKind::instrument_rotation) {
      // The lever arm from home, as instrument_rotation_drift (the commanded pose: the signals'
      // nominal poses, fixed for the recording).
      const Vector3 dp = Vector3::Unit(c_.index).cross(lever_[stop]);
      for (int r = 0; r < 3; ++r) col[r] = dp[r];
      col[3 + c_.index] = 1.0;
    }
    for (int k = 0; k < p; ++k) {
      for (int r = 0; r < 6; ++r) a[6 * k + r] = col[r] * v[k];
    }
  }
  bool reads_leg_forces() const override { return false; }  // the forces are fixed at the scan's statics
  std::vector<std::string> coefficient_names(const EffectSignals&) const override {
    std::string unit = "mm";
    if (c_.target == GridTargetKind::platform_rotation || c_.target == GridTargetKind::instrument_rotation) unit = "rad";
    if ((c_.target == GridTargetKind::dimension || c_.target == GridTargetKind::dimension_all) &&
        (c_.index == static_cast<int>(GridDimension::axis_tilt_1) || c_.index == static_cast<int>(GridDimension::axis_tilt_2))) {
      unit = "rad";
    }
    if (c_.shape == S::sine) return {"sine_amplitude_" + unit, "cosine_amplitude_" + unit};
    return {std::string(to_string(c_.shape)) + "_coefficient_" + unit};
  }
  std::string signal_name(const EffectSignals&) const override {
    switch (c_.signal) {
      case G::time: return "t_s";
      case G::stop: return "stop_index";
      case G::temperature: return "temp_C";
      case G::load: return "load_N";
      case G::pose: return std::string("pose_") + kAxis[c_.signal_index] + (c_.signal_index < 3 ? "_mm" : "_rad");
      case G::move_sign: return std::string("pose_move_sign_") + kAxis[c_.signal_index];
      case G::move_size: return std::string("pose_move_") + kAxis[c_.signal_index];
      case G::leg_force: return "leg_force_N";
      case G::direction: return "direction";
      case G::reversal_travel: return "reversal_travel_mm";
      case G::travel: return "q_mm";
      case G::usage: return "accumulated_travel_mm";
    }
    return "t_s";
  }
  double signal(const EffectSignals&, int stop, int leg) const override {
    const std::vector<double>& x = x_[per_leg(c_.signal) ? std::clamp(leg < 0 ? c_.leg : leg, 0, kLegCount - 1) : 0];
    return x[stop];
  }
  std::string signal_family(const EffectSignals& s) const override { return hexaglide::signal_family(signal_name(s)); }
  std::string physics(const EffectSignals&) const override { return grid_cell_reading(c_) + "."; }
  std::string evidence_phrase(const EffectSignals&, int) const override {
    if (c_.gain != GridGain::none) {
      GridCell b = c_;
      b.signal = c_.gain_signal;
      b.signal_index = c_.gain_index;
      b.lag_s = 0.0;
      const std::string gain = c_.gain == GridGain::from_stop    ? "from stop " + std::to_string(c_.change_stop) + " on"
                               : c_.gain == GridGain::until_stop ? "until stop " + std::to_string(c_.change_stop)
                               : c_.gain == GridGain::quadratic  ? "times the square of " + signal_label(b)
                                                                 : "times " + signal_label(b);
      return "the residual follows " + signal_label(c_) + ", " + gain + ", along " + target_label(c_);
    }
    return "the residual follows " + signal_label(c_) + " (" + to_string(c_.shape) + ") along " + target_label(c_);
  }
  std::string formula(const EffectSignals&) const override {
    std::string lhs;
    switch (c_.target) {
      case GridTargetKind::joint: lhs = "dq_i = c * "; break;
      case GridTargetKind::joint_all: lhs = "dq_i = c * (every leg) "; break;
      case GridTargetKind::dimension:
        lhs = std::string("d") + to_string(static_cast<GridDimension>(c_.index)) + "_" + std::to_string(c_.leg + 1) + " = c * ";
        break;
      case GridTargetKind::dimension_all: lhs = std::string("d") + to_string(static_cast<GridDimension>(c_.index)) + "_i = c * "; break;
      case GridTargetKind::translation: lhs = std::string("d") + kAxis[c_.index] + "_measured = c * "; break;
      case GridTargetKind::platform_rotation: lhs = std::string("d") + kAxis[3 + c_.index] + " = c * "; break;
      case GridTargetKind::instrument_rotation:
        lhs = std::string("pose_measured turned about the instrument's ") + kAxis[c_.index] + " at home by w = c * ";
        break;
    }
    std::string f = lhs + (c_.gain == GridGain::none ? shape_text(c_) : product_text(c_));
    if (per_leg(c_.signal)) f += " (i = " + std::to_string(c_.leg + 1) + ")";
    if (c_.target == GridTargetKind::dimension || c_.target == GridTargetKind::dimension_all) f += " (d(pose) = J_x_params * d(dimension))";
    return f;
  }
  int constant_count() const override { return c_.constants; }
  std::vector<int> acting_legs() const override {
    if (c_.target == GridTargetKind::dimension) return {c_.leg};
    return {};
  }

  void set_levers(const EffectSignals& s, const Geometry& g) {
    for (const Pose& X : s.nominal_poses) lever_.push_back(X.position_B_mm - g.home.position_B_mm);
  }

 private:
  // The shape's value(s) at one stop for one leg's signal (a recording-wide one for any leg).
  void value(int stop, int leg, double* v) const {
    const std::vector<double>& x = x_[per_leg(c_.signal) ? std::clamp(leg, 0, kLegCount - 1) : 0];
    if (c_.gain != GridGain::none) {
      v[0] = (x[stop] - c_.a_mean) * gain_value(stop, leg);
      return;
    }
    v[0] = shape_value(c_.shape, x[stop], c_.lo, c_.hi, c_.centre, c_.width, false);
    if (c_.shape == S::sine) v[1] = shape_value(c_.shape, x[stop], c_.lo, c_.hi, c_.centre, c_.width, true);
  }

  // The product's gain at one stop (grid_families.hpp, GridGain).
  double gain_value(int stop, int leg) const {
    switch (c_.gain) {
      case GridGain::none: return 1.0;
      case GridGain::from_stop: return stop >= c_.change_stop ? 1.0 : 0.0;
      case GridGain::until_stop: return stop < c_.change_stop ? 1.0 : 0.0;
      case GridGain::sign_or_linear:
      case GridGain::quadratic: {
        const double b = gx_[per_leg(c_.gain_signal) ? std::clamp(leg, 0, kLegCount - 1) : 0][stop];
        if (c_.gain == GridGain::sign_or_linear) return b - c_.gain_mean;
        const double u = 2.0 * (b - c_.gain_lo) / (c_.gain_hi - c_.gain_lo) - 1.0;
        return u * u - c_.gain_mean;
      }
    }
    return 1.0;
  }

  GridCell c_;
  Vector6 home_;
  std::string name_;
  std::vector<ParameterVector> dirs_;
  std::vector<std::vector<double>> x_;
  std::vector<std::vector<double>> gx_;  // the gain's series (per leg for a leg's direction)
  std::vector<Vector3> lever_;
};

}  // namespace

std::string grid_cell_reading(const GridCell& c) {
  std::string verb = " moves";
  if (c.target == GridTargetKind::platform_rotation || c.target == GridTargetKind::instrument_rotation) verb = " turns";
  if (c.target == GridTargetKind::joint || c.target == GridTargetKind::joint_all) verb = " is off";
  if (c.target == GridTargetKind::dimension || c.target == GridTargetKind::dimension_all) verb = " changes";
  if (c.gain == GridGain::none) return target_label(c) + verb + " " + shape_reading(c) + " " + signal_label(c) + ": " + shape_physics(c);
  GridCell b = c;
  b.signal = c.gain_signal;
  b.signal_index = c.gain_index;
  b.lag_s = 0.0;
  std::string gain, physics;
  switch (c.gain) {
    case GridGain::none: break;
    case GridGain::sign_or_linear:
      gain = "times " + signal_label(b);
      physics = "an effect whose size follows a second signal (a part loaded, warmed or reversed)";
      break;
    case GridGain::quadratic:
      gain = "times the square of " + signal_label(b);
      physics = "an effect whose size grows faster than in proportion to a second signal";
      break;
    case GridGain::from_stop:
      gain = "from stop " + std::to_string(c.change_stop) + " on";
      physics = "an effect that begins at one stop (a part that chips, slips or wears through)";
      break;
    case GridGain::until_stop:
      gain = "until stop " + std::to_string(c.change_stop);
      physics = "an effect that ends at one stop (a play taken up, a part that settles)";
      break;
  }
  return target_label(c) + verb + " in proportion to " + signal_label(c) + ", " + gain + ": " + physics;
}

std::shared_ptr<const PhysicsEffect> grid_effect(const EffectSignals& s, const Geometry& g, const GridCell& c) {
  auto e = std::make_shared<GridEffect>(s, g, c);
  e->set_levers(s, g);
  return e;
}

void add_grid_families(const EffectSignals& s, const Geometry& g, std::vector<std::shared_ptr<const PhysicsEffect>>& out) {
  for (const GridCell& c : grid_candidates(s, g)) out.push_back(grid_effect(s, g, c));
}

}  // namespace hexaglide
