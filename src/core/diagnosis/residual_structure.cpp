#include "hexaglide/diagnosis/residual_structure.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include "hexaglide/diagnosis/signal_families.hpp"
#include "hexaglide/number_text.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

using hexaglide::kPi;
constexpr double kLn10 = 2.302585092994046;

// ln Q(a, x), the regularized upper incomplete gamma function (series below a + 1, Lentz's
// continued fraction above).
double log_gamma_q(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double log_prefix = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1.0) {
    double sum = 1.0 / a, term = sum, ap = a;
    for (int n = 0; n < 500; ++n) {
      ap += 1.0;
      term *= x / ap;
      sum += term;
      if (std::abs(term) < std::abs(sum) * 1e-15) break;
    }
    const double p = std::exp(log_prefix) * sum;
    return std::log(std::max(1e-300, 1.0 - p));
  }
  double b = x + 1.0 - a, c = 1e300, d = 1.0 / b, h = d;
  for (int i = 1; i < 500; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < 1e-300) d = 1e-300;
    c = b + an / c;
    if (std::abs(c) < 1e-300) c = 1e-300;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return log_prefix + std::log(h);
}

// Score of an F statistic with (d1, d2) dof through d1·F ≈ χ²(d1) (d2 is in the hundreds).
double f_score(double ss_explained, double d1, double ss_residual, double d2) {
  if (!(ss_residual > 0.0) || d2 < 1.0) return 0.0;
  const double F = (ss_explained / d1) / (ss_residual / d2);
  return chi_square_tail_score(d1 * F, d1);
}

struct Series {
  std::string name;
  int leg = -1, component = -1;
  std::vector<double> y;
  std::vector<bool> valid;
  int count = 0;
};

// One-way ANOVA of y over groups: group[j] (0..groups−1) of stop idx[j]. A group held by a few
// stops only (the first stop's unknown direction of travel) is left out: one stop must not make a
// group of its own.
StructureTest grouped_anova(const Series& series, const std::vector<int>& idx, const std::vector<int>& group, int groups,
                            int bins) {
  StructureTest t;
  const int n = static_cast<int>(idx.size());
  if (groups < 2 || n < 3 * bins) return t;
  std::vector<int> members(groups, 0);
  for (int j = 0; j < n; ++j) ++members[group[j]];
  const int min_members = std::max(10, n / (10 * bins));
  std::vector<double> sum(groups, 0.0);
  std::vector<int> count(groups, 0);
  double total = 0.0;
  int used = 0;
  for (int j = 0; j < n; ++j) {
    if (members[group[j]] < min_members) continue;
    sum[group[j]] += series.y[idx[j]];
    ++count[group[j]];
    total += series.y[idx[j]];
    ++used;
  }
  if (used < 3 * bins) return t;
  const double mean = total / used;
  double ssb = 0.0, sst = 0.0;
  for (int g = 0; g < groups; ++g) {
    if (count[g] > 0) ssb += count[g] * std::pow(sum[g] / count[g] - mean, 2);
  }
  for (int j = 0; j < n; ++j) {
    if (members[group[j]] >= min_members) sst += std::pow(series.y[idx[j]] - mean, 2);
  }
  int used_groups = 0;
  for (int c : count) used_groups += c > 0 ? 1 : 0;
  if (used_groups < 2) return t;
  t.score = f_score(ssb, used_groups - 1, sst - ssb, used - used_groups);
  t.effect_size = sst > 0.0 ? std::sqrt(ssb / sst) : 0.0;
  return t;
}

// Group of each stop by `bins` quantile bins of s (by value when s has at most `bins` distinct
// values); −1 where s is not finite.
std::vector<int> quantile_groups(const std::vector<double>& s, int bins, int* groups) {
  std::vector<int> idx;
  for (size_t k = 0; k < s.size(); ++k) {
    if (std::isfinite(s[k])) idx.push_back(static_cast<int>(k));
  }
  std::vector<int> group(s.size(), -1);
  *groups = 0;
  const int n = static_cast<int>(idx.size());
  if (n == 0) return group;
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return s[a] < s[b]; });
  std::set<double> distinct;
  for (int k : idx) {
    distinct.insert(s[k]);
    if (static_cast<int>(distinct.size()) > bins) break;
  }
  if (static_cast<int>(distinct.size()) <= bins) {
    std::vector<double> values(distinct.begin(), distinct.end());
    for (int k : idx) group[k] = static_cast<int>(std::lower_bound(values.begin(), values.end(), s[k]) - values.begin());
    *groups = static_cast<int>(values.size());
  } else {
    for (int j = 0; j < n; ++j) group[idx[j]] = std::min(bins - 1, j * bins / n);
    *groups = bins;
  }
  return group;
}

// ANOVA of the series over precomputed groups (−1: left out).
StructureTest grouped_test(const Series& series, const std::vector<int>& group_of_stop, int groups, int bins) {
  std::vector<int> idx, group;
  for (size_t k = 0; k < group_of_stop.size(); ++k) {
    if (series.valid[k] && group_of_stop[k] >= 0) {
      idx.push_back(static_cast<int>(k));
      group.push_back(group_of_stop[k]);
    }
  }
  return grouped_anova(series, idx, group, groups, bins);
}

