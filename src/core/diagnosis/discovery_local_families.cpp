// Local bases (a smooth step, ramp, bump or saturating response along a signal, at each target the
// signal acts on) and usage responses (to the accumulated travel) of the discovery dictionary, and
// the matched-filter pre-scan that places them.
#include "hexaglide/diagnosis/local_bases.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "hexaglide/number_text.hpp"

namespace hexaglide {
namespace {

enum class Shape { step, ramp, bump, saturating, level, direction };

const char* shape_name(Shape s) {
  switch (s) {
    case Shape::step: return "step";
    case Shape::ramp: return "ramp";
    case Shape::bump: return "bump";
    case Shape::saturating: return "saturating";
    case Shape::level: return "level";
    case Shape::direction: return "direction";
  }
  return "step";
}

Shape shape_of(const std::string& name) {
  if (name == "ramp") return Shape::ramp;
  if (name == "bump") return Shape::bump;
  if (name == "saturating") return Shape::saturating;
  if (name == "level") return Shape::level;
  if (name == "direction") return Shape::direction;
  return Shape::step;
}

double saturating(double a_mm, double s0_mm) { return 1.0 - std::exp(-a_mm / s0_mm); }

// The local shapes of x about centre c with width w: step tanh(z), ramp w·ln(1 + e^z) (slope 0
// before c, 1 after), bump exp(−z²); z = (x − c)/w. Saturating: 1 − exp(−x/c) (c the signal's
// constant, w unused), for a signal that starts at a natural zero.
double local_shape(Shape shape, double x, double c, double w) {
  if (shape == Shape::saturating) return saturating(x, c);
  const double z = (x - c) / w;
  switch (shape) {
    case Shape::step: {
      // tanh z = sign(z)·(1 − 2/(e^{2|z|} + 1)), one exp (the library's tanh is several times slower)
      const double t = 1.0 - 2.0 / (std::exp(2.0 * std::abs(z)) + 1.0);
      return z < 0.0 ? -t : t;
    }
    case Shape::ramp: return w * (z > 0.0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z)));
    default: return std::exp(-z * z);
  }
}

constexpr double kGate = 25.0;          // one leg, or time: about a 3-component χ² at 1e-5
constexpr double kCommonGate = 45.0;    // the sum over six legs: χ²₁₈ at about 2e-4
constexpr double kExcessGate = 1.06;   // residual RMS over the floor below which nothing is scanned
constexpr int kCentreSteps = 5;         // the term's centre grid: ±5 steps around the pre-scan's
constexpr double kTravelGridSteps = 80.0, kTimeGridSteps = 80.0;
constexpr int kScalarCandidates = 3;    // the recording-wide signals: the best few pass to the fit
constexpr int kScanCentres = 20;        // the pre-scan's centres along a signal (5 % .. 95 % of its range)
const double kScanWidths[] = {0.01, 0.025, 0.06, 0.15};  // its widths, fractions of the range (1 %: bumps)
// A bump's widest: 12 % of the range (its term's widths up to 2 × the pre-scan's 6 %). Broader, a
// bump spans half the stroke and more, which the polynomials of the signal describe: round 7, a
// bump of 0.19 of the travel took a V-shaped kink (sealed5_leg_lead_turn) and a cube of the travel
// on every leg (sealed2_all_legs) with library terms riding along.
constexpr double kMaxBumpWidth = 0.12;
// A local shape's widest (a step's, a ramp's, a bump's in time): 0.2 of the signal's range (see
// width_grid below); in time the pre-scan reaches it too.
constexpr double kMaxWidth = 0.2;
constexpr double kMaxTimeBumpWidth = kMaxWidth;
const double kScanConstants[] = {0.05, 0.15, 0.5, 1.5};  // a saturating response's, of the signal's end

// The per-leg signals the local shapes run along (besides the usage responses below).
const char* const kLegSignals[] = {"travel", "travel_since_reversal", "accumulated_travel"};

const std::vector<double>& accumulated_flat(const EffectSignals& s) {
  return s.cache.get("local accumulated travel", [&s] {
    const std::vector<JointVector> A = accumulated_travel_mm(s);
    std::vector<double> v(A.size() * (kLegCount + 1));
    for (size_t k = 0; k < A.size(); ++k) {
      for (int i = 0; i < kLegCount; ++i) v[k * (kLegCount + 1) + i] = A[k][i];
      v[k * (kLegCount + 1) + kLegCount] = A[k].mean();
    }
    return v;
  });
}

// A per-leg signal's value at (stop, leg): the travel q_i, the travel since the leg's last
// reversal, its accumulated travel Σ|Δq_i|.
double leg_signal_value(const EffectSignals& s, const std::string& signal, int stop, int leg) {
  if (signal == "travel_since_reversal") return s.history.travel_since_reversal_mm[stop][leg];
  if (signal == "accumulated_travel") return accumulated_flat(s)[stop * (kLegCount + 1) + leg];
  return s.q_mm[stop][leg];
}

bool leg_signal_available(const EffectSignals& s, const std::string& signal) {
  if (signal == "travel_since_reversal") return static_cast<int>(s.history.travel_since_reversal_mm.size()) == s.stop_count();
  return true;
}

// The recording-wide (one per stop) signals: the travel common to all legs (the mean of the six),
// load_N, temp_C (lagged by lag_s > 0), each commanded pose coordinate.
const char* const kScalarSignals[] = {"mean_travel", "load_N", "temp_C", "pose_x", "pose_y", "pose_z",
                                      "pose_rx", "pose_ry", "pose_rz"};

int pose_coordinate(const std::string& signal) {
  const char* const names[] = {"pose_x", "pose_y", "pose_z", "pose_rx", "pose_ry", "pose_rz"};
  for (int c = 0; c < 6; ++c) {
    if (signal == names[c]) return c;
  }
  return -1;
}

// The series of a recording-wide signal (empty where the recording lacks it), cached.
const std::vector<double>& scalar_series(const EffectSignals& s, const std::string& signal, double lag_s) {
  return s.cache.get(SeriesCache::key(("local " + signal).c_str(), lag_s), [&] {
    const int n = s.stop_count();
    std::vector<double> x;
    if (signal == "mean_travel") {
      for (int k = 0; k < n; ++k) x.push_back(s.q_mm[k].mean());
    } else if (signal == "time") {
      // t_s, else the stop index (as the time bump's pre-scan)
      const bool in_time = static_cast<int>(s.time_s.size()) == n;
      for (int k = 0; k < n; ++k) x.push_back(in_time ? s.time_s[k] : static_cast<double>(k));
    } else if (signal == "load_N") {
      if (static_cast<int>(s.load_N.size()) == n) x = s.load_N;
    } else if (signal == "temp_C") {
      if (static_cast<int>(s.temperature_C.size()) == n) {
        x = lag_s > 0.0 && static_cast<int>(s.time_s.size()) == n ? first_order_lag(s.temperature_C, s.time_s, lag_s)
                                                                  : s.temperature_C;
      }
    } else if (const int c = pose_coordinate(signal); c >= 0 && static_cast<int>(s.nominal_poses.size()) == n) {
      for (int k = 0; k < n; ++k) x.push_back(s.nominal_poses[k].components()[c]);
    }
    return x;
  });
}

