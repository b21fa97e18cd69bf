// The geometry-signal family of the discovery dictionary (geometry_signal_families.hpp): a
// position residual built here (not through the synthesizer) from one leg's dimension moving with
// one of its signals is found by the pre-scan at that leg, dimension and signal, and the family's
// term, fitted by least squares, recovers the coefficient that made it; pure noise makes no
// candidate, and neither does the same signal along the leg's own joint axis (a backlash).
#include "hexaglide/diagnosis/geometry_signal_families.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/kinematics/kinematics.hpp"

using namespace hexaglide;

namespace {

constexpr double kNoise_mm = 0.003;

struct Bench {
  Geometry g;
  EffectSignals s;
  std::vector<ParameterJacobian> J;
};

// n random stops about home (±20 mm in x and y, ±10 mm in z, ±0.02 rad), 8 s apart, a payload
// changed every 9 stops, each leg's direction and travel since reversal, and a residual of pure
// noise (positions only: the rotation is not measured).
Bench make_bench(int n, unsigned seed) {
  Bench b;
  b.g = paper_prototype();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), w(0.0, 200.0);
  std::normal_distribution<double> noise(0.0, kNoise_mm);
  const Vector3 home = b.g.home.position_B_mm;
  JointVector last_q = JointVector::Zero(), reversal_q = JointVector::Zero(), direction = JointVector::Zero();
  double load = 0.0;
  for (int k = 0; k < n; ++k) {
    const Pose X = Pose::from_euler(home + Vector3(20.0 * u(rng), 20.0 * u(rng), 10.0 * u(rng)),
                                    Vector3(0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng)));
    JointVector q;
    EXPECT_TRUE(inverse_kinematics_unchecked(b.g, X, q));
    JointVector since;
    for (int i = 0; i < kLegCount; ++i) {
      const double move = k > 0 ? q[i] - last_q[i] : 0.0;
      const double d = move > 1e-9 ? 1.0 : (move < -1e-9 ? -1.0 : direction[i]);
      if (k > 0 && d != direction[i] && direction[i] != 0.0) reversal_q[i] = last_q[i];
      if (k == 0) reversal_q[i] = q[i];
      direction[i] = d;
      since[i] = std::abs(q[i] - reversal_q[i]);
    }
    last_q = q;
    b.s.q_mm.push_back(q);
    b.s.nominal_poses.push_back(X);
    b.s.history.direction.push_back(direction);
    b.s.history.travel_since_reversal_mm.push_back(since);
    b.s.time_s.push_back(8.0 * k);
    if (k % 9 == 0) load = w(rng);
    b.s.load_N.push_back(load);
    ParameterJacobian J;
    EXPECT_TRUE(jacobian_x_params(b.g, X, q, J));
    b.J.push_back(J);
    Vector6 r;
    for (int c = 0; c < 3; ++c) r[c] = noise(rng);
    for (int c = 3; c < 6; ++c) r[c] = std::numeric_limits<double>::quiet_NaN();
    b.s.geometry_residual.push_back(r);
  }
  return b;
}

// Adds J_k·δθ·(x(k) − x̄) to the position residual: the effect less its static part δθ·x̄, which a
// geometric calibration takes (the residual the pre-scan reads is the geometry-calibrated one).
void add_effect(Bench& b, const ParameterVector& dtheta, const std::function<double(int)>& x) {
  const int n = b.s.stop_count();
  double mean = 0.0;
  for (int k = 0; k < n; ++k) mean += x(k) / n;
  for (int k = 0; k < n; ++k) b.s.geometry_residual[k].head<3>() += (b.J[k] * dtheta).head<3>() * (x(k) - mean);
}

ParameterVector tangential(const Geometry& g, int leg, double size_mm) {
  Vector3 r = g.legs[leg].base_anchor_B_mm;
  r.z() = 0.0;
  r.normalize();
  const Vector3 t(-r.y(), r.x(), 0.0);
  ParameterVector v = ParameterVector::Zero();
  for (int c = 0; c < 3; ++c) v[param::base_anchor + 3 * leg + c] = size_mm * t[c];
  return v;
}

