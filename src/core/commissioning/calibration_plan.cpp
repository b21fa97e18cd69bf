#include "hexaglide/commissioning/calibration_plan.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "hexaglide/diagnosis/calibration.hpp"
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/kinematics/jacobians.hpp"
#include "detail/splitmix_stream.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

using hexaglide::kPi;

// One planned effect: its coefficients per leg, names, typical sizes (the column scales), and
// whether its basis depends on the order of the stops.
struct EffectColumns {
  std::string effect;
  std::vector<std::string> names;
  std::vector<double> scales;
  bool order_dependent = false;
};

std::vector<EffectColumns> planned_effects(const PlanOptions& o) {
  std::vector<EffectColumns> out;
  for (size_t k = 0; k < o.effects.size(); ++k) {
    const std::string& e = o.effects[k];
    const std::string pointer = "/effects/" + std::to_string(k);
    for (size_t j = 0; j < k; ++j) {
      if (o.effects[j] == e) throw InvalidInput(pointer, e, "each effect may be listed once");
    }
    if (e == "backlash") out.push_back({e, {"dead_band_mm"}, {0.02}, true});
    else if (e == "lead_scale") out.push_back({e, {"scale_error_mm_per_mm"}, {5e-4}, false});
    else if (e == "lead_periodic") out.push_back({e, {"sine_mm", "cosine_mm"}, {0.008, 0.008}, false});
    else if (e == "thermal_growth") out.push_back({e, {"growth_mm_per_h"}, {0.005}, true});
    else if (e == "compliance") {
      throw InvalidInput(pointer, e, "compliance needs a load program; a plan identifies backlash, lead_scale, "
                                     "lead_periodic and thermal_growth");
    } else {
      throw InvalidInput(pointer, e, "unknown effect; plannable: backlash, lead_scale, lead_periodic, thermal_growth");
    }
  }
  return out;
}

void validate(const PlanOptions& o, bool plan_request = true) {
  auto positive = [](double v, const char* pointer) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InvalidInput(pointer, value_text(v), "must be a positive number");
  };
  auto non_negative = [](double v, const char* pointer) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw InvalidInput(pointer, value_text(v), "must be a finite number >= 0");
  };
  positive(o.instrument.position_noise_mm, "/instrument/position_noise_mm");
  if (o.instrument.full_pose) positive(o.instrument.rotation_noise_rad, "/instrument/rotation_noise_rad");
  non_negative(o.workspace.half_range_xy_mm, "/workspace/half_range_xy_mm");
  non_negative(o.workspace.half_range_z_mm, "/workspace/half_range_z_mm");
  non_negative(o.workspace.half_range_rotation_rad, "/workspace/half_range_rotation_rad");
  non_negative(o.target_accuracy_mm, "/target_accuracy_mm");
  positive(o.screw_lead_mm, "/screw_lead_mm");
  positive(o.speed_mm_per_s, "/speed_mm_per_s");
  non_negative(o.dwell_s, "/dwell_s");
  if (o.stops < 0 || o.stops > 5000) throw InvalidInput("/stops", std::to_string(o.stops), "must be 0 to 5000");
  if (o.max_stops < 1 || o.max_stops > 5000) {
    throw InvalidInput("/max_stops", std::to_string(o.max_stops), "must be 1 to 5000");
  }
  if (o.candidates < 2 || o.candidates > 20000) {
    throw InvalidInput("/candidates", std::to_string(o.candidates), "must be 2 to 20000");
  }
  if (o.exchange_passes < 0 || o.exchange_passes > 10) {
    throw InvalidInput("/exchange_passes", std::to_string(o.exchange_passes), "must be 0 to 10");
  }
  if (o.reference_every < 0) throw InvalidInput("/reference_every", std::to_string(o.reference_every), "must be >= 0");
  if (o.nonlinear_draws < 0 || o.nonlinear_draws > 10000) {
    throw InvalidInput("/nonlinear_draws", std::to_string(o.nonlinear_draws), "must be 0 to 10000");
  }
  if (o.order_trials < 1 || o.order_trials > 1000) {
    throw InvalidInput("/order_trials", std::to_string(o.order_trials), "must be 1 to 1000");
  }
  if (plan_request && o.stops == 0 && o.target_accuracy_mm == 0.0) {
    throw InvalidInput("/stops", "0", "give the number of stops or a target_accuracy_mm to reach");
  }
}

