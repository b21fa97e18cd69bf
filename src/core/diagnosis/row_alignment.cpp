#include "hexaglide/diagnosis/row_alignment.hpp"

#include <cmath>
#include <limits>

#include "hexaglide/number_text.hpp"

namespace hexaglide {

RowShift find_row_shift(const Recording& recording, const std::vector<Vector3>& predicted, const std::vector<bool>& ok,
                        const RowShiftOptions& o) {
  RowShift best;
  const int n = static_cast<int>(recording.stops.size());
  auto usable = [&](int k) { return k >= 0 && k < n && ok[k] && recording.stops[k].position_measured(); };
  // e0[k]: row k against its own stop; prefix sums of it.
  std::vector<double> e0(n, 0.0), prefix0(n + 1, 0.0);
  std::vector<int> c0(n + 1, 0);
  for (int k = 0; k < n; ++k) {
    const bool u = usable(k);
    if (u) e0[k] = (recording.stops[k].measured_pose.head<3>() - predicted[k]).squaredNorm();
    prefix0[k + 1] = prefix0[k] + e0[k];
    c0[k + 1] = c0[k] + (u ? 1 : 0);
  }
  if (c0[n] < 2 * o.min_rows) {
    best.text = "too few measured rows to search for shifted rows";
    return best;
  }
  double best_cost = prefix0[n];
  for (int s = -o.max_shift_rows; s <= o.max_shift_rows; ++s) {
    if (s == 0) continue;
    // es[k]: row k against stop k − s, where both exist (else the row's own error: no evidence).
    std::vector<double> suffix(n + 1, 0.0);
    std::vector<int> cs(n + 1, 0);
    for (int k = n - 1; k >= 0; --k) {
      const bool u = usable(k) && usable(k - s);
      const double es = u ? (recording.stops[k].measured_pose.head<3>() - predicted[k - s]).squaredNorm() : e0[k];
      suffix[k] = suffix[k + 1] + es;
      cs[k] = cs[k + 1] + (u ? 1 : 0);
    }
    for (int k0 = 0; k0 + o.min_rows <= n; ++k0) {
      if (cs[k0] < o.min_rows) break;
      const double cost = prefix0[k0] + suffix[k0];
      if (!(cost < best_cost)) continue;
      const int rows_after = c0[n] - c0[k0];
      const double recorded = (prefix0[n] - prefix0[k0]) / std::max(1, rows_after);
      const double realigned = suffix[k0] / std::max(1, n - k0);
      const double before = c0[k0] > 0 ? prefix0[k0] / c0[k0] : 0.0;
      if (!(realigned < o.max_error_ratio * recorded)) continue;
      if (c0[k0] > 0 && !(recorded > o.jump_ratio * before)) continue;
      best_cost = cost;
      best.found = true;
      best.shift_rows = s;
      best.from_stop = k0;
      best.rows = n - k0;
      best.recorded_rms_mm = std::sqrt(recorded / 3.0);
      best.realigned_rms_mm = std::sqrt(realigned / 3.0);
      best.before_rms_mm = std::sqrt(before / 3.0);
    }
  }
  if (!best.found) {
    best.text = "no run of rows fits the stops before or after it better than its own (shifts up to " +
                std::to_string(o.max_shift_rows) + " rows searched)";
    return best;
  }
  best.text = "from stop " + std::to_string(best.from_stop + 1) + " on, each row holds the measurement of the stop " +
              std::to_string(std::abs(best.shift_rows)) + (std::abs(best.shift_rows) == 1 ? " row " : " rows ") +
              (best.shift_rows > 0 ? "earlier" : "later") + ": the nominal residual of those " +
              std::to_string(best.rows) + " rows is " + format_number("%.4g", 1000.0 * best.recorded_rms_mm) +
              " um as recorded and " + format_number("%.4g", 1000.0 * best.realigned_rms_mm) +
              " um realigned (rows before: " + format_number("%.4g um", 1000.0 * best.before_rms_mm) + ")";
  return best;
}

Recording realign_rows(const Recording& recording, const RowShift& shift) {
  Recording out = recording;
  if (!shift.found) return out;
  const int n = static_cast<int>(recording.stops.size());
  for (int j = shift.from_stop; j < n; ++j) {
    const int source = j + shift.shift_rows;
    RecordedStop& stop = out.stops[j];
    if (source >= shift.from_stop && source < n) {
      stop.measured_pose = recording.stops[source].measured_pose;
      stop.measured = recording.stops[source].measured;
      if (!recording.averaging.empty()) out.averaging[j] = recording.averaging[source];
    } else {
      stop.measured = {false, false, false, false, false, false};
    }
  }
  return out;
}

}  // namespace hexaglide
