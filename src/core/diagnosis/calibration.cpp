#include "hexaglide/diagnosis/calibration.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hexaglide/number_text.hpp"
#include "hexaglide/kinematics/jacobians.hpp"
#include "detail/parallel_indices.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

// measured − predicted for the measured components; 0 elsewhere.
Vector6 pose_residual(const RecordedStop& stop, const Pose& predicted) {
  const Vector6 p = predicted.components();
  Vector6 r = Vector6::Zero();
  for (int c = 0; c < 6; ++c) {
    if (!stop.measured[c]) continue;
    r[c] = c < 3 ? stop.measured_pose[c] - p[c] : wrap_angle(stop.measured_pose[c] - p[c]);
  }
  return r;
}

// One stop under one model: FK from the warm start (then from home), residual and, if asked,
// the 6×60 parameter Jacobian at the predicted pose.
struct StopLinearization {
  bool ok = false;
  Pose pose;
  Vector6 residual = Vector6::Zero();
  JointVector q_actual_mm = JointVector::Zero();
  ParameterJacobian J_x_params;
};

struct ModelGeometry {
  Geometry geometry;
  JointVector joint_offset_mm = JointVector::Zero();
};

ModelGeometry model_geometry(const Geometry& nominal, const CalibratedModel& model) {
  ModelGeometry g;
  g.geometry = perturbed_geometry(nominal, model.geometry_delta, &g.joint_offset_mm);
  return g;
}

void linearize_stop(const CalibrationProblem& problem, const ModelGeometry& mg, const CalibratedModel& model,
                    int stop, bool with_jacobian, StopLinearization& out) {
  const RecordedStop& s = problem.recording->stops[stop];
  out.q_actual_mm = model_joint_travel(model, *problem.signals, stop);
  FkResult fk = forward_kinematics(mg.geometry, out.q_actual_mm, problem.warm_start[stop], problem.options.fk);
  if (fk.status != FkStatus::converged) {
    fk = forward_kinematics(mg.geometry, out.q_actual_mm, std::nullopt, problem.options.fk);
  }
  out.ok = fk.status == FkStatus::converged;
  if (!out.ok) return;
  out.pose = *fk.pose;
  out.residual = pose_residual(s, out.pose);
  bool pose_terms = false, needs_jacobian = with_jacobian;
  for (const EffectTerm& t : model.terms) {
    const ModelSite site = t.effect->site();
    if (site == ModelSite::leg || site == ModelSite::all_legs) continue;
    pose_terms = true;
    needs_jacobian = needs_jacobian || site == ModelSite::geometry;
  }
  if (!needs_jacobian) {
    if (pose_terms) {
      ParameterJacobian none = ParameterJacobian::Zero();
      int index = 0;
      for (const EffectTerm& t : model.terms) {
        const int k = t.effect->parameters_per_leg();
        const ModelSite site = t.effect->site();
        if (site != ModelSite::leg && site != ModelSite::all_legs) {
          const Vector6 change = term_pose_columns(t, *problem.signals, stop, none) * model.coefficients.segment(index, k);
          for (int c = 0; c < 6; ++c) out.residual[c] -= s.measured[c] ? change[c] : 0.0;
        }
        index += k;
      }
    }
    return;
  }
  out.ok = jacobian_x_params(mg.geometry, out.pose, out.q_actual_mm, out.J_x_params);
  // J_x_params differentiates a tilt of the current axis s' in its own basis (e1', e2'); θ tilts the
  // nominal axis, s' = normalize(s + t1·e1 + t2·e2), so ∂s'/∂t_k = (I − s's'ᵀ)·e_k / |s + t·e|
  // = Σ_j (e_j'·∂s'/∂t_k)·e_j'.
  const Geometry& nominal = *problem.nominal;
  for (int i = 0; i < kLegCount; ++i) {
    Vector3 e1, e2, e1_now, e2_now;
    axis_tilt_basis(nominal.legs[i].axis_B, e1, e2);
    const Vector3& s_now = mg.geometry.legs[i].axis_B;
    axis_tilt_basis(s_now, e1_now, e2_now);
    const double t1 = model.geometry_delta[param::axis_tilt + 2 * i];
    const double t2 = model.geometry_delta[param::axis_tilt + 2 * i + 1];
    const double length = (nominal.legs[i].axis_B + t1 * e1 + t2 * e2).norm();
    const Eigen::Matrix<double, 6, 2> local = out.J_x_params.middleCols<2>(param::axis_tilt + 2 * i);
    Eigen::Matrix2d T;
    for (int k = 0; k < 2; ++k) {
      const Vector3& e = k == 0 ? e1 : e2;
      const Vector3 ds = (e - s_now * s_now.dot(e)) / length;
      T(0, k) = e1_now.dot(ds);
      T(1, k) = e2_now.dot(ds);
    }
    out.J_x_params.middleCols<2>(param::axis_tilt + 2 * i) = local * T;
  }
  if (pose_terms) {
    int index = 0;
    for (const EffectTerm& t : model.terms) {
      const int k = t.effect->parameters_per_leg();
      const ModelSite site = t.effect->site();
      if (site != ModelSite::leg && site != ModelSite::all_legs) {
        const Vector6 change =
            term_pose_columns(t, *problem.signals, stop, out.J_x_params) * model.coefficients.segment(index, k);
        for (int c = 0; c < 6; ++c) out.residual[c] -= s.measured[c] ? change[c] : 0.0;
      }
      index += k;
    }
  }
}

