#include "acceptance/discovery_sealed2_cases.hpp"

namespace hexaglide::discovery {
namespace {

SignalFactor bump(const std::string& signal, double centre, double half_width) {
  SignalFactor f = factor(signal, SignalForm::gaussian);
  f.centre = centre;
  f.scale = half_width;
  return f;
}

SignalFactor sine_with_drawn_phase(const std::string& signal, double period) { return periodic(signal, period); }

// A guide rail bolted onto a warped mounting face, bowed towards the machine's axis (its carriage runs
// on an arc of 7 m radius): the leg's base anchor moves radially by c·q², 63 µm at q = ±30 mm and
// 140 µm at the ends of the ±45 mm travel. Constant and linear parts would be an anchor offset and
// an axis tilt, which the geometric calibration absorbs; only the curvature is evidence, and a
// radial anchor move reaches the platform weakly, hence the size.
ConcealedEffect bowed_rail(std::vector<int> legs) {
  return concealed("bowed_guide_rail", SynthesisSite::geometry, "base_radial_mm", std::move(legs), 7e-5,
                   "mm_per_mm2", "joint", {factor("q_mm", SignalForm::square)});
}

std::vector<DiscoveryCase> make_sealed2_cases() {
  std::vector<DiscoveryCase> c;
  auto add = [&c](std::string name, CaseKind kind, std::string site_form, std::function<SynthesisOptions(int)> f) {
    c.push_back({std::move(name), kind, std::move(site_form), 5, std::move(f)});
  };

  // Out of the library, one at every site.
  add("sealed2_leg", CaseKind::out_of_library, "leg / direction × bump of q (direction)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    // A worn ball nut: the dead band is largest where the machine works most (about home, the middle
    // of the travel) and nearly gone towards the ends: −(b/2)·direction·exp(−(q/20 mm)²), b = 30 µm.
    o.concealed = {concealed("worn_nut_position_dependent_dead_band", SynthesisSite::leg, "joint_mm",
                             drawn_legs(seed, 201, 1), -0.015, "mm", "direction",
                             {factor("direction"), bump("q_mm", 0.0, 20.0)}, {{"half_width_mm", 20.0}})};
    return o;
  });
  add("sealed2_all_legs", CaseKind::out_of_library, "all_legs / q³ (joint)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    // Six screws ground in one batch share its cumulative lead deviation, an S-shaped curve along
    // the travel: δq = c·q³ on every leg, c = 3.5e-7 /mm² (32 µm at 45 mm).
    o.concealed = {concealed("batch_lead_deviation_cubic", SynthesisSite::all_legs, "joint_mm", {}, 3.5e-7, "mm_per_mm3",
                             "joint", {factor("q_mm", SignalForm::cube)})};
    return o;
  });
  add("sealed2_geometry", CaseKind::out_of_library, "geometry / base anchor radial with q² (joint)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    o.concealed = {bowed_rail(drawn_legs(seed, 203, 1))};
    return o;
  });
  add("sealed2_platform", CaseKind::out_of_library, "platform / rz only, sign of the commanded rz move (direction)",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        // Clearance in the spherical joints lets the platform turn about its z axis against the last
        // commanded turn: a torsional play of 2 × 200 µrad, no displacement of the platform origin.
        o.concealed = {concealed("platform_torsional_play", SynthesisSite::platform, "rz_rad", {}, -2e-4, "rad",
                                 "direction", {factor("pose_move_rz_rad", SignalForm::sign)})};
        return o;
      });
  add("sealed2_measurement", CaseKind::out_of_library, "measurement / frame z, sine of time (time)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    // The tracker's aluminium tripod breathes with the hall's air-conditioning cycle (15 min):
    // ±0.7 K on 1.5 m of aluminium (23e-6 /K), its frame rises and falls by 24 µm.
    o.concealed = {concealed("tripod_breathing_hvac_cycle", SynthesisSite::measurement, "frame_z_mm", {}, 0.024, "mm",
                             "time", {sine_with_drawn_phase("t_s", 900.0)}, {{"period_s", 900.0}})};
    return o;
  });

  // In the library, with constants the tool is not told (other values than the DEV cases').
  add("sealed2_library_screw", CaseKind::library_untold, "leg / sin(2πq/4 mm) (screw_phase; 10 mm assumed)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    // A 16 × 4 ball screw (lead 4 mm) with a once-per-turn lead error of 7 µm.
    o.concealed = {concealed("lead_periodic", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 206, 1), 0.007,
                             "amplitude_mm", "screw_phase", {periodic("q_mm", 4.0)}, {{"period_mm", 4.0}}, true)};
    return o;
  });
  add("sealed2_library_thermal", CaseKind::library_untold, "leg / 1 − exp(−t/600 s), no temp_C (time)", [](int seed) {
    SynthesisOptions o = base_options(seed);
    o.record_temperature = false;
    // A screw whose nut and bearings warm quickly (a small, fast-running drive): 20 µm with a 10 min
    // time constant, no temperature sensor. Most of it is reached within the first 100 stops and
    // looks like a joint zero afterwards; the evidence is the early rise.
    o.concealed = {concealed("thermal_growth", SynthesisSite::leg, "joint_mm", drawn_legs(seed, 207, 1), 0.020,
                             "growth_mm", "time", {shaped("t_s", SignalForm::saturating, 600.0)},
                             {{"time_constant_s", 600.0}}, true)};
    return o;
  });

  // Two at once: a library backlash on one leg and a bowed rail (geometry) under another.
  add("sealed2_combination", CaseKind::combination, "backlash (leg) + base anchor radial with q² (geometry)",
      [](int seed) {
        SynthesisOptions o = base_options(seed);
        const std::vector<int> legs = drawn_legs(seed, 208, 2);
        o.effects = {{"backlash", {legs[0]}, 0.025}};
        o.concealed = {bowed_rail({legs[1]})};
        return o;
      });
  return c;
}

}  // namespace

const std::vector<DiscoveryCase>& sealed2_cases() {
  static const std::vector<DiscoveryCase> cases = make_sealed2_cases();
  return cases;
}

}  // namespace hexaglide::discovery
