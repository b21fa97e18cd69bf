#include "acceptance/discovery_sealed8_cases.hpp"

namespace hexaglide::discovery {
namespace {

// The recording conditions of a case: its own seeds (801–805; SEALED7's clean case used 711–720),
// number of stops and noise. The rotation noise stays the 6-DoF probe's 5e-5 rad.
SynthesisOptions recording(int seed, int stops, double noise_mm) {
  SynthesisOptions o = base_options(800 + seed);
  o.stops = stops;
  o.position_noise_mm = noise_mm;
  return o;
}

// The ball-screw nut's friction torque reacts on its carriage and reverses with the direction of the
// last move; one leg's carriage is kept from turning by a pin in a slot worn to 0.12 mm of clearance
// at the pin's 100 mm radius, so the friction held at the stop turns it to one side of the slot or
// the other and the bar's lower joint, 60 mm from the screw's axis, stands ±36 µm off along the
// base's tangential direction: δt = 36 µm·direction.
ConcealedEffect carriage_turned_by_nut_torque(std::vector<int> legs) {
  return concealed("carriage_turned_by_nut_friction_torque", SynthesisSite::geometry, "base_tangential_mm",
                   std::move(legs), 0.036, "mm", "direction", {factor("direction")},
                   {{"slot_clearance_mm", 0.12}});
}

// The tracker's 6-DoF probe sits at the end of a 250 mm aluminium adapter arm along the platform's y;
// the probe is switched on at the start of the run and its electronics (a few watts) warm the arm by
// 6 K over the first hour, so the probe stands further out along the platform's y:
// y = 23e-6 /K × 250 mm × 6 K = 34.5 µm·(1 − exp(−t / 2400 s)).
ConcealedEffect probe_arm_warm_up() {
  return concealed("probe_adapter_arm_warmed_by_the_probe", SynthesisSite::platform, "y_mm", {}, 0.0345, "mm",
                   "time", {shaped("t_s", SignalForm::saturating, 2400.0)}, {{"time_constant_s", 2400.0}});
}

// The tracker stands on its tripod on the hall's mastic asphalt floor, soft at the hall's warmth; the
// three small feet (about 100 N each) sink into it at a steady 12 µm per hour, and the tracker's frame
// with them: δz = −12 µm/h·t.
ConcealedEffect tripod_sinking() {
  return concealed("tracker_tripod_sinks_into_asphalt", SynthesisSite::measurement, "frame_z_mm", {}, -0.012,
                   "mm_per_h", "time", {factor("t_h")}, {{"sink_rate_mm_per_h", 0.012}});
}

std::vector<DiscoveryCase> make_sealed8_cases() {
  std::vector<DiscoveryCase> c;
  auto add = [&c](std::string name, CaseKind kind, std::string site_form, std::function<SynthesisOptions(int)> f,
                  int seeds = 5) { c.push_back({std::move(name), kind, std::move(site_form), seeds, std::move(f)}); };

  // Out of the library: three at the leg, one on all legs, one at the geometry, one at the platform,
  // two at the measurement.
  add("sealed8_leg_encoder_glitch", CaseKind::out_of_library, "leg / step at one stop (order)", [](int seed) {
    // 600 random stops, 4 µm, no payload.
    SynthesisOptions o = recording(seed, 600, 0.004);
    o.record_load = false;
    // A welding set is started in the next bay while the recording runs; its burst couples into one
    // motor encoder's unshielded cable and the drive miscounts six counts of the encoder's 4096 per
    // turn (2.44 µm each on the 10 mm lead) just before stop 330; the leg stands 14.6 µm short from
    // then on: δq = −14.6 µm where stop ≥ 330.
    o.concealed = {concealed("encoder_counts_lost_to_a_burst", SynthesisSite::leg, "joint_mm",
                             drawn_legs(seed, 801, 1), -0.0146, "mm", "order",
                             {shaped("stop_index", SignalForm::step, 330.0)}, {{"lost_counts", 6.0}})};
    return o;
  });
  add("sealed8_leg_nut_spacer", CaseKind::out_of_library, "leg / direction × temperature (direction)", [](int seed) {
    // Sweeps out and back, 850 stops, 5 µm, no rotation columns.
    SynthesisOptions o = recording(seed, 850, 0.005);
    o.pattern = TrajectoryPattern::back_and_forth;
    o.record_rotation = false;
    // One leg's double nut is preloaded by a spacer pressed between its halves; its aluminium housing
    // grows faster than the steel screw as the machine warms, the preload falls and the nut's lost
    // motion opens by 5.6 µm per K: the leg lags behind the last direction of travel by half of it,
    // δq = −2.8 µm/K·ΔT·direction (±12 µm at the run's 4.3 K).
    o.concealed = {concealed("double_nut_preload_falls_with_warmth", SynthesisSite::leg, "joint_mm",
                             drawn_legs(seed, 802, 1), -0.0028, "mm_per_K", "direction",
                             {factor("direction"), factor("temperature_rise_K")}, {{"lost_motion_mm_per_K", 0.0056}})};
    return o;
  });
  add("sealed8_leg_fan_thermostat", CaseKind::out_of_library, "leg / step of the temperature (temperature)",
      [](int seed) {
        // 750 random stops, 6 µm.
        SynthesisOptions o = recording(seed, 750, 0.006);
        // One motor has a cooling fan on a thermostat set 2 K above the hall's morning temperature,
        // with no hysteresis to speak of; once the hall has warmed past it (and each time the hall's
        // small cycle brings it back over) the fan runs and the motor's flange and the screw's
        // fixed-bearing block, 250 mm of steel, run 4 K cooler: δq = −11.5e-6 /K × 250 mm × 4 K =
        // −11.5 µm where ΔT ≥ 2 K.
        o.concealed = {concealed("motor_fan_thermostat_switches", SynthesisSite::leg, "joint_mm",
                                 drawn_legs(seed, 803, 1), -0.0115, "mm", "temperature",
                                 {shaped("temperature_rise_K", SignalForm::step, 2.0)}, {{"switch_rise_K", 2.0}})};
        return o;
      });
  add("sealed8_all_legs_warm_program", CaseKind::out_of_library, "all_legs / exp(−t/τ) (time)", [](int seed) {
    // 400 random stops (a short run, about 70 min), 3 µm, no temperature sensor.
    SynthesisOptions o = recording(seed, 400, 0.003);
    o.record_temperature = false;
    // The machine's fast warm-up program ran just before the recording and heated the six motors and
    // their steel columns; the 400 mm of column between the frame's datum and each screw's fixed
    // bearing, 8 K warmer than the hall at the start, cools back in the recording's slower moves, the
    // same on every leg: δq = 11.5e-6 /K × 400 mm × 8 K = 36.8 µm·exp(−t / 1500 s).
    o.concealed = {concealed("motor_columns_cool_after_warm_up_program", SynthesisSite::all_legs, "joint_mm", {},
                             0.0368, "mm", "time", {shaped("t_s", SignalForm::decay, 1500.0)},
                             {{"time_constant_s", 1500.0}})};
    return o;
  });
  add("sealed8_geometry_carriage_torque", CaseKind::out_of_library,
      "geometry / one base anchor tangential with the leg's direction (direction)", [](int seed) {
        // A grid of stops, 550 stops, 3.5 µm.
        SynthesisOptions o = recording(seed, 550, 0.0035);
        o.pattern = TrajectoryPattern::grid;
        o.concealed = {carriage_turned_by_nut_torque(drawn_legs(seed, 804, 1))};
        return o;
      });
  add("sealed8_platform_probe_arm", CaseKind::out_of_library, "platform / y, 1 − exp(−t/τ) (time)", [](int seed) {
    // 700 random stops, 3 µm, no payload.
    SynthesisOptions o = recording(seed, 700, 0.003);
    o.record_load = false;
    o.concealed = {probe_arm_warm_up()};
    return o;
  });
  add("sealed8_measurement_tripod_sinking", CaseKind::out_of_library, "measurement / frame z, linear in time (time)",
      [](int seed) {
        // 1000 random stops (about 2.8 h), 3 µm, no payload.
        SynthesisOptions o = recording(seed, 1000, 0.003);
        o.record_load = false;
        o.concealed = {tripod_sinking()};
        return o;
      });
  add("sealed8_measurement_floor_slab", CaseKind::out_of_library,
      "measurement / frame x, temperature lagged 1800 s (temperature)", [](int seed) {
        // 900 random stops, 3.5 µm.
        SynthesisOptions o = recording(seed, 900, 0.0035);
        // The tracker stands 2.4 m from the machine along the frame's x on the same concrete slab; the
        // slab's top follows the hall's air 30 min late and, between the tracker's feet and the
        // machine's anchors, grows 10e-6 /K × 2.4 m = 24 µm per K of its own rise, about 40 % of the
        // air's: δx = 10 µm/K · (the air's rise lagged 1800 s).
        o.concealed = {concealed("floor_slab_between_tracker_and_machine", SynthesisSite::measurement, "frame_x_mm",
                                 {}, 0.010, "mm_per_K", "temperature",
                                 {shaped("temperature_rise_K", SignalForm::lag, 1800.0)},
                                 {{"time_constant_s", 1800.0}})};
        return o;
      });

  // In the library, with constants the tool is not told (other values than any earlier set's).
  add("sealed8_library_screw", CaseKind::library_untold, "leg / sin(2πq/8 mm) (screw_phase; 10 mm assumed)",
      [](int seed) {
        // 650 random stops, 5.5 µm, no payload.
        SynthesisOptions o = recording(seed, 650, 0.0055);
        o.record_load = false;
        // A screw of 8 mm lead with a once-per-turn lead error of 10 µm.
        o.concealed = {concealed("lead_periodic", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 809, 1), 0.010,
                                 "amplitude_mm", "screw_phase", {periodic("q_mm", 8.0)}, {{"period_mm", 8.0}}, true)};
        return o;
      });
  add("sealed8_library_thermal", CaseKind::library_untold, "leg / 1 − exp(−t/4200 s), no temp_C (time)",
      [](int seed) {
        // Sweeps out and back, 800 stops, 4 µm, no temperature sensor.
        SynthesisOptions o = recording(seed, 800, 0.004);
        o.pattern = TrajectoryPattern::back_and_forth;
        o.record_temperature = false;
        // A screw whose heavy nut and bearing housing warm slowly: 22 µm with a 4200 s time constant.
        o.concealed = {concealed("thermal_growth", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 810, 1), 0.022,
                                 "growth_mm", "time", {shaped("t_s", SignalForm::saturating, 4200.0)},
                                 {{"time_constant_s", 4200.0}}, true)};
        return o;
      });