// The interaction of a sign with another signal's bins, beyond both main effects: cell
// c = 2·bin + (sign > 0) (−1: left out). The additive fit (sign effect + bin effect) by
// backfitting, the cell-means fit, and the F test of the cell means' improvement over the
// additive fit with (cells − bins − signs + 1) degrees of freedom (those with stops): a residual that depends on the
// sign alone or on the other signal alone is not an interaction and scores nothing here.
StructureTest interaction_test(const Series& series, const std::vector<int>& cell_of_stop, int cells, int cols = 2) {
  StructureTest t;
  const int rows = cells / cols;
  int n = 0;
  double mean = 0.0;
  for (size_t k = 0; k < cell_of_stop.size(); ++k) {
    if (series.valid[k] && cell_of_stop[k] >= 0) {
      mean += series.y[k];
      ++n;
    }
  }
  if (rows < 2 || cols < 2 || n < 3 * cells) return t;
  mean /= n;
  // Every sum the fits need, per cell, of the residual about its mean: the backfitting and the
  // sums of squares then cost O(cells) each instead of a pass over the stops.
  std::vector<double> cell_sum(cells, 0.0), cell_square(cells, 0.0);
  std::vector<int> cell_count(cells, 0);
  for (size_t k = 0; k < cell_of_stop.size(); ++k) {
    const int c = cell_of_stop[k];
    if (!series.valid[k] || c < 0) continue;
    const double d = series.y[k] - mean;
    cell_sum[c] += d;
    cell_square[c] += d * d;
    ++cell_count[c];
  }
  int used_cells = 0;
  for (int c : cell_count) used_cells += c > 0 ? 1 : 0;
  // a: the column effect (the sign), b: the row effect (the other signal's bin).
  std::vector<double> a(cols, 0.0), b(rows, 0.0);
  std::vector<int> na(cols, 0), nb(rows, 0);
  for (int c = 0; c < cells; ++c) {
    na[c % cols] += cell_count[c];
    nb[c / cols] += cell_count[c];
  }
  for (int it = 0; it < 8; ++it) {
    std::vector<double> sa(cols, 0.0), sb(rows, 0.0);
    for (int c = 0; c < cells; ++c) sa[c % cols] += cell_sum[c] - cell_count[c] * b[c / cols];
    for (int g = 0; g < cols; ++g) a[g] = na[g] ? sa[g] / na[g] : 0.0;
    for (int c = 0; c < cells; ++c) sb[c / cols] += cell_sum[c] - cell_count[c] * a[c % cols];
    for (int g = 0; g < rows; ++g) b[g] = nb[g] ? sb[g] / nb[g] : 0.0;
  }
  double ss_additive = 0.0, ss_cells = 0.0, ss_total = 0.0;
  for (int c = 0; c < cells; ++c) {
    if (cell_count[c] == 0) continue;
    const double fit = a[c % cols] + b[c / cols];
    ss_additive += cell_square[c] - 2.0 * fit * cell_sum[c] + cell_count[c] * fit * fit;
    ss_cells += std::max(0.0, cell_square[c] - cell_sum[c] * cell_sum[c] / cell_count[c]);
    ss_total += cell_square[c];
  }
  ss_additive = std::max(ss_additive, ss_cells);
  int used_rows = 0, used_cols = 0;
  for (int g = 0; g < rows; ++g) used_rows += nb[g] > 0 ? 1 : 0;
  for (int g = 0; g < cols; ++g) used_cols += na[g] > 0 ? 1 : 0;
  const int dof = used_cells - used_rows - used_cols + 1;
  if (dof < 1 || n - used_cells < 1) return t;
  t.score = f_score(std::max(0.0, ss_additive - ss_cells), dof, ss_cells, n - used_cells);
  t.effect_size = ss_total > 0.0 ? std::sqrt(std::max(0.0, ss_additive - ss_cells) / ss_total) : 0.0;
  return t;
}

// The quantile bins of s over the series' valid stops (a signal with at most `bins` distinct
// values is binned by value), as binned one-way ANOVA of y against s uses them.
std::vector<int> masked_quantile_groups(const Series& series, const std::vector<double>& s, int bins, int* groups) {
  std::vector<double> masked(s.size(), std::numeric_limits<double>::quiet_NaN());
  for (size_t k = 0; k < s.size(); ++k) {
    if (series.valid[k]) masked[k] = s[k];
  }
  return quantile_groups(masked, bins, groups);
}

// Sine–cosine regression (with intercept) of y on the phase 2π·q/period at the stops idx: F with 2 dof.
void sine_fit(const std::vector<double>& q, const std::vector<double>& y, const std::vector<int>& idx,
              double period, double* score, double* effect) {
  // The normal equations' sums, each accumulated in stop order.
  double s1 = 0.0, c1 = 0.0, s2 = 0.0, sc = 0.0, c2 = 0.0, ys = 0.0, yc = 0.0, yy = 0.0, ysum = 0.0;
  const size_t n = idx.size();
  for (size_t j = 0; j < n; ++j) {
    const double a = 2.0 * kPi * q[idx[j]] / period;
    const double sn = std::sin(a), cs = std::cos(a), v = y[idx[j]];
    ysum += v;
    ys += sn * v;
    yc += cs * v;
    s1 += sn;
    c1 += cs;
    s2 += sn * sn;
    sc += sn * cs;
    c2 += cs * cs;
    yy += v * v;
  }
  Eigen::Matrix3d M;
  M << static_cast<double>(n), s1, c1, s1, s2, sc, c1, sc, c2;
  const Eigen::Vector3d vec(ysum, ys, yc);
  const Eigen::Vector3d beta = M.ldlt().solve(vec);
  const double sst = yy - ysum * ysum / n;
  const double ssr = std::max(0.0, beta.dot(vec) - ysum * ysum / n);
  *score = f_score(ssr, 2.0, std::max(1e-300, sst - ssr), static_cast<double>(n) - 3.0);
  *effect = sst > 0.0 ? std::sqrt(std::min(1.0, ssr / sst)) : 0.0;
}

std::vector<double> lowpass(const std::vector<double>& x, const std::vector<double>& time_s, double tau_s) {
  std::vector<double> out(x.size());
  if (x.empty()) return out;
  out[0] = x[0];
  for (size_t k = 1; k < x.size(); ++k) {
    const double dt = time_s.size() == x.size() ? std::max(0.0, time_s[k] - time_s[k - 1]) : 1.0;
    const double a = 1.0 - std::exp(-dt / tau_s);
    out[k] = out[k - 1] + a * (x[k] - out[k - 1]);
  }
  return out;
}

// k-nearest-neighbour regression judged on held-out stops. The valid stops are split by their
// rank (even: the reference half A, odd: the judged half B); each stop of B is predicted by the
// mean of its kKnn nearest stops of A in one or two standardised signals; the test is the
// regression of y_B on that prediction (one predictor, with intercept). Under "the residual does
// not depend on the signals" y_B is independent of a prediction made from A alone, so the F test
// is exact whatever the neighbours are; the signals of a pair are chosen on A alone (leave-one-out
// within A), so that choice does not bias the test on B either.
constexpr int kKnn = 10;
// A pair is also judged on its closest neighbours (knn_2d lists them nearest first), at each of
// kKnnClose: structure that changes within the span of ten neighbours (a waviness in x and y of a
// few mm on random stops) averages out over ten and shows over three or one.
constexpr std::array<int, 2> kKnnClose{3, 1};

struct KnnSplit {
  std::vector<int> a, b;  // stop indices
};

KnnSplit knn_split(const std::vector<bool>& valid) {
  KnnSplit split;
  int rank = 0;
  for (size_t k = 0; k < valid.size(); ++k) {
    if (!valid[k]) continue;
    (rank++ % 2 == 0 ? split.a : split.b).push_back(static_cast<int>(k));
  }
  return split;
}

// For each query stop, its kKnn nearest reference stops in one signal x (by a sorted order of the
// references; `exclude_self`: a query that is itself a reference skips itself).
std::vector<std::array<int, kKnn>> knn_1d(const std::vector<double>& x, const std::vector<int>& reference,
                                          const std::vector<int>& query, bool exclude_self) {
  std::vector<int> sorted = reference;
  std::sort(sorted.begin(), sorted.end(), [&](int p, int q) { return x[p] < x[q]; });
  std::vector<double> xs(sorted.size());
  for (size_t j = 0; j < sorted.size(); ++j) xs[j] = x[sorted[j]];
  std::vector<std::array<int, kKnn>> out(query.size());
  const int m = static_cast<int>(sorted.size());
  for (size_t qi = 0; qi < query.size(); ++qi) {
    const int stop = query[qi];
    const double v = x[stop];
    int hi = static_cast<int>(std::lower_bound(xs.begin(), xs.end(), v) - xs.begin()), lo = hi - 1;
    int got = 0;
    while (got < kKnn && (lo >= 0 || hi < m)) {
      const bool take_lo = hi >= m || (lo >= 0 && v - xs[lo] <= xs[hi] - v);
      const int j = take_lo ? lo-- : hi++;
      if (exclude_self && sorted[j] == stop) continue;
      out[qi][got++] = sorted[j];
    }
    for (; got < kKnn; ++got) out[qi][got] = out[qi][0];
  }
  return out;
}

