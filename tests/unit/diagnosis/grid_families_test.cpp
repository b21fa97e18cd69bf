// The open grid of the discovery dictionary (grid_families.hpp): for each target row of the grid,
// a form concealed in a cell no other family spans (built here into the residual, not through the
// synthesizer) is found by the pre-scan at its target, signal and shape; pure noise makes no
// candidate (the gate's false alarms over many noise recordings are counted); a covered cell
// (a backlash) makes none; and the coverage audit answers as the table of docs/diagnosis.md.
#include "hexaglide/diagnosis/grid_families.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>

#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/kinematics/kinematics.hpp"

using namespace hexaglide;

namespace {

constexpr double kNoise_mm = 0.003;
constexpr double kNoise_rad = 2e-5;

struct Bench {
  Geometry g;
  EffectSignals s;
  std::vector<ParameterJacobian> J;
};

// n random stops about home, 8 s apart, a payload changed every 9 stops, a temperature that
// wanders, each leg's direction and travel since reversal, and a residual of pure noise (the
// rotation measured when `rotations`).
Bench make_bench(int n, unsigned seed, bool rotations = false) {
  Bench b;
  b.g = paper_prototype();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), w(0.0, 200.0);
  std::normal_distribution<double> noise(0.0, kNoise_mm), noise_r(0.0, kNoise_rad), walk(0.0, 0.05);
  const Vector3 home = b.g.home.position_B_mm;
  JointVector last_q = JointVector::Zero(), reversal_q = JointVector::Zero(), direction = JointVector::Zero();
  double load = 0.0, temp = 20.0;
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
    temp += walk(rng);
    b.s.temperature_C.push_back(temp);
    ParameterJacobian J;
    EXPECT_TRUE(jacobian_x_params(b.g, X, q, J));
    b.J.push_back(J);
    Vector6 r;
    for (int c = 0; c < 3; ++c) r[c] = noise(rng);
    for (int c = 3; c < 6; ++c) r[c] = rotations ? noise_r(rng) : std::numeric_limits<double>::quiet_NaN();
    b.s.geometry_residual.push_back(r);
  }
  return b;
}

// Adds column(k)·(x(k) − x̄) to the residual (its static part is what a calibration takes).
void add_effect(Bench& b, const std::function<Vector6(int)>& column, const std::function<double(int)>& x) {
  const int n = b.s.stop_count();
  double mean = 0.0;
  for (int k = 0; k < n; ++k) mean += x(k) / n;
  for (int k = 0; k < n; ++k) {
    const Vector6 a = column(k) * (x(k) - mean);
    for (int c = 0; c < 6; ++c) {
      if (std::isfinite(b.s.geometry_residual[k][c])) b.s.geometry_residual[k][c] += a[c];
    }
  }
}

double pose_of(const Bench& b, int k, int c) { return b.s.nominal_poses[k].components()[c]; }
double move_of(const Bench& b, int k, int c) {
  return pose_of(b, k, c) - (k > 0 ? pose_of(b, k - 1, c) : b.g.home.components()[c]);
}

void expect_found(const Bench& b, GridTargetKind target, int leg, int index, GridSignal signal, int signal_index,
                  GridShape shape) {
  const std::vector<GridCell> c = grid_candidates(b.s, b.g);
  ASSERT_FALSE(c.empty());
  std::string all;
  for (const GridCell& o : c) all += grid_cell_reading(o) + " T " + std::to_string(o.statistic) + "\n";
  EXPECT_EQ(c[0].target, target) << all;
  if (leg >= 0) {
    EXPECT_EQ(c[0].leg, leg);
  }
  EXPECT_EQ(c[0].index, index);
  EXPECT_EQ(c[0].signal, signal) << grid_cell_reading(c[0]);
  EXPECT_EQ(c[0].signal_index, signal_index);
  EXPECT_EQ(c[0].shape, shape) << grid_cell_reading(c[0]);
  EXPECT_FALSE(grid_cell_covered(target, index, signal, signal_index, shape));
  // The term reads the cell: its formula, a physics sentence, the scanned constants.
  const auto e = grid_effect(b.s, b.g, c[0]);
  EXPECT_FALSE(e->library());
  EXPECT_FALSE(e->formula(b.s).empty());
  EXPECT_NE(e->physics(b.s).find(":"), std::string::npos);
  std::string why;
  EXPECT_TRUE(e->applicable(b.s, &why)) << why;
}

