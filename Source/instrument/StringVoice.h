#pragma once
// One string of the instrument with its own bow: the note as a violinist plays it.
//
// Pitch is time. A rigid stop at constant beta only rescales the string's time (the invariance of
// docs/scaling.md), so the string always runs the open string's scheme, and a stopped note, a
// bend or vibrato is a faster or slower clock: the resampler's ratio between the string's rate,
// f_s(open) x pitch ratio, and the host's. The controller sees what it would see on a string
// stopped at that pitch: slip frequency and targets in sounding Hz, displacement divided by the
// pitch ratio, 35 ms of sounding time per step (more string samples for a higher note).
//
// The bow's life: Attack (speed ramps up at the velocity's acceleration, force held), Sustain (the
// controller commands every step, the commands ramp sample by sample over the next step), bow
// changes at the tip and the frog while the note is held (the speed passes smoothly through zero
// and the direction flips), Lift after note-off (the force ramps to zero, then the contact is
// released and the string rings down with its own damping).
//
// Up-bows. The paper's controllers only ever bowed down, from the frog, where alpha(s) falls from 1
// to alpha_tip: they learned to press harder as the stroke goes on. On an up-bow the controller
// plays a mirrored down-bow: it is told the distance from where this stroke began, 1 - s, and its
// frog-force command reaches the contact as alpha(1 - s) F, the contact force it would have made
// on that down-bow. At each bow change it starts a fresh stroke (its state reset), with its frog
// force rescaled so that the contact force runs on continuously. The string's motion on an up-bow
// is the mirror image (phi is odd), so eta, slip frequency and displacement read the same.
//
// The control itself (string, stroke, alpha(s), analysis, features, controller, limits) is the
// one bowing loop of control/BowingLoop, the same code the episodes run; this class is the player
// around it: the MIDI gesture, the pitch as the string's clock, and the resampler.

#include <array>
#include <cstdint>
#include <vector>

#include "control/BowController.h"
#include "control/BowingLoop.h"
#include "instrument/Articulation.h"
#include "instrument/HairTexture.h"
#include "instrument/Intonation.h"
#include "instrument/OctavePress.h"
#include "instrument/Meters.h"
#include "instrument/NoteTuning.h"
#include "instrument/Parameters.h"
#include "instrument/StringResampler.h"
#include "util/SpscQueue.h"

