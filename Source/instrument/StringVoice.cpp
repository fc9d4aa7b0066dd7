#include "instrument/StringVoice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "instrument/AttackMapping.h"

namespace arco {

namespace {

// Below this bridge force, held for kQuietSeconds of a lifted bow, the string is at rest: it is set
// to exact zero (so a long ring-down never reaches subnormal numbers) and no longer simulated.
// 1e-7 N comes out near -146 dBFS, below the last bit of a 24-bit file; the G string, the slowest
// to decay, gets there about 22 s after a loud note.
constexpr double kQuietForce = 1e-7;  // N
constexpr double kQuietSeconds = 0.05;
constexpr double kLongestAttackSeconds = 0.1;
// A bow set on a string still ringing from its last note: the paper's Guettler band is for attacks
// from rest, and on a ringing string a bow that gathers speed at that rate is caught by the ring
// and slips many times a period (multiple slipping on G and D for 200-300 ms). A player re-bowing
// a ringing string starts the bow faster. Ringing: the string's envelope (a peak follower with a
// time constant of kEnvelopePeriods periods) above kRingingShare of the last stroke's peak.
constexpr double kRebowAcceleration = 8.0;  // times the band's acceleration
constexpr double kRingingShare = 0.03;      // -30 dB
constexpr double kEnvelopePeriods = 4.0;
constexpr std::uint64_t kHairSeed = 0x5eed0b0e;  // each string's bow-hair texture: this plus its index
// The shortest bow change, so that a very slow bow still turns in a bounded time.
constexpr double kMinReversalSeconds = 0.01;
// A bow change takes 2 speed/acceleration at the attack's Guettler-band acceleration, as a half
// cosine through zero did; but the bow stops in the first kStopShare of it and restarts over the
// rest. The half cosine restarted at up to pi/2 times the band's rate, on a string still ringing
// the other way, at the full force, and multiply slipped (G3 at velocity 127: 150 ms of octave
// jumps after the tip change); the quarter sine over 65 % peaks at 1.21 times it. arco_listen
// bowchanges: 1380 -> 1060 ms over its twelve notes, --held-out 1355 -> 615 ms over sixteen
// (docs/instrument.md, "The bow change's restart"). A longer restart (pi/2 times the stop) did as
// well on loud notes but cost soft ones and held swells their periodic share.
constexpr double kStopShare = 0.35;
// A loud bow stopping at its full force. On G and D, whose changes last longest (the band's
// acceleration scales with f0: the stop takes 20-35 ms there, 10-15 ms on A and E), the bow held at
// the stroke's force while its speed falls through Schelleng's maximum (F_max ~ v_b) left loud
// changes unsettled for 100-250 ms: one slip a period at the bow, but the bridge signal aperiodic
// (0.4-0.6) and 15-25 c flat, with inharmonic energy at 8-12 f0 (arco_listen bowtrace). So there
// a loud stroke's bow lightens with its speed as it stops, to kTurnForceShare of the force at the
// turn (the force falls as 1 - cos, the speed as cos), and restarts at the full force, as an
// attack does (restoring the force with the speed was worse). Velocity kLightVelocity and below
// plays as before; fully lightened from kLightVelocity + kLightRamp. Heard (docs/instrument.md,
// "Loud bow changes on G and D"): arco_listen bowchanges 820 -> 575 ms, --held-out 930 -> 530 ms,
// a wide G and D battery (G3-G#4 at velocity 80-127) 6750 -> 5135 ms, 31 -> 20 of its 56 notes over
// 100 ms. The share was chosen over a neighbourhood (0.2-0.25 all better; 0.1 and 0.3-0.75 not),
// and A and E are left alone (lightened, A4 at velocity 90 lost its clean tip change).
constexpr double kTurnForceShare = 0.22;
constexpr double kLightVelocity = 0.55, kLightRamp = 0.2;
constexpr int kLightenedStrings = 2;  // G and D
// The soft attack bites (the attack_bite parameter; docs/instrument.md, "The soft attack bites").
// Velocity scales a controlled stroke's force with its speed (velocityDynamic, 0.4 at velocity 0),
// but friction's Stribeck part falls over an absolute 0.1 m/s, so (the likely reason, not proven) a
// slow attack is not a scaled loud one: at velocity 10-30 the attack multiply slips for 2-3 control steps on G and D (G3 v10:
// 122 ms to settle). A player's soft stroke keeps some weight as the bow starts and releases it
// once the string speaks: the force is raised by attack_bite x (1 - velocity / kBiteVelocity) for
// kBiteHold and eased back (half cosine) over kBiteRelease, on the force only (the acceleration
// stays the mapping's). Chosen over a neighbourhood (bite 0.4-0.6, hold and release 35-100 ms,
// kBiteVelocity 0.3-0.4: alike, and 0.3 leaves velocity 40 and up as they were; a bite held the whole
// stroke did no better).
// Measured at full expression. Under a softer expression the attack is another (the bow slower
// still, the force lower again: ExpressionDynamics.h), and there the bite measured worse (G at
// expression 0-0.25, velocity 10-30: 65 -> 101 ms mean), so it fades out with expression's speed
// scale, fully off at kBiteDynamicFloor (expression 0.5 at the default 18 dB range).
// It was measured on the hair ribbon at the mapping's bow position, and only there does it help:
// on the point contact (ribbon_edge 0) it made G's soft attacks slower (G3-C#4 at velocity 10-30:
// 90 -> 139 ms mean), and so it did with the bow farther from the bridge (flautando, beta 0.16:
// 73 -> 199 ms), why not found. So the bite is off on the point contact and beyond kAttackBeta.
constexpr double kBiteVelocity = 0.3;
constexpr double kBiteDynamicFloor = 0.35;
constexpr double kBiteHold = 0.07, kBiteRelease = 0.07;  // s of sounding time
constexpr double kAlternateFirstStroke = 0.15;  // of the bow from the frog, where alternate bowing starts

// The bow position the attack mapping's forces were chosen at (AttackMapping.h).
constexpr double kAttackBeta = 0.1;
// The bow following expression inside a stroke (docs/dynamics.md, "The bow glides"): it moves a
// node when expression asks for a place this many nodes past the half-way point to the next one
// (so that expression hovering there does not rock it), and at most once in this many control
// steps (the new node's controller starts cold, as at a bow change, and needs steps to take hold).
constexpr double kNodeHysteresis = 0.2;
constexpr int kStepsBetweenMoves = 3;
// At a move the bow speed is scaled by (new beta / old beta) to this power. In Helmholtz motion the
// string under the new point moves at v_b beta' / beta while the old point sticks, so a bow that
// keeps its speed drags (or lags) the string there and it slips out of the motion; but the learned
// bows hold the speed they are handed, so a full match (power 1) keeps the level of the old point
// and the crescendo loses the move's 2.9 dB. Heard: the demo's C#5 (legato crescendo CC11 0.45 -> 1)
// 129 of 131 steps Helmholtz away from its bow change at power 0, 126 at 1, 131 at 0.5 (131 with the
// bow still); eight held swells and a phrase of legato and detached notes at four vibrato rates and
// velocities likewise (docs/dynamics.md, "The bow glides").
constexpr double kGlideSpeedMatch = 0.5;

} // namespace

void StringVoice::prepare(int stringIndex, double hostRate, const StringControllers& controllers, StepReportQueue* reports,
                          const VoiceBowing& bowing)
{
    index_ = stringIndex;
    open_ = &kOpenStrings[static_cast<std::size_t>(stringIndex)];
    hostRate_ = hostRate;
    controllers_ = controllers;
    reports_ = reports;
    bowing_ = bowing;
    BowedStringSetup setup;
    setup.geometry.string = *open_;
    setup.geometry.beta = controls_.beta;
    setup.solver.method = bowing.contactSolve;
    BowingLoopOptions options = BowingLoopOptions::instrument(kMaxPitchRatio);
    options.commands = bowing.commands;
    options.upBows = bowing.upBows;
    loop_ = BowingLoop(setup, ControlSettings{}, options);
    ribbonEdge_ = BowedString::RibbonEdge(loop_.string().solver());  // this string's friction, and its solve
    openRate_ = loop_.string().sampleRate();
    resampler_.prepare(&StringVoice::pullSample, this);
    intonation_.prepare(openRate_ / open_->f0);
    envelopeDecay_ = std::exp(-1.0 / (kEnvelopePeriods * openRate_ / open_->f0));
    applyControls();
    reset();
}

void StringVoice::reset()
{
    loop_.string().reset();
    loop_.placeBow(0.0, 1);
    resampler_.reset();
    intonation_.reset();
    clockScale_ = 1.0;
    touch_ = touch2_ = {};
    plucked_ = false;
    harmonicInterval_ = 0;
    harmonicNumber_ = 1;
    gesture_ = Gesture::Idle;
    reversing_ = false;
    turnLightening_ = strokeVelocity_ = 0.0;
    strokeTime_ = biteShare_ = 0.0;
    heldCount_ = 0;
    note_ = -1;
    midiNote_ = -1;
    pitchOffset_ = 0.0;
    contactForce_ = bowSpeed_ = 0.0;
    silent_ = true;
    quietPeak_ = 0.0;
    quietSamples_ = 0;
    ringEnvelope_ = bowedPeak_ = 0.0;
    attackBoost_ = 1.0;
    ribbonEdge_.reset();
    pendingBeta_ = 0.0;
    stepsSinceMove_ = 0;
    bowMoved_ = false;
    hair_.reseed(kHairSeed + static_cast<std::uint64_t>(index_));  // a reset string is a new one, bow hair too
    const std::uint32_t resets = meter_.resets, nonFinite = meter_.nonFiniteCommands;
    meter_ = {};
    meter_.resets = resets;
    meter_.nonFiniteCommands = nonFinite;
    updatePitch();
}

void StringVoice::applyControls()
{
    loop_.setController(controller());
    loop_.setAlphaTip(controls_.alphaTip);
    loop_.setDynamic(dynamic(), forceDynamic());
    loop_.setPlayerCommands({controls_.manualFrogForce, controls_.manualBowSpeed}, controls_.controllerAmount);
}

bool StringVoice::holds(int note) const
{
    return std::find(held_.begin(), held_.begin() + heldCount_, note) != held_.begin() + heldCount_;
}

void StringVoice::setNote(int midiNote)
{
    note_ = midiNote - harmonicInterval_ - open_->midiNote;
    midiNote_ = midiNote;
    meter_.note = midiNote_;
    updatePitch();
}

void StringVoice::noteOn(int note, double velocity, const VoiceControls& controls)
{
    const int interval = harmonicInterval(controls.articulation);
    if (note - interval < open_->midiNote || note - interval > open_->midiNote + kMaxSemitones)
        return;
    setControls(controls);
    if (controls.articulation == ArticulationKind::Pizzicato) {
        pluck(note, velocity);
        return;
    }
    // The finger: lightly on a node for a harmonic, off the string otherwise.
    harmonicInterval_ = interval;
    harmonicNumber_ = harmonicNumber(controls.articulation);
    touch_ = touch2_ = StringTouch{};
    if (harmonicNumber_ > 1) {
        const double r = kHarmonicTouch * open_->impedance;
        touch_ = makeStringTouch(loop_.string().scheme(), 1.0 / harmonicNumber_, r);
        if (harmonicNumber_ == 3)
            touch2_ = makeStringTouch(loop_.string().scheme(), 2.0 / 3.0, r);
    }
    if (plucked_) {
        plucked_ = false;  // a bowed note after a pizzicato starts its own stroke
        gesture_ = Gesture::Idle;
    }
    // Remove the note if it is already held, then put it on top.
    auto* end = std::remove(held_.begin(), held_.begin() + heldCount_, note);
    heldCount_ = static_cast<int>(end - held_.begin());
    if (heldCount_ == kMaxHeldNotes) {
        std::copy(held_.begin() + 1, held_.end(), held_.begin());
        --heldCount_;
    }
    held_[static_cast<std::size_t>(heldCount_++)] = note;
    setNote(note);
    if (gesture_ == Gesture::Attack || gesture_ == Gesture::Sustain)
        return;  // legato: a finger change under the same bow
    heldCount_ = 1;
    held_[0] = note;
    startStroke(controls, velocity);
}

bool StringVoice::noteOff(int note)
{
    if (!holds(note))
        return false;
    auto* end = std::remove(held_.begin(), held_.begin() + heldCount_, note);
    heldCount_ = static_cast<int>(end - held_.begin());
    if (note != midiNote_)
        return true;
    if (plucked_) {
        muteAsFingerLifts();  // off a plucked note
        return true;
    }
    if (heldCount_ > 0 && (gesture_ == Gesture::Attack || gesture_ == Gesture::Sustain))
        setNote(held_[static_cast<std::size_t>(heldCount_ - 1)]);  // back to the note still held, legato
    else
        liftBow();
    return true;
}

void StringVoice::liftBow()
{
    heldCount_ = 0;
    if (gesture_ != Gesture::Attack && gesture_ != Gesture::Sustain)
        return;
    gesture_ = Gesture::Lift;
    gestureTime_ = 0.0;
    liftStartForce_ = contactForce_;
    pendingBeta_ = 0.0;  // a lifting bow stays where it is
}

void StringVoice::liftFinger()
{
    if (ringsStopped())
        muteAsFingerLifts();
}

void StringVoice::muteAsFingerLifts()
{
    touch_ = makeStringTouch(loop_.string().scheme(), kMutePosition, kMuteTouch * open_->impedance);
    touch2_ = {};
}

void StringVoice::setPitchOffset(double semitones)
{
    if (semitones == pitchOffset_)
        return;
    pitchOffset_ = semitones;
    updatePitch();
}

// A pizzicato: the finger pulls the string aside and lets go. Any bow leaves the string at once.
void StringVoice::pluck(int note, double velocity)
{
    harmonicInterval_ = 0;
    harmonicNumber_ = 1;
    heldCount_ = 1;
    held_[0] = note;
    setNote(note);
    gesture_ = Gesture::Idle;
    reversing_ = false;
    contactForce_ = bowSpeed_ = 0.0;
    std::array<double, BowedString::kMaxGridPoints> shape{};
    BowedString& string = loop_.string();
    const auto points = static_cast<std::size_t>(string.scheme().intervals + 1);
    pluckDeflection(string.scheme(), controls_.pizzicatoPosition, controls_.pizzicatoWidth, pluckForce(velocity),
                    std::span<double>(shape.data(), points));
    string.setDisplacement(std::span<const double>(shape.data(), points));
    touch_ = touch2_ = {};
    plucked_ = true;
    // The plucked string vibrates freely, at the free period: nothing for the ear to correct.
    intonation_.reset();
    retune();
    silent_ = false;
    resampler_.wake();  // a string at rest is sounding again
    quietPeak_ = 0.0;
    quietSamples_ = 0;
    meter_.bowed = false;
    meter_.sounding = true;
}

void StringVoice::setControls(const VoiceControls& controls)
{
    const bool retuned = controls.tuning != controls_.tuning;
    controls_ = controls;
    intonation_.listenForOctave(controls_.octavePress > 0.0);
    followSchellengFloor();
    applyControls();
    retune(retuned);
}

void StringVoice::retune(bool force)
{
    const double a = controls_.intonation;
    // The ear's correction, and the hand's move from the string table's open pitch to its target.
    const double scale = a > 0.0 ? intonation_.clockScale(a) * std::exp2(a * equalTemperedOffsetCents(*open_) / 1200.0) : 1.0;
    if (force || scale != clockScale_) {
        clockScale_ = scale;
        updatePitch();
    }
}

void StringVoice::updatePitch()
{
    const double semitones = (note_ < 0 ? 0.0 : note_) + pitchOffset_ +
                             (open_ ? controls_.tuning.semitones(note_ < 0 ? open_->midiNote : midiNote_) : 0.0);
    pitchRatio_ = std::clamp(std::exp2(semitones / 12.0), 1.0 / kMaxPitchRatio, kMaxPitchRatio);
    loop_.setPitchRatio(pitchRatio_);
    resampler_.setRatio(hostRate_ / (openRate_ * pitchRatio_ * clockScale_));
    meter_.pitchHz = open_ ? open_->f0 * pitchRatio_ * harmonicNumber_ : 0.0;
}

BowController* StringVoice::controller() const
{
    switch (controls_.controller) {
    case ControllerKind::Gru: {
        // The GRU taught where the bow is, if there is one (ControllerBank.h); else the beta 0.1 one.
        const long node = std::lround(controllerBeta_ * loop_.string().scheme().intervals);
        if (node >= 0 && node < StringControllers::kNodes && controllers_.gruAtNode[static_cast<std::size_t>(node)])
            return controllers_.gruAtNode[static_cast<std::size_t>(node)];
        return controllers_.gru;
    }
    case ControllerKind::Mlp:
        return controllers_.mlp;
    case ControllerKind::Lookup:
        return controllers_.lookup;
    case ControllerKind::Manual:
        break;
    }
    return nullptr;
}

void StringVoice::startStroke(const VoiceControls& controls, double velocity)
{
    setControls(controls);
    // Expression moves the bow from the bridge (ExpressionDynamics.h), under the learned bow only:
    // it is the one taught at each beta. Never past the farthest learned bow.
    presetBeta_ = controls_.beta;
    const double strokeBeta = atPresetNode(expressionBeta());
    controllerBeta_ = strokeBeta;
    pendingBeta_ = 0.0;
    stepsSinceMove_ = 0;
    octavePress_.reset();
    // The move asked for, not the grid node's (0.1224 / 0.1, not 0.12 / 0.10): measured, following
    // the node's made D at expression 0.25 raucous (docs/dynamics.md), a sign of how sensitive the
    // soft end is under the learned bows away from beta 0.1.
    bowMoved_ = bowOffPreset();
    strokeBetaRatio_ = bowMoved_ ? strokeBeta / presetBeta_ : 1.0;
    // A harmonic is bowed nearer the bridge, at the same place relative to the vibrating segment
    // (on the 51-point grid, bowed at beta 0.1 the twelfth's bow sits 0.3 of its segment in and the
    // string locks to 1.56 f0 instead).
    const double beta = harmonicNumber_ > 1 ? std::max(kLowestHarmonicBeta, strokeBeta / harmonicNumber_) : strokeBeta;
    if (beta != loop_.string().setup().geometry.beta) {
        loop_.string().moveBow(beta);
        ribbonEdge_.reset();  // the edge lands with the bow, gripping
    }
    if (controls_.strokeMode == StrokeModeKind::DownBowFromFrog) {
        loop_.placeBow(0.0, 1);
    } else if (meter_.controlSteps == 0) {
        // Alternate bows: an up-bow retraces the down-bow before it, so a first stroke from the
        // frog's very end brings every later up-bow back to the frog as its note ends, and the
        // bow changes there (rendered: re-bows on A settled in 1082 ms on average, 46 ms from here).
        loop_.placeBow(kAlternateFirstStroke, 1);
    } else {
        // Alternate bows, going on from where the bow is; turn at once if too little bow is left.
        const double s = loop_.stroke().position;
        int direction = -loop_.direction();
        if (direction > 0 && s > 0.85)
            direction = -1;
        if (direction < 0 && s < 0.15)
            direction = 1;
        loop_.placeBow(s, direction);
    }
    // The manual bow is the parameters' force and speed, as a player holds them: velocity shapes only its attack.
    const bool scaled = bowing_.velocityDynamic && controls_.controller != ControllerKind::Manual;
    noteDynamic_ = scaled ? velocityDynamic(velocity) : 1.0;
    strokeVelocity_ = velocity;
    loop_.setDynamic(dynamic(), forceDynamic());
    Attack attack = attackFor(velocity, *open_, pitchRatio_);
    // The attack's force was chosen inside the band at beta 0.1 (AttackMapping.h); the band's floor
    // moves as F_min = C Z v_b / beta (arco reproduce schelleng), and the attack with it.
    const double attackBeta = bowMoved_ ? controllerBeta_ : presetBeta_;
    if (attackBeta != kAttackBeta)
        attack.contactForce *= kAttackBeta / attackBeta;
    loop_.startStroke({loop_.frogForceFor(attack.contactForce), loop_.settings().amplitudeReferenceSpeed}, controller(),
                      /*resetString=*/false);
    // On the Guettler band for the force; but a very light bow (manual, far below the box) would
    // take seconds to get going at that rate, so the bow always reaches its speed within 100 ms.
    const BowAtContact commanded = loop_.bow();
    acceleration_ = std::max(bandAcceleration(commanded.force, *open_, pitchRatio_), commanded.speed / kLongestAttackSeconds);
    const bool ringing = bowedPeak_ > 0.0 && ringEnvelope_ > kRingingShare * bowedPeak_;
    attackBoost_ = ringing ? kRebowAcceleration : 1.0;
    bowedPeak_ = 0.0;
    gesture_ = bowing_.attackRamp ? Gesture::Attack : Gesture::Sustain;
    gestureTime_ = 0.0;
    strokeTime_ = 0.0;
    const bool bites = scaled && bowing_.attackRamp && controls_.ribbonEdge > 0.0 && controllerBeta_ <= kAttackBeta + 1e-9;
    biteShare_ = bites ? controls_.attackBite * std::clamp(1.0 - velocity / kBiteVelocity, 0.0, 1.0) *
                             std::clamp((controls_.dynamic - kBiteDynamicFloor) / (1.0 - kBiteDynamicFloor), 0.0, 1.0)
                       : 0.0;
    reversing_ = false;
    silent_ = false;
    quietPeak_ = 0.0;
    quietSamples_ = 0;
    resampler_.wake();
    meter_.bowed = meter_.sounding = true;
    startStep();
}

double StringVoice::expressionBeta() const
{
    const double beta = presetBeta_;
    if (controls_.betaScale != 1.0 && controls_.controller == ControllerKind::Gru && beta < kFarthestExpressionBeta)
        return std::min(beta * controls_.betaScale, kFarthestExpressionBeta);
    return beta;
}

bool StringVoice::onPresetNode(double beta) const
{
    const double n = loop_.string().scheme().intervals;
    return std::lround(beta * n) == std::lround(presetBeta_ * n);
}

double StringVoice::atPresetNode(double beta) const { return onPresetNode(beta) ? presetBeta_ : beta; }

bool StringVoice::bowOffPreset() const { return !onPresetNode(controllerBeta_); }

void StringVoice::followSchellengFloor()
{
    const bool held = gesture_ == Gesture::Attack || gesture_ == Gesture::Sustain;
    if (!controls_.bowFollows || !held || plucked_)
        return;
    const double n = loop_.string().scheme().intervals;
    const double node = std::round(controllerBeta_ * n);
    strokeBetaRatio_ = std::clamp(expressionBeta(), (node - 0.5) / n, (node + 0.5) / n) / presetBeta_;
    if (!bowOffPreset())
        strokeBetaRatio_ = 1.0;
}

void StringVoice::followExpressionBow()
{
    ++stepsSinceMove_;
    if (!controls_.bowFollows || gesture_ != Gesture::Sustain || reversing_ || plucked_ || pendingBeta_ > 0.0 ||
        stepsSinceMove_ < kStepsBetweenMoves)
        return;
    const double n = loop_.string().scheme().intervals;
    const double asked = expressionBeta() * n, node = std::round(controllerBeta_ * n);
    if (std::fabs(asked - node) < 0.5 + kNodeHysteresis)
        return;
    const double next = node + (asked > node ? 1.0 : -1.0);
    controllerBeta_ = atPresetNode(std::round(asked) == next ? asked / n : next / n);
    pendingBeta_ = harmonicNumber_ > 1 ? std::max(kLowestHarmonicBeta, controllerBeta_ / harmonicNumber_) : controllerBeta_;
}

// The bow slides to its new node while it grips the string, and the GRU taught there takes over
// from a clean state, as at a bow change.
void StringVoice::moveBowNow()
{
    // The string under the new point moves at v_b beta' / beta in Helmholtz motion: the bow meets
    // it half-way in dB (kGlideSpeedMatch), then the controller carries on from there.
    const double from = loop_.string().scheme().bowNode;
    const double to = static_cast<double>(std::lround(pendingBeta_ * loop_.string().scheme().intervals));
    loop_.rescaleBowSpeed(std::pow(to / from, kGlideSpeedMatch));
    loop_.string().moveBow(pendingBeta_);
    ribbonEdge_.reset();
    bowMoved_ = bowOffPreset();
    pendingBeta_ = 0.0;
    stepsSinceMove_ = 0;
    BowController* next = controller();
    loop_.setController(next);
    if (next)
        next->reset();
    followSchellengFloor();
    loop_.setDynamic(dynamic(), forceDynamic());
    loop_.markUnsteady();
}

void StringVoice::startStep()
{
    followExpressionBow();
    if (controls_.rosin != loop_.string().solver().friction().scale()) {
        loop_.string().setFrictionScale(controls_.rosin);
        ribbonEdge_.solver.setFrictionScale(controls_.rosin);
    }
    if (reversing_)
        loop_.markUnsteady();  // a step with a bow change in it is not the stroke the controller learned
}

// The bow's life on the string this sample: what the player makes of the loop's commands.
StringVoice::BowMotion StringVoice::playGesture(const BowAtContact& commanded)
{
    const double dt = loop_.secondsPerSample();
    double force = commanded.force, speed = commanded.speed;
    switch (gesture_) {
    case Gesture::Idle:
        force = speed = 0.0;
        break;
    case Gesture::Attack:
        gestureTime_ += dt;
        if (attackBoost_ * acceleration_ * gestureTime_ >= speed)
            gesture_ = Gesture::Sustain;
        else
            speed = attackBoost_ * acceleration_ * gestureTime_;
        break;
    case Gesture::Sustain:
        break;
    case Gesture::Lift:
        gestureTime_ += dt;
        force = liftStartForce_ * (1.0 - gestureTime_ / controls_.releaseSeconds);
        if (force <= 0.0) {
            force = speed = 0.0;
            gesture_ = Gesture::Idle;
            reversing_ = false;
            meter_.bowed = false;
        }
        break;
    }

    if (gesture_ == Gesture::Attack || gesture_ == Gesture::Sustain)
        force *= bite(dt);
    double velocity = loop_.direction() * speed;
    if (reversing_) {
        // The bow slows down to zero (a quarter cosine) and speeds up the other way (a quarter sine).
        reversalTime_ += dt;
        const double t = reversalTime_;
        if (t >= reversalTurn_ && loop_.direction() == reversalDirection_)
            loop_.changeDirection(-reversalDirection_);
        if (t >= reversalLength_)
            reversing_ = false;
        else if (t < reversalTurn_) {
            const double slowing = std::cos(0.5 * std::numbers::pi * t / reversalTurn_);
            velocity = reversalDirection_ * slowing * speed;
            force *= 1.0 - turnLightening_ * (1.0 - slowing);
        } else
            velocity = -reversalDirection_ * std::sin(0.5 * std::numbers::pi * (t - reversalTurn_) / (reversalLength_ - reversalTurn_)) * speed;
        loop_.markUnsteady();
    }
    if (gesture_ == Gesture::Lift)
        loop_.markUnsteady();  // a lifting bow needs no command
    contactForce_ = force;
    bowSpeed_ = velocity;
    return {force, velocity};
}

double StringVoice::bite(double dt)
{
    if (biteShare_ <= 0.0)
        return 1.0;
    strokeTime_ += dt;
    const double t = strokeTime_ - kBiteHold;
    if (t <= 0.0)
        return 1.0 + biteShare_;
    if (t >= kBiteRelease) {
        biteShare_ = 0.0;
        return 1.0;
    }
    return 1.0 + biteShare_ * 0.5 * (1.0 + std::cos(std::numbers::pi * t / kBiteRelease));
}

// A bow change begins when a held bow reaches the tip or the frog.
void StringVoice::changeBowAtStrokeEnd(double speed)
{
    const bool held = gesture_ == Gesture::Attack || gesture_ == Gesture::Sustain;
    if (!held || reversing_)
        return;
    const double s = loop_.stroke().position, end = loop_.settings().strokeEnd;
    const int direction = loop_.direction();
    if ((direction > 0 && s >= end) || (direction < 0 && s <= 1.0 - end)) {
        reversing_ = true;
        reversalDirection_ = direction;
        reversalTime_ = 0.0;
        reversalLength_ = std::max(kMinReversalSeconds, 2.0 * speed / acceleration_);
        reversalTurn_ = kStopShare * reversalLength_;
        const double loud = std::clamp((strokeVelocity_ - kLightVelocity) / kLightRamp, 0.0, 1.0);
        turnLightening_ = index_ < kLightenedStrings ? loud * (1.0 - kTurnForceShare) : 0.0;
        loop_.markUnsteady();
    }
}

float StringVoice::nextSample()
{
    if (gesture_ == Gesture::Idle && silent_)
        return 0.0f;
    if (pendingBeta_ > 0.0 && loop_.string().phase() == ContactPhase::Stick) [[unlikely]]
        moveBowNow();
    const BowMotion bow = playGesture(loop_.bow());
    // The loop commands the force for the band it learned (rosin 1); the hand presses for the rosin there is.
    double force = bow.force * controls_.forceCompensation;
    if (controls_.bowNoise > 0.0)
        force *= 1.0 + controls_.bowNoise * hair_.next(std::fabs(bow.velocity) * loop_.secondsPerSample());
    const double edge = bowMoved_ ? 0.0 : controls_.ribbonEdge;
    const StringSample out = loop_.play(force * (1.0 - edge), bow.velocity);
    if (edge > 0.0)
        loop_.string().applyRibbonEdge(ribbonEdge_, force * edge, bow.velocity);
    if (!std::isfinite(out.bridgeForce) || !std::isfinite(out.relativeVelocity)) [[unlikely]]
        return recoverFromBlowUp();
    if (touch_.touching()) {
        loop_.string().applyTouch(touch_);
        if (touch2_.touching())
            loop_.string().applyTouch(touch2_);
    }
    if (controls_.intonation > 0.0)
        intonation_.push(out.bridgeForce);
    changeBowAtStrokeEnd(std::fabs(bow.velocity));
    const double magnitude = std::fabs(out.bridgeForce);
    ringEnvelope_ = std::max(magnitude, ringEnvelope_ * envelopeDecay_);
    if (gesture_ == Gesture::Sustain)
        bowedPeak_ = std::max(bowedPeak_, magnitude);
    if (gesture_ == Gesture::Idle)
        watchRingDown(out.bridgeForce);
    else if (loop_.analyse(out))
        reportStep();
    return static_cast<float>(out.bridgeForce);
}

float StringVoice::recoverFromBlowUp()
{
    loop_.string().reset();
    ++meter_.resets;
    return 0.0f;
}

void StringVoice::watchRingDown(double bridgeForce)
{
    const double magnitude = std::fabs(bridgeForce);
    quietPeak_ = magnitude > quietPeak_ ? magnitude : quietPeak_;
    if (++quietSamples_ >= static_cast<int>(kQuietSeconds * openRate_ * pitchRatio_)) {
        if (quietPeak_ < kQuietForce) {
            loop_.string().reset();
            silent_ = true;
            meter_.sounding = false;
            resampler_.rest();
        }
        quietPeak_ = 0.0;
        quietSamples_ = 0;
    }
}

void StringVoice::reportStep()
{
    const ControlStepRecord& step = loop_.lastStep();
    meter_.nonFiniteCommands += step.nonFiniteDecision ? 1u : 0u;
    ++meter_.controlSteps;
    meter_.stickFraction = step.stickFraction;
    meter_.regime = step.regime;
    meter_.slipFrequency = step.slipFrequency;
    if (reports_) {
        StepReport r;
        r.time = hostTime_;
        r.string = index_;
        r.note = midiNote_;
        r.stickFraction = step.stickFraction;
        r.regime = step.regime;
        r.slipFrequency = step.slipFrequency;
        r.frogForce = loop_.physicalTargetFrogForce();
        r.bowSpeed = step.bowSpeed;
        r.strokePosition = step.strokePosition;
        r.direction = loop_.direction();
        r.meterSamples = meterClock_;
        r.step = step;
        if (!reports_->push(r))
            ++droppedReports_;
    }
    const double press = octavePress_.afterStep(gesture_ == Gesture::Sustain && intonation_.octaveHeard(),
                                                controls_.octavePress);
    if (press != 1.0)
        loop_.scaleLearnedForce(press);
    startStep();
}

void StringVoice::render(float* out, int n)
{
    resampler_.read(out, n);  // zeros without work once the string is at rest and its filter empty
    meter_.frogForce = loop_.physicalFrogForce();
    meter_.contactForce = contactForce_ * controls_.forceCompensation;  // what the string feels
    meter_.bowSpeed = std::fabs(bowSpeed_);
    meter_.strokePosition = loop_.stroke().position;
    meter_.beta = static_cast<double>(loop_.string().scheme().bowNode) / loop_.string().scheme().intervals;  // the node it sits on
    meter_.direction = loop_.direction();
    meter_.bowed = gesture_ != Gesture::Idle;
    meter_.sounding = !silent_;
}

void StringVoice::corruptStateForTesting()
{
    std::array<double, BowedString::kMaxGridPoints> nan{};
    nan.fill(std::numeric_limits<double>::quiet_NaN());
    BowedString& string = loop_.string();
    string.setDisplacement(std::span<const double>(nan.data(), string.displacement().size()));
}

} // namespace arco
