#include "hexaglide/diagnosis/site_readings.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "hexaglide/diagnosis/local_bases.hpp"
#include "hexaglide/kinematics/geometric_parameters.hpp"
#include "hexaglide/number_text.hpp"

namespace hexaglide {
namespace {

class SiteReading final : public PhysicsEffect {
 public:
  // from_signal: g is the signal itself (pose_name, centred on its mean), not the source's response.
  SiteReading(const PhysicsEffect& source, ModelSite site, std::vector<double> g, const EffectSignals& signals,
              const std::string& pose_name = "", int pose_index = -1)
      : source_(&source), site_(site), g_(std::move(g)), pose_name_(pose_name), pose_index_(pose_index) {
    name_ = pose_name.empty() ? std::string(source.name()) + "_at_" + to_string(site) : "bar_length_with_pose_" + pose_name;
    source_parameters_ = pose_name.empty() ? source.parameters_per_leg() + source.constant_count() : 0;
    // A per-leg source's own basis (leg_response_site_readings): the series was shaped by its
    // constants only, not by its coefficients.
    if (pose_name.empty() && source.site() == ModelSite::leg) source_parameters_ = source.constant_count();
    source_formula_ = pose_name.empty() ? source.formula(signals) : "(" + pose_name + " - its mean over the stops)";
    signal_name_ = pose_name.empty() ? source.signal_name(signals) : pose_name;
    family_ = source.signal_family(signals);
  }
  const char* name() const override { return name_.c_str(); }
  bool library() const override { return false; }
  ModelSite site() const override { return site_; }
  int parameters_per_leg() const override { return site_ == ModelSite::measurement ? 3 : 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals&, int stop, int, double* b) const override {
    for (int k = 0; k < parameters_per_leg(); ++k) b[k] = site_ == ModelSite::all_legs ? g_[stop] : 0.0;
  }
  void pose_basis(const EffectSignals&, int stop, const ParameterJacobian& J, double* a) const override {
    for (int k = 0; k < 6 * parameters_per_leg(); ++k) a[k] = 0.0;
    if (site_ == ModelSite::measurement) {
      for (int c = 0; c < 3; ++c) a[6 * c + c] = g_[stop];
    } else if (site_ == ModelSite::geometry) {
      Eigen::Map<Vector6> col(a);
      for (int i = 0; i < kLegCount; ++i) col += J.col(param::bar_length + i) * g_[stop];
    }
  }
  bool reads_leg_forces() const override { return source_->reads_leg_forces(); }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override {
    if (site_ == ModelSite::measurement) return {"frame_x_mm", "frame_y_mm", "frame_z_mm"};
    return {site_ == ModelSite::geometry ? "bar_length_change_mm" : "joint_offset_mm"};
  }
  std::string signal_name(const EffectSignals&) const override { return signal_name_; }
  double signal(const EffectSignals& s, int stop, int leg) const override {
    return pose_index_ >= 0 ? s.nominal_poses[stop].components()[pose_index_] : source_->signal(s, stop, leg);
  }
  std::string signal_family(const EffectSignals&) const override { return family_; }
  std::string physics(const EffectSignals&) const override {
    if (site_ == ModelSite::all_legs) {
      return "Every leg's joint is off by the same amount, following the response of " + std::string(source_->name()) +
             ": the actuators (or their screws) change together, which moves the platform although each joint was "
             "commanded where it should be.";
    }
    if (site_ == ModelSite::measurement) {
      return "The instrument's frame moves with the response of " + std::string(source_->name()) +
             ": the measured position shifts although the platform does not.";
    }
    if (pose_index_ >= 0) {
      return "Every bar's effective length changes with the platform's " + pose_name_ +
             " (a joint whose axes do not meet leans the bars as the platform moves), which moves the platform "
             "differently at every pose.";
    }
    return "Every bar's effective length changes by the same amount, following the response of " +
           std::string(source_->name()) + ", which moves the platform differently at every pose.";
  }
  std::string evidence_phrase(const EffectSignals&, int leg) const override {
    return (leg >= 0 ? "leg " + std::to_string(leg + 1) + "'s joint residual " : std::string("the residual ")) +
           "follows the response of " + source_->name() + " read at the " + to_string(site_);
  }
  std::string formula(const EffectSignals&) const override {
    const std::string g = source_parameters_ == 0 ? "g = " + source_formula_ + " normalised to max |g| = 1"
                                                  : "g, the fitted response of [" + source_formula_ + "] normalised to max |g| = 1";
    if (site_ == ModelSite::all_legs) return "dq_i = c * g for every leg i; " + g;
    if (site_ == ModelSite::measurement) return "d(x, y, z)_measured = (a, b, c) * g; " + g;
    return "bar_length_i += c * g for every bar i; " + g;
  }
  // The series g was shaped by the source's coefficients and constants.
  int constant_count() const override { return source_parameters_; }

