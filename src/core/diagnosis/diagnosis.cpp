#include "hexaglide/diagnosis/diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "hexaglide/diagnosis/discovery_dictionary.hpp"
#include "hexaglide/diagnosis/finding_sites.hpp"
#include "hexaglide/diagnosis/local_bases.hpp"
#include "hexaglide/diagnosis/row_alignment.hpp"
#include "hexaglide/number_text.hpp"
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

std::vector<int> range(int begin, int end) {
  std::vector<int> v;
  for (int k = begin; k < end; ++k) v.push_back(k);
  return v;
}

void validate_recording_checks(const Recording& recording) {
  const size_t n = recording.stops.size();
  if (n < static_cast<size_t>(param::count)) {
    throw InvalidInput("/stops", std::to_string(n),
                       "a recording needs at least as many stops as the model has geometric parameters (" +
                           std::to_string(param::count) + ")");
  }
  if (n > static_cast<size_t>(kMaxDiagnosisStops)) {
    throw InvalidInput("/stops", std::to_string(n),
                       "at most " + std::to_string(kMaxDiagnosisStops) + " stops can be diagnosed at once");
  }
  if (!recording.time_s.empty() && recording.time_s.size() != n) {
    throw InvalidInput("/time_s", std::to_string(recording.time_s.size()), "needs one time per stop");
  }
  for (size_t c = 0; c < recording.covariates.size(); ++c) {
    if (recording.covariates[c].values.size() != n) {
      throw InvalidInput("/covariates/" + std::to_string(c), recording.covariates[c].name,
                         "needs one value per stop");
    }
  }
}

void validate(const Recording& recording, const DiagnosisOptions& o) {
  validate_recording_checks(recording);
  validate_diagnosis_options(o);
}

std::vector<Vector3> position_residuals(const std::vector<Vector6>& pose_residual, const std::vector<bool>& ok,
                                        const Recording& recording, std::vector<bool>& valid) {
  const size_t n = pose_residual.size();
  std::vector<Vector3> r(n);
  valid.assign(n, false);
  for (size_t k = 0; k < n; ++k) {
    r[k] = pose_residual[k].head<3>();
    valid[k] = ok[k] && recording.stops[k].position_measured();
  }
  return r;
}

std::vector<Vector3> rotation_residuals(const std::vector<Vector6>& pose_residual, const std::vector<bool>& ok,
                                        const Recording& recording, std::vector<bool>& valid) {
  const size_t n = pose_residual.size();
  std::vector<Vector3> r(n);
  valid.assign(n, false);
  for (size_t k = 0; k < n; ++k) {
    r[k] = pose_residual[k].tail<3>();
    const RecordedStop& s = recording.stops[k];
    valid[k] = ok[k] && s.measured[kRx] && s.measured[kRy] && s.measured[kRz];
  }
  return r;
}

// The commanded poses' components (x, y, z mm, rx, ry, rz rad), for the noise floor's pose-move signs.
std::vector<Vector6> pose_components(const std::vector<Pose>& poses) {
  std::vector<Vector6> c;
  c.reserve(poses.size());
  for (const Pose& p : poses) c.push_back(p.components());
  return c;
}

// The floor refined on one model's residual at every stop: the position's, and the rotation's
// where it was measured.
void refine_floor_on_residual(NoiseFloor& floor, const std::vector<Vector6>& pose_residual, const std::vector<bool>& ok,
                              const Recording& recording, const EffectSignals& signals, double declared_position_mm,
                              bool rotation_measured) {
  std::vector<bool> valid;
  const std::vector<Vector3> r = position_residuals(pose_residual, ok, recording, valid);
  NoiseFloorOptions nf;
  nf.declared_position_mm = declared_position_mm;
  const std::vector<Vector6> commanded_poses = pose_components(signals.nominal_poses);
  refine_noise_floor(floor, recording, signals.history, r, valid, nf, commanded_poses);
  if (rotation_measured) {
    std::vector<bool> rotation_valid;
    const std::vector<Vector3> rot = rotation_residuals(pose_residual, ok, recording, rotation_valid);
    refine_rotation_noise_floor(floor, recording, signals.history, rot, rotation_valid, nf, commanded_poses);
  }
}

ResidualStructure structure_of(const ResidualAnalysis& a, const Recording& recording, const EffectSignals& signals,
                               const StructureOptions& options, bool rotation_measured) {
  std::vector<bool> valid, rotation_valid;
  const std::vector<Vector3> r = position_residuals(a.pose_residual, a.prediction_ok, recording, valid);
  const std::vector<Vector3> rot = rotation_residuals(a.pose_residual, a.prediction_ok, recording, rotation_valid);
  return test_residual_structure(signals, r, valid, a.joint_residual_mm, a.joint_residual_valid, options,
                                 rotation_measured ? &rot : nullptr, rotation_measured ? &rotation_valid : nullptr);
}

std::string legs_text(const std::vector<int>& legs) {
  std::string t;
  for (size_t k = 0; k < legs.size(); ++k) t += (k ? (k + 1 == legs.size() ? " and " : ", ") : "") + std::to_string(legs[k] + 1);
  return t;
}