TEST(GridFamilies, JointRowQuadraticInAPoseCoordinate) {
  Bench b = make_bench(600, 101);
  const int leg = 2;
  add_effect(b, [&](int k) -> Vector6 { return b.J[k].col(param::joint_offset + leg); },
             [&](int k) { const double u = (pose_of(b, k, 2) - b.g.home.position_B_mm.z()) / 10.0; return 0.02 * u * u; });
  expect_found(b, GridTargetKind::joint, leg, 0, GridSignal::pose, 2, GridShape::quadratic);
}

TEST(GridFamilies, AllJointsRowQuadraticInTheTemperature) {
  // Every joint alike is, on fixed vertical axes, the platform's z translation: a cell of this row
  // is a gap only where it is one at the translation's z too (the square of the temperature).
  Bench b = make_bench(600, 102);
  double lo = 1e9, hi = -1e9;
  for (double t : b.s.temperature_C) lo = std::min(lo, t), hi = std::max(hi, t);
  add_effect(b, [&](int k) -> Vector6 {
               Vector6 a = Vector6::Zero();
               for (int i = 0; i < kLegCount; ++i) a += b.J[k].col(param::joint_offset + i);
               return a;
             },
             [&](int k) { const double u = 2.0 * (b.s.temperature_C[k] - lo) / (hi - lo) - 1.0; return 0.02 * u * u; });
  expect_found(b, GridTargetKind::joint_all, -1, 0, GridSignal::temperature, 0, GridShape::quadratic);
}

TEST(GridFamilies, AllJointsWithTheLastMoveIsTheCoveredReadingOfTheTranslation) {
  // The same column as the measurement read early by the last move along z (measurement_lag): no
  // grid term.
  Bench b = make_bench(600, 102);
  add_effect(b, [&](int k) -> Vector6 {
               Vector6 a = Vector6::Zero();
               for (int i = 0; i < kLegCount; ++i) a += b.J[k].col(param::joint_offset + i);
               return a;
             },
             [&](int k) { return 5e-4 * move_of(b, k, 2); });
  const std::vector<GridCell> c = grid_candidates(b.s, b.g);
  EXPECT_TRUE(c.empty()) << grid_cell_reading(c[0]);
}

TEST(GridFamilies, DimensionRowBumpAlongAPoseCoordinate) {
  Bench b = make_bench(600, 103);
  const int leg = 1;
  Vector3 r = b.g.legs[leg].base_anchor_B_mm;
  r.z() = 0.0;
  r.normalize();
  ParameterVector d = ParameterVector::Zero();
  d[param::base_anchor + 3 * leg + 0] = -r.y();
  d[param::base_anchor + 3 * leg + 1] = r.x();
  add_effect(b, [&](int k) -> Vector6 { return b.J[k] * d; },
             [&](int k) { const double z = (pose_of(b, k, 0) - b.g.home.position_B_mm.x() - 4.0) / 3.0; return 0.05 * std::exp(-z * z); });
  expect_found(b, GridTargetKind::dimension, leg, static_cast<int>(GridDimension::base_tangential), GridSignal::pose, 0,
               GridShape::bump);
}

TEST(GridFamilies, AllLegsDimensionRowWithTheLoad) {
  Bench b = make_bench(600, 104);
  // Every leg's base anchor moving radially (the base ring stretched) with the square of the load.
  ParameterVector d = ParameterVector::Zero();
  for (int i = 0; i < kLegCount; ++i) {
    Vector3 r = b.g.legs[i].base_anchor_B_mm;
    r.z() = 0.0;
    r.normalize();
    d[param::base_anchor + 3 * i + 0] = r.x();
    d[param::base_anchor + 3 * i + 1] = r.y();
  }
  add_effect(b, [&](int k) -> Vector6 { return b.J[k] * d; },
             [&](int k) { const double u = b.s.load_N[k] / 100.0 - 1.0; return 0.03 * u * u; });
  // The base ring's radius and every bar's length move the platform alike (up and down, nearly
  // collinear columns once the joints' share is removed): either is the reading at this target.
  const std::vector<GridCell> c = grid_candidates(b.s, b.g);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c[0].target, GridTargetKind::dimension_all) << grid_cell_reading(c[0]);
  EXPECT_TRUE(c[0].index == static_cast<int>(GridDimension::base_radial) ||
              c[0].index == static_cast<int>(GridDimension::bar_length))
      << grid_cell_reading(c[0]);
  EXPECT_EQ(c[0].signal, GridSignal::load);
  EXPECT_EQ(c[0].shape, GridShape::quadratic);
  EXPECT_EQ(grid_effect(b.s, b.g, c[0])->site(), ModelSite::geometry);
}

