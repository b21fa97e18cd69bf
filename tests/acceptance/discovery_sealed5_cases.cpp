#include "acceptance/discovery_sealed5_cases.hpp"

namespace hexaglide::discovery {
namespace {

// The recording conditions of a case: its own seeds (501–505; SEALED4's clean case used 421–430),
// number of stops and noise. The rotation noise stays the 6-DoF probe's 5e-5 rad.
SynthesisOptions recording(int seed, int stops, double noise_mm) {
  SynthesisOptions o = base_options(500 + seed);
  o.stops = stops;
  o.position_noise_mm = noise_mm;
  return o;
}

SignalFactor centred(SignalFactor f, double centre) {
  f.centre = centre;
  return f;
}

// A rolled (C10-class) screw whose rolling dies were re-set part-way along it: below q = −8 mm its
// lead is 3e-4 short of the mean, above it 3e-4 long, so its cumulative lead deviation turns at that
// point: δq = c·|q + 8 mm|, c = 3e-4 (15.9 µm at the top of the ±45 mm travel, 11.1 µm at the bottom;
// within the class's 210 µm per 300 mm). Its mean slope and offset are a lead scale and a joint zero;
// the turn is not.
ConcealedEffect lead_kink(std::vector<int> legs) {
  return concealed("screw_lead_turn_at_die_reset", SynthesisSite::leg, "joint_mm", std::move(legs), 3e-4, "mm_per_mm",
                   "joint", {centred(factor("q_mm", SignalForm::abs), -8.0)}, {{"turn_at_mm", -8.0}});
}

// The bars' lower joints are cardan (universal) joints of a cheap make whose two axes do not
// intersect: they are 1 mm apart. When the platform turns about its z axis every bar leans
// sideways by about the same angle, φ ≈ 97 mm·rz / 236.5 mm = 0.41·rz, and the offset shortens or
// lengthens each bar's effective length by e·sin φ: δL = e·0.41·rz = 0.41 mm/rad·rz (±22 µm at ±3°).
ConcealedEffect cardan_offset() {
  return concealed("cardan_joint_axis_offset", SynthesisSite::geometry, "bar_length_mm", {}, 0.41, "mm_per_rad", "pose",
                   {factor("pose_rz_rad")}, {{"axis_offset_mm", 1.0}});
}

// A motor spindle on the platform (the Hexaglide as a milling machine), switched on t_on into the
// run: its housing warms and the tool side, where the reflector's nest sits, grows along the
// platform's own z by 30 µm with a 25 min time constant: 30 µm·(1 − exp(−(t − t_on)/1500 s)) from t_on.
ConcealedEffect spindle_growth(double t_on_s) {
  SignalFactor on = factor("t_s", SignalForm::step);
  on.threshold = t_on_s;
  SignalFactor warm = centred(shaped("t_s", SignalForm::saturating, 1500.0), t_on_s);
  return concealed("spindle_thermal_growth_after_switch_on", SynthesisSite::platform, "z_mm", {}, 0.030, "mm", "time",
                   {on, warm}, {{"switch_on_s", t_on_s}, {"time_constant_s", 1500.0}});
}

// The stops are triggered a fixed dwell after the drives report "in position"; with a payload the
// platform's lowest mode is lower and it settles more slowly, so each reading catches it short of
// the stop by a part of its last move that grows with the payload: 2e-6 per N of load (0.05 % at
// 250 N, 20 µm after a 40 mm move).
ConcealedEffect settle_with_payload() {
  return concealed("settling_with_payload_at_trigger", SynthesisSite::measurement, "timing_lag", {}, 2e-6,
                   "fraction_of_move_per_N", "load", {factor("load_N")});
}

// The six motors drive their screws through 3:1 toothed belts that were tensioned too lightly: the
// payload's torque on each screw first takes up the slack side's tooth play and then meets the belt's
// own stiffness, so every joint sinks under the payload, quickly at first and then hardly more:
// 30 µm·(1 − exp(−load/100 N)) (19.8 µm at 100 N, 27.5 µm at 250 N; at the 10 mm lead 27.5 µm is
// 1° of screw turn, 0.5 mm of belt on the screw's 60 mm pulley), not in proportion to the load.
ConcealedEffect slack_belts() {
  return concealed("slack_belts_take_up_under_payload", SynthesisSite::all_legs, "joint_mm", {}, -0.030, "mm", "load",
                   {shaped("load_N", SignalForm::saturating, 100.0)}, {{"take_up_force_N", 100.0}});
}

std::vector<DiscoveryCase> make_sealed5_cases() {
  std::vector<DiscoveryCase> c;
  auto add = [&c](std::string name, CaseKind kind, std::string site_form, std::function<SynthesisOptions(int)> f,
                  int seeds = 5) { c.push_back({std::move(name), kind, std::move(site_form), seeds, std::move(f)}); };

  // Out of the library: two at the leg, two on all legs, one each at the geometry and the platform,
  // two at the measurement.
  add("sealed5_leg_lead_turn", CaseKind::out_of_library, "leg / |q + 8 mm| (joint)", [](int seed) {
    // A grid of stops, 700 stops, 3.5 µm, no payload.
    SynthesisOptions o = recording(seed, 700, 0.0035);
    o.pattern = TrajectoryPattern::grid;
    o.record_load = false;
    o.concealed = {lead_kink(drawn_legs(seed, 501, 1))};
    return o;
  });
  add("sealed5_leg_groove_preload", CaseKind::out_of_library, "leg / direction × (q − 5 mm)² (direction)",
      [](int seed) {
        // Sweeps out and back, 450 stops, 3 µm, a three-axis tracker, no temperature sensor.
        SynthesisOptions o = recording(seed, 450, 0.003);
        o.pattern = TrajectoryPattern::back_and_forth;
        o.record_rotation = false;
        o.record_temperature = false;
        // The screw bent away from the grinding wheel in the middle of its length while its ball
        // track was ground: the groove is shallower there, the nut's preload is highest about
        // q = +5 mm and falls towards both ends, where a dead band opens, b = c·(q − 5 mm)²,
        // c = 1.5e-5 /mm (37 µm at the bottom of the travel, 24 µm at the top): −(b/2)·direction.
        o.concealed = {concealed("preload_varying_with_groove_depth", SynthesisSite::leg, "joint_mm",
                                 drawn_legs(seed, 502, 1), -7.5e-6, "mm_per_mm2", "direction",
                                 {factor("direction"), centred(factor("q_mm", SignalForm::square), 5.0)},
                                 {{"preload_peak_at_mm", 5.0}})};
        return o;
      });
  add("sealed5_all_legs_belts", CaseKind::out_of_library, "all_legs / 1 − exp(−load/100 N) (load)", [](int seed) {
    // 850 stops, 3 µm, no temperature sensor.
    SynthesisOptions o = recording(seed, 850, 0.003);
    o.record_temperature = false;
    o.concealed = {slack_belts()};
    return o;
  });
  add("sealed5_all_legs_grinder_bump", CaseKind::out_of_library, "all_legs / bump of q about +15 mm (joint)",
      [](int seed) {
        // 600 stops, 3.5 µm, no payload; temp_C is recorded.
        SynthesisOptions o = recording(seed, 600, 0.0035);
        o.record_load = false;
        // The six screws were ground on one thread grinder whose own master lead screw has a damaged
        // zone; every screw of the batch copies it as a local lead deviation at the same place:
        // δq = A·exp(−((q − 15 mm)/12 mm)²) on every leg, A = 12 µm.
        o.concealed = {concealed("grinder_master_screw_local_error", SynthesisSite::all_legs, "joint_mm", {}, 0.012, "mm",
                                 "joint", {centred(shaped("q_mm", SignalForm::gaussian, 12.0), 15.0)},
                                 {{"centre_mm", 15.0}, {"half_width_mm", 12.0}})};
        return o;
      });
  add("sealed5_geometry_cardan", CaseKind::out_of_library, "geometry / all bars with the platform's rz (pose)",
      [](int seed) {
        // Sweeps out and back, 950 stops, 4 µm.
        SynthesisOptions o = recording(seed, 950, 0.004);
        o.pattern = TrajectoryPattern::back_and_forth;
        o.concealed = {cardan_offset()};
        return o;
      });
  add("sealed5_platform_spindle", CaseKind::out_of_library, "platform / z, warm-up from a switch-on time (time)",
      [](int seed) {
        // 750 stops (about 2 h), 4.5 µm, a three-axis tracker.
        SynthesisOptions o = recording(seed, 750, 0.0045);
        o.record_rotation = false;
        o.concealed = {spindle_growth(2400.0)};
        return o;
      });
  add("sealed5_measurement_pillar", CaseKind::out_of_library, "measurement / frame z with temperature (temperature)",
      [](int seed) {
        // A grid of stops, 650 stops (about 1.8 h), 3 µm, no payload.
        SynthesisOptions o = recording(seed, 650, 0.003);
        o.pattern = TrajectoryPattern::grid;
        o.record_load = false;
        // The tracker stands on a 1.2 m steel pillar bolted to the machine's base plate, at the
        // frame's temperature: its head rises by 11.5e-6 /K × 1200 mm = 13.8 µm per K of the frame's rise.
        o.concealed = {concealed("tracker_pillar_thermal_rise", SynthesisSite::measurement, "frame_z_mm", {}, 0.0138,
                                 "mm_per_K", "temperature", {factor("temperature_rise_K")})};
        return o;
      });
  add("sealed5_measurement_settle_load", CaseKind::out_of_library,
      "measurement / read early by a part of the last move, with load (load)", [](int seed) {
        // 1000 random stops, 4.5 µm, no temperature sensor.
        SynthesisOptions o = recording(seed, 1000, 0.0045);
        o.record_temperature = false;
        o.concealed = {settle_with_payload()};
        return o;
      });

  // In the library, with constants the tool is not told (other values than any earlier set's).
  add("sealed5_library_screw", CaseKind::library_untold, "leg / sin(2πq/25 mm) (screw_phase; 10 mm assumed)",
      [](int seed) {
        // A short run of 350 stops (about an hour), 4 µm, no payload.
        SynthesisOptions o = recording(seed, 350, 0.004);
        o.record_load = false;
        // A 25 × 25 high-lead ball screw (25 mm lead) with a once-per-turn lead error of 8 µm.
        o.concealed = {concealed("lead_periodic", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 509, 1), 0.008,
                                 "amplitude_mm", "screw_phase", {periodic("q_mm", 25.0)}, {{"period_mm", 25.0}}, true)};
        return o;
      });
  add("sealed5_library_thermal", CaseKind::library_untold, "leg / 1 − exp(−t/2000 s), no temp_C (time)", [](int seed) {
    // 900 stops, 6.5 µm, no temperature sensor, a three-axis tracker.
    SynthesisOptions o = recording(seed, 900, 0.0065);
    o.record_temperature = false;
    o.record_rotation = false;
    // A screw whose nut and bearings warm at a middling pace: 24 µm with a 2000 s time constant.
    o.concealed = {concealed("thermal_growth", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 510, 1), 0.024,
                             "growth_mm", "time", {shaped("t_s", SignalForm::saturating, 2000.0)},
                             {{"time_constant_s", 2000.0}}, true)};
    return o;
  });