void linearize_all(CalibrationProblem& problem, const CalibratedModel& model, const std::vector<int>& stops,
                   bool with_jacobian, std::vector<StopLinearization>& out) {
  const ModelGeometry mg = model_geometry(*problem.nominal, model);
  out.resize(stops.size());
  const int count = static_cast<int>(stops.size());
  const int workers = detail::worker_count(problem.options.threads, count / 64 + 1);
  detail::for_each_index(count, workers, 64, [&](int j, int) {
    linearize_stop(problem, mg, model, stops[j], with_jacobian, out[j]);
  });
}

const char* kParameterNames[] = {"bar_length_mm",       "base_anchor_x_mm",    "base_anchor_y_mm",
                                 "base_anchor_z_mm",    "axis_tilt_1_rad",     "axis_tilt_2_rad",
                                 "platform_joint_x_mm", "platform_joint_y_mm", "platform_joint_z_mm",
                                 "joint_zero_offset_mm"};

int name_slot(int index) {
  if (index < param::base_anchor) return 0;
  if (index < param::axis_tilt) return 1 + (index - param::base_anchor) % 3;
  if (index < param::platform_joint) return 4 + (index - param::axis_tilt) % 2;
  if (index < param::joint_offset) return 6 + (index - param::platform_joint) % 3;
  return 9;
}

std::string coefficient_text(double c) { return format_number("%.3g", std::abs(c)); }

