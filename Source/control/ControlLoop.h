#pragma once
// The bow-control loop (paper section "Formulation"). Each control step runs the string for
// Delta t under the current commands, carrying its state across steps; analyses the last 60% of
// the step; builds the feature vector; asks a controller for increments; rate-limits them; clamps
// the commands to the box; and advances the stroke position by v_b Delta t / L_bow.
//
// The loop runs sample by sample (processSample), so a plugin can drive it from its audio callback
// with any block size; offline code calls runStep(). All buffers are sized at construction:
// nothing allocates after that.

#include <vector>

#include "control/BowController.h"
#include "control/EpisodeRecord.h"
#include "physics/BowStroke.h"
#include "physics/BowedString.h"

namespace arco {

struct BowCommands {
    double frogForce = 1.6;   // N
    double bowSpeed = 0.30;   // m/s
};

class ControlLoop {
public:
    ControlLoop(const BowedStringSetup& string, const ControlSettings& settings = {});

    // Starts a stroke at the frog (s = 0, or `strokePosition`) with these commands. The string keeps
    // its state unless resetString is true (an episode starts from a string at rest).
    void startStroke(const BowCommands& commands, BowController& controller, double strokePosition = 0.0,
                     bool resetString = true);

    // One audio sample of the string under the current commands. At the end of each control step it
    // analyses the step, consults the controller and updates the commands. Returns the bridge force.
    double processSample();

    // Runs one whole control step (offline). Returns the record of that step.
    const ControlStepRecord& runStep();

    // Forces the bow speed for the coming steps (the disturbance protocol): the command itself is set,
    // so the controller sees it and must climb back at the rate limit when the override ends.
    void overrideBowSpeed(double speed, int steps);
    // Scales the friction characteristic from the next sample on (rosin depleting; paper "A Disturbance the Commands Cannot See").
    void setFrictionScale(double scale) { string_.setFrictionScale(scale); }

    bool strokeComplete() const { return stroke_.position >= settings_.strokeEnd; }
    int stepsDone() const { return stepsDone_; }
    // Steps of this stroke whose controller answer was NaN or infinite (commands held instead).
    int nonFiniteDecisions() const { return nonFiniteDecisions_; }
    const BowCommands& commands() const { return commands_; }
    double strokePosition() const { return stroke_.position; }
    const ControlStepRecord& lastStep() const { return last_; }
    const ControlFeatures& lastFeatures() const { return features_; }
    const ControlSettings& settings() const { return settings_; }
    const CommandBox& box() const { return box_; }
    const BowedString& string() const { return string_; }
    int samplesPerStep() const { return samplesPerStep_; }
    double targetF0() const { return targetF0_; }
    double targetAmplitude() const { return targetAmplitude_; }

private:
    void finishStep();

    BowedString string_;
    ControlSettings settings_;
    CommandBox box_;
    BowController* controller_ = nullptr;
    BowStroke stroke_;
    BowCommands commands_;
    int samplesPerStep_ = 0;
    int analysedSamples_ = 0;
    int sampleInStep_ = 0;
    int stepsDone_ = 0;
    int overrideSteps_ = 0;
    int nonFiniteDecisions_ = 0;
    double overrideSpeed_ = 0.0;
    double contactForce_ = 0.0;
    double targetF0_ = 0.0, targetAmplitude_ = 0.0;
    std::vector<double> velocity_, displacement_;  // the analysed part of the current step
    ControlFeatures features_{};
    ControlStepRecord current_{}, last_{};
};

} // namespace arco
