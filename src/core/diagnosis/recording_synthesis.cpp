#include "hexaglide/diagnosis/recording_synthesis.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <set>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/kinematics/geometric_parameters.hpp"
#include "hexaglide/kinematics/jacobians.hpp"
#include "detail/splitmix_stream.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

// One stream per purpose (trajectory, noise, ...), so that changing one option does not
// reshuffle the others.
class Stream : public detail::SplitMixStream {
 public:
  Stream(std::uint64_t seed, std::uint64_t purpose) : SplitMixStream(seed, {purpose}) {}
};

enum Purpose : std::uint64_t {
  kTrajectory = 11, kNoise = 12, kTiming = 13, kCovariates = 14, kPhases = 15, kConcealedPhases = 16
};

std::string text(double v) { return std::to_string(v); }

void validate(const SynthesisOptions& o) {
  if (o.stops < 1 || o.stops > 1000000) {
    throw InvalidInput("/stops", std::to_string(o.stops), "the number of stops must be between 1 and 1000000");
  }
  validate_tolerances(o.geometric_errors);
  auto non_negative = [](double v, const char* pointer) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw InvalidInput(pointer, text(v), "must be a finite number >= 0");
  };
  non_negative(o.position_noise_mm, "/position_noise_mm");
  non_negative(o.rotation_noise_rad, "/rotation_noise_rad");
  non_negative(o.half_range_xy_mm, "/half_range_xy_mm");
  non_negative(o.half_range_z_mm, "/half_range_z_mm");
  non_negative(o.half_range_rotation_rad, "/half_range_rotation_rad");
  if (!(o.screw_lead_mm > 0.0) || !std::isfinite(o.screw_lead_mm)) {
    throw InvalidInput("/screw_lead_mm", text(o.screw_lead_mm), "the screw lead must be a positive number");
  }
  std::set<std::string> seen;
  for (size_t e = 0; e < o.effects.size(); ++e) {
    const std::string pointer = "/effects/" + std::to_string(e);
    const HiddenEffect& h = o.effects[e];
    const std::vector<std::string>& known = synthesized_library_effects();
    if (std::find(known.begin(), known.end(), h.effect) == known.end()) {
      throw InvalidInput(pointer + "/effect", h.effect,
                         "unknown effect; known: backlash, lead_scale, lead_periodic, thermal_growth, compliance");
    }
    if (!seen.insert(h.effect).second) {
      throw InvalidInput(pointer + "/effect", h.effect, "each effect may be hidden once (list all its legs)");
    }
    if (h.legs.empty()) throw InvalidInput(pointer + "/legs", "[]", "an effect needs at least one leg");
    std::set<int> legs;
    for (size_t k = 0; k < h.legs.size(); ++k) {
      if (h.legs[k] < 0 || h.legs[k] >= kLegCount || !legs.insert(h.legs[k]).second) {
        throw InvalidInput(pointer + "/legs/" + std::to_string(k), std::to_string(h.legs[k] + 1),
                           "legs must be distinct and between 1 and 6");
      }
    }
    if (!std::isfinite(h.size)) throw InvalidInput(pointer + "/size", text(h.size), "must be a finite number");
  }
  for (size_t e = 0; e < o.concealed.size(); ++e) validate_concealed_effect(o.concealed[e], "/concealed/" + std::to_string(e));
}

bool acts_on(const ConcealedEffect& e, int leg) {
  return e.site == SynthesisSite::all_legs || (e.site == SynthesisSite::geometry && e.legs.empty()) ||
         std::find(e.legs.begin(), e.legs.end(), leg) != e.legs.end();
}

// Unit vector in x, y away from `centre` (zero when the point is on it).
Vector3 radial_xy(const Vector3& p, const Vector3& centre) {
  Vector3 d(p.x() - centre.x(), p.y() - centre.y(), 0.0);
  const double n = d.norm();
  return n > 0.0 ? Vector3(d / n) : Vector3(Vector3::Zero());
}

