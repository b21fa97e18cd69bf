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
  // Candidates refitted in one round: when the best screened one fails the training BIC or the
  // held-out rule, the next best of another effect (by screening BIC, each lowering it by
  // min_bic_decrease) is tried, up to this many; the round ends the selection only when every
  // one tried fails. (A form that correlates with the truth on the training stops, such as a
  // direction term where the direction of travel follows the position on random stops, can
  // screen best and fail on the held-out stops.)
  int candidates_per_round = 3;
  // Candidate effects; empty: the whole library. Effects not applicable to the recording are
  // skipped and listed in SelectionResult::skipped.
  std::vector<const PhysicsEffect*> effects;
  // Discovered candidates (the discovery dictionary), screened with the library each round. A
  // discovered term is preferred over the best library candidate only if its screening BIC is
  // lower by at least library_preference (the known physics first).
  std::vector<std::shared_ptr<const PhysicsEffect>> discovered;
  double library_preference = 10.0;
  // decide_rival_readings: a discovered rival replaces a kept library effect only if its paired
  // held-out z against it is at least this (and the held-out RMS falls by min_heldout_improvement).
  // Lower than min_heldout_z: two readings that both passed the selection's screening are
  // compared, not a term added among dozens of candidates.
  double rival_min_heldout_z = 2.0;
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
  // The best-screened discovered candidate of the round (its family, before its constant was
  // fitted), or nullptr: a kept library effect is weighed against it (decide_rival_readings).
  const PhysicsEffect* discovered_rival = nullptr;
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

// The effects of a model's terms, each once, in the order of their first term.
std::vector<const PhysicsEffect*> distinct_effects(const std::vector<EffectTerm>& terms);

// Text of a candidate: "backlash on legs 1,3", "bar_growth_with_temp (geometry)".
std::string candidate_text(const PhysicsEffect* effect, const std::vector<int>& legs);

// Progress: (fraction done in 0..1, stage text); returning false cancels (result.cancelled).
using SelectionProgress = std::function<bool(double, const std::string&)>;

// Greedy forward selection over effects, each on a set of legs. Each round screens, for every
// effect not yet in the model, all 63 sets of legs by the linearised BIC change (the effect's
// columns projected off the current model's Jacobian, so that legs whose joint errors look alike
// in the measurements are judged together rather than one at a time), refits the best candidate
// by Levenberg–Marquardt on the training stops and keeps it only if the criteria of
// SelectionOptions hold on the training BIC and on the held-out stops; a rejected candidate is
// followed by the next best screened (SelectionOptions::candidates_per_round), and a round in
// which every one tried is rejected ends the selection. start/start_heldout: the geometry-only
// training fit and its held-out evaluation.
SelectionResult select_effects(CalibrationProblem& problem, const CalibrationFit& start,
                               const ModelEvaluation& start_heldout, const std::vector<int>& training,
                               const std::vector<int>& heldout, const SelectionOptions& options,
                               const SelectionProgress& progress = nullptr);

// A kept effect with a fitted constant (a lead, a time constant, a lag, a break), decided again
// once the other terms exist: its constant and legs were chosen on the residual of the model it
// joined, where effects found later still sat (a lead scanned beside an unmodelled warm-up comes
// out 6 % long and spreads over a second leg). Each such effect's family (the library's of its
// name, else `dictionary`'s) is screened again (its constant and legs) on the model without it,
// refitted in its place, and replaces it when the training BIC falls by min_bic_decrease and the
// held-out RMS (position and rotation weighted) falls. `rescan` (may be empty) is called with the
// model without it before its family is screened (the scans a library family reads, such as the
// residual's periods along q, are then those of what the other terms leave, the effect itself
// present), and with the final model at the end. Each replacement appends a step (its runner_up:
// the former reading); returns the number replaced.
using ResidualScan = std::function<void(const CalibratedModel&)>;
int redecide_kept_constants(CalibrationProblem& problem, SelectionResult& selection,
                            const std::vector<std::shared_ptr<const PhysicsEffect>>& dictionary,
                            const std::vector<int>& training, const std::vector<int>& heldout,
                            const SelectionOptions& options, const ResidualScan& rescan = nullptr);

// The selection's rounds again from a settled model (every kept term present), over the library
// and `dictionary` (a discovery dictionary built on that model's residual: its scanned periods,
// change points and local shapes are those of what the kept terms leave, not of the geometry-only
// residual, where the largest effect hides the others' constants). An effect whose name is already
// in the model is not screened again (its legs and constant were decided by the passes after the
// selection). Up to max_effects minus the effects kept rounds, each judged by select_effects' rule;
// `selection` is updated in place; returns the number of effects added.
int extend_selection(CalibrationProblem& problem, SelectionResult& selection,
                     const std::vector<std::shared_ptr<const PhysicsEffect>>& dictionary,
                     const std::vector<int>& training, const std::vector<int>& heldout,
                     const SelectionOptions& options);

