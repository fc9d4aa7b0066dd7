#include "commands/ResearchRuns.h"

#include <stdexcept>

#include "commands/OptionParsing.h"

namespace arco::cli {

BowedStringSetup stringSetup(const std::string& string, const std::string& note, double beta)
{
    BowedStringSetup setup;
    setup.geometry.string = openString(string);
    if (!note.empty())
        setup.geometry.semitones = semitonesAbove(setup.geometry.string, note);
    if (!(beta > 0.0 && beta < 0.5))
        throw std::invalid_argument("--beta must lie in (0, 0.5), got " + number(beta));
    setup.geometry.beta = beta;
    return setup;
}

MapRequest planMap(const MapRequestOptions& o)
{
    MapRequest r;
    r.setup = stringSetup(o.string, o.note, o.beta);
    r.settings.threads = o.threads;
    const AnalysisWindow::Unit unit = parseWindowUnit(o.window);
    r.settings.window = unit == AnalysisWindow::Unit::Seconds ? secondsMapWindow() : periodsMapWindow();
    return r;
}

EpisodeRequest planEpisode(const EpisodeRequestOptions& o)
{
    EpisodeRequest r;
    r.setup.geometry.string = openString(o.string);
    if (!episodeStartFromId(o.start, r.start))
        throw std::invalid_argument("unknown start '" + o.start + "' (expected band, cold, hot or dist)");
    requireRange("--step-ms", o.stepMs, 1.0, 1000.0, "ms");
    requireRange("--rate-scale", o.rateScale, 0.01, 100.0);
    requireRange("--alpha-tip", o.alphaTip, 0.0, 1.0);
    requireRange("--max-steps", o.maxSteps, 1, 100000);
    r.options.control.stepSeconds = o.stepMs * 1e-3;
    r.options.control.maxFrogForceStep *= o.rateScale;
    r.options.control.maxBowSpeedStep *= o.rateScale;
    r.options.control.alphaTip = o.alphaTip;
    r.options.control.maxSteps = o.maxSteps;
    return r;
}

} // namespace arco::cli
