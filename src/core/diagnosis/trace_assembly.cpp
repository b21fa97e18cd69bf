#include "hexaglide/diagnosis/trace_assembly.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "hexaglide/number_text.hpp"
#include "hexaglide/invalid_input.hpp"

namespace hexaglide {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string number(double v) { return format_number("%.6g", v); }

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  double x = v[m];
  if (v.size() % 2 == 0) x = 0.5 * (x + *std::max_element(v.begin(), v.begin() + m));
  return x;
}

double median_interval(const std::vector<double>& t) {
  std::vector<double> d;
  const size_t step = std::max<size_t>(1, t.size() / 20000);  // a sample of the intervals is enough
  for (size_t i = step; i < t.size(); i += step) d.push_back(t[i] - t[i - 1]);
  return d.empty() ? 0.0 : median(d);
}

int line_of(const std::vector<int>& lines, size_t i) { return i < lines.size() ? lines[i] : 0; }

std::string at_line(const std::string& source, const std::vector<int>& lines, size_t i) {
  const int l = line_of(lines, i);
  return l > 0 ? source + ": line " + std::to_string(l) : source + ": sample " + std::to_string(i + 1);
}

void validate_time(const std::string& source, const std::vector<double>& t, const std::vector<int>& lines,
                   size_t expected, const char* what) {
  if (t.size() != expected) {
    throw InvalidInput(source, std::to_string(t.size()), std::string("the ") + what + " has inconsistent column lengths");
  }
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) throw InvalidInput(at_line(source, lines, i), number(t[i]), "time is not a finite number");
    if (i > 0 && !(t[i] > t[i - 1])) {
      throw InvalidInput(at_line(source, lines, i), number(t[i]),
                         "time does not increase (previous sample at " + number(t[i - 1]) +
                             " s): samples must be in time order without repeats");
    }
  }
}

// Joint displacement along the move direction w from q_ref, at controller time t (linear
// interpolation of the trace; clamped at its ends).
struct JointProfile {
  const JointTrace& trace;
  double along(double t, const JointVector& q_ref, const JointVector& w) const {
    const std::vector<double>& ts = trace.time_s;
    if (t <= ts.front()) return (trace.q_mm.front() - q_ref).dot(w);
    if (t >= ts.back()) return (trace.q_mm.back() - q_ref).dot(w);
    const size_t j = static_cast<size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
    const double f = (t - ts[j - 1]) / (ts[j] - ts[j - 1]);
    return ((1.0 - f) * trace.q_mm[j - 1] + f * trace.q_mm[j] - q_ref).dot(w);
  }
};

// Straight-line (or offset-only) fit of controller time against instrument time.
struct LineFit {
  double offset = 0.0, slope = 1.0, centre = 0.0, sigma = 0.0, se_centre = 0.0, se_slope = 0.0;
  std::vector<double> residual;
};

LineFit fit_line(const std::vector<double>& ti, const std::vector<double>& tc, bool with_slope) {
  LineFit f;
  const size_t n = ti.size();
  double mt = 0.0, mc = 0.0;
  for (size_t i = 0; i < n; ++i) mt += ti[i], mc += tc[i];
  mt /= n;
  mc /= n;
  double sxx = 0.0, sxy = 0.0;
  for (size_t i = 0; i < n; ++i) sxx += (ti[i] - mt) * (ti[i] - mt), sxy += (ti[i] - mt) * (tc[i] - mc);
  f.slope = with_slope && n >= 3 && sxx > 0.0 ? sxy / sxx : 1.0;
  f.centre = mt;
  f.offset = mc - f.slope * mt;  // controller time at instrument time 0
  double ss = 0.0;
  f.residual.resize(n);
  for (size_t i = 0; i < n; ++i) {
    f.residual[i] = tc[i] - (f.offset + f.slope * ti[i]);
    ss += f.residual[i] * f.residual[i];
  }
  const int dof = static_cast<int>(n) - (with_slope ? 2 : 1);
  f.sigma = dof > 0 ? std::sqrt(ss / dof) : 0.0;
  f.se_centre = f.sigma / std::sqrt(static_cast<double>(n));
  f.se_slope = with_slope && sxx > 0.0 ? f.sigma / std::sqrt(sxx) : 0.0;
  return f;
}

// The instrument's position noise per coordinate from consecutive valid samples (robust: MAD).
double instrument_noise_mm(const InstrumentTrace& m) {
  std::vector<double> d[3];
  const size_t step = std::max<size_t>(1, m.time_s.size() / 60000);
  for (size_t i = step; i < m.time_s.size(); i += step) {
    if (!m.valid[i] || !m.valid[i - 1]) continue;
    for (int c = 0; c < 3; ++c) d[c].push_back(std::abs(m.pose[i][c] - m.pose[i - 1][c]));
  }
  if (d[0].empty()) return 0.0;
  std::vector<double> s;
  for (int c = 0; c < 3; ++c) s.push_back(median(d[c]) / 0.6745 / std::sqrt(2.0));
  return median(s);
}