 private:
  const PhysicsEffect* source_;
  ModelSite site_;
  std::vector<double> g_;
  std::string pose_name_;
  int pose_index_ = -1;
  std::string name_, source_formula_, signal_name_, family_;
  int source_parameters_ = 0;
};

// A per-leg source's own basis, each leg reading its own signal, with one set of coefficients
// shared by the legs (leg_basis_shared_readings): at the joints of every leg, or at every bar's
// length.
class LegBasisSharedReading final : public PhysicsEffect {
 public:
  LegBasisSharedReading(const PhysicsEffect& source, ModelSite site, const EffectSignals& signals)
      : source_(&source), site_(site) {
    name_ = std::string(site == ModelSite::all_legs ? "common_" : "") + source.name() +
            (site == ModelSite::geometry ? "_read_at_bar_lengths" : "");
    source_formula_ = source.formula(signals);
    signal_name_ = source.signal_name(signals);
    family_ = source.signal_family(signals);
  }
  const char* name() const override { return name_.c_str(); }
  bool library() const override { return false; }
  ModelSite site() const override { return site_; }
  int parameters_per_leg() const override { return source_->parameters_per_leg(); }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override {
    if (site_ == ModelSite::all_legs) {
      source_->basis(s, stop, leg, b);
    } else {
      for (int k = 0; k < parameters_per_leg(); ++k) b[k] = 0.0;
    }
  }
  void pose_basis(const EffectSignals& s, int stop, const ParameterJacobian& J, double* a) const override {
    const int k = parameters_per_leg();
    for (int q = 0; q < 6 * k; ++q) a[q] = 0.0;
    if (site_ != ModelSite::geometry) return;
    double b[8];
    for (int i = 0; i < kLegCount; ++i) {
      source_->basis(s, stop, i, b);
      for (int q = 0; q < k; ++q) {
        Eigen::Map<Vector6> col(a + 6 * q);
        col += J.col(param::bar_length + i) * b[q];
      }
    }
  }
  bool reads_leg_forces() const override { return source_->reads_leg_forces(); }
  std::vector<std::string> coefficient_names(const EffectSignals& s) const override { return source_->coefficient_names(s); }
  std::string signal_name(const EffectSignals&) const override { return signal_name_; }
  double signal(const EffectSignals& s, int stop, int leg) const override { return source_->signal(s, stop, leg); }
  std::string signal_family(const EffectSignals&) const override { return family_; }
  std::string physics(const EffectSignals& s) const override {
    if (site_ == ModelSite::all_legs) {
      return "Every leg follows the same law with the same coefficients, each along its own signal: one cause shared "
             "by the six drives (one parameter set, one supply, one design), not six separate faults. " +
             source_->physics(s);
    }
    return "Every bar's effective length changes by the same law with the same coefficients, each along its own leg's "
           "signal, which moves the platform differently at every pose.";
  }
  std::string evidence_phrase(const EffectSignals& s, int leg) const override {
    return source_->evidence_phrase(s, leg) + ", with the same coefficients on every leg";
  }
  std::string formula(const EffectSignals&) const override {
    return std::string(site_ == ModelSite::all_legs ? "joint" : "bar length") + " correction of every leg i: [" +
           source_formula_ + "] with one set of coefficients shared by the legs";
  }
  // The source's constants shaped the basis.
  int constant_count() const override { return source_->constant_count(); }
  // At every leg's joint the shared coefficients mean what the source's mean on one leg (a common
  // negative dead band is as impossible as one leg's), so the source's rule applies as it is. At
  // the bar lengths they move another dimension, whose sign the source's rule does not speak for.
  std::string implausibility(const EffectSignals& s, const double* beta) const override {
    return site_ == ModelSite::all_legs ? source_->implausibility(s, beta) : std::string();
  }

