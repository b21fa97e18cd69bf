// Forward selection of physics-effect terms, scored on held-out stops and by an information criterion.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "hexaglide/diagnosis/calibration.hpp"

namespace hexaglide {

struct SelectionOptions {
  // A term is kept only if all three hold: the training BIC falls by at least min_bic_decrease;
  // the held-out squared error falls by at least min_heldout_z standard errors (paired over the
  // held-out stops); and the held-out RMS falls by at least min_heldout_improvement. Where the
  // rotation was measured the held-out error is position and rotation together
  // (ModelEvaluation::weighted_squared_error_mm2), so a rotation-only effect can be judged.
  double min_bic_decrease = 10.0;
  double min_heldout_z = 3.0;
  double min_heldout_improvement = 0.01;
  int max_effects = 5;  // rounds of the selection
  // Candidate effects; empty: the whole library. Effects not applicable to the recording are
  // skipped and listed in SelectionResult::skipped.
  std::vector<const PhysicsEffect*> effects;
  // Discovered candidates (the discovery dictionary), screened with the library each round. A
  // discovered term is preferred over the best library candidate only if its screening BIC is
  // lower by at least library_preference (the known physics first).
  std::vector<std::shared_ptr<const PhysicsEffect>> discovered;
  double library_preference = 10.0;
};

// One step of the selection: the best screened candidate (an effect on a set of legs), refitted
// and judged.
struct SelectionStep {
  const PhysicsEffect* effect = nullptr;  // at its fitted constant (kept alive by SelectionResult::owned)
  std::vector<int> legs;  // 0-based, ascending; empty for an effect whose site is not one leg
  double screening_bic_change = 0.0;  // linearised at the previous model
  double bic_change = 0.0;            // after the nonlinear refit on the training stops (NaN: not refitted)
  double heldout_rms_before_mm = 0.0;
  double heldout_rms_after_mm = 0.0;
  double heldout_z = 0.0;  // NaN: not refitted
  bool accepted = false;
  std::string reason;
  // The best candidate of another effect in the same round: the runner-up explanation.
  const PhysicsEffect* runner_up = nullptr;
  std::vector<int> runner_up_legs;
  double runner_up_bic_change = 0.0;  // its screening BIC change (NaN if none)
};

struct SelectionResult {
  std::vector<EffectTerm> terms;  // the kept terms, in the order they were added
  CalibrationFit fit;             // training fit of the kept model
  ModelEvaluation heldout;        // its prediction of the held-out stops
  std::vector<SelectionStep> steps;
  std::vector<std::string> skipped;  // "compliance: the recording has no load_N column"
  // Effects made during the selection (fitted constants) that steps and terms point to.
  std::vector<std::shared_ptr<const PhysicsEffect>> owned;
  bool cancelled = false;
};

// Text of a candidate: "backlash on legs 1,3", "bar_growth_with_temp (geometry)".
std::string candidate_text(const PhysicsEffect* effect, const std::vector<int>& legs);

// Progress: (fraction done in 0..1, stage text); returning false cancels (result.cancelled).
using SelectionProgress = std::function<bool(double, const std::string&)>;

// Greedy forward selection over effects, each on a set of legs. Each round screens, for every
// effect not yet in the model, all 63 sets of legs by the linearised BIC change (the effect's
// columns projected off the current model's Jacobian, so that legs whose joint errors look alike
// in the measurements are judged together rather than one at a time), refits the best candidate
// by Levenberg–Marquardt on the training stops and keeps it only if the criteria of
// SelectionOptions hold on the training BIC and on the held-out stops; the first rejection ends
// the selection. start/start_heldout: the geometry-only training fit and its held-out evaluation.
SelectionResult select_effects(CalibrationProblem& problem, const CalibrationFit& start,
                               const ModelEvaluation& start_heldout, const std::vector<int>& training,
                               const std::vector<int>& heldout, const SelectionOptions& options,
                               const SelectionProgress& progress = nullptr);

// The paired z statistic of the per-stop squared error reduction from `before` to `after` (same
// stops; the weighted position-and-rotation error where both evaluations have it, else the
// position error): mean(d) / (sd(d)/sqrt(m)); 0 with fewer than two stops.
double heldout_improvement_z(const ModelEvaluation& before, const ModelEvaluation& after);

}  // namespace hexaglide
