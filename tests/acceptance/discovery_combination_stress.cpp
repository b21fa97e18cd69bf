#include "acceptance/discovery_combination_stress.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "acceptance/discovery_sealed2_cases.hpp"
#include "acceptance/discovery_sealed3_cases.hpp"
#include "acceptance/discovery_sealed4_cases.hpp"
#include "acceptance/discovery_sealed5_cases.hpp"
#include "acceptance/discovery_sealed6_cases.hpp"
#include "acceptance/discovery_sealed7_cases.hpp"
#include "acceptance/discovery_sealed8_cases.hpp"
#include "acceptance/discovery_sealed9_cases.hpp"
#include "acceptance/discovery_sealed_cases.hpp"
#include "acceptance/discovery_synthesis_check.hpp"

namespace hexaglide::discovery {
namespace {

// splitmix64: the same draws on every platform (std::uniform_int_distribution is not).
struct Draws {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  size_t below(size_t n) { return static_cast<size_t>(next() % n); }
};

std::set<std::string> library_names(const SynthesisOptions& o) {
  std::set<std::string> names;
  for (const HiddenEffect& e : o.effects) names.insert(e.effect);
  for (const ConcealedEffect& e : o.concealed) {
    if (e.library) names.insert(e.effect);
  }
  return names;
}

bool intersects(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  return std::any_of(a.begin(), a.end(), [&b](const std::string& s) { return std::find(b.begin(), b.end(), s) != b.end(); });
}
bool intersects(const std::vector<int>& a, const std::vector<int>& b) {
  return std::any_of(a.begin(), a.end(), [&b](int s) { return std::find(b.begin(), b.end(), s) != b.end(); });
}
bool intersects(const std::set<std::string>& a, const std::set<std::string>& b) {
  return std::any_of(a.begin(), a.end(), [&b](const std::string& s) { return b.count(s) > 0; });
}

// Every effect a member brings is in the combined recording as the synthesis check requires
// (signature above 1.5 × the noise and above 1.2 × the noise beyond any geometry): a step at stop
// 520 in a first member's 350 stops, or a load effect in a recording without payload changes, is not.
bool member_visible(const SynthesisOptions& combined, size_t effects_from, size_t concealed_from) {
  auto visible = [&combined](const SynthesisOptions& without) {
    const Signature s = signature_over_noise(combined, without);
    return s.rms > kSignatureOverNoise && s.beyond_geometry > kBeyondGeometryOverNoise;
  };
  for (size_t e = effects_from; e < combined.effects.size(); ++e) {
    SynthesisOptions without = combined;
    without.effects.erase(without.effects.begin() + static_cast<long>(e));
    if (!visible(without)) return false;
  }
  for (size_t e = concealed_from; e < combined.concealed.size(); ++e) {
    SynthesisOptions without = combined;
    without.concealed.erase(without.concealed.begin() + static_cast<long>(e));
    if (!visible(without)) return false;
  }
  return true;
}

std::vector<DiscoveryCase> make_stress_cases() {
  const std::vector<StressMember> pool =
      stress_pool({&dev_cases(), &sealed_cases(), &sealed2_cases(), &sealed3_cases(), &sealed4_cases(), &sealed5_cases(),
                   &sealed6_cases(), &sealed7_cases(), &sealed8_cases(), &sealed9_cases()});
  Draws draws{kStressGeneratorSeed};
  std::vector<DiscoveryCase> cases;
  for (int k = 0; k < kStressCases; ++k) {
    std::vector<StressMember> members = {pool[draws.below(pool.size())]};
    SynthesisOptions combined = combined_recording(members);
    // The members after the first, drawn in turn. Never a second member of the same case, never a
    // library effect twice (the scorer could not tell which finding is which). For the first 100
    // draws a candidate must also act at sites none of the chosen members acts at and on legs none
    // of them acts on; for the next 100 it may share a site but not a leg; after that it may share a
    // leg: then both effects act on that leg, summed at their sites, and each is scored on its own
    // (a library effect still needs its legs and size; an out-of-library one discovered or flagged).
    // Every effect of the draw, and every effect of the members before it (a recorded column the draw
    // brings changes what the geometry can absorb), must stay visible in the combined recording.
    while (static_cast<int>(members.size()) < stress_effect_count(k)) {
      bool added = false;
      for (int attempt = 0; attempt < 300 && !added; ++attempt) {
        const StressMember candidate = pool[draws.below(pool.size())];
        const SynthesisOptions own = candidate.source->machine(candidate.seed);
        bool ok = std::none_of(members.begin(), members.end(),
                               [&candidate](const StressMember& m) { return m.source == candidate.source; }) &&
                  !intersects(library_names(own), library_names(combined));
        if (ok && attempt < 100) ok = !intersects(member_sites(own), member_sites(combined));
        if (ok && attempt < 200) ok = !intersects(member_legs(own), member_legs(combined));
        if (!ok) continue;
        std::vector<StressMember> trial = members;
        trial.push_back(candidate);
        const SynthesisOptions trial_options = combined_recording(trial);
        if (!member_visible(trial_options, 0, 0)) continue;
        members = std::move(trial);
        combined = trial_options;
        added = true;
      }
      if (!added) throw std::logic_error("combination stress: no member could be drawn for case " + std::to_string(k));
    }
    char name[64];
    std::snprintf(name, sizeof name, "stress_%s_%02d_%s", stress_is_tuning(k) ? "tune" : "held", k,
                  members.size() == 3 ? "three" : "two");
    std::string site_form;
    for (const StressMember& m : members) {
      site_form += (site_form.empty() ? "" : " + ") + m.source->name + "#" + std::to_string(m.seed);
    }
    cases.push_back({name, CaseKind::combination, site_form, 1,
                     [members](int) { return combined_recording(members); }});
  }
  return cases;
}

}  // namespace

SynthesisOptions combined_recording(const std::vector<StressMember>& members) {
  if (members.empty()) throw std::invalid_argument("combined_recording: no member");
  SynthesisOptions o = members.front().source->machine(members.front().seed);
  // A library-untold member is scored in its own recording's columns: the library's thermal_growth
  // reads temp_C when there is one and the time otherwise, so a warm-up told without temp_C stays
  // without it (its truth's size is in the time form's units); likewise the load.
  bool keep_without_temperature = false, keep_without_load = false;
  for (const StressMember& m : members) {
    const SynthesisOptions own = m.source->machine(m.seed);
    if (m.source->kind != CaseKind::library_untold) continue;
    keep_without_temperature = keep_without_temperature || !own.record_temperature;
    keep_without_load = keep_without_load || !own.record_load;
  }
  for (size_t m = 1; m < members.size(); ++m) {
    const SynthesisOptions other = members[m].source->machine(members[m].seed);
    o.effects.insert(o.effects.end(), other.effects.begin(), other.effects.end());
    o.concealed.insert(o.concealed.end(), other.concealed.begin(), other.concealed.end());
    o.record_temperature = o.record_temperature || other.record_temperature;
    o.record_load = o.record_load || other.record_load;
    o.record_rotation = o.record_rotation || other.record_rotation;
  }
  if (keep_without_temperature) o.record_temperature = false;
  if (keep_without_load) o.record_load = false;
  return o;
}

std::vector<StressMember> stress_pool(const std::vector<const std::vector<DiscoveryCase>*>& sets) {
  std::vector<StressMember> pool;
  for (const std::vector<DiscoveryCase>* set : sets) {
    for (const DiscoveryCase& c : *set) {
      if (c.kind != CaseKind::out_of_library && c.kind != CaseKind::library_untold) continue;
      for (int seed = 1; seed <= c.seeds; ++seed) pool.push_back({&c, seed});
    }
  }
  return pool;
}

std::vector<std::string> member_sites(const SynthesisOptions& o) {
  std::vector<std::string> sites;
  auto add = [&sites](const std::string& s) {
    if (std::find(sites.begin(), sites.end(), s) == sites.end()) sites.push_back(s);
  };
  if (!o.effects.empty()) add("leg");
  for (const ConcealedEffect& e : o.concealed) add(to_string(e.site));
  return sites;
}

std::vector<int> member_legs(const SynthesisOptions& o) {
  std::vector<int> legs;
  auto add = [&legs](int leg) {
    if (std::find(legs.begin(), legs.end(), leg) == legs.end()) legs.push_back(leg);
  };
  for (const HiddenEffect& e : o.effects) {
    for (int leg : e.legs) add(leg);
  }
  for (const ConcealedEffect& e : o.concealed) {
    if (e.site != SynthesisSite::leg && e.site != SynthesisSite::geometry) continue;
    for (int leg : e.legs) add(leg);
  }
  std::sort(legs.begin(), legs.end());
  return legs;
}

const std::vector<DiscoveryCase>& combination_stress_cases() {
  static const std::vector<DiscoveryCase> cases = make_stress_cases();
  return cases;
}

}  // namespace hexaglide::discovery