// Reduced row echelon form of the null directions (one per row, physical units), so that each
// reported combination involves as few parameters as possible.
std::vector<ParameterCombination> describe_null_space(const Eigen::MatrixXd& null_directions) {
  Eigen::MatrixXd M = null_directions.transpose();  // k × 60
  const int k = static_cast<int>(M.rows());
  int row = 0;
  for (int col = 0; col < M.cols() && row < k; ++col) {
    int pivot = row;
    for (int r = row + 1; r < k; ++r) {
      if (std::abs(M(r, col)) > std::abs(M(pivot, col))) pivot = r;
    }
    if (std::abs(M(pivot, col)) < 1e-6 * M.cwiseAbs().maxCoeff()) continue;
    M.row(row).swap(M.row(pivot));
    M.row(row) /= M(row, col);
    for (int r = 0; r < k; ++r) {
      if (r != row) M.row(r) -= M(r, col) * M.row(row);
    }
    ++row;
  }
  std::vector<ParameterCombination> out;
  for (int r = 0; r < k; ++r) {
    ParameterCombination combination;
    const double largest = M.row(r).cwiseAbs().maxCoeff();
    for (int i = 0; i < M.cols(); ++i) {
      if (std::abs(M(r, i)) > 1e-6 * largest) combination.coefficients.emplace_back(i, M(r, i));
    }
    if (combination.coefficients.empty()) continue;
    bool one_leg = true, platform_joints_only = true;
    const int leg = geometric_parameter_leg(combination.coefficients.front().first);
    for (const auto& [i, c] : combination.coefficients) {
      one_leg = one_leg && geometric_parameter_leg(i) == leg;
      platform_joints_only = platform_joints_only && i >= param::platform_joint && i < param::joint_offset;
    }
    std::string text = one_leg ? "leg " + std::to_string(leg + 1) + ": " : "";
    // A rotation of all platform joints about the platform origin: the orientation of P is then
    // only known through the measured rotation.
    if (!one_leg && platform_joints_only) text = "platform frame orientation (a rotation of the platform joints): ";
    bool first = true;
    for (const auto& [i, c] : combination.coefficients) {
      text += first ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + ");
      if (std::abs(std::abs(c) - 1.0) > 1e-3) text += coefficient_text(c) + " ";
      if (!one_leg) text += "leg " + std::to_string(geometric_parameter_leg(i) + 1) + " ";
      text += geometric_parameter_name(i);
      first = false;
    }
    combination.description = text;
    out.push_back(std::move(combination));
  }
  return out;
}

int effective_columns(const CalibrationProblem& problem) {
  return problem.identifiability.basis.size() ? static_cast<int>(problem.identifiability.basis.cols())
                                              : param::count;
}

// θ from α, and α from θ.
ParameterVector theta_from(const CalibrationProblem& problem, const Eigen::VectorXd& alpha) {
  if (!problem.identifiability.basis.size()) return alpha;
  return problem.identifiability.basis * alpha;
}

Eigen::VectorXd alpha_from(const CalibrationProblem& problem, const ParameterVector& theta) {
  if (!problem.identifiability.basis.size()) return theta;
  return problem.identifiability.projection * theta;
}

struct Assembled {
  Eigen::MatrixXd J;  // weighted ∂prediction/∂z
  Eigen::VectorXd r;  // weighted residual
  std::vector<std::pair<int, int>> rows;
  double rss_position = 0.0, rss_rotation = 0.0;  // unweighted (mm², rad²)
  int n_position = 0, n_rotation = 0;
  int failed = 0;
  double weighted_rss() const { return r.squaredNorm(); }
};

void assemble(const CalibrationProblem& problem, const CalibratedModel& model, const std::vector<int>& stops,
              const std::vector<StopLinearization>& lin, bool with_jacobian, Assembled& a) {
  const double w_rot = problem.options.rotation_weight_mm_per_rad;
  int n_rows = 0;
  a.failed = 0;
  for (size_t j = 0; j < stops.size(); ++j) {
    if (!lin[j].ok) {
      ++a.failed;
      continue;
    }
    for (bool m : problem.recording->stops[stops[j]].measured) n_rows += m ? 1 : 0;
  }
  const int n_alpha = effective_columns(problem);
  const int n_cols = n_alpha + model.coefficient_count();
  a.r.resize(n_rows);
  if (with_jacobian) a.J.setZero(n_rows, n_cols);
  a.rows.clear();
  a.rows.reserve(n_rows);
  a.rss_position = a.rss_rotation = 0.0;
  a.n_position = a.n_rotation = 0;
  const bool reduced = problem.identifiability.basis.size() > 0;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_alpha(6, n_alpha);
  int row = 0;
  for (size_t j = 0; j < stops.size(); ++j) {
    if (!lin[j].ok) continue;
    const int stop = stops[j];
    const RecordedStop& s = problem.recording->stops[stop];
    std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> term_columns;
    if (with_jacobian) {
      if (reduced) J_alpha.noalias() = lin[j].J_x_params * problem.identifiability.basis;
      else J_alpha = lin[j].J_x_params;
      for (const EffectTerm& t : model.terms) {
        term_columns.push_back(term_pose_columns(t, *problem.signals, stop, lin[j].J_x_params));
      }
    }
    for (int c = 0; c < 6; ++c) {
      if (!s.measured[c]) continue;
      const double w = c < 3 ? 1.0 : w_rot;
      const double res = lin[j].residual[c];
      a.r[row] = w * res;
      if (c < 3) {
        a.rss_position += res * res;
        ++a.n_position;
      } else {
        a.rss_rotation += res * res;
        ++a.n_rotation;
      }
      if (with_jacobian) {
        a.J.row(row).head(n_alpha) = w * J_alpha.row(c);
        int col = n_alpha;
        for (size_t t = 0; t < model.terms.size(); ++t) {
          const int k = model.terms[t].effect->parameters_per_leg();
          for (int q = 0; q < k; ++q) a.J(row, col + q) = w * term_columns[t](c, q);
          col += k;
        }
      }
      a.rows.emplace_back(stop, c);
      ++row;
    }
  }
}

