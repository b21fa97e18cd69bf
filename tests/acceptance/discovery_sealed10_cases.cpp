#include "acceptance/discovery_sealed10_cases.hpp"

namespace hexaglide::discovery {
namespace {

// The recording conditions of a case: its own seeds (1001–1005; SEALED9's clean case used 911–920),
// number of stops and noise. The rotation noise stays the 6-DoF probe's 5e-5 rad.
SynthesisOptions recording(int seed, int stops, double noise_mm) {
  SynthesisOptions o = base_options(1000 + seed);
  o.stops = stops;
  o.position_noise_mm = noise_mm;
  return o;
}

// One leg's nut is a double nut preloaded against itself; a leg carries a share of the payload, and
// from about 170 N of payload on (some 2.8 times the nut's preload at that leg) the half that the load
// unloads lifts off its balls, the nut's lost motion opens and the leg lags behind its last direction
// of travel by half of the 18 µm it opens to: δq = −9 µm·direction where load ≥ 170 N.
ConcealedEffect nut_preload_lifts_off(std::vector<int> legs) {
  return concealed("double_nut_preload_lifts_off_under_payload", SynthesisSite::leg, "joint_mm", std::move(legs),
                   -0.009, "mm", "load", {factor("direction"), shaped("load_N", SignalForm::step, 170.0)},
                   {{"lift_off_load_N", 170.0}});
}

// The six drives' acceleration feed-forward was tuned on the empty platform; with a payload each nut
// arrives late, the position loop's integral action overshoots by a part that grows with the momentum
// of the payload it brakes (load × speed), and the drives' ±15 µm in-position window lets it stand:
// δq = 2.6e-6 mm per (N·mm/s)·v·load on every leg, 13 µm at 250 N and 20 mm/s (v: the leg's own
// speed in the last move).
ConcealedEffect drives_overshoot_with_payload_momentum() {
  return concealed("drives_overshoot_with_the_payload_momentum", SynthesisSite::all_legs, "joint_mm", {}, 2.6e-6,
                   "mm_per_N_mm_per_s", "velocity", {factor("velocity_mm_per_s"), factor("load_N")},
                   {{"in_position_window_mm", 0.015}});
}

// One bar's length adjuster (a fine thread of 1 mm pitch) was left with its locknut finger-tight;
// the jerk of a hard stop at stop 430 turns it by some 6° and the bar is 16 µm longer from then on:
// δL = 16 µm where stop ≥ 430.
ConcealedEffect bar_adjuster_turned_by_a_jerk(std::vector<int> legs) {
  return concealed("bar_length_adjuster_turned_by_a_jerk", SynthesisSite::geometry, "bar_length_mm", std::move(legs),
                   0.016, "mm", "order", {shaped("stop_index", SignalForm::step, 430.0)},
                   {{"from_stop", 430.0}, {"adjuster_pitch_mm", 1.0}});
}

// The PC picks the tracker's reading by its own clock, which is never synchronised with the
// tracker's; the two drift apart by 18 ppm (65 ms an hour) and the reading picked moves ever earlier
// into the end of the last move: a timing lag of 4.5e-4 of the last move per hour of the run.
ConcealedEffect reading_picked_earlier_as_clocks_drift() {
  return concealed("tracker_and_pc_clocks_drift_apart", SynthesisSite::measurement, "timing_lag", {}, 4.5e-4,
                   "fraction_of_move_per_h", "time", {factor("t_h")}, {{"clock_drift_ppm", 18.0}});
}

// The probe's reflector sits at the end of an aluminium extension bar reaching 350 mm along the
// platform's y; the bar follows the hall's air with a lag of 20 min and carries the reflector out by
// 23e-6 /K × 350 mm = 8.05 µm per K of its own rise: δy = 8.05 µm/K·(temperature lagged 1200 s).
ConcealedEffect probe_extension_bar_grows() {
  return concealed("probe_extension_bar_grows_with_the_hall", SynthesisSite::platform, "y_mm", {}, 0.00805,
                   "mm_per_K", "temperature", {shaped("temperature_rise_K", SignalForm::lag, 1200.0)},
                   {{"bar_length_mm", 350.0}, {"time_constant_s", 1200.0}});
}

// The tracker's internal cooling fan is switched by its thermostat once the hall is 2.2 K above
// 20 °C; the head, its aluminium frame some 300 mm across, cools by about 2 K and the beam's exit
// point and direction shift, the readings moving back along x by 25 µm (the thermostat switches back
// and forth while the hall hovers about its set point): δx = −25 µm where ΔT ≥ 2.2 K.
ConcealedEffect tracker_fan_switches_on() {
  return concealed("tracker_cooling_fan_thermostat", SynthesisSite::measurement, "frame_x_mm", {}, -0.025, "mm",
                   "temperature", {shaped("temperature_rise_K", SignalForm::step, 2.2)},
                   {{"switch_rise_K", 2.2}});
}

std::vector<DiscoveryCase> make_sealed10_cases() {
  std::vector<DiscoveryCase> c;
  auto add = [&c](std::string name, CaseKind kind, std::string site_form, std::function<SynthesisOptions(int)> f,
                  int seeds = 5) { c.push_back({std::move(name), kind, std::move(site_form), seeds, std::move(f)}); };

  // Out of the library: one at the leg, one on all legs, one at the geometry, three at the platform,
  // two at the measurement.
  add("sealed10_leg_preload_lift_off", CaseKind::out_of_library, "leg / direction where the load passes a value (load)",
      [](int seed) {
        // 650 random stops, 4 µm, no temperature sensor.
        SynthesisOptions o = recording(seed, 650, 0.004);
        o.record_temperature = false;
        o.concealed = {nut_preload_lifts_off(drawn_legs(seed, 1001, 1))};
        return o;
      });
  add("sealed10_all_legs_payload_momentum", CaseKind::out_of_library, "all_legs / speed × load (velocity)",
      [](int seed) {
        // A grid of stops, 900 stops, 5 µm, no temperature sensor.
        SynthesisOptions o = recording(seed, 900, 0.005);
        o.pattern = TrajectoryPattern::grid;
        o.record_temperature = false;
        o.concealed = {drives_overshoot_with_payload_momentum()};
        return o;
      });
  add("sealed10_geometry_bar_adjuster_turned", CaseKind::out_of_library,
      "geometry / one bar length, step at one stop (order)", [](int seed) {
        // 700 random stops, 4 µm, no payload.
        SynthesisOptions o = recording(seed, 700, 0.004);
        o.record_load = false;
        o.concealed = {bar_adjuster_turned_by_a_jerk(drawn_legs(seed, 1002, 1))};
        return o;
      });
  add("sealed10_platform_probe_extension", CaseKind::out_of_library,
      "platform / y with lagged temperature (temperature)", [](int seed) {
        // 750 random stops, 3 µm, no payload.
        SynthesisOptions o = recording(seed, 750, 0.003);
        o.record_load = false;
        o.concealed = {probe_extension_bar_grows()};
        return o;
      });
  add("sealed10_platform_sunlit_plate", CaseKind::out_of_library, "platform / rx, a bump in time (time)",
      [](int seed) {
        // 550 random stops, 8 µm (the probe's angles are what see it), no temperature sensor.
        SynthesisOptions o = recording(seed, 550, 0.008);
        o.record_temperature = false;
        // Sun from a skylight crosses the tool plate for about an hour of the run; its top warms some
        // 1.4 K above its underside, the 12 mm aluminium plate bows (23e-6 /K × 1.4 K / 12 mm over the
        // 150 mm to the adapter) and the probe's adapter on it tilts about x by up to 4e-4 rad:
        // rx = 4e-4 rad·exp(−((t − 2700 s)/1200 s)²).
        SignalFactor sun = shaped("t_s", SignalForm::gaussian, 1200.0);
        sun.centre = 2700.0;
        o.concealed = {concealed("sunlit_tool_plate_bows", SynthesisSite::platform, "rx_rad", {}, 4e-4, "rad", "time",
                                 {sun}, {{"peak_at_s", 2700.0}, {"half_width_s", 1200.0}})};
        return o;
      });
  add("sealed10_platform_spindle_chiller", CaseKind::out_of_library, "platform / x, sine of time (time)",
      [](int seed) {
        // 850 random stops, 3 µm, no payload.
        SynthesisOptions o = recording(seed, 850, 0.003);
        o.record_load = false;
        // A tool spindle on the platform is cooled by a chiller that cycles on and off every 18 min or
        // so; the spindle's housing (an aluminium block 280 mm long along the platform's x, the probe's
        // reflector at its nose) swings by about ±2.5 K with it and carries the reflector along x by
        // 23e-6 /K × 280 mm × 2.5 K ≈ 16 µm: δx = 16 µm·sin(2πt/1100 s + φ).
        o.concealed = {concealed("spindle_housing_breathes_with_its_chiller", SynthesisSite::platform, "x_mm", {},
                                 0.016, "mm", "time", {periodic("t_s", 1100.0)}, {{"period_s", 1100.0}})};
        return o;
      });
  add("sealed10_measurement_clock_drift", CaseKind::out_of_library,
      "measurement / read early by a part of the last move, linear in time (time)", [](int seed) {
        // 800 random stops, 5.5 µm, no temperature sensor.
        SynthesisOptions o = recording(seed, 800, 0.0055);
        o.record_temperature = false;
        o.concealed = {reading_picked_earlier_as_clocks_drift()};
        return o;
      });
  add("sealed10_measurement_tracker_fan", CaseKind::out_of_library,
      "measurement / frame x, step of the temperature (temperature)", [](int seed) {
        // A grid of stops, 950 stops, 3 µm, no rotation columns.
        SynthesisOptions o = recording(seed, 950, 0.003);
        o.pattern = TrajectoryPattern::grid;
        o.record_rotation = false;
        o.concealed = {tracker_fan_switches_on()};
        return o;
      });

  // In the library, with constants the tool is not told (other values than any earlier set's).
  add("sealed10_library_screw", CaseKind::library_untold, "leg / sin(2πq/50 mm) (screw_phase; 10 mm assumed)",
      [](int seed) {
        // 400 random stops, 4 µm, no payload.
        SynthesisOptions o = recording(seed, 400, 0.004);
        o.record_load = false;
        // A high-helix screw of 50 mm lead with a once-per-turn lead error of 9 µm.
        o.concealed = {concealed("lead_periodic", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 1009, 1), 0.009,
                                 "amplitude_mm", "screw_phase", {periodic("q_mm", 50.0)}, {{"period_mm", 50.0}}, true)};
        return o;
      });
  add("sealed10_library_thermal", CaseKind::library_untold, "leg / 1 − exp(−t/5400 s), no temp_C (time)",
      [](int seed) {
        // 1000 random stops, 6 µm, no temperature sensor, no rotation columns.
        SynthesisOptions o = recording(seed, 1000, 0.006);
        o.record_temperature = false;
        o.record_rotation = false;
        // A screw in a massive motor-end housing warming for 1.5 h towards 26 µm.
        o.concealed = {concealed("thermal_growth", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 1010, 1), 0.026,
                                 "growth_mm", "time", {shaped("t_s", SignalForm::saturating, 5400.0)},
                                 {{"time_constant_s", 5400.0}}, true)};
        return o;
      });

