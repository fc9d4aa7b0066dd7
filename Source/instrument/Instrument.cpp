#include "instrument/Instrument.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "instrument/Articulation.h"
#include "instrument/ControllerBank.h"
#include "instrument/ExpressionDynamics.h"
#include "instrument/LeftHand.h"
#include "instrument/NoteLevel.h"
#include "instrument/ParameterRamps.h"
#include "instrument/StringAssignment.h"
#include "instrument/StringVoice.h"
#include "instrument/SympatheticStrings.h"
#include "instrument/ViolinBody.h"
#include "midi/MidiExpression.h"
#include "util/FloatingPointEnvironment.h"
#include "util/ResourceLocator.h"

namespace arco {

namespace {

// Everything slower than the audio rate (parameter ramps, vibrato, pitch bend) advances on a grid
// of this many host samples, counted from prepare(): the same instants whatever the block size.
constexpr int kControlGrid = 16;
// Bridge force (N) to output. Measured with arco_listen chord (docs/levels.md): four strings
// bowed at velocity 127, on the open strings and on chords of the body's hottest notes, peak at
// -2.4 dBFS at most at 0 dB of output gain; a single note sits near -24 dBFS RMS.
constexpr double kOutputScale = 0.16;

// The share of ribbon_edge the hair's far edge keeps at expression 0 (the bow tilted for piano):
// at 0 the soft, slow bows on G went rough (periodic 0.78 at expression 0, 0.40 at 0.25, with
// ribbon_edge 0.1 throughout); any edge at all darkens D by ~6 %, so pp keeps some of it too and a
// crescendo still brightens.
constexpr double kTiltedEdge = 0.3;
// The open strings balanced: a Helmholtz bridge force is 2 Z v_b / beta at its jump, so at equal
// bow speed the G string (Z = 0.318) pushes the bridge 4 dB harder than the A (0.200) and the E
// (0.180) 1 dB softer. Each string's signal into the body is scaled by Z_A / Z, so equal bowing
// gives equal force on the bridge; the raw bridge force (body amount 0) stays in newtons.
double stringBalance(std::size_t string) { return kOpenStrings[2].impedance / kOpenStrings[string].impedance; }
// How fast a string's level into the body follows its pitch (NoteLevel).
constexpr double kLevelSeconds = 0.01;

// Each string's left hand draws its own random stream (LeftHand.h): the strings' vibratos differ.
constexpr std::array<std::uint64_t, kStringCount> kHandSeeds{0x5eed0001, 0x5eed0002, 0x5eed0003, 0x5eed0004};

// A note that a split glide starts on its new string once the old one has slid half-way.
struct PendingStart {
    int note = -1;  // -1: none
    double velocity = 0.0;
    int ticks = 0;  // control-grid ticks left before it starts
    double semitones = 0.0, seconds = 0.0;  // the whole glide
};

} // namespace

struct Instrument::Impl {
    explicit Impl(const InstrumentSetup& s)
        : setup(s), bank(resourceDirectory(s.resources), s.loadLearnedControllers)
    {
    }

