#include "acceptance/discovery_sealed3_cases.hpp"

namespace hexaglide::discovery {
namespace {

// The recording conditions of a case: its own seeds (not the DEV ones), number of stops and noise.
// The rotation noise stays the 6-DoF probe's 5e-5 rad.
SynthesisOptions recording(int seed, int stops, double noise_mm) {
  SynthesisOptions o = base_options(300 + seed);
  o.stops = stops;
  o.position_noise_mm = noise_mm;
  return o;
}

SignalFactor from(const std::string& signal, SignalForm form, double threshold) {
  SignalFactor f = factor(signal, form);
  f.threshold = threshold;
  return f;
}

// The clamp hub coupling one motor to its screw slips once, in a high-torque reversal: from then on the
// leg's joint reads 0.36° of screw turn (10 µm at the 10 mm lead) more than the nut has moved.
ConcealedEffect coupling_slip(std::vector<int> legs, double t_slip_s) {
  return concealed("coupling_slip", SynthesisSite::leg, "joint_mm", std::move(legs), 0.010, "mm", "time",
                   {from("t_s", SignalForm::step, t_slip_s)}, {{"slip_time_s", t_slip_s}});
}

// The grease in the six ball nuts and guides is cold and stiff at the start: the drives' friction,
// and with it their wind-up against the direction of motion, is larger and fades as the machine runs
// warm: −A·direction·exp(−t/τ), A = 14 µm (a 28 µm reversal error at the start), τ = 40 min.
ConcealedEffect cold_grease_windup() {
  return concealed("cold_grease_windup", SynthesisSite::all_legs, "joint_mm", {}, -0.014, "mm", "direction",
                   {factor("direction"), shaped("t_s", SignalForm::decay, 2400.0)}, {{"time_constant_s", 2400.0}});
}

// Clearance in the six platform ball joints (worn sockets, 2 × 15 µm larger than the balls): the drag
// of the last move in x leaves every ball against the trailing side of its socket, so the platform's
// joint centres sit 15 µm behind that move in the platform's x.
ConcealedEffect ball_joint_clearance() {
  SignalFactor last_move = factor("pose_move_x_mm", SignalForm::sign);
  return concealed("platform_ball_joint_clearance", SynthesisSite::geometry, "platform_joint_x_mm", {}, -0.015, "mm",
                   "direction", {last_move}, {{"clearance_mm", 0.030}});
}

// A payload of up to 250 N sits on a fixture 200 mm above the platform's joint plane; once the platform
// tilts about its y axis the weight acts with a lever of 200 mm·ry and the platform's tilt stiffness
// (plastic-lined ball joints and bars, 4 kN·m/rad) lets it tilt further: Δry = c·load·ry,
// c = 200 mm / 4e6 N·mm/rad = 5e-5 per N (650 µrad at 250 N and 3°).
ConcealedEffect payload_tilt() {
  return concealed("payload_tilt_under_moment", SynthesisSite::platform, "ry_rad", {}, 5e-5, "rad_per_N_rad", "load",
                   {factor("load_N"), factor("pose_ry_rad")}, {{"lever_mm", 200.0}});
}

// The laser tracker is switched on with the machine; while it warms up (its head, its beam steering and
// its distance meter) its readings drift along its line of sight, here the y axis: 40 µm that settle
// with a 20 min time constant.
ConcealedEffect tracker_warmup() {
  return concealed("tracker_warmup_drift", SynthesisSite::measurement, "frame_y_mm", {}, 0.040, "mm", "time",
                   {shaped("t_s", SignalForm::saturating, 1200.0)}, {{"time_constant_s", 1200.0}});
}

std::vector<DiscoveryCase> make_sealed3_cases() {
  std::vector<DiscoveryCase> c;
  auto add = [&c](std::string name, CaseKind kind, std::string site_form, std::function<SynthesisOptions(int)> f,
                  int seeds = 5) { c.push_back({std::move(name), kind, std::move(site_form), seeds, std::move(f)}); };

  // Out of the library: two at the leg, two on all legs, one each at the geometry and the platform,
  // two at the measurement.
  add("sealed3_leg_slip", CaseKind::out_of_library, "leg / step in time (time)", [](int seed) {
    // A three-axis tracker (no rotation columns) and no temperature sensor; 600 stops, 4 µm.
    SynthesisOptions o = recording(seed, 600, 0.004);
    o.record_rotation = false;
    o.record_temperature = false;
    o.concealed = {coupling_slip(drawn_legs(seed, 301, 1), 2700.0)};
    return o;
  });
  add("sealed3_leg_friction_load", CaseKind::out_of_library, "leg / direction × load (direction)", [](int seed) {
    SynthesisOptions o = recording(seed, 400, 0.006);
    // A carriage on plain-bearing guides: the bar presses it against its guide in proportion to the
    // payload, the friction grows with it and the drive (2.5 N/µm) winds up against the motion by
    // friction / stiffness: −c·direction·load, c = 6e-5 mm/N (a 30 µm reversal error at 250 N, none
    // without a payload).
    o.concealed = {concealed("load_dependent_friction_windup", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 302, 1),
                             -6e-5, "mm_per_N", "direction", {factor("direction"), factor("load_N")})};
    return o;
  });
  add("sealed3_all_legs_grease", CaseKind::out_of_library, "all_legs / direction × exp(−t/τ) (direction)", [](int seed) {
    // A calibration run without a payload (no load_N column); 700 stops, 5 µm.
    SynthesisOptions o = recording(seed, 700, 0.005);
    o.record_load = false;
    o.concealed = {cold_grease_windup()};
    return o;
  });
  add("sealed3_all_legs_lead", CaseKind::out_of_library, "all_legs / q² (joint)", [](int seed) {
    // Sweeps out and back along segments; 350 stops, 3 µm.
    SynthesisOptions o = recording(seed, 350, 0.003);
    o.pattern = TrajectoryPattern::back_and_forth;
    // Six rolled (C10-class) screws from one batch, rolled by dies whose pitch grew as they warmed
    // over each screw: a progressive lead error common to all six, δq = c·q², c = 2.5e-5 /mm
    // (23 µm at 30 mm, 51 µm at 45 mm).
    o.concealed = {concealed("batch_progressive_lead", SynthesisSite::all_legs, "joint_mm", {}, 2.5e-5, "mm_per_mm2",
                             "joint", {factor("q_mm", SignalForm::square)})};
    return o;
  });
  add("sealed3_geometry", CaseKind::out_of_library, "geometry / platform joints in x, sign of the last x move (direction)",
      [](int seed) {
        // A grid of stops in serpentine order, each pass at a new rotation; 1000 stops, 4 µm.
        SynthesisOptions o = recording(seed, 1000, 0.004);
        o.pattern = TrajectoryPattern::grid;
        o.concealed = {ball_joint_clearance()};
        return o;
      });
  add("sealed3_platform", CaseKind::out_of_library, "platform / ry with load × ry (load)", [](int seed) {
    SynthesisOptions o = recording(seed, 700, 0.0045);
    o.concealed = {payload_tilt()};
    return o;
  });
  add("sealed3_measurement_warmup", CaseKind::out_of_library, "measurement / frame y, 1 − exp(−t/τ) (time)", [](int seed) {
    // A short run of 300 stops (about 50 min), 4 µm, no temperature sensor.
    SynthesisOptions o = recording(seed, 300, 0.004);
    o.record_temperature = false;
    o.concealed = {tracker_warmup()};
    return o;
  });
  add("sealed3_measurement_reacquired", CaseKind::out_of_library, "measurement / frame x, step at a stop (order)",
      [](int seed) {
        // 900 stops, 5 µm, no payload.
        SynthesisOptions o = recording(seed, 900, 0.005);
        o.record_load = false;
        // The beam was broken at stop 487 and the tracker re-initialised its distance at its home
        // (bird-bath) position, which had warmed since: its zero came back 30 µm off along its line of
        // sight, the x axis.
        o.concealed = {concealed("tracker_beam_reacquired", SynthesisSite::measurement, "frame_x_mm", {}, 0.030, "mm",
                                 "order", {from("stop_index", SignalForm::step, 487.0)}, {{"from_stop", 487.0}})};
        return o;
      });