Matrix3 small_rotation(int axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Vector3::Unit(axis)).toRotationMatrix();
}

// The geometry of the stop: the real geometry with the concealed geometric changes of this stop.
Geometry stop_geometry(const Geometry& real, const std::vector<ConcealedEffect>& effects,
                       const std::vector<JointVector>& values) {
  Geometry g = real;
  Vector3 anchor_centre = Vector3::Zero();
  for (int i = 0; i < kLegCount; ++i) anchor_centre += real.legs[i].base_anchor_B_mm / kLegCount;
  for (size_t e = 0; e < effects.size(); ++e) {
    const ConcealedEffect& c = effects[e];
    if (c.site != SynthesisSite::geometry) continue;
    for (int i = 0; i < kLegCount; ++i) {
      if (!acts_on(c, i)) continue;
      const double v = values[e][i];
      Leg& leg = g.legs[i];
      if (c.target == "bar_length_mm") leg.bar_length_mm += v;
      else if (c.target == "base_radial_mm") leg.base_anchor_B_mm += v * radial_xy(real.legs[i].base_anchor_B_mm, anchor_centre);
      else if (c.target == "base_tangential_mm") {
        leg.base_anchor_B_mm += v * Vector3::UnitZ().cross(radial_xy(real.legs[i].base_anchor_B_mm, anchor_centre));
      }
      else if (c.target == "base_anchor_x_mm") leg.base_anchor_B_mm.x() += v;
      else if (c.target == "base_anchor_y_mm") leg.base_anchor_B_mm.y() += v;
      else if (c.target == "base_anchor_z_mm") leg.base_anchor_B_mm.z() += v;
      else if (c.target == "platform_radial_mm") leg.platform_joint_P_mm += v * radial_xy(real.legs[i].platform_joint_P_mm, Vector3::Zero());
      else if (c.target == "platform_joint_x_mm") leg.platform_joint_P_mm.x() += v;
      else if (c.target == "platform_joint_y_mm") leg.platform_joint_P_mm.y() += v;
      else if (c.target == "platform_joint_z_mm") leg.platform_joint_P_mm.z() += v;
    }
  }
  return g;
}

// θ of `real` against `nominal` in the layout of geometric_parameters.hpp (axis tilts from the
// directions: t = (s_real·e) / (s_real·s_nominal)), joint zero offsets (mm) in the last six entries.
// The synthesizer's own copy, so that it shares no code with the estimator it is meant to test.
ParameterVector true_geometry_delta(const Geometry& nominal, const Geometry& real, const JointVector& offset_mm) {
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
    d[param::joint_offset + i] = offset_mm[i];
  }
  return d;
}

Pose random_pose(const Geometry& nominal, const SynthesisOptions& o, Stream& rng) {
  const Vector3 p = nominal.home.position_B_mm +
                    Vector3(rng.symmetric(o.half_range_xy_mm), rng.symmetric(o.half_range_xy_mm),
                            rng.symmetric(o.half_range_z_mm));
  const Vector3 euler(rng.symmetric(o.half_range_rotation_rad), rng.symmetric(o.half_range_rotation_rad),
                      rng.symmetric(o.half_range_rotation_rad));
  return Pose::from_euler(p, nominal.home.euler_rad() + euler);
}

