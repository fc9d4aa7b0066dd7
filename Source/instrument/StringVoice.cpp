#include "instrument/StringVoice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "control/ControlStep.h"
#include "diagnostics/StickSlipAnalysis.h"
#include "instrument/AttackMapping.h"

namespace arco {

namespace {

double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

// Below this bridge force, held for kQuietSeconds of a lifted bow, the string is at rest: it is set
// to exact zero (so a long ring-down never reaches subnormal numbers) and no longer simulated.
// 1e-7 N comes out near -146 dBFS, below the last bit of a 24-bit file; the G string, the slowest
// to decay, gets there about 22 s after a loud note.
constexpr double kQuietForce = 1e-7;  // N
constexpr double kQuietSeconds = 0.05;
constexpr double kLongestAttackSeconds = 0.1;
// The shortest bow change, so that a very slow bow still turns in a bounded time.
constexpr double kMinReversalSeconds = 0.01;

} // namespace

void StringVoice::prepare(int stringIndex, double hostRate, const StringControllers& controllers, StepReportQueue* reports)
{
    index_ = stringIndex;
    open_ = &kOpenStrings[static_cast<std::size_t>(stringIndex)];
    hostRate_ = hostRate;
    controllers_ = controllers;
    reports_ = reports;
    BowedStringSetup setup;
    setup.geometry.string = *open_;
    setup.geometry.beta = controls_.beta;
    string_ = BowedString(setup);
    openRate_ = string_.sampleRate();
    box_ = commandBoxFor(*open_, settings_.box);
    const double maxStep = std::ceil(settings_.stepSeconds * openRate_ * kMaxPitchRatio) + 2.0;
    const auto maxAnalysed = static_cast<std::size_t>(std::ceil(settings_.analysisFraction * maxStep)) + 2;
    velocity_.assign(maxAnalysed, 0.0);
    displacement_.assign(maxAnalysed, 0.0);
    resampler_.prepare(&StringVoice::pullSample, this);
    intonation_.prepare(openRate_ / open_->f0);
    reset();
}

void StringVoice::reset()
{
    string_.reset();
    resampler_.reset();
    intonation_.reset();
    clockScale_ = 1.0;
    gesture_ = Gesture::Idle;
    reversing_ = false;
    heldCount_ = 0;
    note_ = -1;
    midiNote_ = -1;
    pitchOffset_ = 0.0;
    direction_ = 1;
    stroke_ = {};
    contactForce_ = bowSpeed_ = 0.0;
    silent_ = true;
    quietPeak_ = 0.0;
    quietSamples_ = 0;
    sampleInStep_ = 0;
    const std::uint32_t resets = meter_.resets, nonFinite = meter_.nonFiniteCommands;
    meter_ = {};
    meter_.resets = resets;
    meter_.nonFiniteCommands = nonFinite;
    updatePitch();
}

bool StringVoice::holds(int note) const
{
    return std::find(held_.begin(), held_.begin() + heldCount_, note) != held_.begin() + heldCount_;
}

void StringVoice::setNote(int midiNote)
{
    note_ = midiNote - open_->midiNote;
    midiNote_ = midiNote;
    meter_.note = midiNote_;
    updatePitch();
}

void StringVoice::noteOn(int note, double velocity, const VoiceControls& controls)
{
    if (note < open_->midiNote || note > open_->midiNote + kMaxSemitones)
        return;
    controls_ = controls;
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
}

void StringVoice::setPitchOffset(double semitones)
{
    if (semitones == pitchOffset_)
        return;
    pitchOffset_ = semitones;
    updatePitch();
}

void StringVoice::setControls(const VoiceControls& controls)
{
    const bool retuned = controls.tuning != controls_.tuning;
    controls_ = controls;
    const double a = controls_.intonation;
    // The ear's correction, and the hand's move from the string table's open pitch to its target.
    const double scale = a > 0.0 ? intonation_.clockScale(a) * std::exp2(a * equalTemperedOffsetCents(*open_) / 1200.0) : 1.0;
    if (retuned || scale != clockScale_) {
        clockScale_ = scale;
        updatePitch();
    }
}

void StringVoice::updatePitch()
{
    const double semitones = (note_ < 0 ? 0.0 : note_) + pitchOffset_ + (open_ ? controls_.tuning.semitones(note_ < 0 ? open_->midiNote : midiNote_) : 0.0);
    pitchRatio_ = clamp(std::exp2(semitones / 12.0), 1.0 / kMaxPitchRatio, kMaxPitchRatio);
    resampler_.setRatio(hostRate_ / (openRate_ * pitchRatio_ * clockScale_));
    meter_.pitchHz = open_ ? open_->f0 * pitchRatio_ : 0.0;
}

BowController* StringVoice::controller() const
{
    switch (controls_.controller) {
    case ControllerKind::Gru:
        return controllers_.gru;
    case ControllerKind::Mlp:
        return controllers_.mlp;
    case ControllerKind::Lookup:
        return controllers_.lookup;
    case ControllerKind::Manual:
        break;
    }
    return nullptr;
}

double StringVoice::physicalFrogForce() const
{
    // The frog force a player would feel: what makes the present contact force at the true s.
    const double ramp = static_cast<double>(sampleInStep_) / samplesPerStep_;
    const double command = rampFrom_.frogForce + (rampTo_.frogForce - rampFrom_.frogForce) * ramp;
    return command * transmissionAt(progress()) / transmissionAt(stroke_.position);
}

double StringVoice::transmissionAt(double position) const { return 1.0 - (1.0 - controls_.alphaTip) * position; }

void StringVoice::turnController()
{
    // Keep the contact force continuous through the change of frame, and start the controller on
    // a fresh stroke from its frog.
    const double before = transmissionAt(progress());
    direction_ = -reversalDirection_;
    const double scale = before / transmissionAt(progress());
    learned_.frogForce = clamp(learned_.frogForce * scale, box_.frogForceMin, box_.frogForceMax);
    rampFrom_.frogForce *= scale;
    rampTo_.frogForce *= scale;
    if (BowController* c = controller())
        c->reset();
}

BowCommands StringVoice::appliedTarget() const
{
    // The manual commands are the player's, not bound by the controllers' box (a bow lighter than
    // the box allows is a sound of its own), and the frog force acts at the true bow position:
    // expressed in the controller's frame so that the contact force is alpha(s) F_manual.
    const BowCommands manual{controls_.manualFrogForce * transmissionAt(stroke_.position) / transmissionAt(progress()),
                             controls_.manualBowSpeed};
    if (controls_.controller == ControllerKind::Manual || controller() == nullptr)
        return manual;
    const double w = clamp(controls_.controllerAmount, 0.0, 1.0);
    return {w * learned_.frogForce + (1.0 - w) * manual.frogForce, w * learned_.bowSpeed + (1.0 - w) * manual.bowSpeed};
}

void StringVoice::startStroke(const VoiceControls& controls, double velocity)
{
    controls_ = controls;
    if (controls_.beta != string_.setup().geometry.beta)
        string_.moveBow(controls_.beta);
    if (controls_.strokeMode == StrokeModeKind::DownBowFromFrog || meter_.controlSteps == 0) {
        stroke_.position = 0.0;
        direction_ = 1;
    } else {
        // Alternate bows, going on from where the bow is; turn at once if too little bow is left.
        direction_ = -direction_;
        if (direction_ > 0 && stroke_.position > 0.85)
            direction_ = -1;
        if (direction_ < 0 && stroke_.position < 0.15)
            direction_ = 1;
    }
    stroke_.alphaTip = controls_.alphaTip;
    stroke_.bowLength = settings_.bowLength;
    // The manual bow is the parameters' force and speed, as a player holds them: velocity shapes only its attack.
    noteDynamic_ = controls_.controller == ControllerKind::Manual ? 1.0 : velocityDynamic(velocity);
    const Attack attack = attackFor(velocity, *open_, pitchRatio_);
    learned_ = {clamp(attack.contactForce / transmissionAt(progress()), box_.frogForceMin, box_.frogForceMax),
                clamp(settings_.amplitudeReferenceSpeed, box_.bowSpeedMin, box_.bowSpeedMax)};
    if (BowController* c = controller())
        c->reset();
    rampFrom_ = rampTo_ = appliedTarget();
    // On the Guettler band for the force; but a very light bow (manual, far below the box) would
    // take seconds to get going at that rate, so the bow always reaches its speed within 100 ms.
    const double speed = dynamic() * rampTo_.bowSpeed;
    acceleration_ = std::max(bandAcceleration(dynamic() * transmissionAt(progress()) * rampTo_.frogForce, *open_, pitchRatio_),
                             speed / kLongestAttackSeconds);
    gesture_ = Gesture::Attack;
    gestureTime_ = 0.0;
    reversing_ = false;
    silent_ = false;
    quietPeak_ = 0.0;
    quietSamples_ = 0;
    meter_.bowed = meter_.sounding = true;
    startStep();
}

void StringVoice::startStep()
{
    if (controls_.rosin != string_.solver().friction().scale())
        string_.setFrictionScale(controls_.rosin);
    stepRate_ = openRate_ * pitchRatio_;
    samplesPerStep_ = std::max(2, static_cast<int>(std::lround(settings_.stepSeconds * stepRate_)));
    analysedSamples_ = std::clamp(static_cast<int>(std::lround(settings_.analysisFraction * samplesPerStep_)), 2,
                                  std::min(samplesPerStep_, static_cast<int>(velocity_.size())));
    sampleInStep_ = 0;
    stepStartPosition_ = stroke_.position;
    stepStartProgress_ = progress();
    stepSawReversal_ = reversing_;
}

float StringVoice::nextSample()
{
    if (gesture_ == Gesture::Idle && silent_)
        return 0.0f;
    const double dt = 1.0 / (openRate_ * pitchRatio_);  // s of sounding time per string sample
    stroke_.alphaTip = controls_.alphaTip;

    const double ramp = static_cast<double>(sampleInStep_) / samplesPerStep_;
    const double frogForce = rampFrom_.frogForce + (rampTo_.frogForce - rampFrom_.frogForce) * ramp;
    double speed = dynamic() * (rampFrom_.bowSpeed + (rampTo_.bowSpeed - rampFrom_.bowSpeed) * ramp);
    double force = dynamic() * transmissionAt(progress()) * frogForce;
    switch (gesture_) {
    case Gesture::Idle:
        force = speed = 0.0;
        break;
    case Gesture::Attack:
        gestureTime_ += dt;
        if (acceleration_ * gestureTime_ >= speed)
            gesture_ = Gesture::Sustain;
        else
            speed = acceleration_ * gestureTime_;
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

    double velocity = direction_ * speed;
    if (reversing_) {
        // The bow slows down, passes through zero and speeds up the other way, half a cosine.
        reversalTime_ += dt;
        const double x = reversalTime_ / reversalLength_;
        if (x >= 0.5 && direction_ == reversalDirection_)
            turnController();
        if (x >= 1.0)
            reversing_ = false;
        else
            velocity = reversalDirection_ * std::cos(std::numbers::pi * x) * speed;
        stepSawReversal_ = true;
    }
    contactForce_ = force;
    bowSpeed_ = velocity;

    const StringSample out = string_.step(force, velocity);
    if (!std::isfinite(out.bridgeForce) || !std::isfinite(out.relativeVelocity)) [[unlikely]] {
        string_.reset();
        ++meter_.resets;
        return 0.0f;
    }
    if (controls_.intonation > 0.0)
        intonation_.push(out.bridgeForce);

    stroke_.position = clamp(stroke_.position + velocity * dt / stroke_.bowLength, 0.0, 1.0);
    const bool held = gesture_ == Gesture::Attack || gesture_ == Gesture::Sustain;
    if (held && !reversing_) {
        const bool atTip = direction_ > 0 && stroke_.position >= settings_.strokeEnd;
        const bool atFrog = direction_ < 0 && stroke_.position <= 1.0 - settings_.strokeEnd;
        if (atTip || atFrog) {
            reversing_ = true;
            reversalDirection_ = direction_;
            reversalTime_ = 0.0;
            reversalLength_ = std::max(kMinReversalSeconds, 2.0 * speed / acceleration_);
            stepSawReversal_ = true;
        }
    }

    if (gesture_ != Gesture::Idle) {
        const int analysed = sampleInStep_ - (samplesPerStep_ - analysedSamples_);
        if (analysed >= 0) {
            velocity_[static_cast<std::size_t>(analysed)] = out.relativeVelocity;
            displacement_[static_cast<std::size_t>(analysed)] = out.bowDisplacement;
        }
        if (++sampleInStep_ >= samplesPerStep_)
            finishStep();
    } else {
        const double magnitude = std::fabs(out.bridgeForce);
        quietPeak_ = magnitude > quietPeak_ ? magnitude : quietPeak_;
        if (++quietSamples_ >= static_cast<int>(kQuietSeconds * openRate_ * pitchRatio_)) {
            if (quietPeak_ < kQuietForce) {
                string_.reset();
                silent_ = true;
                meter_.sounding = false;
            }
            quietPeak_ = 0.0;
            quietSamples_ = 0;
        }
    }
    return static_cast<float>(out.bridgeForce);
}

void StringVoice::finishStep()
{
    const double pitch = stepRate_ / openRate_;
    StickSlipInput input;
    input.relativeVelocity = {velocity_.data(), static_cast<std::size_t>(analysedSamples_)};
    input.bowDisplacement = {displacement_.data(), static_cast<std::size_t>(analysedSamples_)};
    input.sampleRate = stepRate_;
    input.nominalF0 = open_->f0 * pitch;
    input.tolerance = settings_.stickTolerance;
    const StickSlipMetrics m = analyseStickSlip(input);

    // The same features a string stopped at this pitch would give: the displacement of the open
    // scheme is the stopped string's times the pitch ratio.
    const double targetF0 = open_->f0 * pitch;
    const double beta = string_.setup().geometry.beta;
    const double targetAmplitude = settings_.amplitudeReferenceSpeed * dynamic() * (1.0 - beta) / targetF0;
    const BowCommands during = rampTo_;
    const ControlFeatures z = controlFeatures(m, stepStartProgress_, m.displacementPeakToPeak / pitch, targetF0,
                                              targetAmplitude, learned_, settings_);
    // The controller is asked on held, steady strokes only: a step with a bow change in it is not
    // the stroke it was trained on, and a lifting bow needs no command.
    BowController* c = controller();
    const bool consult = c && controls_.controller != ControllerKind::Manual && !stepSawReversal_ &&
                         (gesture_ == Gesture::Attack || gesture_ == Gesture::Sustain);
    if (consult) {
        const ControlContext context{progress(), learned_.frogForce, learned_.bowSpeed, &settings_, box_};
        bool nonFinite = false;
        learned_ = applyIncrement(learned_, c->decide(z, context), settings_, box_, nonFinite);
        meter_.nonFiniteCommands += nonFinite ? 1u : 0u;
    }
    rampFrom_ = rampTo_;
    rampTo_ = appliedTarget();

    ++meter_.controlSteps;
    meter_.stickFraction = m.stickFraction;
    meter_.regime = m.regime;
    meter_.slipFrequency = m.slipFrequency;
    if (reports_) {
        StepReport r;
        r.time = hostTime_;
        r.string = index_;
        r.note = midiNote_;
        r.stickFraction = m.stickFraction;
        r.regime = m.regime;
        r.slipFrequency = m.slipFrequency;
        r.frogForce = physicalFrogForce();
        r.bowSpeed = during.bowSpeed * dynamic();
        r.strokePosition = stepStartPosition_;
        r.direction = direction_;
        r.cepstralPeakProminence = outputCpp_;
        if (!reports_->push(r))
            ++droppedReports_;
    }
    startStep();
}

void StringVoice::render(float* out, int n)
{
    if (gesture_ == Gesture::Idle && silent_) {
        std::fill(out, out + n, 0.0f);
    } else {
        resampler_.read(out, n);
    }
    meter_.frogForce = physicalFrogForce();
    meter_.contactForce = contactForce_;
    meter_.bowSpeed = std::fabs(bowSpeed_);
    meter_.strokePosition = stroke_.position;
    meter_.direction = direction_;
    meter_.bowed = gesture_ != Gesture::Idle;
    meter_.sounding = !silent_;
}

void StringVoice::corruptStateForTesting()
{
    std::array<double, BowedString::kMaxGridPoints> nan{};
    nan.fill(std::numeric_limits<double>::quiet_NaN());
    string_.setDisplacement(std::span<const double>(nan.data(), string_.displacement().size()));
}

} // namespace arco