DiagnosisVerdict make_verdict(const Diagnosis& d, const Recording& recording) {
  DiagnosisVerdict v;
  const double floor_mm = d.noise_floor.position_mm;
  const double rms = d.heldout_rms_mm.final_model;
  v.heldout_to_floor = floor_mm > 0.0 ? rms / floor_mm : std::numeric_limits<double>::infinity();
  v.excess_rms_mm = std::sqrt(std::max(0.0, rms * rms - floor_mm * floor_mm));
  const bool structure = d.final_structure.structure_found();
  const bool position_consistent = floor_mm > 0.0 && v.heldout_to_floor <= kExplainedRmsRatio;
  // The rotation, where it was measured: its held-out RMS against its own floor.
  const double floor_deg = d.noise_floor.rotation_deg;
  const double rms_deg = d.heldout_rms_deg.final_model;
  const bool rotation_judged = d.rotation_measured && std::isfinite(floor_deg);
  if (rotation_judged) {
    v.rotation_heldout_to_floor = floor_deg > 0.0 ? rms_deg / floor_deg : std::numeric_limits<double>::infinity();
    v.excess_rms_deg = std::sqrt(std::max(0.0, rms_deg * rms_deg - floor_deg * floor_deg));
  }
  const bool rotation_consistent =
      !rotation_judged || (floor_deg > 0.0 && v.rotation_heldout_to_floor <= kExplainedRmsRatio);
  const bool consistent = position_consistent && rotation_consistent;
  const bool floor_inflated = d.noise_floor.method == "difference" && d.noise_floor.difference_may_be_inflated;
  const std::string floor_text = format_number("%.2f um", 1000.0 * floor_mm) + " (" + d.noise_floor.method + ")";
  const std::string rotation_text =
      rotation_judged ? "; the rotation's, " + format_number("%.5f deg", rms_deg) + " per component, is " +
                            format_number("%.2f", v.rotation_heldout_to_floor) + " times its floor of " +
                            format_number("%.5f deg", floor_deg) + " (" + d.noise_floor.rotation_method + ")"
                      : std::string();
  if (consistent && !structure && !floor_inflated) {
    v.explained = true;
    v.text = "The calibrated model explains the recording: its held-out RMS, " + format_number("%.2f um", 1000.0 * rms) +
             " per coordinate, is " + format_number("%.2f", v.heldout_to_floor) + " times the noise floor of " + floor_text +
             rotation_text + ", and no signal predicts what remains (" + std::to_string(d.final_structure.test_count) +
             " tests, none significant).";
    return v;
  }
  const std::vector<StructureTest> significant = d.final_structure.significant();
  for (const StructureTest& t : significant) {
    if (t.leg >= 0 && std::find(v.legs.begin(), v.legs.end(), t.leg) == v.legs.end()) v.legs.push_back(t.leg);
  }
  std::vector<StructureTest> chosen;
  {
    std::set<std::string> seen;
    const std::vector<StructureTest>& pool = significant.empty() ? d.final_structure.tests : significant;
    for (const StructureTest& t : pool) {
      if (chosen.size() >= 6) break;
      if (!seen.insert(t.family).second) continue;  // one signal per family, the best
      chosen.push_back(t);
    }
  }
  if (significant.empty()) chosen.resize(std::min<size_t>(chosen.size(), 3));
  v.signals = chosen;
  if (v.legs.empty()) {
    // No leg's residual has structure: the legs whose equivalent joint residual is largest.
    std::vector<int> order = {0, 1, 2, 3, 4, 5};
    const JointVector& rms_leg = d.final_model.leg_rms_mm;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return rms_leg[a] > rms_leg[b]; });
    if (rms_leg[order[0]] > 0.0) {
      for (int leg : order) {
        if (rms_leg[leg] >= 0.8 * rms_leg[order[0]]) v.legs.push_back(leg);
      }
    }
  }
  // Where: the workspace cell with the largest RMS, and the first against the last third in time.
  const ResidualMap& m = d.final_model.map;
  const WorkspaceMapCell* worst = nullptr;
  for (const WorkspaceMapCell& c : m.cells) {
    if (c.stops >= 3 && (!worst || c.position_rms_mm > worst->position_rms_mm)) worst = &c;
  }
  const int n = static_cast<int>(d.final_model.pose_residual.size());
  double early = 0.0, late = 0.0;
  int ne = 0, nl = 0;
  for (int k = 0; k < n; ++k) {
    if (!d.final_model.prediction_ok[k] || !recording.stops[k].position_measured()) continue;
    const double sq = d.final_model.pose_residual[k].head<3>().squaredNorm() / 3.0;
    if (k < n / 3) {
      early += sq;
      ++ne;
    } else if (k >= n - n / 3) {
      late += sq;
      ++nl;
    }
  }
  v.location = (worst ? "largest near x = " + format_number("%.1f", worst->x_mm) + ", y = " + format_number("%.1f mm", worst->y_mm) +
                            " (" + format_number("%.2f um", 1000.0 * worst->position_rms_mm) + ")"
                      : std::string("no workspace map")) +
               "; RMS " + format_number("%.2f um", 1000.0 * std::sqrt(early / std::max(1, ne))) + " in the first third of the run, " +
               format_number("%.2f um", 1000.0 * std::sqrt(late / std::max(1, nl))) + " in the last";
  if (consistent && !structure) {
    v.text = "Unexplained residual: the held-out RMS, " + format_number("%.2f um", 1000.0 * rms) + " per coordinate, is " +
             format_number("%.2f", v.heldout_to_floor) + " times the estimated noise floor of " + floor_text + rotation_text +
             ", but that floor may be inflated: its pairing (" + d.noise_floor.difference_pairing +
             ") grows with the distance between its pairs (z = " + format_number("%.1f", d.noise_floor.difference_spacing_z) +
             "), so structure that changes over that distance may sit in the floor itself (declare the instrument's "
             "noise with measurement_noise_mm to size it)";
  } else if (consistent) {
    v.text = "Unexplained residual: the held-out RMS, " + format_number("%.2f um", 1000.0 * rms) + " per coordinate, is " +
             format_number("%.2f", v.heldout_to_floor) + " times the estimated noise floor of " + floor_text + rotation_text +
             ", but the final model's residual over all the stops has structure: either it lies where the " +
             std::to_string(d.heldout_stops) +
             " held-out stops (the last in time) do not reach, or it is no larger than the noise, which a floor "
             "estimated from the recording itself cannot size (declare the instrument's noise with "
             "measurement_noise_mm)";
  } else if (position_consistent) {
    v.text = "Unexplained residual in the rotation: the held-out position RMS, " + format_number("%.2f um", 1000.0 * rms) +
             " per coordinate, is " + format_number("%.2f", v.heldout_to_floor) + " times the noise floor of " + floor_text +
             rotation_text + ", " + format_number("%.5f deg", v.excess_rms_deg) + " above it";
  } else {
    v.text = "Unexplained residual: the held-out RMS, " + format_number("%.2f um", 1000.0 * rms) + " per coordinate, is " +
             format_number("%.2f", v.heldout_to_floor) + " times the noise floor of " + floor_text + ", " +
             format_number("%.2f um", 1000.0 * v.excess_rms_mm) + " above it" + rotation_text;
  }
  if (!significant.empty()) {
    v.text += "; what remains is predicted by ";
    for (size_t k = 0; k < std::min<size_t>(3, chosen.size()); ++k) {
      v.text += (k ? ", " : "") + chosen[k].series + " ~ " + chosen[k].signal + " (" + chosen[k].family +
                ", -log10 p = " + format_number("%.1f", chosen[k].score) + ")";
    }
  } else {
    v.text += "; no single signal predicts it";
  }
  if (!v.legs.empty()) v.text += "; it is largest on leg" + std::string(v.legs.size() > 1 ? "s " : " ") + legs_text(v.legs);
  v.text += "; " + v.location + ".";
  return v;
}