// Backward pruning of a forward selection: every kept effect is refitted out of the model on the
// training stops, the one that earns least first; it is removed (and a step saying why appended
// to selection.steps) when the training BIC rises by less than min_bic_decrease without it or
// the held-out error does not rise without it. A term kept early can become redundant once later
// terms explain the same residual better (a per-leg cubic on six legs, then one common cubic).
void prune_selection(CalibrationProblem& problem, SelectionResult& selection, const std::vector<int>& training,
                     const std::vector<int>& heldout, const SelectionOptions& options);

// The site decision between rival readings of one residual (PhysicsEffect::rival_group). For
// every kept effect with a group, the model without it is refitted on the training stops and
// every other candidate of the group is screened there (its legs and constant as the selection
// would choose them); of those that lower the BIC by min_bic_decrease, the four best screened are
// fitted in the kept one's place and judged on the held-out stops (the weighted position and rotation error). Then:
//  - a kept per-leg effect is screened again for its legs with the other kept terms in the model
//    (its legs were chosen before they were), and that reading competes as a rival;
//  - a kept library effect is weighed against its group and against the best-screened discovered
//    candidate of the round that kept it (SelectionStep::discovered_rival, whatever its group). It
//    stays (on the legs the generic rule below picks among its readings) unless a discovered rival
//    predicts the held-out stops significantly better (rival_min_heldout_z and
//    min_heldout_improvement): a richer form of the same physics (a dead band that changes along
//    the travel against a constant backlash; an instrument drift against a screw's thermal growth)
//    takes the finding, the library effect becoming its runner-up; or reads another signal family
//    and explains them as well (held-out RMS within 0.5 %) with no more parameters at the same
//    site, fewer at another (coefficients plus PhysicsEffect::constant_count): the library label is not
//    claimed for an effect a discovered form of another signal explains as well (a lead step
//    along one screw, a function of the travel, read as lead_periodic, a function of the screw
//    phase). A discovered reading of the library effect's own family (the same physics in another
//    form), or at another site with as many parameters (the site question), must be significantly
//    better;
//  - a library effect kept on one leg is also weighed against its response read along every other
//    signal of that leg correlated with it (leg_signal_readings: the leg's accumulated travel, time,
//    temperature, load, each linear from the first stop, one coefficient). These are decided on the
//    held-out stops as the site decision decides (signal_told): the reading better by
//    rival_min_heldout_z paired standard errors and 0.5 % of the RMS, and not worse on the
//    training stops by min_bic_decrease, takes the finding (a discovered reading: the library effect its runner-up); a
//    library reading that is not beaten and does not beat the best such reading is a tie, reported
//    as one in the evidence ("a tie between signals", that reading the runner-up): the library name
//    stays, not proven. The parameter count does not decide between signals (the label tie below
//    does not apply to them): a library response and a linear one along another signal have equal
//    coefficients;
//  - a kept discovered term is also weighed against every candidate of its signal family at
//    another site, against its fitted response read at the other sites (site_readings) and, for
//    a pose term, against its signal read at the bars (signal_site_readings); then the general
//    site decision (decide_site) picks: the lowest held-out RMS, readings it does not beat
//    significantly (paired z below rival_min_heldout_z, or within 0.5 %) tied with it, among the
//    tied the one with fewer coefficients, then the one whose calibrated geometry departs less
//    from the nominal (a library rival is thus kept over a discovered term it ties with).
//  A winner tied with its runner-up at another site is reported with site_distinguishable false:
//  the recording cannot tell the sites apart and the site is not claimed.
// `selection` is updated in place (terms, fit, held-out evaluation; effects made at a fitted
// constant go into owned). Returns, for each decided effect in the final model, the runner-up's
// text and the evidence between them.
struct RivalReading {
  const PhysicsEffect* kept = nullptr;
  std::string runner_up;
  std::string evidence;
  // False when the kept reading and its runner-up act at different sites and the held-out stops
  // cannot tell them apart (SiteDecision::tie): the finding then says the site is not known.
  bool site_distinguishable = true;
  ModelSite tied_site = ModelSite::leg;  // the runner-up's site when not distinguishable
};

// One reading of a residual in the site decision: its per-stop held-out error (the judged error
// of ModelEvaluation: position and rotation weighted where both were measured), its parameter
// count (coefficients and constants) and its site.
struct ReadingScore {
  std::vector<double> heldout_squared_error;  // one value per held-out stop, the same stops for every reading
  int parameters = 0;
  ModelSite site = ModelSite::leg;
  double training_bic = 0.0;  // the refitted training information criterion (equal counts among tied readings)
};

