// Recording versus simulation: locate the mismatch, calibrate, name the missing physics, report.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hexaglide/diagnosis/effect_selection.hpp"
#include "hexaglide/diagnosis/noise_floor.hpp"
#include "hexaglide/diagnosis/residual_analysis.hpp"
#include "hexaglide/diagnosis/residual_structure.hpp"
#include "hexaglide/diagnosis/row_alignment.hpp"

namespace hexaglide {

// The fit keeps a dense Jacobian of 6 rows per stop (about 3 kB per stop).
constexpr int kMaxDiagnosisStops = 20000;

// The range of DiagnosisOptions::heldout_fraction: enough held-out stops to judge a term on,
// enough training stops to fit the 54 geometric directions and the effects.
constexpr double kMinHeldoutFraction = 0.1;
constexpr double kMaxHeldoutFraction = 0.5;

// A held-out RMS up to this multiple of the noise floor is "consistent with the floor".
constexpr double kExplainedRmsRatio = 1.25;

struct DiagnosisOptions {
  // The last heldout_fraction of the stops, in execution order, are held out: no fit sees them.
  double heldout_fraction = 0.3;
  // The instrument's declared noise, 1σ per position coordinate (mm); 0: estimated from the recording.
  double measurement_noise_mm = 0.0;
  double screw_lead_mm = 10.0;  // the lead lead_periodic repeats with (the prototype's screws)
  // Weight of rotation residuals (rad) against position residuals (mm); 0: estimated from the
  // geometric calibration's residuals (σ_position / σ_rotation).
  double rotation_weight_mm_per_rad = 0.0;
  SelectionOptions selection;
  CalibrationOptions calibration;  // its rotation_weight_mm_per_rad is replaced by the one above
  int map_cells = 6;
  StructureOptions structure;
  // Screen the discovery dictionary (discovery_dictionary.hpp) with the library.
  bool discover = true;
};

// The one check of DiagnosisOptions (every surface reports its error): heldout_fraction in
// [kMinHeldoutFraction, kMaxHeldoutFraction] ("/heldout_fraction"), screw_lead_mm > 0,
// rotation_weight_mm_per_rad ≥ 0, measurement_noise_mm ≥ 0, map_cells in 1..100.
void validate_diagnosis_options(const DiagnosisOptions& options);

// The report's conclusion. explained: the final held-out RMS is within kExplainedRmsRatio of the
// noise floor (the position's, and the rotation's where it was measured) and no signal predicts
// the final residual (its position, rotation or equivalent joint residual) (the only case in which the report says
// the model explains the recording), with a floor that can be trusted: a difference floor whose
// pairing grows with the distance between its pairs (NoiseFloor::difference_may_be_inflated) may
// be inflated by the very structure it should sit below, and the verdict is then unexplained;
// otherwise an unexplained residual, its size above the floor, where it is and the signals that
// predict it.
struct DiagnosisVerdict {
  bool explained = false;
  std::string text;
  double heldout_to_floor = 0.0;  // final held-out RMS / noise floor
  double excess_rms_mm = 0.0;     // sqrt(max(0, RMS² − floor²)) of the final held-out residual
  // The same for the rotation where it was measured (NaN otherwise): held-out RMS per rotation
  // component / rotation floor, and the excess in deg. Either ratio above kExplainedRmsRatio
  // makes the residual unexplained.
  double rotation_heldout_to_floor = std::numeric_limits<double>::quiet_NaN();
  double excess_rms_deg = std::numeric_limits<double>::quiet_NaN();
  std::vector<int> legs;          // 0-based, where the residual is (strongest first)
  std::vector<StructureTest> signals;  // what predicts it, best first (at most 6)
  std::string location;           // workspace and time
};

// A residual series of one leg for plotting against the effect's explaining signal.
struct FindingSeries {
  int leg = 0;  // 0-based; −1: the position component `component` of a pose-site effect
  int component = -1;
  std::vector<double> signal;               // the effect's explaining signal per stop
  std::vector<double> residual_before_mm;   // joint residual of the final model without this effect
  std::vector<double> residual_after_mm;    // joint residual of the final model
  std::vector<bool> valid;                  // where the whole pose was measured
};

// One kept effect (all its legs).
struct EffectFinding {
  std::string effect;
  bool library = true;      // a library effect, else a term the discovery dictionary found
  ModelSite site = ModelSite::leg;
  std::string formula;
  std::vector<int> legs;  // 0-based, ascending; empty for an effect whose site is not one leg
  // Its size: the mean over the legs of the first reported parameter (its name: size_unit).
  double size = 0.0;
  std::string size_unit;
  std::vector<NamedValue> constants;  // fitted nonlinear constants (lead_mm, time_constant_s) with 1σ
  std::string signal_family;
  std::string runner_up;           // the best other explanation of the same round
  std::string runner_up_evidence;  // what separates them
  // False when the held-out stops cannot tell this reading's site from the runner-up's (another
  // site, neither significantly better): the site is then not claimed; tied_site is the other.
  bool site_distinguishable = true;
  ModelSite tied_site = ModelSite::leg;
  // Physical plausibility: empty when plausible, else why not (a negative dead band, ...).
  std::string implausibility;
  // When the per-leg coefficients agree within their uncertainty on three or more legs: a note
  // that one common (all-legs) or geometric effect is the simpler reading.
  std::string common_effect_note;
  // Per leg (same order): the reported parameters, the first being the size, with 1σ.
  std::vector<std::vector<NamedValue>> parameters;
  std::vector<double> evidence_correlation;  // per leg: r of the residual before it and its correction
  std::string signal_name;
  std::string evidence;
  std::string physics;
  double heldout_rms_without_mm = 0.0;  // the final model without this effect, refitted
  double heldout_rms_with_mm = 0.0;     // the final model
  std::vector<FindingSeries> series;
};

struct HeldoutRms {
  double nominal = 0.0;   // RMS per coordinate of the position residual on the held-out stops, mm
  double geometry = 0.0;  // after geometric calibration on the training stops
  double final_model = 0.0;  // after geometry and the kept effects
};

struct Diagnosis {
  int stops = 0;
  int training_stops = 0;
  int heldout_stops = 0;
  double rotation_weight_mm_per_rad = 0.0;  // the weight of the final fit (estimated again after selection)
  bool rotation_measured = false;
  ResidualAnalysis baseline;     // nominal geometry, FK of the commanded joints, every stop
  ResidualAnalysis geometry;     // after geometric calibration (fitted on every stop)
  ResidualAnalysis final_model;  // after geometry and effects (fitted on every stop)
  Identifiability identifiability;  // of the geometric parameters over the training stops
  // The calibrated model, fitted on every stop once the selection is made, with 1σ uncertainties.
  CalibratedModel model;
  std::vector<std::string> coefficient_names;  // of model.coefficients, in order
  Geometry calibrated_geometry;
  ParameterVector geometry_std = ParameterVector::Zero();
  Eigen::MatrixXd coefficient_covariance;
  double residual_sigma_mm = 0.0;  // weighted residual standard deviation of that fit
  std::vector<EffectFinding> findings;
  std::vector<SelectionStep> selection;
  std::vector<std::string> skipped_effects;
  HeldoutRms heldout_rms_mm;
  // The same per rotation component (deg) where rotations were measured (0 otherwise).
  HeldoutRms heldout_rms_deg;
  // The accuracy the calibrated model predicts for new stops: its held-out RMS per coordinate.
  double predicted_accuracy_mm = 0.0;
  double screw_lead_mm = 10.0;
  NoiseFloor noise_floor;
  // Rows whose measurement belongs to another stop (found before any fit; when found, every stage
  // above worked on the realigned rows and the first finding says so).
  RowShift row_shift;
  // Effects made during this diagnosis (fitted constants, dictionary terms) that the model,
  // selection steps and findings point to.
  std::vector<std::shared_ptr<const PhysicsEffect>> owned_effects;
  int dictionary_size = 0;  // discovered candidates screened
  // What remains after each stage, tested against every signal.
  ResidualStructure baseline_structure, geometry_structure, final_structure;
  DiagnosisVerdict verdict;
  bool cancelled = false;
};

// Progress: (fraction done in 0..1, stage); returning false cancels (Diagnosis::cancelled set,
// the rest left empty).
using DiagnosisProgress = std::function<bool(double, const std::string&)>;

// The recording's own limits, as diagnose() checks them first: at least as many stops as the
// model's geometric parameters, at most kMaxDiagnosisStops ("/stops"), one time and one value per
// covariate per stop ("/time_s", "/covariates/<k>"). Throws InvalidInput; the service calls it
// when a diagnosis is submitted, so that a recording it cannot diagnose is refused at once.
void validate_recording(const Recording& recording);

// The whole pipeline on one recording, given only the recording and the nominal geometry:
//  1. baseline: FK of the nominal geometry at every stop's commanded joints, residuals located
//     (per component, per leg through J_q_x, against candidate signals, over the workspace);
//  2. time-ordered split; identifiability of the 60 geometric parameters on the training stops
//     and Levenberg–Marquardt over the identifiable directions (rotation weight estimated);
//  3. forward selection of (effect, leg) terms (select_effects);
//  4. final fit on every stop, findings grouped by effect with evidence and held-out ablation.
// Throws InvalidInput for a recording with fewer stops than the 60 geometric parameters or more
// than kMaxDiagnosisStops ("/stops"), per-stop columns of the wrong length ("/time_s",
// "/covariates/<k>"), an invalid nominal geometry, or options out of range ("/heldout_fraction",
// "/screw_lead_mm", "/rotation_weight_mm_per_rad", "/map_cells").
Diagnosis diagnose(const Recording& recording, const Geometry& nominal, const DiagnosisOptions& options = {},
                   const DiagnosisProgress& progress = nullptr);

// Joint commands that put the calibrated machine at X_BP: solves q from
// IK(calibrated geometry, X_BP) = q + δq_zero + δq_effects(q) by fixed-point iteration, where
// the effects read `context` (a one-stop EffectSignals: its direction of travel, temperature,
// time, load and leg forces; its q_mm is overwritten). Returns the IK failure if X_BP is out of reach.
IkResult compensated_joints(const Geometry& nominal, const CalibratedModel& model, const Pose& X_BP,
                            EffectSignals context);

}  // namespace hexaglide