// Rows of one stop: the measured components, each divided by its noise.
std::vector<int> measured_rows(const PlanInstrument& instrument) {
  if (instrument.full_pose) return {0, 1, 2, 3, 4, 5};
  return {0, 1, 2};
}

struct StopJacobian {
  ParameterJacobian J;  // J_x_params at the nominal geometry
  bool ok = false;
};

StopJacobian stop_jacobian(const Geometry& nominal, const Pose& X, const JointVector& q) {
  StopJacobian s;
  s.ok = jacobian_x_params(nominal, X, q, s.J);
  return s;
}

// Basis value of effect column j (of the effect's coefficients) for a leg at a stop.
double effect_basis(const EffectColumns& e, int j, double q_mm, double direction, double hours, double lead_mm) {
  if (e.effect == "backlash") return -0.5 * direction;
  if (e.effect == "lead_scale") return q_mm;
  if (e.effect == "lead_periodic") {
    const double a = 2.0 * kPi * q_mm / lead_mm;
    return j == 0 ? std::sin(a) : std::cos(a);
  }
  return hours;  // thermal_growth
}

int effect_column_count(const std::vector<EffectColumns>& effects, bool order_dependent_too) {
  int n = 0;
  for (const EffectColumns& e : effects) {
    if (!e.order_dependent || order_dependent_too) n += kLegCount * static_cast<int>(e.names.size());
  }
  return n;
}

// The scaled rows of one stop: [geometry in α (basis_scaled: 60 × r) | effect columns].
// weighted: rows divided by the noise (identification); else position rows in mm (evaluation).
Eigen::MatrixXd stop_rows(const StopJacobian& sj, const JointVector& q, const JointVector& direction, double hours,
                          const Eigen::MatrixXd& basis_scaled, const std::vector<EffectColumns>& effects,
                          bool order_dependent_too, const PlanOptions& o, bool weighted) {
  const std::vector<int> rows = weighted ? measured_rows(o.instrument) : std::vector<int>{0, 1, 2};
  const int r = static_cast<int>(basis_scaled.cols());
  Eigen::MatrixXd A(rows.size(), r + effect_column_count(effects, order_dependent_too));
  for (size_t k = 0; k < rows.size(); ++k) {
    const int c = rows[k];
    const double w = !weighted ? 1.0 : (c < 3 ? 1.0 / o.instrument.position_noise_mm : 1.0 / o.instrument.rotation_noise_rad);
    A.row(k).head(r) = w * (sj.J.row(c) * basis_scaled);
    int col = r;
    for (const EffectColumns& e : effects) {
      if (e.order_dependent && !order_dependent_too) continue;
      for (int leg = 0; leg < kLegCount; ++leg) {
        for (size_t j = 0; j < e.names.size(); ++j) {
          A(k, col++) = w * sj.J(c, param::joint_offset + leg) *
                        effect_basis(e, static_cast<int>(j), q[leg], direction[leg], hours, o.screw_lead_mm) *
                        e.scales[j];
        }
      }
    }
  }
  return A;
}

struct Subspace {
  Eigen::MatrixXd basis_scaled;  // D·V_r: θ = basis_scaled·α
  Eigen::MatrixXd projection;    // α = V_rᵀ·D⁻¹·θ
  int r = 0;
};

Subspace identifiable_subspace(const std::vector<StopJacobian>& jacobians, const PlanOptions& o) {
  const std::vector<int> rows = measured_rows(o.instrument);
  const ParameterVector D = geometric_parameter_scales();
  Eigen::MatrixXd J(jacobians.size() * rows.size(), param::count);
  Eigen::Index row = 0;
  for (const StopJacobian& s : jacobians) {
    for (int c : rows) {
      const double w = c < 3 ? 1.0 / o.instrument.position_noise_mm : 1.0 / o.instrument.rotation_noise_rad;
      J.row(row++) = w * s.J.row(c).cwiseProduct(D.transpose());
    }
  }
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  Subspace s;
  while (s.r < sv.size() && sv[s.r] > 1e-6 * sv[0] && sv[s.r] > 0.0) ++s.r;
  const Eigen::MatrixXd V = svd.matrixV().leftCols(s.r);
  s.basis_scaled = D.asDiagonal() * V;
  s.projection = V.transpose() * D.cwiseInverse().asDiagonal();
  return s;
}