// The decision between readings (decide_site): the lowest held-out RMS is best; a reading the best
// is not significantly better than (paired z over the held-out stops below min_z, or an RMS within
// min_relative of it) is tied with it; among tied readings the one with fewer parameters wins, at
// equal counts the one with the lower training information criterion (the training stops' evidence
// where the held-out stops have none), then the lower held-out RMS. The runner-up is the best other reading. tie: the winner and its runner-up are
// tied (neither is significantly better: |z| < min_z or the RMS within min_relative);
// sites_distinguishable is false when they are tied and act at different sites.
struct SiteDecision {
  int winner = -1;     // index into the readings (-1: none)
  int runner_up = -1;  // -1: a single reading
  double z = 0.0;      // paired z of the runner-up's squared error over the winner's (positive: the winner predicts better)
  bool tie = false;
  bool sites_distinguishable = true;
};
double heldout_paired_z(const std::vector<double>& before, const std::vector<double>& after);
// Between a library reading and a reading of the same leg along another signal (equal counts):
// decide_site on the two, +1 when `other` predicts the held-out stops better, -1 when the library
// reading does, 0 for a tie: neither better by rival_min_heldout_z paired standard errors and by
// more than 0.5 % of the RMS, or the one the held-out stops prefer has a training information
// criterion higher by min_bic_decrease (the training stops say the opposite: a lagged temperature
// that fits the training stops far better than a line in time, which extrapolates better). The RMS
// margin matters: two readings along signals that grow together differ little at every stop, and
// their paired z then scatters over about +-4 where neither is true (measured on synthesized
// recordings; docs/diagnosis.md, round 9).
int signal_told(const ModelEvaluation& library, double library_training_bic, const ModelEvaluation& other,
                double other_training_bic, const SelectionOptions& options);
SiteDecision decide_site(const std::vector<ReadingScore>& readings, double min_z, double min_relative);
std::vector<RivalReading> decide_rival_readings(CalibrationProblem& problem, SelectionResult& selection,
                                                const std::vector<const PhysicsEffect*>& candidates,
                                                const std::vector<int>& training, const std::vector<int>& heldout,
                                                const SelectionOptions& options);

// A library per-leg effect kept on kSharedMinLegs (4) legs or more with alike coefficients (for
// each of its parameters one sign on every leg, a spread over the legs of at most half the mean's
// magnitude) is one signal read leg by leg: the model without it is refitted and the three best
// screened candidates of a shared site (all legs in common, the geometry, the platform, the
// measurement) are fitted in its place, each also with the library effect screened again for its
// legs beside it (one leg's library effect plus a shared reading). The library reading stays
// unless a rival predicts the held-out stops significantly better (rival_min_heldout_z and
// min_heldout_improvement) or as well (not significantly worse: decide_site's tie) with fewer coefficients; among
// those the lowest held-out RMS wins, ties (0.5 %) going to fewer coefficients. The loser is the
// runner-up.
// The family rule: a library per-leg effect on two legs or more (coefficients not alike on four)
// is weighed against the shared readings of its own signal family: the dictionary's candidates of
// that family at a shared site and its own basis series read at the shared sites
// (leg_response_site_readings), each fitted in its place and also with the library effect screened
// again beside it on fewer legs (that pair only where each of the two earns its place beside the
// other, earns_its_place). decide_site picks among the library reading and its rivals (parameters:
// coefficients plus each effect's constants once); a tie between the winner and its runner-up is
// said in the evidence. `selection` is updated in place as by decide_rival_readings.
std::vector<RivalReading> decide_shared_readings(CalibrationProblem& problem, SelectionResult& selection,
                                                 const std::vector<const PhysicsEffect*>& candidates,
                                                 const std::vector<int>& training, const std::vector<int>& heldout,
                                                 const SelectionOptions& options);

// The discovered per-leg terms of the model, when they act on two legs or more, are one reading
// leg by leg of what may be a single shared effect (a step of the instrument's frame reaches every
// leg at once through the geometry, and per-leg steps at its onset on several legs mimic it; a
// library effect on one of those legs is then read inside them). The model without all of them is
// refitted, the three best screened candidates of a shared site (all legs in common, the geometry,
// the platform, the measurement) are fitted in their place, each also with the best library
// per-leg effect screened beside it (its legs as the screening picks them) where that effect earns
// its place against the shared reading alone (rival_min_heldout_z and min_heldout_improvement). The per-leg terms stay
// unless such a reading predicts the held-out stops significantly better (rival_min_heldout_z and
// min_heldout_improvement) or as well (decide_site's tie) with fewer parameters (coefficients,
// and each effect's constants once); among those the lowest held-out RMS wins, ties (0.5 %) going
// to fewer parameters. The per-leg terms are the runner-up of every effect the winner brings in.
std::vector<RivalReading> decide_leg_terms_as_one_reading(CalibrationProblem& problem, SelectionResult& selection,
                                                           const std::vector<const PhysicsEffect*>& candidates,
                                                           const std::vector<int>& training,
                                                           const std::vector<int>& heldout,
                                                           const SelectionOptions& options);