    InstrumentSetup setup;
    ControllerBank bank;
    std::array<StringVoice, kStringCount> voices;
    ParameterRamps parameters;
    double rate = 0.0;
    int chunk = 0;  // largest segment rendered at once (the prepared block size)
    std::array<std::vector<float>, kStringCount> buffers;
    ViolinBody body;                                 // the mix's
    ViolinBody side;                                 // the mix's antisymmetric radiation, run for stereo only
    NoteLevel noteLevel;                             // each string's level into the body, by its pitch
    std::array<double, kStringCount> levelGain{};    // smoothed noteLevel.gain of each string's pitch
    std::array<bool, kStringCount> sounding{};
    double levelSmoothing = 0.0;                     // one-pole coefficient per control-grid tick
    std::array<ViolinBody, kStringCount> stemBodies;  // each string's, run only when stems are asked for
    SympatheticStrings sympathetic;                  // the strings at rest, ringing with the bridge
    std::array<double, kStringCount> sympatheticTuning{};  // the open pitches it was tuned to (0: not yet)
    // The CPP meter reads the raw bridge force at 44.1 or 48 kHz: above that rate the input is
    // averaged down by a whole factor first (the quefrency band ends at 1.25 kHz). The meter
    // itself runs on the reader's thread (MeterReader); here the samples are only queued.
    MeterInput meterInput;
    std::atomic<double> meterRate{0.0};
    std::uint64_t meterSamples = 0;  // samples queued since construction (marks not counted)
    std::uint64_t meterSamplesAtGrid = 0;  // ... by the current grid cell's start
    bool meterMarkDue = true;        // the next queued value is a mark (after a reset or a drop)
    int cppDecimation = 1, cppPhase = 0;
    double cppSum = 0.0;
    std::vector<float> cppInput;
    std::uint64_t samplesDone = 0;
    MidiExpression midi;        // channels, bends, pressures, MPE (midi/MidiExpression.h)
    MidiLearnMap midiMap;       // CC -> parameter
    std::array<LeftHand, kStringCount> hands{LeftHand(kHandSeeds[0]), LeftHand(kHandSeeds[1]), LeftHand(kHandSeeds[2]),
                                             LeftHand(kHandSeeds[3])};
    std::array<PendingStart, kStringCount> pending{};
    std::array<bool, kStringCount> liftAfterGlide{};  // the old string of a split glide
    std::array<int, kStringCount> fingerLiftTicks{};  // control ticks until the string's finger lifts (0: none due)
    int lastNote = -1, lastString = -1;               // the last note started, for portamento
    TripleBuffer<InstrumentMeters> meters;
    StepReportQueue reports;
    InstrumentMeters snapshot;

    // The controls every string shares; `expressionFactor` is one string's pressure on its
    // expression (midi/MidiExpression.h), 1 for none.
    VoiceControls controls(double expressionFactor = 1.0) const
    {
        VoiceControls c;
        c.controller = static_cast<ControllerKind>(static_cast<int>(parameters.value(ParameterId::Controller)));
        c.controllerAmount = parameters.value(ParameterId::ControllerAmount);
        c.manualFrogForce = parameters.value(ParameterId::ManualFrogForce);
        c.manualBowSpeed = parameters.value(ParameterId::ManualBowSpeed);
        c.alphaTip = parameters.value(ParameterId::AlphaTip);
        c.rosin = parameters.value(ParameterId::Rosin);
        c.forceCompensation = c.controller == ControllerKind::Manual
                                  ? 1.0
                                  : std::pow(c.rosin, -parameters.value(ParameterId::RosinCompensation));
        const BowDynamic d = expressionDynamic(parameters.value(ParameterId::Expression) * expressionFactor,
                                               parameters.value(ParameterId::ExpressionRange),
                                               parameters.value(ParameterId::ExpressionPress),
                                               parameters.value(ParameterId::ExpressionBow));
        c.dynamic = d.speed;
        c.forceDynamic = d.force;
        c.betaScale = d.beta;
        c.bowFollows = parameters.value(ParameterId::ExpressionBow) > 0.0;
        c.releaseSeconds = parameters.value(ParameterId::ReleaseTime) * 1e-3;
        c.beta = parameters.value(ParameterId::Beta);
        c.strokeMode = static_cast<StrokeModeKind>(static_cast<int>(parameters.value(ParameterId::StrokeMode)));
        c.intonation = parameters.value(ParameterId::Intonation);
        c.bowNoise = parameters.value(ParameterId::BowNoise);
        c.attackBite = parameters.value(ParameterId::AttackBite);
        // A player tilts the bow for piano and plays forte on flat hair: the far edge carries its
        // full share at expression 1 and kTiltedEdge of it at 0 (a tilted ribbon still touches
        // the string across a few millimetres). With expression_range 0 expression moves nothing,
        // the tilt included.
        const double expression = std::clamp(parameters.value(ParameterId::Expression) * expressionFactor, 0.0, 1.0);
        const double flatHair = parameters.value(ParameterId::ExpressionRange) > 0.0
                                    ? kTiltedEdge + (1.0 - kTiltedEdge) * expression
                                    : 1.0;
        // The bow that expression moves (expression_bow) was taught and measured on the point
        // contact; with the edge, D4 moved to beta 0.14 at pp speaks in another regime (centroid
        // 2424 Hz against 1311 Hz), so while expression has moved the bow off the preset's grid node
        // the voice lifts the edge (StringVoice::bowOffPreset).
        c.ribbonEdge = parameters.value(ParameterId::RibbonEdge) * flatHair;
        c.octavePress = parameters.value(ParameterId::OctavePress);
        c.tuning.a4 = parameters.value(ParameterId::TuningA4);
        for (int k = 0; k < kPitchClasses; ++k)
            c.tuning.cents[static_cast<std::size_t>(k)] = parameters.value(centsParameterFor(k));
        c.articulation = articulation();
        c.pizzicatoPosition = parameters.value(ParameterId::PizzicatoPosition);
        c.pizzicatoWidth = parameters.value(ParameterId::PizzicatoWidth);
        return c;
    }

