// Responses in time that start at an onset inside the recording: the matched-filter pre-scan over
// (t0, τ) and the dictionary's onset families at every site (time_onset_families.hpp).
#include "hexaglide/diagnosis/time_onset_families.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "hexaglide/kinematics/geometric_parameters.hpp"
#include "hexaglide/number_text.hpp"

namespace hexaglide {

const char* to_string(OnsetShape shape) {
  switch (shape) {
    case OnsetShape::rise: return "rise";
    case OnsetShape::decay: return "decay";
    case OnsetShape::step: return "step";
    case OnsetShape::ramp: return "ramp";
  }
  return "rise";
}

double onset_response(OnsetShape shape, double x, double t0, double tau, double ramp_unit) {
  if (!(x > t0)) return 0.0;
  const double d = x - t0;
  switch (shape) {
    case OnsetShape::rise: return -std::expm1(-d / tau);
    case OnsetShape::decay: return std::exp(-d / tau);
    case OnsetShape::step: return 1.0;
    case OnsetShape::ramp: return d / ramp_unit;
  }
  return 0.0;
}

namespace {

constexpr double kGate = 25.0;            // a χ² of 3 components at 1e-5, of 6 (with rotations) at 3e-4
constexpr int kOnsetSteps = 60;           // the pre-scan's onsets, 3 % .. 90 % of the run
constexpr double kFirstOnset = 0.03, kLastOnset = 0.90;
constexpr double kTimeConstants[] = {0.02, 0.04, 0.08, 0.15, 0.3, 0.6};  // × the run
constexpr double kOnsetGridFraction = 1.0 / 200.0;  // the selection's t0 grid step, of the run
// The t0 grid's offsets in steps: fine about the pre-scan's onset, coarser further out (the
// pre-scan locates the onset beside the from-start reading; the selection beside the other terms).
constexpr int kOnsetOffsets[] = {-12, -8, -5, -3, -2, -1, 0, 1, 2, 3, 5, 8, 12};

bool has_time(const EffectSignals& s) { return s.time_s.size() == s.q_mm.size() && !s.time_s.empty(); }
double x_of(const EffectSignals& s, int stop) { return has_time(s) ? s.time_s[stop] : static_cast<double>(stop); }
double ramp_unit(const EffectSignals& s) { return has_time(s) ? 3600.0 : 100.0; }

// The explained sum of squares of one column b over the stops (every component summed), b
// de-meaned (and made orthogonal to u).
struct Scan {
  std::vector<int> index;
  std::vector<Vector6> r;  // de-meaned per component; the rotations in units of the position noise
  double variance = 0.0;
  std::vector<double> b;
  std::vector<double> u;  // a de-meaned unit column b is made orthogonal to first (empty: none)
  double explained() {
    double mean = 0.0;
    for (double v : b) mean += v;
    mean /= static_cast<double>(b.size());
    for (double& v : b) v -= mean;
    if (!u.empty()) {
      double bu = 0.0;
      for (size_t j = 0; j < b.size(); ++j) bu += b[j] * u[j];
      for (size_t j = 0; j < b.size(); ++j) b[j] -= bu * u[j];
    }
    Vector6 p = Vector6::Zero();
    double bb = 0.0;
    for (size_t j = 0; j < b.size(); ++j) {
      p += b[j] * r[j];
      bb += b[j] * b[j];
    }
    return bb > 1e-300 ? p.squaredNorm() / bb : 0.0;
  }
};

// The variance of components [first, first + 3) of the stops' residual: the smaller of the
// variance about the mean and half the mean squared difference of successive stops (both only grow
// with structure); the components' mean is removed. NaN components are skipped (and set to 0).
double group_variance(std::vector<Vector6>& r, int first) {
  double ss = 0.0, dd = 0.0;
  int count = 0, pairs = 0;
  for (int c = first; c < first + 3; ++c) {
    double mean = 0.0;
    int k = 0;
    for (const Vector6& v : r) {
      if (std::isfinite(v[c])) {
        mean += v[c];
        ++k;
      }
    }
    if (k < 2) {
      for (Vector6& v : r) v[c] = 0.0;
      continue;
    }
    mean /= k;
    double previous = std::numeric_limits<double>::quiet_NaN();
    for (Vector6& v : r) {
      if (!std::isfinite(v[c])) {
        v[c] = 0.0;
        previous = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      v[c] -= mean;
      ss += v[c] * v[c];
      ++count;
      if (std::isfinite(previous)) {
        dd += (v[c] - previous) * (v[c] - previous);
        ++pairs;
      }
      previous = v[c];
    }
  }
  if (count < 2 || pairs < 1) return 0.0;
  return std::min(ss / (count - 1), dd / (2.0 * pairs));
}

}  // namespace

std::vector<OnsetCandidate> onset_candidates(const EffectSignals& s) {
  const int n = s.stop_count();
  if (static_cast<int>(s.geometry_residual.size()) != n) return {};
  Scan scan;
  for (int k = 0; k < n; ++k) {
    const Vector6& g = s.geometry_residual[k];
    if (std::isfinite(g[0]) && std::isfinite(g[1]) && std::isfinite(g[2]) && std::isfinite(x_of(s, k))) {
      scan.index.push_back(k);
      scan.r.push_back(g);
    }
  }
  const int m = static_cast<int>(scan.index.size());
  if (m < 50) return {};
  scan.variance = group_variance(scan.r, 0);
  if (!(scan.variance > 0.0)) return {};
  // The rotations, where measured, scaled to the position's noise (so each group weighs by its own).
  const double rotation_variance = group_variance(scan.r, 3);
  const double rotation_scale = rotation_variance > 0.0 ? std::sqrt(scan.variance / rotation_variance) : 0.0;
  for (Vector6& v : scan.r) v.tail<3>() *= rotation_scale;
  std::vector<double> x(m);
  for (int j = 0; j < m; ++j) x[j] = x_of(s, scan.index[j]);
  const double x_first = *std::min_element(x.begin(), x.end());
  const double span = *std::max_element(x.begin(), x.end()) - x_first;
  if (!(span > 0.0)) return {};
  scan.b.assign(m, 0.0);
  auto score = [&](const std::function<double(int)>& column) {
    for (int j = 0; j < m; ++j) scan.b[j] = column(j);
    return scan.explained() / scan.variance;
  };

  // The readings an onset must add to: linear in time, a first-order response from the first stop
  // (17 time constants, 8 a decade, from 0.02 to 2 × the run), the temperature, a bump in time.
  // An onset is located and judged by what it adds to the best of them: every onset column is
  // made orthogonal to that reading's (T is then the rise of the statistic when the onset joins it,
  // so a residual that follows the temperature and an onset together still shows the onset).
  double reference = 0.0;
  std::vector<double> reference_column;
  auto take_reference = [&](const std::function<double(int)>& column) {
    const double t = score(column);
    if (t > reference) {
      reference = t;
      reference_column = scan.b;  // de-meaned by explained()
    }
  };
  take_reference([&](int j) { return x[j]; });
  for (int i = 0; i <= 16; ++i) {
    const double tau = 0.02 * span * std::pow(10.0, i / 8.0);
    take_reference([&](int j) { return -std::expm1(-(x[j] - x_first) / tau); });
  }
  if (s.temperature_C.size() == static_cast<size_t>(n)) {
    take_reference([&](int j) { return s.temperature_C[scan.index[j]]; });
  }
  // An event that comes and goes, where the local pre-scan placed one (a bump exp(−((x − c)/w)²) in
  // time, local_bases.hpp): over the training stops the rise of a bump reads as an onset that the
  // held-out stops then contradict.
  for (const LocalBasisCandidate& c : s.candidate_local_bases) {
    if (c.signal != "time" || c.shape != "bump" || !(c.width > 0.0)) continue;
    take_reference([&](int j) {
      const double z = (x[j] - c.centre) / c.width;
      return std::exp(-z * z);
    });
  }
  std::vector<double> reference_unit;
  if (!reference_column.empty()) {
    double norm = 0.0;
    for (double v : reference_column) norm += v * v;
    if (norm > 1e-300) {
      reference_unit = reference_column;
      for (double& v : reference_unit) v /= std::sqrt(norm);
    }
  }
  auto added = [&](const OnsetCandidate& c) {
    return score([&](int j) { return onset_response(c.shape, x[j], c.onset, c.time_constant, 1.0); });
  };
  const double per_constant = std::log(3.0 * m);

  scan.u = reference_unit;
  std::vector<OnsetCandidate> best_of(4);
  for (int sh = 0; sh < 4; ++sh) best_of[sh].shape = static_cast<OnsetShape>(sh);
  // exp(−(x − x_first)/τ) once per τ: the rise and the decay at t0 are then products.
  std::vector<std::vector<double>> decay(std::size(kTimeConstants), std::vector<double>(m));
  for (size_t i = 0; i < std::size(kTimeConstants); ++i) {
    for (int j = 0; j < m; ++j) decay[i][j] = std::exp(-(x[j] - x_first) / (kTimeConstants[i] * span));
  }
  for (int step = 0; step < kOnsetSteps; ++step) {
    const double t0 = x_first + span * (kFirstOnset + (kLastOnset - kFirstOnset) * step / (kOnsetSteps - 1));
    auto keep = [&](OnsetShape shape, double tau, double t) {
      OnsetCandidate& c = best_of[static_cast<int>(shape)];
      if (t > c.score) {
        c.score = t;
        c.onset = t0;
        c.time_constant = tau;
      }
    };
    keep(OnsetShape::step, 0.0, score([&](int j) { return x[j] > t0 ? 1.0 : 0.0; }));
    keep(OnsetShape::ramp, 0.0, score([&](int j) { return x[j] > t0 ? x[j] - t0 : 0.0; }));
    for (size_t i = 0; i < std::size(kTimeConstants); ++i) {
      const double tau = kTimeConstants[i] * span, scale = std::exp((t0 - x_first) / tau);
      const std::vector<double>& e = decay[i];
      keep(OnsetShape::rise, tau, score([&](int j) { return x[j] > t0 ? 1.0 - e[j] * scale : 0.0; }));
      keep(OnsetShape::decay, tau, score([&](int j) { return x[j] > t0 ? e[j] * scale : 0.0; }));
    }
  }
  OnsetCandidate best;
  best.excess = 0.0;

  for (OnsetCandidate& c : best_of) {
    // Each constant of the shape (the onset; the time constant of a rise or a decay) costs ln(3m):
    // a step is preferred to a fast rise it cannot be told from.
    const int constants = c.shape == OnsetShape::rise || c.shape == OnsetShape::decay ? 2 : 1;
    c.excess = added(c) - constants * per_constant;
    if (c.excess > best.excess) best = c;
  }
  if (!(best.excess > kGate)) return {};
  // The best point refined on a finer grid around it, (t0, τ) together (the two trade against each
  // other: an earlier onset with a slower response), and the 1σ of each from the profile of the
  // statistic with the other free: the half-width where max over the other constant of T is
  // within 1 of the best (Δχ² = 1), at least half a fine step.
  const double coarse = span * (kLastOnset - kFirstOnset) / (kOnsetSteps - 1), fine = coarse / 6.0;
  const bool timed = best.shape == OnsetShape::rise || best.shape == OnsetShape::decay;
  std::vector<double> t0s, taus;
  for (int j = -12; j <= 12; ++j) t0s.push_back(best.onset + j * fine);
  if (timed) {
    for (int i = -6; i <= 6; ++i) taus.push_back(best.time_constant * std::pow(2.0, i / 4.0));
  } else {
    taus.push_back(0.0);
  }
  std::vector<double> over_tau(t0s.size(), 0.0), over_t0(taus.size(), 0.0);
  for (size_t a = 0; a < t0s.size(); ++a) {
    for (size_t i = 0; i < taus.size(); ++i) {
      const double t0 = t0s[a], tau = taus[i];
      const double t = score([&](int j) { return onset_response(best.shape, x[j], t0, tau, 1.0); });
      over_tau[a] = std::max(over_tau[a], t);
      over_t0[i] = std::max(over_t0[i], t);
      if (t > best.score) {
        best.score = t;
        best.onset = t0;
        best.time_constant = tau;
      }
    }
  }
  auto half_width = [&](const std::vector<double>& grid, const std::vector<double>& profile, double v0, double least) {
    double w = least;
    for (size_t i = 0; i < grid.size(); ++i) {
      if (profile[i] >= best.score - 1.0) w = std::max(w, std::abs(grid[i] - v0));
    }
    return w;
  };
  best.onset_std = half_width(t0s, over_tau, best.onset, 0.5 * fine);
  if (timed) {
    best.time_constant_std = half_width(taus, over_t0, best.time_constant, best.time_constant * (std::pow(2.0, 0.125) - 1.0));
  }
  best.excess = added(best) - (timed ? 2 : 1) * per_constant;
  // Which pose translations read it best (made orthogonal to the from-start reading as above), by
  // T less ln(3m) per coefficient beyond one: of the platform's own axes at the commanded pose, and
  // of the instrument frame's axes alone or together. Only those two are made: seven
  // near-duplicate readings of one residual would take every attempt of a selection round.
  if (static_cast<int>(s.nominal_poses.size()) == n) {
    for (int j = 0; j < m; ++j) scan.b[j] = onset_response(best.shape, x[j], best.onset, best.time_constant, 1.0);
    scan.explained();  // leaves scan.b de-meaned and orthogonal to the reference
    double bb = 0.0;
    Vector3 world = Vector3::Zero(), own = Vector3::Zero();
    for (int j = 0; j < m; ++j) {
      const Matrix3& R = s.nominal_poses[scan.index[j]].R_BP;
      const Vector3 r = scan.r[j].head<3>();
      bb += scan.b[j] * scan.b[j];
      world += scan.b[j] * r;
      own += scan.b[j] * (R.transpose() * r);
    }
    if (bb > 1e-300) {
      Eigen::Index axis = 0;
      own.cwiseAbs().maxCoeff(&axis);
      best.platform_axis = static_cast<int>(axis);
      world.cwiseAbs().maxCoeff(&axis);
      const double alone = world[axis] * world[axis];
      best.instrument_axis = world.squaredNorm() - 2.0 * per_constant * scan.variance * bb > alone ? 3 : static_cast<int>(axis);
    }
  }
  return {best};
}

namespace {

enum class Target { leg, all_legs, bars, platform, instrument };

struct OnsetForm {
  OnsetShape shape = OnsetShape::rise;
  Target target = Target::leg;
  int component = 0;  // platform: x, y, z, rx, ry, rz; instrument: x, y, z, or −1 for all three
  bool in_time = true;
  double t0 = 0.0, t0_std = 0.0, tau = 0.0, tau_std = 0.0;
  // The pre-scan's 1σ with the other constant free (onset_candidates): the least 1σ reported (the
  // selection's profile of one constant holds the other fixed, which understates it).
  double t0_least_std = 0.0, tau_least_std = 0.0;
  std::vector<double> t0_grid, tau_grid;
};

const char* const kComponent[] = {"x", "y", "z", "rx", "ry", "rz"};

bool has_time_constant(OnsetShape s) { return s == OnsetShape::rise || s == OnsetShape::decay; }

// The response r(x) in words and as a formula.
std::string response_formula(const OnsetForm& f) {
  const std::string x = f.in_time ? "t" : "k", unit = f.in_time ? " s" : " stops";
  const std::string t0 = format_number("%.5g", f.t0) + unit;
  const std::string d = "(" + x + " - " + t0 + ")";
  switch (f.shape) {
    case OnsetShape::rise: return "(1 - exp(-" + d + "/" + format_number("%.4g", f.tau) + unit + ")) for " + x + " > " + t0 + ", 0 before";
    case OnsetShape::decay: return "exp(-" + d + "/" + format_number("%.4g", f.tau) + unit + ") for " + x + " > " + t0 + ", 0 before";
    case OnsetShape::step: return "1 for " + x + " > " + t0 + ", 0 before";
    case OnsetShape::ramp: return d + (f.in_time ? "/h" : "/100 stops") + " for " + x + " > " + t0 + ", 0 before";
  }
  return "";
}

std::string shape_reading(const OnsetForm& f) {
  const std::string when = f.in_time ? "t ≈ " + format_number("%.4g", f.t0) + " s" : "stop ≈ " + format_number("%.4g", f.t0);
  const std::string tau = format_number("%.3g", f.tau) + (f.in_time ? " s" : " stops");
  switch (f.shape) {
    case OnsetShape::rise:
      return "something switched on at " + when + " (a spindle, a pump, a heater, a drive enabled) and the change grows "
             "from then on as a first-order response that saturates with a time constant of about " + tau;
    case OnsetShape::decay:
      return "something happened at " + when + " (a door opened, a load set down, a drive re-enabled) that jumped and "
             "then relaxed back with a time constant of about " + tau;
    case OnsetShape::step:
      return "something changed at " + when + " and stayed (a part knocked, a coupling that slipped, a setting "
             "changed)";
    case OnsetShape::ramp:
      return "a drift started at " + when + " (something switched on that has not yet settled)";
  }
  return "";
}

std::string unit_suffix(const OnsetForm& f) {
  return f.shape == OnsetShape::ramp ? (f.in_time ? "_per_h" : "_per_100_stops") : "";
}

class OnsetTerm final : public PhysicsEffect {
 public:
  explicit OnsetTerm(OnsetForm form) : f_(std::move(form)) {
    const std::string shape = to_string(f_.shape);
    switch (f_.target) {
      case Target::leg: name_ = shape + "_after_onset"; break;
      case Target::all_legs: name_ = "common_" + shape + "_after_onset"; break;
      case Target::bars: name_ = "bar_" + shape + "_after_onset"; break;
      case Target::platform: name_ = std::string("platform_") + kComponent[f_.component] + "_" + shape + "_after_onset"; break;
      case Target::instrument:
        name_ = "instrument_" + (f_.component >= 0 ? std::string(kComponent[f_.component]) + "_" : std::string()) + shape +
                "_after_onset";
        break;
    }
  }
  const char* name() const override { return name_.c_str(); }
  bool library() const override { return false; }
  ModelSite site() const override {
    switch (f_.target) {
      case Target::leg: return ModelSite::leg;
      case Target::all_legs: return ModelSite::all_legs;
      case Target::bars: return ModelSite::geometry;
      case Target::platform: return ModelSite::platform;
      case Target::instrument: return ModelSite::measurement;
    }
    return ModelSite::leg;
  }
  int parameters_per_leg() const override { return f_.target == Target::instrument && f_.component < 0 ? 3 : 1; }
  bool applicable(const EffectSignals& s, std::string* why) const override {
    if (f_.in_time && !has_time(s)) {
      if (why) *why = "the recording has no t_s column";
      return false;
    }
    if ((f_.target == Target::platform || f_.target == Target::instrument) &&
        static_cast<int>(s.nominal_poses.size()) != s.stop_count()) {
      if (why) *why = "no commanded pose at every stop";
      return false;
    }
    return true;
  }
  double response(const EffectSignals& s, int stop) const {
    return onset_response(f_.shape, x_of(s, stop), f_.t0, f_.tau, ramp_unit(s));
  }
  void basis(const EffectSignals& s, int stop, int, double* b) const override {
    b[0] = f_.target == Target::leg || f_.target == Target::all_legs ? response(s, stop) : 0.0;
    for (int k = 1; k < parameters_per_leg(); ++k) b[k] = 0.0;
  }
  void pose_basis(const EffectSignals& s, int stop, const ParameterJacobian& J, double* a) const override {
    const int k = parameters_per_leg();
    for (int j = 0; j < 6 * k; ++j) a[j] = 0.0;
    if (f_.target == Target::leg || f_.target == Target::all_legs) return;
    const double r = response(s, stop);
    if (r == 0.0) return;
    if (f_.target == Target::instrument) {
      if (f_.component >= 0) a[f_.component] = r;
      else for (int c = 0; c < 3; ++c) a[6 * c + c] = r;
    } else if (f_.target == Target::platform) {
      if (f_.component < 3) {
        // Along the platform's own axis at the commanded pose.
        const Vector3 axis = s.nominal_poses[stop].R_BP.col(f_.component);
        for (int c = 0; c < 3; ++c) a[c] = axis[c] * r;
      } else {
        a[f_.component] = r;
      }
    } else {
      Eigen::Map<Vector6> col(a);
      for (int i = 0; i < kLegCount; ++i) col += J.col(param::bar_length + i) * r;
    }
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override {
    const std::string u = unit_suffix(f_);
    switch (f_.target) {
      case Target::instrument:
        if (f_.component >= 0) return {std::string("onset_") + kComponent[f_.component] + "_mm" + u};
        return {"onset_x_mm" + u, "onset_y_mm" + u, "onset_z_mm" + u};
      case Target::platform:
        return {std::string("onset_") + kComponent[f_.component] + (f_.component < 3 ? "_mm" : "_rad") + u};
      case Target::bars: return {"bar_growth_mm" + u};
      default: return {"onset_mm" + u};
    }
  }
  std::string signal_name(const EffectSignals&) const override { return f_.in_time ? "t_s" : "stop_index"; }
  double signal(const EffectSignals& s, int stop, int) const override { return x_of(s, stop); }
  std::string signal_family(const EffectSignals&) const override { return f_.in_time ? "time" : "order"; }
  std::string formula(const EffectSignals&) const override {
    const std::string r = response_formula(f_);
    switch (f_.target) {
      case Target::leg: return "dq_i = c_i * r, r = " + r;
      case Target::all_legs: return "dq_i = c * r for every leg i, r = " + r;
      case Target::bars: return "d(bar length)_i = c * r for every bar i, r = " + r;
      case Target::platform:
        return std::string("d") + kComponent[f_.component] + "_platform = c * r" +
               (f_.component < 3 ? " (along the platform's own axis)" : "") + ", r = " + r;
      case Target::instrument:
        if (f_.component >= 0) return std::string("d") + kComponent[f_.component] + "_measured = c * r (in the instrument's frame), r = " + r;
        return "d(x, y, z)_measured = (a, b, c) * r, r = " + r;
    }
    return "";
  }
  std::string physics(const EffectSignals&) const override {
    std::string where;
    switch (f_.target) {
      case Target::leg: where = "one leg's joint travel changes"; break;
      case Target::all_legs: where = "every leg's joint travel changes alike"; break;
      case Target::bars: where = "every bar (fixed-length link) changes its length"; break;
      case Target::platform:
        where = std::string("the platform's own ") + kComponent[f_.component] +
                (f_.component < 3 ? " (where its measured point sits) moves" : " orientation turns");
        break;
      case Target::instrument:
        where = std::string("the instrument's frame shifts") +
                (f_.component >= 0 ? " along its " + std::string(kComponent[f_.component]) : std::string(" (x, y, z)")) +
                ", wherever the platform is";
        break;
    }
    std::string text = shape_reading(f_) + ": " + where + " from then on, not from the start of the recording.";
    text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
    return text;
  }
  std::string evidence_phrase(const EffectSignals&, int leg) const override {
    return (leg >= 0 ? "leg " + std::to_string(leg + 1) + "'s joint residual " : std::string("the residual ")) +
           "is flat until " + (f_.in_time ? "t = " + format_number("%.4g", f_.t0) + " s" : "stop " + format_number("%.4g", f_.t0)) +
           " and then " +
           (f_.shape == OnsetShape::rise    ? "rises to a new level"
            : f_.shape == OnsetShape::decay ? "jumps and relaxes back"
            : f_.shape == OnsetShape::step  ? "steps to a new level"
                                            : "drifts");
  }
  // τ, where the shape has one, is the first constant; the onset the second (else the first).
  std::string constant_name() const override {
    if (has_time_constant(f_.shape)) return f_.in_time ? "time_constant_s" : "time_constant_stops";
    return f_.in_time ? "onset_s" : "onset_stop";
  }
  double constant() const override { return has_time_constant(f_.shape) ? f_.tau : f_.t0; }
  double constant_uncertainty() const override { return has_time_constant(f_.shape) ? f_.tau_std : f_.t0_std; }
  bool constant_log_scale() const override { return has_time_constant(f_.shape); }
  bool constant_discrete() const override { return !has_time_constant(f_.shape); }
  std::vector<double> constant_grid(const EffectSignals&) const override {
    return has_time_constant(f_.shape) ? f_.tau_grid : f_.t0_grid;
  }
  std::shared_ptr<const PhysicsEffect> with_constant(double value, double uncertainty) const override {
    OnsetForm g = f_;
    if (has_time_constant(f_.shape)) {
      g.tau = value;
      g.tau_std = std::max(uncertainty, f_.tau_least_std);
    } else {
      g.t0 = value;
      g.t0_std = std::max(uncertainty, f_.t0_least_std);
    }
    return std::make_shared<OnsetTerm>(std::move(g));
  }
  std::string second_constant_name() const override {
    if (!has_time_constant(f_.shape)) return "";
    return f_.in_time ? "onset_s" : "onset_stop";
  }
  double second_constant() const override { return has_time_constant(f_.shape) ? f_.t0 : 0.0; }
  double second_constant_uncertainty() const override { return has_time_constant(f_.shape) ? f_.t0_std : 0.0; }
  std::vector<double> second_constant_grid(const EffectSignals&) const override {
    return has_time_constant(f_.shape) ? f_.t0_grid : std::vector<double>{};
  }
  std::shared_ptr<const PhysicsEffect> with_second_constant(double value, double uncertainty) const override {
    if (!has_time_constant(f_.shape)) return nullptr;
    OnsetForm g = f_;
    g.t0 = value;
    g.t0_std = std::max(uncertainty, f_.t0_least_std);
    return std::make_shared<OnsetTerm>(std::move(g));
  }
  // Size: a response of more than 2 mm (0.01 rad) is no warm-up or switched-on source on a
  // machine of this class. No sign rule: the source is unknown (a heat source grows a part, a
  // cooling pump shrinks it; a platform warms up or down).
  std::string implausibility(const EffectSignals& s, const double* beta) const override {
    double size = 0.0;
    for (int k = 0; k < parameters_per_leg(); ++k) size = std::max(size, std::abs(beta[k]));
    if (f_.shape == OnsetShape::ramp) {
      // The ramp's largest change over the recording.
      const double run = x_of(s, s.stop_count() - 1) - f_.t0;
      size *= std::max(0.0, run) / ramp_unit(s);
    }
    const bool angle = f_.target == Target::platform && f_.component >= 3;
    const double limit = angle ? 0.01 : 2.0;
    if (size > limit) {
      return "a response after the onset of " + format_number("%.3g", size) + (angle ? " rad" : " mm") +
             " is larger than any warm-up or switched-on source could make";
    }
    return "";
  }

 private:
  OnsetForm f_;
  std::string name_;
};

}  // namespace

void add_time_onset_families(const EffectSignals& s, std::vector<std::shared_ptr<const PhysicsEffect>>& out) {
  const std::vector<OnsetCandidate> candidates = onset_candidates(s);
  if (candidates.empty()) return;
  const int n = s.stop_count();
  const bool in_time = has_time(s);
  const double span = x_of(s, n - 1) - x_of(s, 0);
  const bool poses = static_cast<int>(s.nominal_poses.size()) == n;
  bool rotations = false;  // the platform's rotation components only where the residual has them
  for (const Vector6& g : s.geometry_residual) rotations = rotations || std::isfinite(g[3]) || std::isfinite(g[4]) || std::isfinite(g[5]);
  for (const OnsetCandidate& c : candidates) {
    OnsetForm f;
    f.shape = c.shape;
    f.in_time = in_time;
    f.t0 = c.onset;
    f.tau = c.time_constant;
    f.t0_least_std = c.onset_std;
    f.tau_least_std = c.time_constant_std;
    const double grid_step = span * kOnsetGridFraction;
    if (has_time_constant(c.shape)) {
      for (int j : kOnsetOffsets) f.t0_grid.push_back(c.onset + j * grid_step);
    } else {
      // A step or a ramp is sharp at its onset: the midpoints between successive stops within 3
      // grid steps of the pre-scan's onset (no finer value changes the fit), the outer offsets beyond.
      for (int k = 1; k < n; ++k) {
        const double mid = 0.5 * (x_of(s, k - 1) + x_of(s, k));
        if (std::abs(mid - c.onset) <= 3.0 * grid_step && mid > x_of(s, k - 1)) f.t0_grid.push_back(mid);
      }
      for (int j : kOnsetOffsets) {
        if (std::abs(j) > 3) f.t0_grid.push_back(c.onset + j * grid_step);
      }
      std::sort(f.t0_grid.begin(), f.t0_grid.end());
      if (f.t0_grid.empty()) f.t0_grid.push_back(c.onset);
    }
    if (has_time_constant(c.shape)) {
      for (double g : {0.4, 0.55, 0.75, 1.0, 1.35, 1.8, 2.5}) f.tau_grid.push_back(g * c.time_constant);
    }
    auto add = [&](Target t, int component = 0) {
      OnsetForm g = f;
      g.target = t;
      g.component = component;
      out.push_back(std::make_shared<OnsetTerm>(std::move(g)));
    };
    // A step is made only where it has a signature of its own: the bars and the platform's
    // rotations. At the leg and at the instrument frame it is the change points' (leg_step_in_order,
    // instrument_frame_step, discovery_dictionary.hpp); a step of every joint or of the platform's
    // x, y, z moves the measured point as the instrument frame's step does (on vertical axes a
    // common joint step is the platform's z), and their fits tie.
    if (c.shape == OnsetShape::step) {
      add(Target::bars);
      for (int comp = 3; comp < 6 && poses && rotations; ++comp) add(Target::platform, comp);
      continue;
    }
    add(Target::leg);
    add(Target::all_legs);
    add(Target::bars);
    if (poses) {
      if (c.platform_axis >= 0) add(Target::platform, c.platform_axis);
      if (c.instrument_axis >= 0) add(Target::instrument, c.instrument_axis < 3 ? c.instrument_axis : -1);
      for (int comp = 3; comp < 6 && rotations; ++comp) add(Target::platform, comp);
    }
  }
}

}  // namespace hexaglide
