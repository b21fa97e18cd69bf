#include "hexaglide/diagnosis/noise_floor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "hexaglide/number_text.hpp"
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kChi2OneMedian = 0.45493642311957;

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  return v[mid];
}

}  // namespace

void validate_measurement_noise(double v, const std::string& pointer) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    throw InvalidInput(pointer, format_number("%g", v), "must be a finite number >= 0 (mm, 1 sigma per coordinate; 0: not declared)");
  }
}

double difference_noise_estimate(const std::vector<JointVector>& q_mm, const std::vector<double>& time_s,
                                 const std::vector<Vector3>& residual, const std::vector<bool>& valid,
                                 int neighbours, int* used) {
  std::vector<int> stops;
  for (size_t k = 0; k < q_mm.size(); ++k) {
    if (valid[k]) stops.push_back(static_cast<int>(k));
  }
  const int n = static_cast<int>(stops.size());
  const int k_nn = std::max(1, neighbours);
  if (used) *used = 0;
  if (n < k_nn + 2) return kNaN;
  // Scales: the spans of the joint travels (pooled) and of the time.
  double q_span = 0.0;
  for (int i = 0; i < kLegCount; ++i) {
    double lo = q_mm[stops[0]][i], hi = lo;
    for (int s : stops) {
      lo = std::min(lo, q_mm[s][i]);
      hi = std::max(hi, q_mm[s][i]);
    }
    q_span = std::max(q_span, hi - lo);
  }
  q_span = std::max(q_span, 1e-9);
  const bool timed = time_s.size() == q_mm.size();
  double t_span = 1.0;
  if (timed) {
    double lo = time_s[stops[0]], hi = lo;
    for (int s : stops) {
      lo = std::min(lo, time_s[s]);
      hi = std::max(hi, time_s[s]);
    }
    t_span = std::max(hi - lo, 1e-9);
  }
  std::vector<double> e2[3];
  std::vector<std::pair<double, int>> best;
  for (int a = 0; a < n; ++a) {
    best.clear();
    const int sa = stops[a];
    for (int b = 0; b < n; ++b) {
      if (b == a) continue;
      const int sb = stops[b];
      double d = (q_mm[sa] - q_mm[sb]).squaredNorm() / (q_span * q_span);
      if (timed) d += std::pow((time_s[sa] - time_s[sb]) / t_span, 2);
      if (static_cast<int>(best.size()) < k_nn) {
        best.emplace_back(d, sb);
        std::push_heap(best.begin(), best.end());
      } else if (d < best.front().first) {
        std::pop_heap(best.begin(), best.end());
        best.back() = {d, sb};
        std::push_heap(best.begin(), best.end());
      }
    }
    Vector3 mean = Vector3::Zero();
    for (const auto& [d, sb] : best) mean += residual[sb];
    mean /= static_cast<double>(best.size());
    const Vector3 e = residual[sa] - mean;
    for (int c = 0; c < 3; ++c) e2[c].push_back(e[c] * e[c]);
  }
  double pooled = 0.0;
  for (int c = 0; c < 3; ++c) pooled += median(e2[c]) / (kChi2OneMedian * (1.0 + 1.0 / k_nn));
  if (used) *used = n;
  return std::sqrt(pooled / 3.0);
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

NoiseFloor estimate_noise_floor(const Recording& recording, const MotionHistory& history,
                                const std::vector<Vector3>& residual, const std::vector<bool>& valid,
                                const NoiseFloorOptions& options) {
  validate_measurement_noise(options.declared_position_mm);
  NoiseFloor f;
  f.declared_mm = options.declared_position_mm > 0.0 ? options.declared_position_mm : kNaN;
  f.repeated_stops_mm = repeated_stops_noise_estimate(recording, history, options.repeat_tolerance_mm,
                                                      &f.repeated_groups, &f.repeated_dof);
  std::vector<JointVector> q(recording.stops.size());
  for (size_t k = 0; k < q.size(); ++k) q[k] = recording.stops[k].q_mm;
  f.difference_mm = difference_noise_estimate(q, recording.time_s, residual, valid, options.neighbours,
                                              &f.difference_stops);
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
    f.text = "differences between each stop and its " + std::to_string(std::max(1, options.neighbours)) +
             " nearest stops in joint travel and time (" + std::to_string(f.difference_stops) + " stops): " +
             format_number("%.2f um", 1000.0 * f.position_mm);
  }
  std::string others;
  if (f.method != "repeated_stops" && std::isfinite(f.repeated_stops_mm)) {
    others += "repeated stops " + format_number("%.2f um", 1000.0 * f.repeated_stops_mm) + " (" +
              std::to_string(f.repeated_dof) + " dof)";
  }
  if (f.method != "difference" && std::isfinite(f.difference_mm)) {
    others += std::string(others.empty() ? "" : ", ") + "difference " + format_number("%.2f um", 1000.0 * f.difference_mm);
  }
  if (!others.empty()) f.text += "; other estimates: " + others;
  return f;
}