namespace arco {

// The controllers one string can be bowed by (owned by the instrument).
struct StringControllers {
    BowController* gru = nullptr;
    BowController* mlp = nullptr;
    BowController* lookup = nullptr;
    // The GRUs taught at other bow positions, by the bow's grid node (beta x 50; none: the gru above,
    // taught at beta 0.1, node 5). The voice bows with the one at its stroke's node.
    static constexpr int kNodes = 11;  // beta up to 0.2
    std::array<BowController*, kNodes> gruAtNode{};
};

// The smoothed parameter values a voice reads, refreshed by the instrument every few samples.
struct VoiceControls {
    ControllerKind controller = ControllerKind::Gru;
    double controllerAmount = 1.0;
    double manualFrogForce = 1.6;   // N
    double manualBowSpeed = 0.30;   // m/s
    double alphaTip = 0.5;
    double rosin = 1.0;
    double forceCompensation = 1.0; // on the learned bow's force: rosin^-rosin_compensation (1 for the manual bow)
    double dynamic = 1.0;           // expression as a scale of bow speed (and of the force with it)
    double forceDynamic = 1.0;      // expression as a scale of the force (instrument/ExpressionDynamics.h)
    double releaseSeconds = 0.04;
    double beta = 0.1;
    double betaScale = 1.0;         // expression's move of the bow from the bridge (ExpressionDynamics.h)
    bool bowFollows = false;        // expression_bow > 0: the bow follows expression inside a stroke too
    StrokeModeKind strokeMode = StrokeModeKind::DownBowFromFrog;
    // The ear and hand (instrument/Intonation.h) and the tuning the notes' targets follow.
    double intonation = 1.0;
    NoteTuning tuning;
    double bowNoise = 0.0;          // depth of the hair's friction texture (HairTexture.h)
    double ribbonEdge = 0.0;        // share of the force on the hair ribbon's far edge (BowedString::RibbonEdge)
    double octavePress = 0.0;       // the press per step on a note heard an octave up (OctavePress.h); 0 = none
    // The articulation of the next note, and where and how wide a pizzicato's finger plucks.
    ArticulationKind articulation = ArticulationKind::Arco;
    double pizzicatoPosition = 0.22;  // fraction of the sounding length from the bridge
    double pizzicatoWidth = 0.04;     // fraction of the sounding length
    double attackBite = 0.0;          // the softest attack's extra share of force (StringVoice.cpp, kBiteVelocity)
};

// A pizzicato's pluck force (N) for a velocity 0..1: 0.15 N (a whisper) to 2.5 N, rising as the
// velocity squared, so that its level in dB follows velocity as a bowed note's does.
inline double pluckForce(double velocity)
{
    velocity = velocity < 0.0 ? 0.0 : (velocity > 1.0 ? 1.0 : velocity);
    return 0.15 + 2.35 * velocity * velocity;
}

// A note's velocity (0..1) as a scale of its bow speed and force, as expression is: the loudness
// of a Helmholtz note follows the bow speed, and a common scale keeps the bow inside the
// Schelleng wedge. 0.4 at velocity 0 (-8 dB), 1 at velocity 1. The controllers' strokes only: the
// manual bow plays the parameters' force and speed.
inline constexpr double kSoftestVelocityDynamic = 0.4;
inline double velocityDynamic(double velocity)
{
    velocity = velocity < 0.0 ? 0.0 : (velocity > 1.0 ? 1.0 : velocity);
    return kSoftestVelocityDynamic + (1.0 - kSoftestVelocityDynamic) * velocity;
}

// How a voice's bowing loop runs, chosen once when it is prepared (docs/architecture.md). The
// defaults are the instrument's; paper() is the loop of the episodes, so that the instrument plays
// what the tables measure: commands held for their step and a bow at speed from the first sample.
struct VoiceBowing {
    CommandShape commands = CommandShape::RampedPerSample;
    UpBowFrame upBows = UpBowFrame::Mirrored;
    bool attackRamp = true;  // false: the bow starts at its commanded speed, as an episode's does
    bool velocityDynamic = true;  // false: velocity sets the attack only, the bow at the dynamic of expression alone
    // The instrument's tabulated friction and looser tolerance (ContactSolver.h); the episodes' is exact.
    ContactSolveMethod contactSolve = ContactSolveMethod::Fast;

    static VoiceBowing paper()
    {
        return {CommandShape::HeldPerStep, UpBowFrame::Mirrored, false, false, ContactSolveMethod::Exact};
    }
};

class StringVoice {
public:
    static constexpr int kMaxHeldNotes = 8;
    // The highest note a string plays: 31 semitones above its open pitch.
    static constexpr int kMaxSemitones = 31;
    // Bend, vibrato and the highest note together never make the string run faster than this.
    static constexpr double kMaxPitchRatio = 12.8;  // 2^(44/12): 31 semitones, a 12-semitone bend, 1 of vibrato

    StringVoice() = default;
    StringVoice(const StringVoice&) = delete;
    StringVoice& operator=(const StringVoice&) = delete;

    // Allocates the bowing loop and the resampler. Message thread (off the audio thread).
    void prepare(int stringIndex, double hostRate, const StringControllers& controllers, StepReportQueue* reports,
                 const VoiceBowing& bowing = {});
    // Audio thread, as are all the methods below unless they say otherwise.
    void reset();

    // A note (MIDI number) on this string, at most kMaxSemitones above its open pitch; others are
    // ignored. Legato when the bow is on the string.
    void noteOn(int note, double velocity, const VoiceControls& controls);
    // Returns true when the note (MIDI number) was held on this string.
    bool noteOff(int note);
    void liftBow();
    // The finger leaves a stopped note that rings on with no note held, and damps it as it goes (the
    // released pizzicato's touch). Nothing happens on an open string, a held note or a silent string.
    void liftFinger();
    // True while the string rings at a stopped pitch with no note held: a finger still down.
    bool ringsStopped() const { return heldCount_ == 0 && !silent_ && stopped() && !plucked_; }
    bool holds(int note) const;
    // True while the bow is on the string with a note held: a new note here would be legato.
    bool legato() const { return heldCount_ > 0 && (gesture_ == Gesture::Attack || gesture_ == Gesture::Sustain); }
    // True when a finger stops the string (a note above the open string, or a harmonic's stop).
    bool stopped() const { return note_ > 0; }
    // The sounding note's semitones above the open string (the harmonic's, for a harmonic).
    int soundingSemitones() const { return note_ + harmonicInterval_; }

