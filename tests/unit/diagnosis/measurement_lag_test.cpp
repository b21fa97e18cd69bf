// The measurement read early by a part of the last move that changes with a signal: the modulated
// measurement-lag families (measurement_lag_families.hpp) found by the diagnosis with their sizes
// and constants, and nothing of them on noise or on a lag that does not change.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "hexaglide/diagnosis/diagnosis.hpp"
#include "hexaglide/diagnosis/measurement_lag_families.hpp"
#include "hexaglide/diagnosis/recording_synthesis.hpp"
#include "hexaglide/study/paper_reference.hpp"

using namespace hexaglide;

namespace {

SignalFactor factor(const std::string& signal, SignalForm form = SignalForm::linear, double threshold = 0.0) {
  SignalFactor f;
  f.signal = signal;
  f.form = form;
  f.threshold = threshold;
  return f;
}

ConcealedEffect timing_lag(double size, std::vector<SignalFactor> factors) {
  ConcealedEffect e;
  e.effect = "reading_taken_before_settled";
  e.site = SynthesisSite::measurement;
  e.target = "timing_lag";
  e.size = size;
  e.factors = std::move(factors);
  return e;
}

Diagnosis diagnose_concealed(const std::vector<ConcealedEffect>& effects, std::uint64_t seed, int stops = 700) {
  SynthesisOptions o;
  o.stops = stops;
  o.seed = seed;
  o.position_noise_mm = 0.004;
  o.geometric_errors = paper_tolerances(StudySource::combined);
  o.concealed = effects;
  return diagnose(synthesize_recording(paper_prototype(), o).recording, paper_prototype());
}

std::string names(const Diagnosis& d) {
  std::string s;
  for (const EffectFinding& f : d.findings) s += " " + f.effect;
  return s;
}

const EffectFinding* finding(const Diagnosis& d, const std::string& name) {
  for (const EffectFinding& f : d.findings) {
    if (f.effect == name) return &f;
  }
  return nullptr;
}

// The form `name` is found alone at the measurement site, its fraction c within 3σ and 15 % of
// `size`, and the verdict is explained.
const EffectFinding* expect_found(const Diagnosis& d, const std::string& name, double size) {
  const EffectFinding* f = finding(d, name);
  EXPECT_NE(f, nullptr) << "found:" << names(d) << "; " << d.verdict.text;
  if (!f) return nullptr;
  EXPECT_EQ(d.findings.size(), 1u) << names(d);
  EXPECT_EQ(f->site, ModelSite::measurement);
  EXPECT_FALSE(f->library);
  EXPECT_TRUE(d.verdict.explained) << d.verdict.text;
  EXPECT_FALSE(f->parameters.empty());
  if (f->parameters.empty() || f->parameters[0].empty()) return f;
  const NamedValue& c = f->parameters[0][0];
  EXPECT_LE(std::abs(c.value - size), 3.0 * c.uncertainty) << c.name << " " << c.value << " ± " << c.uncertainty;
  EXPECT_LE(std::abs(c.value - size), 0.15 * size) << c.name << " " << c.value;
  EXPECT_NE(f->physics.find("before the machine has settled"), std::string::npos) << f->physics;
  return f;
}

}  // namespace

TEST(MeasurementLag, APartOfTheLastMoveGrowingWithTheTemperatureIsFound) {
  // 3e-4 of the last move per K of the temperature rise (the run warms by about 4 K).
  const Diagnosis d = diagnose_concealed({timing_lag(3e-4, {factor("temperature_rise_K")})}, 81);
  const EffectFinding* f = expect_found(d, "measurement_lag_with_temp_C", 3e-4);
  if (f) {
    EXPECT_EQ(f->signal_family, "temperature");
  }
}

TEST(MeasurementLag, APartOfTheLastMoveGrowingWithTheLoadIsFound) {
  // 4e-6 of the last move per N of load (0..250 N per stop).
  const Diagnosis d = diagnose_concealed({timing_lag(4e-6, {factor("load_N")})}, 82);
  const EffectFinding* f = expect_found(d, "measurement_lag_with_load_N", 4e-6);
  if (f) {
    EXPECT_EQ(f->signal_family, "load");
  }
}

TEST(MeasurementLag, APartOfTheLastMoveFromOneStopOnIsFoundWithThatStop) {
  // From stop index 300 on, every reading holds 1e-3 of the last move (a dwell shortened).
  const Diagnosis d = diagnose_concealed({timing_lag(1e-3, {factor("stop_index", SignalForm::step, 300.0)})}, 83);
  const EffectFinding* f = expect_found(d, "measurement_lag_step_in_order", 1e-3);
  if (!f) return;
  ASSERT_EQ(f->constants.size(), 1u);
  EXPECT_EQ(f->constants[0].name, "changed_at_stop");
  EXPECT_LE(std::abs(f->constants[0].value - 300.0), f->constants[0].uncertainty)
      << f->constants[0].value << " ± " << f->constants[0].uncertainty;
}

// The part read is largest at the start and dies away as the machine warms in (1.2e-3·exp(−t/2000 s)
// of the last move), or grows to a level (1.2e-3·(1 − exp(−t/2000 s))): the time-shaped lag,
// pre-scanned and found with its time constant.
TEST(MeasurementLag, APartOfTheLastMoveDecayingOrRisingWithTimeIsFoundWithItsTimeConstant) {
  struct Shape {
    SignalForm form;
    const char* name;
  };
  for (const Shape& shape : {Shape{SignalForm::decay, "measurement_lag_decaying_with_t_s"},
                             Shape{SignalForm::saturating, "measurement_lag_rising_with_t_s"}}) {
    SignalFactor time = factor("t_s", shape.form);
    time.time_constant = 2000.0;
    const Diagnosis d = diagnose_concealed({timing_lag(1.2e-3, {time})}, 88);
    const EffectFinding* f = expect_found(d, shape.name, 1.2e-3);
    if (!f) continue;
    EXPECT_EQ(f->signal_family, "time");
    ASSERT_EQ(f->constants.size(), 1u);
    EXPECT_EQ(f->constants[0].name, "time_constant_s");
    EXPECT_LE(std::abs(f->constants[0].value - 2000.0), std::max(3.0 * f->constants[0].uncertainty, 300.0))
        << shape.name << " " << f->constants[0].value << " ± " << f->constants[0].uncertainty;
  }
}

TEST(MeasurementLag, NoModulatedLagOnNoiseNorOnALagThatDoesNotChange) {
  for (std::uint64_t seed : {84u, 85u, 86u}) {
    const Diagnosis clean = diagnose_concealed({}, seed);
    for (const EffectFinding& f : clean.findings) {
      EXPECT_EQ(f.effect.find("measurement_lag"), std::string::npos) << seed << ":" << names(clean);
    }
  }
  // A constant 1e-3 of the last move is the plain measurement_lag.
  const Diagnosis d = diagnose_concealed({timing_lag(1e-3, {})}, 87);
  EXPECT_NE(finding(d, "measurement_lag"), nullptr) << names(d);
  for (const EffectFinding& f : d.findings) {
    EXPECT_EQ(f.effect.find("measurement_lag_"), std::string::npos) << names(d);
  }
}
