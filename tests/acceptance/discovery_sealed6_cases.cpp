#include "acceptance/discovery_sealed6_cases.hpp"

namespace hexaglide::discovery {
namespace {

// The recording conditions of a case: its own seeds (601–605; SEALED5's clean case used 511–520),
// number of stops and noise. The rotation noise stays the 6-DoF probe's 5e-5 rad.
SynthesisOptions recording(int seed, int stops, double noise_mm) {
  SynthesisOptions o = base_options(600 + seed);
  o.stops = stops;
  o.position_noise_mm = noise_mm;
  return o;
}

// One of the platform's ball joints has a polymer-lined socket whose liner has crept thin: under the
// bar's share of the payload the ball sinks into its socket along z, 0.08 µm per N of payload
// (20 µm at 250 N; the liner's 4 N/µm under the bar's ~80 N).
ConcealedEffect worn_liner(std::vector<int> legs) {
  return concealed("worn_ball_joint_liner_under_payload", SynthesisSite::geometry, "platform_joint_z_mm", std::move(legs),
                   -8e-5, "mm_per_N", "load", {factor("load_N")});
}

// The tool plate on the platform is clamped by four screws that were left at a quarter of their
// torque; part-way through the run a fast rotation made it slip about the platform's z axis by
// 0.3 mrad (0.017°, 15 µm at the plate's 50 mm bolt circle) and it stayed there: a step of the
// platform's rz at one stop.
ConcealedEffect plate_slip(double at_stop) {
  return concealed("tool_plate_slip_about_z", SynthesisSite::platform, "rz_rad", {}, 3e-4, "rad", "order",
                   {shaped("stop_index", SignalForm::step, at_stop)}, {{"slip_at_stop", at_stop}});
}

// The stops are triggered a fixed dwell after the drives report "in position". As the machine warms,
// the grease in the nuts and guides thins, the friction that damped the platform's last creep into
// the stop falls, and the platform rings down more slowly: at the trigger it is still short of the
// stop by a part of its last move that grows with the temperature rise, 2.5e-4 per K (0.1 % after
// the 4 K warm-up, 20 µm after a 20 mm move).
ConcealedEffect warm_grease_settle() {
  return concealed("settling_slower_as_grease_warms", SynthesisSite::measurement, "timing_lag", {}, 2.5e-4,
                   "fraction_of_move_per_K", "temperature", {factor("temperature_rise_K")});
}

std::vector<DiscoveryCase> make_sealed6_cases() {
  std::vector<DiscoveryCase> c;
  auto add = [&c](std::string name, CaseKind kind, std::string site_form, std::function<SynthesisOptions(int)> f,
                  int seeds = 5) { c.push_back({std::move(name), kind, std::move(site_form), seeds, std::move(f)}); };

  // Out of the library: two at the leg, one on all legs, one at the geometry, two at the platform,
  // two at the measurement.
  add("sealed6_leg_overshoot", CaseKind::out_of_library, "leg / tanh(v / 8 mm/s) (velocity)", [](int seed) {
    // 800 random stops, 4 µm, no temperature sensor.
    SynthesisOptions o = recording(seed, 800, 0.004);
    o.record_temperature = false;
    // One drive's velocity feed-forward is set too high: each move overshoots its target by an amount
    // that grows with the leg's speed and levels off where the current limit caps the drive's push,
    // and the position loop's integrator holds it there, inside the ±15 µm in-position window, when
    // the stop is triggered: δq = A·tanh(v / 8 mm/s), A = 12 µm (the legs move at up to 20 mm/s).
    o.concealed = {concealed("feed_forward_overshoot_with_speed", SynthesisSite::leg, "joint_mm",
                             drawn_legs(seed, 601, 1), 0.012, "mm", "velocity",
                             {shaped("velocity_mm_per_s", SignalForm::tanh, 8.0)}, {{"speed_scale_mm_per_s", 8.0}})};
    return o;
  });
  add("sealed6_leg_vent_cycle", CaseKind::out_of_library, "leg / sine of time, 50 min (time)", [](int seed) {
    // Sweeps out and back, 900 stops (about 2.5 h), 3 µm, a three-axis tracker.
    SynthesisOptions o = recording(seed, 900, 0.003);
    o.pattern = TrajectoryPattern::back_and_forth;
    o.record_rotation = false;
    // One leg's motor flange and fixed-bearing block stand in the draught of the hall's heating vent,
    // whose thermostat cycles every 50 min: the 250 mm of steel between the frame's datum and the
    // screw's fixed bearing swings by ±3.5 K about the frame's temperature and moves that screw, nut
    // and joint by ±11.5e-6 /K × 250 mm × 3.5 K = ±10 µm: δq = 10 µm·sin(2πt/3000 s + φ).
    o.concealed = {concealed("heating_vent_cycle_at_one_motor", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 602, 1),
                             0.010, "mm", "time", {periodic("t_s", 3000.0)}, {{"period_s", 3000.0}})};
    return o;
  });
  add("sealed6_all_legs_screw_warmup", CaseKind::out_of_library,
      "all_legs / (q − 250 mm) × (1 − exp(−t/30 min)) (joint)", [](int seed) {
        // A grid of stops, 700 stops, 3 µm, no payload.
        SynthesisOptions o = recording(seed, 700, 0.003);
        o.pattern = TrajectoryPattern::grid;
        o.record_load = false;
        // All six screws run in strongly preloaded nuts that warm them by friction at the same pace,
        // by 12 K with a 30 min time constant; each grows from its fixed bearing at the motor, 250 mm
        // above the middle of the travel, so a nut lower down moves further:
        // δq = α·ΔT·(q − 250 mm)·(1 − exp(−t/1800 s)), α·ΔT = 11.5e-6 /K × 12 K = 1.38e-4
        // (−41 µm at the bottom of the travel, −28 µm at the top, once warm). The frame's sensor
        // does not see the screws' heat.
        SignalFactor q = factor("q_mm");
        q.centre = 250.0;
        o.concealed = {concealed("screws_warm_from_motor_end_bearings", SynthesisSite::all_legs, "joint_mm", {}, 1.38e-4,
                                 "mm_per_mm", "joint", {q, shaped("t_s", SignalForm::saturating, 1800.0)},
                                 {{"bearing_offset_mm", 250.0}, {"time_constant_s", 1800.0}})};
        return o;
      });
  add("sealed6_geometry_liner", CaseKind::out_of_library, "geometry / one platform joint along z with load (load)",
      [](int seed) {
        // 550 random stops, 5 µm.
        SynthesisOptions o = recording(seed, 550, 0.005);
        o.concealed = {worn_liner(drawn_legs(seed, 604, 1))};
        return o;
      });
  add("sealed6_platform_bracket", CaseKind::out_of_library, "platform / x with load (load)", [](int seed) {
    // Sweeps out and back, 400 stops, 3 µm, no temperature sensor.
    SynthesisOptions o = recording(seed, 400, 0.003);
    o.pattern = TrajectoryPattern::back_and_forth;
    o.record_temperature = false;
    // The payload hangs on a bracket bolted to the platform's side; its weight bends the tool plate,
    // whose reflector nest stands on a 120 mm post above it: the nest leans along the platform's x by
    // 0.1 µm per N of payload (25 µm at 250 N).
    o.concealed = {concealed("payload_bracket_bends_tool_plate", SynthesisSite::platform, "x_mm", {}, 1e-4, "mm_per_N",
                             "load", {factor("load_N")})};
    return o;
  });
  add("sealed6_platform_plate_slip", CaseKind::out_of_library, "platform / rz, step at one stop (order)", [](int seed) {
    // 600 random stops, 3.5 µm, no temperature sensor.
    SynthesisOptions o = recording(seed, 600, 0.0035);
    o.record_temperature = false;
    o.concealed = {plate_slip(340.0)};
    return o;
  });
  add("sealed6_measurement_grease_settle", CaseKind::out_of_library,
      "measurement / read early by a part of the last move, with temperature (temperature)", [](int seed) {
        // 750 random stops (about 2 h), 4.5 µm, no payload.
        SynthesisOptions o = recording(seed, 750, 0.0045);
        o.record_load = false;
        o.concealed = {warm_grease_settle()};
        return o;
      });
  add("sealed6_measurement_dwell_change", CaseKind::out_of_library,
      "measurement / read early by a part of the last move from one stop on (order)", [](int seed) {
        // A grid of stops, 950 stops, 5.5 µm, no rotation columns.
        SynthesisOptions o = recording(seed, 950, 0.0055);
        o.pattern = TrajectoryPattern::grid;
        o.record_rotation = false;
        // At stop 380 the operator shortened the trigger's dwell after "in position" from 3 s to 1 s
        // to save time; from then on every reading catches the platform still short of its stop by
        // 0.12 % of its last move (24 µm after a 20 mm move).
        o.concealed = {concealed("trigger_dwell_shortened", SynthesisSite::measurement, "timing_lag", {}, 1.2e-3,
                                 "fraction_of_move", "order", {shaped("stop_index", SignalForm::step, 380.0)},
                                 {{"changed_at_stop", 380.0}})};
        return o;
      });