// The matched-filter statistic of basis columns over the valid stops, in one pass: for a column
// b, T = |Σ_k (b_k − b̄)·r_k|² / (Σ_k (b_k − b̄)²·σ²).
struct MatchedFilter {
  const std::vector<Vector3>& r;
  const std::vector<int>& index;
  double variance;
  Vector3 r_sum = Vector3::Zero();
  MatchedFilter(const std::vector<Vector3>& residual, const std::vector<int>& idx, double var)
      : r(residual), index(idx), variance(var) {
    for (int k : index) r_sum += r[k];
  }
  template <class Basis>
  double operator()(Basis&& basis) const {
    double sb = 0.0, sbb = 0.0;
    Vector3 p = Vector3::Zero();
    for (int k : index) {
      const double v = basis(k);
      sb += v;
      sbb += v * v;
      p += v * r[k];
    }
    const double mean = sb / static_cast<double>(index.size());
    const double bb = sbb - sb * mean;
    if (!(bb > 1e-12 * sbb) || !(bb > 1e-300)) return 0.0;
    p -= mean * r_sum;
    return p.squaredNorm() / (bb * variance);
  }
};

// The scan grid of one shape along a signal whose values over the valid stops span lo..hi:
// (centre, width) pairs; a saturating response's (constant, 0), only where the signal starts at a
// natural zero (lo ≥ 0, hi > 0).
std::vector<std::pair<double, double>> scan_grid(Shape shape, double lo, double hi) {
  std::vector<std::pair<double, double>> grid;
  const double range = hi - lo;
  if (!(range > 1e-9)) return grid;
  if (shape == Shape::saturating) {
    if (lo < 0.0 || !(hi > 0.0)) return grid;
    for (double f : kScanConstants) grid.emplace_back(f * hi, 0.0);
    return grid;
  }
  // Centres 5 % .. 95 % of the range, kScanCentres of them, or denser where the width is
  // narrower than their spacing (a narrow bump between two centres would be missed).
  for (double fraction : kScanWidths) {
    if (fraction < kScanWidths[1] && shape != Shape::bump) continue;  // narrower, a step or ramp is the same
    if (fraction > kMaxBumpWidth && shape == Shape::bump) continue;    // broader, a bump is a travel polynomial
    const int centres = std::max(kScanCentres, static_cast<int>(std::ceil(0.9 / fraction)) + 1);
    for (int j = 0; j < centres; ++j) grid.emplace_back(lo + range * (0.05 + 0.9 * j / (centres - 1)), fraction * range);
  }
  return grid;
}

// The centres' spacing of scan_grid at a width (a fraction of the range).
double scan_centre_spacing(double fraction, double range) {
  const int centres = std::max(kScanCentres, static_cast<int>(std::ceil(0.9 / fraction)) + 1);
  return range * 0.9 / (centres - 1);
}

// A pre-scan's point refined on a finer grid about it: centres a quarter of the coarse spacing
// apart (±4 of them), widths in eighth octaves (±4), none wider than `widest`. statistic(c, w):
// the matched filter there. The term's grids are spaced about this point (a coarse point between
// two of the truth's leaves a misfit the structure tests then see). Refined: a recording-wide
// signal's bump and the bump in time; a step or a ramp only along a signal no library effect
// reads (a pose component), `steps` true. Refined along the temperature too, a step took the place of the library's thermal growth on tuned-on runs
// (sealed7_library_thermal seed 2, sealed7_combination_two seeds 2 and 3); refined along the legs'
// signals, a bump along the travel took sealed5_leg_lead_turn seed 3 to a library lead scale and
// added a per-leg bump beside the common one on sealed5_all_legs_grinder_bump seed 3: a library
// reading has no such refinement to match. Saturating responses are left at their grid point.
template <class Statistic>
void refine_candidate(LocalBasisCandidate& c, double centre_spacing, double widest, bool steps, Statistic&& statistic) {
  const bool shaped = c.shape == "bump" || (steps && (c.shape == "step" || c.shape == "ramp"));
  if (!shaped || !(c.width > 0.0) || !(c.score > 0.0)) return;
  const double c0 = c.centre, w0 = c.width;
  for (int j = -4; j <= 4; ++j) {
    for (int i = -4; i <= 4; ++i) {
      const double centre = c0 + j * 0.25 * centre_spacing, w = w0 * std::pow(2.0, i / 8.0);
      if (w > widest * (1.0 + 1e-9)) continue;
      const double t = statistic(centre, w);
      if (t > c.score) {
        c.centre = centre;
        c.width = w;
        c.score = t;
      }
    }
  }
}

// One signal over the valid stops in ascending order with the residual and prefix sums, so that a
// local shape's statistic costs only the stops where it is not flat: a bump is 0 beyond ±4 widths
// (e^−16), a step ±1 beyond ±6 (1 − tanh 6 = 1e−5), a ramp 0 before and x − c after (the
// softplus's tails, 2.5e−3 of a width): there the sums come from the prefix sums.
struct SortedSignal {
  std::vector<double> x, sx, sxx;  // values; prefix sums of x and x² (size m + 1)
  std::vector<Vector3> r, sr, sxr;  // residuals; prefix sums of r and x·r
  double lo = 0.0, hi = 0.0;
};

template <class Value>
SortedSignal sorted_signal(Value&& value, const std::vector<Vector3>& residual, const std::vector<int>& index) {
  SortedSignal g;
  const size_t m = index.size();
  std::vector<std::pair<double, int>> order(m);
  for (size_t j = 0; j < m; ++j) order[j] = {value(index[j]), index[j]};
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  g.x.resize(m);
  g.r.resize(m);
  g.sx.assign(m + 1, 0.0);
  g.sxx.assign(m + 1, 0.0);
  g.sr.assign(m + 1, Vector3::Zero());
  g.sxr.assign(m + 1, Vector3::Zero());
  for (size_t j = 0; j < m; ++j) {
    const double x = order[j].first;
    g.x[j] = x;
    g.r[j] = residual[order[j].second];
    g.sx[j + 1] = g.sx[j] + x;
    g.sxx[j + 1] = g.sxx[j] + x * x;
    g.sr[j + 1] = g.sr[j] + g.r[j];
    g.sxr[j + 1] = g.sxr[j] + x * g.r[j];
  }
  if (m > 0) {
    g.lo = g.x.front();
    g.hi = g.x.back();
  }
  return g;
}

// The matched-filter statistic (as MatchedFilter) of a shape along a sorted signal.
double sorted_statistic(const SortedSignal& g, Shape shape, double c, double w, double variance) {
  const size_t m = g.x.size();
  if (m == 0) return 0.0;
  double sb = 0.0, sbb = 0.0;
  Vector3 p = Vector3::Zero();
  size_t i0 = 0, i1 = m;
  if (shape == Shape::step || shape == Shape::ramp || shape == Shape::bump) {
    const double h = (shape == Shape::bump ? 4.0 : 6.0) * w;
    i0 = static_cast<size_t>(std::lower_bound(g.x.begin(), g.x.end(), c - h) - g.x.begin());
    i1 = static_cast<size_t>(std::upper_bound(g.x.begin(), g.x.end(), c + h) - g.x.begin());
    const double left = static_cast<double>(i0), right = static_cast<double>(m - i1);
    if (shape == Shape::step) {
      sb = right - left;
      sbb = right + left;
      p = (g.sr[m] - g.sr[i1]) - g.sr[i0];
    } else if (shape == Shape::ramp) {
      const double sx = g.sx[m] - g.sx[i1], sxx = g.sxx[m] - g.sxx[i1];
      sb = sx - c * right;
      sbb = sxx - 2.0 * c * sx + c * c * right;
      p = (g.sxr[m] - g.sxr[i1]) - c * (g.sr[m] - g.sr[i1]);
    }
  }
  for (size_t j = i0; j < i1; ++j) {
    const double v = local_shape(shape, g.x[j], c, w);
    sb += v;
    sbb += v * v;
    p += v * g.r[j];
  }
  const double mean = sb / static_cast<double>(m);
  const double bb = sbb - sb * mean;
  if (!(bb > 1e-12 * sbb) || !(bb > 1e-300)) return 0.0;
  p -= mean * g.sr[m];
  return p.squaredNorm() / (bb * variance);
}

}  // namespace

