#include "acceptance/discovery_sealed7_cases.hpp"

namespace hexaglide::discovery {
namespace {

// The recording conditions of a case: its own seeds (701–705; SEALED6's clean case used 611–620),
// number of stops and noise. The rotation noise stays the 6-DoF probe's 5e-5 rad.
SynthesisOptions recording(int seed, int stops, double noise_mm) {
  SynthesisOptions o = base_options(700 + seed);
  o.stops = stops;
  o.position_noise_mm = noise_mm;
  return o;
}

// One bar is made in two parts joined by a threaded length adjuster whose lock nut has worked loose.
// The platform's own weight is carried by a counterbalance set for a 125 N payload, so the bar's force
// changes from compression to tension as the payload passes 125 N, and the adjuster's 20 µm of thread
// play is taken up on one flank or the other, rounded by the flanks' stiffness:
// δL = 10 µm·tanh((load − 125 N) / 40 N).
ConcealedEffect loose_adjuster(std::vector<int> legs) {
  SignalFactor load = shaped("load_N", SignalForm::tanh, 40.0);
  load.centre = 125.0;
  return concealed("loose_bar_adjuster_thread_play", SynthesisSite::geometry, "bar_length_mm", std::move(legs), 0.010,
                   "mm", "load", {load}, {{"balanced_load_N", 125.0}, {"play_scale_N", 40.0}});
}

// A cable and hose package hangs from the platform's side and lies in a tray along x; after each move
// its friction on the tray leaves a drag on the platform's edge that follows the last move along x
// and levels off once the package slides (above ~10 mm of move), and tilts the platform about its y
// axis through the bars' joints: ry = 2.2e-4 rad · tanh(Δx / 10 mm) (44 µm at the 200 mm tool tip).
ConcealedEffect cable_drag() {
  return concealed("cable_package_drag_after_x_moves", SynthesisSite::platform, "ry_rad", {}, 2.2e-4, "rad",
                   "velocity", {shaped("pose_move_x_mm", SignalForm::tanh, 10.0)}, {{"slide_scale_mm", 10.0}});
}

// The tracker's 6-DoF probe camera is cooled by a fan on a thermostat that cycles every 25 min; its
// housing, and with it the camera's mount on the tracker head, tilts with the cycle, and the
// orientation it reports (and the frame the tracker resolves the positions in, about the home point)
// swings about the frame's x axis by ±2.5e-4 rad (±0.014°, within the probe's ±0.01°–0.02° class):
// rx = 2.5e-4 rad·sin(2πt/1500 s + φ).
ConcealedEffect probe_camera_fan_cycle() {
  return concealed("probe_camera_fan_thermostat_cycle", SynthesisSite::measurement, "frame_rx_rad", {}, 2.5e-4, "rad",
                   "time", {periodic("t_s", 1500.0)}, {{"period_s", 1500.0}});
}

// An hour into the run a pallet truck passing the tracker knocks one of its tripod's feet; the foot
// slides on the floor and the tracker stands 24 µm further along the frame's y from then on:
// δy = 24 µm where t ≥ 3600 s.
ConcealedEffect tripod_knocked() {
  return concealed("tracker_tripod_knocked", SynthesisSite::measurement, "frame_y_mm", {}, 0.024, "mm", "time",
                   {shaped("t_s", SignalForm::step, 3600.0)}, {{"knocked_at_s", 3600.0}});
}

std::vector<DiscoveryCase> make_sealed7_cases() {
  std::vector<DiscoveryCase> c;
  auto add = [&c](std::string name, CaseKind kind, std::string site_form, std::function<SynthesisOptions(int)> f,
                  int seeds = 5) { c.push_back({std::move(name), kind, std::move(site_form), seeds, std::move(f)}); };

  // Out of the library: two at the leg, one on all legs, one at the geometry, two at the platform,
  // two at the measurement.
  add("sealed7_leg_sunlight", CaseKind::out_of_library, "leg / a bump in time (time)", [](int seed) {
    // 900 random stops, 4 µm, no payload.
    SynthesisOptions o = recording(seed, 900, 0.004);
    o.record_load = false;
    // Sunlight from a roof light moves across the hall floor in the afternoon and, for about an hour,
    // falls on one leg's motor and screw-bearing block: that steel (300 mm of it between the frame's
    // datum and the screw's fixed bearing) warms by up to 4 K more than the frame, whose sensor is in
    // the shade: δq = 11.5e-6 /K × 300 mm × 4 K = 14 µm at the peak, a bump exp(−((t − 4000 s) / 1500 s)²).
    SignalFactor t = factor("t_s", SignalForm::gaussian);
    t.centre = 4000.0;
    t.scale = 1500.0;
    o.concealed = {concealed("sunlight_patch_on_one_motor", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 701, 1),
                             0.014, "mm", "time", {t}, {{"peak_at_s", 4000.0}, {"half_width_s", 1500.0}})};
    return o;
  });
  add("sealed7_leg_coupling_creep", CaseKind::out_of_library, "leg / travel since the start (joint)", [](int seed) {
    // 500 random stops, 3 µm, no temperature sensor.
    SynthesisOptions o = recording(seed, 500, 0.003);
    o.record_temperature = false;
    // The clamping hub of one motor's coupling was under-torqued and creeps round the screw's shaft by
    // a small, steady part of each turn, so that leg's nut falls behind its encoder by 0.75 µm per metre
    // the leg has run: δq = −0.75e-6·(travel since the start) (0.75 µm per m).
    o.concealed = {concealed("coupling_hub_creeps_on_shaft", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 702, 1),
                             -7.5e-7, "mm_per_mm", "joint", {factor("accumulated_travel_mm")})};
    return o;
  });
  add("sealed7_all_legs_balancer_seal", CaseKind::out_of_library, "all_legs / sign of the last z move (velocity)",
      [](int seed) {
        // 700 random stops, 3.5 µm, no rotation columns.
        SynthesisOptions o = recording(seed, 700, 0.0035);
        o.record_rotation = false;
        // A pneumatic cylinder under the platform carries most of its weight; its seal's friction
        // (about 200 N) holds against the last vertical move, so after an upward move the drives carry
        // that much more and after a downward one that much less: through the drives' 5 N/µm and the
        // bars' leverage each joint stands 14 µm off, the same on every leg:
        // δq = −14 µm·sign(Δz of the last move).
        o.concealed = {concealed("weight_balancer_seal_friction", SynthesisSite::all_legs, "joint_mm", {}, -0.014, "mm",
                                 "velocity", {factor("pose_move_z_mm", SignalForm::sign)},
                                 {{"seal_friction_N", 200.0}})};
        return o;
      });
  add("sealed7_geometry_bar_adjuster", CaseKind::out_of_library, "geometry / one bar length, tanh of the load (load)",
      [](int seed) {
        // 450 random stops, 3 µm.
        SynthesisOptions o = recording(seed, 450, 0.003);
        o.concealed = {loose_adjuster(drawn_legs(seed, 704, 1))};
        return o;
      });
  add("sealed7_platform_cable_drag", CaseKind::out_of_library, "platform / ry, tanh of the last x move (velocity)",
      [](int seed) {
        // 800 random stops, 4.5 µm, no temperature sensor.
        SynthesisOptions o = recording(seed, 800, 0.0045);
        o.record_temperature = false;
        o.concealed = {cable_drag()};
        return o;
      });
  add("sealed7_platform_nest_chip", CaseKind::out_of_library, "platform / y, sign of the platform's rx (pose)",
      [](int seed) {
        // 1000 random stops, 3 µm, no payload.
        SynthesisOptions o = recording(seed, 1000, 0.003);
        o.record_load = false;
        // A chip of swarf is stuck in the reflector's magnetic nest on the tool plate, on the nest's
        // y axis: the ball of the reflector rests on it and, as the platform tilts about x past level,
        // rolls over it to the nest's other side, ±16 µm along the platform's y:
        // δy = 16 µm·sign(rx of the stop).
        o.concealed = {concealed("swarf_chip_in_reflector_nest", SynthesisSite::platform, "y_mm", {}, 0.016, "mm",
                                 "pose", {factor("pose_rx_rad", SignalForm::sign)}, {{"chip_height_mm", 0.032}})};
        return o;
      });
  add("sealed7_measurement_probe_camera", CaseKind::out_of_library,
      "measurement / frame rx, sine of time, 25 min (time)", [](int seed) {
        // 600 random stops, 3.5 µm, no payload.
        SynthesisOptions o = recording(seed, 600, 0.0035);
        o.record_load = false;
        o.concealed = {probe_camera_fan_cycle()};
        return o;
      });
  add("sealed7_measurement_tripod_bumped", CaseKind::out_of_library, "measurement / frame y, step in time (time)",
      [](int seed) {
        // 700 random stops (about 2 h), 3.5 µm, no temperature sensor.
        SynthesisOptions o = recording(seed, 700, 0.0035);
        o.record_temperature = false;
        o.concealed = {tripod_knocked()};
        return o;
      });

