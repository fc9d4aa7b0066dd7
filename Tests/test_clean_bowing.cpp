// Clean bowing, judged by the sound: notes rendered through the instrument (body included) and
// measured as a listener would (Source/diagnostics/PitchTracker.h, NoteListening.h). A note is
// clean when its steady part is periodic (YIN aperiodicity below 0.1 in at least 95 % of its
// frames) and its attack settles (periodic and within 15 c of the steady pitch from then on)
// within about 100 ms. The phrases are this file's own; docs/instrument.md gives the measured
// figures and the causes that were fixed.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "Listening.h"
#include "instrument/AttackMapping.h"
#include "instrument/Preset.h"

using namespace arco;
using namespace arco::testing;

namespace {

// One note from a string at rest, measured from 0.3 s to its end.
NoteMeasure heldNote(Instrument& instrument, int midi, double velocity, double seconds = 1.0)
{
    instrument.reset();
    const std::vector<PhraseNote> notes{{midi, velocity, 0.0, seconds}};
    const HeardPhrase h = playAndHear(instrument, notes, {}, seconds + 0.05);
    return h.notes.front().steady;
}

constexpr double kSettledWithin = 0.12;  // s: "about 100 ms"; D4 measures 110-113 ms, A and E 12-52 ms
constexpr double kPeriodicShare = 0.95;

// Renders the phrase and hears each note on its own string's stem (the string the instrument
// gives it: the highest open string at or below it).
void expectEachNoteCleanOnItsString(Instrument& instrument, const std::vector<PhraseNote>& notes, double seconds)
{
    std::vector<std::vector<float>> stems;
    render(instrument, phraseEvents(notes), seconds, 256, nullptr, &stems);
    for (const PhraseNote& n : notes) {
        std::size_t string = 0;
        for (std::size_t k = 0; k < kOpenStrings.size(); ++k)
            if (n.midi >= kOpenStrings[k].midiNote)
                string = k;
        const NoteMeasure m = hear(stems[string], 48000.0, {n}).notes.front().steady;
        INFO("note " << n.midi << " at " << n.start << " s: periodic " << m.periodicShare << ", settles in "
                     << m.settlingSeconds << " s");
        CHECK(m.periodicShare >= kPeriodicShare);
        CHECK(m.settlingSeconds <= kSettledWithin);
    }
}

} // namespace

TEST_CASE("the attack's force lies inside the steady Helmholtz band at every velocity", "[clean][attack]")
{
    // The settled maps' band at 0.295 m/s, in A units (force x Z_A / Z): 0.75-1.43 N holds on
    // every string (AttackMapping.h). The old hard end, 2.0 N, was far above it.
    for (const OpenString& s : kOpenStrings)
        for (double v : {0.0, 0.5, 1.0}) {
            const double onA = attackFor(v, s, 1.0).contactForce * kOpenStrings[2].impedance / s.impedance;
            CHECK(onA >= 0.75);
            CHECK(onA <= 1.43);
        }
}

TEST_CASE("a velocity sweep on A settles within 100 ms and stays periodic", "[clean]")
{
    Instrument instrument(shippedSetup());
    instrument.prepare(48000.0, 256);
    for (int velocity : {10, 40, 64, 90, 100, 115, 127}) {
        const NoteMeasure m = heldNote(instrument, 69, velocity / 127.0);
        INFO("A4 velocity " << velocity << ": periodic " << m.periodicShare << ", settles in " << m.settlingSeconds << " s");
        CHECK(m.periodicShare >= kPeriodicShare);
        CHECK(m.settlingSeconds <= kSettledWithin);
    }
}

TEST_CASE("a velocity sweep on G settles in about 100 ms, from rest and re-bowed on its ringing string", "[clean]")
{
    Instrument instrument(shippedSetup());
    instrument.prepare(48000.0, 256);
    // G is the slow string: each attack leaves free partials beating against the locked period
    // (bursts ~45 ms apart), and a re-bow lands on a string still ringing. Measured over
    // `arco_listen settling`: from rest 83 ms on average (the lighter attack, AttackMapping.h; 125 ms
    // before), re-bowed 74 ms (the faster re-bow, StringVoice.cpp; 157 ms before). Here: G3 and
    // B3, 20 attacks, 95 ms on average, the worst 188 ms (G3 v10 from rest).
    double sum = 0.0;
    int count = 0;
    for (int midi : {55, 59})
        for (int velocity : {10, 40, 64, 90, 127}) {
            instrument.reset();
            const std::vector<PhraseNote> notes{{midi, velocity / 127.0, 0.0, 1.2}, {midi, velocity / 127.0, 1.5, 1.2}};
            const HeardPhrase h = playAndHear(instrument, notes, {}, 2.75);
            for (const HeardNote& n : h.notes) {
                INFO("note " << midi << " velocity " << velocity << " at " << n.note.start << " s: periodic "
                             << n.steady.periodicShare << ", settles in " << n.steady.settlingSeconds << " s");
                CHECK(n.steady.periodicShare >= kPeriodicShare);
                CHECK(n.steady.settlingSeconds <= 0.25);
                sum += n.steady.settlingSeconds;
                ++count;
            }
        }
    // 95 ms measured; the bound leaves room for another compiler's rounding (the sanitizer build),
    // and still fails the old attacks' 125-157 ms.
    INFO("mean settling " << sum / count << " s over " << count << " attacks");
    CHECK(sum / count <= 0.12);
}