    ArticulationKind articulation() const
    {
        return static_cast<ArticulationKind>(static_cast<int>(parameters.value(ParameterId::Articulation)));
    }

    LeftHandControls handControls() const
    {
        LeftHandControls h;
        h.vibratoDepthCents = parameters.value(ParameterId::VibratoDepth);
        h.vibratoRateHz = parameters.value(ParameterId::VibratoRate);
        h.vibratoFadeInSeconds = parameters.value(ParameterId::VibratoFadeIn) * 1e-3;
        h.vibratoVariation = parameters.value(ParameterId::VibratoVariation);
        h.humanise = parameters.value(ParameterId::Humanise);
        return h;
    }

    MidiSettings midiSettings() const
    {
        MidiSettings m;
        m.mpe = parameters.value(ParameterId::Mpe) >= 0.5;
        m.bendRange = parameters.value(ParameterId::BendRange);
        m.memberBendRange = parameters.value(ParameterId::MpeBendRange);
        m.pressure = static_cast<PressureTargetKind>(static_cast<int>(parameters.value(ParameterId::PressureTarget)));
        m.polyPressure = static_cast<PressureTargetKind>(static_cast<int>(parameters.value(ParameterId::PolyPressureTarget)));
        return m;
    }

    // The controls of one string: its own expression (pressure) and bow position (MPE's CC74).
    VoiceControls controlsFor(std::size_t string, const MidiSettings& m) const
    {
        const int k = static_cast<int>(string);
        VoiceControls c = controls(midi.expressionFactor(k, m));
        c.beta = midi.beta(k, c.beta, m);
        return c;
    }

    // The string's pitch offset now: its bend (its own channel's under MPE) and its left hand,
    // advanced by `seconds`; pressure may deepen its vibrato (midi/MidiExpression.h).
    void moveFinger(std::size_t k, double seconds, const LeftHandControls& hand, const MidiSettings& m)
    {
        LeftHandControls own = hand;
        own.vibratoDepthCents = midi.vibratoDepthCents(static_cast<int>(k), hand.vibratoDepthCents, m);
        const double offset = hands[k].advance(seconds, own, voices[k].stopped());
        voices[k].setPitchOffset(midi.bendSemitones(static_cast<int>(k), m) + offset);
    }

    void tick()
    {
        parameters.advance(kControlGrid);
        const double seconds = kControlGrid / rate;
        const double mute = parameters.value(ParameterId::Sordino);
        const bool bodyChanged = mute != body.variant().muteGrams;
        if (bodyChanged) {
            body.setMute(mute);
            side.setMute(mute);
            for (ViolinBody& b : stemBodies)
                b.setMute(mute);
        }
        const MidiSettings m = midiSettings();
        const LeftHandControls hand = handControls();
        NoteTuning tuning;  // the same for every string: the sympathetic banks' open pitches follow it
        double intonation = 0.0;
        for (std::size_t k = 0; k < voices.size(); ++k) {
            StringVoice& v = voices[k];
            const VoiceControls c = controlsFor(k, m);
            v.setControls(c);
            tuning = c.tuning;
            intonation = c.intonation;
            if (pending[k].note >= 0 && --pending[k].ticks <= 0)
                startPending(k, c);
            moveFinger(k, seconds, hand, m);
            if (fingerLiftTicks[k] > 0 && --fingerLiftTicks[k] == 0)
                v.liftFinger();
            if (liftAfterGlide[k] && !hands[k].gliding()) {
                v.liftBow();  // the old string of a split glide: the bow has crossed
                liftAfterGlide[k] = false;
            }
            // The level follows the sounding pitch over ~10 ms: a legato change or a bend glides.
            // A string starting from rest takes its note's level at once.
            if (!v.silent()) {
                const double target = stringBalance(k) * noteLevel.gain(v.meter().pitchHz);
                levelGain[k] = sounding[k] ? levelGain[k] + levelSmoothing * (target - levelGain[k]) : target;
            }
            sounding[k] = !v.silent();
        }
        tuneSympathetic(bodyChanged, tuning, intonation);
    }

