#include "experiments/AcousticControllers.h"

#include <stdexcept>

#include "experiments/LearningExperiments.h"
#include "simulation/Parallel.h"
#include "util/Format.h"

namespace arco {

std::unique_ptr<NeuralController> ControllerRecipe::make() const
{
    auto controller = std::make_unique<NeuralController>(makeModel(architecture), scaling);
    if (controller->model().parameters().size() != parameters.size())
        throw std::invalid_argument("controller recipe: parameter count does not fit the architecture");
    controller->model().parameters() = parameters;
    return controller;
}

ControllerRecipe recipeOf(const NeuralController& controller, std::string source)
{
    return {controller.model().architecture(), controller.model().parameters(), controller.scaling(), std::move(source)};
}

std::vector<ControllerRecipe> trainBestOf(const std::vector<TrainingRequest>& requests, int candidates,
                                          unsigned threads, const std::function<void()>& progress)
{
    if (candidates < 1)
        throw std::invalid_argument("trainBestOf: at least one candidate per controller");
    struct Fit {
        ControllerRecipe recipe;
        double score = 0.0;
    };
    const std::size_t perRequest = static_cast<std::size_t>(candidates);
    std::vector<Fit> fits(requests.size() * perRequest);
    parallelFor(fits.size(), [&](std::size_t i) {
        const TrainingRequest& r = requests[i / perRequest];
        if (!r.data)
            throw std::invalid_argument("trainBestOf: a request without data");
        TrainingSettings settings;
        settings.seed = 1 + i % perRequest;
        std::unique_ptr<SequenceModel> model = makeModel(r.architecture);
        const TrainingResult result = trainModel(*model, *r.data, settings);
        NeuralController controller(std::move(model), modelScaling(result.inputs, result.outputs));
        double sum = 0.0;
        for (const EpisodeSummary& e : evaluateController(controller, kOpenStrings[static_cast<std::size_t>(r.stringIndex)]))
            sum += e.helmholtzPercent;
        fits[i].score = sum / static_cast<double>(kEpisodeStarts.size());
        fits[i].recipe = recipeOf(controller, formatText("trained here, seed %llu", static_cast<unsigned long long>(settings.seed)));
    }, threads, progress);

    std::vector<ControllerRecipe> best;
    for (std::size_t r = 0; r < requests.size(); ++r) {
        std::size_t pick = r * perRequest;
        for (std::size_t k = pick + 1; k < (r + 1) * perRequest; ++k)
            if (fits[k].score > fits[pick].score)  // the first seed wins a tie
                pick = k;
        ControllerRecipe recipe = std::move(fits[pick].recipe);
        recipe.source += formatText(" of 1-%d (board score %.1f)", candidates, fits[pick].score);
        best.push_back(std::move(recipe));
    }
    return best;
}

} // namespace arco