  // In the library, with constants the tool is not told (other values than any earlier set's).
  add("sealed6_library_screw", CaseKind::library_untold, "leg / sin(2πq/32 mm) (screw_phase; 10 mm assumed)",
      [](int seed) {
        // 500 stops, 5.5 µm, no temperature sensor.
        SynthesisOptions o = recording(seed, 500, 0.0055);
        o.record_temperature = false;
        // A 32 × 32 high-lead ball screw (32 mm lead) with a once-per-turn lead error of 12 µm.
        o.concealed = {concealed("lead_periodic", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 609, 1), 0.012,
                                 "amplitude_mm", "screw_phase", {periodic("q_mm", 32.0)}, {{"period_mm", 32.0}}, true)};
        return o;
      });
  add("sealed6_library_thermal", CaseKind::library_untold, "leg / temp_C lagged 1500 s (temperature)", [](int seed) {
    // A grid of stops, 650 stops, 3.5 µm, no payload.
    SynthesisOptions o = recording(seed, 650, 0.0035);
    o.pattern = TrajectoryPattern::grid;
    o.record_load = false;
    // A screw whose nut housing follows the frame's temperature sensor 25 min late: 7 µm per K of
    // the lagged rise.
    o.concealed = {concealed("thermal_growth", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 610, 1), 0.007,
                             "growth_mm_per_K", "temperature", {shaped("temperature_rise_K", SignalForm::lag, 1500.0)},
                             {{"time_constant_s", 1500.0}}, true)};
    return o;
  });

  // Two at once: a library compliance on one leg and the slower settling as the grease warms (measurement).
  add("sealed6_combination_two", CaseKind::combination,
      "compliance (leg) + read early by a part of the last move, with temperature (measurement)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 800, 0.004);
        o.effects = {{"compliance", drawn_legs(seed, 611, 1), 2e-4}};  // a drive of 5 N/µm
        o.concealed = {warm_grease_settle()};
        return o;
      });
  // Three at once, at three sites: a library thermal growth with temp_C (leg), the worn ball-joint
  // liner (geometry, another leg) and the tool plate's slip (platform).
  add("sealed6_combination_three", CaseKind::combination,
      "thermal_growth (leg) + one platform joint along z with load (geometry) + rz step at one stop (platform)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 700, 0.004);
        const std::vector<int> legs = drawn_legs(seed, 612, 2);
        o.effects = {{"thermal_growth", {legs[0]}, 0.004}};  // 4 µm per K
        o.concealed = {worn_liner({legs[1]}), plate_slip(420.0)};
        return o;
      });

  // Clean: nothing hidden, 10 seeds of their own (611–620), stops and noise in another order than
  // SEALED3's, SEALED4's and SEALED5's, the sweep and the grid on other seeds, three without rotation
  // columns, and two with a taller reach in z and a smaller one in x and y (±45 mm, ±25 mm, ±2.5°).
  add("sealed6_clean", CaseKind::clean, "nothing hidden (300–1000 stops, 3–8 µm)", [](int seed) {
    const int k = seed - 1;  // 0..9
    SynthesisOptions o = recording(10 + seed, 300 + (((k * 7 + 4) % 10) * 700) / 9,
                                   0.003 + 0.005 * ((k * 3 + 8) % 10) / 9.0);
    o.record_load = k % 3 != 2;
    o.record_temperature = k % 4 != 3;
    o.record_rotation = k != 1 && k != 4 && k != 8;
    if (k == 2 || k == 5) o.pattern = TrajectoryPattern::back_and_forth;
    if (k == 1 || k == 7) o.pattern = TrajectoryPattern::grid;
    if (k == 0 || k == 6) {
      o.half_range_xy_mm = 25.0;
      o.half_range_z_mm = 45.0;
      o.half_range_rotation_rad = 0.0436332312999;  // 2.5°
    }
    return o;
  }, 10);
  return c;
}

}  // namespace

const std::vector<DiscoveryCase>& sealed6_cases() {
  static const std::vector<DiscoveryCase> cases = make_sealed6_cases();
  return cases;
}

}  // namespace hexaglide::discovery
