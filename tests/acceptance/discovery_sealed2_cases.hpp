// The second SEALED set of issue 12: a fresh, once-only blind measurement of the discovery method
// (the estimator's helper does not open this file or its .cpp). Run once, at the end, by
// build/tests/discovery_sealed2_scores.
#pragma once

#include <vector>

#include "acceptance/discovery_cases.hpp"

namespace hexaglide::discovery {

const std::vector<DiscoveryCase>& sealed2_cases();

}  // namespace hexaglide::discovery
