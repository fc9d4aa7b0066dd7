#include "control/BowingLoop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "control/ControlStep.h"
#include "diagnostics/StickSlipAnalysis.h"

namespace arco {

namespace {

void requirePositive(double value, const char* what)
{
    if (!(value > 0.0) || !std::isfinite(value))
        throw std::invalid_argument(std::string(what) + " must be positive, got " + std::to_string(value));
}

} // namespace

BowingLoop::BowingLoop(const BowedStringSetup& string, const ControlSettings& settings, const BowingLoopOptions& options)
    : options_(options), string_(string), settings_(settings), box_(commandBoxFor(string.geometry.string, settings.box))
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
    if (!(options_.maxPitchRatio >= 1.0) || !std::isfinite(options_.maxPitchRatio))
        throw std::invalid_argument("the loop's highest pitch ratio must be >= 1, got " + std::to_string(options_.maxPitchRatio));
    openRate_ = string_.sampleRate();
    setPitchRatio(1.0);
    if (std::lround(settings_.analysisFraction * std::lround(settings_.stepSeconds * openRate_)) < 2)
        throw std::invalid_argument("control step too short to analyse");
    requirePositive(targetF0(), "frequency target");
    requirePositive(targetAmplitude(), "amplitude target");
    const double longestStep = std::ceil(settings_.stepSeconds * openRate_ * options_.maxPitchRatio) + 2.0;
    const auto window = static_cast<std::size_t>(std::ceil(settings_.analysisFraction * longestStep)) + 2;
    velocity_.assign(window, 0.0);
    displacement_.assign(window, 0.0);
    stroke_.alphaTip = settings_.alphaTip;
    stroke_.bowLength = settings_.bowLength;
    beginStep();
}

void BowingLoop::setAlphaTip(double alphaTip)
{
    if (options_.alphaTip != AlphaTipSource::Live)
        return;
    stroke_.alphaTip = alphaTip;
    settings_.alphaTip = alphaTip;  // what a controller that reads alpha (the lookup) is told
}

void BowingLoop::setPlayerCommands(const BowCommands& manual, double controllerAmount)
{
    player_ = true;
    manual_ = manual;
    controllerAmount_ = controllerAmount;
}

void BowingLoop::setPitchRatio(double ratio)
{
    pitchRatio_ = ratio;
    secondsPerSample_ = 1.0 / (openRate_ * pitchRatio_);
}

void BowingLoop::placeBow(double position, int direction)
{
    stroke_.position = std::clamp(position, 0.0, 1.0);
    direction_ = direction < 0 ? -1 : 1;
}

void BowingLoop::startStroke(const BowCommands& commands, BowController* controller, bool resetString)
{
    if (resetString)
        string_.reset();
    controller_ = controller;
    if (controller_)
        controller_->reset();
    learned_ = clampToBox(commands, box_);
    from_ = to_ = appliedTarget();
    overrideSteps_ = 0;
    stepsDone_ = 0;
    nonFiniteDecisions_ = 0;
    features_ = {};
    last_ = {};
    beginStep();
}

void BowingLoop::changeDirection(int direction)
{
    const double before = stroke_.transmissionAt(progress());
    direction_ = direction < 0 ? -1 : 1;
    const double scale = before / stroke_.transmissionAt(progress());
    learned_.frogForce = clampFrogForce(learned_.frogForce * scale, box_);
    from_.frogForce *= scale;
    to_.frogForce *= scale;
    if (controller_)
        controller_->reset();
}

void BowingLoop::scaleLearnedForce(double factor)
{
    learned_.frogForce = clampFrogForce(learned_.frogForce * factor, box_);
    to_ = appliedTarget();
}

void BowingLoop::rescaleBowSpeed(double scale)
{
    learned_.bowSpeed = clampToBox(BowCommands{learned_.frogForce, learned_.bowSpeed * scale}, box_).bowSpeed;
    from_.bowSpeed *= scale;
    to_.bowSpeed *= scale;
}

void BowingLoop::overrideBowSpeed(double speed, int steps)
{
    overrideSpeed_ = speed;
    overrideSteps_ = steps;
    if (sampleInStep_ == 0)
        applyOverride();  // the step about to start is the first one forced
}

void BowingLoop::applyOverride()
{
    if (overrideSteps_ <= 0)
        return;
    learned_.bowSpeed = overrideSpeed_;
    to_ = appliedTarget();
    current_.overridden = true;
}

BowCommands BowingLoop::appliedTarget() const
{
    if (!player_)
        return learned_;
    // The manual commands are the player's, not bound by the controllers' box (a bow lighter than
    // the box allows is a sound of its own), and the frog force acts at the true bow position:
    // expressed in the controller's frame so that the contact force is alpha(s) F_manual.
    const BowCommands manual{manual_.frogForce * stroke_.transmission() / stroke_.transmissionAt(progress()),
                             manual_.bowSpeed};
    if (controller_ == nullptr)
        return manual;
    const double w = std::clamp(controllerAmount_, 0.0, 1.0);
    return {w * learned_.frogForce + (1.0 - w) * manual.frogForce, w * learned_.bowSpeed + (1.0 - w) * manual.bowSpeed};
}

BowCommands BowingLoop::commandsAt(double ramp) const
{
    if (options_.commands == CommandShape::HeldPerStep)
        return to_;
    return {from_.frogForce + (to_.frogForce - from_.frogForce) * ramp,
            from_.bowSpeed + (to_.bowSpeed - from_.bowSpeed) * ramp};
}