ObservabilityIndices indices_of(const Eigen::MatrixXd& A) {
  ObservabilityIndices idx;
  idx.rows = static_cast<int>(A.rows());
  idx.parameters = static_cast<int>(A.cols());
  if (A.rows() < A.cols() || A.cols() == 0) return idx;
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(A);
  const Eigen::VectorXd s = svd.singularValues();
  const double smax = s[0], smin = s[s.size() - 1];
  double log_sum = 0.0;
  for (Eigen::Index k = 0; k < s.size(); ++k) log_sum += std::log(std::max(s[k], 1e-300));
  idx.log_det_information = 2.0 * log_sum;
  idx.product_index_O1 = std::exp(log_sum / s.size()) / std::sqrt(static_cast<double>(A.rows()));
  idx.min_singular_value = smin;
  idx.condition_number = smin > 0.0 ? smax / smin : INFINITY;
  idx.noise_amplification_index = smax > 0.0 ? smin * smin / smax : 0.0;
  return idx;
}

double log_det_gain(const Eigen::MatrixXd& A_c, const Eigen::MatrixXd& Minv) {
  Eigen::MatrixXd S = A_c * Minv * A_c.transpose();
  S.diagonal().array() += 1.0;
  const Eigen::LLT<Eigen::MatrixXd> llt(S);
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

void add_to_inverse(Eigen::MatrixXd& Minv, const Eigen::MatrixXd& A_c, double sign) {
  // (M ± AᵀA)⁻¹ = M⁻¹ − M⁻¹Aᵀ(±I + A M⁻¹ Aᵀ)⁻¹ A M⁻¹
  const Eigen::MatrixXd B = A_c * Minv;
  Eigen::MatrixXd S = B * A_c.transpose();
  S.diagonal().array() += sign;
  Minv -= B.transpose() * S.ldlt().solve(B);
}

struct Candidates {
  std::vector<Pose> poses;
  std::vector<JointVector> q;
  std::vector<StopJacobian> jacobians;
};

Candidates draw_candidates(const Geometry& nominal, const PlanOptions& o) {
  detail::SplitMixStream rng(o.seed, {31});
  Candidates c;
  const PlanWorkspace& w = o.workspace;
  for (int attempt = 0; attempt < 20 * o.candidates && static_cast<int>(c.poses.size()) < o.candidates; ++attempt) {
    const Vector3 p = nominal.home.position_B_mm + Vector3(rng.symmetric(w.half_range_xy_mm),
                                                           rng.symmetric(w.half_range_xy_mm),
                                                           rng.symmetric(w.half_range_z_mm));
    const Vector3 e(rng.symmetric(w.half_range_rotation_rad), rng.symmetric(w.half_range_rotation_rad),
                    rng.symmetric(w.half_range_rotation_rad));
    const Pose X = Pose::from_euler(p, nominal.home.euler_rad() + e);
    const IkResult ik = inverse_kinematics(nominal, X, true);
    if (!ik.ok()) continue;
    StopJacobian sj = stop_jacobian(nominal, X, ik.q_mm);
    if (!sj.ok) continue;
    c.poses.push_back(X);
    c.q.push_back(ik.q_mm);
    c.jacobians.push_back(sj);
  }
  return c;
}

// The evaluation matrix S = mean_k G_kᵀG_k of the position rows (mm per scaled parameter), backlash
// at +1, thermal drift zero: predicted accuracy² = trace(C·S)/3.
Eigen::MatrixXd evaluation_matrix(const std::vector<StopJacobian>& jacobians, const std::vector<JointVector>& q,
                                  const Subspace& sub, const std::vector<EffectColumns>& effects, bool order_dependent_too,
                                  const PlanOptions& o) {
  const int p = sub.r + effect_column_count(effects, order_dependent_too);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(p, p);
  for (size_t k = 0; k < jacobians.size(); ++k) {
    const Eigen::MatrixXd G = stop_rows(jacobians[k], q[k], JointVector::Ones(), 0.0, sub.basis_scaled, effects,
                                        order_dependent_too, o, false);
    S += G.transpose() * G;
  }
  return S / std::max<size_t>(1, jacobians.size());
}

std::vector<PlannedParameter> parameters_of(const Eigen::MatrixXd& C, const Subspace& sub,
                                            const std::vector<EffectColumns>& effects) {
  std::vector<PlannedParameter> out;
  const Eigen::MatrixXd Cg = sub.basis_scaled * C.topLeftCorner(sub.r, sub.r) * sub.basis_scaled.transpose();
  for (int k = 0; k < param::count; ++k) {
    out.push_back({geometric_parameter_name(k), geometric_parameter_leg(k), std::sqrt(std::max(0.0, Cg(k, k)))});
  }
  int col = sub.r;
  for (const EffectColumns& e : effects) {
    for (int leg = 0; leg < kLegCount; ++leg) {
      for (size_t j = 0; j < e.names.size(); ++j, ++col) {
        out.push_back({e.effect + ":" + e.names[j], leg, std::sqrt(std::max(0.0, C(col, col))) * e.scales[j]});
      }
    }
  }
  return out;
}

// The measured components of the program (rows weighted by the noise, as in stop_rows) predicted
// for the parameters z = [α | effect coefficients in their scales]: FK of the perturbed geometry at
// the commanded joints plus the joint zeros and the effects' joint corrections. Exact, not linearised.
class ProgramMeasurement {
 public:
  ProgramMeasurement(const Geometry& nominal, const PlanOptions& o, const std::vector<PlannedStop>& program,
                     const Subspace& sub, const std::vector<EffectColumns>& effects)
      : nominal_(nominal), o_(o), program_(program), sub_(sub), effects_(effects), rows_(measured_rows(o.instrument)) {}

  // False when the perturbed machine cannot be assembled at a stop.
  bool operator()(const Eigen::VectorXd& z, Eigen::VectorXd& f) const {
    const ParameterVector theta = sub_.basis_scaled * z.head(sub_.r);
    JointVector offset_mm = JointVector::Zero();
    const Geometry g = perturbed_geometry(nominal_, theta, &offset_mm);
    const double t0 = program_.empty() ? 0.0 : program_.front().t_s;
    f.resize(static_cast<Eigen::Index>(program_.size() * rows_.size()));
    for (size_t k = 0; k < program_.size(); ++k) {
      const PlannedStop& s = program_[k];
      JointVector travel = s.q_mm + offset_mm;
      int col = sub_.r;
      for (const EffectColumns& e : effects_) {
        for (int leg = 0; leg < kLegCount; ++leg) {
          for (size_t j = 0; j < e.names.size(); ++j) {
            travel[leg] += z[col++] * e.scales[j] *
                           effect_basis(e, static_cast<int>(j), s.q_mm[leg], s.direction[leg], (s.t_s - t0) / 3600.0,
                                        o_.screw_lead_mm);
          }
        }
      }
      const FkResult fk = forward_kinematics(g, travel, s.target);
      if (fk.status != FkStatus::converged) return false;
      const Vector6 c = fk.pose->components();
      for (size_t r = 0; r < rows_.size(); ++r) {
        const int component = rows_[r];
        const double w = component < 3 ? 1.0 / o_.instrument.position_noise_mm : 1.0 / o_.instrument.rotation_noise_rad;
        f[static_cast<Eigen::Index>(k * rows_.size() + r)] = w * c[component];
      }
    }
    return true;
  }

 private:
  const Geometry& nominal_;
  const PlanOptions& o_;
  const std::vector<PlannedStop>& program_;
  const Subspace& sub_;
  const std::vector<EffectColumns>& effects_;
  std::vector<int> rows_;
};

// The second moment E[δ·δᵀ] of the least-squares error beyond the linear prediction C = (AᵀA)⁻¹.
// Linear theory: δ₁ = C·Aᵀ·ε (ε the weighted noise). The fit really solves Aᵀ(ε − A·δ − g(δ)) = 0
// (to the order kept here), g(δ) = f(δ) − f(0) − A·δ the model's exact nonlinear remainder along
// its own error; solved for drawn ε (antithetic pairs ±ε) by the fixed point δ = δ₁ − C·Aᵀ·g(δ).
// The weakly identified directions' errors (tens of tolerances with a position-only instrument)
// leak through the curvature into the best-determined ones, whose linear σ is a few thousandths of
// a tolerance: that leak is what the linear prediction omits. The change of the Jacobian along the
// error, times the residual, is left out: including it (Gauss–Newton with ∂A/∂v along the weak
// directions) changed the realized χ²/dof of calibration_plan_proof_test by less than 0.01.
// Returns E[δδᵀ] − C (zeros when draws is 0).
Eigen::MatrixXd nonlinear_correction(const ProgramMeasurement& measure, const Eigen::MatrixXd& A,
                                     const Eigen::MatrixXd& C, int draws, std::uint64_t seed) {
  const Eigen::Index p = A.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(p, p);
  if (draws == 0) return M;
  Eigen::VectorXd f0;
  if (!measure(Eigen::VectorXd::Zero(p), f0)) return M;
  const Eigen::MatrixXd G = C * A.transpose();  // δ₁ = G·ε
  detail::SplitMixStream rng(seed, {33});
  int used = 0;
  Eigen::VectorXd eps(A.rows()), f;
  for (int d = 0; d < draws; ++d) {
    for (Eigen::Index i = 0; i < eps.size(); ++i) eps[i] = rng.gaussian();
    for (double sign : {1.0, -1.0}) {
      const Eigen::VectorXd delta1 = sign * (G * eps);
      Eigen::VectorXd delta = delta1;
      bool ok = true;
      for (int iteration = 0; iteration < 4 && ok; ++iteration) {
        ok = measure(delta, f);
        if (ok) delta = delta1 - G * (f - f0 - A * delta);
      }
      if (!ok) continue;
      const Eigen::VectorXd change = delta - delta1;
      M += delta1 * change.transpose() + change * delta1.transpose() + change * change.transpose();
      ++used;
    }
  }
  return used > 0 ? Eigen::MatrixXd(M / used) : M;
}

}  // namespace