  // In the library, with constants the tool is not told (other values than any earlier set's).
  add("sealed3_library_screw", CaseKind::library_untold, "leg / sin(2πq/20 mm) (screw_phase; 10 mm assumed)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 450, 0.0035);
        // A high-lead 20 × 20 ball screw (20 mm lead) with a once-per-turn lead error of 6 µm.
        o.concealed = {concealed("lead_periodic", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 309, 1), 0.006,
                                 "amplitude_mm", "screw_phase", {periodic("q_mm", 20.0)}, {{"period_mm", 20.0}}, true)};
        return o;
      });
  add("sealed3_library_thermal", CaseKind::library_untold, "leg / 1 − exp(−t/2700 s), no temp_C (time)", [](int seed) {
    // 950 stops, 8 µm (the tracker far from the machine).
    SynthesisOptions o = recording(seed, 950, 0.008);
    o.record_temperature = false;
    // A large screw in a massive nut housing warms slowly: 25 µm with a 45 min time constant, no
    // temperature sensor.
    o.concealed = {concealed("thermal_growth", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 310, 1), 0.025,
                             "growth_mm", "time", {shaped("t_s", SignalForm::saturating, 2700.0)},
                             {{"time_constant_s", 2700.0}}, true)};
    return o;
  });

  // Two at once: a library compliance on one leg and the platform ball-joint clearance (geometry).
  add("sealed3_combination_two", CaseKind::combination, "compliance (leg) + platform joints in x with the last x move (geometry)",
      [](int seed) {
        SynthesisOptions o = recording(seed, 650, 0.004);
        o.effects = {{"compliance", drawn_legs(seed, 311, 1), 3e-4}};  // a drive of 3.3 N/µm
        o.concealed = {ball_joint_clearance()};
        return o;
      });
  // Three at once, at three sites: a library backlash (leg), the payload tilt (platform) and the
  // tracker's warm-up (measurement).
  add("sealed3_combination_three", CaseKind::combination,
      "backlash (leg) + ry with load × ry (platform) + frame y warm-up (measurement)", [](int seed) {
        SynthesisOptions o = recording(seed, 450, 0.004);
        o.effects = {{"backlash", drawn_legs(seed, 312, 1), 0.018}};
        o.concealed = {payload_tilt(), tracker_warmup()};
        return o;
      });

  // Clean: nothing hidden, 10 seeds of their own, each with other conditions (300–1000 stops,
  // 3–8 µm, some without load_N or temp_C, one without rotation columns).
  add("sealed3_clean", CaseKind::clean, "nothing hidden (300–1000 stops, 3–8 µm)", [](int seed) {
    const int k = seed - 1;  // 0..9
    SynthesisOptions o = recording(100 + seed, 300 + (k * 700) / 9, 0.003 + 0.005 * ((k * 7) % 10) / 9.0);
    o.record_load = k % 3 != 1;
    o.record_temperature = k % 4 != 2;
    o.record_rotation = k != 6;
    if (k == 4) o.pattern = TrajectoryPattern::back_and_forth;
    if (k == 8) o.pattern = TrajectoryPattern::grid;
    return o;
  }, 10);
  return c;
}

}  // namespace

const std::vector<DiscoveryCase>& sealed3_cases() {
  static const std::vector<DiscoveryCase> cases = make_sealed3_cases();
  return cases;
}

}  // namespace hexaglide::discovery
