#pragma once
// `arco map` and `arco episode` as checked requests: the options of each command turned into what the
// engine runs, with every value checked first. The commands and the Python module (Python/) both go
// through these, so they refuse the same arguments with the same messages.

#include <string>

#include "control/Episode.h"
#include "control/MapGeneration.h"
#include "physics/BowedString.h"

namespace arco::cli {

// The string, an optional stopped note and the bow position, checked (--string, --note, --beta).
BowedStringSetup stringSetup(const std::string& string, const std::string& note, double beta);

struct MapRequestOptions {
    std::string string = "A";
    std::string note;
    std::string window = "periods";  // seconds or periods
    double beta = kDefaultBeta;
    unsigned threads = 0;
};

struct MapRequest {
    BowedStringSetup setup;
    MapGenerationSettings settings;
};

MapRequest planMap(const MapRequestOptions& options);

struct EpisodeRequestOptions {
    std::string string = "A";
    std::string start = "band";
    double stepMs = 35.0;
    double rateScale = 1.0;
    double alphaTip = 0.5;
    int maxSteps = 400;
};

struct EpisodeRequest {
    BowedStringSetup setup;
    EpisodeStart start = EpisodeStart::Band;
    EpisodeOptions options;
};

EpisodeRequest planEpisode(const EpisodeRequestOptions& options);

} // namespace arco::cli