TEST(GridFamilies, TranslationRowSaturatingInTheTemperature) {
  Bench b = make_bench(600, 105);
  double lo = 1e9;
  for (double t : b.s.temperature_C) lo = std::min(lo, t);
  add_effect(b, [&](int) -> Vector6 { Vector6 a = Vector6::Zero(); a[1] = 1.0; return a; },
             [&](int k) { return 0.02 * (1.0 - std::exp(-(b.s.temperature_C[k] - lo) / 0.2)); });
  const std::vector<GridCell> c = grid_candidates(b.s, b.g);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c[0].target, GridTargetKind::translation);
  EXPECT_EQ(c[0].index, 1);
  EXPECT_EQ(c[0].signal, GridSignal::temperature);
  EXPECT_EQ(c[0].shape, GridShape::saturating);
  // The temperature is the environment's: the term is the instrument's (measurement site).
  EXPECT_EQ(grid_effect(b.s, b.g, c[0])->site(), ModelSite::measurement);
}

TEST(GridFamilies, PlatformRotationRowQuadraticInTheLoad) {
  Bench b = make_bench(600, 106, true);
  add_effect(b, [&](int) -> Vector6 { Vector6 a = Vector6::Zero(); a[3] = 1.0; return a; },
             [&](int k) { const double u = b.s.load_N[k] / 100.0 - 1.0; return 1e-4 * u * u; });
  expect_found(b, GridTargetKind::platform_rotation, -1, 0, GridSignal::load, 0, GridShape::quadratic);
  EXPECT_EQ(grid_effect(b.s, b.g, grid_candidates(b.s, b.g)[0])->site(), ModelSite::platform);
}

TEST(GridFamilies, InstrumentRotationRowPeriodicInAPoseCoordinate) {
  Bench b = make_bench(600, 107, true);
  const Vector3 home = b.g.home.position_B_mm;
  add_effect(b, [&](int k) -> Vector6 {
               Vector6 a = Vector6::Zero();
               const Vector3 dp = Vector3::UnitX().cross(b.s.nominal_poses[k].position_B_mm - home);
               for (int c = 0; c < 3; ++c) a[c] = dp[c];
               a[3] = 1.0;
               return a;
             },
             [&](int k) { return 1e-4 * std::sin(2.0 * M_PI * pose_of(b, k, 1) / 10.0); });
  expect_found(b, GridTargetKind::instrument_rotation, -1, 0, GridSignal::pose, 1, GridShape::sine);
}

// The second order: the cells that multiply a first-order signal by a gain (grid_families.hpp).
std::vector<GridCell> products_of(const std::vector<GridCell>& c) {
  std::vector<GridCell> out;
  for (const GridCell& o : c) {
    if (o.gain != GridGain::none) out.push_back(o);
  }
  return out;
}

std::string readings(const std::vector<GridCell>& c) {
  std::string all;
  for (const GridCell& o : c) all += grid_cell_reading(o) + " T " + std::to_string(o.statistic) + "\n";
  return all;
}