// Coarse motion onsets of the instrument: the first sample whose displacement over the next
// `lag_s` exceeds `threshold_mm`, after at least `quiet_s` without such displacement. Returned as
// the middle of that lag (the onset lies within it).
std::vector<double> instrument_onsets(const InstrumentTrace& m, double lag_s, double threshold_mm, double quiet_s) {
  std::vector<size_t> good;
  for (size_t i = 0; i < m.time_s.size(); ++i) {
    if (m.valid[i]) good.push_back(i);
  }
  std::vector<double> onsets;
  double quiet_since = kNaN;
  bool moving = true;
  size_t j = 0;
  for (size_t a = 0; a < good.size(); ++a) {
    const size_t n = good[a];
    if (j < a) j = a;
    while (j < good.size() && m.time_s[good[j]] < m.time_s[n] + lag_s) ++j;
    if (j >= good.size()) break;
    const size_t k = good[j];
    if (m.time_s[k] - m.time_s[n] > 2.0 * lag_s + 1e-9) {  // a gap: nothing known
      moving = true;
      quiet_since = kNaN;
      continue;
    }
    const bool now = (m.pose[k].head<3>() - m.pose[n].head<3>()).norm() > threshold_mm;
    if (!now) {
      if (moving || std::isnan(quiet_since)) quiet_since = m.time_s[n];
    } else if (!moving && !std::isnan(quiet_since) && m.time_s[n] - quiet_since >= quiet_s) {
      onsets.push_back(m.time_s[n] + 0.5 * lag_s);
    }
    moving = now;
  }
  return onsets;
}

size_t count_matches(const std::vector<double>& joint, const std::vector<double>& inst, double offset, double slope,
                     double tol) {
  size_t count = 0;
  for (double t : inst) {
    const double c = offset + slope * t;
    const auto it = std::lower_bound(joint.begin(), joint.end(), c - tol);
    if (it != joint.end() && *it <= c + tol) ++count;
  }
  return count;
}

// Pairs (instrument onset, nearest joint onset within tol) under the mapping.
void match(const std::vector<double>& joint, const std::vector<double>& inst, double offset, double slope, double tol,
           std::vector<double>& ti, std::vector<double>& tc) {
  ti.clear();
  tc.clear();
  for (double t : inst) {
    const double c = offset + slope * t;
    const auto it = std::lower_bound(joint.begin(), joint.end(), c - tol);
    double best = kNaN;
    for (auto k = it; k != joint.end() && *k <= c + tol; ++k) {
      if (std::isnan(best) || std::abs(*k - c) < std::abs(best - c)) best = *k;
    }
    if (!std::isnan(best)) {
      ti.push_back(t);
      tc.push_back(best);
    }
  }
}

// Valid instrument samples whose controller time lies in [a, b].
std::vector<size_t> samples_in(const InstrumentTrace& m, const ClockFit& clock, double a, double b, bool valid_only,
                               size_t* all = nullptr) {
  const double ia = clock.to_instrument(a), ib = clock.to_instrument(b);
  std::vector<size_t> out;
  auto it = std::lower_bound(m.time_s.begin(), m.time_s.end(), ia);
  size_t total = 0;
  for (size_t n = static_cast<size_t>(it - m.time_s.begin()); n < m.time_s.size() && m.time_s[n] <= ib; ++n) {
    ++total;
    if (!valid_only || m.valid[n]) out.push_back(n);
  }
  if (all) *all = total;
  return out;
}

Vector3 mean_position(const InstrumentTrace& m, const std::vector<size_t>& idx) {
  Vector3 s = Vector3::Zero();
  for (size_t n : idx) s += m.pose[n].head<3>();
  return s / static_cast<double>(idx.size());
}

// One onset's shift δ (true controller time = mapped time + δ) that best fits the instrument's
// displacement along the move to the joints' profile; NaN if the onset cannot be fitted.
struct OnsetFit {
  double instrument_s = kNaN, controller_s = kNaN;
};

