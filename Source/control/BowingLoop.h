#pragma once
// The bow-control loop (paper section "Formulation"), one string sample at a time. It is the one
// loop there is: every episode, data set and reproduced table runs it (through ControlLoop), and
// each string of the instrument plays it (through StringVoice). It owns
//   - the string, run at its own clock (pitch ratio 1 for the episodes);
//   - the stroke: the position s, the direction, and alpha(s) (the only place it is evaluated);
//   - the control step: the analysed last part of each step, the feature vector, the controller
//     call, the rate limit and the box (control/ControlStep), a non-finite answer, the step record.
//
// What differs between the paper's loop and the instrument's is chosen once, at construction
// (BowingLoopOptions), and named; everything else is the same code:
//   - CommandShape: commands held for the step, the bow advanced once per step (the paper), or
//     ramped sample by sample over the step after the decision, the bow advanced every sample;
//   - UpBowFrame: on an up-bow the controller is told the true s, or plays a mirrored down-bow;
//   - AlphaTipSource: alpha_tip from the settings, or a live parameter.
// The player's part of the instrument (the attack, the lift, bow changes, a manual blend, the
// dynamic) shapes what the loop commands; with none of it, the loop is the paper's.
//
// A sample is bow() -> play() -> analyse(): the commanded contact force and speed, one string
// sample under what the player made of them, and the step's bookkeeping. processSample() does the
// three with nothing in between. All buffers are sized at construction: nothing allocates after.

#include <vector>

#include "control/BowCommands.h"
#include "control/BowController.h"
#include "control/EpisodeRecord.h"
#include "physics/BowStroke.h"
#include "physics/BowedString.h"

namespace arco {

// How the commands reach the string between two decisions.
enum class CommandShape {
    HeldPerStep,      // the paper: each command held for its whole step, alpha at the s the step
                      // starts from; the bow advances by v_b Delta t / L_bow at the step's end
    RampedPerSample,  // the instrument: the commands ramp linearly over the step that follows the
                      // decision (no step at the string), and s, so alpha(s), follow every sample
};

// What the controller is told on an up-bow (the paper's controllers only ever bowed down).
enum class UpBowFrame {
    True,      // the true stroke position s; its frog force acts at s
    Mirrored,  // a mirrored down-bow: 1 - s, its frog force reaching the contact as alpha(1 - s) F
};

// Where alpha_tip comes from. The controller's context reads the same value as the string.
enum class AlphaTipSource {
    Settings,  // ControlSettings::alphaTip, fixed for the loop's life
    Live,      // setAlphaTip(): a parameter the player may turn at any sample
};

struct BowingLoopOptions {
    CommandShape commands = CommandShape::HeldPerStep;
    UpBowFrame upBows = UpBowFrame::True;
    AlphaTipSource alphaTip = AlphaTipSource::Settings;
    double maxPitchRatio = 1.0;  // the fastest clock the string will run at: sizes the analysis window

    static BowingLoopOptions paper() { return {}; }
    static BowingLoopOptions instrument(double maxPitchRatio)
    {
        return {CommandShape::RampedPerSample, UpBowFrame::Mirrored, AlphaTipSource::Live, maxPitchRatio};
    }
};

// The bow the loop commands for one sample: contact force (alpha(s) F_frog, times the dynamic) and
// bow speed (magnitude; the stroke's direction gives its sign).
struct BowAtContact {
    double force = 0.0;  // N
    double speed = 0.0;  // m/s
};

class BowingLoop {
public:
    // Throws std::invalid_argument for settings the loop cannot run (a step too short to analyse,
    // an empty box, alpha_tip outside [0, 1], targets that are not positive).
    BowingLoop(const BowedStringSetup& string = {}, const ControlSettings& settings = {},
               const BowingLoopOptions& options = BowingLoopOptions::paper());

    // --- The stroke (off the audio path's hot loop, but real-time safe)
    // Puts the bow at s (clamped into [0, 1]), going towards the tip (+1) or the frog (-1).
    void placeBow(double position, int direction = 1);
    // The frog force that gives this contact force where the bow is, in the controller's frame.
    double frogForceFor(double contactForce) const { return contactForce / stroke_.transmissionAt(progress()); }
    // Starts a stroke where the bow is placed: these commands (clamped into the box), the
    // controller reset, a fresh control step. The string keeps its state unless resetString.
    void startStroke(const BowCommands& commands, BowController* controller, bool resetString);
    // A bow change: the bow now goes `direction`. The controller starts a fresh stroke; in the
    // mirrored frame its frog force is rescaled so that the contact force runs on continuously.
    void changeDirection(int direction);
    // The bow speed commands (the controller's own and the step's) times this, within the box:
    // the bow moved along the string, so that it meets the string's motion at the new point.
    void rescaleBowSpeed(double scale);