  // Two at once: a library thermal growth with temp_C on one leg and the spindle's growth (platform).
  add("sealed5_combination_two", CaseKind::combination, "thermal_growth (leg) + z warm-up from a switch-on time (platform)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 650, 0.004);
        o.effects = {{"thermal_growth", drawn_legs(seed, 511, 1), 0.005}};  // 5 µm per K
        o.concealed = {spindle_growth(1800.0)};
        return o;
      });
  // Three at once, at three sites: a library periodic lead error (leg, the nominal 10 mm lead), the
  // cardan joints' offset (geometry) and the settling with the payload (measurement).
  add("sealed5_combination_three", CaseKind::combination,
      "lead_periodic (leg) + all bars with rz (geometry) + read early with load (measurement)", [](int seed) {
        SynthesisOptions o = recording(seed, 900, 0.0035);
        o.effects = {{"lead_periodic", drawn_legs(seed, 512, 1), 0.007}};
        o.concealed = {cardan_offset(), settle_with_payload()};
        return o;
      });

  // Clean: nothing hidden, 10 seeds of their own (511–520), stops and noise in another order than
  // SEALED3's and SEALED4's, the sweep and the grid on other seeds, three without rotation columns,
  // and two with a small rotation range and a wider reach in x and y (±1°, ±35 mm).
  add("sealed5_clean", CaseKind::clean, "nothing hidden (300–1000 stops, 3–8 µm)", [](int seed) {
    const int k = seed - 1;  // 0..9
    SynthesisOptions o = recording(10 + seed, 300 + (((k * 3) % 10) * 700) / 9, 0.003 + 0.005 * ((k * 9 + 4) % 10) / 9.0);
    o.record_load = k % 3 != 0;
    o.record_temperature = k % 4 != 1;
    o.record_rotation = k != 2 && k != 5 && k != 9;
    if (k == 0 || k == 6) o.pattern = TrajectoryPattern::back_and_forth;
    if (k == 3 || k == 9) o.pattern = TrajectoryPattern::grid;
    if (k == 4 || k == 7) {
      o.half_range_xy_mm = 35.0;
      o.half_range_rotation_rad = 0.0174532925199;  // 1°
    }
    return o;
  }, 10);
  return c;
}

}  // namespace

const std::vector<DiscoveryCase>& sealed5_cases() {
  static const std::vector<DiscoveryCase> cases = make_sealed5_cases();
  return cases;
}

}  // namespace hexaglide::discovery