// The finding of a row misalignment: a measurement-site effect, found before any fit.
EffectFinding row_shift_finding(const RowShift& shift, const Diagnosis& d) {
  EffectFinding f;
  f.effect = "row_misalignment";
  f.library = false;
  f.site = ModelSite::measurement;
  f.formula = "from stop " + std::to_string(shift.from_stop + 1) + " on, row k holds the measurement of stop k - (" +
              std::to_string(shift.shift_rows) + ")";
  f.size = shift.shift_rows;
  f.size_unit = "rows";
  f.constants.push_back({"from_stop_index", static_cast<double>(shift.from_stop), 0.0});  // 0-based
  f.constants.push_back({"shift_rows", static_cast<double>(shift.shift_rows), 0.0});
  f.signal_family = "order";
  f.signal_name = "stop_index";
  f.parameters.push_back({{"shift_rows", static_cast<double>(shift.shift_rows), 0.0}});
  f.physics = shift.shift_rows > 0
                  ? "The instrument missed a trigger: from this stop on every row holds the reading of an earlier stop, "
                    "so the measurements no longer belong to the commanded joints of their rows."
                  : "The instrument fired an extra trigger: from this stop on every row holds the reading of a later stop.";
  f.runner_up = "measurement_lag (a fraction of the previous stop's pose in every reading)";
  f.runner_up_evidence = "a lag moves every reading by a fraction of the last move; here the rows from stop " +
                         std::to_string(shift.from_stop + 1) + " match the neighbouring stop whole: " + shift.text;
  f.evidence = shift.text + "; the diagnosis used the realigned rows (held-out RMS " +
               format_number("%.2f um", 1000.0 * d.heldout_rms_mm.final_model) + ").";
  f.heldout_rms_without_mm = shift.recorded_rms_mm;
  f.heldout_rms_with_mm = d.heldout_rms_mm.final_model;
  return f;
}

}  // namespace

void validate_diagnosis_options(const DiagnosisOptions& o) {
  if (!(o.heldout_fraction >= kMinHeldoutFraction && o.heldout_fraction <= kMaxHeldoutFraction)) {
    throw InvalidInput("/heldout_fraction", format_number("%g", o.heldout_fraction),
                       "must be between " + format_number("%g", kMinHeldoutFraction) + " and " + format_number("%g", kMaxHeldoutFraction));
  }
  if (!(o.screw_lead_mm > 0.0) || !std::isfinite(o.screw_lead_mm)) {
    throw InvalidInput("/screw_lead_mm", format_number("%g", o.screw_lead_mm), "must be a positive number");
  }
  if (!(o.rotation_weight_mm_per_rad >= 0.0) || !std::isfinite(o.rotation_weight_mm_per_rad)) {
    throw InvalidInput("/rotation_weight_mm_per_rad", format_number("%g", o.rotation_weight_mm_per_rad),
                       "must be a finite number >= 0 (0: estimated)");
  }
  validate_measurement_noise(o.measurement_noise_mm);
  if (o.map_cells < 1 || o.map_cells > 100) {
    throw InvalidInput("/map_cells", std::to_string(o.map_cells), "must be between 1 and 100");
  }
}