CalibratedModel model_from(const CalibrationProblem& problem, const std::vector<EffectTerm>& terms,
                           const Eigen::VectorXd& z) {
  CalibratedModel m;
  const int n_alpha = effective_columns(problem);
  m.geometry_delta = theta_from(problem, z.head(n_alpha));
  m.terms = terms;
  m.coefficients = z.tail(z.size() - n_alpha);
  return m;
}

}  // namespace

int CalibratedModel::coefficient_count() const {
  int n = 0;
  for (const EffectTerm& t : terms) n += t.effect->parameters_per_leg();
  return n;
}

int CalibratedModel::first_coefficient(size_t term) const {
  int n = 0;
  for (size_t t = 0; t < term; ++t) n += terms[t].effect->parameters_per_leg();
  return n;
}

JointVector model_joint_travel(const CalibratedModel& model, const EffectSignals& signals, int stop) {
  JointVector q = signals.q_mm[stop];
  for (int i = 0; i < kLegCount; ++i) q[i] += model.geometry_delta[param::joint_offset + i];
  double b[8];
  int index = 0;
  for (const EffectTerm& t : model.terms) {
    const int k = t.effect->parameters_per_leg();
    const ModelSite site = t.effect->site();
    if (site == ModelSite::leg) {
      t.effect->basis(signals, stop, t.leg, b);
      for (int j = 0; j < k; ++j) q[t.leg] += model.coefficients[index + j] * b[j];
    } else if (site == ModelSite::all_legs) {
      for (int leg = 0; leg < kLegCount; ++leg) {
        t.effect->basis(signals, stop, leg, b);
        for (int j = 0; j < k; ++j) q[leg] += model.coefficients[index + j] * b[j];
      }
    }
    index += k;
  }
  return q;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> term_pose_columns(const EffectTerm& t, const EffectSignals& signals, int stop,
                                                            const ParameterJacobian& J_x_params) {
  const int k = t.effect->parameters_per_leg();
  Eigen::Matrix<double, 6, Eigen::Dynamic> A = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, k);
  double b[8];
  switch (t.effect->site()) {
    case ModelSite::leg:
      t.effect->basis(signals, stop, t.leg, b);
      for (int q = 0; q < k; ++q) A.col(q) = J_x_params.col(param::joint_offset + t.leg) * b[q];
      break;
    case ModelSite::all_legs:
      for (int leg = 0; leg < kLegCount; ++leg) {
        t.effect->basis(signals, stop, leg, b);
        for (int q = 0; q < k; ++q) A.col(q) += J_x_params.col(param::joint_offset + leg) * b[q];
      }
      break;
    default:
      t.effect->pose_basis(signals, stop, J_x_params, A.data());
      break;
  }
  return A;
}

ParameterVector geometric_parameter_scales() {
  ParameterVector d;
  const double tilt_rad = arcmin_to_rad(20.0);
  d.segment<6>(param::bar_length).setConstant(0.2);
  d.segment<18>(param::base_anchor).setConstant(0.1);
  d.segment<12>(param::axis_tilt).setConstant(tilt_rad);
  d.segment<18>(param::platform_joint).setConstant(0.1);
  d.segment<6>(param::joint_offset).setConstant(0.1);
  return d;
}