// As knn_1d in two signals (Euclidean in the standardised pair), by a sweep along the first.
std::vector<std::array<int, kKnn>> knn_2d(const std::vector<double>& x, const std::vector<double>& y,
                                          const std::vector<int>& reference, const std::vector<int>& query,
                                          bool exclude_self = false) {
  std::vector<int> sorted = reference;
  std::sort(sorted.begin(), sorted.end(), [&](int p, int q) { return x[p] < x[q]; });
  std::vector<double> xs(sorted.size());
  for (size_t j = 0; j < sorted.size(); ++j) xs[j] = x[sorted[j]];
  const int m = static_cast<int>(sorted.size());
  std::vector<std::array<int, kKnn>> out(query.size());
  std::vector<std::pair<double, int>> heap;
  for (size_t qi = 0; qi < query.size(); ++qi) {
    const int stop = query[qi];
    const double vx = x[stop], vy = y[stop];
    heap.clear();
    const int start = static_cast<int>(std::lower_bound(xs.begin(), xs.end(), vx) - xs.begin());
    auto consider = [&](int j) {
      if (exclude_self && sorted[j] == stop) return;
      const double dx = xs[j] - vx, dy = y[sorted[j]] - vy, d = dx * dx + dy * dy;
      if (static_cast<int>(heap.size()) < kKnn) {
        heap.emplace_back(d, sorted[j]);
        std::push_heap(heap.begin(), heap.end());
      } else if (d < heap.front().first) {
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = {d, sorted[j]};
        std::push_heap(heap.begin(), heap.end());
      }
    };
    auto full_and_beyond = [&](double dx) {
      return static_cast<int>(heap.size()) == kKnn && dx * dx >= heap.front().first;
    };
    for (int j = start; j < m && !full_and_beyond(xs[j] - vx); ++j) consider(j);
    for (int j = start - 1; j >= 0 && !full_and_beyond(vx - xs[j]); --j) consider(j);
    std::sort_heap(heap.begin(), heap.end());  // nearest first: the first kKnnClose are the closest
    for (int g = 0; g < kKnn; ++g) out[qi][g] = heap[std::min<size_t>(g, heap.size() - 1)].second;
  }
  return out;
}

// The F test of y on the neighbours' mean at the query stops: score and |r|.
StructureTest knn_score(const std::vector<double>& y, const std::vector<int>& query,
                        const std::vector<std::array<int, kKnn>>& nn, int neighbours = kKnn) {
  StructureTest t;
  const size_t m = query.size();
  if (m < 20) return t;
  double sy = 0.0, sp = 0.0;
  std::vector<double> pred(m);
  for (size_t j = 0; j < m; ++j) {
    double v = 0.0;
    for (int g = 0; g < neighbours; ++g) v += y[nn[j][g]];
    pred[j] = v / neighbours;
    sy += y[query[j]];
    sp += pred[j];
  }
  const double my = sy / m, mp = sp / m;
  double syy = 0.0, spp = 0.0, syp = 0.0;
  for (size_t j = 0; j < m; ++j) {
    const double dy = y[query[j]] - my, dp = pred[j] - mp;
    syy += dy * dy;
    spp += dp * dp;
    syp += dy * dp;
  }
  if (!(syy > 0.0) || !(spp > 0.0)) return t;
  const double r = syp / std::sqrt(syy * spp);
  // One-sided: a prediction that anti-correlates with y is no structure.
  if (r <= 0.0) return t;
  const double ss_explained = r * r * syy;
  // (The two-sided p-value: conservative for this one-sided test.)
  t.score = f_score(ss_explained, 1.0, std::max(1e-300, syy - ss_explained), static_cast<double>(m) - 2.0);
  t.effect_size = r;
  return t;
}

// Leave-one-out r of y within the reference half, predicted from its kKnn nearest others.
double knn_loo_r(const std::vector<double>& y, const std::vector<int>& reference,
                 const std::vector<std::array<int, kKnn>>& nn, int neighbours = kKnn) {
  const StructureTest t = knn_score(y, reference, nn, neighbours);
  return t.effect_size;
}

}  // namespace

double chi_square_tail_score(double x, double dof) {
  if (!(x > 0.0)) return 0.0;
  return -log_gamma_q(0.5 * dof, 0.5 * x) / kLn10;
}

std::string covariate_family(const std::string& name) {
  std::string lower = name;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("temp") != std::string::npos) return "temperature";
  if (lower.find("load") != std::string::npos || lower.find("force") != std::string::npos) return "load";
  return "covariate";
}

namespace {

// The sums of the sine–cosine regression at one frequency for K series at once: the design's
// (Σ sin, Σ cos, Σ sin², Σ sin·cos, Σ cos²; computed when `design`) and each series' (Σ y·sin,
// Σ y·cos), each accumulated in stop order as sine_fit does, so that the values are the same
// to the bit as one series' scan.
struct DesignSums {
  double s = 0.0, c = 0.0, ss = 0.0, sc = 0.0, cc = 0.0;
};
template <int K>
void accumulate_sine_sums(size_t m, const double* sn, const double* cs, const double* const* y, bool design,
                          DesignSums* d, double* ys, double* yc) {
  double as[K], ac[K];
  for (int k = 0; k < K; ++k) as[k] = ac[k] = 0.0;
  if (design) {
    double s1 = 0.0, c1 = 0.0, s2 = 0.0, sc = 0.0, c2 = 0.0;
    for (size_t j = 0; j < m; ++j) {
      const double s = sn[j], c = cs[j];
      s1 += s;
      c1 += c;
      s2 += s * s;
      sc += s * c;
      c2 += c * c;
      for (int k = 0; k < K; ++k) {
        as[k] += s * y[k][j];
        ac[k] += c * y[k][j];
      }
    }
    *d = {s1, c1, s2, sc, c2};
  } else {
    for (size_t j = 0; j < m; ++j) {
      for (int k = 0; k < K; ++k) {
        as[k] += sn[j] * y[k][j];
        ac[k] += cs[j] * y[k][j];
      }
    }
  }
  for (int k = 0; k < K; ++k) {
    ys[k] = as[k];
    yc[k] = ac[k];
  }
}

// Score and effect of the sine–cosine regression from its sums (sine_fit's algebra).
void sine_fit_from_sums(size_t n, const DesignSums& d, double ysum, double ys, double yc, double yy, double* score,
                        double* effect) {
  Eigen::Matrix3d M;
  M << static_cast<double>(n), d.s, d.c, d.s, d.ss, d.sc, d.c, d.sc, d.cc;
  const Eigen::Vector3d vec(ysum, ys, yc);
  const Eigen::Vector3d beta = M.ldlt().solve(vec);
  const double sst = yy - ysum * ysum / n;
  const double ssr = std::max(0.0, beta.dot(vec) - ysum * ysum / n);
  *score = f_score(ssr, 2.0, std::max(1e-300, sst - ssr), static_cast<double>(n) - 3.0);
  *effect = sst > 0.0 ? std::sqrt(std::min(1.0, ssr / sst)) : 0.0;
}

}  // namespace