 private:
  const PhysicsEffect* source_;
  ModelSite site_;
  std::string name_, source_formula_, signal_name_, family_;
};

// A kept term's scalar response read at one site (every_site_readings): one coefficient.
class ScalarSiteReading final : public PhysicsEffect {
 public:
  // leg: the leg of a leg-site reading; axis: the platform's (0..5) or the instrument frame's (0..2)
  // axis; dimensions: the geometric parameters (geometric_parameters.hpp) a geometry reading changes.
  ScalarSiteReading(const PhysicsEffect& source, ModelSite site, std::string where, std::vector<double> g, int shaped,
                    const EffectSignals& signals, int leg, int axis, std::vector<int> dimensions, std::vector<int> legs)
      : source_(&source), site_(site), where_(std::move(where)), g_(std::move(g)), shaped_(shaped), leg_(leg), axis_(axis),
        dimensions_(std::move(dimensions)), legs_(std::move(legs)) {
    name_ = std::string(source.name()) + "_read_at_" + where_;
    source_formula_ = source.formula(signals);
    signal_name_ = source.signal_name(signals);
    family_ = source.signal_family(signals);
  }
  const char* name() const override { return name_.c_str(); }
  bool library() const override { return false; }
  ModelSite site() const override { return site_; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals&, int stop, int leg, double* b) const override {
    b[0] = site_ == ModelSite::all_legs || (site_ == ModelSite::leg && leg == leg_) ? g_[stop] : 0.0;
  }
  void pose_basis(const EffectSignals& s, int stop, const ParameterJacobian& J, double* a) const override {
    for (int k = 0; k < 6; ++k) a[k] = 0.0;
    if (site_ == ModelSite::platform) {
      if (axis_ < 3) {
        const Vector3 along = s.nominal_poses[stop].R_BP.col(axis_) * g_[stop];
        for (int k = 0; k < 3; ++k) a[k] = along[k];
      } else {
        a[axis_] = g_[stop];
      }
    } else if (site_ == ModelSite::measurement) {
      a[axis_] = g_[stop];
    } else if (site_ == ModelSite::geometry) {
      Eigen::Map<Vector6> col(a);
      for (int p : dimensions_) col += J.col(p) * g_[stop];
    }
  }
  bool reads_leg_forces() const override { return source_->reads_leg_forces(); }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override {
    if (site_ == ModelSite::platform && axis_ >= 3) return {where_ + "_rad"};
    return {site_ == ModelSite::leg || site_ == ModelSite::all_legs ? "joint_offset_mm" : where_ + "_mm"};
  }
  std::string signal_name(const EffectSignals&) const override { return signal_name_; }
  double signal(const EffectSignals& s, int stop, int leg) const override { return source_->signal(s, stop, leg); }
  std::string signal_family(const EffectSignals&) const override { return family_; }
  std::string physics(const EffectSignals&) const override {
    return "The response of " + std::string(source_->name()) + " acts at the " + where_ +
           " (the same function of the same signal, read at another site of the chain).";
  }
  std::string evidence_phrase(const EffectSignals&, int leg) const override {
    return (leg >= 0 ? "leg " + std::to_string(leg + 1) + "'s joint residual " : std::string("the residual ")) +
           "follows the response of " + source_->name() + " read at the " + where_;
  }
  std::string formula(const EffectSignals&) const override {
    return "d(" + where_ + ") = c * g; g, the response of [" + source_formula_ + "] normalised to max |g| = 1";
  }
  int constant_count() const override { return shaped_; }
  std::vector<int> acting_legs() const override { return site_ == ModelSite::geometry ? legs_ : std::vector<int>{}; }