// A library per-leg effect on a leg where a discovered term of the model already acts is a label
// on that term's residual unless it earns its place ("earns": the model with it predicts the
// held-out stops significantly better, rival_min_heldout_z and min_heldout_improvement, than the
// model without it). Run after the pruning and again once the site decisions have moved terms.
//  1. On several legs, each leg a discovered term acts on is weighed on its own (the selection's
//     set of legs is a choice like any other): that leg's library coefficient is removed when it
//     does not earn its place against the same effect on the other legs, or replaced when a
//     discovered reading of that leg alone (a per-leg form on that leg, a form at another site
//     acting on it only), with no more parameters than the leg's coefficients, is not predicted
//     significantly worse (step.discovered_rival).
//  2. The effect on its remaining legs, when a discovered term acts on one of them: removed when it
//     does not earn its place; else the discovered readings of its legs are screened in its place
//     (the four best refitted) and one that the library effect does not predict the held-out
//     stops significantly better than (beyond a 0.5 % RMS tie), with no more parameters
//     (coefficients and constants), or one that predicts them significantly better, replaces it:
//     beside a term already outside the library a tie is no evidence for the library label.
// Each removal or replacement appends a step saying why to selection.steps and is returned; the
// step's runner_up/runner_up_legs hold the library effect as it was (the runner-up of the reading
// that stays: the replacement, or the effect on its other legs).
std::vector<SelectionStep> drop_library_effects_behind_discovered(CalibrationProblem& problem, SelectionResult& selection,
                                                                  const std::vector<const PhysicsEffect*>& candidates,
                                                                  const std::vector<int>& training,
                                                                  const std::vector<int>& heldout,
                                                                  const SelectionOptions& options);

// The final joint pass over the whole model, run once every other decision has settled its terms
// (a library effect chosen before the discovered terms existed can keep legs, size or a label it
// owes to an out-of-library effect beside it). Only when the model holds a discovered term; up to
// three passes, each to a fixed point:
//  1. every library effect's leg (a per-leg effect's coefficient on one leg; an effect at another
//     site whole) must earn its place by the selection's own rule (select_effects: the training
//     BIC lower by min_bic_decrease, the held-out error lower by min_heldout_z paired standard
//     errors and its RMS by min_heldout_improvement) against the model without it, every other
//     term present and refitted; where a discovered term acts on that leg, the model without it
//     has that discovered term's family screened again (its constant and legs) when that lowers
//     the training BIC, and a library leg that earns its place against that model is weighed
//     against the discovered readings of that leg alone in its place (discovered_rival_in_place's
//     four best screened, any parameter count): the best takes the leg when the library
//     coefficient does not earn its place against it by the same rule, the held-out RMS is lower
//     with it and its training BIC is not higher by min_bic_decrease. Of the units that do not
//     earn their place the one whose removal raises the training BIC least is removed, and so on
//     until every one earns it;
//  2. every library per-leg effect's legs are screened again with every other term present (the
//     selection's screening of 63 leg sets); a leg it adds is added only where the model with it
//     earns it by the selection's rule;
//  3. the discovered terms are eliminated by the same rule with the library effects final.
// Each removal or addition appends a step saying why to selection.steps and is returned (the
// step's runner_up/runner_up_legs: the effect on its former legs; for a library unit,
// discovered_rival: the discovered reading that takes its leg's residual, made in its place or
// screened again without it, or for an effect removed whole the discovered term on that leg).
std::vector<SelectionStep> final_joint_pass(CalibrationProblem& problem, SelectionResult& selection,
                                            const std::vector<const PhysicsEffect*>& candidates,
                                            const std::vector<int>& training, const std::vector<int>& heldout,
                                            const SelectionOptions& options);

// The paired z statistic of the per-stop squared error reduction from `before` to `after` (same
// stops; the weighted position-and-rotation error where both evaluations have it, else the
// position error): mean(d) / (sd(d)/sqrt(m)); 0 with fewer than two stops.
double heldout_improvement_z(const ModelEvaluation& before, const ModelEvaluation& after);

}  // namespace hexaglide