OnsetFit fit_onset(const JointTrace& joints, const InstrumentTrace& m, const ClockFit& clock,
                   const AssembledStop& here, const AssembledStop& next, double range_s, double noise_mm) {
  OnsetFit out;
  const JointVector dq = next.q_mm - here.q_mm;
  const double dq_norm = dq.norm();
  if (dq_norm <= 0.0) return out;
  const JointVector w = dq / dq_norm;
  // Where the platform was and went: the middle parts of the two stops.
  const double here_dur = here.end_s - here.start_s, next_dur = next.end_s - next.start_s;
  const std::vector<size_t> before =
      samples_in(m, clock, here.start_s + 0.5 * here_dur, here.end_s - std::max(range_s, 0.02), true);
  const std::vector<size_t> after =
      samples_in(m, clock, next.start_s + 0.5 * next_dur, next.end_s - std::max(range_s, 0.02), true);
  if (before.size() < 3 || after.size() < 3) return out;
  const Vector3 p_ref = mean_position(m, before), p_next = mean_position(m, after);
  const double dp = (p_next - p_ref).norm();
  if (dp < 10.0 * noise_mm || dp <= 0.0) return out;
  const Vector3 u = (p_next - p_ref) / dp;
  // The early part of the move: from a little before the joints left to where they had covered 30 %.
  const JointProfile profile{joints};
  double t30 = here.end_s;
  const auto it0 = std::lower_bound(joints.time_s.begin(), joints.time_s.end(), here.end_s);
  for (size_t j = static_cast<size_t>(it0 - joints.time_s.begin()); j < joints.time_s.size(); ++j) {
    t30 = joints.time_s[j];
    if ((joints.q_mm[j] - here.q_mm).dot(w) >= 0.3 * dq_norm || t30 >= next.start_s) break;
  }
  const std::vector<size_t> fit = samples_in(m, clock, here.end_s - range_s - 0.1, t30 + range_s, true);
  if (fit.size() < 4) return out;
  std::vector<double> tc(fit.size()), y(fit.size());
  int rising = 0;
  for (size_t k = 0; k < fit.size(); ++k) {
    tc[k] = clock.to_controller(m.time_s[fit[k]]);
    y[k] = (m.pose[fit[k]].head<3>() - p_ref).dot(u) / dp;
    if (y[k] > 5.0 * noise_mm / dp) ++rising;
  }
  if (rising < 2) return out;
  auto cost = [&](double delta) {
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (size_t k = 0; k < tc.size(); ++k) {
      const double x = std::clamp(profile.along(tc[k] + delta, here.q_mm, w) / dq_norm, -0.5, 1.5);
      sxy += x * y[k], sxx += x * x, syy += y[k] * y[k];
    }
    double scale = sxx > 0.0 ? std::clamp(sxy / sxx, 0.5, 2.0) : 1.0;
    return syy - 2.0 * scale * sxy + scale * scale * sxx;
  };
  // Grid, then golden-section refinement around the best grid point.
  const int steps = std::clamp(static_cast<int>(2.0 * range_s / 0.002), 20, 1000);
  const double h = 2.0 * range_s / steps;
  double best = -range_s, best_cost = std::numeric_limits<double>::infinity();
  for (int s = 0; s <= steps; ++s) {
    const double d = -range_s + s * h;
    const double c = cost(d);
    if (c < best_cost) best_cost = c, best = d;
  }
  double lo = best - h, hi = best + h;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = cost(x1), f2 = cost(x2);
  for (int it = 0; it < 40 && hi - lo > 1e-7; ++it) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = cost(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = cost(x2);
    }
  }
  const double delta = 0.5 * (lo + hi);
  if (std::abs(delta) >= range_s - h) return out;  // at the edge of the search: not found
  // The instrument time whose mapped time is the joints' onset, paired with the true controller time.
  out.instrument_s = clock.to_instrument(here.end_s - delta);
  out.controller_s = here.end_s;
  return out;
}

ClockFit to_clock(const LineFit& f, ClockModel model) {
  ClockFit c;
  c.model = model;
  c.offset_s = f.offset;
  c.drift = f.slope - 1.0;
  c.drift_sigma = f.se_slope;
  c.centre_instrument_s = f.centre;
  c.centre_offset_sigma_s = f.se_centre;
  c.offset_sigma_s = std::sqrt(f.se_centre * f.se_centre + f.centre * f.centre * f.se_slope * f.se_slope);
  c.residual_rms_s = f.sigma;
  return c;
}

// Drops the pairs whose residual exceeds 5 robust σ (at least 0.1 ms), refits once.
LineFit robust_fit(std::vector<double>& ti, std::vector<double>& tc, bool with_slope, int* rejected) {
  LineFit f = fit_line(ti, tc, with_slope);
  std::vector<double> a;
  for (double r : f.residual) a.push_back(std::abs(r));
  const double limit = std::max(5.0 * 1.4826 * median(a), 1e-4);
  std::vector<double> ti2, tc2;
  for (size_t i = 0; i < ti.size(); ++i) {
    if (std::abs(f.residual[i]) <= limit) ti2.push_back(ti[i]), tc2.push_back(tc[i]);
  }
  *rejected = static_cast<int>(ti.size() - ti2.size());
  if (ti2.size() >= 3 && ti2.size() < ti.size()) {
    ti.swap(ti2);
    tc.swap(tc2);
    f = fit_line(ti, tc, with_slope);
  }
  return f;
}