std::vector<JointVector> accumulated_travel_mm(const EffectSignals& s) {
  const size_t n = s.q_mm.size();
  std::vector<JointVector> out(n, JointVector::Zero());
  for (size_t k = 1; k < n; ++k) out[k] = out[k - 1] + (s.q_mm[k] - s.q_mm[k - 1]).cwiseAbs();
  return out;
}

std::vector<LocalBasisCandidate> local_basis_candidates(const EffectSignals& s, const std::vector<Vector3>& residual_mm,
                                                        const std::vector<bool>& valid, double sigma_mm) {
  std::vector<LocalBasisCandidate> out;
  const int n = s.stop_count();
  std::vector<int> index;
  for (int k = 0; k < n && k < static_cast<int>(residual_mm.size()) && k < static_cast<int>(valid.size()); ++k) {
    if (valid[k] && residual_mm[k].allFinite()) index.push_back(k);
  }
  if (index.size() < 50 || !(sigma_mm > 0.0)) return out;
  const double variance = sigma_mm * sigma_mm;
  // The cheap gate first: a residual within kExcessGate of the floor has nothing a local basis
  // could bring above the held-out rule's reach.
  double ss = 0.0;
  for (int k : index) ss += residual_mm[k].squaredNorm();
  if (ss / (3.0 * index.size()) <= kExcessGate * kExcessGate * variance) return out;
  const MatchedFilter score(residual_mm, index, variance);
  const bool has_direction = static_cast<int>(s.history.direction.size()) == n;
  const bool in_time = !s.time_s.empty();
  std::vector<double> x_time(n);
  for (int k = 0; k < n; ++k) x_time[k] = in_time ? s.time_s[k] : static_cast<double>(k);
  const double t0 = x_time[index.front()], span = x_time[index.back()] - t0;

  // The global bases of each signal a local one must beat (by the gate) to be scanned: a local
  // basis earns its cost only where it explains more than the forms the dictionary already has.
  // Time: linear, and saturating at three time constants.
  double time_reference = 0.0;
  if (span > 0.0) {
    time_reference = score([&](int k) { return x_time[k]; });
    for (double f : {0.1, 0.3, 1.0}) {
      time_reference = std::max(time_reference, score([&](int k) { return saturating(x_time[k] - t0, f * span); }));
    }
  }
  // Per leg: the direction of travel (on random stops it follows the position, so a dead band
  // scores on every basis of the travel). The travel polynomials are no reference: this crude
  // filter (the pose residual against one leg's signal) gives them as much as a real step.
  JointVector direction_reference = JointVector::Zero();
  double common_direction_reference = 0.0;
  for (int leg = 0; leg < kLegCount && has_direction; ++leg) {
    direction_reference[leg] = score([&](int k) { return s.history.direction[k][leg]; });
    common_direction_reference += direction_reference[leg];
  }

  // Along each per-leg signal: per leg, and summed over the six legs on one grid of the signal's
  // value (all legs as one). The references besides the direction: the travel since reversal, its
  // linear form and the lost motion (direction × saturating in it, the dictionary's); the
  // accumulated travel, its linear form and the time's global forms (it grows with time). Along
  // the travel every shape (step, ramp, bump) passes on its own; along the others the best shape.
  for (const char* signal_name : kLegSignals) {
    const std::string signal = signal_name;
    if (!leg_signal_available(s, signal)) continue;
    const bool travel = signal == "travel";
    std::vector<double> xs(static_cast<size_t>(n) * kLegCount);  // the signal at (stop, leg), once
    for (int k = 0; k < n; ++k) {
      for (int leg = 0; leg < kLegCount; ++leg) xs[k * kLegCount + leg] = leg_signal_value(s, signal, k, leg);
    }
    auto value = [&xs](int k, int leg) { return xs[k * kLegCount + leg]; };
    std::vector<SortedSignal> sorted;
    for (int leg = 0; leg < kLegCount; ++leg) sorted.push_back(sorted_signal([&](int k) { return value(k, leg); }, residual_mm, index));
    JointVector reference = direction_reference;
    if (!travel) {
      for (int leg = 0; leg < kLegCount; ++leg) {
        double& ref = reference[leg];
        ref = std::max(ref, score([&](int k) { return value(k, leg); }));
        if (signal == "accumulated_travel") ref = std::max(ref, time_reference);
        if (signal == "travel_since_reversal" && has_direction) {
          for (double s0 : {0.3, 1.0, 3.0, 10.0, 30.0}) {
            ref = std::max(ref, score([&](int k) {
              return s.history.direction[k][leg] * saturating(s.history.travel_since_reversal_mm[k][leg], s0);
            }));
          }
        }
      }
    }
    const double common_reference = travel ? common_direction_reference : reference.sum();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const SortedSignal& g : sorted) {
      lo = std::min(lo, g.lo);
      hi = std::max(hi, g.hi);
    }
    LocalBasisCandidate best_leg_any, best_common_any;
    double best_leg_any_excess = 0.0, best_common_any_excess = 0.0;
    for (Shape shape : {Shape::step, Shape::ramp, Shape::bump, Shape::saturating}) {
      if (travel && shape == Shape::saturating) continue;  // the travel has no natural zero
      // (the accumulated travel's saturating response is the usage response, below)
      if (signal == "accumulated_travel" && shape == Shape::saturating) continue;
      LocalBasisCandidate best_leg, best_common;
      double best_leg_excess = 0.0;
      for (const auto& [c, w] : scan_grid(shape, lo, hi)) {
        double sum = 0.0;
        for (int leg = 0; leg < kLegCount; ++leg) {
          const double t = sorted_statistic(sorted[leg], shape, c, w, variance);
          sum += t;
          if (t - reference[leg] > best_leg_excess) {
            best_leg_excess = t - reference[leg];
            best_leg = {signal, shape_name(shape), leg, c, w, t};
          }
        }
        if (sum > best_common.score) best_common = {signal, shape_name(shape), -1, c, w, sum};
      }
      const double common_excess = best_common.score - common_reference;
      if (travel) {
        if (best_leg_excess > kGate) out.push_back(best_leg);
        if (common_excess > kCommonGate) out.push_back(best_common);
        continue;
      }
      if (best_leg_excess > best_leg_any_excess) {
        best_leg_any_excess = best_leg_excess;
        best_leg_any = best_leg;
      }
      if (common_excess > best_common_any_excess) {
        best_common_any_excess = common_excess;
        best_common_any = best_common;
      }
    }
    if (best_leg_any_excess > kGate) out.push_back(best_leg_any);
    if (best_common_any_excess > kCommonGate) out.push_back(best_common_any);
  }

  // Along each recording-wide signal (the mean travel, load_N, temp_C and its lags, each pose
  // coordinate): its best shape, where it beats the signal's global forms (linear and quadratic,
  // the polynomials the dictionary's load, temperature and pose terms have) by the gate; of these
  // the kScalarCandidates strongest pass. One statistic serves every target (one leg, all legs,
  // the platform's orientation, the instrument's frame): the fit at each tells them apart.
  {
    // (excess, the signal's best shape, its other shapes that pass the gate on their own)
    struct ScalarReading {
      double excess = 0.0;
      LocalBasisCandidate best;
      std::vector<LocalBasisCandidate> others;
    };
    std::vector<ScalarReading> scalar;
    std::vector<double> lags = {0.0};
    if (span > 0.0 && in_time) {
      for (double f : {0.06, 0.25}) lags.push_back(f * span);
    }
    for (const char* signal_name : kScalarSignals) {
      const std::string signal = signal_name;
      for (double lag : lags) {
        if (lag > 0.0 && signal != "temp_C") continue;
        const std::vector<double>& x = scalar_series(s, signal, lag);
        if (static_cast<int>(x.size()) != n) continue;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo, mean = 0.0;
        for (int k : index) {
          lo = std::min(lo, x[k]);
          hi = std::max(hi, x[k]);
          mean += x[k];
        }
        mean /= static_cast<double>(index.size());
        if (!(hi - lo > 1e-9)) continue;
        // Besides its own polynomials: the strongest leg's direction of travel (on random stops
        // the pose follows the legs' positions, so a dead band scores along it) and, for the
        // temperature (which follows time), time's global forms.
        double reference = std::max(score([&](int k) { return x[k]; }),
                                    score([&](int k) { return (x[k] - mean) * (x[k] - mean); }));
        reference = std::max(reference, direction_reference.maxCoeff());
        if (signal == "temp_C") reference = std::max(reference, time_reference);
        const SortedSignal sorted = sorted_signal([&x](int k) { return x[k]; }, residual_mm, index);
        std::vector<LocalBasisCandidate> by_shape;
        for (Shape shape : {Shape::step, Shape::ramp, Shape::bump, Shape::saturating}) {
          if (shape == Shape::saturating && signal != "load_N") continue;  // the one with a natural zero
          LocalBasisCandidate best;
          for (const auto& [c, w] : scan_grid(shape, lo, hi)) {
            const double t = sorted_statistic(sorted, shape, c, w, variance);
            if (t > best.score) best = {signal, shape_name(shape), -1, c, w, t};
          }
          best.lag_s = lag;
          if (!(best.score - reference > kGate)) continue;
          refine_candidate(best, scan_centre_spacing(best.width / (hi - lo), hi - lo),
                           (shape == Shape::bump ? kMaxBumpWidth : kMaxWidth) * (hi - lo), pose_coordinate(signal) >= 0,
                           [&](double centre, double w) { return sorted_statistic(sorted, shape, centre, w, variance); });
          by_shape.push_back(best);
        }
        if (by_shape.empty()) continue;
        std::sort(by_shape.begin(), by_shape.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
        scalar.push_back({by_shape.front().score - reference, by_shape.front(),
                          std::vector<LocalBasisCandidate>(by_shape.begin() + 1, by_shape.end())});
      }
    }
    std::sort(scalar.begin(), scalar.end(), [](const auto& a, const auto& b) { return a.excess > b.excess; });
    for (size_t j = 0; j < scalar.size() && j < static_cast<size_t>(kScalarCandidates); ++j) out.push_back(scalar[j].best);
    // The strongest signal's other shapes too, each that passes the gate on its own: the filter
    // runs on the geometry-calibrated residual, which has already taken the part of a step that is
    // linear in its signal, so that a bump can score above the step that made it (a sign of the
    // platform's rx read as a bump beside zero); the fit, with the geometry free, tells them apart.
    if (!scalar.empty()) {
      for (const LocalBasisCandidate& c : scalar.front().others) out.push_back(c);
    }
  }

  // In time (else in stop order): a bump at the measurement.
  if (span > 0.0) {
    constexpr int kCentres = 40;
    const SortedSignal sorted = sorted_signal([&x_time](int k) { return x_time[k]; }, residual_mm, index);
    LocalBasisCandidate best;
    for (double fraction : {0.02, 0.05, 0.12, kMaxTimeBumpWidth}) {
      const double w = fraction * span;
      for (int j = 0; j < kCentres; ++j) {
        const double c = t0 + span * (0.05 + 0.9 * j / (kCentres - 1));
        const double t = sorted_statistic(sorted, Shape::bump, c, w, variance);
        if (t > best.score) best = {"time", "bump", -1, c, w, t};
      }
    }
    refine_candidate(best, 0.9 * span / (kCentres - 1), kMaxTimeBumpWidth * span, true,
                     [&](double centre, double w) { return sorted_statistic(sorted, Shape::bump, centre, w, variance); });
    if (best.score - time_reference > kGate) out.push_back(best);
  }

  // Usage: a first-order response to the accumulated travel, per leg and for all legs (the mean).
  // Its global forms: linear in the accumulated travel (s0 → ∞; level); the plain direction of
  // travel (s0 → 0; direction). (Not the time responses: a leg's own usage and a time response
  // look alike to this filter, and only the fit at the leg tells them apart.)
  {
    const std::vector<double>& A = accumulated_flat(s);
    for (Shape shape : {Shape::level, Shape::direction}) {
      if (shape == Shape::direction && !has_direction) continue;
      LocalBasisCandidate best_leg, best_common;
      double best_leg_excess = 0.0, best_common_excess = 0.0;
      for (int leg = -1; leg < kLegCount; ++leg) {
        const int column = leg < 0 ? kLegCount : leg;
        auto used = [&](int k) { return A[k * (kLegCount + 1) + column]; };
        const double a_end = used(n - 1);
        if (!(a_end > 0.0)) continue;
        const int first = leg < 0 ? 0 : leg, last = leg < 0 ? kLegCount : leg + 1;
        double reference = 0.0;
        if (shape == Shape::level) {
          reference = score([&](int k) { return used(k); });
        } else {
          reference = leg < 0 ? common_direction_reference : direction_reference[leg];
        }
        for (double fraction : kScanConstants) {
          const double s0 = fraction * a_end;
          double sum = 0.0;
          // All legs: the same response on every leg, summed over the legs' statistics (as above).
          for (int l = first; l < last; ++l) {
            sum += score([&](int k) {
              const double r = saturating(used(k), s0);
              return shape == Shape::level ? r : s.history.direction[k][l] * r;
            });
          }
          const double excess = sum - reference;
          double& best_excess = leg < 0 ? best_common_excess : best_leg_excess;
          if (excess > best_excess) {
            best_excess = excess;
            (leg < 0 ? best_common : best_leg) = {"usage", shape_name(shape), leg, s0, 0.0, sum};
          }
        }
      }
      if (best_leg_excess > kGate) out.push_back(best_leg);
      if (best_common_excess > kCommonGate) out.push_back(best_common);
    }
  }
  return out;
}

