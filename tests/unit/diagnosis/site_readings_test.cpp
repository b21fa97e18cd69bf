#include "hexaglide/diagnosis/site_readings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hexaglide/kinematics/geometric_parameters.hpp"

using namespace hexaglide;

namespace {

// A hand-made source term: at `site`, one coefficient; at a pose site a z shift of the reading
// by c·t, at the legs c·t (+ c·leg when leg_dependent) on every leg.
class Source final : public PhysicsEffect {
 public:
  Source(ModelSite site, std::string family, bool leg_dependent = false)
      : site_(site), family_(std::move(family)), leg_dependent_(leg_dependent) {}
  const char* name() const override { return "test_source"; }
  bool library() const override { return false; }
  ModelSite site() const override { return site_; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override {
    b[0] = s.time_s[stop] + (leg_dependent_ ? leg : 0);
  }
  void pose_basis(const EffectSignals& s, int stop, const ParameterJacobian&, double* a) const override {
    for (int k = 0; k < 6; ++k) a[k] = 0.0;
    a[2] = s.time_s[stop];
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return {"c"}; }
  std::string signal_name(const EffectSignals&) const override { return "t_s"; }
  double signal(const EffectSignals& s, int stop, int) const override { return s.time_s[stop]; }
  std::string signal_family(const EffectSignals&) const override { return family_; }
  std::string physics(const EffectSignals&) const override { return "test"; }
  std::string evidence_phrase(const EffectSignals&, int) const override { return "test"; }
  std::string implausibility(const EffectSignals&, const double* beta) const override {
    return beta[0] < 0.0 ? "a negative c" : "";
  }

 private:
  ModelSite site_;
  std::string family_;
  bool leg_dependent_;
};

EffectSignals signals_of(int n) {
  EffectSignals s;
  for (int k = 0; k < n; ++k) {
    s.q_mm.push_back(JointVector::Constant(k));
    s.time_s.push_back(10.0 * k);
    Pose p;
    p.position_B_mm = Vector3(0.0, 0.0, 0.1 * k);
    s.nominal_poses.push_back(p);
  }
  return s;
}

}  // namespace

TEST(SiteReadings, AMeasurementResponseIsReadAtTheLegsAndTheBarsNotAtItsOwnSite) {
  const EffectSignals s = signals_of(11);
  const Source source(ModelSite::measurement, "time");
  const double beta = 0.002;
  const auto readings = site_readings(source, &beta, s);
  ASSERT_EQ(readings.size(), 2u);
  EXPECT_EQ(readings[0]->site(), ModelSite::all_legs);
  EXPECT_EQ(readings[1]->site(), ModelSite::geometry);
  EXPECT_EQ(std::string(readings[0]->name()), "test_source_at_all_legs");
  // The series is the source's response normalised to max |g| = 1 (its sign is the principal
  // direction's), the same on every leg.
  double b = 0.0;
  for (int stop = 0; stop < 11; ++stop) {
    for (int leg = 0; leg < kLegCount; ++leg) {
      readings[0]->basis(s, stop, leg, &b);
      EXPECT_NEAR(std::abs(b), stop / 10.0, 1e-12);
    }
  }
  // The bars' reading moves the pose through the bar-length columns of the Jacobian.
  ParameterJacobian J = ParameterJacobian::Zero();
  for (int i = 0; i < kLegCount; ++i) J(2, param::bar_length + i) = 1.0 + i;
  Vector6 a;
  readings[1]->pose_basis(s, 5, J, a.data());
  EXPECT_NEAR(std::abs(a[2]), 21.0 * 0.5, 1e-12);
  // The series was shaped by the source's coefficient: counted as its constant.
  EXPECT_EQ(readings[0]->constant_count(), 1);
  EXPECT_FALSE(readings[0]->library());
}

TEST(SiteReadings, AnAllLegsTermWhoseCorrectionDiffersByLegHasNoSingleSeries) {
  const EffectSignals s = signals_of(11);
  const double beta = 1.0;
  EXPECT_TRUE(site_readings(Source(ModelSite::all_legs, "time", true), &beta, s).empty());
  const auto alike = site_readings(Source(ModelSite::all_legs, "time"), &beta, s);
  ASSERT_EQ(alike.size(), 2u);
  EXPECT_EQ(alike[0]->site(), ModelSite::measurement);
  EXPECT_EQ(alike[0]->parameters_per_leg(), 3);
  // A leg-site term is not read elsewhere here (decide_rival_readings weighs its legs).
  EXPECT_TRUE(site_readings(Source(ModelSite::leg, "time"), &beta, s).empty());
}

TEST(SiteReadings, APoseTermsSignalIsReadAtTheBarsComponentByComponent) {
  const EffectSignals s = signals_of(11);
  EXPECT_TRUE(signal_site_readings(Source(ModelSite::platform, "time"), s).empty());
  const auto readings = signal_site_readings(Source(ModelSite::platform, "pose"), s);
  // Only z varies over these stops: one reading, centred and normalised.
  ASSERT_EQ(readings.size(), 1u);
  EXPECT_EQ(std::string(readings[0]->name()), "bar_length_with_pose_z_mm");
  EXPECT_EQ(readings[0]->site(), ModelSite::geometry);
  EXPECT_EQ(readings[0]->constant_count(), 0);
  ParameterJacobian J = ParameterJacobian::Zero();
  J(2, param::bar_length) = 1.0;
  Vector6 a;
  readings[0]->pose_basis(s, 10, J, a.data());
  EXPECT_NEAR(a[2], 1.0, 1e-12);
  readings[0]->pose_basis(s, 5, J, a.data());
  EXPECT_NEAR(a[2], 0.0, 1e-12);
}

namespace {

// A per-leg source whose response is `pattern` at every stop (its signal t_s).
class LegSource final : public PhysicsEffect {
 public:
  explicit LegSource(std::vector<double> pattern) : pattern_(std::move(pattern)) {}
  const char* name() const override { return "leg_source"; }
  bool library() const override { return true; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals&, int stop, int, double* b) const override { b[0] = pattern_[stop]; }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return {"c"}; }
  std::string signal_name(const EffectSignals&) const override { return "t_s"; }
  double signal(const EffectSignals& s, int stop, int) const override { return s.time_s[stop]; }
  std::string signal_family(const EffectSignals&) const override { return "time"; }
  std::string physics(const EffectSignals&) const override { return "test"; }
  std::string evidence_phrase(const EffectSignals&, int) const override { return "test"; }

