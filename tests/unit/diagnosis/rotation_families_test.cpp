// The rotation families of the discovery dictionary (rotation_families.hpp): a rotation residual
// built here (not through the synthesizer) along each signal and shape is found by the pre-scan
// with its signal and shape, and the family's term, fitted by least squares with its constant
// refined, recovers the constants that made it; pure noise makes no candidate. And the one rule
// of signal families (signal_families.hpp).
#include "hexaglide/diagnosis/rotation_families.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "hexaglide/diagnosis/signal_families.hpp"
#include "hexaglide/diagnosis/synthesis_effects.hpp"
#include "hexaglide/units.hpp"

using namespace hexaglide;

namespace {

constexpr double kPositionNoise_mm = 0.004;
constexpr double kRotationNoise_rad = 1e-4;

struct Bench {
  EffectSignals s;
  Vector6 home;
  double span_s = 0.0;
};

// n random stops (±25 mm, z 300 ± 10 mm, ±0.03 rad), 8 s apart, a temperature that warms and
// cycles, a payload changed every 7 stops, and a residual of pure noise.
Bench make_setup(int n, unsigned seed) {
  Bench c;
  c.home = Pose::from_euler(Vector3(0.0, 0.0, 300.0), Vector3::Zero()).components();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), w(0.0, 250.0);
  std::normal_distribution<double> p_noise(0.0, kPositionNoise_mm), r_noise(0.0, kRotationNoise_rad);
  double load = 0.0;
  for (int k = 0; k < n; ++k) {
    c.s.q_mm.push_back(JointVector::Zero());
    c.s.nominal_poses.push_back(Pose::from_euler(Vector3(25.0 * u(rng), 25.0 * u(rng), 300.0 + 10.0 * u(rng)),
                                                 Vector3(0.03 * u(rng), 0.03 * u(rng), 0.03 * u(rng))));
    const double t = 8.0 * k;
    c.s.time_s.push_back(t);
    c.s.temperature_C.push_back(20.0 + 1.5 * std::sin(2.0 * kPi * t / 2300.0) + 2.0 * t / (8.0 * n));
    if (k % 7 == 0) load = w(rng);
    c.s.load_N.push_back(load);
    Vector6 r;
    for (int j = 0; j < 3; ++j) r[j] = p_noise(rng);
    for (int j = 3; j < 6; ++j) r[j] = r_noise(rng);
    c.s.geometry_residual.push_back(r);
  }
  c.span_s = c.s.time_s.back();
  return c;
}

double move(const Bench& c, int k, int axis) {
  const double before = k > 0 ? c.s.nominal_poses[k - 1].components()[axis] : c.home[axis];
  return c.s.nominal_poses[k].components()[axis] - before;
}

// Adds the rotation w·f(k) (rad, about the frame's axes) at the platform, or of the instrument's
// frame about home (then the positions move by (w × (p − p_home))·f too).
void add_rotation(Bench& c, const Vector3& w, const std::function<double(int)>& f, bool frame) {
  for (int k = 0; k < c.s.stop_count(); ++k) {
    const Vector3 d = w * f(k);
    c.s.geometry_residual[k].tail<3>() += d;
    if (frame) c.s.geometry_residual[k].head<3>() += d.cross(c.s.nominal_poses[k].position_B_mm - c.home.head<3>());
  }
}

struct Fit {
  std::vector<double> beta;
  double rss = 0.0;  // weighted by the noise
};

// The weighted least-squares fit of one effect's pose basis to the residual, with an offset of
// each pose component (the geometry's, which the calibration fits beside any term).
Fit fit(const PhysicsEffect& e, const Bench& c) {
  const int p = e.parameters_per_leg(), q = p + 6;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(q, q);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(q);
  double yy = 0.0;
  const ParameterJacobian J = ParameterJacobian::Zero();
  std::vector<double> a(6 * p);
  Eigen::VectorXd x(q);
  for (int k = 0; k < c.s.stop_count(); ++k) {
    e.pose_basis(c.s, k, J, a.data());
    for (int row = 0; row < 6; ++row) {
      const double wgt = 1.0 / (row < 3 ? kPositionNoise_mm : kRotationNoise_rad);
      const double y = c.s.geometry_residual[k][row] * wgt;
      for (int i = 0; i < p; ++i) x[i] = a[6 * i + row] * wgt;
      for (int i = 0; i < 6; ++i) x[p + i] = i == row ? wgt : 0.0;
      yy += y * y;
      b += x * y;
      M += x * x.transpose();
    }
  }
  const Eigen::VectorXd beta = M.ldlt().solve(b);
  Fit out;
  out.beta.assign(beta.data(), beta.data() + p);
  out.rss = yy - beta.dot(b);
  return out;
}

