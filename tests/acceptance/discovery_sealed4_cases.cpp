#include "acceptance/discovery_sealed4_cases.hpp"

namespace hexaglide::discovery {
namespace {

// The recording conditions of a case: its own seeds (411–415; SEALED3's clean case used 401–410),
// number of stops and noise. The rotation noise stays the 6-DoF probe's 5e-5 rad.
SynthesisOptions recording(int seed, int stops, double noise_mm) {
  SynthesisOptions o = base_options(410 + seed);
  o.stops = stops;
  o.position_noise_mm = noise_mm;
  return o;
}

SignalFactor centred(SignalFactor f, double centre) {
  f.centre = centre;
  return f;
}

// One screw was ground in two set-ups and the second did not take up the first's lead exactly: its
// cumulative lead deviation has a smooth step of 2 × 12 µm over about ±6 mm about q = +12 mm:
// δq = A·tanh((q − 12 mm)/6 mm), A = 12 µm.
ConcealedEffect regrind_step(std::vector<int> legs) {
  return concealed("screw_regrind_lead_step", SynthesisSite::leg, "joint_mm", std::move(legs), 0.012, "mm", "joint",
                   {centred(shaped("q_mm", SignalForm::tanh, 6.0), 12.0)}, {{"centre_mm", 12.0}, {"width_mm", 6.0}});
}

// The aluminium bars (23e-6 /K × 236.5 mm = 5.4 µm/K) sit in the warm air above the six motors and
// warm 1.25 × as much as the frame where temp_C is measured, with a 15 min lag (thin tubes): all six
// grow together by 6.8 µm per K of the frame's lagged rise.
ConcealedEffect bar_thermal(double time_constant_s) {
  return concealed("aluminium_bars_thermal_lag", SynthesisSite::geometry, "bar_length_mm", {}, 0.0068, "mm_per_K",
                   "temperature", {shaped("temperature_rise_K", SignalForm::lag, time_constant_s)},
                   {{"time_constant_s", time_constant_s}});
}

// The platform plate (10 mm aluminium, about 190 mm between its joints) bends under a payload placed
// at its centre, where the reflector sits: the platform frame sinks along its own z by c·load,
// c = 1.2e-4 mm/N (30 µm at 250 N; F·L³/(48·E·I) with I = 200 mm × (10 mm)³/12).
ConcealedEffect plate_bending() {
  return concealed("platform_plate_bending_under_load", SynthesisSite::platform, "z_mm", {}, -1.2e-4, "mm_per_N", "load",
                   {factor("load_N")});
}

// The tracker's absolute distance meter has a cyclic non-linearity along its line of sight, here
// the x axis: ±12 µm with a 25 mm period of the distance (the platform's x from home), phase drawn.
ConcealedEffect adm_cyclic() {
  return concealed("tracker_adm_cyclic_error", SynthesisSite::measurement, "frame_x_mm", {}, 0.012, "mm", "pose",
                   {periodic("pose_x_mm", 25.0)}, {{"period_mm", 25.0}});
}

std::vector<DiscoveryCase> make_sealed4_cases() {
  std::vector<DiscoveryCase> c;
  auto add = [&c](std::string name, CaseKind kind, std::string site_form, std::function<SynthesisOptions(int)> f,
                  int seeds = 5) { c.push_back({std::move(name), kind, std::move(site_form), seeds, std::move(f)}); };

  // Out of the library: three at the leg, one on all legs, one at the geometry, one at the platform,
  // two at the measurement.
  add("sealed4_leg_regrind", CaseKind::out_of_library, "leg / tanh((q − 12 mm)/6 mm) (joint)", [](int seed) {
    // Sweeps out and back, 550 stops, 3.5 µm, no payload.
    SynthesisOptions o = recording(seed, 550, 0.0035);
    o.pattern = TrajectoryPattern::back_and_forth;
    o.record_load = false;
    o.concealed = {regrind_step(drawn_legs(seed, 401, 1))};
    return o;
  });
  add("sealed4_leg_screw_heating", CaseKind::out_of_library,
      "leg / (q + 130 mm) × (1 − exp(−travel/8 m)) (joint)", [](int seed) {
        // 800 stops, 4 µm, a three-axis tracker (no rotation columns).
        SynthesisOptions o = recording(seed, 800, 0.004);
        o.record_rotation = false;
        // One drive with a strongly preloaded nut: its friction heats the screw as it runs, by about
        // 8 K once it has travelled some 8 m, and the screw expands from its fixed bearing 130 mm
        // below the middle of the travel: δq = α·ΔT·(q + 130 mm)·(1 − exp(−travel/8 m)),
        // α·ΔT = 11.5e-6 /K × 8 K = 9.2e-5 (16 µm at q = +45 mm, 8 µm at −45 mm). The frame's
        // temperature sensor does not see it.
        SignalFactor q = factor("q_mm");
        q.centre = -130.0;
        o.concealed = {concealed("screw_frictional_heating_with_travel", SynthesisSite::leg, "joint_mm",
                                 drawn_legs(seed, 402, 1), 9.2e-5, "mm_per_mm", "joint",
                                 {q, shaped("accumulated_travel_mm", SignalForm::saturating, 8000.0)},
                                 {{"bearing_offset_mm", 130.0}, {"travel_constant_mm", 8000.0}})};
        return o;
      });
  add("sealed4_leg_preload_loss", CaseKind::out_of_library, "leg / direction × (1 − exp(−travel/6 m)) (direction)",
      [](int seed) {
        // A grid of stops, 1000 stops, 4 µm, no temperature sensor.
        SynthesisOptions o = recording(seed, 1000, 0.004);
        o.pattern = TrajectoryPattern::grid;
        o.record_temperature = false;
        // A ball nut preloaded by oversized balls: its thin body, warmed by its own friction, expands
        // faster than the screw, the preload falls and a dead band opens as the drive runs:
        // −(b/2)·direction·(1 − exp(−travel/6 m)), b = 2 × 14 µm.
        o.concealed = {concealed("nut_preload_loss_with_travel", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 403, 1),
                                 -0.014, "mm", "direction",
                                 {factor("direction"), shaped("accumulated_travel_mm", SignalForm::saturating, 6000.0)},
                                 {{"travel_constant_mm", 6000.0}})};
        return o;
      });
  add("sealed4_all_legs_settle", CaseKind::out_of_library, "all_legs / −c·move into the stop (velocity)", [](int seed) {
    // 900 stops, 4.5 µm, no payload, no temperature sensor.
    SynthesisOptions o = recording(seed, 900, 0.0045);
    o.record_load = false;
    o.record_temperature = false;
    // The six drives report "in position" while their following error still decays: the recording is
    // triggered with each joint short of its target by 0.03 % of the move into the stop (12 µm
    // after a 40 mm move).
    o.concealed = {concealed("in_position_window_settle", SynthesisSite::all_legs, "joint_mm", {}, -3e-4,
                             "fraction_of_move", "velocity", {factor("move_mm")})};
    return o;
  });
  add("sealed4_geometry", CaseKind::out_of_library, "geometry / all bars, lagged temperature (temperature)",
      [](int seed) {
        // 1000 random stops (about 3 h), 3 µm, with temp_C.
        SynthesisOptions o = recording(seed, 1000, 0.003);
        o.concealed = {bar_thermal(900.0)};
        return o;
      });
  add("sealed4_platform", CaseKind::out_of_library, "platform / z with load (load)", [](int seed) {
    // 400 stops, 3 µm, no rotation columns, no temperature sensor.
    SynthesisOptions o = recording(seed, 400, 0.003);
    o.record_rotation = false;
    o.record_temperature = false;
    o.concealed = {plate_bending()};
    return o;
  });
  add("sealed4_measurement_crane", CaseKind::out_of_library, "measurement / frame y, a bump in time (time)",
      [](int seed) {
        // 850 stops (about 2.5 h), 4 µm.
        SynthesisOptions o = recording(seed, 850, 0.004);
        // The hall's overhead crane sets a 5 t casting down on the floor slab beside the tracker for
        // about half an hour, 50 min into the run: the slab tilts by some 20 µrad and the tracker's
        // head, 1.6 m above it, leans 32 µm along y: 0.032·exp(−((t − 3000 s)/900 s)²).
        SignalFactor bump = centred(factor("t_s", SignalForm::gaussian), 3000.0);
        bump.scale = 900.0;
        o.concealed = {concealed("crane_load_floor_tilt", SynthesisSite::measurement, "frame_y_mm", {}, 0.032, "mm",
                                 "time", {bump}, {{"centre_s", 3000.0}, {"half_width_s", 900.0}})};
        return o;
      });
  add("sealed4_measurement_adm", CaseKind::out_of_library, "measurement / frame x, sine of the x position (pose)",
      [](int seed) {
        // 600 stops, 3 µm, no payload.
        SynthesisOptions o = recording(seed, 600, 0.003);
        o.record_load = false;
        o.concealed = {adm_cyclic()};
        return o;
      });