 private:
  std::vector<double> pattern_;
};

}  // namespace

TEST(SiteReadings, ALegsResponseInTimeIsReadAlongItsAccumulatedTravelNotAlongTimeAgain) {
  // Every leg moves 1 mm per stop, so its accumulated travel grows with time: the one correlated
  // signal besides the source's own. The reading acts on its leg only, from 0 at the first stop,
  // in metres run.
  const EffectSignals s = signals_of(11);
  std::vector<double> response;
  for (double t : s.time_s) response.push_back(t / 3600.0);
  const LegSource source(response);
  const auto readings = leg_signal_readings(source, 2, s);
  ASSERT_EQ(readings.size(), 1u);
  const PhysicsEffect& r = *readings[0];
  EXPECT_EQ(std::string(r.name()), "leg_drift_with_accumulated_travel_mm");
  EXPECT_FALSE(r.library());
  EXPECT_EQ(r.site(), ModelSite::leg);
  EXPECT_EQ(r.parameters_per_leg(), 1);
  EXPECT_EQ(r.constant_count(), 0);
  double b = 1.0;
  r.basis(s, 0, 2, &b);
  EXPECT_EQ(b, 0.0);
  r.basis(s, 10, 2, &b);
  EXPECT_NEAR(b, 10.0 / 1000.0, 1e-12);
  r.basis(s, 10, 1, &b);
  EXPECT_EQ(b, 0.0);
}

TEST(SiteReadings, OnlySignalsCorrelatedWithTheResponseAreRead) {
  // A response that alternates from stop to stop: the accumulated travel (a ramp) is not correlated
  // with it, a load that alternates alike is.
  EffectSignals s = signals_of(12);
  std::vector<double> response;
  for (int k = 0; k < 12; ++k) {
    response.push_back(k % 2 ? 1.0 : -1.0);
    s.load_N.push_back(k % 2 ? 200.0 : 50.0);
  }
  const LegSource source(response);
  const auto readings = leg_signal_readings(source, 0, s);
  ASSERT_EQ(readings.size(), 1u);
  EXPECT_EQ(std::string(readings[0]->name()), "leg_drift_with_load_N");
  EXPECT_EQ(readings[0]->signal_family(s), "load");
  // Not for a source at another site.
  const Source shared(ModelSite::all_legs, "time");
  EXPECT_TRUE(leg_signal_readings(shared, 0, s).empty());
}

TEST(SiteReadings, APerLegSeriesAlikeOnItsLegsIsReadAtTheSharedSites) {
  // c·t on every leg: one series, read at every leg together, the instrument and the bars, each
  // counting the source's constants only (none here); its value at a stop is g = t / max t.
  const EffectSignals s = signals_of(11);
  const Source source(ModelSite::leg, "time");
  const auto readings = leg_response_site_readings(source, {1, 4}, s);
  ASSERT_EQ(readings.size(), 3u);
  EXPECT_EQ(readings[0]->site(), ModelSite::all_legs);
  EXPECT_EQ(readings[1]->site(), ModelSite::measurement);
  EXPECT_EQ(readings[2]->site(), ModelSite::geometry);
  for (const auto& r : readings) {
    EXPECT_EQ(r->constant_count(), 0);
    EXPECT_EQ(r->signal_family(s), "time");
  }
  double b = 0.0;
  readings[0]->basis(s, 5, 2, &b);
  EXPECT_NEAR(b, 0.5, 1e-12);
  std::vector<double> a(18, 0.0);
  readings[1]->pose_basis(s, 10, ParameterJacobian::Zero(), a.data());
  EXPECT_NEAR(a[0], 1.0, 1e-12);
  EXPECT_NEAR(a[7], 1.0, 1e-12);
  EXPECT_NEAR(a[14], 1.0, 1e-12);
}

