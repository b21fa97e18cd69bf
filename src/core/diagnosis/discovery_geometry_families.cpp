#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hexaglide/diagnosis/geometry_signal_families.hpp"
#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/number_text.hpp"

namespace hexaglide {

const char* to_string(GeometryDimension d) {
  switch (d) {
    case GeometryDimension::base_radial: return "base_radial";
    case GeometryDimension::base_tangential: return "base_tangential";
    case GeometryDimension::axis_tilt_1: return "axis_tilt_t1";
    case GeometryDimension::axis_tilt_2: return "axis_tilt_t2";
    case GeometryDimension::platform_x: return "platform_joint_x";
    case GeometryDimension::platform_y: return "platform_joint_y";
    case GeometryDimension::platform_z: return "platform_joint_z";
  }
  return "base_radial";
}

const char* to_string(GeometrySignal s) {
  switch (s) {
    case GeometrySignal::direction: return "direction";
    case GeometrySignal::reversal_travel: return "reversal_travel";
    case GeometrySignal::temperature: return "temperature";
    case GeometrySignal::load: return "load";
    case GeometrySignal::time: return "time";
    case GeometrySignal::usage: return "usage";
  }
  return "direction";
}

ParameterVector geometry_dimension_direction(const Geometry& g, int leg, GeometryDimension d) {
  ParameterVector v = ParameterVector::Zero();
  Vector3 r = g.legs[leg].base_anchor_B_mm;
  r.z() = 0.0;
  if (r.norm() > 0.0) r /= r.norm();
  switch (d) {
    case GeometryDimension::base_radial:
    case GeometryDimension::base_tangential: {
      const Vector3 u = d == GeometryDimension::base_radial ? r : Vector3(Vector3::UnitZ().cross(r));
      for (int c = 0; c < 3; ++c) v[param::base_anchor + 3 * leg + c] = u[c];
      break;
    }
    case GeometryDimension::axis_tilt_1: v[param::axis_tilt + 2 * leg] = 1.0; break;
    case GeometryDimension::axis_tilt_2: v[param::axis_tilt + 2 * leg + 1] = 1.0; break;
    case GeometryDimension::platform_x: v[param::platform_joint + 3 * leg] = 1.0; break;
    case GeometryDimension::platform_y: v[param::platform_joint + 3 * leg + 1] = 1.0; break;
    case GeometryDimension::platform_z: v[param::platform_joint + 3 * leg + 2] = 1.0; break;
  }
  return v;
}

namespace {

constexpr int kDimensions = 7;
constexpr GeometryDimension kAllDimensions[kDimensions] = {
    GeometryDimension::base_radial, GeometryDimension::base_tangential, GeometryDimension::axis_tilt_1,
    GeometryDimension::axis_tilt_2, GeometryDimension::platform_x,     GeometryDimension::platform_y,
    GeometryDimension::platform_z};
constexpr double kGate = 30.0;
constexpr int kMinStops = 50;
const std::vector<double> kWindupGrid_mm = {0.3, 1.0, 3.0, 10.0, 30.0};


bool is_tilt(GeometryDimension d) { return d == GeometryDimension::axis_tilt_1 || d == GeometryDimension::axis_tilt_2; }

// Each leg's accumulated travel Σ|Δq| (m) from the first stop.
std::vector<JointVector> accumulated_travel_m(const EffectSignals& s) {
  std::vector<JointVector> out(s.q_mm.size(), JointVector::Zero());
  for (size_t k = 1; k < s.q_mm.size(); ++k) out[k] = out[k - 1] + (s.q_mm[k] - s.q_mm[k - 1]).cwiseAbs() / 1000.0;
  return out;
}

bool has_signal(const EffectSignals& s, GeometrySignal sig) {
  const size_t n = s.q_mm.size();
  switch (sig) {
    case GeometrySignal::direction:
    case GeometrySignal::reversal_travel: return s.history.direction.size() == n && s.history.travel_since_reversal_mm.size() == n;
    case GeometrySignal::temperature: return s.temperature_C.size() == n && n > 0;
    case GeometrySignal::load: return s.load_N.size() == n && s.force_per_load.size() == n && n > 0;
    case GeometrySignal::time: return s.time_s.size() == n && n > 0;
    case GeometrySignal::usage: return n > 0;
  }
  return false;
}

// The signal's value x at one stop for one leg (usage from the precomputed accumulated travel).
double signal_value(const EffectSignals& s, GeometrySignal sig, double constant, int stop, int leg,
                    const std::vector<JointVector>& usage_m) {
  switch (sig) {
    case GeometrySignal::direction: return s.history.direction[stop][leg];
    case GeometrySignal::reversal_travel:
      return s.history.direction[stop][leg] * (1.0 - std::exp(-s.history.travel_since_reversal_mm[stop][leg] / constant));
    case GeometrySignal::temperature: return s.temperature_C[stop] - s.temperature_C[0];
    case GeometrySignal::load: return s.force_per_load[stop][leg] * s.load_N[stop];
    case GeometrySignal::time: return (s.time_s[stop] - s.time_s[0]) / 3600.0;
    case GeometrySignal::usage: return usage_m[stop][leg];
  }
  return 0.0;
}

std::string signal_text(GeometrySignal sig, double constant, int leg) {
  const std::string i = std::to_string(leg + 1);
  switch (sig) {
    case GeometrySignal::direction: return "direction_" + i;
    case GeometrySignal::reversal_travel:
      return "direction_" + i + " * (1 - exp(-s_" + i + "/" + format_number("%.4g", constant) + " mm))";
    case GeometrySignal::temperature: return "(temp_C - temp_C_0)";
    case GeometrySignal::load: return "tau_" + i + "(load_N)";
    case GeometrySignal::time: return "(t - t0)/h";
    case GeometrySignal::usage: return "travel_" + i + "/m";
  }
  return "";
}

std::string signal_reading(GeometrySignal sig) {
  switch (sig) {
    case GeometrySignal::direction: return "the leg's direction of travel (one side or the other of a play, set by which way it last moved)";
    case GeometrySignal::reversal_travel: return "the leg's direction of travel, building up over the first millimetres after each reversal";
    case GeometrySignal::temperature: return "the temperature";
    case GeometrySignal::load: return "the leg's axial force under the load";
    case GeometrySignal::time: return "running time";
    case GeometrySignal::usage: return "the leg's accumulated travel (wear or settling with use)";
  }
  return "";
}

std::string dimension_reading(GeometryDimension d, int leg) {
  const std::string i = std::to_string(leg + 1);
  switch (d) {
    case GeometryDimension::base_radial: return "leg " + i + "'s base anchor (its axis) moves radially";
    case GeometryDimension::base_tangential: return "leg " + i + "'s base anchor (its axis) moves tangentially, sideways about the base's centre";
    case GeometryDimension::axis_tilt_1:
    case GeometryDimension::axis_tilt_2: return "leg " + i + "'s axis tilts (t" + std::string(d == GeometryDimension::axis_tilt_1 ? "1" : "2") + ")";
    case GeometryDimension::platform_x:
    case GeometryDimension::platform_y:
    case GeometryDimension::platform_z:
      return "leg " + i + "'s platform joint moves along the platform's " +
             std::string(d == GeometryDimension::platform_x ? "x" : (d == GeometryDimension::platform_y ? "y" : "z"));
  }
  return "";
}

std::string coefficient_unit(GeometryDimension d, GeometrySignal sig) {
  const std::string base = is_tilt(d) ? "tilt_rad" : "displacement_mm";
  switch (sig) {
    case GeometrySignal::direction:
    case GeometrySignal::reversal_travel: return base;
    case GeometrySignal::temperature: return base + "_per_K";
    case GeometrySignal::load: return base + "_per_N";
    case GeometrySignal::time: return base + "_per_h";
    case GeometrySignal::usage: return base + "_per_m";
  }
  return base;
}

class GeometrySignalEffect final : public PhysicsEffect {
 public:
  GeometrySignalEffect(const EffectSignals& s, const Geometry& g, GeometryCandidate c, double uncertainty = 0.0)
      : c_(c), uncertainty_(uncertainty), direction_(geometry_dimension_direction(g, c.leg, c.dimension)), geometry_(g) {
    name_ = std::string(to_string(c_.dimension)) + "_with_" + to_string(c_.signal);
    if (c_.signal == GeometrySignal::usage) usage_m_ = accumulated_travel_m(s);
  }
  const char* name() const override { return name_.c_str(); }
  bool library() const override { return false; }
  ModelSite site() const override { return ModelSite::geometry; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals& s, std::string* why_not) const override {
    if (has_signal(s, c_.signal)) return true;
    if (why_not) *why_not = std::string("the recording lacks the signal ") + to_string(c_.signal);
    return false;
  }
  void basis(const EffectSignals&, int, int, double* b) const override { b[0] = 0.0; }
  void pose_basis(const EffectSignals& s, int stop, const ParameterJacobian& J, double* a) const override {
    const double x = signal_value(s, c_.signal, c_.constant, stop, c_.leg, usage_m_);
    const Vector6 col = J * direction_ * x;
    for (int r = 0; r < 6; ++r) a[r] = col[r];
  }
  bool reads_leg_forces() const override { return c_.signal == GeometrySignal::load; }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override {
    return {coefficient_unit(c_.dimension, c_.signal)};
  }
  std::string signal_name(const EffectSignals&) const override {
    switch (c_.signal) {
      case GeometrySignal::direction: return "direction";
      case GeometrySignal::reversal_travel: return "travel_since_reversal_mm";
      case GeometrySignal::temperature: return "temp_C";
      case GeometrySignal::load: return "leg_force_N";
      case GeometrySignal::time: return "t_s";
      case GeometrySignal::usage: return "accumulated_travel_mm";
    }
    return "direction";
  }
  double signal(const EffectSignals& s, int stop, int) const override {
    switch (c_.signal) {
      case GeometrySignal::direction: return s.history.direction[stop][c_.leg];
      case GeometrySignal::reversal_travel: return s.history.travel_since_reversal_mm[stop][c_.leg];
      case GeometrySignal::temperature: return s.temperature_C[stop];
      case GeometrySignal::load: return s.force_per_load[stop][c_.leg] * s.load_N[stop];
      case GeometrySignal::time: return s.time_s[stop];
      case GeometrySignal::usage: return 1000.0 * usage_m_[stop][c_.leg];
    }
    return 0.0;
  }
  std::string signal_family(const EffectSignals&) const override {
    switch (c_.signal) {
      case GeometrySignal::direction: return "direction";
      case GeometrySignal::reversal_travel: return "reversal_travel";
      case GeometrySignal::temperature: return "temperature";
      case GeometrySignal::load: return "load";
      case GeometrySignal::time: return "time";
      case GeometrySignal::usage: return "joint";
    }
    return "direction";
  }
  std::string physics(const EffectSignals&) const override {
    return "A dimension of one leg's geometry changes with " + signal_reading(c_.signal) + ": " +
           dimension_reading(c_.dimension, c_.leg) +
           ", which moves the platform although the joint is where it was commanded (a part held in a play, a "
           "guide or support that yields or grows, not the joint's own travel).";
  }
  std::string evidence_phrase(const EffectSignals&, int) const override {
    return "the residual follows " + std::string(to_string(c_.signal)) + " of leg " + std::to_string(c_.leg + 1) +
           " through the geometry's Jacobian of its " + to_string(c_.dimension);
  }
  std::string formula(const EffectSignals&) const override {
    return std::string(to_string(c_.dimension)) + "_" + std::to_string(c_.leg + 1) + " = d * " +
           signal_text(c_.signal, c_.constant, c_.leg) + " (d(pose) = J_x_params * d(" + to_string(c_.dimension) +
           ") of leg " + std::to_string(c_.leg + 1) + ")";
  }
  std::string constant_name() const override {
    return c_.signal == GeometrySignal::reversal_travel ? "windup_travel_mm" : "";
  }
  double constant() const override { return c_.constant; }
  double constant_uncertainty() const override { return uncertainty_; }
  bool constant_log_scale() const override { return true; }
  std::vector<double> constant_grid(const EffectSignals&) const override {
    return c_.signal == GeometrySignal::reversal_travel ? kWindupGrid_mm : std::vector<double>{};
  }
  std::shared_ptr<const PhysicsEffect> with_constant(double value, double uncertainty) const override {
    if (c_.signal != GeometrySignal::reversal_travel) return nullptr;
    GeometryCandidate c = c_;
    c.constant = value;
    auto e = std::make_shared<GeometrySignalEffect>(geometry_, c, uncertainty, direction_, usage_m_);
    return e;
  }
  std::vector<int> acting_legs() const override { return {c_.leg}; }
  std::string rival_group() const override {
    return c_.signal == GeometrySignal::direction || c_.signal == GeometrySignal::reversal_travel ? "direction" : "";
  }