void time_and_direction(std::vector<PlannedStop>& program, const PlanOptions& o) {
  JointVector direction = JointVector::Ones();
  JointVector previous = JointVector::Zero();
  double t = 0.0;
  for (size_t k = 0; k < program.size(); ++k) {
    PlannedStop& s = program[k];
    s.index = static_cast<int>(k);
    t += (s.q_mm - previous).cwiseAbs().maxCoeff() / o.speed_mm_per_s + o.dwell_s;
    for (int i = 0; i < kLegCount; ++i) {
      const double move = s.q_mm[i] - previous[i];
      if (std::abs(move) > 1e-9) direction[i] = move > 0.0 ? 1.0 : -1.0;
    }
    s.direction = direction;
    s.t_s = t;
    previous = s.q_mm;
  }
}

std::vector<Pose> plan_candidates(const Geometry& nominal, const PlanOptions& options) {
  validate_geometry(nominal);
  validate(options, false);
  return draw_candidates(nominal, options).poses;
}

namespace {

PlanPrediction predict_program(const Geometry& nominal, const PlanOptions& o, const std::vector<PlannedStop>& program,
                               const std::vector<Pose>& evaluation, bool nonlinear) {
  const std::vector<EffectColumns> effects = planned_effects(o);
  std::vector<StopJacobian> J;
  for (const PlannedStop& s : program) {
    J.push_back(stop_jacobian(nominal, s.target, s.q_mm));
    if (!J.back().ok) throw InvalidInput("/program/" + std::to_string(s.index), "singular", "a stop is singular");
  }
  const Subspace sub = identifiable_subspace(J, o);
  const double t0 = program.empty() ? 0.0 : program.front().t_s;
  Eigen::MatrixXd A(0, 0);
  std::vector<Eigen::MatrixXd> blocks;
  Eigen::Index rows = 0;
  for (size_t k = 0; k < program.size(); ++k) {
    blocks.push_back(stop_rows(J[k], program[k].q_mm, program[k].direction, (program[k].t_s - t0) / 3600.0,
                               sub.basis_scaled, effects, true, o, true));
    rows += blocks.back().rows();
  }
  const int p = sub.r + effect_column_count(effects, true);
  A.resize(rows, p);
  rows = 0;
  for (const Eigen::MatrixXd& b : blocks) {
    A.middleRows(rows, b.rows()) = b;
    rows += b.rows();
  }
  PlanPrediction out;
  out.indices = indices_of(A);
  out.identifiable_geometric = sub.r;
  if (A.rows() < p) {
    throw InvalidInput("/stops", std::to_string(program.size()),
                       "too few stops: the plan has " + std::to_string(A.rows()) + " measured components for " +
                           std::to_string(p) + " parameters");
  }
  const Eigen::MatrixXd information = A.transpose() * A;
  const Eigen::MatrixXd C_linear = information.ldlt().solve(Eigen::MatrixXd::Identity(p, p));
  Eigen::MatrixXd C = C_linear;
  if (nonlinear && o.nonlinear_draws > 0) {
    const ProgramMeasurement measure(nominal, o, program, sub, effects);
    C += nonlinear_correction(measure, A, C_linear, o.nonlinear_draws, o.seed);
  }
  out.parameters = parameters_of(C, sub, effects);
  std::vector<StopJacobian> Je;
  std::vector<JointVector> qe;
  for (const Pose& X : evaluation) {
    const IkResult ik = inverse_kinematics(nominal, X, false);
    if (!ik.ok()) continue;
    StopJacobian sj = stop_jacobian(nominal, X, ik.q_mm);
    if (!sj.ok) continue;
    Je.push_back(sj);
    qe.push_back(ik.q_mm);
  }
  const Eigen::MatrixXd S = evaluation_matrix(Je, qe, sub, effects, true, o);
  // Thermal columns are not part of the evaluation (the drift is zero at the reference). The pose
  // accuracy is the first-order propagation of the linear covariance: the nonlinear part moves the
  // parameters along combinations that compensate one another in the measured (and so in every)
  // pose, which a linear evaluation of the pose would not see.
  out.predicted_accuracy_mm = std::sqrt(std::max(0.0, (C_linear * S).trace() / 3.0));
  out.basis = sub.basis_scaled;
  out.projection = sub.projection;
  out.alpha_covariance = C.topLeftCorner(sub.r, sub.r);
  return out;
}

}  // namespace