std::string geometric_parameter_name(int index) { return kParameterNames[name_slot(index)]; }

int geometric_parameter_leg(int index) {
  if (index < param::base_anchor) return index - param::bar_length;
  if (index < param::axis_tilt) return (index - param::base_anchor) / 3;
  if (index < param::platform_joint) return (index - param::axis_tilt) / 2;
  if (index < param::joint_offset) return (index - param::platform_joint) / 3;
  return index - param::joint_offset;
}

ParameterVector geometry_delta_between(const Geometry& nominal, const Geometry& real,
                                       const JointVector& joint_offset_mm) {
  ParameterVector d = ParameterVector::Zero();
  for (int i = 0; i < kLegCount; ++i) {
    const Leg& n = nominal.legs[i];
    const Leg& r = real.legs[i];
    d[param::bar_length + i] = r.bar_length_mm - n.bar_length_mm;
    d.segment<3>(param::base_anchor + 3 * i) = r.base_anchor_B_mm - n.base_anchor_B_mm;
    Vector3 e1, e2;
    axis_tilt_basis(n.axis_B, e1, e2);
    const double along = r.axis_B.dot(n.axis_B);
    d[param::axis_tilt + 2 * i] = r.axis_B.dot(e1) / along;
    d[param::axis_tilt + 2 * i + 1] = r.axis_B.dot(e2) / along;
    d.segment<3>(param::platform_joint + 3 * i) = r.platform_joint_P_mm - n.platform_joint_P_mm;
    d[param::joint_offset + i] = joint_offset_mm[i];
  }
  return d;
}

CalibrationProblem make_calibration_problem(const Geometry& nominal, const Recording& recording,
                                            const EffectSignals& signals, const CalibrationOptions& options) {
  CalibrationProblem p;
  p.nominal = &nominal;
  p.recording = &recording;
  p.signals = &signals;
  p.options = options;
  p.warm_start.assign(recording.stops.size(), nominal.home);
  return p;
}

ModelEvaluation evaluate_model(CalibrationProblem& problem, const CalibratedModel& model,
                               const std::vector<int>& stops) {
  std::vector<StopLinearization> lin;
  linearize_all(problem, model, stops, false, lin);
  ModelEvaluation e;
  e.stops = stops;
  const size_t n = stops.size();
  e.predicted.resize(n);
  e.residual.assign(n, Vector6::Zero());
  e.ok.assign(n, false);
  e.position_squared_error_mm2.assign(n, 0.0);
  e.rotation_squared_error_rad2.assign(n, 0.0);
  e.weighted_squared_error_mm2.assign(n, 0.0);
  const double w2 = problem.options.rotation_weight_mm_per_rad * problem.options.rotation_weight_mm_per_rad;
  double sum = 0.0, rotation_sum = 0.0;
  int coordinates = 0;
  for (size_t j = 0; j < n; ++j) {
    const RecordedStop& s = problem.recording->stops[stops[j]];
    e.ok[j] = lin[j].ok;
    e.predicted[j] = lin[j].ok ? lin[j].pose : problem.warm_start[stops[j]];
    if (!lin[j].ok) {
      ++e.failed;
      continue;
    }
    e.residual[j] = lin[j].residual;
    double sq = 0.0;
    int measured = 0;
    for (int c = 0; c < 3; ++c) {
      if (!s.measured[c]) continue;
      sq += lin[j].residual[c] * lin[j].residual[c];
      ++measured;
    }
    e.position_squared_error_mm2[j] = sq;
    if (measured > 0) ++e.position_stops;
    sum += sq;
    coordinates += measured;
    double rotation_sq = 0.0;
    for (int c = 3; c < 6; ++c) {
      if (!s.measured[c]) continue;
      rotation_sq += lin[j].residual[c] * lin[j].residual[c];
      ++e.rotation_coordinates;
    }
    e.rotation_squared_error_rad2[j] = rotation_sq;
    e.weighted_squared_error_mm2[j] = sq + w2 * rotation_sq;
    rotation_sum += rotation_sq;
  }
  e.position_rms_mm = coordinates > 0 ? std::sqrt(sum / coordinates) : 0.0;
  e.rotation_rms_rad = e.rotation_coordinates > 0 ? std::sqrt(rotation_sum / e.rotation_coordinates) : 0.0;
  const int all_coordinates = coordinates + e.rotation_coordinates;
  e.weighted_rms_mm = all_coordinates > 0 ? std::sqrt((sum + w2 * rotation_sum) / all_coordinates) : 0.0;
  return e;
}

