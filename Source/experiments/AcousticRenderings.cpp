#include "experiments/AcousticRenderings.h"

#include <algorithm>
#include <cmath>

namespace arco {

std::string_view acousticConditionId(AcousticCondition c)
{
    switch (c) {
    case AcousticCondition::Lookup: return "lookup";
    case AcousticCondition::Network: return "network";
    case AcousticCondition::NetworkContact: return "network_contact";
    case AcousticCondition::NoControl: return "nocontrol";
    case AcousticCondition::Frozen: return "frozen";
    case AcousticCondition::FrozenContact: return "frozen_contact";
    }
    return "lookup";
}

std::string_view acousticConditionName(AcousticCondition c)
{
    switch (c) {
    case AcousticCondition::Lookup: return "Map lookup";
    case AcousticCondition::Network: return "Trained network";
    case AcousticCondition::NetworkContact: return "Network, contact disturbed";
    case AcousticCondition::NoControl: return "No control";
    case AcousticCondition::Frozen: return "Network, inputs frozen";
    case AcousticCondition::FrozenContact: return "Frozen, contact disturbed";
    }
    return "";
}

bool usesNetwork(AcousticCondition c) { return c != AcousticCondition::Lookup && c != AcousticCondition::NoControl; }

bool contactDisturbed(AcousticCondition c)
{
    return c == AcousticCondition::NetworkContact || c == AcousticCondition::FrozenContact;
}

RenderedStroke renderBandStroke(const BowedStringSetup& setup, BowController& controller,
                                const ContactDisturbance* disturbance, const ControlSettings& control)
{
    ControlLoop loop(setup, control);
    loop.startStroke(startCommands(EpisodeStart::Band, setup.geometry.string, loop.box()), controller);
    RenderedStroke out;
    out.sampleRate = loop.string().scheme().sampleRate;
    out.episode.string = setup.geometry.string.name;
    out.episode.nominalF0 = loop.string().scheme().f0;
    out.episode.beta = setup.geometry.beta;
    out.bridgeForce.reserve(static_cast<std::size_t>(control.maxSteps) * static_cast<std::size_t>(loop.samplesPerStep()));
    bool disturbed = false;
    while (!loop.strokeComplete() && loop.stepsDone() < control.maxSteps) {
        if (disturbance && !disturbed && loop.strokePosition() >= disturbance->onsetPosition) {
            loop.setFrictionScale(disturbance->frictionScale);
            out.disturbanceSeconds = static_cast<double>(out.bridgeForce.size()) / out.sampleRate;
            disturbed = true;
        }
        const int before = loop.stepsDone();
        while (loop.stepsDone() == before)
            out.bridgeForce.push_back(loop.processSample());
        out.episode.steps.push_back(loop.lastStep());
    }
    out.episode.summary = summarise(out.episode.steps, loop.strokeComplete(), loop.strokePosition());
    return out;
}

Trace renderFixedCommands(const BowedStringSetup& setup, double contactForce, double bowSpeed,
                          const ControlSettings& control)
{
    BowedString string(setup);
    const double strokeSeconds = control.strokeEnd * control.bowLength / bowSpeed;
    const double seconds = std::min(strokeSeconds, control.maxSteps * control.stepSeconds);
    HeldBowing bowing;
    bowing.force = contactForce;
    bowing.speed = bowSpeed;
    const auto samples = static_cast<std::size_t>(std::lround(seconds * string.sampleRate()));
    return renderHeld(string, bowing, samples);
}

} // namespace arco