PlanPrediction predict_plan(const Geometry& nominal, const PlanOptions& o, const std::vector<PlannedStop>& program,
                            const std::vector<Pose>& evaluation) {
  validate(o, false);
  return predict_program(nominal, o, program, evaluation, true);
}

CalibrationPlan plan_calibration(const Geometry& nominal, const PlanOptions& o) {
  validate_geometry(nominal);
  validate(o);
  const std::vector<EffectColumns> effects = planned_effects(o);
  const Candidates cand = draw_candidates(nominal, o);
  const int n_cand = static_cast<int>(cand.poses.size());
  if (n_cand < 2) {
    throw InvalidInput("/workspace", std::to_string(n_cand) + " of " + std::to_string(o.candidates) + " reachable",
                       "an unreachable plan: almost no pose of the workspace box is reachable within the joint "
                       "strokes; shrink the ranges");
  }
  const Subspace sub = identifiable_subspace(cand.jacobians, o);
  const int rows_per_stop = static_cast<int>(measured_rows(o.instrument).size());
  const int p_sel = sub.r + effect_column_count(effects, false);
  const int p_all = sub.r + effect_column_count(effects, true);
  const int needed = (p_all + rows_per_stop - 1) / rows_per_stop;
  if (o.stops > 0 && o.stops < needed) {
    throw InvalidInput("/stops", std::to_string(o.stops),
                       "too few stops: " + std::to_string(p_all) + " parameters need at least " +
                           std::to_string(needed) + " stops of " + std::to_string(rows_per_stop) + " measured components");
  }
  if (o.stops > n_cand) {
    throw InvalidInput("/stops", std::to_string(o.stops),
                       "more stops than reachable candidate poses (" + std::to_string(n_cand) + "); raise candidates");
  }

  // Selection rows (geometry and joint-position effects) of every candidate.
  std::vector<Eigen::MatrixXd> A;
  Eigen::MatrixXd information = Eigen::MatrixXd::Zero(p_sel, p_sel);
  for (int c = 0; c < n_cand; ++c) {
    A.push_back(stop_rows(cand.jacobians[c], cand.q[c], JointVector::Ones(), 0.0, sub.basis_scaled, effects, false, o, true));
    information += A.back().transpose() * A.back();
  }
  const double epsilon = 1e-8 * information.trace() / (p_sel * n_cand);
  const Eigen::MatrixXd S_sel = evaluation_matrix(cand.jacobians, cand.q, sub, effects, false, o);

  const int max_n = o.stops > 0 ? o.stops : std::min(o.max_stops, n_cand);
  Eigen::MatrixXd Minv = Eigen::MatrixXd::Identity(p_sel, p_sel) / epsilon;
  std::vector<char> chosen(n_cand, 0);
  std::vector<int> selected;
  CalibrationPlan plan;
  plan.candidate_count = n_cand;
  plan.effects = o.effects;
  const int curve_start = (p_sel + rows_per_stop - 1) / rows_per_stop + 1;
  for (int n = 0; n < max_n; ++n) {
    int best = -1;
    double best_gain = -INFINITY;
    for (int c = 0; c < n_cand; ++c) {
      if (chosen[c]) continue;
      const double g = log_det_gain(A[c], Minv);
      if (g > best_gain) {
        best_gain = g;
        best = c;
      }
    }
    chosen[best] = 1;
    selected.push_back(best);
    add_to_inverse(Minv, A[best], 1.0);
    if (n + 1 >= curve_start) {
      if (plan.accuracy_curve_mm.empty()) plan.first_curve_stops = n + 1;
      const double accuracy = std::sqrt(std::max(0.0, (Minv * S_sel).trace() / 3.0));
      plan.accuracy_curve_mm.push_back(accuracy);
      if (o.target_accuracy_mm > 0.0 && accuracy <= o.target_accuracy_mm && plan.smallest_stops_for_target == 0) {
        plan.smallest_stops_for_target = n + 1;
        if (o.stops == 0) break;
      }
    }
  }
  plan.target_reached = plan.smallest_stops_for_target > 0;
  const int N = std::max(needed, static_cast<int>(selected.size()));
  while (static_cast<int>(selected.size()) < N) {  // the target came before the parameters were covered
    int best = -1;
    double best_gain = -INFINITY;
    for (int c = 0; c < n_cand; ++c) {
      if (chosen[c]) continue;
      const double g = log_det_gain(A[c], Minv);
      if (g > best_gain) best_gain = g, best = c;
    }
    chosen[best] = 1;
    selected.push_back(best);
    add_to_inverse(Minv, A[best], 1.0);
  }

  // Fedorov exchange: replace a chosen stop by the candidate that raises det the most.
  for (int pass = 0; pass < o.exchange_passes; ++pass) {
    int swaps = 0;
    for (size_t s = 0; s < selected.size(); ++s) {
      const int out = selected[s];
      Eigen::MatrixXd Mdown = Minv;
      add_to_inverse(Mdown, A[out], -1.0);
      const double keep = log_det_gain(A[out], Mdown);
      int best = -1;
      double best_gain = keep + 1e-9;
      for (int c = 0; c < n_cand; ++c) {
        if (chosen[c]) continue;
        const double g = log_det_gain(A[c], Mdown);
        if (g > best_gain) best_gain = g, best = c;
      }
      if (best < 0) continue;
      chosen[out] = 0;
      chosen[best] = 1;
      selected[s] = best;
      Minv = Mdown;
      add_to_inverse(Minv, A[best], 1.0);
      ++swaps;
    }
    if (swaps == 0) break;
  }

  // Order: nearest-neighbour tour (short), a zigzag in mean joint travel (alternating directions),
  // and random permutations; with order-dependent effects keep the one with the best D-criterion.
  bool order_dependent = false;
  for (const EffectColumns& e : effects) order_dependent = order_dependent || e.order_dependent;
  const IkResult home_ik = inverse_kinematics(nominal, nominal.home, true);
  auto build = [&](const std::vector<int>& order) {
    std::vector<PlannedStop> program;
    auto reference = [&]() {
      PlannedStop s;
      s.reference = true;
      s.target = nominal.home;
      s.q_mm = home_ik.q_mm;
      program.push_back(s);
    };
    const bool references = order_dependent && o.reference_every > 0 && home_ik.ok();
    if (references) reference();
    for (size_t k = 0; k < order.size(); ++k) {
      PlannedStop s;
      s.candidate = order[k];
      s.target = cand.poses[order[k]];
      s.q_mm = cand.q[order[k]];
      program.push_back(s);
      if (references && (k + 1) % o.reference_every == 0 && k + 1 < order.size()) reference();
    }
    if (references) reference();
    time_and_direction(program, o);
    return program;
  };
  std::vector<std::vector<int>> orders;
  {
    std::vector<int> left = selected, tour;
    JointVector at = home_ik.ok() ? home_ik.q_mm : JointVector::Zero();
    while (!left.empty()) {
      size_t best = 0;
      for (size_t k = 1; k < left.size(); ++k) {
        if ((cand.q[left[k]] - at).cwiseAbs().maxCoeff() < (cand.q[left[best]] - at).cwiseAbs().maxCoeff()) best = k;
      }
      tour.push_back(left[best]);
      at = cand.q[left[best]];
      left.erase(left.begin() + best);
    }
    orders.push_back(tour);
  }
  if (order_dependent) {
    std::vector<int> by_mean = selected;
    std::sort(by_mean.begin(), by_mean.end(), [&](int a, int b) { return cand.q[a].mean() < cand.q[b].mean(); });
    std::vector<int> zigzag;
    for (size_t lo = 0, hi = by_mean.size(); lo < hi;) {
      zigzag.push_back(by_mean[lo++]);
      if (lo < hi) zigzag.push_back(by_mean[--hi]);
    }
    orders.push_back(zigzag);
    detail::SplitMixStream rng(o.seed, {32});
    for (int trial = static_cast<int>(orders.size()); trial < o.order_trials; ++trial) {
      std::vector<int> perm = selected;
      for (size_t k = perm.size(); k > 1; --k) std::swap(perm[k - 1], perm[static_cast<size_t>(rng.uniform() * k)]);
      orders.push_back(perm);
    }
  }
  std::vector<PlannedStop> best_program;
  PlanPrediction best_prediction;
  double best_criterion = -INFINITY;
  for (const std::vector<int>& order : orders) {
    std::vector<PlannedStop> program = build(order);
    PlanPrediction prediction = predict_program(nominal, o, program, cand.poses, false);
    if (prediction.indices.log_det_information > best_criterion) {
      best_criterion = prediction.indices.log_det_information;
      best_program = std::move(program);
      best_prediction = std::move(prediction);
    }
  }
  // The chosen order's prediction with what linearisation omits (the criterion above is linear).
  best_prediction = predict_program(nominal, o, best_program, cand.poses, true);
  plan.program = best_program;
  plan.measured_stops = static_cast<int>(selected.size());
  plan.reference_stops = static_cast<int>(plan.program.size()) - plan.measured_stops;
  plan.indices = best_prediction.indices;
  plan.parameters = best_prediction.parameters;
  plan.predicted_accuracy_mm = best_prediction.predicted_accuracy_mm;
  plan.identifiable_geometric = best_prediction.identifiable_geometric;
  for (const PlannedStop& s : plan.program) {
    for (int i = 0; i < kLegCount; ++i) (s.direction[i] > 0 ? plan.forward_approaches : plan.reverse_approaches)[i] += 1;
  }
  return plan;
}

}  // namespace hexaglide