std::string range_text(const std::vector<double>& t) {
  return number(t.front()) + " .. " + number(t.back()) + " s";
}

ClockFit align_clocks(const JointTrace& joints, const InstrumentTrace& m, const std::vector<AssembledStop>& stops,
                      const AssemblyOptions& o, double period_i, double noise_mm) {
  const bool with_slope = o.clock == ClockModel::offset_and_drift;
  ClockFit clock;
  clock.model = o.clock;
  std::vector<double> joint_onsets;
  for (size_t k = 0; k + 1 < stops.size(); ++k) joint_onsets.push_back(stops[k].end_s);
  if (!stops.empty() && stops.back().end_s < joints.time_s.back()) joint_onsets.push_back(stops.back().end_s);
  const double lag = std::max(0.2, 3.0 * period_i);
  const std::vector<double> inst_onsets =
      instrument_onsets(m, lag, std::max(0.05, 10.0 * noise_mm), 0.5 * o.min_dwell_s);
  clock.onsets_joint = static_cast<int>(joint_onsets.size());
  clock.onsets_instrument = static_cast<int>(inst_onsets.size());
  if (o.clock == ClockModel::shared) {
    if (m.time_s.back() < joints.time_s.front() || m.time_s.front() > joints.time_s.back()) {
      throw InvalidInput(m.source, range_text(m.time_s),
                         "the traces do not overlap in time: the joints run " + range_text(joints.time_s) +
                             " on the same clock");
    }
    return clock;
  }
  const std::string no_overlap =
      "the traces do not overlap in time: no motion onsets of the instrument (" + std::to_string(inst_onsets.size()) +
      " seen, clock " + range_text(m.time_s) + ") line up with those of the joints (" +
      std::to_string(joint_onsets.size()) + " seen, clock " + range_text(joints.time_s) + ")";
  if (joint_onsets.size() < 3 || inst_onsets.size() < 3) throw InvalidInput(m.source, range_text(m.time_s), no_overlap);
  // Coarse: the offset (slope 1) that lines up the most onsets.
  const double tol = 0.5 * lag + 0.25;
  double best_offset = 0.0;
  size_t best = 0;
  std::vector<std::pair<double, size_t>> scored;
  const size_t probes = std::min<size_t>(8, inst_onsets.size());
  for (size_t p = 0; p < probes; ++p) {
    const double ti = inst_onsets[p * (inst_onsets.size() - 1) / std::max<size_t>(1, probes - 1)];
    for (double tj : joint_onsets) {
      const double c = tj - ti;
      if (o.max_clock_offset_s > 0.0 && std::abs(c) > o.max_clock_offset_s) continue;
      const size_t s = count_matches(joint_onsets, inst_onsets, c, 1.0, tol);
      scored.push_back({c, s});
      if (s > best) best = s, best_offset = c;
    }
  }
  size_t second = 0;
  for (const auto& [c, s] : scored) {
    if (std::abs(c - best_offset) > 2.0 * tol) second = std::max(second, s);
  }
  // Chance alignments line up a few onsets; a real one most of those the shorter trace has.
  const size_t needed = std::max<size_t>(3, (std::min(joint_onsets.size(), inst_onsets.size()) + 1) / 2);
  if (best < needed) throw InvalidInput(m.source, range_text(m.time_s), no_overlap);
  clock.ambiguous = second >= 3 && static_cast<double>(second) >= 0.8 * static_cast<double>(best);
  // Grow the matched set with a line fit (the drift shows over long traces).
  double offset = best_offset, slope = 1.0, coarse_sigma = tol;
  std::vector<double> ti, tc;
  for (int iteration = 0; iteration < 4; ++iteration) {
    match(joint_onsets, inst_onsets, offset, slope, tol, ti, tc);
    if (ti.size() < 3) break;
    int dropped = 0;
    const LineFit f = robust_fit(ti, tc, with_slope, &dropped);
    offset = f.offset;
    slope = f.slope;
    // The coarse onsets scatter by about the lag; the fitted line is known much better than that.
    coarse_sigma = 2.0 * f.sigma / std::sqrt(static_cast<double>(ti.size())) + f.se_slope *
                   std::max(std::abs(m.time_s.front() - f.centre), std::abs(m.time_s.back() - f.centre));
  }
  ClockFit current = clock;
  current.offset_s = offset;
  current.drift = slope - 1.0;
  // Fine: per onset the shift fitted to the joints' profile; two passes, the second narrower.
  // The coarse onsets may all be late or early by up to half the lag: search that far.
  double range = std::clamp(0.5 * lag + 5.0 * coarse_sigma + 2.0 * period_i, 0.05, tol);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<double> fi, fc;
    for (size_t k = 0; k + 1 < stops.size(); ++k) {
      const OnsetFit f = fit_onset(joints, m, current, stops[k], stops[k + 1], range, noise_mm);
      if (!std::isnan(f.instrument_s)) fi.push_back(f.instrument_s), fc.push_back(f.controller_s);
    }
    if (fi.size() < 3) {
      if (pass == 0) throw InvalidInput(m.source, range_text(m.time_s), no_overlap);
      break;
    }
    int rejected = 0;
    const LineFit f = robust_fit(fi, fc, with_slope, &rejected);
    const ClockFit next = to_clock(f, o.clock);
    current.offset_s = next.offset_s;
    current.drift = next.drift;
    current.offset_sigma_s = next.offset_sigma_s;
    current.drift_sigma = next.drift_sigma;
    current.centre_instrument_s = next.centre_instrument_s;
    current.centre_offset_sigma_s = next.centre_offset_sigma_s;
    current.residual_rms_s = next.residual_rms_s;
    current.onsets_used = static_cast<int>(fi.size());
    current.onsets_rejected = rejected;
    range = std::max({0.02, 8.0 * f.sigma, 2.0 * period_i});
  }
  if (!(std::abs(current.drift) < 0.01)) {  // clocks run within a few hundred ppm of each other
    throw InvalidInput(m.source, value_text(current.drift * 1e6) + " ppm",
                       "the clock fit failed: the drift it finds is implausible (more than 1 %); the traces may "
                       "not overlap in time");
  }
  return current;
}

