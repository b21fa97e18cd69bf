#include "hexaglide/diagnosis/physics_effects.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/units.hpp"

using namespace hexaglide;

namespace {

// A three-stop recording with time, temperature and load, and its signals at the nominal poses.
struct Fixture {
  Geometry nominal = paper_prototype();
  Recording recording;
  std::vector<Pose> poses;
  EffectSignals signals;

  explicit Fixture(bool with_covariates = true) {
    const double q[3][6] = {{1, 2, 3, 4, 5, 6}, {3, 2, 1, 4, 5, 7}, {2.5, 2, 4, 4, 5, 6.5}};
    for (const auto& row : q) {
      RecordedStop s;
      for (int i = 0; i < 6; ++i) s.q_mm[i] = row[i];
      recording.stops.push_back(s);
      poses.push_back(*forward_kinematics(nominal, s.q_mm).pose);
    }
    if (with_covariates) {
      recording.time_s = {0.0, 1800.0, 7200.0};
      recording.covariates = {{"temp_C", {20.0, 21.5, 23.0}}, {"load_N", {0.0, 100.0, 250.0}}};
    }
    signals = effect_signals(recording, nominal, poses, 10.0);
  }
};

double basis0(const PhysicsEffect* e, const EffectSignals& s, int stop, int leg) {
  double b[8];
  e->basis(s, stop, leg, b);
  return b[0];
}

}  // namespace

TEST(PhysicsEffects, LibraryHoldsTheFiveNamedEffects) {
  const auto& library = physics_effect_library();
  ASSERT_EQ(library.size(), 5u);
  const char* names[] = {"backlash", "lead_scale", "lead_periodic", "thermal_growth", "compliance"};
  for (int k = 0; k < 5; ++k) {
    EXPECT_STREQ(library[k]->name(), names[k]);
    EXPECT_EQ(find_physics_effect(names[k]), library[k]);
  }
  EXPECT_EQ(find_physics_effect("friction"), nullptr);
  EXPECT_EQ(find_physics_effect("lead_periodic")->parameters_per_leg(), 2);
}

TEST(PhysicsEffects, BacklashLagsHalfTheDeadBandBehindTheDirectionOfTravel) {
  const Fixture f;
  const PhysicsEffect* e = find_physics_effect("backlash");
  EXPECT_EQ(basis0(e, f.signals, 0, 0), 0.0);    // not moved yet
  EXPECT_EQ(basis0(e, f.signals, 1, 0), -0.5);   // q1 went up: the carriage is b/2 low
  EXPECT_EQ(basis0(e, f.signals, 2, 0), 0.5);    // then down
  EXPECT_EQ(basis0(e, f.signals, 2, 1), 0.0);    // q2 never moved
  EXPECT_EQ(e->signal(f.signals, 2, 0), -1.0);
  EXPECT_EQ(e->signal_name(f.signals), "direction_of_travel");
  EXPECT_EQ(e->coefficient_names(f.signals)[0], "dead_band_mm");
}

TEST(PhysicsEffects, LeadScaleAndPeriodicReadTheJointTravel) {
  const Fixture f;
  EXPECT_EQ(basis0(find_physics_effect("lead_scale"), f.signals, 1, 5), 7.0);
  const PhysicsEffect* p = find_physics_effect("lead_periodic");
  double b[2];
  p->basis(f.signals, 2, 2, b);  // q3 = 4 mm on a 10 mm lead
  EXPECT_NEAR(b[0], std::sin(2 * kPi * 0.4), 1e-15);
  EXPECT_NEAR(b[1], std::cos(2 * kPi * 0.4), 1e-15);
  EXPECT_DOUBLE_EQ(p->signal(f.signals, 0, 5), 6.0);
}

TEST(PhysicsEffects, PeriodicReportsAmplitudeAndPhaseWithPropagatedUncertainty) {
  const Fixture f;
  const PhysicsEffect* p = find_physics_effect("lead_periodic");
  const double beta[2] = {0.003, 0.004};  // A sin(x + φ) = A cos φ sin x + A sin φ cos x
  const double cov[4] = {1e-8, 0.0, 0.0, 1e-8};
  const auto r = p->reported_parameters(f.signals, beta, cov);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].name, "amplitude_mm");
  EXPECT_NEAR(r[0].value, 0.005, 1e-15);
  EXPECT_NEAR(r[0].uncertainty, 1e-4, 1e-12);  // isotropic: σ_A = σ
  EXPECT_NEAR(r[1].value, std::atan2(0.004, 0.003) * kDegPerRad, 1e-12);
  EXPECT_NEAR(r[1].uncertainty, 1e-4 / 0.005 * kDegPerRad, 1e-9);  // σ_φ = σ / A
}

