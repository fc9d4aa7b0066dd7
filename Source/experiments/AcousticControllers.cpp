#include "experiments/AcousticControllers.h"

#include <stdexcept>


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

} // namespace arco