bool reserved_column(const std::string& name) {
  static const std::set<std::string> reserved = {
      "t_s",   "q1_mm",     "q2_mm",    "q3_mm",    "q4_mm",    "q5_mm",     "q6_mm",     "x_mm",     "y_mm",
      "z_mm",  "rx_deg",    "ry_deg",   "rz_deg",   "dwell_s",  "n_samples", "x_sd_mm",   "y_sd_mm",  "z_sd_mm",
      "rx_sd_deg", "ry_sd_deg", "rz_sd_deg"};
  return reserved.count(name) > 0;
}

}  // namespace

const char* to_string(ClockModel model) {
  switch (model) {
    case ClockModel::offset_and_drift: return "offset_and_drift";
    case ClockModel::offset: return "offset";
    case ClockModel::shared: return "shared";
  }
  return "unknown";
}

ClockModel clock_model_from_string(const std::string& name, const std::string& pointer) {
  if (name == "offset_and_drift") return ClockModel::offset_and_drift;
  if (name == "offset") return ClockModel::offset;
  if (name == "shared") return ClockModel::shared;
  throw InvalidInput(pointer, name, "unknown clock model; known: offset_and_drift, offset, shared");
}

void validate_assembly_options(const AssemblyOptions& o) {
  auto positive = [](double v, const char* pointer, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InvalidInput(pointer, value_text(v), std::string(what) + " must be a finite number > 0");
  };
  auto non_negative = [](double v, const char* pointer) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw InvalidInput(pointer, value_text(v), "must be a finite number >= 0");
  };
  positive(o.still_tolerance_mm, "/still_tolerance_mm", "the still tolerance");
  positive(o.min_dwell_s, "/min_dwell_s", "the minimum dwell");
  positive(o.settle_band_sigma, "/settle_band_sigma", "the settling band");
  non_negative(o.max_clock_offset_s, "/max_clock_offset_s");
  non_negative(o.min_settle_s, "/min_settle_s");
  non_negative(o.end_guard_s, "/end_guard_s");
  non_negative(o.max_spread_mm, "/max_spread_mm");
  non_negative(o.max_creep_mm, "/max_creep_mm");
  if (o.min_samples < 2 || o.min_samples > 1000000) {
    throw InvalidInput("/min_samples", std::to_string(o.min_samples), "must be between 2 and 1000000");
  }
  if (!(o.min_valid_fraction >= 0.0 && o.min_valid_fraction <= 1.0)) {
    throw InvalidInput("/min_valid_fraction", value_text(o.min_valid_fraction), "must be between 0 and 1");
  }
}

std::vector<AssembledStop> detect_stops(const JointTrace& joints, const AssemblyOptions& o) {
  std::vector<AssembledStop> stops;
  const size_t n = joints.time_s.size();
  size_t anchor = 0;
  auto close = [&](size_t a, size_t b) {  // run [a, b)
    if (b - a < 2 || joints.time_s[b - 1] - joints.time_s[a] < o.min_dwell_s) return;
    AssembledStop s;
    s.index = static_cast<int>(stops.size());
    s.start_s = joints.time_s[a];
    s.end_s = joints.time_s[b - 1];
    s.first_line = line_of(joints.line, a);
    s.last_line = line_of(joints.line, b - 1);
    JointVector sum = JointVector::Zero();
    for (size_t i = a; i < b; ++i) sum += joints.q_mm[i];
    s.q_mm = sum / static_cast<double>(b - a);
    stops.push_back(s);
  };
  for (size_t i = 1; i <= n; ++i) {
    if (i == n || (joints.q_mm[i] - joints.q_mm[anchor]).cwiseAbs().maxCoeff() > o.still_tolerance_mm) {
      close(anchor, i);
      anchor = i;
    }
  }
  return stops;
}

