#include "hexaglide/diagnosis/rotation_families.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "hexaglide/diagnosis/discovery_dictionary.hpp"
#include "hexaglide/diagnosis/signal_families.hpp"
#include "hexaglide/number_text.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {

const char* to_string(RotationShape shape) {
  switch (shape) {
    case RotationShape::linear: return "linear";
    case RotationShape::sign: return "sign";
    case RotationShape::tanh: return "tanh";
    case RotationShape::step: return "step";
    case RotationShape::ramp: return "ramp";
    case RotationShape::sine: return "sine";
    case RotationShape::lag: return "lag";
  }
  return "linear";
}

namespace {

const char* const kMoveSignal[6] = {"pose_move_x_mm",   "pose_move_y_mm",   "pose_move_z_mm",
                                    "pose_move_rx_rad", "pose_move_ry_rad", "pose_move_rz_rad"};
const char* const kPoseSignal[6] = {"pose_x_mm", "pose_y_mm", "pose_z_mm", "pose_rx_rad", "pose_ry_rad", "pose_rz_rad"};
const char* const kAxis[3] = {"rx", "ry", "rz"};

constexpr double kGateOneColumn = 45.0;
constexpr double kGateTwoColumns = 60.0;
constexpr int kMinStops = 50;

int index_in(const char* const* names, const std::string& s) {
  for (int c = 0; c < 6; ++c) {
    if (s == names[c]) return c;
  }
  return -1;
}

std::string unit_of(const std::string& signal) {
  if (signal == "t_s") return "s";
  if (signal == "stop_index") return "stop";
  if (signal == "temp_C") return "K";
  if (signal == "load_N") return "N";
  const size_t u = signal.rfind('_');
  return u == std::string::npos ? signal : signal.substr(u + 1);
}

// The signal's value at every stop (empty where the recording lacks it).
std::vector<double> signal_values(const EffectSignals& s, const std::string& signal, const Vector6& home) {
  const size_t n = s.q_mm.size();
  std::vector<double> x;
  if (signal == "t_s") return s.time_s.size() == n ? s.time_s : x;
  if (signal == "temp_C") return s.temperature_C.size() == n ? s.temperature_C : x;
  if (signal == "load_N") return s.load_N.size() == n ? s.load_N : x;
  if (signal == "stop_index") {
    x.resize(n);
    for (size_t k = 0; k < n; ++k) x[k] = static_cast<double>(k);
    return x;
  }
  if (s.nominal_poses.size() != n) return x;
  if (const int c = index_in(kMoveSignal, signal); c >= 0) {
    x.resize(n);
    for (size_t k = 0; k < n; ++k) {
      const double before = k > 0 ? s.nominal_poses[k - 1].components()[c] : home[c];
      x[k] = s.nominal_poses[k].components()[c] - before;
    }
    return x;
  }
  if (const int c = index_in(kPoseSignal, signal); c >= 0) {
    x.resize(n);
    for (size_t k = 0; k < n; ++k) x[k] = s.nominal_poses[k].components()[c];
    return x;
  }
  return x;
}

double softplus(double z) { return z > 30.0 ? z : std::log1p(std::exp(z)); }

// The candidate's columns from the signal's values x.
std::vector<std::vector<double>> shape_columns(const EffectSignals& s, const RotationCandidate& c,
                                               const std::vector<double>& x) {
  const size_t n = x.size();
  std::vector<std::vector<double>> b(c.shape == RotationShape::sine ? 2 : 1, std::vector<double>(n, 0.0));
  if (c.shape == RotationShape::lag) {
    const std::vector<double> y = c.constant > 0.0 && s.time_s.size() == n ? first_order_lag(x, s.time_s, c.constant) : x;
    for (size_t k = 0; k < n; ++k) b[0][k] = y[k] - y[0];
    return b;
  }
  for (size_t k = 0; k < n; ++k) {
    const double v = x[k];
    switch (c.shape) {
      case RotationShape::linear: b[0][k] = v; break;
      case RotationShape::sign: b[0][k] = v > 1e-9 ? 1.0 : (v < -1e-9 ? -1.0 : 0.0); break;
      case RotationShape::tanh: b[0][k] = std::tanh(v / c.constant); break;
      case RotationShape::step: b[0][k] = std::tanh((v - c.constant) / c.width); break;
      case RotationShape::ramp: b[0][k] = c.width * softplus((v - c.constant) / c.width); break;
      case RotationShape::sine: {
        const double w = 2.0 * kPi * (v - x[0]) / c.constant;
        b[0][k] = std::sin(w);
        b[1][k] = std::cos(w);
        break;
      }
      case RotationShape::lag: break;
    }
  }
  return b;
}

// The pre-scan's residual: the rotation components on the stops where all three are finite,
// de-meaned, with their variances.
struct RotationResidual {
  std::vector<int> stops;
  std::vector<Vector3> r;
  Vector3 var = Vector3::Zero();
};

RotationResidual rotation_residual(const EffectSignals& s) {
  RotationResidual out;
  const int n = s.stop_count();
  if (static_cast<int>(s.geometry_residual.size()) != n) return out;
  Vector3 mean = Vector3::Zero();
  for (int k = 0; k < n; ++k) {
    const Vector3 r = s.geometry_residual[k].tail<3>();
    if (!r.allFinite()) continue;
    out.stops.push_back(k);
    out.r.push_back(r);
    mean += r;
  }
  if (static_cast<int>(out.stops.size()) < kMinStops) return {};
  mean /= static_cast<double>(out.stops.size());
  for (Vector3& r : out.r) {
    r -= mean;
    out.var += r.cwiseProduct(r);
  }
  out.var /= static_cast<double>(out.stops.size());
  if (!(out.var.minCoeff() > 0.0)) return {};
  return out;
}

// T of one or two columns (values at every stop) against the residual.
double statistic(const RotationResidual& rr, const std::vector<std::vector<double>>& cols) {
  const size_t m = rr.stops.size();
  const int p = static_cast<int>(cols.size());
  double mean[2] = {0.0, 0.0};
  for (int j = 0; j < p; ++j) {
    for (int k : rr.stops) mean[j] += cols[j][k];
    mean[j] /= static_cast<double>(m);
  }
  double G[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
  Vector3 h[2] = {Vector3::Zero(), Vector3::Zero()};
  for (size_t i = 0; i < m; ++i) {
    const int k = rr.stops[i];
    double v[2];
    for (int j = 0; j < p; ++j) v[j] = cols[j][k] - mean[j];
    for (int j = 0; j < p; ++j) {
      h[j] += v[j] * rr.r[i];
      for (int l = 0; l < p; ++l) G[j][l] += v[j] * v[l];
    }
  }
  double T = 0.0;
  if (p == 1) {
    if (!(G[0][0] > 1e-300)) return 0.0;
    for (int c = 0; c < 3; ++c) T += h[0][c] * h[0][c] / G[0][0] / rr.var[c];
    return T;
  }
  const double det = G[0][0] * G[1][1] - G[0][1] * G[1][0];
  if (!(det > 1e-12 * G[0][0] * G[1][1])) return 0.0;
  for (int c = 0; c < 3; ++c) {
    const double a = h[0][c], b = h[1][c];
    T += (G[1][1] * a * a - 2.0 * G[0][1] * a * b + G[0][0] * b * b) / det / rr.var[c];
  }
  return T;
}

// The sine scan in time: every frequency of the periodogram's grid at once (each stop's phasor
// advanced by one grid step per frequency), 2 .. min(100, m/4) cycles per run.
void scan_sine(const RotationResidual& rr, const std::vector<double>& t, const std::string& signal,
               RotationCandidate& best) {
  const size_t m = rr.stops.size();
  const double t0 = t[rr.stops.front()];
  double span = 0.0;
  for (int k : rr.stops) span = std::max(span, t[k] - t0);
  if (!(span > 0.0)) return;
  constexpr int kOversampling = 4;
  const double max_cycles = std::min(100.0, 0.25 * static_cast<double>(m));
  const int j_lo = 2 * kOversampling, j_hi = static_cast<int>(kOversampling * max_cycles);
  if (j_hi <= j_lo) return;
  const double df = 1.0 / (kOversampling * span);
  const int J = j_hi - j_lo + 1;
  // Per frequency: Σ s, Σ c, Σ s², Σ s·c, Σ c², Σ s·r (3), Σ c·r (3).
  std::vector<double> acc(static_cast<size_t>(J) * 11, 0.0);
  for (size_t i = 0; i < m; ++i) {
    const double u = t[rr.stops[i]] - t0;
    const std::complex<double> z = std::polar(1.0, 2.0 * kPi * u * df);
    std::complex<double> w = std::polar(1.0, 2.0 * kPi * u * df * j_lo);
    const Vector3& r = rr.r[i];
    double* a = acc.data();
    for (int j = 0; j < J; ++j, a += 11) {
      const double sn = w.imag(), cs = w.real();
      a[0] += sn;
      a[1] += cs;
      a[2] += sn * sn;
      a[3] += sn * cs;
      a[4] += cs * cs;
      a[5] += sn * r[0];
      a[6] += sn * r[1];
      a[7] += sn * r[2];
      a[8] += cs * r[0];
      a[9] += cs * r[1];
      a[10] += cs * r[2];
      w *= z;
    }
  }
  const double dm = static_cast<double>(m);
  for (int j = 0; j < J; ++j) {
    const double* a = acc.data() + static_cast<size_t>(j) * 11;
    const double g00 = a[2] - a[0] * a[0] / dm, g01 = a[3] - a[0] * a[1] / dm, g11 = a[4] - a[1] * a[1] / dm;
    const double det = g00 * g11 - g01 * g01;
    if (!(det > 1e-12 * g00 * g11)) continue;
    double T = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double hs = a[5 + c], hc = a[8 + c];
      T += (g11 * hs * hs - 2.0 * g01 * hs * hc + g00 * hc * hc) / det / rr.var[c];
    }
    if (T > best.statistic) {
      const double f = (j_lo + j) * df;
      best = {signal, RotationShape::sine, 1.0 / f, 0.0, 1.0 / (f * kOversampling * span), T, 2};
    }
  }
}

void consider(const EffectSignals& s, const RotationResidual& rr, const std::vector<double>& x, RotationCandidate c,
              RotationCandidate& best) {
  c.columns = c.shape == RotationShape::sine ? 2 : 1;
  c.statistic = statistic(rr, shape_columns(s, c, x));
  if (c.statistic > best.statistic) best = c;
}

// The range of x over the residual's stops.
std::pair<double, double> range_of(const RotationResidual& rr, const std::vector<double>& x) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int k : rr.stops) {
    lo = std::min(lo, x[k]);
    hi = std::max(hi, x[k]);
  }
  return {lo, hi};
}

