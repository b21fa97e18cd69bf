// Is a residual noise? Tests of what remains after a stage against every signal of the recording.
#pragma once

#include <string>
#include <vector>

#include "hexaglide/diagnosis/physics_effects.hpp"

namespace hexaglide {

// Signal families (what predicts a residual): "time", "joint", "direction", "reversal_travel",
// "screw_phase", "temperature", "load", "pose", "order", "velocity", "covariate".
// The tested signals per family: time — t_s (binned) and the strongest harmonic of t (a
// periodogram); joint — q1..q6; direction — each leg's direction of travel, the direction within
// bins of that leg's travel (a dead band that changes along the screw), and the sign of each
// commanded pose move component; reversal_travel — each leg's travel since reversal, alone and by
// direction; screw_phase — the strongest period of each leg's q; velocity — each leg's last move;
// pose — the commanded pose; load, temperature, covariate — the covariates and their lags; order —
// stop index and the lag-1 autocorrelation. Interactions (family "direction"): each leg's
// direction of travel × each covariate, × time and × the leg's axial force ("direction_x_load_N",
// ...), each pose-move sign × each covariate, × time and × each other pose-move sign
// ("pose_move_sign_x_x_pose_move_sign_ry"), each tested beyond both main effects (the cell means
// of sign × quantile bins against the additive fit), so that a residual neither signal predicts
// alone is still found and named by the pair. Continuous interactions (the covariate's or
// time's family, else "pose"): 4 × 4 quantile cells of pose × pose, pose × each covariate and
// time, each leg's q × each covariate and time, covariate × covariate and × time
// ("x_mm_x_load_N"), beyond both main effects; the last commanded move of each pose component ×
// each covariate, time and the stop index ("last_move_x_x_temp_C", the other signal's family: a
// reading that holds a part of the last move which changes with that signal). Nearest neighbours ("knn_<signal>", the signal's
// family): the odd-ranked valid stops predicted by their 10 nearest even-ranked ones in one
// continuous signal (q, pose, time, covariates), and in the pair of signals that predicts best
// within the even half ("knn_x_mm_x_load_N"); the F test of y on that prediction on the odd half
// is exact under noise (the prediction uses the other half only).
struct StructureTest {
  std::string series;  // "leg 3" (its equivalent joint residual) or "x", "y", "z" (position residual)
  int leg = -1;        // 0-based for a leg series, −1 for a position component
  int component = -1;  // 0..2 for a position component, 3..5 for a rotation one, −1 for a leg
  std::string signal;  // e.g. "t_s", "q2_mm", "direction_of_travel", "screw_phase_5.02mm", "temp_C"
  std::string family;
  // −log10 of the p-value of "the residual does not depend on the signal" (binned one-way
  // analysis of variance with quantile bins; for screw phase a sine–cosine regression at the
  // period; for order the lag-1 autocorrelation in execution order).
  double score = 0.0;
  double effect_size = 0.0;  // η = sqrt(between-bin / total sum of squares), or |r|
  double period_mm = 0.0;    // screw phase: the period
  double period_s = 0.0;     // harmonic of time: the period
  // How many tests this one stands for: the frequencies a periodogram scanned to find its peak
  // (1 for a single test). The ranking compares tests by score − log10(scanned), the p-value
  // Bonferroni-corrected for its own scan, so that a scan's best of many frequencies does not
  // outrank a single test that predicts the residual as well.
  int scanned = 1;
  double ranking_score() const;
};

struct StructureOptions {
  int bins = 8;
  // Family-wise false-alarm probability over all tests (Bonferroni): a test is significant when
  // score > −log10(alpha / test_count).
  double alpha = 0.01;
  // Screw phase: periods scanned from min to max (frequency grid with step 1/(4·joint span)).
  double min_period_mm = 1.5;
  double max_period_mm = 60.0;
  // Harmonics of time: periods scanned from min_period_steps × the median time between stops to
  // the span of the recording.
  double min_period_steps = 10.0;
};

struct ResidualStructure {
  std::vector<StructureTest> tests;  // every test, highest ranking_score() first
  int test_count = 0;
  double threshold_score = 0.0;
  // A test is significant when its score (−log10 p) exceeds threshold_score, the Bonferroni bound
  // over every test and every scanned frequency.
  bool structure_found() const;
  // The significant tests, best ranked first, at most one per (series, family).
  std::vector<StructureTest> significant() const;
};

// residual: per stop the position residual (x, y, z mm) with position_valid; joint_residual:
// per stop the equivalent joint residual (mm) with joint_valid (may be all false);
// rotation_residual (optional): per stop the rotation residual (rx, ry, rz rad) with
// rotation_valid, tested as the series "rx", "ry", "rz" (components 3..5).
ResidualStructure test_residual_structure(const EffectSignals& signals, const std::vector<Vector3>& residual,
                                          const std::vector<bool>& position_valid,
                                          const std::vector<JointVector>& joint_residual,
                                          const std::vector<bool>& joint_valid, const StructureOptions& options = {},
                                          const std::vector<Vector3>* rotation_residual = nullptr,
                                          const std::vector<bool>* rotation_valid = nullptr);

// The strongest period of y against q by a sine–cosine regression scanned over frequencies from
// 1/max_period to 1/min_period in steps of 1/(4·span of q), refined by golden section:
// returns the period (mm) and the −log10 p of its F statistic (not corrected for the scan).
struct PeriodPeak {
  double period_mm = 0.0;
  double score = 0.0;
  double effect_size = 0.0;
  int frequencies_scanned = 0;
};
PeriodPeak strongest_period(const std::vector<double>& q_mm, const std::vector<double>& y,
                            const std::vector<bool>& valid, double min_period_mm, double max_period_mm);
// strongest_period of several series against one q at the same valid stops, in one pass over
// the stops per frequency (the phases and the design's sums are shared): the same peaks, to the
// bit, as one call per series.
std::vector<PeriodPeak> strongest_periods(const std::vector<double>& q_mm, const std::vector<const std::vector<double>*>& ys,
                                          const std::vector<bool>& valid, double min_period_mm, double max_period_mm);

// −log10 of the upper tail of a χ² distribution with `dof` degrees of freedom at x.
double chi_square_tail_score(double x, double dof);

// The family a signal or covariate name belongs to ("temp_C" → "temperature", "load_N" → "load").
std::string covariate_family(const std::string& name);

}  // namespace hexaglide
