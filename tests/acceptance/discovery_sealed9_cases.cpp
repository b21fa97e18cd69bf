#include "acceptance/discovery_sealed9_cases.hpp"

namespace hexaglide::discovery {
namespace {

// The recording conditions of a case: its own seeds (901–905; SEALED8's clean case used 811–820),
// number of stops and noise. The rotation noise stays the 6-DoF probe's 5e-5 rad.
SynthesisOptions recording(int seed, int stops, double noise_mm) {
  SynthesisOptions o = base_options(900 + seed);
  o.stops = stops;
  o.position_noise_mm = noise_mm;
  return o;
}

// One leg's carriage runs on a guide whose gib strip was left loose, with 64 µm of clearance across it;
// a light spring holds the carriage to the inner side, and the horizontal part of the bar's force, which
// grows with the payload, overcomes it from about 125 N of payload on and moves the carriage and the
// bar's lower joint to the outer side: δr = 32 µm·sign(load − 125 N) about the clearance's middle.
ConcealedEffect carriage_pushed_out_on_a_loose_gib(std::vector<int> legs) {
  SignalFactor side = factor("load_N", SignalForm::sign);
  side.centre = 125.0;
  return concealed("carriage_pushed_out_across_a_loose_gib", SynthesisSite::geometry, "base_radial_mm",
                   std::move(legs), 0.032, "mm", "load", {side}, {{"switch_load_N", 125.0}, {"gib_clearance_mm", 0.064}});
}

// The machine's controller triggers the tracker a fixed time after the drives report in position; while
// the screws' grease is still cold from the night the drives creep the last of each move more slowly,
// and the tracker reads the platform short of its stop by 0.12 % of the last move at the start, less as
// the grease warms (τ = 1800 s): a timing lag of 1.2e-3·exp(−t / 1800 s) of the last move.
ConcealedEffect reading_early_while_the_grease_is_cold() {
  return concealed("reading_early_while_the_grease_is_cold", SynthesisSite::measurement, "timing_lag", {}, 1.2e-3,
                   "fraction_of_move", "time", {shaped("t_s", SignalForm::decay, 1800.0)}, {{"time_constant_s", 1800.0}});
}

// The tool plate sits on the platform on a three-ball kinematic coupling held by a magnet too weak for
// the machine's decelerations; each stop at the end of a move along y rocks it to the side of the
// move within the coupling's 26 µm of play over its 160 mm ball circle: rx = 1.6e-4 rad·sign(last y move).
ConcealedEffect tool_plate_rocks_on_its_coupling() {
  return concealed("tool_plate_rocks_on_its_kinematic_coupling", SynthesisSite::platform, "rx_rad", {}, 1.6e-4, "rad",
                   "velocity", {factor("pose_move_y_mm", SignalForm::sign)}, {{"coupling_play_mm", 0.026}});
}

std::vector<DiscoveryCase> make_sealed9_cases() {
  std::vector<DiscoveryCase> c;
  auto add = [&c](std::string name, CaseKind kind, std::string site_form, std::function<SynthesisOptions(int)> f,
                  int seeds = 5) { c.push_back({std::move(name), kind, std::move(site_form), seeds, std::move(f)}); };

  // Out of the library: three at the leg, one on all legs, one at the geometry, one at the platform,
  // two at the measurement.
  add("sealed9_leg_spring_preload", CaseKind::out_of_library, "leg / step of the load (load)", [](int seed) {
    // 700 random stops, 4.5 µm, no rotation columns.
    SynthesisOptions o = recording(seed, 700, 0.0045);
    o.record_rotation = false;
    // One leg's double nut is preloaded by a disc spring; the nut's axial force grows with the payload
    // and passes the spring's preload from about 150 N of payload on, the spring gives and the halves
    // part by the spring's free travel of 12 µm, the leg sinking by it: δq = −12 µm where load ≥ 150 N.
    o.concealed = {concealed("disc_spring_preload_overcome_by_payload", SynthesisSite::leg, "joint_mm",
                             drawn_legs(seed, 901, 1), -0.012, "mm", "load",
                             {shaped("load_N", SignalForm::step, 150.0)}, {{"spring_preload_N", 150.0}})};
    return o;
  });
  add("sealed9_leg_chipped_ball", CaseKind::out_of_library, "leg / direction from one stop on (direction)",
      [](int seed) {
        // Sweeps out and back, 900 stops, 3 µm, no temperature sensor.
        SynthesisOptions o = recording(seed, 900, 0.003);
        o.pattern = TrajectoryPattern::back_and_forth;
        o.record_temperature = false;
        // A ball of one leg's preloaded nut chips just before stop 520; the preload it carried is lost
        // and the nut's lost motion opens to 18 µm from then on, the leg lagging behind its last
        // direction of travel by half of it: δq = −9 µm·direction where stop ≥ 520.
        o.concealed = {concealed("nut_ball_chips_and_preload_is_lost", SynthesisSite::leg, "joint_mm",
                                 drawn_legs(seed, 902, 1), -0.009, "mm", "direction",
                                 {factor("direction"), shaped("stop_index", SignalForm::step, 520.0)},
                                 {{"from_stop", 520.0}})};
        return o;
      });
  add("sealed9_leg_dented_track", CaseKind::out_of_library, "leg / a bump of q (joint)", [](int seed) {
    // 350 random stops (a short run), 3 µm, no payload.
    SynthesisOptions o = recording(seed, 350, 0.003);
    o.record_load = false;
    // One screw's track was dented (brinelled) at q = −20 mm by a crash during commissioning; as the
    // nut's ball circuits pass the dent the nut is pushed along the screw, by up to 14 µm with the
    // nut's ball circuits spreading it over ±6 mm: δq = 14 µm·exp(−((q + 20 mm)/6 mm)²).
    SignalFactor bump = shaped("q_mm", SignalForm::gaussian, 6.0);
    bump.centre = -20.0;
    o.concealed = {concealed("dent_in_one_screw_track", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 903, 1),
                             0.014, "mm", "joint", {bump}, {{"dent_at_mm", -20.0}, {"half_width_mm", 6.0}})};
    return o;
  });
  add("sealed9_all_legs_feed_forward", CaseKind::out_of_library, "all_legs / tanh(v / 6 mm/s) (velocity)",
      [](int seed) {
        // 800 random stops, 5 µm, no payload.
        SynthesisOptions o = recording(seed, 800, 0.005);
        o.record_load = false;
        // The six drives were commissioned with one parameter set copied to all; its velocity
        // feed-forward is set too high, and each nut runs past its target by up to 9 µm after a fast
        // move, the drive's ±10 µm in-position window letting it stand: δq = 9 µm·tanh(v / 6 mm/s) on
        // every leg (v: the leg's own speed in the last move).
        o.concealed = {concealed("shared_feed_forward_overshoots", SynthesisSite::all_legs, "joint_mm", {}, 0.009, "mm",
                                 "velocity", {shaped("velocity_mm_per_s", SignalForm::tanh, 6.0)},
                                 {{"velocity_scale_mm_per_s", 6.0}})};
        return o;
      });
  add("sealed9_geometry_loose_gib", CaseKind::out_of_library,
      "geometry / one base anchor radial, sign of the load (load)", [](int seed) {
        // A grid of stops, 1000 stops, 3.5 µm.
        SynthesisOptions o = recording(seed, 1000, 0.0035);
        o.pattern = TrajectoryPattern::grid;
        o.concealed = {carriage_pushed_out_on_a_loose_gib(drawn_legs(seed, 904, 1))};
        return o;
      });
  add("sealed9_platform_tool_plate_coupling", CaseKind::out_of_library,
      "platform / rx, sign of the last y move (velocity)", [](int seed) {
        // 600 random stops, 6 µm (the probe's angles are what see it).
        SynthesisOptions o = recording(seed, 600, 0.006);
        o.concealed = {tool_plate_rocks_on_its_coupling()};
        return o;
      });
  add("sealed9_measurement_cold_grease_trigger", CaseKind::out_of_library,
      "measurement / read early by a part of the last move, exp(−t/τ) (time)", [](int seed) {
        // 450 random stops (a short run), 3 µm, no payload.
        SynthesisOptions o = recording(seed, 450, 0.003);
        o.record_load = false;
        o.concealed = {reading_early_while_the_grease_is_cold()};
        return o;
      });
  add("sealed9_measurement_wall_bracket", CaseKind::out_of_library,
      "measurement / frame y with temperature (temperature)", [](int seed) {
        // Sweeps out and back, 750 stops, 4 µm, no rotation columns.
        SynthesisOptions o = recording(seed, 750, 0.004);
        o.pattern = TrajectoryPattern::back_and_forth;
        o.record_rotation = false;
        // The tracker hangs from the hall's steel column on an aluminium bracket reaching 650 mm out
        // along the frame's y; the bracket follows the hall's air and carries the tracker towards the
        // machine by 23e-6 /K × 650 mm = 15 µm per K: δy = −15 µm/K·ΔT.
        o.concealed = {concealed("tracker_wall_bracket_grows_with_the_hall", SynthesisSite::measurement, "frame_y_mm",
                                 {}, -0.01495, "mm_per_K", "temperature", {factor("temperature_rise_K")},
                                 {{"bracket_length_mm", 650.0}})};
        return o;
      });

