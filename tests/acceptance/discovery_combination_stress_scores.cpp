// The combination STRESS set of issue 12 (development data; not built by default; ctest runs only
// --check-synthesis):
//   build/tests/discovery_combination_stress_scores                      diagnose every stress case
//   HEXAGLIDE_DISCOVERY_CASES=stress_tune build/tests/discovery_combination_stress_scores   the tuning half
//   HEXAGLIDE_DISCOVERY_CASES=stress_held build/tests/discovery_combination_stress_scores   the held-out half
//   build/tests/discovery_combination_stress_scores --check-synthesis    only check each case's effects
// Exit 0 when the criteria are met (or the synthesis check passes), 1 otherwise.
#include "acceptance/discovery_combination_stress.hpp"
#include "acceptance/discovery_sealed_main.hpp"

int main(int argc, char** argv) {
  return hexaglide::discovery::sealed_scores_main(argc, argv, hexaglide::discovery::combination_stress_cases(),
                                                  "discovery_combination_stress_scores", "COMBINATION STRESS",
                                                  HEXAGLIDE_CLI_PATH);
}