namespace {

// One local or usage term: its texts, basis and scanned constant.
struct LocalForm {
  std::string name;
  ModelSite site = ModelSite::leg;
  std::vector<std::string> coefficients;
  std::string signal_name, family, physics, formula, evidence, rival;
  std::function<void(const EffectSignals&, int, int, double*)> joint;  // joint sites
  std::function<void(const EffectSignals&, int, double*)> pose;        // the measurement: 6 × k
  std::function<double(const EffectSignals&, int, int)> signal;
  std::string constant_name;
  double constant = 0.0, constant_std = 0.0;
  int constants = 0;
  std::vector<double> grid;
  std::function<LocalForm(double)> make;
  // The width of a local basis: a second constant (PhysicsEffect::second_constant_name).
  std::string second_name;
  double second = 0.0, second_std = 0.0;
  std::vector<double> second_grid;
  std::function<LocalForm(double, double)> make_second;  // at another width (value, 1σ)
};

class LocalTerm final : public PhysicsEffect {
 public:
  explicit LocalTerm(LocalForm form) : f_(std::move(form)) {}
  const char* name() const override { return f_.name.c_str(); }
  bool library() const override { return false; }
  ModelSite site() const override { return f_.site; }
  int parameters_per_leg() const override { return static_cast<int>(f_.coefficients.size()); }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override {
    if (f_.joint) f_.joint(s, stop, leg, b);
    else for (size_t k = 0; k < f_.coefficients.size(); ++k) b[k] = 0.0;
  }
  void pose_basis(const EffectSignals& s, int stop, const ParameterJacobian&, double* a) const override {
    for (size_t k = 0; k < 6 * f_.coefficients.size(); ++k) a[k] = 0.0;
    if (f_.pose) f_.pose(s, stop, a);
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return f_.coefficients; }
  std::string signal_name(const EffectSignals&) const override { return f_.signal_name; }
  double signal(const EffectSignals& s, int stop, int leg) const override { return f_.signal(s, stop, leg); }
  std::string signal_family(const EffectSignals&) const override { return f_.family; }
  std::string physics(const EffectSignals&) const override { return f_.physics; }
  std::string evidence_phrase(const EffectSignals&, int leg) const override {
    return (leg >= 0 ? "leg " + std::to_string(leg + 1) + "'s joint residual " : std::string("the residual ")) + f_.evidence;
  }
  std::string formula(const EffectSignals&) const override { return f_.formula; }
  std::string constant_name() const override { return f_.constant_name; }
  double constant() const override { return f_.constant; }
  double constant_uncertainty() const override { return f_.constant_std; }
  bool constant_discrete() const override { return !f_.grid.empty(); }
  int constant_count() const override { return f_.constants; }
  std::vector<double> constant_grid(const EffectSignals&) const override { return f_.make ? f_.grid : std::vector<double>{}; }
  std::string rival_group() const override { return f_.rival; }
  std::shared_ptr<const PhysicsEffect> with_constant(double value, double uncertainty) const override {
    if (!f_.make) return nullptr;
    LocalForm g = f_.make(value);
    g.constant = value;
    g.constant_std = uncertainty;
    return std::make_shared<LocalTerm>(std::move(g));
  }
  std::string second_constant_name() const override { return f_.second_name; }
  double second_constant() const override { return f_.second; }
  double second_constant_uncertainty() const override { return f_.second_std; }
  std::vector<double> second_constant_grid(const EffectSignals&) const override { return f_.second_grid; }
  std::shared_ptr<const PhysicsEffect> with_second_constant(double value, double uncertainty) const override {
    if (!f_.make_second) return nullptr;
    LocalForm g = f_.make_second(value, uncertainty);
    g.constant_std = f_.constant_std;
    return std::make_shared<LocalTerm>(std::move(g));
  }

