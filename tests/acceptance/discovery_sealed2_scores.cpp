// The second SEALED blind scores of issue 12 (not run by ctest, not built by default; the
// coordinator builds and runs it once, after the merge):
//   build/tests/discovery_sealed2_scores                   diagnose every sealed2 case, print the table
//   build/tests/discovery_sealed2_scores --check-synthesis   only check that each case's effects are in
//                                                            its recording (no diagnosis is run)
// Exit 0 when the criteria are met (or the synthesis check passes), 1 otherwise.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <Eigen/QR>

#include "acceptance/discovery_proof_scoring.hpp"
#include "acceptance/discovery_sealed2_cases.hpp"
#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/study/paper_reference.hpp"

using namespace hexaglide;
using namespace hexaglide::discovery;

namespace {

// One effect's own signature: the measured poses of the case minus those of the same seed with
// that one effect removed (same stops, same noise draws), in units of the noise.
struct Signature {
  double rms = 0.0;    // the larger of the position's RMS per coordinate / noise_mm and the rotation's / noise_rad
  double worst = 0.0;  // the largest |difference| of one component at one stop / its noise
  // The RMS (as `rms`) of what no geometric calibration can absorb, to first order: the difference
  // with its least-squares fit by the 60 geometric parameters (J_x_params at the nominal, noise-weighted)
  // removed. Kinematics only; nothing of the diagnosis is run.
  double beyond_geometry = 0.0;
};

Signature signature_over_noise(const SynthesisOptions& with, const SynthesisOptions& without) {
  const Recording a = synthesize_recording(paper_prototype(), with).recording;
  const Recording b = synthesize_recording(paper_prototype(), without).recording;
  double position = 0.0, rotation = 0.0, worst_position = 0.0, worst_rotation = 0.0;
  for (size_t k = 0; k < a.stops.size(); ++k) {
    const Vector6 d = a.stops[k].measured_pose - b.stops[k].measured_pose;
    position += d.head<3>().squaredNorm();
    rotation += d.tail<3>().squaredNorm();
    worst_position = std::max(worst_position, d.head<3>().cwiseAbs().maxCoeff());
    worst_rotation = std::max(worst_rotation, d.tail<3>().cwiseAbs().maxCoeff());
  }
  const double n = 3.0 * a.stops.size();
  Signature s;
  s.rms = std::max(std::sqrt(position / n) / with.position_noise_mm, std::sqrt(rotation / n) / with.rotation_noise_rad);
  s.worst = std::max(worst_position / with.position_noise_mm, worst_rotation / with.rotation_noise_rad);

  const Geometry nominal = paper_prototype();
  Eigen::MatrixXd J(6 * a.stops.size(), param::count);
  Eigen::VectorXd d(6 * a.stops.size());
  for (size_t k = 0; k < a.stops.size(); ++k) {
    const JointVector& q = a.stops[k].q_mm;
    const Pose X = *forward_kinematics(nominal, q).pose;
    ParameterJacobian J_x_params;
    if (!jacobian_x_params(nominal, X, q, J_x_params)) J_x_params.setZero();
    const Vector6 diff = a.stops[k].measured_pose - b.stops[k].measured_pose;
    for (int c = 0; c < 6; ++c) {
      const double w = c < 3 ? 1.0 / with.position_noise_mm : 1.0 / with.rotation_noise_rad;
      J.row(6 * k + c) = w * J_x_params.row(c);
      d[6 * k + c] = w * diff[c];
    }
  }
  const Eigen::VectorXd left = d - J * J.colPivHouseholderQr().solve(d);
  double position_left = 0.0, rotation_left = 0.0;
  for (size_t k = 0; k < a.stops.size(); ++k) {
    position_left += left.segment<3>(6 * k).squaredNorm();
    rotation_left += left.segment<3>(6 * k + 3).squaredNorm();
  }
  s.beyond_geometry = std::sqrt(std::max(position_left, rotation_left) / n);
  return s;
}

// Every hidden effect of a seed: present (signature RMS above 1.5 × the noise), still there after any
// geometric calibration (above 1.2 × the noise beyond the geometry's reach, so that a method that
// finds nothing keeps at least 1.56 × the noise and cannot look discovered) and not named in the CSV.
int check_synthesis(const std::vector<DiscoveryCase>& cases) {
  int bad = 0;
  for (const DiscoveryCase& c : cases) {
    for (int seed = 1; seed <= c.seeds; ++seed) {
      const SynthesisOptions with = c.machine(seed);
      const BlindRecording r = make_recording(c, seed);
      auto report = [&](const std::string& effect, const SynthesisOptions& without) {
        const Signature s = signature_over_noise(with, without);
        const bool silent = r.csv.find(effect) == std::string::npos;
        const bool ok = s.rms > 1.5 && s.beyond_geometry > 1.2 && silent;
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

}  // namespace

int main(int argc, char** argv) {
  const std::vector<DiscoveryCase>& cases = sealed2_cases();
  if (argc > 1 && std::strcmp(argv[1], "--check-synthesis") == 0) return check_synthesis(cases);
  if (argc > 1) {
    std::fprintf(stderr, "usage: discovery_sealed2_scores [--check-synthesis]\n");
    return 2;
  }
  const std::vector<RunScore> scores = run_cases(cases, HEXAGLIDE_CLI_PATH);
  std::printf("\nSEALED2 blind scores\n\n%s\n", score_table(cases, scores).c_str());
  const std::vector<std::string> unmet = unmet_criteria(cases, scores);
  for (const std::string& u : unmet) std::printf("unmet: %s\n", u.c_str());
  if (unmet.empty()) std::printf("all criteria met\n");
  return unmet.empty() ? 0 : 1;
}