AssembledRecording assemble_recording(const JointTrace& joints, const InstrumentTrace& m,
                                      const std::vector<CovariateLog>& logs, const AssemblyOptions& o) {
  validate_assembly_options(o);
  if (joints.time_s.size() < 2) {
    throw InvalidInput(joints.source, std::to_string(joints.time_s.size()) + " samples", "the joint trace has fewer than 2 samples");
  }
  if (m.time_s.size() < 2) {
    throw InvalidInput(m.source, std::to_string(m.time_s.size()) + " samples", "the instrument trace has fewer than 2 samples");
  }
  validate_time(joints.source, joints.time_s, joints.line, joints.q_mm.size(), "joint trace");
  validate_time(m.source, m.time_s, m.line, m.pose.size(), "instrument trace");
  if (m.valid.size() != m.pose.size()) throw InvalidInput(m.source, "", "the instrument trace has inconsistent column lengths");
  std::set<std::string> names;
  auto check_name = [&](const std::string& name, const std::string& source) {
    if (reserved_column(name)) {
      throw InvalidInput(source + ": column " + name, name, "a covariate may not take the name of a recording column");
    }
    if (!names.insert(name).second) {
      throw InvalidInput(source + ": column " + name, name, "the covariate " + name + " is given twice");
    }
  };
  for (const Covariate& c : joints.channels) {
    check_name(c.name, joints.source);
    if (c.values.size() != joints.time_s.size()) throw InvalidInput(joints.source, c.name, "channel length differs from the time column");
  }
  for (const CovariateLog& log : logs) {
    validate_time(log.source, log.time_s, log.line, log.time_s.size(), "covariate log");
    if (log.time_s.empty()) throw InvalidInput(log.source, "0 rows", "the covariate log has no rows");
    for (const Covariate& c : log.columns) {
      check_name(c.name, log.source);
      if (c.values.size() != log.time_s.size()) throw InvalidInput(log.source, c.name, "column length differs from the time column");
    }
  }

  AssembledRecording out;
  AssemblyReport& report = out.report;
  report.joints_source = joints.source;
  report.measurements_source = m.source;
  report.joint_samples = static_cast<int>(joints.time_s.size());
  report.instrument_samples = static_cast<int>(m.time_s.size());
  for (unsigned char v : m.valid) report.instrument_bad_samples += v ? 0 : 1;
  report.joint_period_s = median_interval(joints.time_s);
  report.instrument_period_s = median_interval(m.time_s);

  std::vector<AssembledStop> stops = detect_stops(joints, o);
  if (stops.empty()) {
    const size_t last = joints.time_s.size() - 1;
    throw InvalidInput(joints.line.empty() ? joints.source + ": samples 1-" + std::to_string(last + 1)
                                           : joints.source + ": lines " + std::to_string(line_of(joints.line, 0)) +
                                                 "-" + std::to_string(line_of(joints.line, last)),
                       range_text(joints.time_s),
                       "no stops found: the joints never stayed within +-" + number(o.still_tolerance_mm) +
                           " mm for " + number(o.min_dwell_s) + " s (--still-tolerance-mm, --min-dwell-s)");
  }
  const double noise_mm = instrument_noise_mm(m);
  report.clock = align_clocks(joints, m, stops, o, report.instrument_period_s, noise_mm);
  const ClockFit& clock = report.clock;
  // The mapping's uncertainty at the ends of the trace: the guard before the next move.
  const double span = std::max(std::abs(m.time_s.front() - clock.centre_instrument_s),
                               std::abs(m.time_s.back() - clock.centre_instrument_s));
  const double map_sigma = std::hypot(clock.centre_offset_sigma_s, span * clock.drift_sigma);
  const double guard = o.end_guard_s + 2.0 * report.instrument_period_s + 3.0 * map_sigma;

  // Per stop: samples, settling, mean and spread.
  std::vector<char> computed(stops.size(), 0);
  for (AssembledStop& s : stops) {
    size_t all = 0;
    const std::vector<size_t> window = samples_in(m, clock, s.start_s, s.end_s - guard, true, &all);
    s.bad_samples = static_cast<int>(all - window.size());
    if (all == 0) {
      s.reason = "no instrument samples during the stop (outside the instrument trace or in a gap)";
      continue;
    }
    if (static_cast<double>(window.size()) < o.min_valid_fraction * static_cast<double>(all)) {
      s.reason = "instrument dropout: " + std::to_string(s.bad_samples) + " of " + std::to_string(all) +
                 " samples marked bad";
      continue;
    }
    if (window.size() < 3) {
      s.reason = "too few valid instrument samples (" + std::to_string(window.size()) + ")";
      continue;
    }
    // Settling: after the last sample outside the band around the mean of the stop's second half.
    const size_t half = window.size() / 2;
    // σ from successive differences: a creep or a slow drift does not widen the band.
    Vector3 ref = Vector3::Zero(), var = Vector3::Zero();
    for (size_t k = half; k < window.size(); ++k) ref += m.pose[window[k]].head<3>();
    ref /= static_cast<double>(window.size() - half);
    for (size_t k = half + 1; k < window.size(); ++k) {
      var += (m.pose[window[k]].head<3>() - m.pose[window[k - 1]].head<3>()).cwiseAbs2();
    }
    const Vector3 sigma =
        (var / std::max<double>(1.0, 2.0 * static_cast<double>(window.size() - half - 1))).cwiseSqrt().cwiseMax(1e-6);
    size_t first = 0;
    for (size_t k = 0; k < window.size(); ++k) {
      const Vector3 z = (m.pose[window[k]].head<3>() - ref).cwiseQuotient(sigma);
      if (z.cwiseAbs().maxCoeff() > o.settle_band_sigma) first = k + 1;
    }
    while (first < window.size() && clock.to_controller(m.time_s[window[first]]) < s.start_s + o.min_settle_s) ++first;
    std::vector<size_t> settled(window.begin() + static_cast<std::ptrdiff_t>(first), window.end());
    if (static_cast<int>(settled.size()) < o.min_samples) {
      s.reason = "not settled: " + std::to_string(settled.size()) + " samples after settling, at least " +
                 std::to_string(o.min_samples) + " needed";
      continue;
    }
    s.window_start_s = clock.to_controller(m.time_s[settled.front()]);
    s.window_end_s = clock.to_controller(m.time_s[settled.back()]);
    s.settle_s = s.window_start_s - s.start_s;
    s.samples = static_cast<int>(settled.size());
    Vector6 sum = Vector6::Zero();
    for (size_t n : settled) sum += m.pose[n];
    s.mean = sum / static_cast<double>(settled.size());
    Vector6 sq = Vector6::Zero();
    for (size_t n : settled) sq += (m.pose[n] - s.mean).cwiseAbs2();
    s.sd = (sq / static_cast<double>(settled.size() - 1)).cwiseSqrt();
    // Creep: the straight-line trend of x, y, z over the settled window, as a change across it,
    // with its standard error from the scatter about the line.
    std::vector<double> tw(settled.size());
    double t_mean = 0.0;
    for (size_t k = 0; k < settled.size(); ++k) t_mean += (tw[k] = clock.to_controller(m.time_s[settled[k]]));
    t_mean /= static_cast<double>(settled.size());
    double sxx = 0.0;
    for (double t : tw) sxx += (t - t_mean) * (t - t_mean);
    const double span_s = tw.back() - tw.front();
    s.creep_mm = 0.0;
    s.creep_sigma_mm = 0.0;
    for (int c = 0; c < 3 && sxx > 0.0; ++c) {
      double sxy = 0.0;
      for (size_t k = 0; k < settled.size(); ++k) sxy += (tw[k] - t_mean) * (m.pose[settled[k]][c] - s.mean[c]);
      const double slope = sxy / sxx;
      double ss = 0.0;
      for (size_t k = 0; k < settled.size(); ++k) {
        const double r = m.pose[settled[k]][c] - s.mean[c] - slope * (tw[k] - t_mean);
        ss += r * r;
      }
      const double sigma = std::sqrt(ss / std::max<double>(1.0, static_cast<double>(settled.size()) - 2.0));
      if (std::abs(slope) * span_s > s.creep_mm) {
        s.creep_mm = std::abs(slope) * span_s;
        s.creep_sigma_mm = sigma * span_s / std::sqrt(sxx);
      }
    }
    computed[static_cast<size_t>(s.index)] = 1;
  }
  // Steadiness thresholds relative to the typical stop.
  std::vector<double> sds;
  for (const AssembledStop& s : stops) {
    if (computed[static_cast<size_t>(s.index)]) sds.push_back(std::sqrt(s.sd.head<3>().squaredNorm() / 3.0));
  }
  const double typical_sd = sds.empty() ? 0.0 : median(sds);
  report.max_spread_mm = o.max_spread_mm > 0.0 ? o.max_spread_mm : std::max(3.0 * typical_sd, 1e-6);
  report.max_creep_mm = o.max_creep_mm > 0.0 ? o.max_creep_mm : std::max(typical_sd, 1e-6);
  for (AssembledStop& s : stops) {
    if (!computed[static_cast<size_t>(s.index)]) continue;
    const double sd = std::sqrt(s.sd.head<3>().squaredNorm() / 3.0);
    const double creep_limit = std::max(report.max_creep_mm, 6.0 * s.creep_sigma_mm);
    if (sd > report.max_spread_mm) {
      s.reason = "not steady: spread " + number(sd) + " mm > " + number(report.max_spread_mm) + " mm";
    } else if (s.creep_mm > creep_limit) {
      s.reason = "not steady: creep " + number(s.creep_mm) + " mm > " + number(creep_limit) + " mm";
    } else {
      s.accepted = true;
    }
  }
  // Covariates.
  Recording& rec = out.recording;
  std::vector<Covariate> covariates;
  for (const Covariate& c : joints.channels) covariates.push_back({c.name, {}});
  for (const CovariateLog& log : logs) {
    for (const Covariate& c : log.columns) covariates.push_back({c.name, {}});
  }
  for (const Covariate& c : covariates) report.covariates.push_back(c.name);
  const double t0 = joints.time_s.front();
  // Every stop becomes a row, in order: a rejected one with its pose "not measured" (empty cells),
  // so that the direction of travel and the travel since reversal the diagnosis reads from the
  // order of the rows stay those the machine really went through.
  for (AssembledStop& s : stops) {
    std::vector<double> values;
    const auto a = std::lower_bound(joints.time_s.begin(), joints.time_s.end(), s.start_s) - joints.time_s.begin();
    const auto b = std::upper_bound(joints.time_s.begin(), joints.time_s.end(), s.end_s) - joints.time_s.begin();
    for (const Covariate& c : joints.channels) {
      double sum = 0.0;
      for (auto i = a; i < b; ++i) sum += c.values[static_cast<size_t>(i)];
      values.push_back(sum / static_cast<double>(b - a));
    }
    const double t_mid = s.accepted ? 0.5 * (s.window_start_s + s.window_end_s) : 0.5 * (s.start_s + s.end_s);
    for (const CovariateLog& log : logs) {
      const double t = log.on_instrument_clock ? clock.to_instrument(t_mid) : t_mid;
      const double gap = log.time_s.size() > 1 ? median_interval(log.time_s) : 0.0;
      if (s.accepted && (t < log.time_s.front() - gap || t > log.time_s.back() + gap)) {
        s.accepted = false;
        s.reason = "the log " + log.source + " does not cover the stop (log " + range_text(log.time_s) + ")";
      }
      const auto it = std::upper_bound(log.time_s.begin(), log.time_s.end(), t);
      const size_t j = static_cast<size_t>(it - log.time_s.begin());
      for (const Covariate& c : log.columns) {  // the nearest value outside the log (an unmeasured row)
        if (j == 0) values.push_back(c.values.front());
        else if (j >= log.time_s.size()) values.push_back(c.values.back());
        else {
          const double f = (t - log.time_s[j - 1]) / (log.time_s[j] - log.time_s[j - 1]);
          values.push_back((1.0 - f) * c.values[j - 1] + f * c.values[j]);
        }
      }
    }
    RecordedStop stop;
    stop.q_mm = s.q_mm;
    stop.line = s.first_line;
    StopAveraging avg;
    avg.dwell_s = s.end_s - s.start_s;
    if (s.accepted) {
      stop.measured_pose = s.mean;
      for (int c = 3; c < 6; ++c) stop.measured[c] = m.rotation_measured;
      avg.samples = s.samples;
      avg.sd = s.sd;
      avg.sd_measured = {true, true, true, m.rotation_measured, m.rotation_measured, m.rotation_measured};
    } else {
      stop.measured = {false, false, false, false, false, false};
    }
    rec.stops.push_back(stop);
    rec.time_s.push_back(t_mid - t0);
    rec.averaging.push_back(avg);
    for (size_t c = 0; c < covariates.size(); ++c) covariates[c].values.push_back(values[c]);
  }
  rec.covariates = covariates;
  std::vector<double> settles, noise;
  std::string reasons;
  for (const AssembledStop& s : stops) {
    if (s.accepted) {
      ++report.accepted;
      settles.push_back(s.settle_s);
      noise.push_back(std::sqrt(s.sd.head<3>().squaredNorm() / 3.0));
    } else {
      ++report.rejected;
      if (reasons.size() < 300) reasons += (reasons.empty() ? "" : "; ") + ("stop " + std::to_string(s.index + 1) + ": " + s.reason);
    }
  }
  if (!settles.empty()) {
    report.settle_median_s = median(settles);
    report.settle_max_s = *std::max_element(settles.begin(), settles.end());
    report.instrument_noise_mm = median(noise);
  }
  report.stops = std::move(stops);
  if (report.accepted == 0) {
    throw InvalidInput(m.source, std::to_string(report.rejected) + " stops rejected",
                       "no stop has a steady measurement: " + reasons);
  }
  return out;
}

}  // namespace hexaglide