std::vector<PeriodPeak> strongest_periods(const std::vector<double>& q, const std::vector<const std::vector<double>*>& ys,
                                          const std::vector<bool>& valid, double min_period_mm, double max_period_mm) {
  const size_t series = ys.size();
  std::vector<PeriodPeak> peaks(series);
  std::vector<int> idx;
  double lo = 1e300, hi = -1e300;
  for (size_t k = 0; k < q.size(); ++k) {
    if (!valid[k]) continue;
    idx.push_back(static_cast<int>(k));
    lo = std::min(lo, q[k]);
    hi = std::max(hi, q[k]);
  }
  if (series == 0 || idx.size() < 10 || !(hi > lo)) return peaks;
  const double span = hi - lo;
  const double df = 1.0 / (4.0 * span);
  const double f_lo = 1.0 / max_period_mm, f_hi = 1.0 / min_period_mm;
  const size_t m = idx.size();
  // Each series' values at the valid stops, contiguous, and their sums (the same at every frequency).
  std::vector<std::vector<double>> y(series, std::vector<double>(m));
  std::vector<double> ysum(series, 0.0), yy(series, 0.0);
  std::vector<const double*> y_ptr(series);
  for (size_t s = 0; s < series; ++s) {
    for (size_t j = 0; j < m; ++j) {
      const double v = (*ys[s])[idx[j]];
      y[s][j] = v;
      yy[s] += v * v;
      ysum[s] += v;
    }
    y_ptr[s] = y[s].data();
  }
  std::vector<double> best_f(series, 0.0), best(series, -1.0), best_effect(series, 0.0), sum_s(series), sum_c(series);
  // The phases at successive frequencies by rotation (one complex product per stop and step,
  // recomputed exactly every 64 steps); one pass over the stops per frequency serves every series.
  std::vector<double> sn(m), cs(m), step_sin(m), step_cos(m);
  int step = 0, scanned = 0;
  for (double f = f_lo; f <= f_hi; f += df, ++step) {
    if (step % 64 == 0) {
      for (size_t j = 0; j < m; ++j) {
        const double a = 2.0 * kPi * f * q[idx[j]];
        sn[j] = std::sin(a);
        cs[j] = std::cos(a);
        if (step == 0) {
          const double d = 2.0 * kPi * df * q[idx[j]];
          step_sin[j] = std::sin(d);
          step_cos[j] = std::cos(d);
        }
      }
    }
    DesignSums design;
    for (size_t first = 0; first < series; first += 4) {
      const size_t count = std::min<size_t>(4, series - first);
      const bool with_design = first == 0;
      switch (count) {
        case 1: accumulate_sine_sums<1>(m, sn.data(), cs.data(), &y_ptr[first], with_design, &design, &sum_s[first], &sum_c[first]); break;
        case 2: accumulate_sine_sums<2>(m, sn.data(), cs.data(), &y_ptr[first], with_design, &design, &sum_s[first], &sum_c[first]); break;
        case 3: accumulate_sine_sums<3>(m, sn.data(), cs.data(), &y_ptr[first], with_design, &design, &sum_s[first], &sum_c[first]); break;
        default: accumulate_sine_sums<4>(m, sn.data(), cs.data(), &y_ptr[first], with_design, &design, &sum_s[first], &sum_c[first]); break;
      }
    }
    ++scanned;
    for (size_t s = 0; s < series; ++s) {
      double score, effect;
      sine_fit_from_sums(m, design, ysum[s], sum_s[s], sum_c[s], yy[s], &score, &effect);
      if (score > best[s]) {
        best[s] = score;
        best_f[s] = f;
        best_effect[s] = effect;
      }
    }
    for (size_t j = 0; j < m; ++j) {
      const double s_next = sn[j] * step_cos[j] + cs[j] * step_sin[j];
      cs[j] = cs[j] * step_cos[j] - sn[j] * step_sin[j];
      sn[j] = s_next;
    }
  }
  for (size_t s = 0; s < series; ++s) {
    // Golden section on the frequency within one grid step either side.
    const std::vector<double>& ys_s = *ys[s];
    double a = std::max(f_lo, best_f[s] - df), b = std::min(f_hi, best_f[s] + df);
    const double g = 0.6180339887498949;
    auto value = [&](double f) {
      double score, effect;
      sine_fit(q, ys_s, idx, 1.0 / f, &score, &effect);
      return score;
    };
    double c = b - g * (b - a), d = a + g * (b - a), fc = value(c), fd = value(d);
    for (int it = 0; it < 25; ++it) {
      if (fc > fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - g * (b - a);
        fc = value(c);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + g * (b - a);
        fd = value(d);
      }
    }
    const double f_best = 0.5 * (a + b);
    double score, effect;
    sine_fit(q, ys_s, idx, 1.0 / f_best, &score, &effect);
    if (score >= best[s]) {
      best[s] = score;
      best_f[s] = f_best;
      best_effect[s] = effect;
    }
    peaks[s].period_mm = 1.0 / best_f[s];
    peaks[s].score = best[s];
    peaks[s].effect_size = best_effect[s];
    peaks[s].frequencies_scanned = scanned;
  }
  return peaks;
}

PeriodPeak strongest_period(const std::vector<double>& q, const std::vector<double>& y, const std::vector<bool>& valid,
                            double min_period_mm, double max_period_mm) {
  return strongest_periods(q, {&y}, valid, min_period_mm, max_period_mm).front();
}

double StructureTest::ranking_score() const { return score - std::log10(std::max(1, scanned)); }

bool ResidualStructure::structure_found() const {
  for (const StructureTest& t : tests) {
    if (t.score > threshold_score) return true;
  }
  return false;
}

std::vector<StructureTest> ResidualStructure::significant() const {
  std::vector<StructureTest> out;
  std::set<std::pair<std::string, std::string>> seen;
  for (const StructureTest& t : tests) {
    if (!(t.score > threshold_score)) continue;
    if (!seen.insert({t.series, t.family}).second) continue;
    out.push_back(t);
  }
  return out;
}