const Identifiability& analyse_identifiability(CalibrationProblem& problem, const std::vector<int>& stops,
                                               const CalibratedModel& at) {
  std::vector<StopLinearization> lin;
  linearize_all(problem, at, stops, true, lin);
  problem.identifiability = Identifiability{};  // full parameter space for the assembly
  CalibratedModel geometry_only = at;
  geometry_only.terms.clear();
  geometry_only.coefficients.resize(0);
  Assembled a;
  assemble(problem, geometry_only, stops, lin, true, a);
  const ParameterVector D = geometric_parameter_scales();
  const Eigen::MatrixXd Js = a.J * D.asDiagonal();
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeThinV);
  Identifiability id;
  id.singular_values = svd.singularValues();
  const double s_max = id.singular_values.size() ? id.singular_values[0] : 0.0;
  int r = 0;
  while (r < id.singular_values.size() && id.singular_values[r] > problem.options.relative_singular_threshold * s_max &&
         id.singular_values[r] > 0.0) {
    ++r;
  }
  id.identifiable_count = r;
  const Eigen::MatrixXd V = svd.matrixV();
  id.basis = D.asDiagonal() * V.leftCols(r);
  id.projection = V.leftCols(r).transpose() * D.cwiseInverse().asDiagonal();
  if (r > 0) {
    id.condition_number = s_max / id.singular_values[r - 1];
    double log_sum = 0.0;
    for (int k = 0; k < r; ++k) log_sum += std::log(id.singular_values[k]);
    id.observability_index = std::exp(log_sum / r) / std::sqrt(std::max<Eigen::Index>(1, a.r.size()));
  }
  if (r < param::count) id.unidentifiable = describe_null_space(D.asDiagonal() * V.rightCols(param::count - r));
  problem.identifiability = id;
  return problem.identifiability;
}

double information_criterion(double rss_position_mm2, int position_residuals, double rss_rotation_rad2,
                             int rotation_residuals, int parameter_count) {
  constexpr double kTiny = 1e-300;
  double bic = 0.0;
  if (position_residuals > 0) bic += position_residuals * std::log(std::max(kTiny, rss_position_mm2 / position_residuals));
  if (rotation_residuals > 0) bic += rotation_residuals * std::log(std::max(kTiny, rss_rotation_rad2 / rotation_residuals));
  bic += parameter_count * std::log(std::max(1, position_residuals + rotation_residuals));
  return bic;
}