// Target poses of the pattern; each must be reachable by the nominal geometry inside the stroke.
std::vector<JointVector> commanded_stops(const Geometry& nominal, const SynthesisOptions& o) {
  Stream rng(o.seed, kTrajectory);
  std::vector<JointVector> q;
  q.reserve(o.stops);
  auto push = [&](const Pose& X) {
    const IkResult ik = inverse_kinematics(nominal, X, true);
    if (ik.ok()) q.push_back(ik.q_mm);
    return ik.ok();
  };
  if (o.pattern == TrajectoryPattern::random_stops) {
    for (int attempts = 0; static_cast<int>(q.size()) < o.stops && attempts < 100 * o.stops; ++attempts) {
      push(random_pose(nominal, o, rng));
    }
  } else if (o.pattern == TrajectoryPattern::back_and_forth) {
    constexpr int kStopsPerSweep = 8;
    while (static_cast<int>(q.size()) < o.stops) {
      const Pose a = random_pose(nominal, o, rng), b = random_pose(nominal, o, rng);
      for (int pass = 0; pass < 4 && static_cast<int>(q.size()) < o.stops; ++pass) {
        for (int k = 0; k < kStopsPerSweep && static_cast<int>(q.size()) < o.stops; ++k) {
          double s = static_cast<double>(k) / (kStopsPerSweep - 1);
          if (pass % 2 == 1) s = 1.0 - s;
          push(Pose{(1.0 - s) * a.position_B_mm + s * b.position_B_mm, a.R_BP});
        }
      }
    }
  } else {
    constexpr int nx = 5, ny = 5, nz = 3;
    for (int pass = 0; static_cast<int>(q.size()) < o.stops; ++pass) {
      const Pose r = random_pose(nominal, o, rng);
      for (int iz = 0; iz < nz; ++iz) {
        for (int iy = 0; iy < ny; ++iy) {
          for (int k = 0; k < nx && static_cast<int>(q.size()) < o.stops; ++k) {
            const int ix = (iy % 2 == 0) == (pass % 2 == 0) ? k : nx - 1 - k;
            const Vector3 f(2.0 * ix / (nx - 1) - 1.0, 2.0 * iy / (ny - 1) - 1.0, 2.0 * iz / (nz - 1) - 1.0);
            const Vector3 p = nominal.home.position_B_mm + Vector3(f.x() * o.half_range_xy_mm,
                                                                   f.y() * o.half_range_xy_mm,
                                                                   f.z() * o.half_range_z_mm);
            push(Pose{p, r.R_BP});
          }
        }
      }
    }
  }
  if (static_cast<int>(q.size()) < o.stops) {
    throw InvalidInput("/half_range_xy_mm", text(o.half_range_xy_mm),
                       "too few target poses of the pattern are reachable; shrink the ranges");
  }
  return q;
}

// The platform's real pose with the concealed platform errors of this stop (along and about the
// platform's own axes).
Pose platform_pose(const std::vector<ConcealedEffect>& effects, const std::vector<JointVector>& values, Pose X) {
  static const std::vector<std::string> translations = {"x_mm", "y_mm", "z_mm"};
  static const std::vector<std::string> rotations = {"rx_rad", "ry_rad", "rz_rad"};
  for (size_t e = 0; e < effects.size(); ++e) {
    if (effects[e].site != SynthesisSite::platform) continue;
    const double v = values[e][0];
    for (int a = 0; a < 3; ++a) {
      if (effects[e].target == translations[a]) X.position_B_mm += v * X.R_BP.col(a);
      if (effects[e].target == rotations[a]) X.R_BP = X.R_BP * small_rotation(a, v);
    }
  }
  return X;
}

