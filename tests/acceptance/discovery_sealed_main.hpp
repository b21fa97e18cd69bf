// The command line of a sealed set's scores executable (discovery_sealed{2,3,4,5,6,7,8,9,10}_scores):
//   PROGRAM                    diagnose every case of the set with the CLI, print the table
//                              (HEXAGLIDE_DISCOVERY_CASES=substr: only the cases whose name contains it)
//   PROGRAM --check-synthesis  only check that each case's effects are in its recording (no diagnosis)
// Exit 0 when the criteria are met (or the synthesis check passes), 1 otherwise, 2 on a
// wrong argument.
#pragma once

#include <vector>

#include "acceptance/discovery_cases.hpp"

namespace hexaglide::discovery {

int sealed_scores_main(int argc, char** argv, const std::vector<DiscoveryCase>& cases, const char* program,
                       const char* title, const char* cli_path);

}  // namespace hexaglide::discovery