    // --- What may change while the loop runs
    void setController(BowController* controller) { controller_ = controller; }
    void setAlphaTip(double alphaTip);  // AlphaTipSource::Live only; ignored otherwise
    // Scales bow speed and contact force together, and the amplitude target with them (1: none).
    void setDynamic(double dynamic) { setDynamic(dynamic, dynamic); }
    // The same with the force scaled on its own: a player's crescendo presses more than it speeds.
    void setDynamic(double speedDynamic, double forceDynamic)
    {
        dynamic_ = speedDynamic;
        forceDynamic_ = forceDynamic;
    }
    // The player's own commands, blended with the controller's (amount 1: the controller's only).
    // Without a controller the player's are played. Not called: the controller's are played.
    void setPlayerCommands(const BowCommands& manual, double controllerAmount);
    // The string's clock as a ratio to its own rate (a stopped note, a bend): the sample length at
    // once, the step length and the targets from the next step on.
    void setPitchRatio(double ratio);
    // Forces the bow speed for the coming `steps` steps (the disturbance protocol): the command
    // itself is set, so the controller sees it and must climb back at the rate limit afterwards.
    void overrideBowSpeed(double speed, int steps);
    // The controller is not asked at the end of this step (a bow change, a lifting bow): the
    // commands are held.
    void markUnsteady() { unsteady_ = true; }
    // The player presses (factor > 1) or lightens the learned bow at the start of a step: the
    // controller's frog force times the factor (in the box), ramped to over the step.
    void scaleLearnedForce(double factor);

    // --- One sample
    BowAtContact bow() const;
    // One string sample under this contact force and signed bow velocity. In the ramped shape the
    // stroke follows the velocity.
    StringSample play(double contactForce, double velocity);
    // Records the sample into the analysis window; at the step's end analyses the step, consults
    // the controller and starts the next step. Returns true when a step ended here.
    bool analyse(const StringSample& sample);
    // bow(), play() and analyse() with nothing in between. Returns the bridge force.
    double processSample();
    // One whole control step (offline). Returns its record.
    const ControlStepRecord& runStep();

    // --- Reading
    BowedString& string() { return string_; }
    const BowedString& string() const { return string_; }
    const ControlSettings& settings() const { return settings_; }
    const BowingLoopOptions& options() const { return options_; }
    const CommandBox& box() const { return box_; }
    const BowStroke& stroke() const { return stroke_; }
    int direction() const { return direction_; }
    // Where the controller thinks the bow is: s, or 1 - s on a mirrored up-bow.
    double progress() const { return mirrored() ? 1.0 - stroke_.position : stroke_.position; }
    bool strokeComplete() const { return stroke_.position >= settings_.strokeEnd; }
    // The controller's own commands (what the features report), and what the step plays.
    const BowCommands& commands() const { return learned_; }
    // The frog force a player would feel now: what makes the present contact force at the true s.
    double physicalFrogForce() const { return atTrueBow(stepCommands().frogForce); }
    // The same for the command the step now running goes to (held: plays).
    double physicalTargetFrogForce() const { return atTrueBow(commandsAt(1.0).frogForce); }
    // Seconds of sounding time per string sample.
    double secondsPerSample() const { return secondsPerSample_; }
    int samplesPerStep() const { return samplesPerStep_; }
    int stepsDone() const { return stepsDone_; }
    // Steps of this stroke whose controller answer was NaN or infinite (commands held instead).
    int nonFiniteDecisions() const { return nonFiniteDecisions_; }
    const ControlStepRecord& lastStep() const { return last_; }
    const ControlFeatures& lastFeatures() const { return features_; }
    // The feature targets f0* and A* at the present clock, dynamic and bow position.
    double targetF0() const { return targetF0At(string_.scheme().f0 * pitchRatio_); }
    double targetAmplitude() const { return targetAmplitudeAt(string_.scheme().f0 * pitchRatio_); }

private:
    bool mirrored() const { return options_.upBows == UpBowFrame::Mirrored && direction_ < 0; }
    // The step's commands at a fraction of the step (held: the same all along), and now.
    BowCommands commandsAt(double fraction) const;
    BowCommands stepCommands() const { return commandsAt(static_cast<double>(sampleInStep_) / samplesPerStep_); }
    double atTrueBow(double frogForce) const;  // a frog force of the controller's frame, at the true s
    BowCommands appliedTarget() const;
    double targetF0At(double nominalF0) const;
    double targetAmplitudeAt(double nominalF0) const;
    void applyOverride();
    void beginStep();
    void finishStep();

    BowingLoopOptions options_;
    BowedString string_;
    ControlSettings settings_;
    CommandBox box_;
    BowController* controller_ = nullptr;
    BowStroke stroke_;
    int direction_ = 1;
    double openRate_ = 0.0, pitchRatio_ = 1.0, secondsPerSample_ = 0.0;
    double dynamic_ = 1.0, forceDynamic_ = 1.0;  // bow speed (and amplitude target), contact force
    bool player_ = false;
    BowCommands manual_;
    double controllerAmount_ = 1.0;

    BowCommands learned_;      // the controller's own commands
    BowCommands from_, to_;    // what the step plays: held at to_, or ramped from from_ to to_
    int overrideSteps_ = 0;
    double overrideSpeed_ = 0.0;

    int samplesPerStep_ = 1, analysedSamples_ = 1, sampleInStep_ = 0;
    double stepRate_ = 0.0;    // string rate at the step's start
    double stepStartProgress_ = 0.0;
    bool unsteady_ = false;
    int stepsDone_ = 0, nonFiniteDecisions_ = 0;
    std::vector<double> velocity_, displacement_;  // the analysed part of the step
    ControlFeatures features_{};
    ControlStepRecord current_{}, last_{};
};

} // namespace arco