// What the instrument reads at this stop (before its noise): the platform pose, taken early by the
// timing lag, in the instrument's (offset, rotated, scaled) frame, from the row the shift points
// to. Appends this stop's own reading to `readings`.
Vector6 concealed_reading(const Geometry& nominal, const std::vector<ConcealedEffect>& effects,
                          const std::vector<JointVector>& values, const Pose& fk_pose, const Vector6& previous_true,
                          std::vector<Vector6>& readings) {
  Vector6 c = platform_pose(effects, values, fk_pose).components();
  for (size_t e = 0; e < effects.size(); ++e) {
    if (effects[e].site == SynthesisSite::measurement && effects[e].target == "timing_lag") {
      c += values[e][0] * (previous_true - c);
    }
  }
  Pose X = Pose::from_euler(c.head<3>(), c.tail<3>());
  const Vector3 home_B = nominal.home.position_B_mm;
  static const std::vector<std::string> offsets = {"frame_x_mm", "frame_y_mm", "frame_z_mm"};
  static const std::vector<std::string> rotations = {"frame_rx_rad", "frame_ry_rad", "frame_rz_rad"};
  for (size_t e = 0; e < effects.size(); ++e) {
    if (effects[e].site != SynthesisSite::measurement) continue;
    const double v = values[e][0];
    const std::string& target = effects[e].target;
    for (int a = 0; a < 3; ++a) {
      if (target == offsets[a]) X.position_B_mm[a] += v;
      if (target == rotations[a]) {
        const Matrix3 R = small_rotation(a, v);
        X.position_B_mm = home_B + R * (X.position_B_mm - home_B);
        X.R_BP = R * X.R_BP;
      }
    }
    if (target == "frame_scale") X.position_B_mm = home_B + (1.0 + v) * (X.position_B_mm - home_B);
  }
  readings.push_back(X.components());
  const int k = static_cast<int>(readings.size()) - 1;
  int shift = 0;
  for (size_t e = 0; e < effects.size(); ++e) {
    if (effects[e].site == SynthesisSite::measurement && effects[e].target == "row_shift") {
      shift += static_cast<int>(std::lround(values[e][0]));
    }
  }
  return shift > 0 && k - shift >= 0 ? readings[k - shift] : readings[k];
}

}  // namespace

const std::vector<std::string>& synthesized_library_effects() {
  static const std::vector<std::string> names = {"backlash", "lead_scale", "lead_periodic", "thermal_growth",
                                                 "compliance"};
  return names;
}

const char* to_string(TrajectoryPattern pattern) {
  switch (pattern) {
    case TrajectoryPattern::random_stops: return "random_stops";
    case TrajectoryPattern::back_and_forth: return "back_and_forth";
    case TrajectoryPattern::grid: return "grid";
  }
  return "unknown";
}

TrajectoryPattern trajectory_pattern_from_string(const std::string& name, const std::string& pointer) {
  if (name == "random_stops") return TrajectoryPattern::random_stops;
  if (name == "back_and_forth") return TrajectoryPattern::back_and_forth;
  if (name == "grid") return TrajectoryPattern::grid;
  throw InvalidInput(pointer, name, "unknown pattern; known: random_stops, back_and_forth, grid");
}

SynthesizedRecording synthesize_recording(const Geometry& nominal, const SynthesisOptions& o) {
  return synthesize_recording(nominal, o, nullptr);
}