// The effect at the constant that fits best: golden section on log(constant) (or the constant)
// within [lo, hi].
std::shared_ptr<const PhysicsEffect> refine(const PhysicsEffect& e, const Bench& c, double lo, double hi, bool log_scale) {
  auto at = [&](double x) { return e.with_constant(log_scale ? std::exp(x) : x, 0.0); };
  double a = log_scale ? std::log(lo) : lo, b = log_scale ? std::log(hi) : hi;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = fit(*at(x1), c).rss, f2 = fit(*at(x2), c).rss;
  for (int it = 0; it < 40; ++it) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - g * (b - a);
      f1 = fit(*at(x1), c).rss;
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + g * (b - a);
      f2 = fit(*at(x2), c).rss;
    }
  }
  return at(0.5 * (a + b));
}

// The true constant lies within the fit's 3σ profile interval about the refined one: its χ²
// (the noise-weighted RSS) exceeds the best's by at most 9.
void expect_within_3_sigma(const PhysicsEffect& best, const Bench& c, double truth) {
  const double at_best = fit(best, c).rss, at_truth = fit(*best.with_constant(truth, 0.0), c).rss;
  EXPECT_LE(at_truth - at_best, 9.0) << "constant " << best.constant() << ", truth " << truth;
}

// The dictionary's terms for the setup, by name.
std::shared_ptr<const PhysicsEffect> term(const Bench& c, const std::string& name) {
  std::vector<std::shared_ptr<const PhysicsEffect>> out;
  add_rotation_families(c.s, c.home, out);
  std::string names;
  for (const auto& e : out) {
    if (e->name() == name) return e;
    names += std::string(" ") + e->name();
  }
  ADD_FAILURE() << name << " not made; made:" << names;
  return nullptr;
}

}  // namespace

TEST(RotationFamilies, PureNoiseMakesNoCandidate) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    Bench c = make_setup(300 + 60 * static_cast<int>(seed), seed);
    if (seed % 2 == 0) c.s.load_N.clear();
    if (seed % 3 == 0) c.s.temperature_C.clear();
    const std::vector<RotationCandidate> found = rotation_candidates(c.s, c.home);
    EXPECT_TRUE(found.empty()) << "seed " << seed << ": " << found.front().signal << " "
                               << to_string(found.front().shape) << " T " << found.front().statistic;
    std::vector<std::shared_ptr<const PhysicsEffect>> out;
    add_rotation_families(c.s, c.home, out);
    EXPECT_TRUE(out.empty());
  }
}

TEST(RotationFamilies, ATanhOfTheLastMoveIsFoundWithItsWidthAndSize) {
  Bench c = make_setup(800, 21);
  add_rotation(c, Vector3(0.0, 2.2e-4, 0.0), [&](int k) { return std::tanh(move(c, k, 1) / 6.0); }, false);
  const std::vector<RotationCandidate> found = rotation_candidates(c.s, c.home);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().signal, "pose_move_y_mm");
  EXPECT_EQ(found.front().shape, RotationShape::tanh);
  const auto e = term(c, "platform_rotation_with_pose_move_y_mm_tanh");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->site(), ModelSite::platform);
  EXPECT_EQ(e->signal_family(c.s), "velocity");
  const auto best = refine(*e, c, 0.3 * e->constant(), 3.0 * e->constant(), true);
  EXPECT_NEAR(best->constant(), 6.0, 0.15 * 6.0);
  expect_within_3_sigma(*best, c, 6.0);
  const Fit f = fit(*best, c);
  EXPECT_NEAR(f.beta[1], 2.2e-4, 0.1 * 2.2e-4);
  EXPECT_NEAR(f.beta[0], 0.0, 0.15e-4);
  EXPECT_NEAR(f.beta[2], 0.0, 0.15e-4);
}