    // The strings at rest listen to the bridge; they are tuned to their open pitches (NoteTuning.h,
    // as a string's free vibration is) and hear the body's mobility, the mute's included.
    void tuneSympathetic(bool bodyChanged, const NoteTuning& noteTuning, double intonation)
    {
        const double coupling = parameters.value(ParameterId::Sympathetic);
        if (coupling > 0.0 || sympathetic.active()) {
            std::array<double, kStringCount> tuning{};
            for (std::size_t k = 0; k < tuning.size(); ++k)
                tuning[k] = std::exp2(noteTuning.semitones(kOpenStrings[k].midiNote) / 12.0 +
                                      intonation * equalTemperedOffsetCents(kOpenStrings[k]) / 1200.0);
            if (bodyChanged || tuning != sympatheticTuning) {
                sympatheticTuning = tuning;
                sympathetic.retune(body.variant(), tuning, coupling);
            } else if (coupling != sympathetic.coupling()) {
                sympathetic.setCoupling(coupling);
            }
            for (std::size_t k = 0; k < voices.size(); ++k)
                sympathetic.setListening(static_cast<int>(k), voices[k].silent());
            sympathetic.flushTiny();
        } else if (bodyChanged) {
            sympatheticTuning = {};  // retuned when it is next turned on
        }
    }

    void apply(const InstrumentEvent& e)
    {
        switch (e.type) {
        case EventType::NoteOn:
            noteOn(e.number, e.value, e.channel);
            break;
        case EventType::NoteOff:
            for (PendingStart& p : pending)
                if (p.note == e.number)
                    p.note = -1;  // released before its split glide reached it
            noteOff(e.number, e.channel);
            break;
        case EventType::ControlChange: {
            const ControlResult r = midi.controlChange(e.channel, e.number, e.value, midiSettings(), midiMap);
            for (int i = 0; i < r.count; ++i)
                parameters.set(r.changes[static_cast<std::size_t>(i)].id, r.changes[static_cast<std::size_t>(i)].value);
            break;
        }
        case EventType::PitchBend:
            midi.pitchBend(e.channel, e.value, midiSettings());
            break;
        case EventType::ChannelPressure:
            midi.channelPressure(e.channel, e.value, midiSettings());
            break;
        case EventType::PolyPressure:
            for (int k = 0; k < kStringCount; ++k)
                if (voices[static_cast<std::size_t>(k)].holds(e.number))
                    midi.polyPressure(k, e.value);
            break;
        case EventType::Parameter:
            if (e.number >= 0 && e.number < kParameterCount)
                parameters.set(static_cast<ParameterId>(e.number), e.value);
            break;
        case EventType::AllNotesOff:
            for (StringVoice& v : voices)
                v.liftBow();
            pending.fill({});
            break;
        }
    }

