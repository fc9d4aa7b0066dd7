#pragma once
// Turning a --controller word into a controller, and finding the shipped maps it may need.

#include <filesystem>
#include <memory>
#include <string>

#include "control/BowController.h"
#include "control/PlayabilityMap.h"

namespace arco::cli {

// Resources/ of the source tree this binary was built from, or $ARCO_RESOURCES when set.
std::filesystem::path resourceDirectory();

// The shipped map of a string for a window convention ("seconds" or "periods"):
// Resources/maps/<S>-<window>.csv. Throws with a message saying how to generate it when missing.
std::filesystem::path shippedMapPath(char string, const std::string& window);

// Where datasets are cached: $ARCO_CACHE, else $XDG_CACHE_HOME/arco, else ~/.cache/arco.
std::filesystem::path cacheDirectory();

// Resources/controllers/<S>-<arch>.json, the shipped trained controllers.
std::filesystem::path shippedControllerPath(char string, const std::string& arch);

struct ControllerChoice {
    std::unique_ptr<PlayabilityMap> map;          // kept alive for the lookup
    std::unique_ptr<BowController> controller;
    std::string description;
};

// "hold", "lookup" (reads `mapPath`, or the string's shipped seconds map when empty), or the path of a
// trained controller (.json).
ControllerChoice makeController(const std::string& word, char string, const std::string& mapPath);

} // namespace arco::cli