TEST(RotationFamilies, TheSignOfARotationMoveIsFoundWithItsSize) {
  Bench c = make_setup(700, 22);
  add_rotation(c, Vector3(0.0, 0.0, -1.5e-4), [&](int k) { return move(c, k, 3) > 0.0 ? 1.0 : -1.0; }, false);
  const std::vector<RotationCandidate> found = rotation_candidates(c.s, c.home);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().signal, "pose_move_rx_rad");
  const RotationShape shape = found.front().shape;
  // A tanh far narrower than the moves is the sign: either is the same reading.
  EXPECT_TRUE(shape == RotationShape::sign || shape == RotationShape::tanh) << to_string(shape);
  const auto e = term(c, std::string("platform_rotation_with_pose_move_rx_rad_") + to_string(shape));
  ASSERT_NE(e, nullptr);
  const Fit f = fit(*e, c);
  EXPECT_NEAR(f.beta[2], -1.5e-4, 0.1 * 1.5e-4);
}

TEST(RotationFamilies, TheInstrumentFrameTurningWithASineInTimeIsFoundWithItsPeriodAndAmplitude) {
  Bench c = make_setup(600, 23);
  add_rotation(c, Vector3(2.5e-4, 0.0, 0.0), [&](int k) { return std::sin(2.0 * kPi * c.s.time_s[k] / 1300.0 + 0.7); }, true);
  const std::vector<RotationCandidate> found = rotation_candidates(c.s, c.home);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().signal, "t_s");
  EXPECT_EQ(found.front().shape, RotationShape::sine);
  EXPECT_NEAR(found.front().constant, 1300.0, 0.03 * 1300.0);
  const auto frame = term(c, "instrument_frame_rotation_with_t_s_sine");
  const auto platform = term(c, "platform_rotation_with_t_s_sine");
  ASSERT_NE(frame, nullptr);
  ASSERT_NE(platform, nullptr);
  EXPECT_EQ(frame->site(), ModelSite::measurement);
  EXPECT_EQ(frame->signal_family(c.s), "time");
  const auto best = refine(*frame, c, 0.95 * frame->constant(), 1.05 * frame->constant(), true);
  EXPECT_NEAR(best->constant(), 1300.0, 0.02 * 1300.0);
  expect_within_3_sigma(*best, c, 1300.0);
  const Fit f = fit(*best, c);
  EXPECT_NEAR(std::hypot(f.beta[0], f.beta[1]), 2.5e-4, 0.1 * 2.5e-4);
  // The frame's lever arm explains the positions (a χ² lower by far more than 3σ); the
  // platform's rotation cannot.
  const Fit fp = fit(*platform->with_constant(best->constant(), 0.0), c);
  EXPECT_LT(f.rss + 100.0, fp.rss);
}

TEST(RotationFamilies, AStepAndAnOnsetInTimeAreFoundWhereTheyStart) {
  {
    Bench c = make_setup(700, 24);
    const double at = 0.62 * 8.0 * 699;
    add_rotation(c, Vector3(2e-4, 0.0, 0.0), [&](int k) { return c.s.time_s[k] >= at ? 1.0 : 0.0; }, false);
    const std::vector<RotationCandidate> found = rotation_candidates(c.s, c.home);
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found.front().signal, "t_s");
    EXPECT_EQ(found.front().shape, RotationShape::step);
    const auto e = term(c, "platform_rotation_with_t_s_step");
    ASSERT_NE(e, nullptr);
    const auto best = refine(*e, c, e->constant() - 0.05 * c.span_s, e->constant() + 0.05 * c.span_s, false);
    EXPECT_NEAR(best->constant(), at, 0.02 * c.span_s);
    expect_within_3_sigma(*best, c, at);
    // tanh((t − c)/w) = 2·step − 1: the coefficient is half the step.
    EXPECT_NEAR(fit(*best, c).beta[0], 1e-4, 0.1e-4);
  }
  {
    Bench c = make_setup(700, 25);
    const double at = 0.35 * 8.0 * 699, rate = 3e-4 / (0.65 * 8.0 * 699);
    add_rotation(c, Vector3(0.0, rate, 0.0), [&](int k) { return std::max(0.0, c.s.time_s[k] - at); }, false);
    const std::vector<RotationCandidate> found = rotation_candidates(c.s, c.home);
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found.front().signal, "t_s");
    EXPECT_EQ(found.front().shape, RotationShape::ramp);
    const auto e = term(c, "platform_rotation_with_t_s_ramp");
    ASSERT_NE(e, nullptr);
    const auto best = refine(*e, c, e->constant() - 0.08 * c.span_s, e->constant() + 0.08 * c.span_s, false);
    EXPECT_NEAR(best->constant(), at, 0.03 * c.span_s);
    expect_within_3_sigma(*best, c, at);
    EXPECT_NEAR(fit(*best, c).beta[1], rate, 0.1 * rate);
  }
}

