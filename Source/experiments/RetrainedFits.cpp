#include "experiments/RetrainedFits.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numeric>

#include "control/Episode.h"
#include "learning/FeatureSubset.h"
#include "simulation/Parallel.h"
#include "util/Format.h"
#include "util/SplitMix64.h"

namespace arco {

std::vector<StrokeStart> namedStarts(const OpenString& string)
{
    const CommandBox box = commandBoxFor(string);
    std::vector<StrokeStart> out;
    for (EpisodeStart s : {EpisodeStart::Band, EpisodeStart::Cold, EpisodeStart::Hot, EpisodeStart::Disturbance})
        out.push_back({std::string(episodeStartId(s)), startCommands(s, string, box), s == EpisodeStart::Disturbance});
    return out;
}

std::vector<StrokeStart> randomStarts(const OpenString& string, int count, std::uint64_t seed)
{
    const CommandBox box = commandBoxFor(string);
    SplitMix64 rng(seed ^ 0x5eed5ba27ull);  // a stream of its own, apart from the training seeds
    std::vector<StrokeStart> out;
    for (int k = 0; k < count; ++k) {
        const double u = rng.uniform(), v = rng.uniform();
        out.push_back({"rand" + std::to_string(k + 1),
                       {box.frogForceMin + u * (box.frogForceMax - box.frogForceMin),
                        box.bowSpeedMin + v * (box.bowSpeedMax - box.bowSpeedMin)},
                       false});
    }
    return out;
}

double RetrainResult::meanHelmholtz() const
{
    std::vector<double> h;
    for (const EpisodeSummary& e : episodes)
        h.push_back(e.helmholtzPercent);
    return meanOf(h);
}

RetrainRun runRetrainJobs(const std::array<TrainingData, 4>& data, std::array<std::vector<StrokeStart>, 4> starts,
                          const std::vector<RetrainJob>& jobs, const TrainingSettings& training, unsigned threads,
                          const std::function<void(int, int)>& progress)
{
    const auto started = std::chrono::steady_clock::now();
    RetrainRun run;
    run.starts = std::move(starts);
    std::vector<RetrainResult>& results = run.fits;
    results.resize(jobs.size());
    // Largest first: a 12k-parameter fit costs many small ones, and started last it would run alone.
    std::vector<std::size_t> order(jobs.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return parameterCount(jobs[a].shape) > parameterCount(jobs[b].shape);
    });
    std::atomic<int> done{0};
    parallelFor(
        jobs.size(),
        [&](std::size_t k) {
            const RetrainJob& job = jobs[order[k]];
            RetrainResult& r = results[order[k]];
            r.job = job;
            const auto si = static_cast<std::size_t>(job.stringIndex);
            const TrainingData subset = selectFeatures(data[si], job.columns);
            std::unique_ptr<SequenceModel> model = makeModel(job.shape);
            r.parameters = model->parameterCount();
            TrainingSettings s = training;
            s.seed = job.seed;
            TrainingResult fit = trainModel(*model, subset, s);
            r.epochs = fit.epochs;
            r.bestEpoch = fit.bestEpoch;
            r.trainingLoss = fit.trainingLoss;
            r.validationLoss = fit.bestValidationLoss;
            r.seconds = fit.seconds;
            SubsetController controller(std::move(model), job.columns, fit.inputs, fit.outputs);
            BowedStringSetup setup;
            setup.geometry.string = kOpenStrings[si];
            for (const StrokeStart& start : run.starts[si])
                r.episodes.push_back(runEpisodeFrom(setup, controller, start.commands, start.disturbance).summary);
        },
        threads, [&] {
            const int d = ++done;
            if (progress)
                progress(d, static_cast<int>(jobs.size()));
        });
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return run;
}

ResultRow wallTimeRow(const RetrainRun& run, const std::string& id)
{
    double fitSeconds = 0.0;
    std::size_t episodes = 0;
    for (const RetrainResult& f : run.fits) {
        fitSeconds += f.seconds;
        episodes += f.episodes.size();
    }
    const double meanFit = run.fits.empty() ? 0.0 : fitSeconds / static_cast<double>(run.fits.size());
    return {id, "wall time of the fits and episodes (datasets excluded)", "s", std::monostate{}, run.seconds,
            formatText("%zu fits, mean fit %.1f s wall, %zu episodes; measured on a shared, loaded machine", run.fits.size(),
                       meanFit, episodes)};
}

std::string joinSeeds(const std::vector<std::uint64_t>& seeds)
{
    std::string s;
    for (std::uint64_t v : seeds) {
        if (!s.empty())
            s += ',';
        s += std::to_string(v);
    }
    return s;
}

double meanOf(const std::vector<double>& x)
{
    if (x.empty())
        return std::nan("");
    return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sampleStandardDeviation(const std::vector<double>& x)
{
    if (x.size() < 2)
        return std::nan("");
    const double m = meanOf(x);
    double s = 0.0;
    for (double v : x)
        s += (v - m) * (v - m);
    return std::sqrt(s / static_cast<double>(x.size() - 1));
}

double signFlipPValue(const std::vector<double>& d)
{
    if (d.empty())
        return std::nan("");
    const double observed = std::fabs(std::accumulate(d.begin(), d.end(), 0.0));
    // A flipped sum counts as extreme when it reaches the observed one up to rounding.
    const double tolerance = 1e-9 * (1.0 + observed);
    auto flippedSum = [&](auto&& sign) {
        double s = 0.0;
        for (std::size_t k = 0; k < d.size(); ++k)
            s += sign(k) ? -d[k] : d[k];
        return std::fabs(s);
    };
    long extreme = 0, total = 0;
    if (d.size() <= 16) {
        const unsigned long patterns = 1ul << d.size();
        for (unsigned long p = 0; p < patterns; ++p, ++total)
            extreme += flippedSum([&](std::size_t k) { return (p >> k) & 1ul; }) >= observed - tolerance;
    } else {
        SplitMix64 rng(0x51c9f11bull);
        constexpr long kDraws = 20000;
        for (; total < kDraws; ++total) {
            std::vector<bool> flip(d.size());
            for (std::size_t k = 0; k < d.size(); ++k)
                flip[k] = rng.next() >> 63;
            extreme += flippedSum([&](std::size_t k) { return flip[k]; }) >= observed - tolerance;
        }
    }
    return static_cast<double>(extreme) / static_cast<double>(total);
}

} // namespace arco