    // Pitch modulation in semitones (bend, vibrato) on top of the note. Takes effect at once.
    void setPitchOffset(double semitones);
    // Also retunes: the intonation's clock correction and the tuning take effect here.
    void setControls(const VoiceControls& controls);
    // Host time of the samples being rendered, for the step reports.
    void setHostTime(double seconds) { hostTime_ = seconds; }
    // The instrument's MeterInput count now: the step reports carry it for their CPP.
    void setMeterClock(std::uint64_t samples) { meterClock_ = samples; }

    // n host-rate samples of this string's raw bridge force (N).
    void render(float* out, int n);
    // The resistance of a finger lightly touching a node (natural harmonics), in string impedances.
    static constexpr double kHarmonicTouch = 3.0;
    // The closest to the bridge a harmonic is bowed (the grid's second node).
    static constexpr double kLowestHarmonicBeta = 0.04;
    // The farthest from the bridge expression moves the bow (the farthest learned bow, node 8).
    static constexpr double kFarthestExpressionBeta = 0.16;
    // The damping of a released pizzicato: the finger lifts and the hand mutes the string there,
    // with the most absorbing dashpot a string has (R = 2 Z: half of each passing wave's energy).
    static constexpr double kMutePosition = 0.43, kMuteTouch = 2.0;

    const StringMeter& meter() const { return meter_; }
    // Any thread that owns the voice while it is not rendering (diagnostics and tests).
    std::span<const double> displacement() const { return loop_.string().displacement(); }
    // Fault injection for tests: the string's state becomes NaN, as a numerical blow-up would
    // leave it. The next sample must reset the string and count it.
    void corruptStateForTesting();
    bool bowed() const { return gesture_ != Gesture::Idle; }
    bool silent() const { return silent_; }
    double stringRate() const { return openRate_ * pitchRatio_; }
    std::uint32_t droppedReports() const { return droppedReports_; }

private:
    enum class Gesture : std::uint8_t { Idle, Attack, Sustain, Lift };
    struct BowMotion {
        double force;     // N at the contact
        double velocity;  // m/s, signed
    };

    static float pullSample(void* self) { return static_cast<StringVoice*>(self)->nextSample(); }
    float nextSample();
    BowMotion playGesture(const BowAtContact& commanded);
    void changeBowAtStrokeEnd(double speed);
    void watchRingDown(double bridgeForce);
    float recoverFromBlowUp();
    void reportStep();
    void startStroke(const VoiceControls& controls, double velocity);
    // The soft attack's bite this sample (a factor on the force), on the stroke's clock.
    double bite(double dt);
    void startStep();
    // Expression's bow position (ExpressionDynamics.h): the stroke's preset beta times expression's
    // scale, under the learned bow only (the one taught at each beta), never past the farthest
    // learned bow. (A change of the beta parameter itself, CC74 under MPE, waits for the next stroke.)
    double expressionBeta() const;
    // A held stroke's bow follows expression (docs/dynamics.md, "The bow glides"): at a control
    // step, a node towards expressionBeta(); the move itself waits for a sticking sample.
    void followExpressionBow();
    void moveBowNow();
    // The force's share of the bow's move, expressionBeta() over the preset's, kept within the
    // half-node around where the bow sits (at a stroke's start: the move asked for).
    void followSchellengFloor();
    // Expression has moved the bow off the preset's grid node. While it has not, the bow is the
    // preset's in every respect: the force's Schelleng factor, the attack's force and the hair's edge.
    bool bowOffPreset() const;
    // A bow position on the preset's grid node is the preset's beta itself.
    double atPresetNode(double beta) const;
    bool onPresetNode(double beta) const;
    void applyControls();
    BowController* controller() const;
    void updatePitch();
    void setNote(int midiNote);
    void pluck(int note, double velocity);
    // The finger leaves the string and the hand damps it there (kMutePosition, kMuteTouch): a
    // released pizzicato, a ringing note's finger lifting.
    void muteAsFingerLifts();
    void retune(bool force = false);
    // Expression and the stroke's velocity together scale bow speed and force (docs/levels.md,
    // docs/dynamics.md): the speed by dynamic(), the force by forceDynamic().
    double dynamic() const { return controls_.dynamic * noteDynamic_; }
    // The force also follows Schelleng's floor, F_min = C Z v_b / beta, to where the stroke's bow sits.
    double forceDynamic() const { return controls_.forceDynamic * noteDynamic_ / strokeBetaRatio_; }

