#include "control/ControlLoop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "diagnostics/StickSlipAnalysis.h"

namespace arco {

namespace {

double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

void requirePositive(double value, const char* what)
{
    if (!(value > 0.0) || !std::isfinite(value))
        throw std::invalid_argument(std::string(what) + " must be positive, got " + std::to_string(value));
}

} // namespace

ControlLoop::ControlLoop(const BowedStringSetup& string, const ControlSettings& settings)
    : string_(string), settings_(settings), box_(commandBoxFor(string.geometry.string, settings.box))
{
    requirePositive(settings_.stepSeconds, "control step");
    requirePositive(settings_.maxFrogForceStep, "frog-force rate limit");
    requirePositive(settings_.maxBowSpeedStep, "bow-speed rate limit");
    if (!(settings_.analysisFraction > 0.0 && settings_.analysisFraction <= 1.0))
        throw std::invalid_argument("analysis fraction must be in (0, 1], got " + std::to_string(settings_.analysisFraction));
    if (!(settings_.alphaTip >= 0.0 && settings_.alphaTip <= 1.0))
        throw std::invalid_argument("alpha_tip must be in [0, 1], got " + std::to_string(settings_.alphaTip));
    if (!(box_.frogForceMin <= box_.frogForceMax && box_.bowSpeedMin <= box_.bowSpeedMax))
        throw std::invalid_argument("empty command box");
    const StringScheme& scheme = string_.scheme();
    samplesPerStep_ = static_cast<int>(std::lround(settings_.stepSeconds * scheme.sampleRate));
    analysedSamples_ = static_cast<int>(std::lround(settings_.analysisFraction * samplesPerStep_));
    if (analysedSamples_ < 2)
        throw std::invalid_argument("control step too short to analyse");
    velocity_.assign(static_cast<std::size_t>(analysedSamples_), 0.0);
    displacement_.assign(static_cast<std::size_t>(analysedSamples_), 0.0);
    targetF0_ = std::isnan(settings_.targetF0) ? scheme.f0 : settings_.targetF0;
    targetAmplitude_ = std::isnan(settings_.targetAmplitude)
                           ? settings_.amplitudeReferenceSpeed * (1.0 - string.geometry.beta) / scheme.f0
                           : settings_.targetAmplitude;
    requirePositive(targetF0_, "frequency target");
    requirePositive(targetAmplitude_, "amplitude target");
    stroke_.alphaTip = settings_.alphaTip;
    stroke_.bowLength = settings_.bowLength;
}

void ControlLoop::startStroke(const BowCommands& commands, BowController& controller, double strokePosition,
                              bool resetString)
{
    if (resetString)
        string_.reset();
    controller_ = &controller;
    controller_->reset();
    commands_.frogForce = clamp(commands.frogForce, box_.frogForceMin, box_.frogForceMax);
    commands_.bowSpeed = clamp(commands.bowSpeed, box_.bowSpeedMin, box_.bowSpeedMax);
    stroke_.position = clamp(strokePosition, 0.0, 1.0);
    sampleInStep_ = 0;
    stepsDone_ = 0;
    overrideSteps_ = 0;
    current_ = {};
    last_ = {};
    features_ = {};
    nonFiniteDecisions_ = 0;
}

void ControlLoop::overrideBowSpeed(double speed, int steps)
{
    overrideSpeed_ = speed;
    overrideSteps_ = steps;
}

double ControlLoop::processSample()
{
    if (sampleInStep_ == 0) {
        // Commands are held for the whole step, at the stroke position it starts from.
        if (overrideSteps_ > 0)
            commands_.bowSpeed = overrideSpeed_;
        contactForce_ = stroke_.contactForce(commands_.frogForce);
        current_.step = stepsDone_;
        current_.strokePosition = stroke_.position;
        current_.frogForce = commands_.frogForce;
        current_.contactForce = contactForce_;
        current_.bowSpeed = commands_.bowSpeed;
        current_.overridden = overrideSteps_ > 0;
    }
    const StringSample out = string_.step(contactForce_, commands_.bowSpeed);
    const int analysed = sampleInStep_ - (samplesPerStep_ - analysedSamples_);
    if (analysed >= 0) {
        velocity_[static_cast<std::size_t>(analysed)] = out.relativeVelocity;
        displacement_[static_cast<std::size_t>(analysed)] = out.bowDisplacement;
    }
    if (++sampleInStep_ == samplesPerStep_) {
        sampleInStep_ = 0;
        finishStep();
    }
    return out.bridgeForce;
}

const ControlStepRecord& ControlLoop::runStep()
{
    do
        processSample();
    while (sampleInStep_ != 0);
    return last_;
}

void ControlLoop::finishStep()
{
    const StringScheme& scheme = string_.scheme();
    StickSlipInput input;
    input.relativeVelocity = velocity_;
    input.bowDisplacement = displacement_;
    input.sampleRate = scheme.sampleRate;
    input.nominalF0 = scheme.f0;
    input.tolerance = settings_.stickTolerance;
    const StickSlipMetrics m = analyseStickSlip(input);

    current_.regime = m.regime;
    current_.stickFraction = m.stickFraction;
    current_.slipFrequency = m.slipFrequency;
    current_.amplitude = m.displacementPeakToPeak;

    const double fClip = settings_.frequencyErrorClip;
    const double aClip = settings_.amplitudeErrorClip;
    features_[kStroke] = current_.strokePosition;
    features_[kRegimeLabel] = regimeLabel(m.regime);
    features_[kStick] = m.stickFraction;
    features_[kFrequencyError] = std::isfinite(m.slipFrequency) ? clamp(targetF0_ - m.slipFrequency, -fClip, fClip) : fClip;
    features_[kAmplitudeError] =
        m.displacementPeakToPeak > 0.0 ? clamp(std::log10(targetAmplitude_ / m.displacementPeakToPeak), -aClip, aClip) : aClip;
    features_[kFrogForce] = commands_.frogForce;
    features_[kBowSpeed] = commands_.bowSpeed;

    // The bow advances with the speed it actually had during the step.
    stroke_.position = std::min(1.0, stroke_.position + commands_.bowSpeed * settings_.stepSeconds / stroke_.bowLength);

    const ControlContext context{stroke_.position, commands_.frogForce, commands_.bowSpeed, &settings_, box_};
    ControlIncrement inc = controller_ ? controller_->decide(features_, context) : ControlIncrement{};
    // A non-finite answer cannot be rate-limited into a command; the step holds both commands and
    // records the event, so an episode with a broken controller does not read as a quiet success.
    current_.nonFiniteDecision = !std::isfinite(inc.frogForce) || !std::isfinite(inc.bowSpeed);
    if (current_.nonFiniteDecision) {
        inc = {};
        ++nonFiniteDecisions_;
    }
    inc.frogForce = clamp(inc.frogForce, -settings_.maxFrogForceStep, settings_.maxFrogForceStep);
    inc.bowSpeed = clamp(inc.bowSpeed, -settings_.maxBowSpeedStep, settings_.maxBowSpeedStep);
    const double newForce = clamp(commands_.frogForce + inc.frogForce, box_.frogForceMin, box_.frogForceMax);
    const double newSpeed = clamp(commands_.bowSpeed + inc.bowSpeed, box_.bowSpeedMin, box_.bowSpeedMax);
    current_.frogForceIncrement = newForce - commands_.frogForce;
    current_.bowSpeedIncrement = newSpeed - commands_.bowSpeed;
    commands_.frogForce = newForce;
    commands_.bowSpeed = newSpeed;
    if (overrideSteps_ > 0)
        --overrideSteps_;

    ++stepsDone_;
    last_ = current_;
}

} // namespace arco