 private:
  const PhysicsEffect* source_;
  ModelSite site_;
  std::string where_;
  std::vector<double> g_;
  int shaped_ = 0;
  int leg_ = -1, axis_ = -1;
  std::vector<int> dimensions_, legs_;
  std::string name_, source_formula_, signal_name_, family_;
};

// One leg's joint drifting in proportion to one signal: dq_leg = c * x(stop), x the signal from its
// value at the first stop (scaled by `unit` to the coefficient's unit).
class LegSignalReading final : public PhysicsEffect {
 public:
  LegSignalReading(std::string signal, std::string family, std::string coefficient, std::string unit_text,
                   std::vector<double> x, int leg)
      : signal_(std::move(signal)), family_(std::move(family)), coefficient_(std::move(coefficient)),
        unit_text_(std::move(unit_text)), x_(std::move(x)), leg_(leg) {
    name_ = "leg_drift_with_" + signal_;
  }
  const char* name() const override { return name_.c_str(); }
  bool library() const override { return false; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals&, int stop, int leg, double* b) const override { b[0] = leg == leg_ ? x_[stop] : 0.0; }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return {coefficient_}; }
  std::string signal_name(const EffectSignals&) const override { return signal_; }
  double signal(const EffectSignals&, int stop, int) const override { return x_[stop]; }
  std::string signal_family(const EffectSignals&) const override { return family_; }
  std::string physics(const EffectSignals&) const override {
    return "The leg's joint drifts steadily with " + unit_text_ +
           ", not with anything the library models: its error grows in proportion to that signal since the first stop.";
  }
  std::string evidence_phrase(const EffectSignals&, int leg) const override {
    return "leg " + std::to_string(leg + 1) + "'s joint residual grows in proportion to " + unit_text_;
  }
  std::string formula(const EffectSignals&) const override {
    return "dq_i = c * (" + signal_ + " - " + signal_ + "_0) on leg " + std::to_string(leg_ + 1) + " (" + coefficient_ + ")";
  }
  std::vector<int> acting_legs() const override { return {leg_}; }

 private:
  std::string signal_, family_, coefficient_, unit_text_;
  std::vector<double> x_;
  int leg_;
  std::string name_;
};

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = std::min(a.size(), b.size());
  if (n < 2) return 0.0;
  double ma = 0.0, mb = 0.0;
  for (size_t k = 0; k < n; ++k) {
    ma += a[k];
    mb += b[k];
  }
  ma /= n;
  mb /= n;
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (size_t k = 0; k < n; ++k) {
    sab += (a[k] - ma) * (b[k] - mb);
    saa += (a[k] - ma) * (a[k] - ma);
    sbb += (b[k] - mb) * (b[k] - mb);
  }
  return saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

// A pose-site effect's fitted position response at each stop (its pose columns at coefficients
// beta), projected on the direction it varies most along; empty when it has none.
std::vector<double> pose_response_series(const PhysicsEffect& source, const double* beta, const EffectSignals& signals) {
  const int n = signals.stop_count();
  const int k = source.parameters_per_leg();
  const ParameterJacobian J = ParameterJacobian::Zero();
  std::vector<Vector3> p(n);
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  std::vector<double> a(6 * k);
  for (int stop = 0; stop < n; ++stop) {
    source.pose_basis(signals, stop, J, a.data());
    Vector6 d = Vector6::Zero();
    for (int q = 0; q < k; ++q) d += Eigen::Map<const Vector6>(a.data() + 6 * q) * beta[q];
    p[stop] = d.head<3>();
    M += p[stop] * p[stop].transpose();
  }
  if (!(M.trace() > 0.0)) return {};
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
  const Vector3 u = eig.eigenvectors().col(2);
  std::vector<double> g(n);
  for (int stop = 0; stop < n; ++stop) g[stop] = u.dot(p[stop]);
  return g;
}

}  // namespace

