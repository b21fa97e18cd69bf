#include "acceptance/discovery_sealed_main.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "acceptance/discovery_proof_scoring.hpp"
#include "acceptance/discovery_synthesis_check.hpp"

namespace hexaglide::discovery {

int sealed_scores_main(int argc, char** argv, const std::vector<DiscoveryCase>& all_cases, const char* program,
                       const char* title, const char* cli_path) {
  if (argc > 1 && std::strcmp(argv[1], "--check-synthesis") == 0) return check_synthesis(all_cases);
  if (argc > 1) {
    std::fprintf(stderr, "usage: %s [--check-synthesis]\n", program);
    return 2;
  }
  // HEXAGLIDE_DISCOVERY_CASES=substr: only the cases whose name contains it (as for DEV).
  const char* filter = std::getenv("HEXAGLIDE_DISCOVERY_CASES");
  std::vector<DiscoveryCase> selected;
  for (const DiscoveryCase& c : all_cases) {
    if (!filter || c.name.find(filter) != std::string::npos) selected.push_back(c);
  }
  const std::vector<DiscoveryCase>& cases = selected;
  const std::vector<RunScore> scores = run_cases(cases, cli_path);
  std::printf("\n%s blind scores\n\n%s\n", title, score_table(cases, scores).c_str());
  const std::vector<std::string> unmet = unmet_criteria(cases, scores);
  for (const std::string& u : unmet) std::printf("unmet: %s\n", u.c_str());
  if (unmet.empty()) std::printf("all criteria met\n");
  return unmet.empty() ? 0 : 1;
}

}  // namespace hexaglide::discovery
