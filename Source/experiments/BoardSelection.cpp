#include "experiments/BoardSelection.h"

#include "experiments/LearningExperiments.h"
#include "simulation/Parallel.h"
#include "util/Format.h"

namespace arco {

std::vector<TrainedNetwork> selectByBoardScore(const std::array<TrainingData, 4>& data,
                                               const std::vector<Architecture>& architectures, int candidates,
                                               unsigned threads, const std::function<void()>& progress,
                                               std::vector<TrainedNetwork>* allCandidates)
{
    std::vector<TrainedNetwork> fits;
    for (Architecture a : architectures)
        for (int s = 0; s < 4; ++s)
            for (int c = 1; c <= candidates; ++c) {
                TrainedNetwork n;
                n.architecture = a;
                n.stringIndex = s;
                n.seed = static_cast<std::uint64_t>(c);
                fits.push_back(n);
            }
    parallelFor(
        fits.size(),
        [&](std::size_t k) {
            TrainedNetwork& n = fits[k];
            n = trainNetwork(data[static_cast<std::size_t>(n.stringIndex)], n.architecture, n.stringIndex, n.seed);
            n.selectionEpisodes = evaluateController(*n.controller(), kOpenStrings[static_cast<std::size_t>(n.stringIndex)]);
            double sum = 0.0;
            for (const EpisodeSummary& e : n.selectionEpisodes)
                sum += e.helmholtzPercent;
            n.selectionScore = sum / 4.0;
        },
        threads, progress);
    if (allCandidates)
        *allCandidates = fits;
    std::vector<TrainedNetwork> chosen;
    for (std::size_t k = 0; k < fits.size(); k += static_cast<std::size_t>(candidates)) {
        std::size_t best = k;
        for (std::size_t j = k + 1; j < k + static_cast<std::size_t>(candidates); ++j)
            if (fits[j].selectionScore > fits[best].selectionScore)
                best = j;  // the first seed wins a tie, as in `arco train --candidates`
        TrainedNetwork n = fits[best];
        n.origin = formatText("trained, seed %llu, best board score (%.1f) of seeds 1-%d",
                              static_cast<unsigned long long>(n.seed), n.selectionScore, candidates);
        chosen.push_back(std::move(n));
    }
    return chosen;
}

} // namespace arco
