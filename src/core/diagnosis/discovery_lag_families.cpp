#include "hexaglide/diagnosis/measurement_lag_families.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <string>

#include "hexaglide/diagnosis/discovery_dictionary.hpp"
#include "hexaglide/diagnosis/residual_structure.hpp"
#include "hexaglide/number_text.hpp"

namespace hexaglide {
namespace {

enum class Modulation { temperature, load, time, order, covariate, step, time_shape };

struct LagForm {
  Modulation kind = Modulation::time;
  std::string signal_name, family, unit, shape_text, grows_with;
  int covariate = -1;   // index into EffectSignals::covariates
  double constant = 0.0, constant_std = 0.0;  // τ (s) for temperature and a time shape, b (stop) for a step
  LagTimeShape shape = LagTimeShape::decay;   // time_shape only
  std::vector<double> grid;
  std::string cache_name;  // the series cache's name of m(k) (with the constant, its key)
};

// m(k) of the form at every stop (cached per form and constant).
const std::vector<double>& modulation(const EffectSignals& s, const LagForm& f) {
  return s.cache.get(SeriesCache::key(f.cache_name.c_str(), f.constant), [&] {
    const size_t n = s.q_mm.size();
    std::vector<double> m(n, 0.0);
    switch (f.kind) {
      case Modulation::temperature: {
        const std::vector<double> T = f.constant > 0.0 && !s.time_s.empty()
                                          ? first_order_lag(s.temperature_C, s.time_s, f.constant)
                                          : s.temperature_C;
        for (size_t k = 0; k < n; ++k) m[k] = T[k] - T[0];
        break;
      }
      case Modulation::load:
        for (size_t k = 0; k < n; ++k) m[k] = s.load_N[k];
        break;
      case Modulation::time:
        for (size_t k = 0; k < n; ++k) m[k] = (s.time_s[k] - s.time_s[0]) / 3600.0;
        break;
      case Modulation::order:
        for (size_t k = 0; k < n; ++k) m[k] = static_cast<double>(k) / 100.0;
        break;
      case Modulation::covariate: {
        const std::vector<double>& v = s.covariates[f.covariate].values;
        for (size_t k = 0; k < n; ++k) m[k] = v[k] - v[0];
        break;
      }
      case Modulation::step:
        for (size_t k = 0; k < n; ++k) m[k] = static_cast<double>(k) >= f.constant ? 1.0 : 0.0;
        break;
      case Modulation::time_shape: {
        const std::vector<double> x = lag_shape_abscissa(s);
        for (size_t k = 0; k < n; ++k) m[k] = lag_time_shape(f.shape, x[k], f.constant);
        break;
      }
    }
    return m;
  });
}

class ModulatedLag final : public PhysicsEffect {
 public:
  explicit ModulatedLag(LagForm form) : f_(std::move(form)), name_("measurement_lag_" + suffix()) {}
  const char* name() const override { return name_.c_str(); }
  bool library() const override { return false; }
  ModelSite site() const override { return ModelSite::measurement; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals&, int, int, double* b) const override { b[0] = 0.0; }
  void pose_basis(const EffectSignals& s, int stop, const ParameterJacobian&, double* a) const override {
    for (int c = 0; c < 6; ++c) a[c] = 0.0;
    if (stop == 0) return;
    const double m = modulation(s, f_)[stop];
    const Vector6 d = s.nominal_poses[stop - 1].components() - s.nominal_poses[stop].components();
    for (int c = 0; c < 6; ++c) a[c] = m * d[c];
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override {
    if (f_.kind == Modulation::time_shape) {
      return {f_.shape == LagTimeShape::decay ? "fraction_of_previous_stop_at_start" : "fraction_of_previous_stop_risen_to"};
    }
    return {f_.kind == Modulation::step ? std::string("fraction_of_previous_stop_after_change")
                                        : "fraction_of_previous_stop" + f_.unit};
  }
  std::string signal_name(const EffectSignals&) const override { return f_.signal_name; }
  double signal(const EffectSignals& s, int stop, int) const override {
    switch (f_.kind) {
      case Modulation::temperature: return s.temperature_C[stop];
      case Modulation::load: return s.load_N[stop];
      case Modulation::time: return s.time_s[stop];
      case Modulation::time_shape: return f_.family == "time" ? s.time_s[stop] : static_cast<double>(stop);
      case Modulation::covariate: return s.covariates[f_.covariate].values[stop];
      default: return static_cast<double>(stop);
    }
  }
  std::string signal_family(const EffectSignals&) const override { return f_.family; }
  std::string physics(const EffectSignals&) const override {
    return "The measurement is taken before the machine has settled: each reading still holds a part of the last "
           "move (the platform short of its stop, or the reading averaged over the end of the move), and the "
           "unsettled part " + f_.grows_with + ".";
  }
  std::string evidence_phrase(const EffectSignals&, int) const override {
    return "the residual points back towards the previous stop, by a part that " + f_.grows_with;
  }
  std::string formula(const EffectSignals&) const override {
    return "pose_measured(k) = pose(k) + c * " + f_.shape_text + " * (pose(k-1) - pose(k))";
  }
  std::string constant_name() const override {
    if (f_.kind == Modulation::temperature) return "time_constant_s";
    if (f_.kind == Modulation::time_shape) return f_.family == "time" ? "time_constant_s" : "time_constant_stops";
    if (f_.kind == Modulation::step) return "changed_at_stop";
    return "";
  }
  double constant() const override { return f_.constant; }
  double constant_uncertainty() const override { return f_.constant_std; }
  bool constant_log_scale() const override {
    return f_.kind == Modulation::temperature || f_.kind == Modulation::time_shape;
  }
  bool constant_discrete() const override { return f_.kind == Modulation::step; }
  std::vector<double> constant_grid(const EffectSignals&) const override { return f_.grid; }
  double nominal_constant(const EffectSignals&) const override {
    return f_.kind == Modulation::temperature ? 0.0 : std::numeric_limits<double>::quiet_NaN();
  }
  std::string rival_group() const override { return "move"; }
  std::shared_ptr<const PhysicsEffect> with_constant(double value, double uncertainty) const override {
    if (f_.grid.empty()) return nullptr;
    LagForm g = f_;
    g.constant = value;
    g.constant_std = uncertainty;
    describe(g);
    return std::make_shared<ModulatedLag>(std::move(g));
  }

  // The texts that depend on the constant.
  static void describe(LagForm& f) {
    switch (f.kind) {
      case Modulation::temperature:
        f.shape_text = f.constant > 0.0 ? "(lag(temp_C, " + format_number("%.4g", f.constant) + " s) - its first value)"
                                        : "(temp_C - temp_C_0)";
        f.grows_with = f.constant > 0.0 ? "grows with the temperature, lagged by the time constant" : "grows with the temperature";
        break;
      case Modulation::time_shape: {
        const std::string x = f.family == "time" ? "(t - t0)" : "k";
        const std::string tau = format_number("%.4g", f.constant) + (f.family == "time" ? " s" : " stops");
        f.shape_text = f.shape == LagTimeShape::decay ? "exp(-" + x + " / " + tau + ")"
                                                      : "(1 - exp(-" + x + " / " + tau + "))";
        f.grows_with = f.shape == LagTimeShape::decay
                           ? "is largest at the start and dies away with the running time (the machine warming in)"
                           : "rises from nothing with the running time to a level";
        break;
      }
      case Modulation::step:
        f.shape_text = "[k >= " + format_number("%.0f", f.constant) + "]";
        f.grows_with = "appears (or changes) from stop index " + format_number("%.0f", f.constant) +
                       " on (a shorter dwell, another trigger or filter setting)";
        break;
      default: break;
    }
  }

 private:
  std::string suffix() const {
    switch (f_.kind) {
      case Modulation::temperature: return "with_temp_C";
      case Modulation::load: return "with_load_N";
      case Modulation::time: return "with_t_s";
      case Modulation::order: return "with_stop_index";
      case Modulation::covariate: return "with_" + f_.signal_name;
      case Modulation::time_shape:
        return std::string(f_.shape == LagTimeShape::decay ? "decaying_with_" : "rising_with_") + f_.signal_name;
      default: return "step_in_order";
    }
  }
  LagForm f_;
  std::string name_;
};

bool all_finite(const std::vector<double>& v, size_t n) {
  if (v.size() != n) return false;
  for (double x : v) if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

std::vector<double> lag_shape_abscissa(const EffectSignals& s) {
  const size_t n = s.q_mm.size();
  std::vector<double> x(n);
  bool timed = s.time_s.size() == n && n > 0;
  for (size_t k = 0; timed && k < n; ++k) timed = std::isfinite(s.time_s[k]);
  for (size_t k = 0; k < n; ++k) x[k] = timed ? s.time_s[k] - s.time_s[0] : static_cast<double>(k);
  return x;
}

double lag_time_shape(LagTimeShape shape, double x, double tau) {
  const double e = std::exp(-std::max(0.0, x) / std::max(tau, 1e-12));
  return shape == LagTimeShape::decay ? e : 1.0 - e;
}

LagShapeCandidate lag_time_shape_candidate(const EffectSignals& s) {
  LagShapeCandidate best;
  const int n = s.stop_count();
  if (n < 50 || static_cast<int>(s.nominal_poses.size()) != n || static_cast<int>(s.geometry_residual.size()) != n) {
    return best;
  }
  const std::vector<double> x = lag_shape_abscissa(s);
  const double span = x.back() - x.front();
  if (!(span > 0.0)) return best;
  // The last move (translation) and the residual at the stops where both are known.
  std::vector<int> used;
  std::vector<Vector3> d(n, Vector3::Zero());
  for (int k = 1; k < n; ++k) {
    d[k] = s.nominal_poses[k - 1].position_B_mm - s.nominal_poses[k].position_B_mm;
    if (s.geometry_residual[k].head<3>().allFinite() && d[k].allFinite()) used.push_back(k);
  }
  if (used.size() < 50) return best;
  // σ̂²: half the mean squared difference of successive used stops (only grows with structure).
  double ss = 0.0;
  for (size_t j = 1; j < used.size(); ++j) {
    ss += (s.geometry_residual[used[j]].head<3>() - s.geometry_residual[used[j - 1]].head<3>()).squaredNorm();
  }
  const double sigma2 = ss / (2.0 * 3.0 * (used.size() - 1));
  if (!(sigma2 > 0.0)) return best;
  auto score = [&](const std::function<double(double)>& m) {
    double num = 0.0, den = 0.0;
    for (int k : used) {
      const Vector3 b = m(x[k]) * d[k];
      num += b.dot(s.geometry_residual[k].head<3>());
      den += b.squaredNorm();
    }
    return den > 0.0 ? num * num / (den * sigma2) : 0.0;
  };
  const double reference = std::max(score([](double) { return 1.0; }), score([](double v) { return v; }));
  static const double kFractions[] = {0.02, 0.04, 0.08, 0.15, 0.3, 0.6, 1.2};
  const double penalty = std::log(3.0 * std::size(kFractions));
  best.reference_score = reference;
  for (LagTimeShape shape : {LagTimeShape::decay, LagTimeShape::rise}) {
    for (double fraction : kFractions) {
      const double tau = fraction * span;
      const double t = score([&](double v) { return lag_time_shape(shape, v, tau); });
      if (t > best.score) {
        best.score = t;
        best.shape = shape;
        best.time_constant = tau;
      }
    }
  }
  best.excess = best.score - reference - penalty;
  best.found = best.score >= 25.0 && best.excess > 0.0;
  return best;
}

std::vector<int> lag_change_points(const EffectSignals& s, int count) {
  const int n = s.stop_count();
  if (static_cast<int>(s.nominal_poses.size()) != n || static_cast<int>(s.geometry_residual.size()) != n) return {};
  std::vector<Vector3> z(n, Vector3::Zero());
  std::vector<bool> valid(n, false);
  for (int k = 1; k < n; ++k) {
    const Vector3 d = s.nominal_poses[k - 1].position_B_mm - s.nominal_poses[k].position_B_mm;
    const Vector3 r = s.geometry_residual[k].head<3>();
    if (!(d.norm() > 1e-9) || !r.allFinite()) continue;
    z[k].x() = d.dot(r) / d.norm();
    valid[k] = true;
  }
  return residual_change_points(z, valid, count);
}

void add_measurement_lag_families(const EffectSignals& s, std::vector<std::shared_ptr<const PhysicsEffect>>& out) {
  const int n = s.stop_count();
  if (n < 2 || static_cast<int>(s.nominal_poses.size()) != n) return;
  const size_t un = static_cast<size_t>(n);
  auto add = [&out](LagForm f) {
    f.cache_name = "measurement lag modulation " + f.signal_name + " " + std::to_string(static_cast<int>(f.kind));
    ModulatedLag::describe(f);
    out.push_back(std::make_shared<ModulatedLag>(std::move(f)));
  };
  if (all_finite(s.temperature_C, un)) {
    LagForm f;
    f.kind = Modulation::temperature;
    f.signal_name = "temp_C";
    f.family = "temperature";
    f.unit = "_per_K";
    f.grid = dictionary_time_constant_grid(s);
    add(f);
  }
  if (all_finite(s.load_N, un)) {
    LagForm f;
    f.kind = Modulation::load;
    f.signal_name = "load_N";
    f.family = "load";
    f.unit = "_per_N";
    f.shape_text = "load_N";
    f.grows_with = "grows with the load";
    add(f);
  }
  if (all_finite(s.time_s, un)) {
    LagForm f;
    f.kind = Modulation::time;
    f.signal_name = "t_s";
    f.family = "time";
    f.unit = "_per_h";
    f.shape_text = "(t - t0)/h";
    f.grows_with = "grows with the running time";
    add(f);
  } else {
    LagForm f;
    f.kind = Modulation::order;
    f.signal_name = "stop_index";
    f.family = "order";
    f.unit = "_per_100_stops";
    f.shape_text = "k/100";
    f.grows_with = "grows from stop to stop";
    add(f);
  }
  for (size_t c = 0; c < s.covariates.size(); ++c) {
    const Covariate& cov = s.covariates[c];
    if (cov.name == "temp_C" || cov.name == "load_N" || !all_finite(cov.values, un)) continue;
    LagForm f;
    f.kind = Modulation::covariate;
    f.covariate = static_cast<int>(c);
    f.signal_name = cov.name;
    f.family = covariate_family(cov.name);
    f.unit = "_per_unit_of_" + cov.name;
    f.shape_text = "(" + cov.name + " - its first value)";
    f.grows_with = "grows with " + cov.name;
    add(f);
  }
  const LagShapeCandidate shaped = lag_time_shape_candidate(s);
  if (shaped.found) {
    LagForm f;
    f.kind = Modulation::time_shape;
    f.shape = shaped.shape;
    f.signal_name = all_finite(s.time_s, un) ? "t_s" : "stop_index";
    f.family = all_finite(s.time_s, un) ? "time" : "order";
    f.unit = "";
    f.constant = shaped.time_constant;
    for (double r : {0.4, 0.55, 0.75, 1.0, 1.35, 1.8, 2.5}) f.grid.push_back(r * shaped.time_constant);
    add(f);
  }
  const std::vector<int> breaks = lag_change_points(s, 1);
  if (!breaks.empty()) {
    LagForm f;
    f.kind = Modulation::step;
    f.signal_name = "stop_index";
    f.family = "order";
    f.constant = breaks.front();
    for (int o : {-12, -8, -5, -3, -2, -1, 0, 1, 2, 3, 5, 8, 12}) {
      const int b = breaks.front() + o;
      if (b >= 1 && b < n) f.grid.push_back(b);
    }
    add(f);
  }
}

}  // namespace hexaglide
