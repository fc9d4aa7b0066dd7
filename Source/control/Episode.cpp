#include "control/Episode.h"

namespace arco {

std::string_view episodeStartId(EpisodeStart start)
{
    switch (start) {
    case EpisodeStart::Band: return "band";
    case EpisodeStart::Cold: return "cold";
    case EpisodeStart::Hot: return "hot";
    case EpisodeStart::Disturbance: return "dist";
    }
    return "band";
}

bool episodeStartFromId(std::string_view id, EpisodeStart& start)
{
    for (EpisodeStart s : {EpisodeStart::Band, EpisodeStart::Cold, EpisodeStart::Hot, EpisodeStart::Disturbance})
        if (episodeStartId(s) == id) {
            start = s;
            return true;
        }
    return false;
}

BowCommands startCommands(EpisodeStart start, const OpenString& string, const CommandBox& box)
{
    switch (start) {
    case EpisodeStart::Cold: return {box.frogForceMin, box.bowSpeedMin};
    case EpisodeStart::Hot: return {box.frogForceMax, box.bowSpeedMax};
    case EpisodeStart::Band:
    case EpisodeStart::Disturbance:
        break;
    }
    const double za = openString("A").impedance;
    return {1.60 * string.impedance / za, 0.30};
}

EpisodeSummary summarise(const std::vector<ControlStepRecord>& steps, bool completed, double finalPosition)
{
    EpisodeSummary s;
    s.steps = static_cast<int>(steps.size());
    int helmholtz = 0;
    double eta = 0.0;
    for (const ControlStepRecord& r : steps) {
        helmholtz += r.regime == Regime::Helmholtz;
        eta += r.stickFraction;
        s.nonFiniteDecisions += r.nonFiniteDecision;
    }
    if (!steps.empty()) {
        s.helmholtzPercent = 100.0 * helmholtz / static_cast<double>(steps.size());
        s.meanStickFraction = eta / static_cast<double>(steps.size());
    }
    s.completed = completed;
    s.finalPosition = finalPosition;
    return s;
}

EpisodeRecord runEpisode(const BowedStringSetup& setup, BowController& controller, EpisodeStart start,
                         const EpisodeOptions& options)
{
    const CommandBox box = commandBoxFor(setup.geometry.string, options.control.box);  // the loop's own box
    return runEpisodeFrom(setup, controller, startCommands(start, setup.geometry.string, box),
                          start == EpisodeStart::Disturbance, options);
}

EpisodeRecord runEpisodeFrom(const BowedStringSetup& setup, BowController& controller, const BowCommands& start,
                             bool disturbance, const EpisodeOptions& options)
{
    ControlLoop loop(setup, options.control);
    loop.startStroke(start, controller);
    EpisodeRecord record;
    record.string = setup.geometry.string.name;
    record.nominalF0 = loop.string().scheme().f0;
    record.beta = setup.geometry.beta;
    record.steps.reserve(static_cast<std::size_t>(options.control.maxSteps));
    bool disturbed = false;
    while (!loop.strokeComplete() && loop.stepsDone() < options.control.maxSteps) {
        if (disturbance && !disturbed && loop.strokePosition() >= options.disturbancePosition) {
            loop.overrideBowSpeed(options.disturbanceSpeed, options.disturbanceSteps);
            disturbed = true;
        }
        record.steps.push_back(loop.runStep());
    }
    record.summary = summarise(record.steps, loop.strokeComplete(), loop.strokePosition());
    return record;
}

} // namespace arco