  // In the library, with constants the tool is not told (other values than any earlier set's).
  add("sealed9_library_screw", CaseKind::library_untold, "leg / sin(2πq/40 mm) (screw_phase; 10 mm assumed)",
      [](int seed) {
        // 550 random stops, 5 µm, no temperature sensor.
        SynthesisOptions o = recording(seed, 550, 0.005);
        o.record_temperature = false;
        // A high-lead screw of 40 mm with a once-per-turn lead error of 13 µm.
        o.concealed = {concealed("lead_periodic", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 909, 1), 0.013,
                                 "amplitude_mm", "screw_phase", {periodic("q_mm", 40.0)}, {{"period_mm", 40.0}}, true)};
        return o;
      });
  add("sealed9_library_thermal", CaseKind::library_untold, "leg / temp_C lagged 4800 s (temperature)", [](int seed) {
    // 950 random stops, 3.5 µm, no rotation columns.
    SynthesisOptions o = recording(seed, 950, 0.0035);
    o.record_rotation = false;
    // A screw in a heavy housing that follows the hall slowly: 6.5 µm per K of the lagged rise.
    o.concealed = {concealed("thermal_growth", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 910, 1), 0.0065,
                             "growth_mm_per_K", "temperature", {shaped("temperature_rise_K", SignalForm::lag, 4800.0)},
                             {{"time_constant_s", 4800.0}}, true)};
    return o;
  });

  // Two at once: a library compliance on one leg and the tool plate rocking on its coupling
  // (platform).
  add("sealed9_combination_two", CaseKind::combination, "compliance (leg) + rx, sign of the last y move (platform)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 800, 0.004);
        o.effects = {{"compliance", drawn_legs(seed, 911, 1), 2e-4}};  // a drive of 5 N/µm
        o.concealed = {tool_plate_rocks_on_its_coupling()};
        return o;
      });
  // Three at once, at three sites: a library backlash (leg), the carriage on its loose gib (geometry,
  // another leg) and the reading taken early while the grease is cold (measurement).
  add("sealed9_combination_three", CaseKind::combination,
      "backlash (leg) + one base anchor radial, sign of the load (geometry) + read early by a part of the last move, "
      "exp(−t/τ) (measurement)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 900, 0.0035);
        const std::vector<int> legs = drawn_legs(seed, 912, 2);
        o.effects = {{"backlash", {legs[0]}, 0.016}};  // a 16 µm dead band
        o.concealed = {carriage_pushed_out_on_a_loose_gib({legs[1]}), reading_early_while_the_grease_is_cold()};
        return o;
      });

  // Clean: nothing hidden, 10 seeds of their own (911–920), stops and noise in another order than
  // SEALED3's to SEALED8's, the sweep and the grid on other seeds, four without rotation columns,
  // and two with a wider reach in x and y, a shorter one in z and a smaller rotation range
  // (±40 mm, ±25 mm, ±1.5°).
  add("sealed9_clean", CaseKind::clean, "nothing hidden (300–1000 stops, 3–8 µm)", [](int seed) {
    const int k = seed - 1;  // 0..9
    SynthesisOptions o = recording(10 + seed, 300 + (((k * 3 + 4) % 10) * 700) / 9,
                                   0.003 + 0.005 * ((k * 9 + 7) % 10) / 9.0);
    o.record_load = k % 3 != 1;
    o.record_temperature = k % 4 != 3;
    o.record_rotation = k != 2 && k != 4 && k != 6 && k != 9;
    if (k == 3 || k == 7) o.pattern = TrajectoryPattern::back_and_forth;
    if (k == 0 || k == 5) o.pattern = TrajectoryPattern::grid;
    if (k == 1 || k == 8) {
      o.half_range_xy_mm = 40.0;
      o.half_range_z_mm = 25.0;
      o.half_range_rotation_rad = 0.0261799387799;  // 1.5°
    }
    return o;
  }, 10);
  return c;
}

}  // namespace

const std::vector<DiscoveryCase>& sealed9_cases() {
  static const std::vector<DiscoveryCase> cases = make_sealed9_cases();
  return cases;
}

}  // namespace hexaglide::discovery
