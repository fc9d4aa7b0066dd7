#include "experiments/RobustnessShared.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "control/ControlLoop.h"
#include "control/MapLookupController.h"
#include "learning/Trainer.h"

namespace arco {

std::unique_ptr<NeuralController> TrainedNetwork::controller() const
{
    std::unique_ptr<SequenceModel> model = makeModel(architecture);
    model->parameters() = parameters;
    return std::make_unique<NeuralController>(std::move(model), scaling);
}

TrainedNetwork trainNetwork(const TrainingData& data, Architecture architecture, int stringIndex, std::uint64_t seed)
{
    std::unique_ptr<SequenceModel> model = makeModel(architecture);
    TrainingSettings settings;
    settings.seed = seed;
    const TrainingResult result = trainModel(*model, data, settings);
    TrainedNetwork n;
    n.architecture = architecture;
    n.stringIndex = stringIndex;
    n.seed = seed;
    n.parameters = model->parameters();
    n.scaling = modelScaling(result.inputs, result.outputs);
    n.origin = "trained, seed " + std::to_string(seed);
    return n;
}

ContactEpisodeScore runContactEpisode(const BowedStringSetup& setup, BowController& controller, EpisodeStart start,
                                      const ContactDisturbance& disturbance, const ControlSettings& control)
{
    if (start == EpisodeStart::Disturbance)
        throw std::invalid_argument("a contact disturbance runs from the band, cold or hot start");
    ControlLoop loop(setup, control);
    loop.startStroke(startCommands(start, setup.geometry.string, loop.box()), controller);
    std::vector<ControlStepRecord> steps;
    steps.reserve(static_cast<std::size_t>(control.maxSteps));
    ContactEpisodeScore score;
    while (!loop.strokeComplete() && loop.stepsDone() < control.maxSteps) {
        if (score.onsetStep < 0 && loop.strokePosition() >= disturbance.onsetPosition) {
            loop.setFrictionScale(disturbance.frictionScale);  // 1.0 leaves the string untouched
            score.onsetStep = loop.stepsDone();
        }
        steps.push_back(loop.runStep());
    }
    score.summary = summarise(steps, loop.strokeComplete(), loop.strokePosition());
    score.strokeHelmholtz = score.summary.helmholtzPercent;
    if (score.onsetStep >= 0) {
        int helmholtz = 0;
        std::array<int, 6> counts{};
        for (std::size_t k = static_cast<std::size_t>(score.onsetStep); k < steps.size(); ++k) {
            helmholtz += steps[k].regime == Regime::Helmholtz;
            ++counts[static_cast<std::size_t>(steps[k].regime)];
        }
        score.onsetRegime = static_cast<Regime>(std::max_element(counts.begin(), counts.end()) - counts.begin());
        score.onsetSteps = static_cast<int>(steps.size()) - score.onsetStep;
        score.onsetHelmholtz = score.onsetSteps > 0 ? 100.0 * helmholtz / score.onsetSteps : 0.0;
    }
    return score;
}

SeedStatistics seedStatistics(const std::vector<double>& values)
{
    SeedStatistics s;
    s.count = static_cast<int>(values.size());
    double sum = 0.0;
    for (double v : values) {
        sum += v;
        s.positive += v > 0.0;
    }
    s.mean = s.count ? sum / s.count : std::nan("");
    double squares = 0.0;
    for (double v : values)
        squares += (v - s.mean) * (v - s.mean);
    s.sd = s.count > 1 ? std::sqrt(squares / (s.count - 1)) : std::nan("");
    s.p = s.count > 1 && s.sd > 0.0 ? studentTwoSidedP(s.mean / (s.sd / std::sqrt(s.count)), s.count - 1.0) : std::nan("");
    return s;
}

std::string twoDecimals(double x)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", x);
    return buffer;
}

} // namespace arco
