#pragma once
// The paper's bow-control loop, for episodes (paper section "Formulation"): a thin runner over the
// one bowing loop (control/BowingLoop) in the paper's configuration. Each control step runs the
// string for Delta t under commands held for the step, carrying its state across steps; analyses
// the last 60% of the step; builds the feature vector; asks a controller for increments;
// rate-limits them; clamps the commands to the box; and advances the stroke position by
// v_b Delta t / L_bow.
//
// The loop runs sample by sample (processSample), or a whole step at a time (runStep). All buffers
// are sized at construction: nothing allocates after that.

#include "control/BowCommands.h"
#include "control/BowingLoop.h"

namespace arco {

class ControlLoop {
public:
    ControlLoop(const BowedStringSetup& string, const ControlSettings& settings = {})
        : loop_(string, settings, BowingLoopOptions::paper())
    {
    }

    // Starts a stroke at the frog (s = 0, or `strokePosition`) with these commands. The string keeps
    // its state unless resetString is true (an episode starts from a string at rest).
    void startStroke(const BowCommands& commands, BowController& controller, double strokePosition = 0.0,
                     bool resetString = true)
    {
        loop_.placeBow(strokePosition, 1);
        loop_.startStroke(commands, &controller, resetString);
    }

    // One audio sample of the string under the current commands. At the end of each control step it
    // analyses the step, consults the controller and updates the commands. Returns the bridge force.
    double processSample() { return loop_.processSample(); }
    // Runs one whole control step (offline). Returns the record of that step.
    const ControlStepRecord& runStep() { return loop_.runStep(); }

    // Forces the bow speed for the coming steps (the disturbance protocol): the command itself is set,
    // so the controller sees it and must climb back at the rate limit when the override ends.
    void overrideBowSpeed(double speed, int steps) { loop_.overrideBowSpeed(speed, steps); }
    // Scales the friction characteristic from the next sample on (rosin depleting; paper "A Disturbance the Commands Cannot See").
    void setFrictionScale(double scale) { loop_.string().setFrictionScale(scale); }

    bool strokeComplete() const { return loop_.strokeComplete(); }
    int stepsDone() const { return loop_.stepsDone(); }
    // Steps of this stroke whose controller answer was NaN or infinite (commands held instead).
    int nonFiniteDecisions() const { return loop_.nonFiniteDecisions(); }
    const BowCommands& commands() const { return loop_.commands(); }
    double strokePosition() const { return loop_.stroke().position; }
    const ControlStepRecord& lastStep() const { return loop_.lastStep(); }
    const ControlFeatures& lastFeatures() const { return loop_.lastFeatures(); }
    const ControlSettings& settings() const { return loop_.settings(); }
    const CommandBox& box() const { return loop_.box(); }
    const BowedString& string() const { return loop_.string(); }
    int samplesPerStep() const { return loop_.samplesPerStep(); }
    double targetF0() const { return loop_.targetF0(); }
    double targetAmplitude() const { return loop_.targetAmplitude(); }
    const BowingLoop& loop() const { return loop_; }

private:
    BowingLoop loop_;
};

} // namespace arco