SynthesizedRecording synthesize_recording(const Geometry& nominal, const SynthesisOptions& o,
                                          const SynthesisProgress& progress) {
  validate(o);
  SynthesizedRecording out;
  SynthesisTruth& truth = out.truth;
  truth.options = o;
  truth.effects = o.effects;
  JointVector offset_mm = JointVector::Zero();
  truth.geometry = sampled_geometry(nominal, o.geometric_errors, o.seed, 0, 0, &offset_mm);
  truth.geometry.name = nominal.name + " (synthetic, seed " + std::to_string(o.seed) + ")";
  truth.geometry_delta = true_geometry_delta(nominal, truth.geometry, offset_mm);
  Stream phases(o.seed, kPhases);
  for (int i = 0; i < kLegCount; ++i) truth.periodic_phase_rad[i] = 2.0 * kPi * phases.uniform();

  truth.concealed = o.concealed;
  truth.concealed_phase_rad.resize(o.concealed.size());
  std::vector<ConcealedEffectRun> runs;
  bool any_geometry = false;
  for (size_t e = 0; e < o.concealed.size(); ++e) {
    const ConcealedEffect& c = o.concealed[e];
    detail::SplitMixStream draws(o.seed, {kConcealedPhases, static_cast<std::uint64_t>(e)});
    for (const SignalFactor& f : c.factors) {
      JointVector phase = JointVector::Constant(f.phase_rad);
      if (f.draw_phase) {
        if (c.site == SynthesisSite::leg || c.site == SynthesisSite::geometry) {
          for (int i = 0; i < kLegCount; ++i) phase[i] = 2.0 * kPi * draws.uniform();
        } else {
          phase.setConstant(2.0 * kPi * draws.uniform());
        }
      }
      truth.concealed_phase_rad[e].push_back(phase);
    }
    runs.emplace_back(truth.concealed[e], truth.concealed_phase_rad[e]);
    any_geometry = any_geometry || c.site == SynthesisSite::geometry;
  }

  const std::vector<JointVector> q_cmd = commanded_stops(nominal, o);
  Recording& rec = out.recording;
  rec.stops.resize(q_cmd.size());
  Covariate temperature{"temp_C", {}}, load{"load_N", {}};
  Stream noise(o.seed, kNoise), timing(o.seed, kTiming), covariates(o.seed, kCovariates);

  auto effect_size = [&](const char* name, int leg) {
    for (const HiddenEffect& h : o.effects) {
      if (h.effect == name && std::find(h.legs.begin(), h.legs.end(), leg) != h.legs.end()) return h.size;
    }
    return 0.0;
  };
  JointVector dead_band, scale, amplitude, growth, compliance;
  for (int i = 0; i < kLegCount; ++i) {
    dead_band[i] = effect_size("backlash", i);
    scale[i] = effect_size("lead_scale", i);
    amplitude[i] = effect_size("lead_periodic", i);
    growth[i] = effect_size("thermal_growth", i);
    compliance[i] = effect_size("compliance", i);
  }
  constexpr double kSpeedMmPerS = 20.0, kHomeTemperatureC = 20.0;
  JointVector direction = JointVector::Ones();  // homed approaching from below
  JointVector previous = JointVector::Zero();   // home
  JointVector reversal_q = JointVector::Zero();
  JointVector accumulated_mm = JointVector::Zero();
  Pose guess = truth.geometry.home;
  double t_s = 0.0;
  std::vector<Vector6> readings;  // the instrument's noiseless reading of each stop (for row shifts)
  readings.reserve(q_cmd.size());
  Vector6 previous_true = truth.geometry.home.components();
  std::vector<JointVector> values(o.concealed.size(), JointVector::Zero());
  Vector6 previous_pose_offset = Vector6::Zero();  // home
  for (size_t k = 0; k < q_cmd.size(); ++k) {
    const JointVector& q = q_cmd[k];
    const double move_time_s = (q - previous).cwiseAbs().maxCoeff() / kSpeedMmPerS;
    const double t_previous_s = t_s;
    t_s += move_time_s + 6.0 + 4.0 * timing.uniform();
    StopSignals signals;
    signals.stop_index = static_cast<int>(k);
    signals.t_s = t_s;
    signals.dt_s = t_s - t_previous_s;
    signals.q_mm = q;
    for (int i = 0; i < kLegCount; ++i) {
      const double move = q[i] - previous[i];
      if (std::abs(move) > 1e-9) {
        const double sign = move > 0.0 ? 1.0 : -1.0;
        if (sign != direction[i]) reversal_q[i] = previous[i];
        direction[i] = sign;
      }
      signals.move_mm[i] = move;
      signals.velocity_mm_per_s[i] = move_time_s > 0.0 ? move / move_time_s : 0.0;
      accumulated_mm[i] += std::abs(move);
    }
    signals.direction = direction;
    signals.reversal_travel_mm = (q - reversal_q).cwiseAbs();
    signals.accumulated_travel_mm = accumulated_mm;
    previous = q;
    const double true_temperature_C = kHomeTemperatureC + 4.0 * (1.0 - std::exp(-t_s / 3600.0)) +
                                      0.3 * std::sin(2.0 * kPi * t_s / 1700.0);
    const double load_N = o.record_load ? 250.0 * covariates.uniform() : 0.0;
    signals.temperature_rise_K = true_temperature_C - kHomeTemperatureC;
    signals.load_N = load_N;
    if (!o.concealed.empty()) {
      const FkResult commanded = forward_kinematics(nominal, q);
      if (commanded.pose) signals.pose_offset = commanded.pose->components() - nominal.home.components();
      signals.pose_move = signals.pose_offset - previous_pose_offset;
      previous_pose_offset = signals.pose_offset;
      for (size_t e = 0; e < runs.size(); ++e) values[e] = runs[e].value(signals);
    }
    const Geometry stop_real = any_geometry ? stop_geometry(truth.geometry, o.concealed, values) : Geometry();
    const Geometry& machine = any_geometry ? stop_real : truth.geometry;
    JointVector actual = q + offset_mm;
    for (int i = 0; i < kLegCount; ++i) {
      actual[i] += -0.5 * dead_band[i] * direction[i] + scale[i] * q[i] +
                   amplitude[i] * std::sin(2.0 * kPi * q[i] / o.screw_lead_mm + truth.periodic_phase_rad[i]) +
                   growth[i] * (o.record_temperature ? true_temperature_C - kHomeTemperatureC : t_s / 3600.0);
      for (size_t e = 0; e < o.concealed.size(); ++e) {
        const SynthesisSite site = o.concealed[e].site;
        if ((site == SynthesisSite::leg || site == SynthesisSite::all_legs) && acts_on(o.concealed[e], i)) {
          actual[i] += values[e][i];
        }
      }
    }
    FkResult fk = forward_kinematics(machine, actual, guess);
    if (fk.status != FkStatus::converged) fk = forward_kinematics(machine, actual);
    if (fk.status != FkStatus::converged) {
      throw InvalidInput("/geometric_errors", "seed " + std::to_string(o.seed),
                         "the drawn machine cannot reach a stop (FK " + std::string(to_string(fk.status)) + ")");
    }
    if (o.record_load && compliance.cwiseAbs().maxCoeff() > 0.0) {
      // The drives carry τ with J_q_xᵀ·τ = (0, 0, load, 0, 0, 0) and shorten by compliance·τ; the
      // statics hold at the deflected pose, so iterate to the equilibrium (the deflection moves the
      // platform by up to ~0.4 mm, which changes the load sharing by ~1 %).
      Vector6 support = Vector6::Zero();
      support[2] = load_N;
      const JointVector rigid = actual;
      for (int iteration = 0; iteration < 4; ++iteration) {
        const Matrix6 J_q_x = jacobian_q_x(machine, *fk.pose, actual);
        const JointVector force_N = Eigen::FullPivLU<Matrix6>(J_q_x.transpose()).solve(support);
        actual = rigid - compliance.cwiseProduct(force_N);
        fk = forward_kinematics(machine, actual, *fk.pose);
      }
    }
    guess = *fk.pose;
    RecordedStop& stop = rec.stops[k];
    stop.q_mm = q;
    const Vector6 c = o.concealed.empty() ? fk.pose->components()
                                          : concealed_reading(nominal, o.concealed, values, *fk.pose, previous_true,
                                                              readings);
    if (!o.concealed.empty()) previous_true = platform_pose(o.concealed, values, *fk.pose).components();
    for (int j = 0; j < 3; ++j) stop.measured_pose[j] = c[j] + o.position_noise_mm * noise.gaussian();
    for (int j = 3; j < 6; ++j) stop.measured_pose[j] = c[j] + o.rotation_noise_rad * noise.gaussian();
    for (int j = 3; j < 6; ++j) stop.measured[j] = o.record_rotation;
    rec.time_s.push_back(t_s);
    if (o.record_temperature) temperature.values.push_back(true_temperature_C + 0.02 * noise.gaussian());
    if (o.record_load) load.values.push_back(load_N);
    if (progress && !progress(static_cast<int>(k + 1), static_cast<int>(q_cmd.size()))) {
      out.cancelled = true;
      rec.stops.resize(k + 1);
      break;
    }
  }
  if (o.record_temperature) rec.covariates.push_back(std::move(temperature));
  if (o.record_load) rec.covariates.push_back(std::move(load));
  return out;
}

}  // namespace hexaglide
