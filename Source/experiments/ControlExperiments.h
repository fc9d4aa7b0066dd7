#pragma once
// The paper's control experiments, as reproduction rows (paper value beside measured value):
// map regime counts, the baselines table (held commands and the map lookup on four strings and
// four starts), and the rate-limit / interval ladder from the hot start on A.

#include <array>
#include <functional>

#include "experiments/ResultRow.h"
#include "experiments/Validation.h"
#include "control/MapLookupController.h"
#include "control/PlayabilityMap.h"

namespace arco {

// Rows map.<S>.<window>.<regime> for every map given, and map.<S>.mislabeled (cells unplayable in
// the seconds map but Helmholtz in the periods map) where both conventions are given for S.
ResultTable mapCountRows(const std::vector<PlayabilityMap>& maps);

// Rows baselines.<hold|lookup>.<S>.<start> (percent of steps in Helmholtz) and .complete. The
// lookup reads lookupMaps[k] for kOpenStrings[k], nearest by `metric`.
ResultTable baselineRows(const std::array<PlayabilityMap, 4>& lookupMaps, unsigned threads = 0,
                         const ProgressCallback& progress = {}, LookupMetric metric = LookupMetric::ControlSteps);

// Rows ladder.<rung>.helmholtz and ladder.<rung>.steps for the lookup from the hot start on A.
ResultTable ladderRows(const PlayabilityMap& mapA, unsigned threads = 0);

} // namespace arco
