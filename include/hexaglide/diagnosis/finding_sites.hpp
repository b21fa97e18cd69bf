// The site of every discovered finding: its response refitted at every other site of the chain.
#pragma once

#include <vector>

#include "hexaglide/diagnosis/effect_selection.hpp"

namespace hexaglide {

// For every kept discovered term (not a geometry term), its scalar response (term_response_series:
// the same function of the same signal with its constants and fitted coefficients) is read at
// every other site that can carry it (every_site_readings: each leg, all legs, each platform axis,
// each instrument frame axis, the bar length and platform joint of each leg involved). The readings
// are screened at the linearisation of the model without the term (the residual each explains),
// the best kMaxSiteReadings refitted in the term's place and, with the kept term, decided on the
// held-out stops by the site decision's rule (decide_site: the lowest held-out RMS; a reading it
// does not beat significantly, paired z below rival_min_heldout_z or within 0.5 % of its RMS, is
// tied with it; among tied readings the fewer parameters, coefficients and the constants that
// shaped the series; at equal parameters the kept term stays, and among readings tied with the
// winner at its count one at the kept term's own site is preferred). A reading that wins replaces the
// term in `selection` (its effect is kept in selection.owned). Returned, per decided term: a note
// when the winner changed or when a reading at another site is tied with it (site_distinguishable
// false, that site named as the runner-up, the evidence "indistinguishable on these stops"); the
// evidence lists the held-out RMS and paired z of every refitted reading.
constexpr int kMaxSiteReadings = 4;
std::vector<RivalReading> decide_finding_sites(CalibrationProblem& problem, SelectionResult& selection,
                                               const std::vector<int>& training, const std::vector<int>& heldout,
                                               const SelectionOptions& options);

}  // namespace hexaglide