TEST(PhysicsEffects, ThermalGrowthFollowsTemperatureElseTime) {
  const Fixture with;
  const PhysicsEffect* e = find_physics_effect("thermal_growth");
  EXPECT_DOUBLE_EQ(basis0(e, with.signals, 2, 3), 3.0);  // K above the first stop
  EXPECT_EQ(e->coefficient_names(with.signals)[0], "growth_mm_per_K");
  Fixture time_only;
  time_only.recording.covariates.clear();
  time_only.recording.time_s = {0.0, 1800.0, 7200.0};
  const EffectSignals s = effect_signals(time_only.recording, time_only.nominal, time_only.poses, 10.0);
  EXPECT_DOUBLE_EQ(basis0(e, s, 1, 0), 0.5);  // hours
  EXPECT_EQ(e->coefficient_names(s)[0], "growth_mm_per_h");
  const Fixture none(false);
  std::string why;
  EXPECT_FALSE(e->applicable(none.signals, &why));
  EXPECT_NE(why.find("temp_C"), std::string::npos);
  EXPECT_FALSE(find_physics_effect("compliance")->applicable(none.signals, &why));
  EXPECT_NE(why.find("load_N"), std::string::npos);
  EXPECT_TRUE(find_physics_effect("backlash")->applicable(none.signals));
}

TEST(PhysicsEffects, ComplianceUsesTheStaticsOfTheLegs) {
  const Fixture f;
  Vector6 support = Vector6::Zero();
  support[2] = 1.0;
  for (int k = 0; k < 3; ++k) {
    const Matrix6 J_q_x = jacobian_q_x(f.nominal, f.poses[k], f.recording.stops[k].q_mm);
    // The actuator forces balance one newton carried upward at the platform origin.
    EXPECT_LT((J_q_x.transpose() * f.signals.force_per_load[k] - support).norm(), 1e-12);
  }
  // Six legs share the load: their forces' vertical components sum to it (vertical axes).
  EXPECT_NEAR(f.signals.force_per_load[0].sum(), 1.0, 0.05);
  const PhysicsEffect* e = find_physics_effect("compliance");
  EXPECT_DOUBLE_EQ(basis0(e, f.signals, 2, 4), -f.signals.force_per_load[2][4] * 250.0);
  EXPECT_EQ(basis0(e, f.signals, 0, 4), 0.0);  // no load
}

TEST(PhysicsEffects, EveryEffectExplainsItself) {
  const Fixture f;
  for (const PhysicsEffect* e : physics_effect_library()) {
    EXPECT_GT(e->physics(f.signals).size(), 60u) << e->name();
    EXPECT_NE(e->physics(f.signals).find("nominal model assumes"), std::string::npos) << e->name();
    EXPECT_NE(e->evidence_phrase(f.signals, 2).find("leg 3"), std::string::npos) << e->name();
    EXPECT_EQ(e->coefficient_names(f.signals).size(), static_cast<size_t>(e->parameters_per_leg()));
  }
}

TEST(PhysicsEffects, ASeriesKeyTellsEveryConstantApartAndRepeatsForTheSame) {
  // Keys name a series by its constant's exact bits: neighbouring doubles, signed zeros and
  // another name are different series; the same name and constant find the same one.
  const double tau_s = 1800.0;
  EXPECT_EQ(SeriesCache::key("response", tau_s), SeriesCache::key("response", 1800.0));
  EXPECT_NE(SeriesCache::key("response", tau_s), SeriesCache::key("response", std::nextafter(tau_s, 2000.0)));
  EXPECT_NE(SeriesCache::key("response", 0.0), SeriesCache::key("response", -0.0));
  EXPECT_NE(SeriesCache::key("response", tau_s), SeriesCache::key("time response", tau_s));
  SeriesCache cache;
  int made = 0;
  auto make = [&made] {
    ++made;
    return std::vector<double>{1.0};
  };
  cache.get(SeriesCache::key("response", tau_s), make);
  cache.get(SeriesCache::key("response", 1800.0), make);
  cache.get(SeriesCache::key("response", 900.0), make);
  EXPECT_EQ(made, 2);
}