std::vector<std::shared_ptr<const PhysicsEffect>> leg_signal_readings(const PhysicsEffect& source, int leg,
                                                                      const EffectSignals& signals,
                                                                      double min_abs_correlation) {
  const int n = signals.stop_count();
  const int k = source.parameters_per_leg();
  if (source.site() != ModelSite::leg || leg < 0 || leg >= kLegCount || n < 3 || k < 1) return {};
  // The source's response on the leg: its first basis column (the one a one-coefficient effect has).
  std::vector<double> response(n), b(k);
  for (int stop = 0; stop < n; ++stop) {
    source.basis(signals, stop, leg, b.data());
    response[stop] = b[0];
  }
  const std::string own_signal = source.signal_name(signals);
  std::vector<std::shared_ptr<const PhysicsEffect>> out;
  auto consider = [&](const std::string& signal, const std::string& family, const std::string& coefficient,
                      const std::string& unit_text, std::vector<double> x) {
    if (signal == own_signal || static_cast<int>(x.size()) != n) return;
    const double x0 = x.front();
    for (double& v : x) v -= x0;
    if (!(std::abs(pearson(response, x)) >= min_abs_correlation)) return;
    out.push_back(std::make_shared<LegSignalReading>(signal, family, coefficient, unit_text, std::move(x), leg));
  };
  {
    const std::vector<JointVector> A = accumulated_travel_mm(signals);
    std::vector<double> x(n);
    for (int stop = 0; stop < n; ++stop) x[stop] = A[stop][leg] / 1000.0;
    consider("accumulated_travel_mm", "joint", "drift_mm_per_m_travelled", "the leg's accumulated travel (per metre run)",
             std::move(x));
  }
  if (static_cast<int>(signals.time_s.size()) == n) {
    std::vector<double> x(signals.time_s);
    for (double& v : x) v /= 3600.0;
    consider("t_s", "time", "drift_mm_per_h", "running time (per hour)", std::move(x));
  }
  if (static_cast<int>(signals.temperature_C.size()) == n) {
    consider("temp_C", "temperature", "drift_mm_per_K", "the temperature (per kelvin)", signals.temperature_C);
  }
  if (static_cast<int>(signals.load_N.size()) == n) {
    consider("load_N", "load", "drift_mm_per_N", "the load (per newton)", signals.load_N);
  }
  return out;
}

std::vector<std::shared_ptr<const PhysicsEffect>> signal_site_readings(const PhysicsEffect& source, const EffectSignals& signals) {
  const int n = signals.stop_count();
  if (source.signal_family(signals) != "pose" || source.site() == ModelSite::geometry ||
      static_cast<int>(signals.nominal_poses.size()) != n || n < 2) {
    return {};
  }
  static const char* const kNames[6] = {"x_mm", "y_mm", "z_mm", "rx_rad", "ry_rad", "rz_rad"};
  std::vector<std::shared_ptr<const PhysicsEffect>> out;
  for (int c = 0; c < 6; ++c) {
    std::vector<double> g(n);
    double mean = 0.0;
    for (int stop = 0; stop < n; ++stop) mean += (g[stop] = signals.nominal_poses[stop].components()[c]);
    mean /= n;
    double largest = 0.0;
    for (double& v : g) largest = std::max(largest, std::abs(v -= mean));
    if (!(largest > 0.0)) continue;
    for (double& v : g) v /= largest;
    out.push_back(std::make_shared<SiteReading>(source, ModelSite::geometry, std::move(g), signals, kNames[c], c));
  }
  return out;
}