    void noteOn(int note, double velocity, int channel)
    {
        if (isStringKeyswitch(note)) {
            parameters.set(ParameterId::StringSelect, stringChoiceFromKeyswitch(note));
            return;
        }
        if (isArticulationKeyswitch(note)) {
            parameters.set(ParameterId::Articulation, articulationFromKeyswitch(note));
            return;
        }
        const ArticulationKind kind = articulation();
        const auto choice = static_cast<StringChoice>(static_cast<int>(parameters.value(ParameterId::StringSelect)));
        // A harmonic is played at its sounding pitch: the string is chosen for the stopped note.
        const int string = assignString(note - harmonicInterval(kind), choice);
        if (string < 0)
            return;
        const auto k = static_cast<std::size_t>(string);
        // A note already sounding elsewhere moves to its new string: one finger, one note.
        for (std::size_t j = 0; j < voices.size(); ++j) {
            if (j != k && voices[j].holds(note))
                voices[j].noteOff(note);
            if (pending[j].note == note)
                pending[j].note = -1;
        }
        liftAfterGlide[k] = false;
        pending[k].note = -1;
        scheduleFingerLifts(k);
        const MidiSettings m = midiSettings();
        midi.noteStarted(string, channel);
        const VoiceControls c = controlsFor(k, m);
        const LeftHandControls hand = handControls();
        // An MPE note takes its channel's bend from the first sample, not the next control tick.
        if (m.mpe)
            voices[k].setPitchOffset(midi.bendSemitones(string, m));
        const double threshold = parameters.value(ParameterId::PortamentoVelocity);
        const bool slide = kind != ArticulationKind::Pizzicato && threshold > 0.0 && velocity * 127.0 < threshold &&
                           lastString >= 0 && lastNote != note && voices[static_cast<std::size_t>(lastString)].legato() &&
                           voices[static_cast<std::size_t>(lastString)].holds(lastNote);
        if (slide) {
            // Portamento: the finger slides from the pitch it is at to the new note (LeftHand.h).
            const auto from = static_cast<std::size_t>(lastString);
            const double fromPitch =
                kOpenStrings[from].midiNote + voices[from].soundingSemitones() + hands[from].glideOffset();
            const double semitones = note - fromPitch;
            const double seconds = parameters.value(ParameterId::PortamentoTime) * 1e-3;
            if (from == k) {
                hands[k].glide(semitones, seconds, 0.0, 1.0, -semitones);
                voices[k].noteOn(note, velocity, c);
            } else {
                // Across strings: the old string slides half-way, then the new one takes over.
                hands[from].glide(semitones, seconds, 0.0, 0.5, 0.0);
                liftAfterGlide[from] = true;
                pending[k] = {note, velocity, std::max(1, static_cast<int>(std::lround(0.5 * seconds * rate / kControlGrid))),
                              semitones, seconds};
            }
        } else {
            if (voices[k].legato())
                hands[k].endGlide();  // a finger change without a slide
            else
                hands[k].startNote();
            hands[k].landFinger(hand.humanise);
            const double varied = std::clamp(velocity * hands[k].bowVariation(hand.humanise), 0.0, 1.0);
            voices[k].noteOn(note, voices[k].legato() ? velocity : varied, c);
        }
        moveFinger(k, 0.0, hand, m);
        lastNote = note;
        lastString = string;
    }

    // A note starts on string k: the fingers still down on the other strings' ringing notes lift
    // (finger_lift ms from now); k's own, if due, no longer: a new note there places its finger.
    void scheduleFingerLifts(std::size_t k)
    {
        fingerLiftTicks[k] = 0;
        const double delay = parameters.value(ParameterId::FingerLift) * 1e-3;
        if (delay <= 0.0)
            return;
        const int ticks = std::max(1, static_cast<int>(std::lround(delay * rate / kControlGrid)));
        for (std::size_t j = 0; j < voices.size(); ++j)
            if (j != k && voices[j].ringsStopped() && fingerLiftTicks[j] == 0)
                fingerLiftTicks[j] = ticks;
    }

    void startPending(std::size_t k, const VoiceControls& c)
    {
        const PendingStart p = pending[k];
        pending[k].note = -1;
        hands[k].startNote();
        hands[k].glide(p.semitones, p.seconds, 0.5, 1.0, -p.semitones);
        voices[k].noteOn(p.note, p.velocity, c);
    }

    void noteOff(int note, int channel)
    {
        // Under MPE two member channels may hold the same note number: the channel's own string first.
        const MidiSettings m = midiSettings();
        if (m.mpe)
            for (int k = 0; k < kStringCount; ++k)
                if (midi.memberChannelOf(k, m) == channel && voices[static_cast<std::size_t>(k)].noteOff(note))
                    return;
        for (StringVoice& v : voices)
            if (v.noteOff(note))
                return;
    }