TEST(RotationFamilies, ARotationFollowingTheLaggedTemperatureIsFoundWithItsTimeConstant) {
  Bench c = make_setup(900, 26);
  const std::vector<double> lagged = first_order_lag(c.s.temperature_C, c.s.time_s, 900.0);
  add_rotation(c, Vector3(0.0, 0.0, 1.2e-4), [&](int k) { return lagged[k] - lagged[0]; }, false);
  const std::vector<RotationCandidate> found = rotation_candidates(c.s, c.home);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().signal, "temp_C");
  EXPECT_EQ(found.front().shape, RotationShape::lag);
  const auto e = term(c, "platform_rotation_with_temp_C_lag");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->signal_family(c.s), "temperature");
  const auto best = refine(*e, c, 200.0, 4000.0, true);
  EXPECT_NEAR(best->constant(), 900.0, 0.35 * 900.0);
  expect_within_3_sigma(*best, c, 900.0);
  EXPECT_NEAR(fit(*best, c).beta[2], 1.2e-4, 0.1 * 1.2e-4);
}

TEST(RotationFamilies, AStepAlongTheLoadAndAlongAPoseCoordinateAreFoundWhereTheyStep) {
  {
    Bench c = make_setup(800, 27);
    add_rotation(c, Vector3(1.5e-4, 0.0, 0.0), [&](int k) { return std::tanh((c.s.load_N[k] - 140.0) / 15.0); }, false);
    const std::vector<RotationCandidate> found = rotation_candidates(c.s, c.home);
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found.front().signal, "load_N");
    EXPECT_EQ(found.front().shape, RotationShape::step);
    const auto e = term(c, "platform_rotation_with_load_N_step");
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->signal_family(c.s), "load");
    const auto best = refine(*e, c, e->constant() - 25.0, e->constant() + 25.0, false);
    EXPECT_NEAR(best->constant(), 140.0, 6.0);
    expect_within_3_sigma(*best, c, 140.0);
  }
  {
    Bench c = make_setup(800, 28);
    add_rotation(c, Vector3(0.0, 1.5e-4, 0.0), [&](int k) { return std::tanh((c.s.nominal_poses[k].position_B_mm.z() - 304.0) / 3.0); },
                 true);
    const std::vector<RotationCandidate> found = rotation_candidates(c.s, c.home);
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found.front().signal, "pose_z_mm");
    EXPECT_EQ(found.front().shape, RotationShape::step);
    const auto e = term(c, "instrument_frame_rotation_with_pose_z_mm_step");
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->signal_family(c.s), "pose");
    const auto best = refine(*e, c, e->constant() - 2.0, e->constant() + 2.0, false);
    EXPECT_NEAR(best->constant(), 304.0, 1.0);
    expect_within_3_sigma(*best, c, 304.0);
  }
}

// One rule names a signal's family for the synthesizer and the estimator: the last move of a pose
// axis, its sign and its size, is the "velocity" family, as a leg's move is; a leg's direction of
// travel stays "direction".
TEST(SignalFamilies, TheLastMoveOfThePoseIsOneFamilyForTheSynthesizerAndTheEstimator) {
  for (const char* name : {"pose_move_x_mm", "pose_move_rz_rad", "pose_move_sign_x", "pose_move_sign_rz", "pose_move_ry",
                           "move_mm", "velocity_mm_per_s"}) {
    EXPECT_EQ(signal_family(name), "velocity") << name;
  }
  EXPECT_EQ(signal_family("direction"), "direction");
  EXPECT_EQ(signal_family("direction_of_travel"), "direction");
  EXPECT_EQ(signal_family("t_s"), "time");
  EXPECT_EQ(signal_family("stop_index"), "order");
  EXPECT_EQ(signal_family("temp_C"), "temperature");
  EXPECT_EQ(signal_family("temperature_rise_K"), "temperature");
  EXPECT_EQ(signal_family("load_N"), "load");
  EXPECT_EQ(signal_family("q3_mm"), "joint");
  EXPECT_EQ(signal_family("pose_rx_rad"), "pose");
  EXPECT_EQ(signal_family("x_mm"), "pose");
  EXPECT_EQ(signal_family("humidity_pct"), "covariate");
  // The synthesizer's label of each of its signals is the rule's.
  for (const std::string& name : synthesis_signal_names()) {
    if (name == "one") continue;
    EXPECT_EQ(signal_family_of(name), signal_family(name)) << name;
  }
}