CalibrationFit fit_calibration(CalibrationProblem& problem, const std::vector<EffectTerm>& terms,
                               const std::vector<int>& stops, const CalibratedModel& start) {
  const int n_alpha = effective_columns(problem);
  CalibratedModel probe;
  probe.terms = terms;
  const int n_beta = probe.coefficient_count();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n_alpha + n_beta);
  z.head(n_alpha) = alpha_from(problem, start.geometry_delta);
  // Keep the coefficients of terms the start model already has.
  for (size_t t = 0; t < terms.size(); ++t) {
    for (size_t u = 0; u < start.terms.size(); ++u) {
      if (start.terms[u].effect == terms[t].effect && start.terms[u].leg == terms[t].leg) {
        const int k = terms[t].effect->parameters_per_leg();
        z.segment(n_alpha + probe.first_coefficient(t), k) = start.coefficients.segment(start.first_coefficient(u), k);
      }
    }
  }

  CalibrationFit fit;
  std::vector<StopLinearization> lin;
  CalibratedModel model = model_from(problem, terms, z);
  linearize_all(problem, model, stops, true, lin);
  Assembled current;
  assemble(problem, model, stops, lin, true, current);
  double lambda = 1e-6;
  for (int iteration = 0; iteration < problem.options.max_iterations; ++iteration) {
    fit.iterations = iteration + 1;
    const Eigen::MatrixXd H = current.J.transpose() * current.J;
    const Eigen::VectorXd g = current.J.transpose() * current.r;
    Eigen::VectorXd diag = H.diagonal().cwiseMax(1e-12 * std::max(1e-300, H.diagonal().maxCoeff()));
    const double rss = current.weighted_rss();
    bool accepted = false;
    while (lambda < 1e10) {
      Eigen::MatrixXd A = H;
      A.diagonal() += lambda * diag;
      const Eigen::VectorXd step = A.ldlt().solve(g);
      const double predicted_decrease = step.dot(g);
      if (!(predicted_decrease > 1e-12 * rss)) {
        fit.converged = true;
        break;
      }
      const Eigen::VectorXd z_trial = z + step;
      const CalibratedModel trial_model = model_from(problem, terms, z_trial);
      std::vector<StopLinearization> trial_lin;
      linearize_all(problem, trial_model, stops, true, trial_lin);
      Assembled trial;
      assemble(problem, trial_model, stops, trial_lin, true, trial);
      if (trial.failed <= current.failed && trial.weighted_rss() < rss) {
        const double decrease = rss - trial.weighted_rss();
        z = z_trial;
        model = trial_model;
        current = std::move(trial);
        lin = std::move(trial_lin);
        lambda = std::max(1e-12, lambda * 0.1);
        accepted = true;
        if (decrease <= 1e-10 * rss) fit.converged = true;
        break;
      }
      lambda *= 10.0;
    }
    // No step lowers the residual even when damped to a gradient step: a stationary point.
    if (!accepted) fit.converged = true;
    if (fit.converged) break;
  }

  fit.model = model;
  fit.model.owned = start.owned;
  fit.failed_stops = current.failed;
  fit.rss_position_mm2 = current.rss_position;
  fit.rss_rotation_rad2 = current.rss_rotation;
  fit.position_residuals = current.n_position;
  fit.rotation_residuals = current.n_rotation;
  fit.parameter_count = n_alpha + n_beta;
  fit.information_criterion = information_criterion(current.rss_position, current.n_position, current.rss_rotation,
                                                    current.n_rotation, fit.parameter_count);
  const int dof = std::max(1, static_cast<int>(current.r.size()) - fit.parameter_count);
  const double s2 = current.weighted_rss() / dof;
  fit.residual_sigma_mm = std::sqrt(s2);
  const Eigen::MatrixXd H = current.J.transpose() * current.J;
  const Eigen::MatrixXd covariance =
      s2 * H.ldlt().solve(Eigen::MatrixXd::Identity(fit.parameter_count, fit.parameter_count));
  if (problem.identifiability.basis.size()) {
    const Eigen::MatrixXd& B = problem.identifiability.basis;
    const Eigen::MatrixXd cov_theta = B * covariance.topLeftCorner(n_alpha, n_alpha) * B.transpose();
    fit.geometry_std = cov_theta.diagonal().cwiseMax(0.0).cwiseSqrt();
  } else {
    fit.geometry_std = covariance.topLeftCorner(n_alpha, n_alpha).diagonal().cwiseMax(0.0).cwiseSqrt();
  }
  fit.coefficient_covariance = covariance.bottomRightCorner(n_beta, n_beta);
  fit.weighted_jacobian = std::move(current.J);
  fit.weighted_residual = std::move(current.r);
  fit.rows = std::move(current.rows);
  fit.stops = stops;
  fit.J_x_q.resize(stops.size());
  fit.J_x_params.resize(stops.size());
  for (size_t j = 0; j < stops.size(); ++j) {
    fit.J_x_q[j] = lin[j].ok ? Matrix6(lin[j].J_x_params.middleCols<6>(param::joint_offset)) : Matrix6::Zero();
    fit.J_x_params[j] = lin[j].ok ? lin[j].J_x_params : ParameterJacobian::Zero();
  }
  return fit;
}

}  // namespace hexaglide
