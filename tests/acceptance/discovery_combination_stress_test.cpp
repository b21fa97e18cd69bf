// The combination stress set's construction rules (discovery_combination_stress.hpp).
#include "acceptance/discovery_combination_stress.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace hexaglide;
using namespace hexaglide::discovery;

namespace {

DiscoveryCase made(const std::string& name, CaseKind kind, std::function<SynthesisOptions(int)> machine) {
  return {name, kind, "", 2, std::move(machine)};
}

ConcealedEffect on_leg(const std::string& name, int leg, bool library = false) {
  return concealed(name, SynthesisSite::leg, "joint_mm", {leg}, 0.01, "mm", "joint", {factor("q_mm")}, {}, library);
}

}  // namespace

TEST(CombinationStress, TheFirstMembersConditionsAndEveryMembersEffects) {
  const DiscoveryCase a = made("a", CaseKind::out_of_library, [](int seed) {
    SynthesisOptions o = base_options(seed);
    o.stops = 300;
    o.record_temperature = false;
    o.concealed = {on_leg("a_effect", 1)};
    return o;
  });
  const DiscoveryCase b = made("b", CaseKind::out_of_library, [](int seed) {
    SynthesisOptions o = base_options(100 + seed);
    o.stops = 900;
    o.position_noise_mm = 0.003;
    o.effects = {{"backlash", {4}, 0.01}};
    o.concealed = {concealed("b_effect", SynthesisSite::platform, "rx_rad", {}, 1e-4, "rad", "pose", {factor("t_s")})};
    return o;
  });
  const SynthesisOptions o = combined_recording({{&a, 2}, {&b, 1}});
  EXPECT_EQ(o.stops, 300);
  EXPECT_EQ(o.seed, 2u);
  EXPECT_DOUBLE_EQ(o.position_noise_mm, a.machine(2).position_noise_mm);
  ASSERT_EQ(o.concealed.size(), 2u);
  EXPECT_EQ(o.concealed[0].effect, "a_effect");
  EXPECT_EQ(o.concealed[1].effect, "b_effect");
  ASSERT_EQ(o.effects.size(), 1u);
  EXPECT_EQ(o.effects[0].effect, "backlash");
  EXPECT_TRUE(o.record_temperature);  // b's recording has temp_C
  EXPECT_EQ(member_sites(o), (std::vector<std::string>{"leg", "platform"}));
  EXPECT_EQ(member_legs(o), (std::vector<int>{1, 4}));  // the platform effect names no leg
}

TEST(CombinationStress, AColumnALibraryUntoldMembersRecordingLacksStaysAbsent) {
  const DiscoveryCase warm = made("warm", CaseKind::library_untold, [](int seed) {
    SynthesisOptions o = base_options(seed);
    o.record_temperature = false;
    o.concealed = {on_leg("thermal_growth", 2, true)};
    return o;
  });
  const DiscoveryCase other = made("other", CaseKind::out_of_library, [](int seed) {
    SynthesisOptions o = base_options(seed);
    o.record_load = false;
    o.concealed = {on_leg("o_effect", 5)};
    return o;
  });
  EXPECT_FALSE(combined_recording({{&other, 1}, {&warm, 1}}).record_temperature);
  EXPECT_FALSE(combined_recording({{&warm, 1}, {&other, 1}}).record_temperature);
  // An out-of-library member's missing column is recorded when another member has it.
  EXPECT_TRUE(combined_recording({{&other, 1}, {&warm, 1}}).record_load);
}

TEST(CombinationStress, SixtyCasesSplitInTwoHalvesByTheFixedRule) {
  const std::vector<DiscoveryCase>& cases = combination_stress_cases();
  ASSERT_EQ(static_cast<int>(cases.size()), kStressCases);
  int three[2] = {0, 0}, two[2] = {0, 0};
  for (int k = 0; k < kStressCases; ++k) {
    const DiscoveryCase& c = cases[k];
    EXPECT_EQ(c.kind, CaseKind::combination);
    EXPECT_EQ(c.seeds, 1);
    const bool tuning = stress_is_tuning(k);
    EXPECT_EQ(c.name.rfind(tuning ? "stress_tune_" : "stress_held_", 0), 0u) << c.name;
    const int count = stress_effect_count(k);
    (count == 3 ? three : two)[tuning ? 0 : 1] += 1;
    // One member per case named in site_form, each from another pool case, and at least one effect each.
    std::set<std::string> members;
    size_t from = 0;
    for (size_t plus = c.site_form.find(" + "); ; plus = c.site_form.find(" + ", from)) {
      const std::string m = c.site_form.substr(from, plus == std::string::npos ? std::string::npos : plus - from);
      members.insert(m.substr(0, m.find('#')));
      if (plus == std::string::npos) break;
      from = plus + 3;
    }
    EXPECT_EQ(static_cast<int>(members.size()), count) << c.site_form;
    const SynthesisOptions o = c.machine(1);
    EXPECT_GE(static_cast<int>(o.effects.size() + o.concealed.size()), count) << c.name;
  }
  EXPECT_EQ(three[0], 20);
  EXPECT_EQ(three[1], 20);
  EXPECT_EQ(two[0], 10);
  EXPECT_EQ(two[1], 10);
}