  GeometrySignalEffect(const Geometry& g, GeometryCandidate c, double uncertainty, ParameterVector direction,
                       std::vector<JointVector> usage_m)
      : c_(c), uncertainty_(uncertainty), direction_(std::move(direction)), geometry_(g), usage_m_(std::move(usage_m)) {
    name_ = std::string(to_string(c_.dimension)) + "_with_" + to_string(c_.signal);
  }

 private:
  GeometryCandidate c_;
  double uncertainty_;
  ParameterVector direction_;
  Geometry geometry_;
  std::vector<JointVector> usage_m_;
  std::string name_;
};

}  // namespace

std::vector<GeometryCandidate> geometry_signal_candidates(const EffectSignals& s, const Geometry& g, int count) {
  const int n = s.stop_count();
  if (static_cast<int>(s.geometry_residual.size()) != n || static_cast<int>(s.nominal_poses.size()) != n || count <= 0) {
    return {};
  }
  std::vector<int> stops;
  for (int k = 0; k < n; ++k) {
    if (s.geometry_residual[k].head<3>().allFinite()) stops.push_back(k);
  }
  const int m = static_cast<int>(stops.size());
  if (m < kMinStops) return {};
  Vector3 mean = Vector3::Zero();
  for (int k : stops) mean += s.geometry_residual[k].head<3>();
  mean /= m;
  double var = 0.0;
  for (int k : stops) var += (s.geometry_residual[k].head<3>() - mean).squaredNorm();
  var /= 3.0 * m;
  if (!(var > 0.0)) return {};

  // Position columns c_k of every leg's dimensions at every used stop: cols[(leg*7 + d)*m + i].
  std::vector<Vector3> cols(static_cast<size_t>(kLegCount) * kDimensions * m, Vector3::Zero());
  // The leg's own joint moving along its axis (its zero offset's column): the joint-site reading.
  std::vector<Vector3> joint_cols(static_cast<size_t>(kLegCount) * m, Vector3::Zero());
  std::vector<ParameterVector> dirs(kLegCount * kDimensions);
  for (int leg = 0; leg < kLegCount; ++leg) {
    for (int d = 0; d < kDimensions; ++d) dirs[leg * kDimensions + d] = geometry_dimension_direction(g, leg, kAllDimensions[d]);
  }
  ParameterJacobian J;
  for (int i = 0; i < m; ++i) {
    const int k = stops[i];
    if (!jacobian_x_params(g, s.nominal_poses[k], s.q_mm[k], J)) continue;
    for (int j = 0; j < kLegCount * kDimensions; ++j) cols[static_cast<size_t>(j) * m + i] = (J * dirs[j]).head<3>();
    for (int leg = 0; leg < kLegCount; ++leg) joint_cols[static_cast<size_t>(leg) * m + i] = J.col(param::joint_offset + leg).head<3>();
  }
  const std::vector<JointVector> usage_m = accumulated_travel_m(s);

  std::vector<GeometryCandidate> best;
  std::vector<double> x(m);
  for (GeometrySignal sig : {GeometrySignal::direction, GeometrySignal::reversal_travel, GeometrySignal::temperature,
                             GeometrySignal::load, GeometrySignal::time, GeometrySignal::usage}) {
    if (!has_signal(s, sig)) continue;
    const std::vector<double> constants =
        sig == GeometrySignal::reversal_travel ? std::vector<double>{1.0, 3.0, 10.0} : std::vector<double>{0.0};
    for (int leg = 0; leg < kLegCount; ++leg) {
      // The signal of a common (not per-leg) series is scanned once per leg all the same: the
      // column is the leg's.
      std::vector<GeometryCandidate> per_dim(kDimensions);
      for (double constant : constants) {
        double xm = 0.0;
        for (int i = 0; i < m; ++i) {
          x[i] = signal_value(s, sig, constant, stops[i], leg, usage_m);
          xm += x[i];
        }
        xm /= m;
        double spread = 0.0;
        for (int i = 0; i < m; ++i) {
          x[i] -= xm;
          spread += x[i] * x[i];
        }
        if (!(spread > 1e-18 * m)) continue;
        for (int d = 0; d < kDimensions; ++d) {
          // The part of a_k that the same signal along the leg's own joint axis (a joint-site
          // reading: a backlash, a lost motion, a thermal growth, a compliance of that leg) cannot
          // give: a_k = (c_k − α·j_k)·x_k, α the least-squares share of j_k·x_k in c_k·x_k.
          const Vector3* c = &cols[static_cast<size_t>(leg * kDimensions + d) * m];
          const Vector3* jc = &joint_cols[static_cast<size_t>(leg) * m];
          double hc = 0.0, hj = 0.0, cc = 0.0, cj = 0.0, jj = 0.0;
          for (int i = 0; i < m; ++i) {
            const Vector3 r = s.geometry_residual[stops[i]].head<3>() - mean;
            const double x2 = x[i] * x[i];
            hc += x[i] * c[i].dot(r);
            hj += x[i] * jc[i].dot(r);
            cc += x2 * c[i].squaredNorm();
            cj += x2 * c[i].dot(jc[i]);
            jj += x2 * jc[i].squaredNorm();
          }
          const double alpha = jj > 0.0 ? cj / jj : 0.0;
          const double h = hc - alpha * hj, G = cc - 2.0 * alpha * cj + alpha * alpha * jj;
          if (!(G > 1e-9 * cc)) continue;
          const double T = h * h / (G * var);
          if (T > per_dim[d].statistic) per_dim[d] = {leg, kAllDimensions[d], sig, constant, T};
        }
      }
      for (const GeometryCandidate& c : per_dim) {
        if (c.statistic > kGate) best.push_back(c);
      }
    }
  }
  std::sort(best.begin(), best.end(),
            [](const GeometryCandidate& a, const GeometryCandidate& b) { return a.statistic > b.statistic; });
  if (static_cast<int>(best.size()) > count) best.resize(count);
  return best;
}

std::shared_ptr<const PhysicsEffect> geometry_signal_effect(const EffectSignals& s, const Geometry& g,
                                                            const GeometryCandidate& c) {
  return std::make_shared<GeometrySignalEffect>(s, g, c);
}

void add_geometry_signal_families(const EffectSignals& s, const Geometry& g,
                                  std::vector<std::shared_ptr<const PhysicsEffect>>& out) {
  for (const GeometryCandidate& c : geometry_signal_candidates(s, g)) out.push_back(geometry_signal_effect(s, g, c));
}

}  // namespace hexaglide