    // Fixed for the voice's life
    int index_ = 0;
    const OpenString* open_ = nullptr;
    double hostRate_ = 48000.0;
    double openRate_ = 48000.0;
    StringControllers controllers_;
    StepReportQueue* reports_ = nullptr;
    VoiceBowing bowing_;
    BowingLoop loop_;
    StringResampler resampler_;
    Intonation intonation_;
    OctavePress octavePress_;
    HairTexture hair_;
    BowedString::RibbonEdge ribbonEdge_{loop_.string().solver()};
    double clockScale_ = 1.0;  // the intonation's factor on the string's clock
    StringTouch touch_, touch2_;  // a finger lightly on the string (harmonics, a released pizzicato)
    bool plucked_ = false;     // the sounding note is a pizzicato
    int harmonicInterval_ = 0, harmonicNumber_ = 1;  // the harmonic the note sounds (0, 1: none)
    // The bow position the stroke's controller is chosen for: the bow's, relative to the vibrating
    // segment (a harmonic's bow sits at beta / n of the string, beta of its segment).
    double controllerBeta_ = 0.1;
    double strokeBetaRatio_ = 1.0;  // how far expression moved this stroke's bow: its beta over the preset's
    double presetBeta_ = 0.1;       // the beta parameter when the stroke began
    double pendingBeta_ = 0.0;      // where the bow moves at the next sticking sample (0: it stays)
    int stepsSinceMove_ = 0;        // control steps since the bow last moved
    bool bowMoved_ = false;         // the bow sits off the preset's node (the hair's edge lifted there)

    // Pitch
    int note_ = -1;          // semitones above the open string
    int midiNote_ = -1;
    // MIDI notes held on this string, the sounding one last.
    double pitchOffset_ = 0.0;
    double pitchRatio_ = 1.0;
    std::array<int, kMaxHeldNotes> held_{};
    int heldCount_ = 0;

    // Bow
    VoiceControls controls_;
    Gesture gesture_ = Gesture::Idle;
    double gestureTime_ = 0.0;     // s of sounding time in the current gesture
    double acceleration_ = 1.0;    // m/s^2, attack and bow changes
    double attackBoost_ = 1.0;     // the attack's acceleration over the band's: > 1 re-bowing a ringing string
    double ringEnvelope_ = 0.0;    // N, peak follower of |bridge force|
    double envelopeDecay_ = 1.0;   // its factor per string sample
    double bowedPeak_ = 0.0;       // N, the largest |bridge force| of the stroke's sustain
    double liftStartForce_ = 0.0;  // N, contact force when the lift began
    bool reversing_ = false;
    int reversalDirection_ = 1;    // the direction the bow had when the change began
    double reversalTime_ = 0.0, reversalTurn_ = 0.0, reversalLength_ = 0.0;  // s; the bow's speed is zero at the turn
    double turnLightening_ = 0.0;  // the share of the force the stopping bow sheds by the turn (loud strokes on G and D)
    double strokeVelocity_ = 0.0;  // the stroke's note-on velocity, 0..1
    double strokeTime_ = 0.0;      // s of sounding time since the stroke began
    double biteShare_ = 0.0;       // the soft attack's extra share of force (0 once it has eased off)
    double contactForce_ = 0.0, bowSpeed_ = 0.0;  // at the contact this sample (speed signed)
    double noteDynamic_ = 1.0;     // the stroke's velocity as a scale of bow speed and force

    // Ring-down
    bool silent_ = true;
    double quietPeak_ = 0.0;
    int quietSamples_ = 0;

    double hostTime_ = 0.0;
    std::uint64_t meterClock_ = 0;
    std::uint32_t droppedReports_ = 0;
    StringMeter meter_;
};

} // namespace arco