ResidualStructure test_residual_structure(const EffectSignals& signals, const std::vector<Vector3>& residual,
                                          const std::vector<bool>& position_valid,
                                          const std::vector<JointVector>& joint_residual,
                                          const std::vector<bool>& joint_valid, const StructureOptions& options,
                                          const std::vector<Vector3>* rotation_residual,
                                          const std::vector<bool>* rotation_valid) {
  ResidualStructure result;
  const int n = signals.stop_count();
  std::vector<Series> series;
  bool any_joint = false;
  for (int k = 0; k < n; ++k) any_joint = any_joint || joint_valid[k];
  if (any_joint) {
    for (int leg = 0; leg < kLegCount; ++leg) {
      Series s;
      s.name = "leg " + std::to_string(leg + 1);
      s.leg = leg;
      s.y.resize(n);
      s.valid = joint_valid;
      for (int k = 0; k < n; ++k) s.y[k] = joint_residual[k][leg];
      series.push_back(std::move(s));
    }
  }
  for (int c = 0; c < 3; ++c) {
    Series s;
    s.name = kPoseAxisNames[c];
    s.component = c;
    s.y.resize(n);
    s.valid = position_valid;
    for (int k = 0; k < n; ++k) s.y[k] = residual[k][c];
    series.push_back(std::move(s));
  }
  if (rotation_residual && rotation_valid && static_cast<int>(rotation_residual->size()) == n &&
      static_cast<int>(rotation_valid->size()) == n) {
    for (int c = 0; c < 3; ++c) {
      Series s;
      s.name = kPoseAxisNames[3 + c];
      s.component = 3 + c;
      s.y.resize(n);
      s.valid = *rotation_valid;
      for (int k = 0; k < n; ++k) s.y[k] = (*rotation_residual)[k][c];
      series.push_back(std::move(s));
    }
  }
  for (Series& s : series) {
    for (bool v : s.valid) s.count += v ? 1 : 0;
  }

  // Signals shared by every series.
  struct Signal {
    Signal(std::string name_text, std::string family_text, std::vector<double> per_stop, int leg_index = -1)
        : name(std::move(name_text)), family(std::move(family_text)), values(std::move(per_stop)), leg(leg_index) {}
    std::string name, family;
    std::vector<double> values;
    int leg = -1;  // a leg's own signal: tested against that leg's series (and every component)
    // Precomputed groups (an interaction of two signals), used instead of binning values.
    std::vector<int> groups;
    int group_count = 0;
    bool interaction = false;  // groups are the cells of a sign × another signal (interaction_test)
    int cols = 2;              // an interaction's cells: row · cols + column
  };
  std::vector<Signal> common;
  if (!signals.time_s.empty()) common.push_back({"t_s", "time", signals.time_s});
  {
    Signal order{"stop_index", "order", std::vector<double>(n), -1};
    for (int k = 0; k < n; ++k) order.values[k] = k;
    common.push_back(std::move(order));
  }
  for (int i = 0; i < kLegCount; ++i) {
    Signal q{"q" + std::to_string(i + 1) + "_mm", "joint", std::vector<double>(n), -1};
    for (int k = 0; k < n; ++k) q.values[k] = signals.q_mm[k][i];
    common.push_back(std::move(q));
  }
  if (static_cast<int>(signals.nominal_poses.size()) == n) {
    for (int c = 0; c < 6; ++c) {
      Signal p{kPoseComponentNames[c], "pose", std::vector<double>(n), -1};
      for (int k = 0; k < n; ++k) p.values[k] = signals.nominal_poses[k].components()[c];
      common.push_back(std::move(p));
    }
  }
  if (static_cast<int>(signals.nominal_poses.size()) == n) {
    // The last move of each commanded pose component, its sign and its size (a play or a
    // hysteresis of the platform that follows the direction the pose was last moved in, a drag
    // that grows with the move): one family, the last move's (signal_family).
    for (int c = 0; c < 6; ++c) {
      const std::string sign_name = std::string("pose_move_sign_") + kPoseAxisNames[c];
      const std::string size_name = std::string("pose_move_") + kPoseAxisNames[c];
      Signal p{sign_name, signal_family(sign_name), std::vector<double>(n, 0.0), -1};
      Signal m{size_name, signal_family(size_name), std::vector<double>(n, 0.0), -1};
      for (int k = 1; k < n; ++k) {
        const double d = signals.nominal_poses[k].components()[c] - signals.nominal_poses[k - 1].components()[c];
        p.values[k] = d > 1e-9 ? 1.0 : (d < -1e-9 ? -1.0 : 0.0);
        m.values[k] = d;
      }
      common.push_back(std::move(p));
      common.push_back(std::move(m));
    }
  }
  double time_span = 0.0;
  if (!signals.time_s.empty()) time_span = signals.time_s.back() - signals.time_s.front();
  for (const Covariate& c : signals.covariates) {
    common.push_back({c.name, covariate_family(c.name), c.values});
    if (time_span > 0.0) {
      common.push_back({c.name + "_lagged", covariate_family(c.name), lowpass(c.values, signals.time_s, time_span / 8.0)});
    }
  }
  // Interactions of two families: a residual that is a function of a sign (a leg's direction of
  // travel, a pose-move sign) jointly with another signal (a covariate, time, another sign), which
  // neither predicts alone when the sign's mean effect averages out over the other (friction that
  // grows with the load, a wind-up that fades in time, a play that depends on two moves). Groups:
  // the sign's two values × quantile bins of the other signal (its own values if it has few).
  auto by_sign = [&](const std::string& name, const std::string& family, const std::vector<double>& sign,
                     const std::vector<double>& other, int leg) {
    Signal g{name, family, {}, leg};
    int bins = 0;
    const std::vector<int> xb = quantile_groups(other, std::max(2, options.bins / 2), &bins);
    g.groups.assign(n, -1);
    for (int k = 0; k < n; ++k) {
      if (xb[k] >= 0 && sign[k] != 0.0) g.groups[k] = 2 * xb[k] + (sign[k] > 0.0 ? 1 : 0);
    }
    g.group_count = 2 * bins;
    g.interaction = true;
    return g;
  };
  // The other signals of an interaction: every covariate, and time.
  std::vector<std::pair<std::string, const std::vector<double>*>> others;
  for (const Covariate& c : signals.covariates) {
    if (static_cast<int>(c.values.size()) == n) others.emplace_back(c.name, &c.values);
  }
  if (static_cast<int>(signals.time_s.size()) == n) others.emplace_back("t_s", &signals.time_s);
  if (static_cast<int>(signals.nominal_poses.size()) == n) {
    std::vector<std::vector<double>> move_sign(6, std::vector<double>(n, 0.0));
    for (int c = 0; c < 6; ++c) {
      for (int k = 1; k < n; ++k) {
        const double d = signals.nominal_poses[k].components()[c] - signals.nominal_poses[k - 1].components()[c];
        move_sign[c][k] = d > 1e-9 ? 1.0 : (d < -1e-9 ? -1.0 : 0.0);
      }
    }
    for (int c = 0; c < 6; ++c) {
      const std::string sign_name = std::string("pose_move_sign_") + kPoseAxisNames[c];
      for (const auto& [name, values] : others) {
        common.push_back(by_sign(sign_name + "_x_" + name, signal_family(sign_name), move_sign[c], *values, -1));
      }
      for (int c2 = c + 1; c2 < 6; ++c2) {
        common.push_back(by_sign(sign_name + "_x_pose_move_sign_" + kPoseAxisNames[c2], signal_family(sign_name), move_sign[c],
                                 move_sign[c2], -1));
      }
    }
  }
  // Interactions of two continuous signals: quantile bins of each (4 × 4 cells), the cell means
  // tested beyond both main effects (interaction_test): pose × pose, pose × each covariate and
  // time, each leg's travel × each covariate and time, covariate × covariate and × time — a
  // residual like c·x·(load − its mean), which neither signal predicts alone. The family is the
  // covariate's (or time's) where there is one, else "pose".
  {
    struct Axis {
      std::string name, family;
      const std::vector<double>* values;
      int kind;  // 0 pose, 1 joint travel, 2 covariate or time
    };
    std::vector<std::vector<double>> storage;
    storage.reserve(12);
    std::vector<Axis> axes;
    if (static_cast<int>(signals.nominal_poses.size()) == n) {
      for (int c = 0; c < 6; ++c) {
        storage.emplace_back(n);
        for (int k = 0; k < n; ++k) storage.back()[k] = signals.nominal_poses[k].components()[c];
        axes.push_back({kPoseComponentNames[c], "pose", &storage.back(), 0});
      }
    }
    for (int i = 0; i < kLegCount; ++i) {
      storage.emplace_back(n);
      for (int k = 0; k < n; ++k) storage.back()[k] = signals.q_mm[k][i];
      axes.push_back({"q" + std::to_string(i + 1) + "_mm", "joint", &storage.back(), 1});
    }
    for (const auto& [name, values] : others) {
      axes.push_back({name, name == "t_s" ? "time" : covariate_family(name), values, 2});
    }
    const int bins = std::max(2, options.bins / 2);
    std::vector<std::vector<int>> bin_of(axes.size());
    std::vector<int> bin_count(axes.size(), 0);
    for (size_t j = 0; j < axes.size(); ++j) bin_of[j] = quantile_groups(*axes[j].values, bins, &bin_count[j]);
    for (size_t j1 = 0; j1 < axes.size(); ++j1) {
      for (size_t j2 = j1 + 1; j2 < axes.size(); ++j2) {
        const int k1 = axes[j1].kind, k2 = axes[j2].kind;
        const bool wanted = (k1 == 0 && k2 == 0) || (k1 != 2 && k2 == 2) || (k1 == 2 && k2 == 2);
        if (!wanted || bin_count[j1] < 2 || bin_count[j2] < 2) continue;
        Signal g{axes[j1].name + "_x_" + axes[j2].name, k2 == 2 ? axes[j2].family : "pose", {}, -1};
        g.groups.assign(n, -1);
        for (int k = 0; k < n; ++k) {
          if (bin_of[j1][k] >= 0 && bin_of[j2][k] >= 0) g.groups[k] = bin_of[j1][k] * bin_count[j2] + bin_of[j2][k];
        }
        g.group_count = bin_count[j1] * bin_count[j2];
        g.cols = bin_count[j2];
        g.interaction = true;
        common.push_back(std::move(g));
      }
    }
    // The last commanded move × each covariate, time and the stop index (4 × 4 cells, beyond
    // both main effects): a reading that holds a part of the last move which changes with a signal
    // (taken before the machine has settled, the unsettled part growing with the temperature, the
    // load, or from one stop on). Its family is the other signal's, so that the verdict names what
    // the part follows rather than only the move's direction (the pose-move signs' interactions).
    if (static_cast<int>(signals.nominal_poses.size()) == n) {
      std::vector<std::pair<std::string, std::vector<int>>> partners;  // name, bins
      std::vector<std::string> partner_family;
      std::vector<int> partner_bins;
      for (size_t j = 0; j < axes.size(); ++j) {
        if (axes[j].kind != 2 || bin_count[j] < 2) continue;
        partners.emplace_back(axes[j].name, bin_of[j]);
        partner_family.push_back(axes[j].family);
        partner_bins.push_back(bin_count[j]);
      }
      {
        std::vector<double> order(n);
        for (int k = 0; k < n; ++k) order[k] = k;
        int count = 0;
        std::vector<int> b = quantile_groups(order, bins, &count);
        if (count >= 2) {
          partners.emplace_back("stop_index", std::move(b));
          partner_family.push_back("order");
          partner_bins.push_back(count);
        }
      }
      for (int c = 0; c < 6; ++c) {
        std::vector<double> move(n, 0.0);
        for (int k = 1; k < n; ++k) move[k] = signals.nominal_poses[k].components()[c] - signals.nominal_poses[k - 1].components()[c];
        int move_bins = 0;
        const std::vector<int> mb = quantile_groups(move, bins, &move_bins);
        if (move_bins < 2) continue;
        for (size_t p = 0; p < partners.size(); ++p) {
          Signal g{std::string("last_move_") + kPoseAxisNames[c] + "_x_" + partners[p].first, partner_family[p], {}, -1};
          g.groups.assign(n, -1);
          for (int k = 1; k < n; ++k) {
            if (mb[k] >= 0 && partners[p].second[k] >= 0) g.groups[k] = mb[k] * partner_bins[p] + partners[p].second[k];
          }
          g.group_count = move_bins * partner_bins[p];
          g.cols = partner_bins[p];
          g.interaction = true;
          common.push_back(std::move(g));
        }
      }
    }
  }
  std::vector<Signal> per_leg;
  for (int i = 0; i < kLegCount; ++i) {
    Signal d{"direction_of_travel", "direction", std::vector<double>(n), i};
    Signal r{"travel_since_reversal_mm", "reversal_travel", std::vector<double>(n), i};
    Signal v{"move_mm", "velocity", std::vector<double>(n), i};
    for (int k = 0; k < n; ++k) {
      d.values[k] = signals.history.direction[k][i];
      r.values[k] = signals.history.travel_since_reversal_mm[k][i];
      v.values[k] = k > 0 ? signals.q_mm[k][i] - signals.q_mm[k - 1][i] : 0.0;
    }
    // The direction within bins of the leg's travel (and of its travel since reversal): a
    // residual that is ± a function of q (or of s) by direction, which neither signal alone
    // predicts once its mean by direction is taken out.
    auto by_direction = [&](const std::string& name, const std::string& family, const std::vector<double>& x) {
      Signal g{name, family, {}, i};
      int bins = 0;
      const std::vector<int> xb = quantile_groups(x, std::max(2, options.bins / 2), &bins);
      g.groups.assign(n, -1);
      for (int k = 0; k < n; ++k) {
        if (xb[k] >= 0 && d.values[k] != 0.0) g.groups[k] = 2 * xb[k] + (d.values[k] > 0.0 ? 1 : 0);
      }
      g.group_count = 2 * bins;
      return g;
    };
    std::vector<double> q(n);
    for (int k = 0; k < n; ++k) q[k] = signals.q_mm[k][i];
    per_leg.push_back(by_direction("direction_by_travel", "direction", q));
    per_leg.push_back(by_direction("travel_since_reversal_by_direction", "reversal_travel", r.values));
    for (const auto& [name, values] : others) {
      per_leg.push_back(by_sign("direction_x_" + name, "direction", d.values, *values, i));
    }
    if (!signals.load_N.empty()) {
      std::vector<double> force(n);
      for (int k = 0; k < n; ++k) force[k] = signals.force_per_load[k][i] * signals.load_N[k];
      per_leg.push_back(by_sign("direction_x_leg_force_N", "direction", d.values, force, i));
    }
    per_leg.push_back(std::move(d));
    per_leg.push_back(std::move(r));
    per_leg.push_back(std::move(v));
    if (!signals.load_N.empty()) {
      Signal f{"leg_force_N", "load", std::vector<double>(n), i};
      for (int k = 0; k < n; ++k) f.values[k] = signals.force_per_load[k][i] * signals.load_N[k];
      per_leg.push_back(std::move(f));
    }
  }

  // The periods of time scanned: from min_period_steps × the median time between stops to the span.
  double time_period_min_s = 0.0, time_period_max_s = 0.0;
  if (static_cast<int>(signals.time_s.size()) == n && n > 10 && time_span > 0.0) {
    std::vector<double> steps;
    for (int k = 1; k < n; ++k) steps.push_back(std::abs(signals.time_s[k] - signals.time_s[k - 1]));
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    time_period_min_s = std::max(options.min_period_steps * steps[steps.size() / 2], 1e-9);
    time_period_max_s = time_span;
  }
  // The periodograms, computed before the tests: each signal scanned once for every tested series
  // with the same valid stops (one pass over the stops per frequency serves them all).
  auto peaks_of = [&](const std::vector<double>& x, const std::vector<size_t>& members, double min_period,
                      double max_period, std::vector<PeriodPeak>& out) {
    std::vector<bool> done(members.size(), false);
    for (size_t a = 0; a < members.size(); ++a) {
      if (done[a]) continue;
      std::vector<size_t> group;
      std::vector<const std::vector<double>*> ys;
      for (size_t b = a; b < members.size(); ++b) {
        if (!done[b] && series[members[b]].valid == series[members[a]].valid) {
          done[b] = true;
          group.push_back(members[b]);
          ys.push_back(&series[members[b]].y);
        }
      }
      const std::vector<PeriodPeak> p = strongest_periods(x, ys, series[members[a]].valid, min_period, max_period);
      for (size_t g = 0; g < group.size(); ++g) out[group[g]] = p[g];
    }
  };
  std::vector<size_t> tested;
  for (size_t k = 0; k < series.size(); ++k) {
    if (series[k].count >= 3 * options.bins) tested.push_back(k);
  }
  std::vector<PeriodPeak> time_peaks(series.size());
  if (time_period_max_s > time_period_min_s) {
    peaks_of(signals.time_s, tested, time_period_min_s, time_period_max_s, time_peaks);
  }
  std::vector<std::vector<PeriodPeak>> screw_peaks(kLegCount, std::vector<PeriodPeak>(series.size()));
  for (int i = 0; i < kLegCount; ++i) {
    std::vector<double> q(n);
    for (int k = 0; k < n; ++k) q[k] = signals.q_mm[k][i];
    std::vector<size_t> members;
    for (size_t k : tested) {
      if (series[k].leg < 0 || series[k].leg == i) members.push_back(k);
    }
    peaks_of(q, members, options.min_period_mm, options.max_period_mm, screw_peaks[i]);
  }
  // The quantile bins of a signal over a series' valid stops, sorted once for every series with
  // the same valid stops (mask: the first series with them).
  std::vector<size_t> mask_of(series.size());
  for (size_t k = 0; k < series.size(); ++k) {
    mask_of[k] = k;
    for (size_t j = 0; j < k; ++j) {
      if (series[j].valid == series[k].valid) {
        mask_of[k] = mask_of[j];
        break;
      }
    }
  }
  // k-nearest-neighbour regressions (knn_score): each series on each continuous signal alone
  // (any function of one signal, however fast it varies with it: a cyclic error along x), and on
  // the pair of signals that predicts it best on the reference half (a function of two that
  // neither predicts alone: pose × pose, pose × covariate, travel × covariate), judged on the
  // other half.
  struct Continuous {
    std::string name, family;
    std::vector<double> values;  // standardised over the stops
  };
  std::vector<Continuous> continuous;
  auto add_continuous = [&](const std::string& name, const std::string& family, std::vector<double> v) {
    if (static_cast<int>(v.size()) != n) return;
    double mean = 0.0, m2 = 0.0;
    for (double x : v) mean += x;
    mean /= n;
    for (double x : v) m2 += (x - mean) * (x - mean);
    const double sd = std::sqrt(m2 / n);
    if (!(sd > 0.0) || !std::isfinite(sd)) return;
    for (double& x : v) x = (x - mean) / sd;
    continuous.push_back({name, family, std::move(v)});
  };
  for (int i = 0; i < kLegCount; ++i) {
    std::vector<double> q(n);
    for (int k = 0; k < n; ++k) q[k] = signals.q_mm[k][i];
    add_continuous("q" + std::to_string(i + 1) + "_mm", "joint", std::move(q));
  }
  if (static_cast<int>(signals.nominal_poses.size()) == n) {
    for (int c = 0; c < 6; ++c) {
      std::vector<double> p(n);
      for (int k = 0; k < n; ++k) p[k] = signals.nominal_poses[k].components()[c];
      add_continuous(kPoseComponentNames[c], "pose", std::move(p));
    }
  }
  if (static_cast<int>(signals.time_s.size()) == n) add_continuous("t_s", "time", signals.time_s);
  for (const Covariate& c : signals.covariates) {
    bool finite = static_cast<int>(c.values.size()) == n;
    for (size_t k = 0; finite && k < c.values.size(); ++k) finite = std::isfinite(c.values[k]);
    if (finite) add_continuous(c.name, covariate_family(c.name), c.values);
  }
  std::vector<std::vector<std::pair<std::string, StructureTest>>> knn_tests(series.size());
  {
    std::vector<bool> done(series.size(), false);
    for (size_t first : tested) {
      if (done[first]) continue;
      const KnnSplit split = knn_split(series[first].valid);
      if (split.b.size() < 40 || split.a.size() < 2 * kKnn) {
        for (size_t k : tested) done[k] = done[k] || mask_of[k] == mask_of[first];
        continue;
      }
      const size_t signal_count = continuous.size();
      std::vector<std::vector<std::array<int, kKnn>>> to_b(signal_count), within_a(signal_count);
      for (size_t j = 0; j < signal_count; ++j) {
        to_b[j] = knn_1d(continuous[j].values, split.a, split.b, false);
        within_a[j] = knn_1d(continuous[j].values, split.a, split.a, true);
      }
      std::map<std::pair<size_t, size_t>, std::vector<std::array<int, kKnn>>> pairs, pairs_within_a;
      for (size_t k : tested) {
        if (mask_of[k] != mask_of[first]) continue;
        done[k] = true;
        const Series& sk = series[k];
        std::vector<std::pair<double, size_t>> loo;
        for (size_t j = 0; j < signal_count; ++j) {
          StructureTest t = knn_score(sk.y, split.b, to_b[j]);
          t.family = continuous[j].family;
          knn_tests[k].emplace_back("knn_" + continuous[j].name, t);
          loo.emplace_back(knn_loo_r(sk.y, split.a, within_a[j]), j);
        }
        std::sort(loo.begin(), loo.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        if (loo.size() >= 2) {
          // The pair: the two best single signals, or any two pose components, whichever predicts
          // best within A (leave-one-out). A function of two pose components that averages out along
          // each (a waviness in x and y) is predicted by neither alone.
          std::vector<std::pair<size_t, size_t>> candidates{{loo[0].second, loo[1].second}};
          for (size_t j1 = 0; j1 < signal_count; ++j1) {
            for (size_t j2 = j1 + 1; j2 < signal_count; ++j2) {
              if (continuous[j1].family == "pose" && continuous[j2].family == "pose") candidates.emplace_back(j1, j2);
            }
          }
          size_t j1 = loo[0].second, j2 = loo[1].second;
          double best_r = -std::numeric_limits<double>::infinity();
          for (const auto& [c1, c2] : candidates) {
            auto within = pairs_within_a.find({c1, c2});
            if (within == pairs_within_a.end()) {
              within = pairs_within_a.emplace(std::make_pair(c1, c2),
                                              knn_2d(continuous[c1].values, continuous[c2].values, split.a, split.a, true))
                           .first;
            }
            double r = knn_loo_r(sk.y, split.a, within->second);
            for (int close : kKnnClose) r = std::max(r, knn_loo_r(sk.y, split.a, within->second, close));
            if (r > best_r) {
              best_r = r;
              j1 = c1;
              j2 = c2;
            }
          }
          auto it = pairs.find({j1, j2});
          if (it == pairs.end()) {
            it = pairs.emplace(std::make_pair(j1, j2),
                               knn_2d(continuous[j1].values, continuous[j2].values, split.a, split.b)).first;
          }
          StructureTest t = knn_score(sk.y, split.b, it->second);
          t.family = continuous[j1].family;
          knn_tests[k].emplace_back("knn_" + continuous[j1].name + "_x_" + continuous[j2].name, t);
          for (int close : kKnnClose) {
            StructureTest t_close = knn_score(sk.y, split.b, it->second, close);
            t_close.family = continuous[j1].family;
            knn_tests[k].emplace_back("knn" + std::to_string(close) + "_" + continuous[j1].name + "_x_" +
                                          continuous[j2].name,
                                      t_close);
          }
        }
      }
    }
  }
  int count = 0;
  auto add = [&](const Series& s, StructureTest t, const std::string& signal, const std::string& family) {
    t.series = s.name;
    t.leg = s.leg;
    t.component = s.component;
    t.signal = signal;
    t.family = family;
    result.tests.push_back(std::move(t));
    ++count;
  };
  std::map<std::pair<const Signal*, size_t>, std::pair<std::vector<int>, int>> bins_of;
  for (size_t series_index : tested) {
    const Series& s = series[series_index];
    auto test_of = [&](const Signal& sig) {
      if (sig.interaction) return interaction_test(s, sig.groups, sig.group_count, sig.cols);
      if (!sig.groups.empty()) return grouped_test(s, sig.groups, sig.group_count, options.bins);
      auto [it, inserted] = bins_of.try_emplace({&sig, mask_of[series_index]});
      if (inserted) it->second.first = masked_quantile_groups(s, sig.values, options.bins, &it->second.second);
      if (it->second.second < 2) return StructureTest{};
      return grouped_test(s, it->second.first, it->second.second, options.bins);
    };
    for (const Signal& sig : common) add(s, test_of(sig), sig.name, sig.family);
    for (const Signal& sig : per_leg) {
      if (s.leg >= 0 && sig.leg != s.leg) continue;
      const std::string name = s.leg >= 0 ? sig.name : sig.name + "_leg" + std::to_string(sig.leg + 1);
      add(s, test_of(sig), name, sig.family);
    }
    // Harmonics of time: the strongest period of a sine–cosine periodogram in t (a cycle of the
    // shop's air or of the instrument's stand that 8 bins of t average away).
    if (time_period_max_s > time_period_min_s) {
      const PeriodPeak& p = time_peaks[series_index];
      if (p.frequencies_scanned > 0) {
        StructureTest t;
        t.score = p.score;
        t.effect_size = p.effect_size;
        t.period_s = p.period_mm;
        t.scanned = p.frequencies_scanned;
        add(s, t, "t_period_" + format_number("%.4g", p.period_mm) + "s", "time");
        count += std::max(0, p.frequencies_scanned - 1);
      }
    }
    // Execution order: lag-1 autocorrelation of consecutive valid stops.
    {
      double mean = 0.0;
      for (int k = 0; k < n; ++k) mean += s.valid[k] ? s.y[k] : 0.0;
      mean /= s.count;
      double num = 0.0, den = 0.0;
      int pairs = 0, last = -1;
      for (int k = 0; k < n; ++k) {
        if (!s.valid[k]) continue;
        den += std::pow(s.y[k] - mean, 2);
        if (last >= 0 && last == k - 1) {
          num += (s.y[k] - mean) * (s.y[last] - mean);
          ++pairs;
        }
        last = k;
      }
      StructureTest t;
      if (den > 0.0 && pairs > 10) {
        const double r1 = num / den;
        t.effect_size = std::abs(r1);
        t.score = chi_square_tail_score(r1 * r1 * pairs, 1.0);
      }
      add(s, t, "lag1_autocorrelation", "order");
    }
    // Screw phase of each leg's joint at the strongest period (the scan counts as its frequencies).
    for (int i = 0; i < kLegCount; ++i) {
      if (s.leg >= 0 && s.leg != i) continue;
      const PeriodPeak& p = screw_peaks[i][series_index];
      StructureTest t;
      t.score = p.score;
      t.effect_size = p.effect_size;
      t.period_mm = p.period_mm;
      t.scanned = std::max(1, p.frequencies_scanned);
      const std::string name = "screw_phase_" + format_number("%.3g", p.period_mm) + "mm" +
                               (s.leg >= 0 ? "" : "_leg" + std::to_string(i + 1));
      add(s, t, name, "screw_phase");
      count += std::max(0, p.frequencies_scanned - 1);
    }
    for (const auto& [name, t] : knn_tests[series_index]) add(s, t, name, t.family);
  }
  result.test_count = count;
  result.threshold_score = -std::log10(options.alpha / std::max(1, count));
  std::stable_sort(result.tests.begin(), result.tests.end(), [](const StructureTest& a, const StructureTest& b) {
    return a.ranking_score() > b.ranking_score();
  });
  return result;
}

}  // namespace hexaglide
