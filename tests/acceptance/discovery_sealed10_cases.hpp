// The tenth SEALED set of issue 12: a fresh, once-only blind measurement of the discovery method
// (the estimator's helpers do not open this file or its .cpp). Run once, at the end, by
// build/tests/discovery_sealed10_scores.
#pragma once

#include <vector>

#include "acceptance/discovery_cases.hpp"

namespace hexaglide::discovery {

const std::vector<DiscoveryCase>& sealed10_cases();

}  // namespace hexaglide::discovery