TEST_CASE("string crossings settle, each string heard on its own", "[clean]")
{
    Instrument instrument(shippedSetup());
    instrument.prepare(48000.0, 256);
    // A4, across to E5, back to A4, down to D4 and across to A4 again, detached. Each string is
    // measured on its own stem: the strings left ringing sound with the next one (a fifth apart,
    // they make one periodic signal an octave below), which is the violin's sound, not the bow's.
    const std::vector<PhraseNote> notes{{69, 0.7, 0.0, 0.6}, {76, 0.8, 0.6, 0.6}, {69, 0.6, 1.2, 0.6},
                                        {62, 0.8, 1.8, 0.6}, {69, 0.9, 2.4, 0.6}};
    expectEachNoteCleanOnItsString(instrument, notes, 3.1);
}

TEST_CASE("a note re-bowed on its ringing string settles", "[clean]")
{
    Instrument instrument(shippedSetup());
    instrument.prepare(48000.0, 256);
    // Detached: each note starts as the last one ends, on a string still ringing from it. A4 twice,
    // the second harder; then D4 and G4 on the D string (a new finger under a new bow).
    const std::vector<PhraseNote> notes{{69, 0.7, 0.0, 0.7}, {69, 0.9, 0.7, 0.7}, {62, 0.8, 1.4, 0.7}, {67, 0.8, 2.1, 0.7}};
    expectEachNoteCleanOnItsString(instrument, notes, 2.9);
}

TEST_CASE("a long note stays periodic through its bow changes and the approach to the tip", "[clean]")
{
    Instrument instrument(shippedSetup());
    instrument.prepare(48000.0, 256);
    // D5 held 6.5 s: down to the tip (about 2.6 s at this velocity's bow speed), a bow change, up
    // to the frog, a bow change.
    const std::vector<PhraseNote> notes{{74, 0.7, 0.0, 6.5}};
    std::vector<StepReport> reports;
    const std::vector<TimedEvent> events = phraseEvents(notes);
    std::vector<float> audio = render(instrument, events, 6.6, 256, &reports);
    int changes = 0;
    for (std::size_t i = 1; i < reports.size(); ++i)
        changes += reports[i].direction != reports[i - 1].direction;
    CHECK(changes >= 2);
    const HeardPhrase h = hear(std::move(audio), 48000.0, notes);
    const NoteMeasure& m = h.notes.front().steady;
    // Each bow change costs a few aperiodic frames (about 25 ms of them on this note).
    INFO("periodic " << m.periodicShare << ", pitch " << m.cents << " c");
    CHECK(m.periodicShare >= kPeriodicShare);
    // The last second before the first reversal, the approach to the tip, is clean.
    NoteWindow approach = steadyWindow(notes.front());
    approach.steadyFrom = 1.0;
    approach.steadyTo = 2.0;
    CHECK(measureNote(h.frames, approach).periodicShare >= kPeriodicShare);
}

// Each preset's open strings at velocity 64, from rest: every note in tune (within 10 c; the
// presets' notes measure within 5 c, vibrato included), settles within 0.2 s, and the
// four within about 100 ms on average. Measured: 30-34 ms for most presets, flautando 45 ms,
// worn-rosin 80 ms, sul-ponticello 85 ms (its G 128 ms, worn-rosin's 153 ms: the slowest notes).
// Flautando's old hair edge (ribbon_edge 0.05) took 192 ms on G and 118 ms on D, 104 ms on average.
constexpr double kPresetNoteSettles = 0.2;
constexpr double kPresetMeanSettles = 0.1;

