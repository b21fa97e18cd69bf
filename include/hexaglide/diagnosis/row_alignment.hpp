// Rows of a recording whose measurement belongs to another stop (a dropped or doubled instrument trigger).
#pragma once

#include <string>
#include <vector>

#include "hexaglide/diagnosis/recording.hpp"

namespace hexaglide {

struct RowShiftOptions {
  int max_shift_rows = 3;  // shifts of ±1 .. ±max_shift_rows are searched
  int min_rows = 10;       // a shifted run of fewer rows is not reported
  // The realigned rows' squared error must be below this fraction of the recorded rows' (mean
  // over the shifted run), and the recorded rows' error there at least jump_ratio times that of
  // the rows before the run: a misalignment moves a row by a whole move between stops, far more
  // than any error of the model.
  double max_error_ratio = 0.25;
  double jump_ratio = 4.0;
};

// From `from_stop` (0-based) to the end, row k holds the measurement of stop k − shift_rows.
struct RowShift {
  bool found = false;
  int shift_rows = 0;
  int from_stop = 0;
  int rows = 0;                      // rows from from_stop to the end
  double recorded_rms_mm = 0.0;      // RMS per coordinate over those rows of measured − predicted, as recorded
  double realigned_rms_mm = 0.0;     // the same with each row given to the stop it belongs to
  double before_rms_mm = 0.0;        // over the rows before from_stop
  std::string text;                  // one sentence: what was found, or why nothing
};

// Searches every shift s in ±1..±max_shift_rows and every start k0 for the split that minimises
// Σ_{k<k0} |m_k − p_k|² + Σ_{k≥k0} |m_k − p_{k−s}|² (m the measured position, p the predicted
// one: the nominal geometry's FK of the commanded joints), by cumulative sums (O(n) per shift).
// predicted_B_mm: per stop; predicted_ok: where the prediction converged.
RowShift find_row_shift(const Recording& recording, const std::vector<Vector3>& predicted_B_mm,
                        const std::vector<bool>& predicted_ok, const RowShiftOptions& options = {});

// The recording with each measurement given to the stop it belongs to: for k ≥ from_stop, stop k
// takes row k + shift_rows's measurement (its averaging too), and stops whose measurement is not
// in the recording are marked unmeasured. Commanded joints, times and covariates are unchanged.
Recording realign_rows(const Recording& recording, const RowShift& shift);

}  // namespace hexaglide