std::vector<std::shared_ptr<const PhysicsEffect>> leg_response_site_readings(const PhysicsEffect& source,
                                                                             const std::vector<int>& legs,
                                                                             const EffectSignals& signals) {
  const int n = signals.stop_count();
  if (source.site() != ModelSite::leg || source.parameters_per_leg() != 1 || legs.size() < 2 || n < 2) return {};
  std::vector<double> g(n, 0.0);
  double largest = 0.0, spread = 0.0;
  for (int stop = 0; stop < n; ++stop) {
    double b = 0.0;
    for (size_t i = 0; i < legs.size(); ++i) {
      if (legs[i] < 0 || legs[i] >= kLegCount) return {};
      source.basis(signals, stop, legs[i], &b);
      if (i == 0) g[stop] = b;
      spread = std::max(spread, std::abs(b - g[stop]));
    }
    largest = std::max(largest, std::abs(g[stop]));
  }
  if (!(largest > 0.0) || spread > 1e-6 * largest) return {};  // not one series on its legs
  for (double& v : g) v /= largest;
  std::vector<std::shared_ptr<const PhysicsEffect>> out;
  for (ModelSite target : {ModelSite::all_legs, ModelSite::measurement, ModelSite::geometry}) {
    out.push_back(std::make_shared<SiteReading>(source, target, g, signals));
  }
  return out;
}

std::vector<std::shared_ptr<const PhysicsEffect>> leg_basis_shared_readings(const PhysicsEffect& source,
                                                                            const EffectSignals& signals) {
  if (source.site() != ModelSite::leg || source.parameters_per_leg() < 1 || source.parameters_per_leg() > 8 ||
      signals.stop_count() < 2) {
    return {};
  }
  return {std::make_shared<LegBasisSharedReading>(source, ModelSite::all_legs, signals),
          std::make_shared<LegBasisSharedReading>(source, ModelSite::geometry, signals)};
}

std::vector<std::shared_ptr<const PhysicsEffect>> site_readings(const PhysicsEffect& source, const double* beta,
                                                                const EffectSignals& signals) {
  const ModelSite site = source.site();
  if (site == ModelSite::leg || site == ModelSite::geometry) return {};
  const int n = signals.stop_count();
  const int k = source.parameters_per_leg();
  if (n < 2 || k < 1) return {};
  std::vector<double> g(n, 0.0);
  std::vector<double> b(k);
  if (site == ModelSite::all_legs) {
    double largest = 0.0, spread = 0.0;
    for (int stop = 0; stop < n; ++stop) {
      double first = 0.0;
      for (int leg = 0; leg < kLegCount; ++leg) {
        source.basis(signals, stop, leg, b.data());
        double v = 0.0;
        for (int q = 0; q < k; ++q) v += beta[q] * b[q];
        if (leg == 0) first = v;
        spread = std::max(spread, std::abs(v - first));
      }
      g[stop] = first;
      largest = std::max(largest, std::abs(first));
    }
    if (!(largest > 0.0) || spread > 1e-6 * largest) return {};  // not one series for every leg
  } else {
    g = pose_response_series(source, beta, signals);
    if (g.empty()) return {};
  }
  double largest = 0.0;
  for (double v : g) largest = std::max(largest, std::abs(v));
  if (!(largest > 0.0)) return {};
  for (double& v : g) v /= largest;
  std::vector<std::shared_ptr<const PhysicsEffect>> out;
  for (ModelSite target : {ModelSite::all_legs, ModelSite::measurement, ModelSite::geometry}) {
    if (target != site) out.push_back(std::make_shared<SiteReading>(source, target, g, signals));
  }
  return out;
}

