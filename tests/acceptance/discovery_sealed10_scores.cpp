// The tenth SEALED blind scores of issue 12 (not built by default; ctest runs only --check-synthesis; the
// coordinator builds and runs it once, after the merge):
//   build/tests/discovery_sealed10_scores                    diagnose every sealed10 case, print the table
//   build/tests/discovery_sealed10_scores --check-synthesis   only check that each case's effects are in
//                                                             its recording (no diagnosis is run)
// Exit 0 when the criteria are met (or the synthesis check passes), 1 otherwise.
#include "acceptance/discovery_sealed10_cases.hpp"
#include "acceptance/discovery_sealed_main.hpp"

int main(int argc, char** argv) {
  return hexaglide::discovery::sealed_scores_main(argc, argv, hexaglide::discovery::sealed10_cases(),
                                                  "discovery_sealed10_scores", "SEALED10", HEXAGLIDE_CLI_PATH);
}