  // In the library, with constants the tool is not told (other values than any earlier set's).
  add("sealed4_library_screw", CaseKind::library_untold, "leg / sin(2πq/16 mm) (screw_phase; 10 mm assumed)",
      [](int seed) {
        // 750 stops, 5.5 µm, sweeps out and back.
        SynthesisOptions o = recording(seed, 750, 0.0055);
        o.pattern = TrajectoryPattern::back_and_forth;
        // A 25 × 16 ball screw (16 mm lead) with a once-per-turn lead error of 9 µm.
        o.concealed = {concealed("lead_periodic", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 409, 1), 0.009,
                                 "amplitude_mm", "screw_phase", {periodic("q_mm", 16.0)}, {{"period_mm", 16.0}}, true)};
        return o;
      });
  add("sealed4_library_thermal", CaseKind::library_untold, "leg / temp_C lagged 2400 s (temperature)", [](int seed) {
    // 500 stops, 4 µm, no rotation columns.
    SynthesisOptions o = recording(seed, 500, 0.004);
    o.record_rotation = false;
    // A screw in a heavy nut housing follows the frame's temperature sensor 40 min late: 7 µm per K of
    // the lagged rise.
    o.concealed = {concealed("thermal_growth", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 410, 1), 0.007,
                             "growth_mm_per_K", "temperature", {shaped("temperature_rise_K", SignalForm::lag, 2400.0)},
                             {{"time_constant_s", 2400.0}}, true)};
    return o;
  });

  // Two at once: a library backlash on one leg and the plate bending under the payload (platform).
  add("sealed4_combination_two", CaseKind::combination, "backlash (leg) + z with load (platform)", [](int seed) {
    SynthesisOptions o = recording(seed, 450, 0.0035);
    o.effects = {{"backlash", drawn_legs(seed, 411, 1), 0.016}};
    o.concealed = {plate_bending()};
    return o;
  });
  // Three at once, at three sites: a library compliance (leg), the bars' thermal lag (geometry) and
  // the tracker's cyclic distance error (measurement).
  add("sealed4_combination_three", CaseKind::combination,
      "compliance (leg) + bars with lagged temperature (geometry) + frame x sine of x (measurement)", [](int seed) {
        SynthesisOptions o = recording(seed, 950, 0.003);
        o.effects = {{"compliance", drawn_legs(seed, 412, 1), 2.5e-4}};  // a drive of 4 N/µm
        // The periodic effect first: the synthesizer draws a concealed effect's phase by its index, so
        // --check-synthesis, which removes one effect at a time, must not renumber it.
        o.concealed = {adm_cyclic(), bar_thermal(900.0)};
        return o;
      });

  // Clean: nothing hidden, 10 seeds of their own (421–430), from 1000 stops down to 300, 3–8 µm in
  // another order than SEALED3's, the sweep and the grid on other seeds, two without rotation
  // columns, and two smaller working volumes (±20 mm, ±2°).
  add("sealed4_clean", CaseKind::clean, "nothing hidden (300–1000 stops, 3–8 µm)", [](int seed) {
    const int k = seed - 1;  // 0..9
    SynthesisOptions o = recording(10 + seed, 1000 - (k * 700) / 9, 0.003 + 0.005 * ((k * 3 + 5) % 10) / 9.0);
    o.record_load = k % 4 != 0;
    o.record_temperature = k % 3 != 2;
    o.record_rotation = k != 3 && k != 8;
    if (k == 1 || k == 7) o.pattern = TrajectoryPattern::grid;
    if (k == 5) o.pattern = TrajectoryPattern::back_and_forth;
    if (k == 2 || k == 6) {
      o.half_range_xy_mm = 20.0;
      o.half_range_z_mm = 30.0;
      o.half_range_rotation_rad = 0.0349065850399;  // 2°
    }
    return o;
  }, 10);
  return c;
}

}  // namespace

const std::vector<DiscoveryCase>& sealed4_cases() {
  static const std::vector<DiscoveryCase> cases = make_sealed4_cases();
  return cases;
}

}  // namespace hexaglide::discovery