bool finite_on(const RotationResidual& rr, const std::vector<double>& x) {
  if (x.empty()) return false;
  for (int k : rr.stops) {
    if (!std::isfinite(x[k])) return false;
  }
  return true;
}

// A local step (and, in time, a ramp) along x at centres 5 % .. 95 % (or 10 % .. 90 %).
void scan_local(const EffectSignals& s, const RotationResidual& rr, const std::vector<double>& x,
                const std::string& signal, bool in_time, RotationCandidate& best) {
  const auto [lo, hi] = range_of(rr, x);
  const double range = hi - lo;
  if (!(range > 0.0)) return;
  const int centres = in_time ? 19 : 9;
  const double first = in_time ? 0.05 : 0.1, last = in_time ? 0.95 : 0.9;
  const double spacing = (last - first) / (centres - 1) * range;
  const std::vector<double> widths = in_time ? std::vector<double>{0.01, 0.05} : std::vector<double>{0.05, 0.15};
  for (int i = 0; i < centres; ++i) {
    const double centre = lo + (first + (last - first) * i / (centres - 1)) * range;
    for (double w : widths) {
      consider(s, rr, x, {signal, RotationShape::step, centre, w * range, 0.5 * spacing}, best);
      if (in_time) consider(s, rr, x, {signal, RotationShape::ramp, centre, w * range, 0.5 * spacing}, best);
    }
  }
}

