#include "control/PlayabilityMap.h"

namespace arco {

std::vector<int> PlayabilityMap::regimeCounts() const
{
    std::vector<int> counts(6, 0);
    for (const MapCell& c : cells)
        ++counts[static_cast<std::size_t>(c.regime)];
    return counts;
}

std::string windowConventionName(const AnalysisWindow& window)
{
    return window.unit == AnalysisWindow::Unit::Seconds ? "seconds" : "periods";
}

} // namespace arco