namespace {

std::vector<JointVector> joint_travels(const CalibratedModel& model, const EffectSignals& signals) {
  std::vector<JointVector> q(signals.stop_count());
  for (int k = 0; k < signals.stop_count(); ++k) q[k] = model_joint_travel(model, signals, k);
  return q;
}

// The joint correction one term makes at a stop on a leg (mm).
double term_correction(const CalibratedModel& model, size_t term, const EffectSignals& signals, int stop, int leg) {
  const EffectTerm& t = model.terms[term];
  double b[8];
  t.effect->basis(signals, stop, leg, b);
  const int first = model.first_coefficient(term);
  double v = 0.0;
  for (int k = 0; k < t.effect->parameters_per_leg(); ++k) v += model.coefficients[first + k] * b[k];
  return v;
}

// Periods the joint residuals repeat with: the strongest period of each leg's equivalent joint
// residual (else of each position component against each joint) when it is significant over
// the frequencies scanned.
std::vector<double> residual_periods(const ResidualAnalysis& a, const Recording& recording, const EffectSignals& signals,
                                     const StructureOptions& o) {
  const int n = signals.stop_count();
  std::vector<double> periods;
  bool any_joint = false;
  for (bool v : a.joint_residual_valid) any_joint = any_joint || v;
  std::vector<bool> position_valid(n);
  for (int k = 0; k < n; ++k) position_valid[k] = a.prediction_ok[k] && recording.stops[k].position_measured();
  for (int leg = 0; leg < kLegCount; ++leg) {
    std::vector<double> q(n);
    for (int k = 0; k < n; ++k) q[k] = signals.q_mm[k][leg];
    std::vector<std::pair<std::vector<double>, const std::vector<bool>*>> series;
    if (any_joint) {
      std::vector<double> y(n);
      for (int k = 0; k < n; ++k) y[k] = a.joint_residual_mm[k][leg];
      series.push_back({y, &a.joint_residual_valid});
    } else {
      for (int c = 0; c < 3; ++c) {
        std::vector<double> y(n);
        for (int k = 0; k < n; ++k) y[k] = a.pose_residual[k][c];
        series.push_back({y, &position_valid});
      }
    }
    std::vector<const std::vector<double>*> ys;
    for (const auto& entry : series) ys.push_back(&entry.first);
    // Every series has the same valid stops: one scan serves them all.
    for (const PeriodPeak& p : strongest_periods(q, ys, *series.front().second, o.min_period_mm, o.max_period_mm)) {
      const double threshold = -std::log10(o.alpha / std::max(1, 6 * p.frequencies_scanned));
      if (p.score > threshold) {
        bool near = false;
        for (double& existing : periods) near = near || std::abs(existing - p.period_mm) < 0.01 * existing;
        if (!near) periods.push_back(p.period_mm);
      }
    }
  }
  return periods;
}

// The scans of one model's residual that the discovery dictionary reads (EffectSignals'
// candidate periods along q and in time, change points, the training stops' pose residual and the
// local shapes): of the geometry-only model before the selection, of the settled model for the
// re-search (extend_selection).
void scan_residual(EffectSignals& signals, const Recording& recording, const Geometry& nominal,
                   const CalibratedModel& model, const ModelEvaluation& e, const std::vector<int>& training,
                   const StructureOptions& structure, double floor_mm, bool discover) {
  const int n = signals.stop_count();
  std::vector<bool> valid;
  const std::vector<Vector3> r = position_residuals(e.residual, e.ok, recording, valid);
  // The periods the joint residuals repeat with (lead_periodic scans them besides the declared lead).
  const ResidualAnalysis analysed = analyse_residuals(recording, signals, nominal, model, e, 1);
  signals.candidate_periods_mm = residual_periods(analysed, recording, signals, structure);
  if (!signals.time_s.empty()) signals.candidate_periods_s = residual_time_periods(signals.time_s, r, valid);
  signals.candidate_break_stops = residual_change_points(r, valid);
  // The training stops' residual, for the dictionary's pose-site scans (the held-out stops judge them).
  signals.geometry_residual.assign(n, Vector6::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (int k : training) {
    for (int c = 0; c < 6; ++c) {
      if (e.ok[k] && recording.stops[k].measured[c]) signals.geometry_residual[k][c] = e.residual[k][c];
    }
  }
  if (discover) signals.candidate_local_bases = local_basis_candidates(signals, r, valid, floor_mm);
}

}  // namespace

void validate_recording(const Recording& recording) { validate_recording_checks(recording); }

namespace {

// A model's held-out RMS within kExplainedRmsRatio of the floor (the verdict's rule), position and,
// where measured, rotation.
bool settled_consistent(const ModelEvaluation& heldout, const NoiseFloor& floor, bool rotation_measured) {
  const double floor_mm = floor.position_mm;
  if (!(floor_mm > 0.0) || heldout.position_rms_mm > kExplainedRmsRatio * floor_mm) return false;
  const double floor_deg = floor.rotation_deg;
  if (rotation_measured && std::isfinite(floor_deg) && floor_deg > 0.0 &&
      kDegPerRad * heldout.rotation_rms_rad > kExplainedRmsRatio * floor_deg) {
    return false;
  }
  return true;
}

}  // namespace

Diagnosis diagnose(const Recording& recorded, const Geometry& nominal, const DiagnosisOptions& options,
                   const DiagnosisProgress& progress) {
  validate_geometry(nominal);
  validate(recorded, options);
  // 0. The nominal geometry at the commanded joints, and rows of the measurement that belong to
  // another stop (a dropped trigger): the rest of the diagnosis works on the realigned rows.
  std::vector<Pose> nominal_poses(recorded.stops.size(), nominal.home);
  std::vector<Vector3> nominal_positions(recorded.stops.size(), Vector3::Zero());
  std::vector<bool> nominal_ok(recorded.stops.size(), false);
  for (size_t k = 0; k < recorded.stops.size(); ++k) {
    const FkResult fk = forward_kinematics(nominal, recorded.stops[k].q_mm, std::nullopt, options.calibration.fk);
    if (fk.pose) nominal_poses[k] = *fk.pose;
    nominal_positions[k] = nominal_poses[k].position_B_mm;
    nominal_ok[k] = fk.pose.has_value();
  }
  Diagnosis d;
  d.row_shift = find_row_shift(recorded, nominal_positions, nominal_ok);
  const Recording realigned = d.row_shift.found ? realign_rows(recorded, d.row_shift) : Recording{};
  const Recording& recording = d.row_shift.found ? realigned : recorded;
  d.screw_lead_mm = options.screw_lead_mm;
  auto report = [&](double fraction, const std::string& stage) {
    if (progress && !progress(fraction, stage)) d.cancelled = true;
    return !d.cancelled;
  };
  const int n = static_cast<int>(recording.stops.size());
  const int n_heldout = std::max(1, static_cast<int>(std::lround(options.heldout_fraction * n)));
  const std::vector<int> all = range(0, n), training = range(0, n - n_heldout), heldout = range(n - n_heldout, n);
  d.stops = n;
  d.training_stops = n - n_heldout;
  d.heldout_stops = n_heldout;
  for (const RecordedStop& s : recording.stops) {
    for (int c = 3; c < 6; ++c) d.rotation_measured = d.rotation_measured || s.measured[c];
  }
  if (!report(0.0, "baseline")) return d;

  // 1. Baseline: the nominal geometry at the commanded joints.
  EffectSignals signals = effect_signals(recording, nominal, nominal_poses, options.screw_lead_mm);
  CalibrationOptions co = options.calibration;
  const double radius_mm = mean_platform_radius_mm(nominal);
  co.rotation_weight_mm_per_rad = options.rotation_weight_mm_per_rad > 0.0 ? options.rotation_weight_mm_per_rad
                                                                           : std::max(1.0, radius_mm);
  CalibrationProblem problem = make_calibration_problem(nominal, recording, signals, co);
  problem.warm_start = nominal_poses;
  const CalibratedModel nominal_model;
  const ModelEvaluation baseline = evaluate_model(problem, nominal_model, all);
  d.baseline = analyse_residuals(recording, signals, nominal, nominal_model, baseline, options.map_cells);
  {
    const ModelEvaluation e = evaluate_model(problem, nominal_model, heldout);
    d.heldout_rms_mm.nominal = e.position_rms_mm;
    d.heldout_rms_deg.nominal = kDegPerRad * e.rotation_rms_rad;
  }
  if (!report(0.05, "identifiability")) return d;

  // 2. Geometric calibration over the identifiable directions, on the training stops.
  analyse_identifiability(problem, training);
  if (!report(0.1, "geometric calibration")) return d;
  CalibrationFit geometry_fit = fit_calibration(problem, {}, training);
  if (d.rotation_measured && options.rotation_weight_mm_per_rad == 0.0 && geometry_fit.rotation_residuals > 0 &&
      geometry_fit.rss_rotation_rad2 > 0.0) {
    const double sigma_position = std::sqrt(geometry_fit.rss_position_mm2 / std::max(1, geometry_fit.position_residuals));
    const double sigma_rotation = std::sqrt(geometry_fit.rss_rotation_rad2 / geometry_fit.rotation_residuals);
    problem.options.rotation_weight_mm_per_rad = std::clamp(sigma_position / sigma_rotation, 1e-3, 1e6);
    analyse_identifiability(problem, training);
    geometry_fit = fit_calibration(problem, {}, training, geometry_fit.model);
  }
  d.rotation_weight_mm_per_rad = problem.options.rotation_weight_mm_per_rad;
  d.identifiability = problem.identifiability;
  const ModelEvaluation geometry_heldout = evaluate_model(problem, geometry_fit.model, heldout);
  d.heldout_rms_mm.geometry = geometry_heldout.position_rms_mm;
  d.heldout_rms_deg.geometry = kDegPerRad * geometry_heldout.rotation_rms_rad;
  {
    // The load sharing among the legs follows the calibrated geometry, not the nominal one.
    const ModelEvaluation e = evaluate_model(problem, geometry_fit.model, all);
    update_leg_forces(signals, perturbed_geometry(nominal, geometry_fit.model.geometry_delta), e.predicted,
                      joint_travels(geometry_fit.model, signals));
    // The noise floor, from the geometry-only model's residual at every stop (not from the
    // model it will judge): declared, repeated stops, or neighbour differences.
    std::vector<bool> valid;
    const std::vector<Vector3> r = position_residuals(e.residual, e.ok, recording, valid);
    NoiseFloorOptions nf;
    nf.declared_position_mm = options.measurement_noise_mm;
    const std::vector<Vector6> commanded_poses = pose_components(signals.nominal_poses);
    d.noise_floor = estimate_noise_floor(recording, signals.history, r, valid, nf, commanded_poses);
    if (d.rotation_measured) {
      std::vector<bool> rotation_valid;
      const std::vector<Vector3> rot = rotation_residuals(e.residual, e.ok, recording, rotation_valid);
      estimate_rotation_noise_floor(d.noise_floor, recording, signals.history, rot, rotation_valid, nf, commanded_poses);
    }
    scan_residual(signals, recording, nominal, geometry_fit.model, e, training, options.structure,
                  d.noise_floor.position_mm, options.discover);
  }
  SelectionOptions selection_options = options.selection;
  if (options.discover) selection_options.discovered = discovery_dictionary(signals, nominal);
  d.dictionary_size = static_cast<int>(selection_options.discovered.size());
  if (!report(0.2, "selecting effects")) return d;

  // 3. Forward selection on the held-out stops and the information criterion.
  SelectionResult selection =
      select_effects(problem, geometry_fit, geometry_heldout, training, heldout, selection_options,
                     [&](double f, const std::string& stage) { return report(0.2 + 0.6 * f, stage); });
  if (selection.cancelled || d.cancelled) {
    d.cancelled = true;
    return d;
  }
  // Rival readings of one residual (a per-leg, a common and a geometric reading of a travel
  // polynomial; a library effect against a richer form of the same physics; an instrument scale
  // against a screw scale), decided on the held-out stops (decide_rival_readings), after terms
  // made redundant by later ones are pruned (prune_selection).
  std::map<const PhysicsEffect*, RivalReading> rival_notes;
  {
    std::vector<const PhysicsEffect*> candidates;
    for (const PhysicsEffect* e : selection_options.effects.empty() ? physics_effect_library() : selection_options.effects) {
      if (e->applicable(signals)) candidates.push_back(e);
    }
    for (const auto& e : selection_options.discovered) candidates.push_back(e.get());
    prune_selection(problem, selection, training, heldout, selection_options);
    // A library effect beside a discovered term on its leg: kept only where it earns its place
    // (decided again once the site decisions have settled the terms beside it).
    auto drop_labels = [&]() {
      for (const SelectionStep& s :
           drop_library_effects_behind_discovered(problem, selection, candidates, training, heldout, selection_options)) {
        // The reading that stays (the discovered replacement, or the library effect on its other
        // legs) names the former reading as its runner-up.
        const PhysicsEffect* stays = s.discovered_rival ? s.discovered_rival : s.runner_up;
        if (stays && s.runner_up) {
          rival_notes[stays] = {stays, candidate_text(s.runner_up, s.runner_up_legs), s.reason, true, ModelSite::leg};
        }
      }
    };
    auto terms_of = [&]() {
      std::vector<std::pair<const PhysicsEffect*, int>> t;
      for (const EffectTerm& e : selection.terms) t.emplace_back(e.effect, e.leg);
      return t;
    };
    drop_labels();
    const std::vector<const PhysicsEffect*> before_sites = distinct_effects(selection.terms);
    const auto before_terms = terms_of();
    for (const RivalReading& r :
         decide_rival_readings(problem, selection, candidates, training, heldout, selection_options)) {
      rival_notes[r.kept] = r;
    }
    // A term read at another site can leave the terms kept beside it redundant.
    if (distinct_effects(selection.terms) != before_sites) prune_selection(problem, selection, training, heldout, selection_options);
    // Discovered per-leg terms on several legs against one shared reading and a library effect
    // (before the shared readings: a library effect it brings in on most legs is weighed there).
    for (const RivalReading& r :
         decide_leg_terms_as_one_reading(problem, selection, candidates, training, heldout, selection_options)) {
      rival_notes[r.kept] = r;
    }
    // A library effect on several legs (alike coefficients on most legs, or any on two or more)
    // against the shared readings of its signal.
    for (const RivalReading& r :
         decide_shared_readings(problem, selection, candidates, training, heldout, selection_options)) {
      rival_notes[r.kept] = r;
    }
    // Every discovered finding's response refitted at every other site (decide_finding_sites).
    for (const RivalReading& r : decide_finding_sites(problem, selection, training, heldout, selection_options)) {
      rival_notes[r.kept] = r;
    }
    if (terms_of() != before_terms) drop_labels();
    // Every kept term re-earns its place and its legs in the final model (a library effect chosen
    // before the discovered terms existed can keep a leg it owes to one of them).
    // The reading that takes a library leg, and the library effect on its other legs, name its
    // former reading as their runner-up.
    auto joint_pass = [&]() {
      for (const SelectionStep& s : final_joint_pass(problem, selection, candidates, training, heldout, selection_options)) {
        if (!s.runner_up || !s.runner_up->library()) continue;
        const RivalReading former{nullptr, candidate_text(s.runner_up, s.runner_up_legs), s.reason, true, ModelSite::leg};
        if (s.discovered_rival) {
          rival_notes[s.discovered_rival] = former;
          rival_notes[s.discovered_rival].kept = s.discovered_rival;
        }
        if (std::any_of(selection.terms.begin(), selection.terms.end(), [&](const EffectTerm& t) { return t.effect == s.runner_up; })) {
          rival_notes[s.runner_up] = former;
          rival_notes[s.runner_up].kept = s.runner_up;
        }
      }
    };
    joint_pass();
    // The re-search: where the settled model is not consistent with the floor (the verdict's
    // kExplainedRmsRatio), the dictionary is built again on that model's residual, every kept
    // term present (the scans of the geometry-only residual find the constants of its largest
    // effect and miss those of the effects beside it); every kept effect with a fitted constant is
    // decided again on it (redecide_kept_constants) and the selection's rounds go on from the
    // settled model by the same rule; what they change is pruned, relabelled and passed as before.
    // The floor it is judged against is refined on the settled model's residual, as the verdict's
    // will be (an effect beside the pairs inflates the geometry-only difference estimate).
    const ModelEvaluation settled = options.discover && !selection.terms.empty()
                                        ? evaluate_model(problem, selection.fit.model, all)
                                        : ModelEvaluation{};
    NoiseFloor settled_floor = d.noise_floor;
    if (options.discover && !selection.terms.empty()) {
      refine_floor_on_residual(settled_floor, settled.residual, settled.ok, recording, signals,
                               options.measurement_noise_mm, d.rotation_measured);
    }
    if (options.discover && !selection.terms.empty() &&
        !settled_consistent(selection.heldout, settled_floor, d.rotation_measured)) {
      scan_residual(signals, recording, nominal, selection.fit.model, settled, training, options.structure,
                    settled_floor.position_mm, options.discover);
      const std::vector<std::shared_ptr<const PhysicsEffect>> dictionary = discovery_dictionary(signals, nominal);
      for (const auto& e : dictionary) {
        selection_options.discovered.push_back(e);
        candidates.push_back(e.get());
      }
      const ResidualScan rescan = [&](const CalibratedModel& model) {
        scan_residual(signals, recording, nominal, model, evaluate_model(problem, model, all), training, options.structure,
                      settled_floor.position_mm, options.discover);
      };
      const int redecided =
          redecide_kept_constants(problem, selection, dictionary, training, heldout, selection_options, rescan);
      if (extend_selection(problem, selection, dictionary, training, heldout, selection_options) + redecided > 0) {
        prune_selection(problem, selection, training, heldout, selection_options);
        drop_labels();
        joint_pass();
      }
    }
  }
  d.selection = selection.steps;
  d.skipped_effects = selection.skipped;
  d.owned_effects = selection.owned;
  for (const auto& e : selection_options.discovered) d.owned_effects.push_back(e);
  d.heldout_rms_mm.final_model = selection.heldout.position_rms_mm;
  d.heldout_rms_deg.final_model = kDegPerRad * selection.heldout.rotation_rms_rad;
  d.predicted_accuracy_mm = selection.heldout.position_rms_mm;
  if (!report(0.8, "final fit")) return d;

  // 4. The final model on every stop, and the geometry-only model for the located residual. The
  // rotation weight is estimated again from the selected model's residuals: before, the missing
  // physics inflated one group more than the other.
  if (d.rotation_measured && options.rotation_weight_mm_per_rad == 0.0 && !selection.terms.empty() &&
      selection.fit.rotation_residuals > 0 && selection.fit.rss_rotation_rad2 > 0.0) {
    const double sigma_position =
        std::sqrt(selection.fit.rss_position_mm2 / std::max(1, selection.fit.position_residuals));
    const double sigma_rotation = std::sqrt(selection.fit.rss_rotation_rad2 / selection.fit.rotation_residuals);
    problem.options.rotation_weight_mm_per_rad = std::clamp(sigma_position / sigma_rotation, 1e-3, 1e6);
    d.rotation_weight_mm_per_rad = problem.options.rotation_weight_mm_per_rad;
  }
  CalibrationFit final_fit = fit_calibration(problem, selection.terms, all, selection.fit.model);
  bool uses_leg_forces = false;
  for (const EffectTerm& t : final_fit.model.terms) uses_leg_forces = uses_leg_forces || t.effect->reads_leg_forces();
  for (int round = 0; uses_leg_forces && round < 2; ++round) {
    // The statics again, at the deflected poses of the geometry fitted together with the
    // compliance (the forces selection used came from the geometry-only fit, which the missing
    // compliance had bent; the load sharing is sensitive to both at the 1 % level).
    const ModelEvaluation e = evaluate_model(problem, final_fit.model, all);
    update_leg_forces(signals, perturbed_geometry(nominal, final_fit.model.geometry_delta), e.predicted,
                      joint_travels(final_fit.model, signals));
    final_fit = fit_calibration(problem, selection.terms, all, final_fit.model);
  }
  const CalibrationFit geometry_all = fit_calibration(problem, {}, all, geometry_fit.model);
  d.model = final_fit.model;
  d.model.owned = d.owned_effects;
  for (const EffectTerm& t : d.model.terms) {
    for (const std::string& name : t.effect->coefficient_names(signals)) d.coefficient_names.push_back(name);
  }
  d.calibrated_geometry = perturbed_geometry(nominal, final_fit.model.geometry_delta);
  d.calibrated_geometry.name = nominal.name + " (calibrated)";
  d.geometry_std = final_fit.geometry_std;
  d.coefficient_covariance = final_fit.coefficient_covariance;
  d.residual_sigma_mm = final_fit.residual_sigma_mm;
  d.geometry = analyse_residuals(recording, signals, nominal, geometry_all.model,
                                 evaluate_model(problem, geometry_all.model, all), options.map_cells);
  d.final_model = analyse_residuals(recording, signals, nominal, final_fit.model,
                                    evaluate_model(problem, final_fit.model, all), options.map_cells);
  refine_floor_on_residual(d.noise_floor, d.final_model.pose_residual, d.final_model.prediction_ok, recording, signals,
                           options.measurement_noise_mm, d.rotation_measured);
  d.baseline_structure = structure_of(d.baseline, recording, signals, options.structure, d.rotation_measured);
  d.geometry_structure = structure_of(d.geometry, recording, signals, options.structure, d.rotation_measured);
  d.final_structure = structure_of(d.final_model, recording, signals, options.structure, d.rotation_measured);
  if (!report(0.9, "findings")) return d;

  // 5. Findings, one per effect, its legs ascending.
  const std::vector<const PhysicsEffect*> kept = distinct_effects(final_fit.model.terms);
  for (const PhysicsEffect* effect : kept) {
    std::vector<size_t> term_indices;
    for (size_t t = 0; t < final_fit.model.terms.size(); ++t) {
      if (final_fit.model.terms[t].effect == effect) term_indices.push_back(t);
    }
    std::sort(term_indices.begin(), term_indices.end(),
              [&](size_t a, size_t b) { return final_fit.model.terms[a].leg < final_fit.model.terms[b].leg; });
    EffectFinding f;
    f.effect = effect->name();
    f.library = effect->library();
    f.site = effect->site();
    f.formula = effect->formula(signals);
    f.signal_name = effect->signal_name(signals);
    f.signal_family = effect->signal_family(signals);
    f.physics = effect->physics(signals);
    // A discrete constant (a break stop, a local basis's centre) may be zero or negative.
    if (!effect->constant_name().empty() && (effect->constant() > 0.0 || effect->constant_discrete())) {
      f.constants.push_back({effect->constant_name(), effect->constant(), effect->constant_uncertainty()});
    }
    if (!effect->second_constant_name().empty()) {
      f.constants.push_back({effect->second_constant_name(), effect->second_constant(), effect->second_constant_uncertainty()});
    }
    f.heldout_rms_with_mm = selection.heldout.position_rms_mm;
    std::vector<EffectTerm> others;
    for (const EffectTerm& t : selection.terms) {
      if (t.effect != effect) others.push_back(t);
    }
    const CalibrationFit without = fit_calibration(problem, others, training, selection.fit.model);
    f.heldout_rms_without_mm = evaluate_model(problem, without.model, heldout).position_rms_mm;
    for (const SelectionStep& step : d.selection) {
      if (step.effect != effect || !step.accepted) continue;
      if (step.runner_up) {
        f.runner_up = candidate_text(step.runner_up, step.runner_up_legs);
        f.runner_up_evidence =
            "screening BIC change " + format_number("%+.1f", step.screening_bic_change) + " for this term against " +
            format_number("%+.1f", step.runner_up_bic_change) + " for the runner-up (a difference of " +
            format_number("%.1f", step.runner_up_bic_change - step.screening_bic_change) +
            "; above 10 is strong evidence for this term)";
      } else {
        f.runner_up = "none";
        f.runner_up_evidence = "no other candidate was screened in that round";
      }
    }
    if (const auto it = rival_notes.find(effect); it != rival_notes.end()) {
      f.runner_up = it->second.runner_up;
      f.runner_up_evidence = it->second.evidence;
      f.site_distinguishable = it->second.site_distinguishable;
      f.tied_site = it->second.tied_site;
    }
    std::string evidence;
    std::vector<double> sizes, size_sigmas;
    for (size_t t : term_indices) {
      const int leg = final_fit.model.terms[t].leg;
      const int first = final_fit.model.first_coefficient(t);
      const int k = effect->parameters_per_leg();
      const Eigen::MatrixXd cov = final_fit.coefficient_covariance.block(first, first, k, k);
      const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cov_rows = cov;
      if (leg >= 0) f.legs.push_back(leg);
      f.parameters.push_back(
          effect->reported_parameters(signals, final_fit.model.coefficients.data() + first, cov_rows.data()));
      sizes.push_back(f.parameters.back().front().value);
      size_sigmas.push_back(f.parameters.back().front().uncertainty);
      f.size_unit = f.parameters.back().front().name;
      const std::string why = effect->implausibility(signals, final_fit.model.coefficients.data() + first);
      if (!why.empty() && f.implausibility.find(why) == std::string::npos) {
        f.implausibility += (f.implausibility.empty() ? "" : "; ") + why + (leg >= 0 ? " on leg " + std::to_string(leg + 1) : "");
      }
      const bool joint_site = effect->site() == ModelSite::leg || effect->site() == ModelSite::all_legs;
      std::vector<int> series_legs;
      if (effect->site() == ModelSite::leg) series_legs = {leg};
      else if (effect->site() == ModelSite::all_legs) series_legs = {0, 1, 2, 3, 4, 5};
      else series_legs = {-1};
      for (size_t series_index = 0; series_index < series_legs.size(); ++series_index) {
        const int series_leg = series_legs[series_index];
        FindingSeries series;
        series.leg = series_leg;
        series.signal.resize(n);
        series.residual_before_mm.assign(n, 0.0);
        series.residual_after_mm.assign(n, 0.0);
        std::vector<double> correction(n, 0.0);
        if (joint_site) {
          series.valid = d.final_model.joint_residual_valid;
          for (int s = 0; s < n; ++s) correction[s] = term_correction(final_fit.model, t, signals, s, series_leg);
        } else {
          // The position component the term moves most.
          std::vector<Vector6> change(n, Vector6::Zero());
          const ModelEvaluation e = evaluate_model(problem, final_fit.model, all);
          Vector3 sum = Vector3::Zero();
          for (int s = 0; s < n; ++s) {
            ParameterJacobian J = ParameterJacobian::Zero();
            if (effect->site() == ModelSite::geometry && e.ok[s]) {
              jacobian_x_params(d.calibrated_geometry, e.predicted[s], model_joint_travel(final_fit.model, signals, s), J);
            }
            change[s] = term_pose_columns(final_fit.model.terms[t], signals, s, J) *
                        final_fit.model.coefficients.segment(first, k);
            sum += change[s].head<3>().cwiseAbs2();
          }
          int c_best = 0;
          sum.maxCoeff(&c_best);
          series.component = c_best;
          series.valid.assign(n, false);
          for (int s = 0; s < n; ++s) {
            series.valid[s] = d.final_model.prediction_ok[s] && recording.stops[s].measured[c_best];
            correction[s] = change[s][c_best];
          }
        }
        double before_sq = 0.0, after_sq = 0.0;
        int valid = 0;
        for (int s = 0; s < n; ++s) {
          series.signal[s] = effect->signal(signals, s, std::max(0, series_leg));
          if (!series.valid[s]) continue;
          series.residual_after_mm[s] =
              joint_site ? d.final_model.joint_residual_mm[s][series_leg] : d.final_model.pose_residual[s][series.component];
          series.residual_before_mm[s] = series.residual_after_mm[s] + correction[s];
          before_sq += series.residual_before_mm[s] * series.residual_before_mm[s];
          after_sq += series.residual_after_mm[s] * series.residual_after_mm[s];
          ++valid;
        }
        const double r = pearson_correlation(series.residual_before_mm, correction, series.valid);
        if (series_index == 0) {  // the term's evidence: its leg, or the first of all legs
          f.evidence_correlation.push_back(r);
          if (!evidence.empty()) evidence += "; ";
          evidence += effect->evidence_phrase(signals, leg);
          if (valid > 0) {
            evidence += " (r = " + format_number("%.2f", r) + " against the fitted correction; residual RMS " +
                        format_number("%.1f", 1000.0 * std::sqrt(before_sq / valid)) + " -> " +
                        format_number("%.1f um", 1000.0 * std::sqrt(after_sq / valid)) + ")";
          }
        }
        f.series.push_back(std::move(series));
      }
    }
    if (f.legs.empty()) f.legs = effect->acting_legs();
    double mean = 0.0;
    for (double v : sizes) mean += v;
    f.size = sizes.empty() ? 0.0 : mean / sizes.size();
    // Equal coefficients on three or more legs: one common or geometric effect is the simpler reading.
    if (sizes.size() >= 3) {
      double w_sum = 0.0, wx = 0.0;
      for (size_t k = 0; k < sizes.size(); ++k) {
        const double w = size_sigmas[k] > 0.0 ? 1.0 / (size_sigmas[k] * size_sigmas[k]) : 0.0;
        w_sum += w;
        wx += w * sizes[k];
      }
      if (w_sum > 0.0) {
        const double common = wx / w_sum;
        double chi2 = 0.0;
        for (size_t k = 0; k < sizes.size(); ++k) {
          if (size_sigmas[k] > 0.0) chi2 += std::pow((sizes[k] - common) / size_sigmas[k], 2);
        }
        const double score = chi_square_tail_score(chi2, static_cast<double>(sizes.size() - 1));
        if (score < 2.0) {
          f.common_effect_note = "the " + std::to_string(sizes.size()) + " legs' coefficients agree within their "
                                 "uncertainty (chi2 = " + format_number("%.1f", chi2) + " on " + std::to_string(sizes.size() - 1) +
                                 " dof): one common effect of every actuator, or a change of the geometry, would "
                                 "explain the same; the selection screened both and kept this one";
        }
      }
    }
    f.evidence = evidence + "; held-out RMS " + format_number("%.2f", 1000.0 * f.heldout_rms_without_mm) +
                 " um without it, " + format_number("%.2f um", 1000.0 * f.heldout_rms_with_mm) + " with it.";
    d.findings.push_back(std::move(f));
  }
  if (d.row_shift.found) d.findings.insert(d.findings.begin(), row_shift_finding(d.row_shift, d));
  d.verdict = make_verdict(d, recording);
  report(1.0, "done");
  return d;
}

IkResult compensated_joints(const Geometry& nominal, const CalibratedModel& model, const Pose& X_BP,
                            EffectSignals context) {
  const Geometry geometry = perturbed_geometry(nominal, model.geometry_delta);
  IkResult result = inverse_kinematics(geometry, X_BP, false);
  if (!result.ok()) return result;
  const JointVector q_joint = result.q_mm;  // where the joints must really be
  if (context.q_mm.empty()) context.q_mm.assign(1, JointVector::Zero());
  JointVector q = q_joint;
  for (int iteration = 0; iteration < 8; ++iteration) {
    context.q_mm[0] = q;
    q = q_joint - (model_joint_travel(model, context, 0) - q);
  }
  result.q_mm = q;
  for (int i = 0; i < kLegCount; ++i) {
    const Leg& leg = nominal.legs[i];
    if (q[i] < leg.stroke_min_mm || q[i] > leg.stroke_max_mm) {
      IkFailure f{IkFailure::Kind::stroke_limit, i};
      f.q_mm = q[i];
      f.limit_mm = q[i] < leg.stroke_min_mm ? leg.stroke_min_mm : leg.stroke_max_mm;
      result.failure = f;
      break;
    }
  }
  return result;
}

}  // namespace hexaglide