 private:
  LocalForm f_;
};

std::vector<double> centre_grid(double centre, double step) {
  std::vector<double> grid;
  for (int j = -kCentreSteps; j <= kCentreSteps; ++j) grid.push_back(centre + j * step);
  return grid;
}

// A step or ramp along the travel, on one leg (common false) or alike on every leg, at centre c
// (mm of q) with the pre-scan's width w; the centre is the scanned constant.
// The widths a local basis scans: the pre-scan's × 0.5 .. 2, none above kMaxWidth of the
// signal's range (broader, a step is a global S-curve, the travel polynomials' and time
// responses' part). Along a signal other than time in quarter octaves (steps of 19 %, about two
// standard deviations of a bump's width on a few hundred stops); in time in steps of about 25 %
// (the time bump's grid of round 5).
std::vector<double> width_grid(double w, double range, bool in_time = false, bool bump = false) {
  std::vector<double> grid;
  const double widest = (bump && !in_time ? kMaxBumpWidth : kMaxWidth) * range * (1.0 + 1e-9);
  const std::vector<double> factors = in_time ? std::vector<double>{0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0}
                                              : std::vector<double>{0.5, 0.595, 0.707, 0.841, 1.0, 1.189, 1.414, 1.682, 2.0};
  for (double f : factors) {
    if (f * w <= widest) grid.push_back(f * w);
  }
  return grid;
}

// The width-related parts of a local form: its second constant, grid and remake at a width.
void set_width(LocalForm& f, double w, double w_std, const std::vector<double>& widths, const std::string& name) {
  f.second_name = name;
  f.second = w;
  f.second_std = w_std;
  f.second_grid = widths;
}

// The texts of a shape: its formula of x about c with width w, and what it means.
std::string shape_formula(Shape shape, const std::string& x, const std::string& c, const std::string& w) {
  switch (shape) {
    case Shape::step: return "tanh((" + x + " - " + c + ")/" + w + ")";
    case Shape::ramp: return w + "*ln(1 + exp((" + x + " - " + c + ")/" + w + "))";
    case Shape::bump: return "exp(-((" + x + " - " + c + ")/" + w + ")^2)";
    default: return "(1 - exp(-" + x + "/" + c + "))";
  }
}

std::string shape_coefficient(Shape shape, const std::string& unit_per_signal) {
  switch (shape) {
    case Shape::step: return "half_step_mm";
    case Shape::ramp: return "slope_mm_per_" + unit_per_signal;
    case Shape::bump: return "bump_mm";
    default: return "saturated_mm";
  }
}

std::string shape_evidence(Shape shape, const std::string& along) {
  switch (shape) {
    case Shape::step: return "steps across one region of " + along;
    case Shape::ramp: return "bends at one point of " + along;
    case Shape::bump: return "rises and falls again over one region of " + along;
    default: return "saturates along " + along;
  }
}

// A step, ramp or bump (or, where the signal starts at a natural zero, a saturating response)
// along a per-leg signal (the travel, the travel since reversal, the accumulated travel), on one
// leg (common false) or alike on every leg, at centre c (mm) with width w; the centre (a
// saturating response's constant) is the scanned constant, the width the second.
LocalForm leg_signal_local(const std::string& signal, Shape shape, bool common, double c, double w, double w_std,
                           const std::vector<double>& centres, const std::vector<double>& widths) {
  LocalForm f;
  const bool travel = signal == "travel", since = signal == "travel_since_reversal";
  const bool sat = shape == Shape::saturating;
  const std::string stem = travel ? "travel" : since ? "reversal_travel" : "usage";
  f.name = std::string(common ? "common_" : "") + stem + "_" + shape_name(shape) + (sat ? "" : "_local");
  if (travel && shape == Shape::ramp) f.name = std::string(common ? "common_" : "") + "travel_ramp_local";
  f.site = common ? ModelSite::all_legs : ModelSite::leg;
  f.coefficients = {travel && shape == Shape::ramp ? "lead_change_mm_per_mm" : shape_coefficient(shape, "mm")};
  const std::string x = travel ? "q_i" : since ? "s_i" : "A_i";
  f.signal_name = travel ? "q_mm" : since ? "travel_since_reversal_mm" : "accumulated_travel_mm";
  f.family = since ? "reversal_travel" : "joint";
  const std::string cw = format_number("%.4g", c) + " mm";
  f.formula = "dq_i = c" + std::string(common ? "" : "_i") + " * " + shape_formula(shape, x, cw, "w") +
              (sat ? "" : ", w = " + format_number("%.3g", w) + " mm") + (common ? " for every leg i" : "") +
              (since ? ", s_i the travel since the leg's last reversal" : "") +
              (signal == "accumulated_travel" ? ", A_i the leg's accumulated travel (sum of |moves|)" : "") +
              (sat ? " (constant scanned)" : " (centre and width scanned)");
  const std::string who = common ? "Every screw's" : "The screw's";
  if (travel) {
    f.physics = who + std::string(shape == Shape::ramp ? " lead changes over part of its length (a section reground or "
                                                         "worn): the travel error bends there and grows in proportion "
                                                         "beyond it"
                                  : shape == Shape::bump ? " travel error rises and falls again over one short part of "
                                                           "its length (a damaged or worn zone, a local lead error "
                                                           "copied from a grinder's master screw)"
                                                         : " travel error steps over a short part of its length (a "
                                                           "reground or worn section, a joint between two screw "
                                                           "lengths): an offset that changes across one region of "
                                                           "the travel") +
                ", not a smooth function of the whole stroke.";
  } else if (since) {
    f.physics = who + std::string(" travel error depends on how far the carriage has run since it last turned round "
                                  "(a preload, a belt or a coupling that winds up after each reversal), with a shape "
                                  "along that travel no polynomial of the stroke gives.");
  } else {
    f.physics = who + std::string(" travel error changes with its use, not with time: at one stage of its accumulated "
                                  "travel (a nut wearing in, a lubricant spreading, a preload settling).");
  }
  f.evidence = shape_evidence(shape, travel ? "its travel" : since ? "its travel since reversal" : "its accumulated travel");
  f.joint = [signal, shape, c, w](const EffectSignals& s, int stop, int leg, double* b) {
    b[0] = local_shape(shape, leg_signal_value(s, signal, stop, leg), c, w);
  };
  f.signal = [signal](const EffectSignals& s, int stop, int leg) { return leg_signal_value(s, signal, stop, leg); };
  f.constant_name = sat ? "constant_mm" : "centre_mm";
  f.constant = c;
  f.constants = sat ? 1 : 2;  // the centre and the width
  f.grid = centres;
  f.make = [signal, shape, common, w, w_std, centres, widths](double v) {
    return leg_signal_local(signal, shape, common, v, w, w_std, centres, widths);
  };
  if (!sat) {
    set_width(f, w, w_std, widths, "width_mm");
    f.make_second = [signal, shape, common, c, centres, widths](double v, double sd) {
      return leg_signal_local(signal, shape, common, c, v, sd, centres, widths);
    };
  }
  return f;
}

// Where a recording-wide signal's shape acts: one leg's joint, every leg's joint alike, the
// platform's orientation (rx, ry, rz), the instrument's frame (x, y, z; the platform's and the
// instrument's position offsets are the same columns of the model).
enum class Target { leg, all_legs, platform, measurement };

std::string scalar_unit(const std::string& signal) {
  if (signal == "time") return "s";
  if (signal == "load_N") return "N";
  if (signal == "temp_C") return "C";
  if (signal == "pose_rx" || signal == "pose_ry" || signal == "pose_rz") return "rad";
  return "mm";
}

std::string scalar_text(const std::string& signal, double lag_s) {
  if (signal == "mean_travel") return "q_mean";
  if (signal == "time") return "t";
  if (signal == "temp_C") return lag_s > 0.0 ? "lag(temp_C, " + format_number("%.4g", lag_s) + " s)" : "temp_C";
  if (signal == "load_N") return "load_N";
  return signal.substr(5);  // the pose coordinate: x .. rz
}

// A step, ramp, bump or saturating response along a recording-wide signal at one target; the
// centre (a saturating response's constant) and the width scanned as along a leg's signal.
LocalForm scalar_local(const std::string& signal, double lag_s, Shape shape, Target target, double c, double w,
                       double w_std, const std::vector<double>& centres, const std::vector<double>& widths) {
  LocalForm f;
  const bool sat = shape == Shape::saturating;
  const std::string unit = scalar_unit(signal), x = scalar_text(signal, lag_s);
  const std::string stem = signal == "temp_C" ? "temperature" : signal == "load_N" ? "load" : signal;
  const char* prefix = target == Target::leg        ? "leg_"
                       : target == Target::all_legs ? "common_"
                       : target == Target::platform ? "platform_rotation_"
                                                    : "instrument_";
  f.name = prefix + stem + "_" + shape_name(shape) + (sat ? "" : "_local");
  const std::string cw = format_number("%.4g", c) + " " + unit;
  const std::string shape_text = shape_formula(shape, x, cw, "w");
  const std::string tail = (sat ? "" : ", w = " + format_number("%.3g", w) + " " + unit) +
                           (signal == "mean_travel" ? ", q_mean the six legs' mean travel" : "") +
                           (sat ? " (constant scanned)" : " (centre and width scanned)");
  const std::string coefficient = shape_coefficient(shape, unit);
  const std::string along = "the " + (signal == "mean_travel" ? std::string("legs' mean travel")
                                      : signal == "load_N"    ? std::string("load")
                                      : signal == "temp_C"    ? std::string("temperature")
                                      : signal == "time"      ? std::string("time")
                                                              : "platform's commanded " + signal.substr(5));
  switch (target) {
    case Target::leg:
    case Target::all_legs: {
      const bool common = target == Target::all_legs;
      f.site = common ? ModelSite::all_legs : ModelSite::leg;
      f.coefficients = {coefficient};
      f.formula = "dq_i = c" + std::string(common ? "" : "_i") + " * " + shape_text + (common ? " for every leg i" : "") + tail;
      f.physics = std::string(common ? "Every drive's" : "The drive's") + " travel error follows " + along +
                  " over one part of its range only (a belt, a coupling or a preload that takes up, slips or "
                  "saturates), a shape no polynomial of it gives.";
      f.joint = [signal, lag_s, shape, c, w](const EffectSignals& s, int stop, int, double* b) {
        b[0] = local_shape(shape, scalar_series(s, signal, lag_s)[stop], c, w);
      };
      break;
    }
    case Target::platform:
      f.site = ModelSite::platform;
      for (const char* comp : {"rx", "ry", "rz"}) f.coefficients.push_back(std::string(comp) + "_" + (shape == Shape::ramp ? "rad_per_" + unit : std::string("rad")));
      f.formula = "d(rx, ry, rz)_platform = (a, b, c) * " + shape_text + tail;
      f.physics = "The platform's orientation changes with " + along +
                  " over one part of its range only (a joint that takes up or slips there), a shape no polynomial of it "
                  "gives, while the legs keep their lengths.";
      f.pose = [signal, lag_s, shape, c, w](const EffectSignals& s, int stop, double* a) {
        const double v = local_shape(shape, scalar_series(s, signal, lag_s)[stop], c, w);
        for (int comp = 0; comp < 3; ++comp) a[6 * comp + 3 + comp] = v;
      };
      break;
    case Target::measurement:
      f.site = ModelSite::measurement;
      for (const char* comp : {"x", "y", "z"}) f.coefficients.push_back(std::string(comp) + "_" + coefficient);
      f.formula = "d(x, y, z)_measured = (a, b, c) * " + shape_text + tail;
      f.physics = "The instrument's reading shifts with " + along +
                  " over one part of its range only (its stand, its frame or its compensation responding there), by "
                  "the same vector wherever the platform is.";
      f.pose = [signal, lag_s, shape, c, w](const EffectSignals& s, int stop, double* a) {
        const double v = local_shape(shape, scalar_series(s, signal, lag_s)[stop], c, w);
        for (int comp = 0; comp < 3; ++comp) a[6 * comp + comp] = v;
      };
      break;
  }
  f.signal_name = signal == "mean_travel" ? "mean_q_mm" : signal == "temp_C" ? "temp_C" : signal == "load_N" ? "load_N"
                   : signal == "time" ? "t_s" : signal.substr(5) + "_" + unit;
  f.family = signal == "mean_travel" ? "joint" : signal == "load_N" ? "load" : signal == "temp_C" ? "temperature"
             : signal == "time" ? "time" : "pose";
  f.evidence = shape_evidence(shape, along);
  f.signal = [signal, lag_s](const EffectSignals& s, int stop, int) { return scalar_series(s, signal, lag_s)[stop]; };
  f.constant_name = (sat ? "constant_" : "centre_") + unit;
  f.constant = c;
  f.constants = sat ? 1 : 2;
  f.grid = centres;
  f.make = [signal, lag_s, shape, target, w, w_std, centres, widths](double v) {
    return scalar_local(signal, lag_s, shape, target, v, w, w_std, centres, widths);
  };
  if (!sat) {
    set_width(f, w, w_std, widths, "width_" + unit);
    f.make_second = [signal, lag_s, shape, target, c, centres, widths](double v, double sd) {
      return scalar_local(signal, lag_s, shape, target, c, v, sd, centres, widths);
    };
  }
  return f;
}

// A bump in time (else in stop order) of the instrument's x, y, z zero: an event that comes and
// goes (a load set down beside the instrument, a door open for a while).
// axis: 0..2, along that axis of the instrument's frame alone (one coefficient); 3, along any
// direction (x, y, z).
LocalForm instrument_bump(bool in_time, int axis, double c, double w, double w_std, const std::vector<double>& centres,
                          const std::vector<double>& widths) {
  LocalForm f;
  const char* const axes[] = {"x", "y", "z"};
  const bool one_axis = axis >= 0 && axis < 3;
  f.name = one_axis ? std::string("instrument_") + axes[axis] + "_bump_in_time" : std::string("instrument_bump_in_time");
  f.site = ModelSite::measurement;
  f.coefficients = one_axis ? std::vector<std::string>{std::string("bump_") + axes[axis] + "_mm"}
                            : std::vector<std::string>{"bump_x_mm", "bump_y_mm", "bump_z_mm"};
  f.signal_name = in_time ? "t_s" : "stop_index";
  f.family = in_time ? "time" : "order";
  const std::string unit = in_time ? " s" : " stops";
  f.formula = std::string(one_axis ? std::string("d") + axes[axis] + "_measured = a" : "d(x, y, z)_measured = (a, b, c)") +
              " * exp(-((" + std::string(in_time ? "t" : "k") + " - " +
              format_number("%.5g", c) + unit + ")/" + format_number("%.3g", w) + unit +
              ")^2) (centre and width scanned)";
  f.physics = "The instrument's reading shifts for a while and comes back (its stand or the floor under it moved by "
              "an event that came and went: a load set down nearby, a door, a crane): a bump in time, wherever the "
              "platform is, not a drift and not a step.";
  f.evidence = one_axis ? std::string("rises and falls again once during the run, along the instrument's ") + axes[axis] +
                             " everywhere in the workspace"
                       : "rises and falls again once during the run, by the same vector everywhere in the workspace";
  f.pose = [in_time, axis, one_axis, c, w](const EffectSignals& s, int stop, double* a) {
    const double x = in_time ? s.time_s[stop] : static_cast<double>(stop);
    const double v = local_shape(Shape::bump, x, c, w);
    if (one_axis) {
      a[axis] = v;
    } else {
      for (int comp = 0; comp < 3; ++comp) a[6 * comp + comp] = v;
    }
  };
  f.signal = [in_time](const EffectSignals& s, int stop, int) { return in_time ? s.time_s[stop] : static_cast<double>(stop); };
  f.constant_name = in_time ? "centre_s" : "centre_stop";
  f.constant = c;
  f.constants = 2;
  f.grid = centres;
  set_width(f, w, w_std, widths, in_time ? "width_s" : "width_stops");
  f.make = [in_time, axis, w, w_std, centres, widths](double v) {
    return instrument_bump(in_time, axis, v, w, w_std, centres, widths);
  };
  f.make_second = [in_time, axis, c, centres, widths](double v, double sd) {
    return instrument_bump(in_time, axis, c, v, sd, centres, widths);
  };
  return f;
}

// Which of the instrument's axes a bump in time at (c, w) reads in the geometry-calibrated position
// residual (EffectSignals::geometry_residual, its training stops): the axis whose projection on the
// de-meaned bump is largest, or 3 (every axis) where the other two add more than ln(3m) each to
// the statistic (m the stops; the variance that of the residual about the bump's fit), as the
// onsets in time decide (time_onset_families.hpp); −1 without that residual.
int bump_axis_in_time(const EffectSignals& s, bool in_time, double c, double w) {
  const int n = s.stop_count();
  if (static_cast<int>(s.geometry_residual.size()) != n) return -1;
  std::vector<int> index;
  for (int k = 0; k < n; ++k) {
    if (s.geometry_residual[k].head<3>().allFinite()) index.push_back(k);
  }
  if (index.size() < 20) return -1;
  double sb = 0.0, sbb = 0.0, rr = 0.0;
  Vector3 p = Vector3::Zero(), r_sum = Vector3::Zero();
  for (int k : index) {
    const double v = local_shape(Shape::bump, in_time ? s.time_s[k] : static_cast<double>(k), c, w);
    const Vector3 r = s.geometry_residual[k].head<3>();
    sb += v;
    sbb += v * v;
    p += v * r;
    r_sum += r;
    rr += r.squaredNorm();
  }
  const double m = static_cast<double>(index.size()), mean = sb / m, bb = sbb - sb * mean;
  if (!(bb > 1e-300)) return -1;
  p -= mean * r_sum;
  const double variance = (rr - r_sum.squaredNorm() / m - p.squaredNorm() / bb) / (3.0 * m - 6.0);
  if (!(variance > 0.0)) return -1;
  Eigen::Index axis = 0;
  p.cwiseAbs().maxCoeff(&axis);
  const double alone = p[axis] * p[axis], per_constant = std::log(3.0 * m);
  return p.squaredNorm() - 2.0 * per_constant * variance * bb > alone ? 3 : static_cast<int>(axis);
}

struct TravelScale {
  JointVector mid = JointVector::Zero(), half = JointVector::Ones();
};

// A first-order response to the accumulated travel A (the leg's own, or the mean of the six
// legs for the all-legs reading), s0 the travel constant: (c0 + c1·u_i)·(1 − exp(−A/s0)) (level),
// or −c/2·direction_i·(1 − exp(−A/s0)) (direction).
LocalForm usage_response(Shape shape, bool common, double s0, const TravelScale& sc, const std::vector<double>& grid) {
  LocalForm f;
  const bool dir = shape == Shape::direction;
  f.name = std::string(common ? "common_" : "") + (dir ? "direction_times_usage" : "usage_response");
  f.site = common ? ModelSite::all_legs : ModelSite::leg;
  f.coefficients = dir ? std::vector<std::string>{"dead_band_mm"} : std::vector<std::string>{"usage_mm", "usage_P1_mm"};
  f.signal_name = "accumulated_travel_mm";
  f.family = dir ? "direction" : "joint";
  const std::string a = common ? "A" : "A_i";
  const std::string r = "(1 - exp(-" + a + "/" + format_number("%.4g", s0) + " mm))";
  f.formula = dir ? "dq_i = -c" + std::string(common ? "" : "_i") + "/2 * direction_i * " + r
                  : "dq_i = (c0 + c1*u_i) * " + r;
  f.formula += std::string(common ? " for every leg i, A the mean accumulated travel of the six legs"
                                  : ", A_i the leg's accumulated travel") +
               " (sum of |moves| since the first stop" + (dir ? ")" : "; u_i the travel normalised to -1..1)");
  f.physics = dir ? std::string(common ? "Every drive's" : "The drive's") +
                        " dead band opens (or closes) as it runs: a nut preload that falls as the nut warms with its "
                        "own friction, or wears in, over the first metres of use."
                  : std::string(common ? "Every screw" : "The screw") +
                        " changes its travel as it is used, not as time passes: a screw or nut heating with its own "
                        "friction (growing from its fixed bearing, so along the travel too) that saturates with "
                        "the accumulated travel.";
  f.evidence = dir ? "flips with the direction of travel by an amount that follows the accumulated travel"
                   : "follows the accumulated travel of the drive, saturating";
  const bool use_mean = common;
  auto used = [use_mean](const EffectSignals& s, int stop, int leg) {
    const std::vector<double>& flat = s.cache.get("local accumulated travel", [&s] {
      const std::vector<JointVector> A = accumulated_travel_mm(s);
      std::vector<double> v(A.size() * (kLegCount + 1));
      for (size_t k = 0; k < A.size(); ++k) {
        for (int i = 0; i < kLegCount; ++i) v[k * (kLegCount + 1) + i] = A[k][i];
        v[k * (kLegCount + 1) + kLegCount] = A[k].mean();
      }
      return v;
    });
    return flat[stop * (kLegCount + 1) + (use_mean ? kLegCount : leg)];
  };
  f.joint = [dir, s0, sc, used](const EffectSignals& s, int stop, int leg, double* b) {
    const double resp = saturating(used(s, stop, leg), s0);
    if (dir) {
      b[0] = -0.5 * s.history.direction[stop][leg] * resp;
    } else {
      b[0] = resp;
      b[1] = resp * (s.q_mm[stop][leg] - sc.mid[leg]) / sc.half[leg];
    }
  };
  f.signal = used;
  f.constant_name = "travel_constant_mm";
  f.constant = s0;
  f.constants = 1;
  f.grid = grid;
  f.make = [shape, common, sc, grid](double v) { return usage_response(shape, common, v, sc, grid); };
  return f;
}

// The drives short of (or past) their target by a fraction of the move into the stop, alike on
// every leg: a joint-space reading of a residual that follows the last move.
LocalForm move_into_stop() {
  LocalForm f;
  f.name = "common_move_into_stop";
  f.site = ModelSite::all_legs;
  f.coefficients = {"fraction_of_move"};
  f.signal_name = "move_mm";
  f.family = "velocity";
  f.rival = "move";
  f.formula = "dq_i(k) = c * (q_i(k) - q_i(k-1)) for every leg i (the move into the stop)";
  f.physics = "Every drive reports its position before it has settled: each joint stands short of (or past) its "
              "target by the same fraction of the move into the stop (an in-position window, a following error "
              "still decaying), in joint space, leg by leg.";
  f.evidence = "follows each leg's own move into the stop, with one fraction for every leg";
  auto move = [](const EffectSignals& s, int stop, int leg) {
    return stop == 0 ? 0.0 : s.q_mm[stop][leg] - s.q_mm[stop - 1][leg];
  };
  f.joint = [move](const EffectSignals& s, int stop, int leg, double* b) { b[0] = move(s, stop, leg); };
  f.signal = move;
  return f;
}

}  // namespace

