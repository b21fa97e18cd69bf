#include "hexaglide/diagnosis/noise_floor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include <Eigen/Cholesky>

#include "hexaglide/number_text.hpp"
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

void validate_measurement_noise(double v, const std::string& pointer) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    throw InvalidInput(pointer, format_number("%g", v), "must be a finite number >= 0 (mm, 1 sigma per coordinate; 0: not declared)");
  }
}

namespace {

// Squared pseudo-residuals, per component; each entry has unit variance times σ² under pure noise.
struct SquaredPseudoResiduals {
  std::vector<double> e2[3];
  int count() const { return static_cast<int>(e2[0].size()); }
  void add(const Vector3& e) {
    for (int c = 0; c < 3; ++c) e2[c].push_back(e[c] * e[c]);
  }
};

// The trimmed mean of squared pseudo-residuals: the smallest (1 − γ) of them, γ = 0.1, averaged.
// For X ~ χ²₁ and ξ its (1 − γ) quantile, E[X | X ≤ ξ] = P(χ²₃ ≤ ξ)/(1 − γ) with
// P(χ²₃ ≤ ξ) = (1 − γ) − sqrt(2ξ/π)·exp(−ξ/2); its asymptotic variance (the influence function of
// a trimmed mean at a sample quantile) is Var((X − ξ)·1{X ≤ ξ})/(1 − γ)² per value, with
// E[X²·1{X ≤ ξ}] = 3·P(χ²₅ ≤ ξ), P(χ²₅ ≤ ξ) = P(χ²₃ ≤ ξ) − (ξ/2)^{3/2}·exp(−ξ/2)/Γ(5/2).
struct TrimmedChiSquare {
  static constexpr double kTrim = 0.1;
  double mean = 0.0;          // E[X | X ≤ ξ] (0.623)
  double relative_sd = 0.0;   // sd of the estimate of σ, relative, times sqrt(N) (0.80)
  TrimmedChiSquare() {
    const double z = 1.6448536269514722;  // Φ⁻¹(1 − γ/2): ξ = z² is the (1 − γ) quantile of χ²₁
    const double xi = z * z, keep = 1.0 - kTrim;
    const double p3 = keep - std::sqrt(2.0 * xi / kPi) * std::exp(-xi / 2.0);
    const double p5 = p3 - std::pow(xi / 2.0, 1.5) * std::exp(-xi / 2.0) / std::tgamma(2.5);
    mean = p3 / keep;
    const double a1 = p3 - xi * keep;                                  // E[(X − ξ)·1{X ≤ ξ}]
    const double a2 = 3.0 * p5 - 2.0 * xi * p3 + xi * xi * keep;       // E[(X − ξ)²·1{X ≤ ξ}]
    const double var_t = (a2 - a1 * a1) / (keep * keep);
    relative_sd = 0.5 * std::sqrt(var_t) / mean;  // σ = sqrt(σ²): half the relative sd of σ²
  }
};

double trimmed_mean(std::vector<double> v, double trim) {
  if (v.empty()) return kNaN;
  const size_t keep = std::max<size_t>(1, static_cast<size_t>(std::ceil((1.0 - trim) * v.size())));
  std::nth_element(v.begin(), v.begin() + (keep - 1), v.end());
  double sum = 0.0;
  for (size_t k = 0; k < keep; ++k) sum += v[k];
  return sum / keep;
}

// σ from squared pseudo-residuals: their 10 %-trimmed mean per component over the trimmed χ²₁
// mean, averaged over the three (the trimming keeps a few wild rows from setting the floor); its
// standard error 0.80·σ/sqrt(3N), inflated by sqrt(2) for the overlap of neighbouring
// pseudo-residuals (a three-point one shares stops with four others; mutual nearest neighbours
// give the same pair twice).
DifferenceCandidate candidate_from(const std::string& pairing, const SquaredPseudoResiduals& p) {
  static const TrimmedChiSquare chi2;
  DifferenceCandidate c;
  c.pairing = pairing;
  c.pseudo_residuals = p.count();
  if (p.count() < 3) return c;
  double pooled = 0.0;
  for (int k = 0; k < 3; ++k) pooled += trimmed_mean(p.e2[k], TrimmedChiSquare::kTrim) / chi2.mean;
  c.sigma = std::sqrt(pooled / 3.0);
  c.standard_error = chi2.relative_sd * c.sigma * std::sqrt(2.0 / (3.0 * p.count()));
  return c;
}

// The estimate of the same ordering with twice the spacing, and whether it is significantly larger.
DifferenceCandidate with_double_spacing(DifferenceCandidate c, const SquaredPseudoResiduals& p2) {
  const DifferenceCandidate d = candidate_from(c.pairing, p2);
  c.sigma_double_spacing = d.sigma;
  if (std::isfinite(c.sigma) && std::isfinite(d.sigma)) {
    c.spacing_z = (d.sigma - c.sigma) / std::hypot(c.standard_error, d.standard_error);
  }
  return c;
}

// Three-point pseudo-residuals along an ordering (Gasser, Sroka & Jennings-Steinmetz 1986): for
// stops sorted by x, e_j = (a·r_{j−1} + b·r_{j+1} − r_j)/sqrt(a² + b² + 1), a = (x_{j+1} − x_j)/(x_{j+1} −
// x_{j−1}), b = 1 − a: any function of x linear between the neighbours cancels exactly.
// `step` 2: the second neighbours either side (twice the spacing; see DifferenceCandidate::sigma_double_spacing).
void three_point(const std::vector<int>& sorted, const std::vector<double>& x, const std::vector<Vector3>& r,
                 SquaredPseudoResiduals& out, size_t step = 1) {
  for (size_t j = step; j + step < sorted.size(); ++j) {
    const int lo = sorted[j - step], mid = sorted[j], hi = sorted[j + step];
    const double span = x[hi] - x[lo];
    const double a = span > 0.0 ? (x[hi] - x[mid]) / span : 0.5;
    const double b = 1.0 - a;
    out.add((a * r[lo] + b * r[hi] - r[mid]) / std::sqrt(a * a + b * b + 1.0));
  }
}

struct Metric {
  double q_span = 1.0, t_span = 1.0;
  bool timed = false;
  double operator()(const DifferenceSignals& s, int a, int b) const {
    double d = (s.q_mm[a] - s.q_mm[b]).squaredNorm() / (q_span * q_span);
    if (timed) d += std::pow((s.time_s[a] - s.time_s[b]) / t_span, 2);
    return d;
  }
};

// Scales: the largest span of one joint's travel, and of the time.
Metric metric_of(const DifferenceSignals& s, const std::vector<int>& stops) {
  Metric m;
  if (stops.empty()) return m;
  double q_span = 0.0;
  for (int i = 0; i < kLegCount; ++i) {
    double lo = s.q_mm[stops[0]][i], hi = lo;
    for (int k : stops) {
      lo = std::min(lo, s.q_mm[k][i]);
      hi = std::max(hi, s.q_mm[k][i]);
    }
    q_span = std::max(q_span, hi - lo);
  }
  m.q_span = std::max(q_span, 1e-9);
  m.timed = s.time_s.size() == s.q_mm.size();
  if (m.timed) {
    double lo = s.time_s[stops[0]], hi = lo;
    for (int k : stops) {
      lo = std::min(lo, s.time_s[k]);
      hi = std::max(hi, s.time_s[k]);
    }
    m.t_span = std::max(hi - lo, 1e-9);
  }
  return m;
}

// Each stop against the mean of its k nearest stops in the metric (Gasser–Sen–Jennings style
// pseudo-residuals, scaled by 1/sqrt(1 + 1/k)).
SquaredPseudoResiduals nearest_mean(const DifferenceSignals& s, const std::vector<Vector3>& r, const std::vector<int>& stops,
                                    int k_nn) {
  SquaredPseudoResiduals out;
  const int n = static_cast<int>(stops.size());
  if (n < k_nn + 2) return out;
  const Metric metric = metric_of(s, stops);
  std::vector<std::pair<double, int>> best;
  for (int a = 0; a < n; ++a) {
    best.clear();
    for (int b = 0; b < n; ++b) {
      if (b == a) continue;
      const double d = metric(s, stops[a], stops[b]);
      if (static_cast<int>(best.size()) < k_nn) {
        best.emplace_back(d, stops[b]);
        std::push_heap(best.begin(), best.end());
      } else if (d < best.front().first) {
        std::pop_heap(best.begin(), best.end());
        best.back() = {d, stops[b]};
        std::push_heap(best.begin(), best.end());
      }
    }
    Vector3 mean = Vector3::Zero();
    for (const auto& [d, sb] : best) mean += r[sb];
    mean /= static_cast<double>(best.size());
    out.add((r[stops[a]] - mean) / std::sqrt(1.0 + 1.0 / k_nn));
  }
  return out;
}

// Within each group of stops sharing a key, each stop against its nearest member of the group
// in joint travel and time: e = (r_a − r_b)/sqrt(2).
SquaredPseudoResiduals nearest_in_group(const DifferenceSignals& s, const std::vector<Vector3>& r,
                                        const std::vector<int>& stops, const std::vector<std::vector<long long>>& key) {
  SquaredPseudoResiduals out;
  const Metric metric = metric_of(s, stops);
  std::map<std::vector<long long>, std::vector<int>> groups;
  for (int k : stops) groups[key[k]].push_back(k);
  for (const auto& [k, members] : groups) {
    if (members.size() < 2) continue;
    for (int a : members) {
      int best = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (int b : members) {
        if (b == a) continue;
        const double d = metric(s, a, b);
        if (d < best_d) {
          best_d = d;
          best = b;
        }
      }
      out.add((r[a] - r[best]) / std::sqrt(2.0));
    }
  }
  return out;
}

// The all-signal pairing (DifferenceCandidate "all_signals"): every recorded signal standardised
// to unit spread over the valid stops (a signal constant over them is left out).
struct SignalSpace {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // values[j][k]: signal j at stop k, standardised
};

SignalSpace signal_space(const DifferenceSignals& s, const std::vector<int>& stops) {
  SignalSpace space;
  const size_t n = s.q_mm.size();
  auto add = [&](const std::string& name, std::vector<double> v) {
    double mean = 0.0, m2 = 0.0;
    for (int k : stops) mean += v[k];
    mean /= stops.size();
    for (int k : stops) m2 += (v[k] - mean) * (v[k] - mean);
    const double sd = std::sqrt(m2 / stops.size());
    if (!(sd > 0.0) || !std::isfinite(sd)) return;
    for (double& x : v) x = (x - mean) / sd;
    space.names.push_back(name);
    space.values.push_back(std::move(v));
  };
  for (int i = 0; i < kLegCount; ++i) {
    std::vector<double> v(n);
    for (size_t k = 0; k < n; ++k) v[k] = s.q_mm[k][i];
    add("q" + std::to_string(i + 1) + "_mm", std::move(v));
  }
  if (s.time_s.size() == n) add("t_s", s.time_s);
  if (s.pose.size() == n) {
    for (int c = 0; c < 6; ++c) {
      std::vector<double> v(n);
      for (size_t k = 0; k < n; ++k) v[k] = s.pose[k][c];
      add(std::string("pose_") + kPoseAxisNames[c], std::move(v));
    }
  }
  if (s.direction.size() == n) {
    for (int i = 0; i < kLegCount; ++i) {
      std::vector<double> v(n);
      for (size_t k = 0; k < n; ++k) v[k] = s.direction[k][i];
      add("direction_leg" + std::to_string(i + 1), std::move(v));
    }
  }
  if (s.pose_move_sign.size() == n) {
    for (int c = 0; c < 6; ++c) {
      std::vector<double> v(n);
      for (size_t k = 0; k < n; ++k) v[k] = s.pose_move_sign[k][c];
      add(std::string("pose_move_sign_") + kPoseAxisNames[c], std::move(v));
    }
  }
  for (const Covariate& c : s.covariates) {
    if (c.values.size() != n) continue;
    bool finite = true;
    for (int k : stops) finite = finite && std::isfinite(c.values[k]);
    if (finite) add(c.name, c.values);
  }
  return space;
}

// Each valid stop's nearest other stop in Σ_j w_j·(s_j(a) − s_j(b))².
std::vector<int> weighted_nearest(const SignalSpace& space, const std::vector<double>& w, const std::vector<int>& stops) {
  const size_t m = space.names.size(), count = stops.size();
  // Row-major copies of the stops' coordinates, scaled by sqrt(w).
  std::vector<double> x(count * m);
  for (size_t a = 0; a < count; ++a) {
    for (size_t j = 0; j < m; ++j) x[a * m + j] = std::sqrt(w[j]) * space.values[j][stops[a]];
  }
  std::vector<int> nearest(count, -1);
  std::vector<double> best(count, std::numeric_limits<double>::infinity());
  for (size_t a = 0; a < count; ++a) {
    const double* xa = &x[a * m];
    for (size_t b = a + 1; b < count; ++b) {
      const double* xb = &x[b * m];
      double d = 0.0;
      for (size_t j = 0; j < m; ++j) d += (xa[j] - xb[j]) * (xa[j] - xb[j]);
      if (d < best[a]) {
        best[a] = d;
        nearest[a] = static_cast<int>(b);
      }
      if (d < best[b]) {
        best[b] = d;
        nearest[b] = static_cast<int>(a);
      }
    }
  }
  return nearest;
}

// The variogram regression of the pairs' half squared differences (per component, averaged over
// the three) on their squared disagreements, by least squares with a small ridge on the slopes:
// the intercept and the slopes β_1..β_m, each slope set to 0 unless it exceeds 3 of its
// standard errors (a signal the difference does not measurably depend on gets no weight).
struct Variogram {
  double intercept = 0.0;
  std::vector<double> slope;  // ≥ 0
};

Variogram pair_variogram(const SignalSpace& space, const std::vector<int>& stops, const std::vector<int>& nearest,
                         const std::vector<Vector3>& r) {
  const int m = static_cast<int>(space.names.size());
  Eigen::MatrixXd ata = Eigen::MatrixXd::Zero(m + 1, m + 1);
  Eigen::VectorXd aty = Eigen::VectorXd::Zero(m + 1);
  Eigen::VectorXd row(m + 1);
  double yy = 0.0;
  int pairs = 0;
  for (size_t a = 0; a < stops.size(); ++a) {
    if (nearest[a] < 0) continue;
    const int ka = stops[a], kb = stops[nearest[a]];
    row[0] = 1.0;
    for (int j = 0; j < m; ++j) row[j + 1] = std::pow(space.values[j][ka] - space.values[j][kb], 2);
    const double y = (r[ka] - r[kb]).squaredNorm() / 6.0;
    ata.selfadjointView<Eigen::Lower>().rankUpdate(row);
    aty += y * row;
    yy += y * y;
    ++pairs;
  }
  ata = ata.selfadjointView<Eigen::Lower>();
  const double ridge = 1e-6 * (ata.diagonal().tail(m).sum() / std::max(1, m) + 1e-300);
  for (int j = 1; j <= m; ++j) ata(j, j) += ridge;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(ata);
  const Eigen::VectorXd beta = ldlt.solve(aty);
  const double ss = std::max(0.0, yy - beta.dot(aty));
  const double s2 = ss / std::max(1, pairs - m - 1);
  const Eigen::MatrixXd inverse = ldlt.solve(Eigen::MatrixXd::Identity(m + 1, m + 1));
  Variogram v;
  v.intercept = beta[0];
  v.slope.assign(m, 0.0);
  for (int j = 0; j < m; ++j) {
    const double se = std::sqrt(std::max(0.0, s2 * inverse(j + 1, j + 1)));
    if (beta[j + 1] > 3.0 * se) v.slope[j] = beta[j + 1];
  }
  return v;
}

// The all-signal pairing: uniform weights, the variogram of those pairs, the weights
// 1 + kWeightGain·max(0, β_j)/intercept, pairs again; the bias bound from the variogram refitted
// on the final pairs.
DifferenceCandidate all_signal_pairing(const DifferenceSignals& s, const std::vector<Vector3>& r,
                                       const std::vector<int>& stops) {
  constexpr double kWeightGain = 50.0;
  DifferenceCandidate c;
  c.pairing = "all_signals";
  const SignalSpace space = signal_space(s, stops);
  const size_t m = space.names.size();
  if (m == 0 || stops.size() < m + 10) return c;
  std::vector<double> w(m, 1.0);
  std::vector<int> nearest = weighted_nearest(space, w, stops);
  Variogram v = pair_variogram(space, stops, nearest, r);
  const double intercept = std::max(v.intercept, 1e-30);
  for (size_t j = 0; j < m; ++j) w[j] = 1.0 + kWeightGain * v.slope[j] / intercept;
  nearest = weighted_nearest(space, w, stops);
  SquaredPseudoResiduals p;
  for (size_t a = 0; a < stops.size(); ++a) {
    if (nearest[a] >= 0) p.add((r[stops[a]] - r[stops[nearest[a]]]) / std::sqrt(2.0));
  }
  c = candidate_from("all_signals", p);
  v = pair_variogram(space, stops, nearest, r);
  double b2 = 0.0;
  int pairs = 0;
  for (size_t a = 0; a < stops.size(); ++a) {
    if (nearest[a] < 0) continue;
    const int ka = stops[a], kb = stops[nearest[a]];
    for (size_t j = 0; j < m; ++j) b2 += v.slope[j] * std::pow(space.values[j][ka] - space.values[j][kb], 2);
    ++pairs;
  }
  b2 = pairs > 0 ? b2 / pairs : 0.0;
  if (std::isfinite(c.sigma)) c.bias_bound = c.sigma - std::sqrt(std::max(0.0, c.sigma * c.sigma - b2));
  if (std::isfinite(c.bias_bound) && c.standard_error > 0.0) c.spacing_z = c.bias_bound / c.standard_error;
  for (size_t j = 0; j < m; ++j) c.signal_weights.emplace_back(space.names[j], w[j]);
  std::stable_sort(c.signal_weights.begin(), c.signal_weights.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  return c;
}

// The last-move pairing (DifferenceCandidate "last_move"): the stops sorted by x (time, else stop
// order), taken in consecutive blocks of window/4 stops; each block's stops j against the
// least-squares fit, over the `window` stops centred on the block, of r on [1, d_c, u·d_c, p_c,
// u·p_c] (d_c the last move's and p_c the commanded pose's components that vary over the
// recording, u the offset from the window's centre in x over its span: a gain linear in x),
// e_j = (r_j − fit_j)/sqrt(1 − h_jj): unit variance under pure noise for any fit chosen without r,
// and a reading that keeps c(t)·d of the last move, c smooth over the window, leaves only its
// curvature. One fit per block keeps the cost at about 4n/window fits.
SquaredPseudoResiduals last_move_regression(const DifferenceSignals& s, const std::vector<Vector3>& r,
                                            const std::vector<int>& sorted, const std::vector<double>& x,
                                            const std::vector<int>& components, int window) {
  SquaredPseudoResiduals out;
  const int n = static_cast<int>(sorted.size());
  const int p = 1 + 4 * static_cast<int>(components.size());
  if (components.empty() || n < window || window < p + 5) return out;
  const int block = std::max(1, window / 4);
  Eigen::MatrixXd a(window, p), y(window, 3);
  for (int first = 0; first < n; first += block) {
    const int last = std::min(n, first + block);
    const int lo = std::clamp((first + last) / 2 - window / 2, 0, n - window);
    const double centre = 0.5 * (x[sorted[lo]] + x[sorted[lo + window - 1]]);
    const double span = std::max(x[sorted[lo + window - 1]] - x[sorted[lo]], 1e-12);
    for (int i = 0; i < window; ++i) {
      const int k = sorted[lo + i];
      const double u = (x[k] - centre) / span;
      a(i, 0) = 1.0;
      for (size_t c = 0; c < components.size(); ++c) {
        a(i, 1 + 4 * c) = s.last_move[k][components[c]];
        a(i, 2 + 4 * c) = u * s.last_move[k][components[c]];
        a(i, 3 + 4 * c) = s.pose[k][components[c]];
        a(i, 4 + 4 * c) = u * s.pose[k][components[c]];
      }
      y.row(i) = r[k].transpose();
    }
    // Columns scaled to unit norm for the conditioning of the normal equations.
    for (int c = 0; c < p; ++c) {
      const double norm = a.col(c).norm();
      a.col(c) *= norm > 0.0 ? 1.0 / norm : 0.0;
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(a.transpose() * a + 1e-10 * Eigen::MatrixXd::Identity(p, p));
    if (ldlt.info() != Eigen::Success) continue;
    const Eigen::MatrixXd beta = ldlt.solve(a.transpose() * y);
    for (int j = first; j < last; ++j) {
      const Eigen::VectorXd aj = a.row(j - lo).transpose();
      const double h = aj.dot(ldlt.solve(aj));
      if (!(h < 0.95)) continue;
      const Eigen::Vector3d fit = (aj.transpose() * beta).transpose();
      out.add((r[sorted[j]] - fit) / std::sqrt(1.0 - h));
    }
  }
  return out;
}

std::vector<int> valid_stops(const std::vector<bool>& valid, size_t n) {
  std::vector<int> stops;
  for (size_t k = 0; k < n; ++k) {
    if (k < valid.size() && valid[k]) stops.push_back(static_cast<int>(k));
  }
  return stops;
}

}  // namespace

double difference_noise_estimate(const std::vector<JointVector>& q_mm, const std::vector<double>& time_s,
                                 const std::vector<Vector3>& residual, const std::vector<bool>& valid,
                                 int neighbours, int* used) {
  DifferenceSignals s;
  s.q_mm = q_mm;
  s.time_s = time_s;
  const std::vector<int> stops = valid_stops(valid, q_mm.size());
  const int k_nn = std::max(1, neighbours);
  if (used) *used = 0;
  if (static_cast<int>(stops.size()) < k_nn + 2) return kNaN;
  const DifferenceCandidate c = candidate_from("joint_and_time", nearest_mean(s, residual, stops, k_nn));
  if (used) *used = c.pseudo_residuals;
  return c.sigma;
}

DifferenceSignals difference_signals(const Recording& recording, const MotionHistory& history,
                                     const std::vector<Vector6>& poses) {
  DifferenceSignals s;
  const size_t n = recording.stops.size();
  s.q_mm.resize(n);
  for (size_t k = 0; k < n; ++k) s.q_mm[k] = recording.stops[k].q_mm;
  if (recording.time_s.size() == n) s.time_s = recording.time_s;
  if (history.direction.size() == n) s.direction = history.direction;
  for (const Covariate& c : recording.covariates) {
    if (c.values.size() == n) s.covariates.push_back(c);
  }
  if (poses.size() == n) {
    s.pose = poses;
    s.pose_move_sign.assign(n, Vector6::Zero());
    s.last_move.assign(n, Vector6::Zero());
    for (size_t k = 1; k < n; ++k) {
      const Vector6 d = poses[k] - poses[k - 1];
      s.last_move[k] = -d;
      for (int c = 0; c < 6; ++c) s.pose_move_sign[k][c] = d[c] > 1e-9 ? 1.0 : (d[c] < -1e-9 ? -1.0 : 0.0);
    }
  }
  return s;
}

DifferenceEstimate robust_difference_noise_estimate(const DifferenceSignals& s, const std::vector<Vector3>& r,
                                                    const std::vector<bool>& valid, const DifferenceOptions& options) {
  DifferenceEstimate out;
  const size_t n = s.q_mm.size();
  const std::vector<int> stops = valid_stops(valid, n);
  if (stops.size() < 6) return out;
  // Neighbours in time: the stops before and after in time (structure smooth in time cancels:
  // drifts, warm-ups, cycles longer than a few stops).
  if (s.time_s.size() == n) {
    std::vector<int> sorted = stops;
    std::stable_sort(sorted.begin(), sorted.end(), [&](int a, int b) { return s.time_s[a] < s.time_s[b]; });
    SquaredPseudoResiduals p, p2;
    three_point(sorted, s.time_s, r, p);
    three_point(sorted, s.time_s, r, p2, 2);
    out.candidates.push_back(with_double_spacing(candidate_from("time", p), p2));
  }
  // Neighbours along one leg's travel, reached moving the same way on that leg (structure of that
  // leg's position and direction cancels: dead bands, lost motion, screw errors on that leg).
  if (s.direction.size() == n) {
    for (int i = 0; i < kLegCount; ++i) {
      SquaredPseudoResiduals p, p2;
      std::vector<double> x(n);
      for (size_t k = 0; k < n; ++k) x[k] = s.q_mm[k][i];
      for (double sign : {-1.0, 1.0}) {
        std::vector<int> sorted;
        for (int k : stops) {
          if (s.direction[k][i] == sign) sorted.push_back(k);
        }
        std::stable_sort(sorted.begin(), sorted.end(), [&](int a, int b) { return x[a] < x[b]; });
        three_point(sorted, x, r, p);
        three_point(sorted, x, r, p2, 2);
      }
      out.candidates.push_back(with_double_spacing(candidate_from("leg" + std::to_string(i + 1) + "_travel", p), p2));
    }
    std::vector<std::vector<long long>> key(n);
    for (size_t k = 0; k < n; ++k) {
      for (int i = 0; i < kLegCount; ++i) key[k].push_back(static_cast<long long>(s.direction[k][i]));
    }
    out.candidates.push_back(candidate_from("leg_directions", nearest_in_group(s, r, stops, key)));
  }
  if (s.pose_move_sign.size() == n) {
    std::vector<std::vector<long long>> key(n);
    for (size_t k = 0; k < n; ++k) {
      for (int c = 0; c < 6; ++c) key[k].push_back(static_cast<long long>(s.pose_move_sign[k][c]));
    }
    out.candidates.push_back(candidate_from("pose_move_signs", nearest_in_group(s, r, stops, key)));
  }
  // Neighbours along one commanded pose component, and along one covariate: the closest pairs
  // there can be in that signal (its span over the stops, not the all-signal space's nearest
  // distance), so that structure of that signal alone cancels however fast it varies with it.
  auto along = [&](const std::string& name, const std::vector<double>& x) {
    std::vector<int> sorted = stops;
    std::stable_sort(sorted.begin(), sorted.end(), [&](int a, int b) { return x[a] < x[b]; });
    SquaredPseudoResiduals p, p2;
    three_point(sorted, x, r, p);
    three_point(sorted, x, r, p2, 2);
    out.candidates.push_back(with_double_spacing(candidate_from(name, p), p2));
  };
  if (s.pose.size() == n) {
    for (int c = 0; c < 6; ++c) {
      std::vector<double> x(n);
      for (size_t k = 0; k < n; ++k) x[k] = s.pose[k][c];
      along(std::string("pose_") + kPoseAxisNames[c], x);
    }
  }
  for (const Covariate& c : s.covariates) {
    if (c.values.size() != n) continue;
    bool finite = true;
    for (int k : stops) finite = finite && std::isfinite(c.values[k]);
    if (finite) along("covariate_" + c.name, c.values);
  }
  out.candidates.push_back(candidate_from("joint_and_time", nearest_mean(s, r, stops, 4)));
  if (s.last_move.size() == n && s.pose.size() == n) {
    // The last move's components that vary over the valid stops (a recording without rotations
    // has none in rx, ry, rz).
    std::vector<int> components;
    for (int c = 0; c < 6; ++c) {
      double lo = s.last_move[stops[0]][c], hi = lo;
      for (int k : stops) {
        lo = std::min(lo, s.last_move[k][c]);
        hi = std::max(hi, s.last_move[k][c]);
      }
      if (hi - lo > 1e-9) components.push_back(c);
    }
    std::vector<double> x(n);
    for (size_t k = 0; k < n; ++k) x[k] = s.time_s.size() == n ? s.time_s[k] : static_cast<double>(k);
    std::vector<int> sorted = stops;
    std::stable_sort(sorted.begin(), sorted.end(), [&](int a, int b) { return x[a] < x[b]; });
    const int window = 3 * (1 + 4 * static_cast<int>(components.size())) + 10;
    out.candidates.push_back(
        with_double_spacing(candidate_from("last_move", last_move_regression(s, r, sorted, x, components, window)),
                            last_move_regression(s, r, sorted, x, components, 2 * window)));
  }
  out.candidates.push_back(all_signal_pairing(s, r, stops));
  for (const DifferenceCandidate& c : out.candidates) {
    if (c.pairing == "all_signals") out.bias_bound = c.bias_bound;
  }

  // The smallest well-determined pairing: structure a pairing leaves can only inflate its
  // estimate. The pairings consistent with it (within consistent_z standard errors of the
  // difference) are listed: on a recording without structure that is every pairing.
  const DifferenceCandidate* smallest = nullptr;
  for (const DifferenceCandidate& c : out.candidates) {
    if (c.pseudo_residuals < options.min_pseudo_residuals || !std::isfinite(c.sigma)) continue;
    if (!smallest || c.sigma < smallest->sigma) smallest = &c;
  }
  if (!smallest) return out;
  std::vector<std::pair<double, std::string>> consistent;
  for (const DifferenceCandidate& c : out.candidates) {
    if (c.pseudo_residuals < options.min_pseudo_residuals || !std::isfinite(c.sigma)) continue;
    const double se = std::hypot(c.standard_error, smallest->standard_error);
    if (c.sigma - smallest->sigma <= options.consistent_z * se) consistent.emplace_back(c.sigma, c.pairing);
  }
  std::sort(consistent.begin(), consistent.end());
  for (const auto& [sigma, name] : consistent) out.consistent.push_back(name);
  out.sigma = smallest->sigma;
  out.spacing_z = smallest->spacing_z;
  out.may_be_inflated = std::isfinite(smallest->spacing_z) && smallest->spacing_z > options.inflated_z;
  out.standard_error = smallest->standard_error;
  out.pairing = smallest->pairing;
  out.stops = smallest->pseudo_residuals;
  return out;
}

double repeated_stops_noise_estimate(const Recording& recording, const MotionHistory& history, double tolerance_mm,
                                     int* groups, int* dof, int first_component) {
  // Key: the commanded joints rounded to the tolerance and the direction of travel of each leg.
  std::map<std::vector<long long>, std::vector<int>> by_key;
  const double tol = std::max(tolerance_mm, 1e-12);
  for (size_t k = 0; k < recording.stops.size(); ++k) {
    const RecordedStop& s = recording.stops[k];
    if (!(s.measured[first_component] && s.measured[first_component + 1] && s.measured[first_component + 2])) continue;
    std::vector<long long> key;
    for (int i = 0; i < kLegCount; ++i) key.push_back(std::llround(s.q_mm[i] / tol));
    for (int i = 0; i < kLegCount; ++i) key.push_back(static_cast<long long>(history.direction[k][i]));
    by_key[key].push_back(static_cast<int>(k));
  }
  double ss = 0.0;
  int d = 0, g = 0;
  for (const auto& [key, members] : by_key) {
    if (members.size() < 2) continue;
    ++g;
    Vector3 mean = Vector3::Zero();
    for (int k : members) mean += recording.stops[k].measured_pose.segment<3>(first_component);
    mean /= static_cast<double>(members.size());
    for (int k : members) ss += (recording.stops[k].measured_pose.segment<3>(first_component) - mean).squaredNorm();
    d += 3 * (static_cast<int>(members.size()) - 1);
  }
  if (groups) *groups = g;
  if (dof) *dof = d;
  return d > 0 ? std::sqrt(ss / d) : kNaN;
}

namespace {

// "time 5.02 um (N 498)" for each pairing, `scale` to the unit of `unit`.
std::string pairing_text(const DifferenceEstimate& e, double scale, const char* format) {
  std::string t;
  for (const DifferenceCandidate& c : e.candidates) {
    if (!std::isfinite(c.sigma)) continue;
    t += (t.empty() ? "" : ", ") + c.pairing + " " + format_number(format, scale * c.sigma);
  }
  return t;
}

// The all-signal pairing's bias bound and its heaviest signals, or nothing without it.
std::string bias_text(const DifferenceEstimate& e, double scale, const char* format) {
  for (const DifferenceCandidate& c : e.candidates) {
    if (c.pairing != "all_signals" || !std::isfinite(c.bias_bound)) continue;
    std::string heaviest;
    for (size_t j = 0; j < c.signal_weights.size() && j < 3; ++j) {
      heaviest += (j ? ", " : "") + c.signal_weights[j].first + format_number(" x%.3g", c.signal_weights[j].second);
    }
    return "; the all-signal pairing (weights " + heaviest + ") may keep up to " +
           format_number(format, scale * c.bias_bound) + " of structure";
  }
  return "";
}

// One sentence on a difference estimate: which pairing gave it, with what error, and the others.
std::string difference_text(const DifferenceEstimate& e, const std::string& residual, double scale, const char* format) {
  std::string consistent;
  for (size_t k = 1; k < e.consistent.size(); ++k) consistent += (k > 1 ? ", " : "") + e.consistent[k];
  return "differences between neighbouring stops on the " + residual + " residual, smallest with the pairing " +
         e.pairing + " (" + std::to_string(e.stops) + " stops" +
         (consistent.empty() ? "; no other pairing agrees" : "; agreeing within 2 standard errors: " + consistent) +
         "): " + format_number(format, scale * e.sigma) + " +/- " + format_number(format, scale * e.standard_error) +
         " (every pairing: " + pairing_text(e, scale, format) + ")" + bias_text(e, scale, format);
}

// The warning when the floor's pairing grows with its spacing, or nothing.
std::string inflation_text(const NoiseFloor& f) {
  if (!f.difference_may_be_inflated) return "";
  return "; the floor's pairing (" + f.difference_pairing + ") grows with the distance between its pairs (z = " +
         format_number("%.1f", f.difference_spacing_z) +
         "): structure that changes over that distance may inflate the floor";
}

}  // namespace

NoiseFloor estimate_noise_floor(const Recording& recording, const MotionHistory& history,
                                const std::vector<Vector3>& residual, const std::vector<bool>& valid,
                                const NoiseFloorOptions& options, const std::vector<Vector6>& poses) {
  validate_measurement_noise(options.declared_position_mm);
  NoiseFloor f;
  f.declared_mm = options.declared_position_mm > 0.0 ? options.declared_position_mm : kNaN;
  f.repeated_stops_mm = repeated_stops_noise_estimate(recording, history, options.repeat_tolerance_mm,
                                                      &f.repeated_groups, &f.repeated_dof);
  const DifferenceEstimate e =
      robust_difference_noise_estimate(difference_signals(recording, history, poses), residual, valid, options.difference);
  f.difference_mm = e.sigma;
  f.difference_stops = e.stops;
  f.difference_pairing = e.pairing;
  f.difference_standard_error_mm = e.standard_error;
  f.difference_candidates = e.candidates;
  f.difference_bias_bound_mm = e.bias_bound;
  if (options.declared_position_mm > 0.0) {
    f.position_mm = f.declared_mm;
    f.method = "declared";
    f.text = "declared instrument noise " + format_number("%.2f um", 1000.0 * f.declared_mm);
  } else if (std::isfinite(f.repeated_stops_mm) && f.repeated_dof >= options.min_repeated_dof) {
    f.position_mm = f.repeated_stops_mm;
    f.method = "repeated_stops";
    f.text = "scatter of " + std::to_string(f.repeated_groups) + " repeated stops (" +
             std::to_string(f.repeated_dof) + " degrees of freedom): " + format_number("%.2f um", 1000.0 * f.repeated_stops_mm);
  } else {
    f.position_mm = std::isfinite(f.difference_mm) ? f.difference_mm : 0.0;
    f.method = "difference";
    f.text = std::isfinite(f.difference_mm) ? difference_text(e, "geometry-only", 1000.0, "%.2f um")
                                            : std::string("too few stops for a difference estimate");
    f.difference_may_be_inflated = e.may_be_inflated;
    f.difference_spacing_z = e.spacing_z;
  }
  std::string others;
  if (f.method != "repeated_stops" && std::isfinite(f.repeated_stops_mm)) {
    others += "repeated stops " + format_number("%.2f um", 1000.0 * f.repeated_stops_mm) + " (" +
              std::to_string(f.repeated_dof) + " dof)";
  }
  if (f.method != "difference" && std::isfinite(f.difference_mm)) {
    others += std::string(others.empty() ? "" : ", ") + "difference " + format_number("%.2f um", 1000.0 * f.difference_mm) +
              " (" + f.difference_pairing + ")";
  }
  if (!others.empty()) f.text += "; other estimates: " + others;
  return f;
}

void refine_noise_floor(NoiseFloor& f, const Recording& recording, const MotionHistory& history,
                        const std::vector<Vector3>& residual, const std::vector<bool>& valid,
                        const NoiseFloorOptions& options, const std::vector<Vector6>& poses) {
  const DifferenceEstimate e =
      robust_difference_noise_estimate(difference_signals(recording, history, poses), residual, valid, options.difference);
  f.difference_final_mm = e.sigma;
  if (f.method != "difference" || !std::isfinite(f.difference_final_mm)) return;
  if (!(f.difference_final_mm < f.position_mm)) {
    f.text += "; on the final model's residual " + format_number("%.2f um", 1000.0 * f.difference_final_mm) + " (" +
              e.pairing + ")";
    // A final estimate at least as large that does not grow with its spacing bounds the floor
    // from above: the floor is then not inflated either.
    if (!e.may_be_inflated) f.difference_may_be_inflated = false;
    f.text += inflation_text(f);
    return;
  }
  f.text = difference_text(e, "final model's", 1000.0, "%.2f um") + "; on the geometry-only residual " +
           format_number("%.2f um", 1000.0 * f.position_mm) + " (" + f.difference_pairing + ")" +
           (std::isfinite(f.repeated_stops_mm) ? "; repeated stops " + format_number("%.2f um", 1000.0 * f.repeated_stops_mm) : "");
  f.position_mm = f.difference_final_mm;
  f.difference_pairing = e.pairing;
  f.difference_standard_error_mm = e.standard_error;
  f.difference_stops = e.stops;
  f.difference_bias_bound_mm = e.bias_bound;
  f.difference_may_be_inflated = e.may_be_inflated;
  f.difference_spacing_z = e.spacing_z;
  f.text += inflation_text(f);
}

void estimate_rotation_noise_floor(NoiseFloor& f, const Recording& recording, const MotionHistory& history,
                                   const std::vector<Vector3>& residual, const std::vector<bool>& valid,
                                   const NoiseFloorOptions& options, const std::vector<Vector6>& poses) {
  bool any = false;
  for (bool v : valid) any = any || v;
  if (!any) return;
  int groups = 0, dof = 0;
  f.rotation_repeated_stops_deg =
      kDegPerRad * repeated_stops_noise_estimate(recording, history, options.repeat_tolerance_mm, &groups, &dof, 3);
  const DifferenceEstimate e =
      robust_difference_noise_estimate(difference_signals(recording, history, poses), residual, valid, options.difference);
  f.rotation_difference_deg = kDegPerRad * e.sigma;
  f.rotation_difference_pairing = e.pairing;
  f.rotation_difference_standard_error_deg = kDegPerRad * e.standard_error;
  if (std::isfinite(f.rotation_repeated_stops_deg) && dof >= options.min_repeated_dof) {
    f.rotation_deg = f.rotation_repeated_stops_deg;
    f.rotation_method = "repeated_stops";
  } else if (std::isfinite(f.rotation_difference_deg)) {
    f.rotation_deg = f.rotation_difference_deg;
    f.rotation_method = "difference";
  } else {
    return;
  }
  f.text += "; rotation floor " + format_number("%.5f deg", f.rotation_deg) + " (" + f.rotation_method +
            (f.rotation_method == "difference" ? ", pairing " + e.pairing + ", +/- " +
                                                     format_number("%.5f deg", f.rotation_difference_standard_error_deg)
                                               : std::string()) +
            ")";
}

void refine_rotation_noise_floor(NoiseFloor& f, const Recording& recording, const MotionHistory& history,
                                 const std::vector<Vector3>& residual, const std::vector<bool>& valid,
                                 const NoiseFloorOptions& options, const std::vector<Vector6>& poses) {
  if (f.rotation_method.empty()) return;
  const DifferenceEstimate e =
      robust_difference_noise_estimate(difference_signals(recording, history, poses), residual, valid, options.difference);
  f.rotation_difference_final_deg = kDegPerRad * e.sigma;
  if (f.rotation_method != "difference" || !std::isfinite(f.rotation_difference_final_deg) ||
      !(f.rotation_difference_final_deg < f.rotation_deg)) {
    return;
  }
  f.text += "; rotation floor on the final model's residual " + format_number("%.5f deg", f.rotation_difference_final_deg) +
            " (pairing " + e.pairing + ")";
  f.rotation_deg = f.rotation_difference_final_deg;
  f.rotation_difference_pairing = e.pairing;
  f.rotation_difference_standard_error_deg = kDegPerRad * e.standard_error;
}

}  // namespace hexaglide