class RotationEffect final : public PhysicsEffect {
 public:
  RotationEffect(const EffectSignals* s, RotationCandidate c, bool frame, const Vector6& home, double uncertainty = 0.0)
      : s_(s), c_(std::move(c)), frame_(frame), home_(home), uncertainty_(uncertainty) {
    name_ = std::string(frame_ ? "instrument_frame_rotation_with_" : "platform_rotation_with_") + c_.signal + "_" +
            to_string(c_.shape);
    cols_ = shape_columns(*s_, c_, signal_values(*s_, c_.signal, home_));
    const std::string suffix = c_.shape == RotationShape::linear || c_.shape == RotationShape::ramp
                                   ? "_per_" + unit_of(c_.signal)
                                   : c_.shape == RotationShape::lag ? "_per_K" : "";
    for (int a = 0; a < 3; ++a) {
      const std::string base = frame_ ? std::string("w") + kAxis[a][1] : std::string(kAxis[a]);
      if (c_.columns == 2) {
        names_.push_back("sine_" + base + "_rad");
        names_.push_back("cosine_" + base + "_rad");
      } else {
        names_.push_back(base + "_rad" + suffix);
      }
    }
  }
  const char* name() const override { return name_.c_str(); }
  bool library() const override { return false; }
  ModelSite site() const override { return frame_ ? ModelSite::measurement : ModelSite::platform; }
  int parameters_per_leg() const override { return 3 * c_.columns; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals&, int, int, double* b) const override {
    for (int j = 0; j < 3 * c_.columns; ++j) b[j] = 0.0;
  }
  void pose_basis(const EffectSignals& s, int stop, const ParameterJacobian&, double* a) const override {
    const int p = 3 * c_.columns;
    for (int j = 0; j < 6 * p; ++j) a[j] = 0.0;
    const Vector3 lever = frame_ ? Vector3(s.nominal_poses[stop].position_B_mm - home_.head<3>()) : Vector3::Zero();
    for (int axis = 0; axis < 3; ++axis) {
      for (int col = 0; col < c_.columns; ++col) {
        const int j = axis * c_.columns + col;
        const double f = cols_[col][stop];
        a[6 * j + 3 + axis] = f;
        if (frame_) {
          const Vector3 dp = Vector3::Unit(axis).cross(lever) * f;
          for (int k = 0; k < 3; ++k) a[6 * j + k] = dp[k];
        }
      }
    }
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return names_; }
  std::string signal_name(const EffectSignals&) const override { return c_.signal; }
  double signal(const EffectSignals& s, int stop, int) const override {
    return signal_values(s, c_.signal, home_)[stop];
  }
  std::string signal_family(const EffectSignals&) const override { return hexaglide::signal_family(c_.signal); }
  std::string physics(const EffectSignals&) const override {
    const std::string what = shape_text();
    return frame_ ? "The instrument's frame turns about its reference with " + what +
                        ": every reading is rotated, its orientation and, through the lever arm from home, its "
                        "position (the instrument's mount or its camera tilting), although the platform does not turn."
                  : "The platform's orientation follows " + what +
                        " while its position follows the legs (a cable, a joint or a support that twists the platform "
                        "with it), which no link length produces.";
  }
  std::string evidence_phrase(const EffectSignals&, int) const override {
    return std::string("the residual ") + (frame_ ? "turns, the position with the distance from home, with " : "turns with ") +
           shape_text();
  }
  std::string formula(const EffectSignals&) const override {
    const std::string f = formula_text();
    return frame_ ? "pose_measured = R(w * " + f + ") about p_home applied to the pose: d(rx, ry, rz) = w * f, dp = (w x (p - p_home)) * f"
                  : "d(rx, ry, rz)_platform = (a, b, c) * " + f;
  }
  std::string constant_name() const override {
    switch (c_.shape) {
      case RotationShape::tanh: return "width_" + unit_of(c_.signal);
      case RotationShape::step:
      case RotationShape::ramp: return "centre_" + unit_of(c_.signal);
      case RotationShape::sine: return "period_" + unit_of(c_.signal);
      case RotationShape::lag: return "time_constant_s";
      default: return "";
    }
  }
  double constant() const override { return c_.constant; }
  double constant_uncertainty() const override { return uncertainty_; }
  bool constant_log_scale() const override {
    return c_.shape == RotationShape::tanh || c_.shape == RotationShape::sine || c_.shape == RotationShape::lag;
  }
  std::vector<double> constant_grid(const EffectSignals& s) const override {
    std::vector<double> g;
    switch (c_.shape) {
      case RotationShape::tanh:
        for (double f : {0.6, 0.77, 1.0, 1.3, 1.67}) g.push_back(c_.constant * f);
        break;
      case RotationShape::sine:
        for (int i = -2; i <= 2; ++i) g.push_back(c_.constant * (1.0 + 0.5 * i * c_.step));
        break;
      case RotationShape::step:
      case RotationShape::ramp:
        for (int i = -2; i <= 2; ++i) g.push_back(c_.constant + i * c_.step);
        break;
      case RotationShape::lag: g = dictionary_time_constant_grid(s); break;
      default: break;
    }
    return g;
  }
  double nominal_constant(const EffectSignals&) const override {
    return c_.shape == RotationShape::lag ? 0.0 : std::numeric_limits<double>::quiet_NaN();
  }
  std::shared_ptr<const PhysicsEffect> with_constant(double value, double uncertainty) const override {
    if (constant_name().empty()) return nullptr;
    RotationCandidate c = c_;
    c.constant = value;
    return std::make_shared<RotationEffect>(s_, std::move(c), frame_, home_, uncertainty);
  }