// Least squares of the position residual on the term's column and the static column of the
// same dimension (what a calibration would take); returns the term's coefficient and its 1σ.
std::pair<double, double> fit_term(const Bench& b, const PhysicsEffect& e, const ParameterVector& unit_dimension) {
  Eigen::Matrix2d G = Eigen::Matrix2d::Zero();
  Eigen::Vector2d h = Eigen::Vector2d::Zero();
  for (int k = 0; k < b.s.stop_count(); ++k) {
    double a[6];
    e.pose_basis(b.s, k, b.J[k], a);
    Eigen::Matrix<double, 3, 2> A;
    A.col(0) = Vector3(a[0], a[1], a[2]);
    A.col(1) = (b.J[k] * unit_dimension).head<3>();
    G += A.transpose() * A;
    h += A.transpose() * b.s.geometry_residual[k].head<3>();
  }
  const Eigen::Vector2d beta = G.ldlt().solve(h);
  const Eigen::Matrix2d cov = G.inverse() * kNoise_mm * kNoise_mm;
  return {beta[0], std::sqrt(cov(0, 0))};
}

TEST(GeometrySignalFamilies, FindsATangentialAnchorWithTheDirectionAndRecoversItsCoefficient) {
  Bench b = make_bench(500, 11);
  const int leg = 2;
  const double size_mm = 0.03;
  add_effect(b, tangential(b.g, leg, size_mm), [&](int k) { return b.s.history.direction[k][leg]; });
  const std::vector<GeometryCandidate> c = geometry_signal_candidates(b.s, b.g);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c[0].leg, leg);
  EXPECT_EQ(c[0].dimension, GeometryDimension::base_tangential);
  EXPECT_EQ(c[0].signal, GeometrySignal::direction);
  const auto e = geometry_signal_effect(b.s, b.g, c[0]);
  EXPECT_EQ(e->site(), ModelSite::geometry);
  EXPECT_EQ(e->acting_legs(), std::vector<int>{leg});
  EXPECT_EQ(e->coefficient_names(b.s), std::vector<std::string>{"displacement_mm"});
  EXPECT_NE(e->formula(b.s).find("base_tangential_3"), std::string::npos);
  const auto [beta, sigma] = fit_term(b, *e, tangential(b.g, leg, 1.0));
  EXPECT_NEAR(beta, size_mm, 4.0 * sigma);
  EXPECT_LT(sigma, 0.1 * size_mm);
}

TEST(GeometrySignalFamilies, FindsAPlatformJointWithTheLegForce) {
  Bench b = make_bench(500, 12);
  const int leg = 4;
  // The statics the dictionary reads: a stand-in share of the load per leg (1/6 at every stop).
  b.s.force_per_load.assign(b.s.stop_count(), JointVector::Constant(1.0 / 6.0));
  ParameterVector d = ParameterVector::Zero();
  d[param::platform_joint + 3 * leg + 0] = 1.0;
  const double per_N = 1e-3;  // mm per N of the leg's force (33 µm at the heaviest payload)
  add_effect(b, d * per_N, [&](int k) { return b.s.load_N[k] / 6.0; });
  const std::vector<GeometryCandidate> c = geometry_signal_candidates(b.s, b.g);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c[0].leg, leg);
  EXPECT_EQ(c[0].dimension, GeometryDimension::platform_x);
  EXPECT_EQ(c[0].signal, GeometrySignal::load);
  const auto e = geometry_signal_effect(b.s, b.g, c[0]);
  const auto [beta, sigma] = fit_term(b, *e, d);
  EXPECT_NEAR(beta, per_N, 4.0 * sigma);
}

TEST(GeometrySignalFamilies, NoCandidateOnNoise) {
  for (unsigned seed : {21u, 22u, 23u}) {
    Bench b = make_bench(600, seed);
    EXPECT_TRUE(geometry_signal_candidates(b.s, b.g).empty()) << "seed " << seed;
  }
}

TEST(GeometrySignalFamilies, NoCandidateOnADirectionEffectAlongTheJointAxis) {
  // A backlash: the leg's joint stands b/2 short in its direction of travel, a joint-site effect.
  for (unsigned seed : {31u, 32u}) {
    Bench b = make_bench(600, seed);
    const int leg = 1;
    ParameterVector d = ParameterVector::Zero();
    d[param::joint_offset + leg] = 1.0;
    add_effect(b, d, [&](int k) { return -0.5 * 0.025 * b.s.history.direction[k][leg]; });
    EXPECT_TRUE(geometry_signal_candidates(b.s, b.g).empty()) << "seed " << seed;
  }
}

TEST(GeometrySignalFamilies, NoCandidateWithoutAResidual) {
  Bench b = make_bench(100, 41);
  b.s.geometry_residual.clear();
  EXPECT_TRUE(geometry_signal_candidates(b.s, b.g).empty());
}

}  // namespace