TEST(SiteReadings, APerLegSeriesThatDiffersByLegOrActsOnOneLegIsNotReadElsewhere) {
  const EffectSignals s = signals_of(11);
  EXPECT_TRUE(leg_response_site_readings(Source(ModelSite::leg, "time", true), {1, 4}, s).empty());
  EXPECT_TRUE(leg_response_site_readings(Source(ModelSite::leg, "time"), {3}, s).empty());
  EXPECT_TRUE(leg_response_site_readings(Source(ModelSite::measurement, "time"), {1, 4}, s).empty());
}

TEST(SiteReadings, APerLegBasisIsReadWithOneSetOfCoefficientsAtEveryJointAndEveryBar) {
  // c·(t + leg): a basis that differs by leg. The all-legs reading keeps each leg's own basis at
  // the joints; the geometry reading changes every bar i's length by c·(t + i); both count the
  // source's constants (none here) and keep its family.
  const EffectSignals s = signals_of(11);
  const Source source(ModelSite::leg, "time", true);
  const auto readings = leg_basis_shared_readings(source, s);
  ASSERT_EQ(readings.size(), 2u);
  EXPECT_EQ(readings[0]->site(), ModelSite::all_legs);
  EXPECT_EQ(readings[1]->site(), ModelSite::geometry);
  EXPECT_EQ(std::string(readings[0]->name()), "common_test_source");
  EXPECT_EQ(std::string(readings[1]->name()), "test_source_read_at_bar_lengths");
  for (const auto& r : readings) {
    EXPECT_EQ(r->parameters_per_leg(), 1);
    EXPECT_EQ(r->constant_count(), 0);
    EXPECT_EQ(r->signal_family(s), "time");
    EXPECT_FALSE(r->library());
  }
  for (int leg = 0; leg < kLegCount; ++leg) {
    double b = -1.0, g = -1.0;
    readings[0]->basis(s, 5, leg, &b);
    EXPECT_DOUBLE_EQ(b, 50.0 + leg);
    readings[1]->basis(s, 5, leg, &g);
    EXPECT_DOUBLE_EQ(g, 0.0);
  }
  ParameterJacobian J = ParameterJacobian::Zero();
  for (int i = 0; i < kLegCount; ++i) J(2, param::bar_length + i) = 1.0 + i;  // bar i moves z by (1 + i) per mm
  std::vector<double> a(6, 0.0);
  readings[1]->pose_basis(s, 5, J, a.data());
  double z = 0.0;
  for (int i = 0; i < kLegCount; ++i) z += (1.0 + i) * (50.0 + i);
  EXPECT_NEAR(a[2], z, 1e-9);
  EXPECT_NEAR(a[0], 0.0, 1e-12);
  readings[0]->pose_basis(s, 5, J, a.data());
  EXPECT_NEAR(a[2], 0.0, 1e-12);
}

TEST(SiteReadings, TheSharedReadingAtEveryJointKeepsTheSourcesPlausibilityRule) {
  // A coefficient the source's rule rejects on one leg is rejected when every leg shares it; at the
  // bar lengths the coefficient moves another dimension and the source's rule does not apply.
  const EffectSignals s = signals_of(11);
  const Source source(ModelSite::leg, "time", true);
  const auto readings = leg_basis_shared_readings(source, s);
  ASSERT_EQ(readings.size(), 2u);
  const double negative = -1.0, positive = 1.0;
  EXPECT_EQ(readings[0]->implausibility(s, &negative), "a negative c");
  EXPECT_EQ(readings[0]->implausibility(s, &positive), "");
  EXPECT_EQ(readings[1]->implausibility(s, &negative), "");
}

TEST(SiteReadings, OnlyAPerLegSourceIsReadWithSharedCoefficients) {
  const EffectSignals s = signals_of(11);
  EXPECT_TRUE(leg_basis_shared_readings(Source(ModelSite::measurement, "time"), s).empty());
  EXPECT_TRUE(leg_basis_shared_readings(Source(ModelSite::all_legs, "time"), s).empty());
  EXPECT_TRUE(leg_basis_shared_readings(Source(ModelSite::leg, "time"), signals_of(1)).empty());
}