void refine_noise_floor(NoiseFloor& f, const Recording& recording, const std::vector<Vector3>& residual,
                        const std::vector<bool>& valid, const NoiseFloorOptions& options) {
  std::vector<JointVector> q(recording.stops.size());
  for (size_t k = 0; k < q.size(); ++k) q[k] = recording.stops[k].q_mm;
  f.difference_final_mm = difference_noise_estimate(q, recording.time_s, residual, valid, options.neighbours);
  if (f.method != "difference" || !std::isfinite(f.difference_final_mm)) return;
  if (!(f.difference_final_mm < f.position_mm)) {
    f.text += "; on the final model's residual " + format_number("%.2f um", 1000.0 * f.difference_final_mm);
    return;
  }
  f.text = "differences between each stop and its " + std::to_string(std::max(1, options.neighbours)) +
           " nearest stops in joint travel and time, on the final model's residual (" +
           std::to_string(f.difference_stops) + " stops): " + format_number("%.2f um", 1000.0 * f.difference_final_mm) +
           "; on the geometry-only residual " + format_number("%.2f um", 1000.0 * f.position_mm) +
           (std::isfinite(f.repeated_stops_mm) ? "; repeated stops " + format_number("%.2f um", 1000.0 * f.repeated_stops_mm) : "");
  f.position_mm = f.difference_final_mm;
}

void estimate_rotation_noise_floor(NoiseFloor& f, const Recording& recording, const MotionHistory& history,
                                   const std::vector<Vector3>& residual, const std::vector<bool>& valid,
                                   const NoiseFloorOptions& options) {
  bool any = false;
  for (bool v : valid) any = any || v;
  if (!any) return;
  int groups = 0, dof = 0;
  f.rotation_repeated_stops_deg =
      kDegPerRad * repeated_stops_noise_estimate(recording, history, options.repeat_tolerance_mm, &groups, &dof, 3);
  std::vector<JointVector> q(recording.stops.size());
  for (size_t k = 0; k < q.size(); ++k) q[k] = recording.stops[k].q_mm;
  f.rotation_difference_deg = kDegPerRad * difference_noise_estimate(q, recording.time_s, residual, valid, options.neighbours);
  if (std::isfinite(f.rotation_repeated_stops_deg) && dof >= options.min_repeated_dof) {
    f.rotation_deg = f.rotation_repeated_stops_deg;
    f.rotation_method = "repeated_stops";
  } else if (std::isfinite(f.rotation_difference_deg)) {
    f.rotation_deg = f.rotation_difference_deg;
    f.rotation_method = "difference";
  } else {
    return;
  }
  f.text += "; rotation floor " + format_number("%.5f deg", f.rotation_deg) + " (" + f.rotation_method + ")";
}

void refine_rotation_noise_floor(NoiseFloor& f, const Recording& recording, const std::vector<Vector3>& residual,
                                 const std::vector<bool>& valid, const NoiseFloorOptions& options) {
  if (f.rotation_method.empty()) return;
  std::vector<JointVector> q(recording.stops.size());
  for (size_t k = 0; k < q.size(); ++k) q[k] = recording.stops[k].q_mm;
  f.rotation_difference_final_deg =
      kDegPerRad * difference_noise_estimate(q, recording.time_s, residual, valid, options.neighbours);
  if (f.rotation_method != "difference" || !std::isfinite(f.rotation_difference_final_deg) ||
      !(f.rotation_difference_final_deg < f.rotation_deg)) {
    return;
  }
  f.text += "; rotation floor on the final model's residual " + format_number("%.5f deg", f.rotation_difference_final_deg);
  f.rotation_deg = f.rotation_difference_final_deg;
}

}  // namespace hexaglide