void add_local_families(const EffectSignals& s, std::vector<std::shared_ptr<const PhysicsEffect>>& out) {
  const int n = s.stop_count();
  if (n < 2) return;
  auto add = [&out](LocalForm f) { out.push_back(std::make_shared<LocalTerm>(std::move(f))); };
  add(move_into_stop());
  if (s.candidate_local_bases.empty()) return;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  TravelScale sc, common_sc;
  for (int i = 0; i < kLegCount; ++i) {
    double l = std::numeric_limits<double>::infinity(), h = -l;
    for (const JointVector& q : s.q_mm) {
      l = std::min(l, q[i]);
      h = std::max(h, q[i]);
    }
    sc.mid[i] = 0.5 * (l + h);
    sc.half[i] = std::max(1e-6, 0.5 * (h - l));
    lo = std::min(lo, l);
    hi = std::max(hi, h);
  }
  const double q_max = std::max({1e-6, std::abs(lo), std::abs(hi)});
  common_sc.half.setConstant(q_max);
  // A rotation target only where the residual has rotations.
  bool rotation_measured = false;
  for (const Vector6& g : s.geometry_residual) rotation_measured = rotation_measured || std::isfinite(g[3]);
  auto saturating_grid = [](double s0) {
    std::vector<double> grid;
    for (double f : {0.4, 0.55, 0.75, 1.0, 1.35, 1.8, 2.5}) grid.push_back(f * s0);
    return grid;
  };
  for (const LocalBasisCandidate& c : s.candidate_local_bases) {
    const Shape shape = shape_of(c.shape);
    const bool common = c.leg < 0;
    const bool sat = shape == Shape::saturating;
    if (c.signal == "travel" || c.signal == "travel_since_reversal" || c.signal == "accumulated_travel") {
      if (!leg_signal_available(s, c.signal)) continue;
      double l = std::numeric_limits<double>::infinity(), h = -l;
      for (int k = 0; k < n; ++k) {
        for (int i = 0; i < kLegCount; ++i) {
          l = std::min(l, leg_signal_value(s, c.signal, k, i));
          h = std::max(h, leg_signal_value(s, c.signal, k, i));
        }
      }
      // The centre's steps: 1/80 of the range, finer for a narrow shape (a third of its width).
      const double step = std::min((h - l) / kTravelGridSteps, c.width / 3.0);
      add(leg_signal_local(c.signal, shape, common, c.centre, c.width, 0.0,
                           sat ? saturating_grid(c.centre) : centre_grid(c.centre, step),
                           sat ? std::vector<double>{} : width_grid(c.width, h - l, false, shape == Shape::bump)));
    } else if (c.signal == "time") {
      const bool in_time = !s.time_s.empty();
      const double span = in_time ? s.time_s.back() - s.time_s.front() : static_cast<double>(n - 1);
      const std::vector<double> centres = centre_grid(c.centre, span / kTimeGridSteps), widths = width_grid(c.width, span, true);
      add(instrument_bump(in_time, 3, c.centre, c.width, 0.0, centres, widths));
      // Along one axis of the instrument alone where the residual reads it so (one coefficient, not
      // three: a two-leg reading of the same bump must not win on the count of its coefficients).
      if (const int axis = bump_axis_in_time(s, in_time, c.centre, c.width); axis >= 0 && axis < 3) {
        add(instrument_bump(in_time, axis, c.centre, c.width, 0.0, centres, widths));
      }
      // The same event at the other targets the time acts on: one leg's joint (a patch of sun or a
      // draught on one drive), the platform's orientation. Not every leg alike: on the fixed
      // vertical axes one travel on every leg moves the platform along z only, the instrument's z
      // bump's column (DEV instrument_bump_z seed 2 was read so, its site lost).
      for (Target target : {Target::leg, Target::platform}) {
        if (target == Target::platform && !rotation_measured) continue;
        add(scalar_local("time", 0.0, Shape::bump, target, c.centre, c.width, 0.0, centres, widths));
      }
    } else if (c.signal == "usage") {
      if (shape == Shape::direction && s.history.direction.empty()) continue;
      add(usage_response(shape, common, c.centre, common ? common_sc : sc, saturating_grid(c.centre)));
    } else {
      const std::vector<double>& x = scalar_series(s, c.signal, c.lag_s);
      if (static_cast<int>(x.size()) != n) continue;
      const auto [l, h] = std::minmax_element(x.begin(), x.end());
      const double range = *h - *l;
      const std::vector<double> centres =
          sat ? saturating_grid(c.centre) : centre_grid(c.centre, std::min(range / kTravelGridSteps, c.width / 3.0));
      const std::vector<double> widths = sat ? std::vector<double>{} : width_grid(c.width, range, false, shape == Shape::bump);
      for (Target target : {Target::leg, Target::all_legs, Target::platform, Target::measurement}) {
        if (target == Target::platform && !rotation_measured) continue;
        add(scalar_local(c.signal, c.lag_s, shape, target, c.centre, c.width, 0.0, centres, widths));
      }
    }
  }
}

}  // namespace hexaglide