 private:
  std::string formula_text() const {
    const std::string& x = c_.signal;
    const std::string c = format_number("%.5g", c_.constant), w = format_number("%.4g", c_.width);
    switch (c_.shape) {
      case RotationShape::linear: return x;
      case RotationShape::sign: return "sign(" + x + ")";
      case RotationShape::tanh: return "tanh(" + x + "/" + c + ")";
      case RotationShape::step: return "tanh((" + x + " - " + c + ")/" + w + ")";
      case RotationShape::ramp: return w + " * ln(1 + exp((" + x + " - " + c + ")/" + w + "))";
      case RotationShape::sine: return "(sin, cos)(2*pi*(" + x + " - " + x + "_0)/" + c + ")";
      case RotationShape::lag: return c_.constant > 0.0 ? "(lag(" + x + ", " + c + " s) - its first value)" : "(" + x + " - " + x + "_0)";
    }
    return x;
  }
  std::string shape_text() const {
    const std::string move = c_.signal.rfind("pose_move_", 0) == 0 ? " (the last move of the pose)" : "";
    return formula_text() + move;
  }
  const EffectSignals* s_;
  RotationCandidate c_;
  bool frame_;
  Vector6 home_;
  double uncertainty_;
  std::string name_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> cols_;
};

}  // namespace