  // In the library, with constants the tool is not told (other values than any earlier set's).
  add("sealed7_library_screw", CaseKind::library_untold, "leg / sin(2πq/12.7 mm) (screw_phase; 10 mm assumed)",
      [](int seed) {
        // A grid of stops, 750 stops, 4 µm, no rotation columns.
        SynthesisOptions o = recording(seed, 750, 0.004);
        o.pattern = TrajectoryPattern::grid;
        o.record_rotation = false;
        // An inch screw (½ in lead, 12.7 mm) with a once-per-turn lead error of 11 µm.
        o.concealed = {concealed("lead_periodic", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 709, 1), 0.011,
                                 "amplitude_mm", "screw_phase", {periodic("q_mm", 12.7)}, {{"period_mm", 12.7}}, true)};
        return o;
      });
  add("sealed7_library_thermal", CaseKind::library_untold, "leg / temp_C lagged 3300 s (temperature)", [](int seed) {
    // Sweeps out and back, 950 stops, 5 µm.
    SynthesisOptions o = recording(seed, 950, 0.005);
    o.pattern = TrajectoryPattern::back_and_forth;
    // A screw whose heavy nut housing follows the frame's temperature sensor 55 min late: 9 µm per K of
    // the lagged rise.
    o.concealed = {concealed("thermal_growth", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 710, 1), 0.009,
                             "growth_mm_per_K", "temperature", {shaped("temperature_rise_K", SignalForm::lag, 3300.0)},
                             {{"time_constant_s", 3300.0}}, true)};
    return o;
  });

  // Two at once: a library thermal growth with temp_C on one leg and the knocked tripod (measurement).
  add("sealed7_combination_two", CaseKind::combination, "thermal_growth (leg) + frame y, step in time (measurement)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 650, 0.004);
        o.effects = {{"thermal_growth", drawn_legs(seed, 711, 1), 0.0035}};  // 3.5 µm per K
        o.concealed = {tripod_knocked()};
        return o;
      });
  // Three at once, at three sites: a library backlash (leg), the loose bar adjuster (geometry, another leg)
  // and the cable package's drag (platform).
  add("sealed7_combination_three", CaseKind::combination,
      "backlash (leg) + one bar length, tanh of the load (geometry) + ry, tanh of the last x move (platform)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 850, 0.0035);
        const std::vector<int> legs = drawn_legs(seed, 712, 2);
        o.effects = {{"backlash", {legs[0]}, 0.012}};  // a 12 µm dead band
        o.concealed = {loose_adjuster({legs[1]}), cable_drag()};
        return o;
      });

  // Clean: nothing hidden, 10 seeds of their own (711–720), stops and noise in another order than
  // SEALED3's to SEALED6's, the sweep and the grid on other seeds, three without rotation columns,
  // and two with a wider reach in x and y, a shorter one in z and a smaller rotation range
  // (±36 mm, ±30 mm, ±2°).
  add("sealed7_clean", CaseKind::clean, "nothing hidden (300–1000 stops, 3–8 µm)", [](int seed) {
    const int k = seed - 1;  // 0..9
    SynthesisOptions o = recording(10 + seed, 300 + (((k * 3 + 7) % 10) * 700) / 9,
                                   0.003 + 0.005 * ((k * 7 + 2) % 10) / 9.0);
    o.record_load = k % 3 != 0;
    o.record_temperature = k % 4 != 1;
    o.record_rotation = k != 3 && k != 6 && k != 9;
    if (k == 4 || k == 8) o.pattern = TrajectoryPattern::back_and_forth;
    if (k == 0 || k == 5) o.pattern = TrajectoryPattern::grid;
    if (k == 3 || k == 7) {
      o.half_range_xy_mm = 36.0;
      o.half_range_z_mm = 30.0;
      o.half_range_rotation_rad = 0.0349065850399;  // 2°
    }
    return o;
  }, 10);
  return c;
}

}  // namespace

const std::vector<DiscoveryCase>& sealed7_cases() {
  static const std::vector<DiscoveryCase> cases = make_sealed7_cases();
  return cases;
}

}  // namespace hexaglide::discovery
