#include "acceptance/discovery_synthesis_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/QR>

#include "acceptance/discovery_proof_scoring.hpp"
#include "hexaglide/kinematics/geometry.hpp"
#include "hexaglide/kinematics/jacobians.hpp"

namespace hexaglide::discovery {

Signature signature_over_noise(const SynthesisOptions& with, const SynthesisOptions& without) {
  const Recording a = synthesize_recording(paper_prototype(), with).recording;
  const Recording b = synthesize_recording(paper_prototype(), without).recording;
  const bool rotation_recorded = with.record_rotation;
  double position = 0.0, rotation = 0.0, worst_position = 0.0, worst_rotation = 0.0;
  for (size_t k = 0; k < a.stops.size(); ++k) {
    const Vector6 d = a.stops[k].measured_pose - b.stops[k].measured_pose;
    position += d.head<3>().squaredNorm();
    worst_position = std::max(worst_position, d.head<3>().cwiseAbs().maxCoeff());
    if (rotation_recorded) {
      rotation += d.tail<3>().squaredNorm();
      worst_rotation = std::max(worst_rotation, d.tail<3>().cwiseAbs().maxCoeff());
    }
  }
  const double n = 3.0 * a.stops.size();
  Signature s;
  s.rms = std::max(std::sqrt(position / n) / with.position_noise_mm, std::sqrt(rotation / n) / with.rotation_noise_rad);
  s.worst = std::max(worst_position / with.position_noise_mm, worst_rotation / with.rotation_noise_rad);

  // Only the recorded components are evidence, and only they constrain the geometric fit.
  const int rows = rotation_recorded ? 6 : 3;
  const Geometry nominal = paper_prototype();
  Eigen::MatrixXd J(rows * a.stops.size(), param::count);
  Eigen::VectorXd d(rows * a.stops.size());
  for (size_t k = 0; k < a.stops.size(); ++k) {
    const JointVector& q = a.stops[k].q_mm;
    const Pose X = *forward_kinematics(nominal, q).pose;
    ParameterJacobian J_x_params;
    if (!jacobian_x_params(nominal, X, q, J_x_params)) J_x_params.setZero();
    const Vector6 diff = a.stops[k].measured_pose - b.stops[k].measured_pose;
    for (int c = 0; c < rows; ++c) {
      const double w = c < 3 ? 1.0 / with.position_noise_mm : 1.0 / with.rotation_noise_rad;
      J.row(rows * k + c) = w * J_x_params.row(c);
      d[rows * k + c] = w * diff[c];
    }
  }
  const Eigen::VectorXd left = d - J * J.colPivHouseholderQr().solve(d);
  double position_left = 0.0, rotation_left = 0.0;
  for (size_t k = 0; k < a.stops.size(); ++k) {
    position_left += left.segment<3>(rows * k).squaredNorm();
    if (rotation_recorded) rotation_left += left.segment<3>(rows * k + 3).squaredNorm();
  }
  s.beyond_geometry = std::sqrt(std::max(position_left, rotation_left) / n);
  return s;
}

int check_synthesis(const std::vector<DiscoveryCase>& cases) {
  int bad = 0;
  for (const DiscoveryCase& c : cases) {
    for (int seed = 1; seed <= c.seeds; ++seed) {
      const SynthesisOptions with = c.machine(seed);
      const BlindRecording r = make_recording(c, seed);
      auto report = [&](const std::string& effect, const SynthesisOptions& without) {
        const Signature s = signature_over_noise(with, without);
        const bool silent = r.csv.find(effect) == std::string::npos;
        const bool ok = s.rms > kSignatureOverNoise && s.beyond_geometry > kBeyondGeometryOverNoise && silent;
        bad += ok ? 0 : 1;
        std::printf("%-34s seed %d %-38s signature RMS %5.2f x noise (beyond any geometry %5.2f), worst stop %5.2f%s %s\n",
                    c.name.c_str(), seed, effect.c_str(), s.rms, s.beyond_geometry, s.worst,
                    silent ? "" : ", NAMED IN THE CSV", ok ? "ok" : "FAILED");
      };
      for (size_t e = 0; e < with.effects.size(); ++e) {
        SynthesisOptions without = with;
        without.effects.erase(without.effects.begin() + static_cast<long>(e));
        report(with.effects[e].effect, without);
      }
      for (size_t e = 0; e < with.concealed.size(); ++e) {
        SynthesisOptions without = with;
        without.concealed.erase(without.concealed.begin() + static_cast<long>(e));
        report(with.concealed[e].effect, without);
      }
    }
  }
  std::printf("%s\n", bad == 0 ? "every effect is in its recording" : "some effects are missing or named");
  return bad == 0 ? 0 : 1;
}

}  // namespace hexaglide::discovery