std::vector<double> term_response_series(const PhysicsEffect& source, const std::vector<int>& legs,
                                         const std::vector<const double*>& beta, const EffectSignals& signals) {
  const ModelSite site = source.site();
  const int n = signals.stop_count();
  const int k = source.parameters_per_leg();
  if (site == ModelSite::geometry || n < 2 || k < 1) return {};
  std::vector<double> g(n, 0.0), b(k);
  if (site == ModelSite::leg || site == ModelSite::all_legs) {
    const std::vector<int> on = site == ModelSite::leg ? legs : std::vector<int>{0};
    if (on.empty() || beta.size() != on.size()) return {};
    double best = -1.0;
    for (size_t i = 0; i < on.size(); ++i) {
      if (on[i] < 0 || on[i] >= kLegCount || !beta[i]) return {};
      std::vector<double> r(n, 0.0);
      double norm = 0.0;
      for (int stop = 0; stop < n; ++stop) {
        source.basis(signals, stop, on[i], b.data());
        for (int q = 0; q < k; ++q) r[stop] += beta[i][q] * b[q];
        norm += r[stop] * r[stop];
      }
      if (norm > best) {
        best = norm;
        g = std::move(r);
      }
    }
  } else {
    if (beta.size() != 1 || !beta[0]) return {};
    g = pose_response_series(source, beta[0], signals);
    if (g.empty()) return {};
  }
  double largest = 0.0;
  for (double v : g) largest = std::max(largest, std::abs(v));
  if (!(largest > 0.0) || !std::isfinite(largest)) return {};
  for (double& v : g) v /= largest;
  return g;
}

std::vector<std::shared_ptr<const PhysicsEffect>> every_site_readings(const PhysicsEffect& source, const std::vector<int>& legs,
                                                                      const std::vector<double>& g, int shaped_parameters,
                                                                      const EffectSignals& signals) {
  const int n = signals.stop_count();
  if (static_cast<int>(g.size()) != n || n < 2 || static_cast<int>(signals.nominal_poses.size()) != n) return {};
  const ModelSite site = source.site();
  std::vector<std::shared_ptr<const PhysicsEffect>> out;
  auto add = [&](ModelSite target, const std::string& where, int leg, int axis, std::vector<int> dimensions,
                 std::vector<int> on_legs) {
    out.push_back(std::make_shared<ScalarSiteReading>(source, target, where, g, shaped_parameters, signals, leg, axis,
                                                      std::move(dimensions), std::move(on_legs)));
  };
  for (int leg = 0; leg < kLegCount; ++leg) {
    if (site == ModelSite::leg && legs.size() == 1 && legs[0] == leg) continue;
    add(ModelSite::leg, "leg_" + std::to_string(leg + 1), leg, -1, {}, {});
  }
  if (site != ModelSite::all_legs) add(ModelSite::all_legs, "all_legs", -1, -1, {}, {});
  static const char* const kPlatform[6] = {"platform_x", "platform_y", "platform_z", "platform_rx", "platform_ry", "platform_rz"};
  for (int a = 0; a < 6; ++a) add(ModelSite::platform, kPlatform[a], -1, a, {}, {});
  static const char* const kFrame[3] = {"instrument_frame_x", "instrument_frame_y", "instrument_frame_z"};
  for (int a = 0; a < 3; ++a) add(ModelSite::measurement, kFrame[a], -1, a, {}, {});
  const std::vector<int> own_legs = !legs.empty() ? legs : source.acting_legs();
  static const char* const kJoint[3] = {"x", "y", "z"};
  if (own_legs.empty()) {
    // Every bar alike. (Every platform joint moved alike along a platform axis is the platform
    // displaced along that axis, the same field to first order: read as the platform's.)
    std::vector<int> bars;
    for (int i = 0; i < kLegCount; ++i) bars.push_back(param::bar_length + i);
    add(ModelSite::geometry, "bar_lengths", -1, -1, bars, {});
  } else {
    for (int leg : own_legs) {
      if (leg < 0 || leg >= kLegCount) continue;
      const std::string l = "_leg_" + std::to_string(leg + 1);
      add(ModelSite::geometry, "bar_length" + l, -1, -1, {param::bar_length + leg}, {leg});
      for (int c = 0; c < 3; ++c) {
        add(ModelSite::geometry, std::string("platform_joint_") + kJoint[c] + l, -1, -1, {param::platform_joint + 3 * leg + c},
            {leg});
      }
    }
  }
  return out;
}

}  // namespace hexaglide