    void renderSegment(float* out, int n, std::span<float* const> stems, int offset, float* right)
    {
        const double gain = kOutputScale * std::pow(10.0, parameters.value(ParameterId::OutputGain) / 20.0);
        const double wet = parameters.value(ParameterId::BodyAmount);
        const double width = right ? parameters.value(ParameterId::StereoWidth) : 0.0;
        // Segments never cross the grid, so the grid cell's start is the same whatever the block size.
        const double time = static_cast<double>(samplesDone - samplesDone % kControlGrid) / rate;
        // The reports' CPP clock too: the meter input queued by the grid instant, whatever the block size.
        if (samplesDone % kControlGrid == 0)
            meterSamplesAtGrid = meterSamples;
        for (std::size_t k = 0; k < voices.size(); ++k) {
            voices[k].setHostTime(time);
            voices[k].setMeterClock(meterSamplesAtGrid);
            voices[k].render(buffers[k].data(), n);
        }
        const bool withStems = stems.size() == voices.size();
        const bool ringing = sympathetic.active();
        // A string taken up by a note (an event: the segment starts there) stops listening at
        // once, so that it never hears itself; it listens again from the tick after it falls silent.
        if (ringing)
            for (std::size_t k = 0; k < voices.size(); ++k)
                if (!voices[k].silent())
                    sympathetic.setListening(static_cast<int>(k), false);
        int metered = 0;
        for (int i = 0; i < n; ++i) {
            const auto at = static_cast<std::size_t>(i);
            double raw = 0.0, leveled = 0.0;
            for (std::size_t k = 0; k < voices.size(); ++k) {
                raw += buffers[k][at];
                leveled += levelGain[k] * buffers[k][at];
            }
            if (ringing) {  // the strings at rest, driven by the force the body hears, push on it too
                const double r = sympathetic.process(leveled);
                raw += r;
                leveled += r;
            }
            const double mono = (1.0 - wet) * raw + wet * body.process(leveled);
            if (right) {
                // Run whenever stereo is asked for, so that a width rising from 0 starts from the
                // side body's true state.
                const double s = width * wet * side.process(leveled);
                out[i] = static_cast<float>(gain * (mono + s));
                right[i] = static_cast<float>(gain * (mono - s));
            } else {
                out[i] = static_cast<float>(gain * mono);
            }
            // The body is linear, so the stems' bodies sum to the mix's (to rounding).
            if (withStems)
                for (std::size_t k = 0; k < voices.size(); ++k) {
                    double x = buffers[k][at], into = levelGain[k] * x;
                    if (ringing) {
                        const double r = sympathetic.reaction(static_cast<int>(k));
                        x += r;
                        into += r;
                    }
                    stems[k][offset + i] = static_cast<float>(gain * ((1.0 - wet) * x + wet * stemBodies[k].process(into)));
                }
            cppSum += raw;
            if (++cppPhase == cppDecimation) {
                cppInput[static_cast<std::size_t>(metered++)] = static_cast<float>(cppSum / cppDecimation);
                cppSum = 0.0;
                cppPhase = 0;
            }
        }
        queueMeterInput(cppInput.data(), metered);
    }

    bool queueMeterMark()
    {
        const float mark = std::numeric_limits<float>::quiet_NaN();
        meterMarkDue = meterInput.pushSome(&mark, 1) == 0;
        return !meterMarkDue;
    }

    // Copies only: the reader computes. A full FIFO drops the samples and marks the gap.
    void queueMeterInput(const float* x, int n)
    {
        if (n <= 0 || (meterMarkDue && !queueMeterMark()))
            return;
        const std::size_t queued = meterInput.pushSome(x, static_cast<std::size_t>(n));
        meterSamples += queued;
        meterMarkDue = queued < static_cast<std::size_t>(n);
    }