TEST_CASE("every factory preset plays clean on every string", "[clean][presets]")
{
    Instrument instrument(shippedSetup());
    instrument.prepare(48000.0, 256);
    for (const auto& file : factoryPresetFiles(ARCO_TEST_RESOURCES)) {
        const Preset preset = loadPreset(file);
        double settling = 0.0;
        for (const OpenString& s : kOpenStrings) {
            instrument.reset();
            applyPreset(instrument, preset);
            // The note starts once the preset's parameter ramps (50 ms) are over, as after loading it.
            const std::vector<PhraseNote> notes{{s.midiNote, 64.0 / 127.0, 0.1, 1.2}};
            // Settled: periodic and within 15 c of the steady pitch, plus the vibrato the preset asks for.
            const double vibrato = instrument.parameter(ParameterId::VibratoDepth) *
                                   (1.0 + 0.3 * instrument.parameter(ParameterId::VibratoVariation));
            const HeardPhrase h = playAndHear(instrument, notes, {}, 1.35, 440.0, 15.0 + vibrato);
            NoteWindow w = steadyWindow(notes.front());
            w.steadyFrom = 0.55;  // G settles in up to 0.26 s
            const NoteMeasure m = measureNote(h.frames, w);
            const double settled = h.notes.front().steady.settlingSeconds;
            INFO(preset.name << " on " << s.name << ": periodic " << m.periodicShare << ", " << m.cents << " c, settles in "
                             << settled << " s");
            CHECK(m.periodicShare >= kPeriodicShare);
            CHECK(std::fabs(m.cents) <= 10.0);  // in tune, and not an octave up (the note asked for)
            CHECK(settled <= kPresetNoteSettles);
            settling += settled / static_cast<double>(kOpenStrings.size());
        }
        INFO(preset.name << ": mean settling over the four strings " << settling << " s");
        CHECK(settling <= kPresetMeanSettles);
    }
}

TEST_CASE("on worn rosin the learned bow presses harder and G#4 speaks, at rosin 1 the compensation changes nothing", "[clean][rosin]")
{
    Instrument instrument(shippedSetup());
    instrument.prepare(48000.0, 256);
    const Preset worn = findFactoryPreset("worn-rosin", ARCO_TEST_RESOURCES);
    // The compensation alone: the player's press on an octave heard (octave_press) off.
    auto heardAt = [&](double compensation, double octavePress = 0.0) {
        instrument.reset();
        applyPreset(instrument, worn);
        instrument.setParameter(ParameterId::RosinCompensation, compensation);
        instrument.setParameter(ParameterId::OctavePress, octavePress);
        instrument.reset();
        // G#4 on the D string at velocity 50: as commanded (compensation 0) the bow, at half the
        // rosin, never leaves a motion an octave up (measured +1200 c: raucous, periodic 0.00, on
        // the point contact; with the ribbon's edge of this preset, periodic at the octave).
        const std::vector<PhraseNote> notes{{68, 50.0 / 127.0, 0.1, 1.2}};
        return playAndHear(instrument, notes, {}, 1.35).notes.front().steady;
    };
    const NoteMeasure raw = heardAt(0.0), pressed = heardAt(1.0);
    CAPTURE(raw.periodicShare, raw.cents, pressed.periodicShare, pressed.cents, pressed.settlingSeconds);
    CHECK((raw.periodicShare < 0.5 || std::fabs(raw.cents) > 600.0));  // not the note asked for
    CHECK(pressed.periodicShare >= kPeriodicShare);
    CHECK(std::fabs(pressed.cents) < 5.0);
    CHECK(pressed.settlingSeconds <= kSettledWithin);
    // Uncompensated, the ear hears the octave and the player presses out of it (measured 157 ms).
    const NoteMeasure octavePressed = heardAt(0.0, parameterInfo(ParameterId::OctavePress).defaultValue);
    CAPTURE(octavePressed.cents, octavePressed.settlingSeconds);
    CHECK(std::fabs(octavePressed.cents) < 5.0);

    // Rosin 1: the force is the command whatever the compensation, sample for sample.
    auto rendered = [&](double compensation) {
        instrument.reset();
        for (const ParameterInfo& p : parameterTable())
            instrument.setParameter(p.id, p.defaultValue);
        instrument.setParameter(ParameterId::RosinCompensation, compensation);
        instrument.reset();
        return render(instrument, phraseEvents({{62, 0.6, 0.0, 0.4}}), 0.5, 256);
    };
    CHECK(rendered(0.0) == rendered(1.0));
}

TEST_CASE("alternate bows leave room at the frog: re-bowed notes settle and hold to their end", "[clean][alternate]")
{
    // Four detached A4s in alternating bows. When the first stroke began at the frog's very end,
    // each up-bow came back to it as its note ended and changed bow there: the re-bows then
    // measured 1082 ms on average in `arco_listen settling --set stroke_mode=1`.
    Instrument instrument(shippedSetup());
    instrument.prepare(48000.0, 256);
    for (const ParameterInfo& p : parameterTable())
        instrument.setParameter(p.id, p.defaultValue);
    instrument.setParameter(ParameterId::StrokeMode, 1.0);
    instrument.reset();
    std::vector<PhraseNote> notes;
    for (int k = 0; k < 4; ++k)
        notes.push_back({69, 70.0 / 127.0, 0.05 + 1.5 * k, 1.2});
    const HeardPhrase h = playAndHear(instrument, notes);
    for (const HeardNote& n : h.notes) {
        INFO("A4 at " << n.note.start << " s: periodic " << n.steady.periodicShare << ", settles in " << n.steady.settlingSeconds << " s");
        CHECK(n.steady.periodicShare >= kPeriodicShare);
        CHECK(n.steady.settlingSeconds <= kSettledWithin);
    }
}