  // Two at once: a library periodic lead error on one leg (the nominal 10 mm lead) and the sinking
  // tripod (measurement).
  add("sealed8_combination_two", CaseKind::combination, "lead_periodic (leg) + frame z, linear in time (measurement)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 900, 0.003);
        o.effects = {{"lead_periodic", drawn_legs(seed, 811, 1), 0.008}};  // 8 µm once per turn
        o.concealed = {tripod_sinking()};
        return o;
      });
  // Three at once, at three sites: a library compliance (leg), the carriage turned by the nut's
  // torque (geometry, another leg) and the probe's warming adapter arm (platform).
  add("sealed8_combination_three", CaseKind::combination,
      "compliance (leg) + one base anchor tangential with the leg's direction (geometry) + y, 1 − exp(−t/τ) (platform)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 900, 0.0035);
        const std::vector<int> legs = drawn_legs(seed, 812, 2);
        o.effects = {{"compliance", {legs[0]}, 2.2e-4}};  // a drive of 4.5 N/µm
        o.concealed = {carriage_turned_by_nut_torque({legs[1]}), probe_arm_warm_up()};
        return o;
      });

  // Clean: nothing hidden, 10 seeds of their own (811–820), stops and noise in another order than
  // SEALED3's to SEALED7's, the sweep and the grid on other seeds, three without rotation columns,
  // and two with a narrower reach in x and y, a middling one in z and a larger rotation range
  // (±22 mm, ±35 mm, ±3.5°).
  add("sealed8_clean", CaseKind::clean, "nothing hidden (300–1000 stops, 3–8 µm)", [](int seed) {
    const int k = seed - 1;  // 0..9
    SynthesisOptions o = recording(10 + seed, 300 + (((k * 9 + 5) % 10) * 700) / 9,
                                   0.003 + 0.005 * ((k * 3 + 1) % 10) / 9.0);
    o.record_load = k % 4 != 2;
    o.record_temperature = k % 3 != 0;
    o.record_rotation = k != 0 && k != 5 && k != 7;
    if (k == 1 || k == 9) o.pattern = TrajectoryPattern::back_and_forth;
    if (k == 2 || k == 6) o.pattern = TrajectoryPattern::grid;
    if (k == 4 || k == 8) {
      o.half_range_xy_mm = 22.0;
      o.half_range_z_mm = 35.0;
      o.half_range_rotation_rad = 0.0610865238198;  // 3.5°
    }
    return o;
  }, 10);
  return c;
}

}  // namespace

const std::vector<DiscoveryCase>& sealed8_cases() {
  static const std::vector<DiscoveryCase> cases = make_sealed8_cases();
  return cases;
}

}  // namespace hexaglide::discovery
