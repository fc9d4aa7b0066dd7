#pragma once
// The two figures of `arco reproduce schelleng`: the four open strings' playability maps with the
// band edges fitted through the origin (the paper's four-string figure), and the Schelleng diagram,
// both band edges against beta on logarithmic axes.

#include <array>
#include <vector>

#include "control/PlayabilityMap.h"
#include "experiments/MapBandEdges.h"
#include "experiments/SchellengScan.h"
#include "plot/Canvas.h"

namespace arco::cli {

// Maps in string order G D A E. Throws std::invalid_argument for an inconsistent map.
Canvas renderFourStringMaps(const std::array<PlayabilityMap, 4>& maps, const std::array<MapBandEdges, 4>& edges);

// log F_min and log F_max against log beta at the reference speed, one colour per string, with
// each string's fitted power law; the scan's cells as runSchellengScan returns them.
Canvas renderSchellengDiagram(const std::vector<SchellengCell>& cells, double referenceSpeed);

} // namespace arco::cli