TEST(GridFamilies, ProductOfALegsDirectionAndAChangePoint) {
  // One leg's nut loses its preload at stop 350: it lags its direction of travel from then on.
  // The backlash (the direction alone, covered) reads part of it; the product is the better reading.
  for (unsigned seed : {111u, 112u}) {
    Bench b = make_bench(600, seed);
    const int leg = 2, from = 350;
    add_effect(b, [&](int k) -> Vector6 { return b.J[k].col(param::joint_offset + leg); },
               [&](int k) { return k >= from ? -0.009 * b.s.history.direction[k][leg] : 0.0; });
    const std::vector<GridCell> all = grid_candidates(b.s, b.g);
    const std::vector<GridCell> p = products_of(all);
    ASSERT_FALSE(p.empty()) << readings(all);
    EXPECT_EQ(p[0].target, GridTargetKind::joint) << readings(all);
    EXPECT_EQ(p[0].leg, leg);
    EXPECT_EQ(p[0].signal, GridSignal::direction) << readings(all);
    EXPECT_EQ(p[0].gain, GridGain::from_stop) << readings(all);
    EXPECT_NEAR(p[0].change_stop, from, 6);
    EXPECT_FALSE(grid_product_covered(p[0].target, p[0].index, p[0].signal, p[0].signal_index, p[0].gain_signal, p[0].gain_index,
                                      p[0].gain));
    const auto e = grid_effect(b.s, b.g, p[0]);
    EXPECT_NE(e->formula(b.s).find("[stop >= "), std::string::npos) << e->formula(b.s);
    EXPECT_EQ(e->constant_count(), 1);
    EXPECT_EQ(e->site(), ModelSite::leg);
    // The term's basis is the product: zero before the change point, the direction after.
    double before[2] = {1.0, 1.0}, after[2] = {0.0, 0.0};
    e->basis(b.s, p[0].change_stop - 1, leg, before);
    e->basis(b.s, p[0].change_stop + 1, leg, after);
    EXPECT_EQ(before[0], 0.0);
    EXPECT_NEAR(std::abs(after[0]), 1.0, 0.1);
  }
}

TEST(GridFamilies, ProductOfTheMeasurementLagAndTheSquareOfTheLoad) {
  // The reading taken early by a part of the last move, that part growing with the square of the
  // payload (not in proportion: that the lag families hold).
  Bench b = make_bench(800, 113);
  double lo = 1e9, hi = -1e9;
  for (double l : b.s.load_N) lo = std::min(lo, l), hi = std::max(hi, l);
  add_effect(b, [&](int k) -> Vector6 {
               Vector6 a = Vector6::Zero();
               for (int c = 0; c < 3; ++c) a[c] = -move_of(b, k, c);
               return a;
             },
             [&](int k) { const double u = 2.0 * (b.s.load_N[k] - lo) / (hi - lo) - 1.0; return 0.004 * u * u; });
  const std::vector<GridCell> all = grid_candidates(b.s, b.g);
  const std::vector<GridCell> p = products_of(all);
  ASSERT_FALSE(p.empty()) << readings(all);
  EXPECT_EQ(p[0].target, GridTargetKind::translation) << readings(all);
  EXPECT_EQ(p[0].signal, GridSignal::move_size) << readings(all);
  EXPECT_EQ(p[0].signal_index, p[0].index) << readings(all);
  EXPECT_EQ(p[0].gain, GridGain::quadratic) << readings(all);
  EXPECT_EQ(p[0].gain_signal, GridSignal::load) << readings(all);
}

TEST(GridFamilies, AFirstOrderEffectIsNotReadAsAProduct) {
  // A first-order gap cell (a joint with the square of pose z) and a covered one (a step of one
  // leg's joint from one stop on, leg_step_in_order) make no product: a product must beat its own
  // factors.
  for (unsigned seed : {121u, 122u, 123u}) {
    Bench b = make_bench(600, seed);
    const int leg = 1;
    add_effect(b, [&](int k) -> Vector6 { return b.J[k].col(param::joint_offset + leg); },
               [&](int k) { const double u = (pose_of(b, k, 2) - b.g.home.position_B_mm.z()) / 10.0; return 0.02 * u * u; });
    EXPECT_TRUE(products_of(grid_candidates(b.s, b.g)).empty()) << "seed " << seed << ": " << readings(grid_candidates(b.s, b.g));
    Bench c = make_bench(600, seed + 10);
    add_effect(c, [&](int k) -> Vector6 { return c.J[k].col(param::joint_offset + leg); },
               [&](int k) { return k >= 300 ? 0.02 : 0.0; });
    EXPECT_TRUE(products_of(grid_candidates(c.s, c.g)).empty()) << "seed " << seed << ": " << readings(grid_candidates(c.s, c.g));
  }
}

TEST(GridFamilies, NoCandidateOnNoiseAndTheFalseAlarmRate) {
  // The first order's and the second order's (products_of) cells together: 0 on 40 recordings.
  int alarms = 0, product_alarms = 0, recordings = 0;
  for (unsigned seed = 200; seed < 220; ++seed) {
    for (bool rotations : {false, true}) {
      Bench b = make_bench(seed % 2 ? 1000 : 400, seed, rotations);
      const std::vector<GridCell> c = grid_candidates(b.s, b.g);
      ++recordings;
      if (!products_of(c).empty()) ++product_alarms;
      if (!c.empty()) {
        ++alarms;
        ADD_FAILURE() << "seed " << seed << ": " << grid_cell_reading(c[0]) << " T " << c[0].statistic;
      }
    }
  }
  RecordProperty("grid_false_alarms", alarms);
  RecordProperty("grid_product_false_alarms", product_alarms);
  RecordProperty("grid_noise_recordings", recordings);
  EXPECT_EQ(recordings, 40);
  EXPECT_EQ(alarms, 0);
  EXPECT_EQ(product_alarms, 0);
}