    void publishMeters(int n, const float* out)
    {
        InstrumentMeters& m = meters.writeSlot();
        float peak = 0.0f;
        for (int i = 0; i < n; ++i)
            peak = std::max(peak, std::fabs(out[i]));
        std::uint32_t dropped = 0;
        for (std::size_t k = 0; k < voices.size(); ++k) {
            m.strings[k] = voices[k].meter();
            dropped += voices[k].droppedReports();
        }
        m.peak = peak;
        m.samplesProcessed = samplesDone;
        m.droppedStepReports = dropped;
        meters.publish();
    }
};

Instrument::Instrument(const InstrumentSetup& setup) : impl_(std::make_unique<Impl>(setup)) {}

Instrument::~Instrument() = default;

void Instrument::prepare(double sampleRate, int maxBlockSize)
{
    if (!(sampleRate >= 44100.0 && sampleRate <= 192000.0))
        throw std::invalid_argument("sample rate must be 44100..192000 Hz, got " + std::to_string(sampleRate));
    Impl& s = *impl_;
    s.rate = sampleRate;
    s.chunk = std::clamp(maxBlockSize, kControlGrid, 4096);
    for (auto& b : s.buffers)
        b.assign(static_cast<std::size_t>(s.chunk), 0.0f);
    s.parameters.prepare(sampleRate);
    s.body.prepare(sampleRate);
    s.side.prepare(sampleRate, {0.0, BodyRadiation::Side});
    s.noteLevel.prepare(s.body);
    s.levelSmoothing = 1.0 - std::exp(-kControlGrid / (kLevelSeconds * sampleRate));
    for (ViolinBody& b : s.stemBodies)
        b.prepare(sampleRate);
    s.sympathetic.prepare(sampleRate);
    s.sympatheticTuning = {};
    s.cppDecimation = std::max(1, static_cast<int>(sampleRate / 44100.0));
    s.meterRate.store(sampleRate / s.cppDecimation);
    s.cppInput.assign(static_cast<std::size_t>(s.chunk), 0.0f);
    for (int k = 0; k < kStringCount; ++k)
    {
        VoiceBowing bowing;
        bowing.contactSolve = s.setup.contactSolve;
        s.voices[static_cast<std::size_t>(k)].prepare(k, sampleRate, s.bank.forString(k), &s.reports, bowing);
    }
    reset();
}

void Instrument::reset()
{
    Impl& s = *impl_;
    for (StringVoice& v : s.voices)
        v.reset();
    s.body.reset();
    s.side.reset();
    for (std::size_t k = 0; k < s.levelGain.size(); ++k)
        s.levelGain[k] = stringBalance(k);
    s.sounding.fill(false);
    for (ViolinBody& b : s.stemBodies)
        b.reset();
    s.sympathetic.reset();
    s.queueMeterMark();  // the reader's meter starts over here, as the signal does
    s.cppPhase = 0;
    s.cppSum = 0.0;
    s.midi.reset();
    for (LeftHand& h : s.hands)
        h.reset();
    s.pending.fill({});
    s.liftAfterGlide.fill(false);
    s.fingerLiftTicks.fill(0);
    s.lastNote = s.lastString = -1;
    s.samplesDone = 0;
    s.parameters.settle();
    s.tick();
}

void Instrument::process(float* output, int numSamples, std::span<const InstrumentEvent> events, std::span<float* const> stems,
                         float* right)
{
    Impl& s = *impl_;
    if (numSamples <= 0 || s.rate == 0.0)
        return;
    const ScopedFlushDenormals noDenormals;
    std::size_t next = 0;
    int done = 0;
    while (done < numSamples) {
        while (next < events.size() && events[next].offset <= done)
            s.apply(events[next++]);
        // A segment ends at the next event, the next grid instant, or the prepared chunk size.
        int end = numSamples;
        if (next < events.size())
            end = std::min(end, events[next].offset);
        const auto toGrid = static_cast<int>(kControlGrid - s.samplesDone % kControlGrid);
        end = std::min({end, done + toGrid, done + s.chunk});
        const int n = end - done;
        s.renderSegment(output + done, n, stems, done, right ? right + done : nullptr);
        done = end;
        s.samplesDone += static_cast<std::uint64_t>(n);
        if (s.samplesDone % kControlGrid == 0)
            s.tick();
    }
    while (next < events.size())  // offsets past the block: apply at its end rather than lose them
        s.apply(events[next++]);
    s.publishMeters(numSamples, output);
}

void Instrument::setParameter(ParameterId id, double value) { impl_->parameters.set(id, value); }

double Instrument::parameter(ParameterId id) const { return impl_->parameters.target(id); }

double Instrument::sampleRate() const { return impl_->rate; }

double Instrument::tailSeconds() const
{
    // Mode 1 of the lowest string decays slowest: amplitude e^{-pi f t / Q}. Ring down to -120 dB.
    const OpenString& g = kOpenStrings[0];
    return std::log(1e6) * g.q1 / (std::numbers::pi * g.f0);
}

std::span<const double> Instrument::stringDisplacement(int string) const
{
    return impl_->voices[static_cast<std::size_t>(std::clamp(string, 0, kStringCount - 1))].displacement();
}

MidiLearnMap& Instrument::midiMap() { return impl_->midiMap; }

TripleBuffer<InstrumentMeters>& Instrument::meters() { return impl_->meters; }

StepReportQueue& Instrument::stepReports() { return impl_->reports; }

MeterInput& Instrument::meterInput() { return impl_->meterInput; }

double Instrument::meterInputRate() const { return impl_->meterRate.load(); }

} // namespace arco