BowAtContact BowingLoop::bow() const
{
    const BowCommands c = stepCommands();
    return {forceDynamic_ * stroke_.transmissionAt(progress()) * c.frogForce, dynamic_ * c.bowSpeed};
}

double BowingLoop::atTrueBow(double frogForce) const
{
    return frogForce * stroke_.transmissionAt(progress()) / stroke_.transmission();
}

StringSample BowingLoop::play(double contactForce, double velocity)
{
    const StringSample out = string_.step(contactForce, velocity);
    // A sample that blew up moves no bow (the instrument resets the string and plays on).
    if (options_.commands == CommandShape::RampedPerSample && std::isfinite(out.bridgeForce) &&
        std::isfinite(out.relativeVelocity))
        stroke_.position = std::clamp(stroke_.position + velocity * secondsPerSample_ / stroke_.bowLength, 0.0, 1.0);
    return out;
}

bool BowingLoop::analyse(const StringSample& sample)
{
    const int analysed = sampleInStep_ - (samplesPerStep_ - analysedSamples_);
    if (analysed >= 0) {
        velocity_[static_cast<std::size_t>(analysed)] = sample.relativeVelocity;
        displacement_[static_cast<std::size_t>(analysed)] = sample.bowDisplacement;
    }
    if (++sampleInStep_ < samplesPerStep_)
        return false;
    finishStep();
    return true;
}

double BowingLoop::processSample()
{
    const BowAtContact b = bow();
    const StringSample out = play(b.force, direction_ * b.speed);
    analyse(out);
    return out.bridgeForce;
}

const ControlStepRecord& BowingLoop::runStep()
{
    for (;;) {
        const BowAtContact b = bow();
        if (analyse(play(b.force, direction_ * b.speed)))
            return last_;
    }
}

double BowingLoop::targetF0At(double nominalF0) const
{
    return std::isnan(settings_.targetF0) ? nominalF0 : settings_.targetF0;
}

double BowingLoop::targetAmplitudeAt(double nominalF0) const
{
    // A* = v_ref (1 - beta) / f0 at the sounding pitch (ControlSettings), scaled with the dynamic.
    if (!std::isnan(settings_.targetAmplitude))
        return settings_.targetAmplitude;
    return settings_.amplitudeReferenceSpeed * dynamic_ * (1.0 - string_.setup().geometry.beta) / nominalF0;
}

void BowingLoop::beginStep()
{
    stepRate_ = openRate_ * pitchRatio_;
    samplesPerStep_ = std::max(2, static_cast<int>(std::lround(settings_.stepSeconds * stepRate_)));
    analysedSamples_ = std::clamp(static_cast<int>(std::lround(settings_.analysisFraction * samplesPerStep_)), 2,
                                  std::min(samplesPerStep_, static_cast<int>(velocity_.size())));
    sampleInStep_ = 0;
    stepStartProgress_ = progress();
    unsteady_ = false;
    current_ = {};
    current_.step = stepsDone_;
    current_.strokePosition = stroke_.position;
    current_.frogForce = to_.frogForce;
    current_.contactForce = forceDynamic_ * stroke_.transmissionAt(progress()) * to_.frogForce;
    applyOverride();
}

void BowingLoop::finishStep()
{
    // The features a string stopped at this pitch would give: slip frequency and targets in
    // sounding Hz, and the displacement of the string's own scheme divided by the pitch ratio.
    const double pitch = stepRate_ / openRate_;
    const double nominalF0 = string_.scheme().f0 * pitch;
    StickSlipInput input;
    input.relativeVelocity = {velocity_.data(), static_cast<std::size_t>(analysedSamples_)};
    input.bowDisplacement = {displacement_.data(), static_cast<std::size_t>(analysedSamples_)};
    input.sampleRate = stepRate_;
    input.nominalF0 = nominalF0;
    input.tolerance = settings_.stickTolerance;
    const StickSlipMetrics m = analyseStickSlip(input);
    const double amplitude = m.displacementPeakToPeak / pitch;

    current_.regime = m.regime;
    current_.stickFraction = m.stickFraction;
    current_.slipFrequency = m.slipFrequency;
    current_.amplitude = amplitude;
    current_.bowSpeed = dynamic_ * to_.bowSpeed;  // after any override, at the dynamic the step ended with
    features_ = controlFeatures(m, stepStartProgress_, amplitude, targetF0At(nominalF0), targetAmplitudeAt(nominalF0),
                                learned_, settings_);

    if (options_.commands == CommandShape::HeldPerStep) {
        // The bow advances with the speed it was commanded during the step.
        const double velocity = direction_ * (dynamic_ * to_.bowSpeed);
        stroke_.position = std::clamp(stroke_.position + velocity * settings_.stepSeconds / stroke_.bowLength, 0.0, 1.0);
    }

    if (controller_ && !unsteady_) {
        const ControlContext context{progress(), learned_.frogForce, learned_.bowSpeed, &settings_, box_};
        bool nonFinite = false;
        const BowCommands next = applyIncrement(learned_, controller_->decide(features_, context), settings_, box_, nonFinite);
        current_.nonFiniteDecision = nonFinite;
        nonFiniteDecisions_ += nonFinite ? 1 : 0;
        current_.frogForceIncrement = next.frogForce - learned_.frogForce;
        current_.bowSpeedIncrement = next.bowSpeed - learned_.bowSpeed;
        learned_ = next;
    }
    from_ = to_;
    to_ = appliedTarget();
    if (overrideSteps_ > 0)
        --overrideSteps_;
    ++stepsDone_;
    last_ = current_;
    beginStep();
}

} // namespace arco