TEST(GridFamilies, NoCandidateOnABacklash) {
  // A covered cell (the leg's joint with its direction) is the library's; the grid leaves it.
  for (unsigned seed : {301u, 302u}) {
    Bench b = make_bench(600, seed);
    const int leg = 3;
    add_effect(b, [&](int k) -> Vector6 { return b.J[k].col(param::joint_offset + leg); },
               [&](int k) { return -0.5 * 0.02 * b.s.history.direction[k][leg]; });
    const std::vector<GridCell> c = grid_candidates(b.s, b.g);
    EXPECT_TRUE(c.empty()) << "seed " << seed << ": " << grid_cell_reading(c[0]);
  }
}

TEST(GridFamilies, NoCandidateWithoutAResidual) {
  Bench b = make_bench(100, 41);
  b.s.geometry_residual.clear();
  EXPECT_TRUE(grid_candidates(b.s, b.g).empty());
}

TEST(GridFamilies, CoverageAuditAnswersAsTheTable) {
  // A few cells of docs/diagnosis.md's table, each way.
  EXPECT_TRUE(grid_cell_covered(GridTargetKind::joint, 0, GridSignal::direction, 0, GridShape::linear));  // backlash
  EXPECT_TRUE(grid_cell_covered(GridTargetKind::joint, 0, GridSignal::travel, 0, GridShape::sine));       // lead_periodic
  EXPECT_FALSE(grid_cell_covered(GridTargetKind::joint, 0, GridSignal::move_size, 0, GridShape::linear));
  EXPECT_TRUE(grid_cell_covered(GridTargetKind::translation, 0, GridSignal::time, 0, GridShape::saturating));  // instrument_drift
  EXPECT_FALSE(grid_cell_covered(GridTargetKind::translation, 0, GridSignal::temperature, 0, GridShape::saturating));
  EXPECT_TRUE(grid_cell_covered(GridTargetKind::dimension, static_cast<int>(GridDimension::base_radial), GridSignal::temperature, 0,
                                GridShape::linear));
  EXPECT_FALSE(grid_cell_covered(GridTargetKind::dimension, static_cast<int>(GridDimension::bar_length), GridSignal::load, 0,
                                 GridShape::linear));
  // The products: signal_product (direction × load), the pose products, the lag with a step.
  EXPECT_TRUE(grid_product_covered(GridTargetKind::joint, 0, GridSignal::direction, 0, GridSignal::load, 0, GridGain::sign_or_linear));
  EXPECT_TRUE(grid_product_covered(GridTargetKind::translation, 1, GridSignal::pose, 0, GridSignal::temperature, 0,
                                   GridGain::sign_or_linear));
  EXPECT_TRUE(grid_product_covered(GridTargetKind::translation, 0, GridSignal::move_size, 0, GridSignal::stop, 0, GridGain::from_stop));
  EXPECT_FALSE(grid_product_covered(GridTargetKind::joint, 0, GridSignal::direction, 0, GridSignal::stop, 0, GridGain::from_stop));
  EXPECT_FALSE(grid_product_covered(GridTargetKind::translation, 0, GridSignal::move_size, 0, GridSignal::load, 0, GridGain::quadratic));
  // The docs' table is this function's output: the joint row's direction column holds time, the
  // load, the travel and the usage as covered (signal_product, dead_band_along_travel,
  // direction_times_usage), the change point column every A but time and the stop order, scanned.
  const std::string table = grid_product_coverage_table();
  EXPECT_NE(table.find("| leg i joint | tLqu / **oTpsmfr** |"), std::string::npos) << table;
  EXPECT_NE(table.find("| · / **TLpsmfdrqu** |\n| all joints |"), std::string::npos) << table;
  EXPECT_NE(table.find("| all joints | — |"), std::string::npos) << table;
  std::printf("%s", table.c_str());
}

}  // namespace
