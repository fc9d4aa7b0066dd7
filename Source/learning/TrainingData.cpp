#include "learning/TrainingData.h"

namespace arco {

std::size_t TrainingData::sampleCount() const
{
    std::size_t n = 0;
    for (const Trajectory& t : trajectories)
        n += static_cast<std::size_t>(t.features.rows());
    return n;
}

} // namespace arco
