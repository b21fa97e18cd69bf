// Recording diagnosis: the whole pipeline (baseline, identifiability, calibration, effect
// selection, findings) on 1,000 stops, and reading a 1,000-stop CSV.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <string>

#include "hexaglide/diagnosis/diagnosis.hpp"
#include "hexaglide/diagnosis/noise_floor.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/study/paper_reference.hpp"
#include "hexaglide/diagnosis/recording_synthesis.hpp"

namespace {

using namespace hexaglide;

const Recording& recording(const char* effect) {
  static std::map<std::string, Recording> cache;
  auto it = cache.find(effect);
  if (it == cache.end()) {
    SynthesisOptions o;
    o.stops = 1000;
    o.seed = 1;
    o.geometric_errors = paper_tolerances(StudySource::combined);
    if (std::string(effect) == "backlash") o.effects = {{"backlash", {1, 4}, 0.02}};
    Recording r = synthesize_recording(paper_prototype(), o).recording;
    if (std::string(effect) == "drift") {
      // Out of the library: the instrument's z creeps by 25 um (time constant 20 min).
      for (size_t k = 0; k < r.stops.size(); ++k) {
        r.stops[k].measured_pose[kZ] += 0.025 * (1.0 - std::exp(-(r.time_s[k] - r.time_s[0]) / 1200.0));
      }
    }
    it = cache.emplace(effect, std::move(r)).first;
  }
  return it->second;
}

// Arg: threads (1 or 2).
void BM_Diagnose1000Stops_NothingHidden(benchmark::State& state) {
  const Recording& r = recording("none");
  DiagnosisOptions o;
  o.calibration.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(diagnose(r, paper_prototype(), o));
}
BENCHMARK(BM_Diagnose1000Stops_NothingHidden)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Diagnose1000Stops_BacklashOnTwoLegs(benchmark::State& state) {
  const Recording& r = recording("backlash");
  DiagnosisOptions o;
  o.calibration.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(diagnose(r, paper_prototype(), o));
}
BENCHMARK(BM_Diagnose1000Stops_BacklashOnTwoLegs)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Discovery included: an out-of-library instrument drift, found in the dictionary (issue 12).
void BM_Diagnose1000Stops_DiscoveredInstrumentDrift(benchmark::State& state) {
  const Recording& r = recording("drift");
  DiagnosisOptions o;
  o.calibration.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(diagnose(r, paper_prototype(), o));
}
BENCHMARK(BM_Diagnose1000Stops_DiscoveredInstrumentDrift)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The noise floor alone (issue 12, round 3): the ten difference pairings on 1,000 stops, as
// diagnose runs them twice (geometry-only and final residual) for the position and twice for the
// rotation. The residual here is the measured position about its mean and the measured poses stand
// in for the commanded ones: the cost does not depend on the values.
void BM_NoiseFloorPairings1000Stops(benchmark::State& state) {
  const Recording& r = recording("none");
  const MotionHistory history = motion_history(r);
  std::vector<Vector3> residual;
  std::vector<Vector6> poses;
  Vector3 mean = Vector3::Zero();
  for (const RecordedStop& s : r.stops) mean += s.measured_pose.head<3>() / static_cast<double>(r.stops.size());
  for (const RecordedStop& s : r.stops) {
    residual.push_back(s.measured_pose.head<3>() - mean);
    poses.push_back(s.measured_pose);
  }
  const std::vector<bool> valid(r.stops.size(), true);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        robust_difference_noise_estimate(difference_signals(r, history, poses), residual, valid));
  }
}
BENCHMARK(BM_NoiseFloorPairings1000Stops)->Unit(benchmark::kMillisecond);

void BM_RecordingFromCsv1000Stops(benchmark::State& state) {
  const std::string text = io::recording_to_csv(recording("none"));
  for (auto _ : state) benchmark::DoNotOptimize(io::recording_from_csv(text));
}
BENCHMARK(BM_RecordingFromCsv1000Stops)->Unit(benchmark::kMillisecond);

}  // namespace