std::vector<std::vector<double>> rotation_basis(const EffectSignals& s, const RotationCandidate& c, const Vector6& home) {
  return shape_columns(s, c, signal_values(s, c.signal, home));
}

std::vector<RotationCandidate> rotation_candidates(const EffectSignals& s, const Vector6& home, int count) {
  const RotationResidual rr = rotation_residual(s);
  if (rr.stops.empty() || count <= 0) return {};
  std::vector<RotationCandidate> best_per_signal;
  auto keep = [&](const RotationCandidate& b) {
    const double gate = b.columns == 2 ? kGateTwoColumns : kGateOneColumn;
    if (b.statistic > gate) best_per_signal.push_back(b);
  };
  // The last move of each pose axis: linear, sign, tanh at widths about its RMS.
  for (int c = 0; c < 6; ++c) {
    const std::vector<double> x = signal_values(s, kMoveSignal[c], home);
    if (!finite_on(rr, x)) continue;
    double rms = 0.0;
    for (int k : rr.stops) rms += x[k] * x[k];
    rms = std::sqrt(rms / static_cast<double>(rr.stops.size()));
    if (!(rms > 1e-9)) continue;
    RotationCandidate best;
    consider(s, rr, x, {kMoveSignal[c], RotationShape::linear}, best);
    consider(s, rr, x, {kMoveSignal[c], RotationShape::sign}, best);
    for (double f : {0.05, 0.1, 0.2, 0.4, 0.8, 1.6}) {
      consider(s, rr, x, {kMoveSignal[c], RotationShape::tanh, f * rms, 0.0, 0.3}, best);
    }
    keep(best);
  }
  // Time (else the order of the stops): a sine, a step, an onset.
  {
    const bool timed = finite_on(rr, s.time_s);
    const std::string name = timed ? "t_s" : "stop_index";
    const std::vector<double> x = signal_values(s, name, home);
    RotationCandidate best;
    scan_sine(rr, x, name, best);
    scan_local(s, rr, x, name, true, best);
    keep(best);
  }
  // Temperature, linear and lagged.
  if (finite_on(rr, s.temperature_C) && !s.time_s.empty()) {
    RotationCandidate best;
    for (double tau : dictionary_time_constant_grid(s)) {
      consider(s, rr, s.temperature_C, {"temp_C", RotationShape::lag, tau}, best);
    }
    keep(best);
  }
  // Load and each commanded pose coordinate: linear and a local step.
  std::vector<std::string> scalars;
  if (finite_on(rr, s.load_N)) scalars.push_back("load_N");
  for (const char* p : kPoseSignal) scalars.push_back(p);
  for (const std::string& name : scalars) {
    const std::vector<double> x = signal_values(s, name, home);
    if (!finite_on(rr, x)) continue;
    RotationCandidate best;
    consider(s, rr, x, {name, RotationShape::linear}, best);
    scan_local(s, rr, x, name, false, best);
    keep(best);
  }
  std::sort(best_per_signal.begin(), best_per_signal.end(),
            [](const RotationCandidate& a, const RotationCandidate& b) { return a.statistic > b.statistic; });
  if (static_cast<int>(best_per_signal.size()) > count) best_per_signal.resize(count);
  return best_per_signal;
}

void add_rotation_families(const EffectSignals& s, const Vector6& home,
                           std::vector<std::shared_ptr<const PhysicsEffect>>& out) {
  if (static_cast<int>(s.nominal_poses.size()) != s.stop_count()) return;
  for (const RotationCandidate& c : rotation_candidates(s, home)) {
    out.push_back(std::make_shared<RotationEffect>(&s, c, false, home));
    out.push_back(std::make_shared<RotationEffect>(&s, c, true, home));
  }
}

}  // namespace hexaglide