  // Two at once: a library lead error once per turn of the 10 mm screw on one leg and the drives
  // overshooting with the payload's momentum (all legs).
  add("sealed10_combination_two_lead_momentum", CaseKind::combination,
      "lead_periodic (leg) + speed × load (all_legs)", [](int seed) {
        SynthesisOptions o = recording(seed, 700, 0.0035);
        o.effects = {{"lead_periodic", drawn_legs(seed, 1011, 1), 0.009}};  // 9 µm once per turn
        o.concealed = {drives_overshoot_with_payload_momentum()};
        return o;
      });
  // Two at once, both out of the library: the double nut's preload lifting off (leg) and the
  // tracker's fan thermostat (measurement).
  add("sealed10_combination_two_lift_off_fan", CaseKind::combination,
      "direction where the load passes a value (leg) + frame x, step of the temperature (measurement)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 850, 0.0035);
        o.concealed = {nut_preload_lifts_off(drawn_legs(seed, 1012, 1)), tracker_fan_switches_on()};
        return o;
      });
  // Three at once, at three sites, one from the library and two out of it: a library backlash (leg),
  // the bar's adjuster turned by a jerk (geometry, another leg) and the clocks drifting apart
  // (measurement).
  add("sealed10_combination_three_backlash_adjuster_clock", CaseKind::combination,
      "backlash (leg) + one bar length, step at one stop (geometry) + read early by a part of the last move, "
      "linear in time (measurement)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 950, 0.004);
        const std::vector<int> legs = drawn_legs(seed, 1013, 2);
        o.effects = {{"backlash", {legs[0]}, 0.014}};  // a 14 µm dead band
        o.concealed = {bar_adjuster_turned_by_a_jerk({legs[1]}), reading_picked_earlier_as_clocks_drift()};
        return o;
      });
  // Three at once, at three sites, all out of the library: the preload lifting off (leg), the probe's
  // extension bar (platform) and the tracker's fan thermostat (measurement).
  add("sealed10_combination_three_lift_off_extension_fan", CaseKind::combination,
      "direction where the load passes a value (leg) + y with lagged temperature (platform) + frame x, step of "
      "the temperature (measurement)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 1000, 0.0035);
        o.concealed = {nut_preload_lifts_off(drawn_legs(seed, 1014, 1)), probe_extension_bar_grows(),
                       tracker_fan_switches_on()};
        return o;
      });

  // Clean: nothing hidden, 10 seeds of their own (1011–1020), stops and noise in another order than
  // SEALED3's to SEALED9's, the sweep and the grid on other seeds, three without rotation columns,
  // and two with a narrower reach in x and y, a taller one in z and a larger rotation range
  // (±18 mm, ±48 mm, ±4°).
  add("sealed10_clean", CaseKind::clean, "nothing hidden (300–1000 stops, 3–8 µm)", [](int seed) {
    const int k = seed - 1;  // 0..9
    SynthesisOptions o = recording(10 + seed, 300 + (((k * 9 + 2) % 10) * 700) / 9,
                                   0.003 + 0.005 * ((k * 7 + 5) % 10) / 9.0);
    o.record_load = k % 4 != 1;
    o.record_temperature = k % 3 != 1;
    o.record_rotation = k != 0 && k != 5 && k != 8;
    if (k == 6 || k == 9) o.pattern = TrajectoryPattern::back_and_forth;
    if (k == 3 || k == 8) o.pattern = TrajectoryPattern::grid;
    if (k == 2 || k == 4) {
      o.half_range_xy_mm = 18.0;
      o.half_range_z_mm = 48.0;
      o.half_range_rotation_rad = 0.0698131700798;  // 4°
    }
    return o;
  }, 10);
  return c;
}

}  // namespace

const std::vector<DiscoveryCase>& sealed10_cases() {
  static const std::vector<DiscoveryCase> cases = make_sealed10_cases();
  return cases;
}

}  // namespace hexaglide::discovery
