#include "acceptance/discovery_cases.hpp"

#include <algorithm>

#include "hexaglide/study/paper_reference.hpp"

namespace hexaglide::discovery {

const char* to_string(CaseKind kind) {
  switch (kind) {
    case CaseKind::library_untold: return "library, untold constants";
    case CaseKind::out_of_library: return "out of library";
    case CaseKind::combination: return "combination";
    case CaseKind::clean: return "clean";
  }
  return "unknown";
}

SynthesisOptions base_options(int seed) {
  SynthesisOptions o;
  o.stops = kStops;
  o.seed = static_cast<std::uint64_t>(seed);
  o.geometric_errors = paper_tolerances(StudySource::combined);
  o.position_noise_mm = kNoiseMm;
  return o;
}

std::vector<int> drawn_legs(int seed, int salt, int count) {
  std::uint64_t z = static_cast<std::uint64_t>(seed) * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(salt) * 0xbf58476d1ce4e5b9ULL;
  std::vector<int> legs;
  while (static_cast<int>(legs.size()) < count) {
    z += 0x9e3779b97f4a7c15ULL;
    std::uint64_t x = z;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    const int leg = static_cast<int>((x ^ (x >> 31)) % kLegCount);
    if (std::find(legs.begin(), legs.end(), leg) == legs.end()) legs.push_back(leg);
  }
  std::sort(legs.begin(), legs.end());
  return legs;
}

SignalFactor factor(const std::string& signal, SignalForm form) {
  SignalFactor f;
  f.signal = signal;
  f.form = form;
  return f;
}

SignalFactor periodic(const std::string& signal, double period) {
  SignalFactor f = factor(signal, SignalForm::sine);
  f.period = period;
  f.draw_phase = true;
  return f;
}

SignalFactor shaped(const std::string& signal, SignalForm form, double constant) {
  SignalFactor f = factor(signal, form);
  if (form == SignalForm::step) f.threshold = constant;
  else if (form == SignalForm::tanh || form == SignalForm::gaussian) f.scale = constant;
  else f.time_constant = constant;
  return f;
}

ConcealedEffect concealed(const std::string& effect, SynthesisSite site, const std::string& target,
                          std::vector<int> legs, double size, const std::string& size_unit,
                          const std::string& signal_family, std::vector<SignalFactor> factors,
                          std::vector<std::pair<std::string, double>> constants, bool library) {
  ConcealedEffect e;
  e.effect = effect;
  e.library = library;
  e.site = site;
  e.target = target;
  e.legs = std::move(legs);
  e.size = size;
  e.size_unit = size_unit;
  e.signal_family = signal_family;
  e.factors = std::move(factors);
  e.constants = std::move(constants);
  return e;
}

namespace {

// The effects, by seed (legs drawn per seed; `salt` keeps the legs of combined effects apart).
ConcealedEffect lead_5mm(std::vector<int> legs) {
  return concealed("lead_periodic", SynthesisSite::leg, "joint_mm", std::move(legs), 0.008, "amplitude_mm", "screw_phase",
                   {periodic("q_mm", 5.0)}, {{"period_mm", 5.0}}, true);
}
ConcealedEffect progressive_lead(std::vector<int> legs) {
  // A lead error growing along the screw (a tapered or bent screw): δq = c·q², 32 µm at 40 mm.
  return concealed("screw_progressive_lead", SynthesisSite::leg, "joint_mm", std::move(legs), 2e-5, "mm_per_mm2", "joint",
                   {factor("q_mm", SignalForm::square)});
}
ConcealedEffect instrument_drift() {
  // The tracker's stand creeps in x: 25 µm per hour.
  return concealed("instrument_drift_x", SynthesisSite::measurement, "frame_x_mm", {}, 0.025, "mm_per_h", "time",
                   {factor("t_h")});
}

std::vector<DiscoveryCase> make_dev_cases() {
  std::vector<DiscoveryCase> c;
  auto add = [&c](std::string name, CaseKind kind, std::string site_form, std::function<SynthesisOptions(int)> f,
                  int seeds = 5) { c.push_back({std::move(name), kind, std::move(site_form), seeds, std::move(f)}); };

  // In-library effects with constants the tool is not told.
  add("lead_5mm", CaseKind::library_untold, "leg / sin(2πq/5 mm) (screw_phase; 10 mm assumed)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    o.concealed = {lead_5mm(drawn_legs(seed, 1, 1))};
    return o;
  });
  add("lead_periodic_6.35mm", CaseKind::library_untold, "leg / sin(2πq/6.35 mm), 2 legs (screw_phase)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    o.concealed = {concealed("lead_periodic", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 2, 2), 0.010,
                             "amplitude_mm", "screw_phase", {periodic("q_mm", 6.35)}, {{"period_mm", 6.35}}, true)};
    return o;
  });
  add("warmup_saturating_no_temp", CaseKind::library_untold, "leg / 1 − exp(−t/1200 s), no temp_C (time)",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.record_temperature = false;
        o.concealed = {concealed("thermal_growth", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 3, 1), 0.020,
                                 "growth_mm", "time", {shaped("t_s", SignalForm::saturating, 1200.0)},
                                 {{"time_constant_s", 1200.0}}, true)};
        return o;
      });
  add("warmup_lagging_temp", CaseKind::library_untold, "leg / temp_C lagged 900 s (temperature)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    o.concealed = {concealed("thermal_growth", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 4, 1), 0.005,
                             "growth_mm_per_K", "temperature", {shaped("temperature_rise_K", SignalForm::lag, 900.0)},
                             {{"time_constant_s", 900.0}}, true)};
    return o;
  });

  // Out of the library, at every site.
  add("screw_progressive_lead", CaseKind::out_of_library, "leg / q² (joint)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    o.concealed = {progressive_lead(drawn_legs(seed, 5, 1))};
    return o;
  });
  add("friction_windup", CaseKind::out_of_library, "leg / −dir·(1 − exp(−travel since reversal/20 mm)) (reversal_travel)",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("friction_windup", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 6, 1), -0.020, "mm",
                                 "reversal_travel",
                                 {factor("direction"), shaped("reversal_travel_mm", SignalForm::saturating, 20.0)},
                                 {{"windup_length_mm", 20.0}})};
        return o;
      });
  add("servo_lag", CaseKind::out_of_library, "all_legs / −1.5 ms·velocity (velocity)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    o.concealed = {concealed("servo_lag", SynthesisSite::all_legs, "joint_mm", {}, -0.0015, "s", "velocity",
                             {factor("velocity_mm_per_s")})};
    return o;
  });
  add("base_expansion", CaseKind::out_of_library, "geometry / base anchors radial, 40 µm/K (temperature)",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("base_frame_expansion", SynthesisSite::geometry, "base_radial_mm", {}, 0.040, "mm_per_K",
                                 "temperature", {factor("temperature_rise_K")})};
        return o;
      });
  add("platform_droop_with_x", CaseKind::out_of_library, "platform / z along the platform, −6e-5·x² (pose)",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        // The platform plate droops as it reaches out in x (a cantilevered tool): 54 µm at x = ±30 mm.
        o.concealed = {concealed("platform_droop_with_reach", SynthesisSite::platform, "z_mm", {}, -6e-5, "mm_per_mm2",
                                 "pose", {factor("pose_x_mm", SignalForm::square)})};
        return o;
      });
  add("instrument_drift_x", CaseKind::out_of_library, "measurement / frame x, 25 µm/h (time)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    o.concealed = {instrument_drift()};
    return o;
  });
  add("dropped_trigger", CaseKind::out_of_library, "measurement / rows shifted by one from stop 250 (order)",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("row_shift_after_dropped_trigger", SynthesisSite::measurement, "row_shift", {}, 1.0,
                                 "rows", "order", {shaped("stop_index", SignalForm::step, 250.0)},
                                 {{"from_stop", 250.0}})};
        return o;
      });
  add("timing_lag", CaseKind::out_of_library, "measurement / read 0.1 % of the last move early (velocity)",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("measurement_timing_lag", SynthesisSite::measurement, "timing_lag", {}, 0.001,
                                 "fraction_of_move", "velocity", {})};
        return o;
      });

  // DEV cases added by the estimator in round 2 (issue 12, contract 2) for the new forms: rotation
  // at the platform site with load and with pose, a geometry dimension warming up in time, an
  // instrument scale. DEV: tuned on; none repeats a SEALED recipe. Sizes raised at the merge
  // (tilt 9e-7 -> 1.2e-6 rad/N, twist 5e-6 -> 1e-5 rad/mm, base warm-up 30 -> 90 um): at the first
  // sizes the signature was 1.50, 0.98 and 0.59 x the noise, below the suite's own 1.5 x rule.
  add("platform_tilt_under_load", CaseKind::out_of_library, "platform / rx with load, 1.2e-6 rad/N (load) [DEV, round 2]",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("platform_tilt_under_load", SynthesisSite::platform, "rx_rad", {}, 1.2e-6, "rad_per_N", "load",
                                 {factor("load_N")})};
        return o;
      });
  add("platform_twist_with_reach", CaseKind::out_of_library, "platform / rz along y, 1e-5 rad/mm (pose) [DEV, round 2]",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("platform_twist_with_reach", SynthesisSite::platform, "rz_rad", {}, 1e-5, "rad_per_mm",
                                 "pose", {factor("pose_y_mm")})};
        return o;
      });
  add("single_bar_warmup", CaseKind::out_of_library, "geometry / one bar, 25 um, 1 − exp(−t/900 s) (time) [DEV, round 2]",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("single_bar_warmup", SynthesisSite::geometry, "bar_length_mm", drawn_legs(seed, 11, 1), 0.025,
                                 "mm", "time", {shaped("t_s", SignalForm::saturating, 900.0)}, {{"time_constant_s", 900.0}})};
        return o;
      });
  add("base_warmup_time", CaseKind::out_of_library, "geometry / base radius, 90 um, 1 − exp(−t/1500 s) (time) [DEV, round 2]",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("base_warmup_in_time", SynthesisSite::geometry, "base_radial_mm", {}, 0.090, "mm", "time",
                                 {shaped("t_s", SignalForm::saturating, 1500.0)}, {{"time_constant_s", 1500.0}})};
        return o;
      });
  add("instrument_scale_dev", CaseKind::out_of_library, "measurement / instrument scale 5e-4 (pose) [DEV, round 2]",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("instrument_scale_error", SynthesisSite::measurement, "frame_scale", {}, 5e-4, "mm_per_mm",
                                 "pose", {})};
        return o;
      });

  // DEV cases added in round 3 (issue 12) for the term families: one new member of a family at
  // each of four sites, none a SEALED recipe. DEV: tuned on.
  add("dead_band_growing_along_travel", CaseKind::out_of_library,
      "leg / direction × (q + 45 mm), 0 to 36 um (direction) [DEV, round 3]", [](int seed) {
        SynthesisOptions o = base_options(seed);
        SignalFactor q = factor("q_mm");
        q.centre = -45.0;
        o.concealed = {concealed("dead_band_growing_along_travel", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 301, 1),
                                 -4e-4, "mm_per_mm", "direction", {factor("direction"), q})};
        return o;
      });
  add("platform_x_play", CaseKind::out_of_library, "platform / x against the sign of the x move, 15 um (direction) [DEV, round 3]",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("platform_x_play", SynthesisSite::platform, "x_mm", {}, -0.015, "mm", "direction",
                                 {factor("pose_move_x_mm", SignalForm::sign)})};
        return o;
      });
  add("instrument_cycle_y", CaseKind::out_of_library, "measurement / frame y, 20 um sine of time, 20 min (time) [DEV, round 3]",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("instrument_cycle_y", SynthesisSite::measurement, "frame_y_mm", {}, 0.020, "mm", "time",
                                 {periodic("t_s", 1200.0)}, {{"period_s", 1200.0}})};
        return o;
      });
  add("sideways_bowed_rail", CaseKind::out_of_library, "geometry / base anchor tangential with q², one leg (joint) [DEV, round 3]",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("sideways_bowed_rail", SynthesisSite::geometry, "base_tangential_mm", drawn_legs(seed, 304, 1),
                                 9e-5, "mm_per_mm2", "joint", {factor("q_mm", SignalForm::square)})};
        return o;
      });

  // DEV cases added in round 5 (issue 12) for the pose sites: harmonics of the pose and a product
  // with the pose, none a SEALED recipe (other components, periods and factors). DEV: tuned on.
  add("tracker_cyclic_y", CaseKind::out_of_library,
      "measurement / frame y, 20 um sine of the y position, 14 mm (pose) [DEV, round 5]", [](int seed) {
        // A tracker whose line of sight is the y axis: its distance meter's cyclic error.
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("tracker_cyclic_y", SynthesisSite::measurement, "frame_y_mm", {}, 0.020, "mm", "pose",
                                 {periodic("pose_y_mm", 14.0)}, {{"period_mm", 14.0}})};
        return o;
      });
  add("platform_rz_wave_in_x", CaseKind::out_of_library,
      "platform / rz, 2.5e-4 rad sine of the x position, 20 mm (pose) [DEV, round 5]", [](int seed) {
        // A guide's waviness (or a bar's periodic form error) twists the platform as it moves in x.
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("platform_rz_wave_in_x", SynthesisSite::platform, "rz_rad", {}, 2.5e-4, "rad", "pose",
                                 {periodic("pose_x_mm", 20.0)}, {{"period_mm", 20.0}})};
        return o;
      });
  add("platform_rx_load_times_y", CaseKind::out_of_library,
      "platform / rx with load × y, 1.2e-7 rad/(N mm) (load) [DEV, round 5]", [](int seed) {
        // The payload's moment about the platform's joints grows with the reach in y.
        SynthesisOptions o = base_options(seed);
        o.concealed = {concealed("platform_rx_load_times_y", SynthesisSite::platform, "rx_rad", {}, 1.2e-7, "rad_per_N_mm",
                                 "load", {factor("load_N"), factor("pose_y_mm")})};
        return o;
      });
  // Round 5 (local bases): new members of the local families, not SEALED recipes.
  add("instrument_bump_z", CaseKind::out_of_library, "measurement / frame z, a 40 um bump in time, 12 min (time) [DEV, round 5]",
      [](int seed) {
        // The instrument sinks 40 µm in z for a while around t = 2400 s of a run of about 80 min (its
        // stand's floor loaded by a pallet set down and taken away again):
        // −0.040·exp(−((t − 2400 s)/700 s)²).
        SynthesisOptions o = base_options(seed);
        SignalFactor t = factor("t_s", SignalForm::gaussian);
        t.centre = 2400.0;
        t.scale = 700.0;
        o.concealed = {concealed("instrument_stand_floor_loaded", SynthesisSite::measurement, "frame_z_mm", {}, -0.040, "mm",
                                 "time", {t})};
        return o;
      });

  // Two and three effects at once.
  add("combo_backlash_tracker_z", CaseKind::combination,
      "backlash (leg) + frame z sine of the z position, 30 mm (measurement) [DEV, round 5]", [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.effects = {{"backlash", drawn_legs(seed, 501, 1), 0.020}};
        o.concealed = {concealed("tracker_cyclic_z", SynthesisSite::measurement, "frame_z_mm", {}, 0.020, "mm", "pose",
                                 {periodic("pose_z_mm", 30.0)}, {{"period_mm", 30.0}})};
        return o;
      });
  add("combo_backlash_lead_5mm", CaseKind::combination, "backlash (leg) + lead_periodic 5 mm (leg)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    const std::vector<int> legs = drawn_legs(seed, 7, 2);
    o.effects = {{"backlash", {legs[0]}, 0.020}};
    o.concealed = {lead_5mm({legs[1]})};
    return o;
  });
  add("combo_lead_scale_drift", CaseKind::combination, "lead_scale (leg) + instrument drift x (measurement)",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        o.effects = {{"lead_scale", drawn_legs(seed, 8, 1), 5e-4}};
        o.concealed = {instrument_drift()};
        return o;
      });
  add("combo_three", CaseKind::combination, "compliance + thermal_growth (legs) + q² lead (leg)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    const std::vector<int> legs = drawn_legs(seed, 9, 3);
    o.effects = {{"compliance", {legs[0]}, 4e-4}, {"thermal_growth", {legs[1]}, 0.004}};
    o.concealed = {progressive_lead({legs[2]})};
    return o;
  });

  add("clean", CaseKind::clean, "nothing hidden", [](int seed) { return base_options(seed); }, 20);
  return c;
}

}  // namespace

const std::vector<DiscoveryCase>& dev_cases() {
  static const std::vector<DiscoveryCase> cases = make_dev_cases();
  return cases;
}

}  // namespace hexaglide::discovery
