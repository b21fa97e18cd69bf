// The fourth SEALED blind scores of issue 12 (not built by default; ctest runs only --check-synthesis; the
// coordinator builds and runs it once, after the merge):
//   build/tests/discovery_sealed4_scores                   diagnose every sealed4 case, print the table
//   build/tests/discovery_sealed4_scores --check-synthesis   only check that each case's effects are in
//                                                            its recording (no diagnosis is run)
// Exit 0 when the criteria are met (or the synthesis check passes), 1 otherwise.
#include <cstdio>
#include <cstring>

#include "acceptance/discovery_proof_scoring.hpp"
#include "acceptance/discovery_sealed4_cases.hpp"
#include "acceptance/discovery_synthesis_check.hpp"

using namespace hexaglide;
using namespace hexaglide::discovery;

int main(int argc, char** argv) {
  const std::vector<DiscoveryCase>& cases = sealed4_cases();
  if (argc > 1 && std::strcmp(argv[1], "--check-synthesis") == 0) return check_synthesis(cases);
  if (argc > 1) {
    std::fprintf(stderr, "usage: discovery_sealed4_scores [--check-synthesis]\n");
    return 2;
  }
  const std::vector<RunScore> scores = run_cases(cases, HEXAGLIDE_CLI_PATH);
  std::printf("\nSEALED4 blind scores\n\n%s\n", score_table(cases, scores).c_str());
  const std::vector<std::string> unmet = unmet_criteria(cases, scores);
  for (const std::string& u : unmet) std::printf("unmet: %s\n", u.c_str());
  if (unmet.empty()) std::printf("all criteria met\n");
  return unmet.empty() ? 0 : 1;
}
