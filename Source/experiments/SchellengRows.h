#pragma once
// The rows of `arco reproduce schelleng`: the paper's value beside the measured one for every
// figure of section "Quantitative Test of the Schelleng Limits", from the scan's cells.

#include <vector>

#include "experiments/ResultRow.h"
#include "experiments/SchellengFits.h"
#include "experiments/SchellengScan.h"

namespace arco {

ResultTable schellengRows(const SchellengProtocol& protocol, const std::vector<SchellengCell>& cells,
                          const ZScalingCheck& zScaling);

} // namespace arco
