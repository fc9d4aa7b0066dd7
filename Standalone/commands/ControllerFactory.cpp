#include "commands/ControllerFactory.h"

#include <cstdlib>
#include <stdexcept>

#include "control/MapFile.h"
#include "control/MapLookupController.h"

#ifndef ARCO_RESOURCE_DIR
#define ARCO_RESOURCE_DIR "Resources"
#endif

namespace arco::cli {

std::filesystem::path resourceDirectory()
{
    if (const char* env = std::getenv("ARCO_RESOURCES"); env && *env)
        return env;
    return ARCO_RESOURCE_DIR;
}

std::filesystem::path shippedMapPath(char string, const std::string& window)
{
    const std::filesystem::path path = resourceDirectory() / "maps" / (std::string(1, string) + "-" + window + ".csv");
    if (!std::filesystem::exists(path))
        throw std::runtime_error("shipped map '" + path.string() + "' is missing; generate it with: arco map --string " +
                                 std::string(1, string) + " --window " + window + " --out " + path.string());
    return path;
}

ControllerChoice makeController(const std::string& word, char string, const std::string& mapPath)
{
    ControllerChoice choice;
    if (word == "hold") {
        choice.controller = std::make_unique<HoldController>();
        choice.description = "held commands";
        return choice;
    }
    if (word == "lookup") {
        const std::filesystem::path path = mapPath.empty() ? shippedMapPath(string, "seconds") : std::filesystem::path(mapPath);
        choice.map = std::make_unique<PlayabilityMap>(loadMap(path));
        if (choice.map->string != string)
            throw std::invalid_argument("map '" + path.string() + "' is for the " + std::string(1, choice.map->string) +
                                        " string, not " + std::string(1, string));
        choice.controller = std::make_unique<MapLookupController>(*choice.map);
        choice.description = "map lookup (" + path.filename().string() + ")";
        return choice;
    }
    throw std::invalid_argument("unknown controller '" + word + "' (expected lookup or hold)");
}

} // namespace arco::cli
