// The combination STRESS set of issue 12 (development data, never sealed): many two- and
// three-effect recordings drawn deterministically from the pool of every out-of-library and
// library-untold case (and seed) of DEV and SEALED..SEALED9, so that a mechanism for several effects
// at once is judged on 60 combinations instead of one per set. Run by
// build/tests/discovery_combination_stress_scores (HEXAGLIDE_DISCOVERY_CASES=stress_tune for the
// tuning half, =stress_held for the held-out half).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "acceptance/discovery_cases.hpp"

namespace hexaglide::discovery {

// One member of a stress case: a pool case and one of its seeds.
struct StressMember {
  const DiscoveryCase* source = nullptr;
  int seed = 1;
};

// The recording of several members at once: the first member's recording conditions (its seed's
// stops, pattern, noise, geometric errors, ranges and random seed), with every other member's library
// `effects` and `concealed` effects appended; temp_C, load_N and the rotation columns are recorded
// when any member's own recording has them, except that a column a library-untold member's own
// recording lacks stays absent (the library form it is scored in depends on that column).
SynthesisOptions combined_recording(const std::vector<StressMember>& members);

// The pool: every (case, seed) of kind out_of_library or library_untold in `sets`, in order.
std::vector<StressMember> stress_pool(const std::vector<const std::vector<DiscoveryCase>*>& sets);

// The sites of a member's effects ("leg" for a library `effects` entry) and the legs its leg and
// per-leg geometry effects act on (all_legs, platform, measurement and all-six geometry effects name none).
std::vector<std::string> member_sites(const SynthesisOptions& o);
std::vector<int> member_legs(const SynthesisOptions& o);

// The fixed generator seed and the fixed split rule: case k (0-based) has 2 effects when k % 3 == 2,
// else 3; it is in the TUNING half when (k / 3) % 2 == 0, else in the HELD-OUT half.
constexpr std::uint64_t kStressGeneratorSeed = 0x13C0'FFEEull;
constexpr int kStressCases = 60;
inline int stress_effect_count(int k) { return k % 3 == 2 ? 2 : 3; }
inline bool stress_is_tuning(int k) { return (k / 3) % 2 == 0; }

// The 60 stress cases (kind combination, 1 seed each), named stress_tune_NN_{two,three} and
// stress_held_NN_{two,three}; each case's site_form lists its members as "case#seed".
const std::vector<DiscoveryCase>& combination_stress_cases();

}  // namespace hexaglide::discovery
