// Intonation as a listener hears it: phrases rendered through the instrument with the shipped
// controllers and measured by YIN on the output (Tests/Listening.h). Each note is judged by the
// median pitch of its steady frames, in cents against 12-TET at A4 = 440 Hz. The phrases are
// this file's own; docs/intonation.md gives the design and the numbers of the longer runs.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "Listening.h"

using namespace arco;
using namespace arco::testing;

namespace {

double worstCents(const HeardPhrase& h)
{
    double worst = 0.0;
    for (const HeardNote& n : h.notes) {
        INFO("note " << n.note.midi << " velocity " << n.note.velocity * 127.0 << ": " << n.steady.cents << " c");
        CHECK(std::isfinite(n.steady.cents));
        worst = std::max(worst, std::fabs(n.steady.cents));
    }
    return worst;
}

} // namespace

TEST_CASE("A scale across all four strings sounds in tune", "[intonation][listening]")
{
    // Up in minor thirds from G3 and back down in fourths, mixed lengths, velocity 80.
    std::vector<PhraseNote> notes;
    double t = 0.05;
    int i = 0;
    for (int m : {55, 58, 61, 64, 67, 70, 73, 76, 79, 82, 85, 88, 83, 78, 73, 68, 63, 57}) {
        const double length = i++ % 3 == 0 ? 0.8 : 0.6;
        notes.push_back({m, 80.0 / 127.0, t, length});
        t += length + 0.15;
    }
    const HeardPhrase h = playAndHear(shippedInstrument(), notes);
    double sum = 0.0;
    for (const HeardNote& n : h.notes)
        sum += n.steady.cents;
    CHECK(worstCents(h) < 8.0);
    CHECK(std::fabs(sum / static_cast<double>(h.notes.size())) < 3.0);
}

TEST_CASE("Intonation 0 is the raw string: the integer-period lock, ~30 cents flat", "[intonation][listening]")
{
    const std::vector<PhraseNote> notes{{69, 100.0 / 127.0, 0.05, 1.0}, {81, 100.0 / 127.0, 1.3, 1.0}};
    const HeardPhrase h = playAndHear(shippedInstrument({{ParameterId::Intonation, 0.0}}), notes);
    for (const HeardNote& n : h.notes) {
        CAPTURE(n.note.midi);
        // A period of 110 or 111 string samples against the free string's 109.09.
        CHECK(n.steady.cents < -12.0);
        CHECK(n.steady.cents > -32.0);
    }
}

TEST_CASE("The pitch holds across velocities on G and A", "[intonation][listening]")
{
    for (int midi : {57, 71}) {
        std::vector<PhraseNote> notes;
        double t = 0.05;
        for (int v : {12, 35, 52, 70, 96, 127}) {
            notes.push_back({midi, v / 127.0, t, 0.9});
            t += 1.1;
        }
        CAPTURE(midi);
        const HeardPhrase h = playAndHear(shippedInstrument(), notes);
        CHECK(worstCents(h) < 8.0);
        double lo = 1e9, hi = -1e9;
        for (const HeardNote& n : h.notes) {
            lo = std::min(lo, n.steady.cents);
            hi = std::max(hi, n.steady.cents);
        }
        CHECK(hi - lo < 10.0);  // uncorrected: 16 c between the 110- and 111-sample locks
    }
}

TEST_CASE("A long note holds its pitch through bow changes and into its ring-down", "[intonation][listening]")
{
    // B4 held 4.5 s: a down-bow reaches the tip after ~2 s and the bow changes, then lifts.
    const std::vector<PhraseNote> notes{{71, 90.0 / 127.0, 0.05, 4.5}};
    const HeardPhrase h = playAndHear(shippedInstrument(), notes, {}, 5.2);
    for (double from = 0.4; from + 0.3 <= 4.5; from += 0.3) {
        NoteWindow w = steadyWindow(notes[0]);
        w.steadyFrom = from;
        w.steadyTo = from + 0.3;
        const NoteMeasure m = measureNote(h.frames, w);
        CAPTURE(from, m.cents, m.periodicShare);
        CHECK(std::fabs(m.cents) < 8.0);
    }
    // After note-off the free string rings at the same pitch: no jump as the bow lifts.
    CHECK(std::fabs(h.notes[0].tail.cents) < 5.0);
    CHECK(std::fabs(h.notes[0].tail.cents - h.notes[0].steady.cents) < 6.0);
}

TEST_CASE("Intonation never fights a bend or vibrato", "[intonation][listening]")
{
    SECTION("a +30 cent bend sounds 30 cents above the target")
    {
        // Bend range 2 semitones: 0.15 of full bend is 30 cents.
        const std::vector<PhraseNote> notes{{69, 90.0 / 127.0, 0.05, 1.5}};
        const HeardPhrase h = playAndHear(shippedInstrument(), notes, {bend(0.0, 0.15)});
        CHECK(h.notes[0].steady.cents == Approx(30.0).margin(5.0));
    }
    SECTION("vibrato of 40 cents swings around the corrected pitch, undamped")
    {
        const std::vector<PhraseNote> notes{{74, 90.0 / 127.0, 0.05, 2.0}};
        const HeardPhrase h = playAndHear(shippedInstrument({{ParameterId::VibratoDepth, 40.0}, {ParameterId::VibratoRate, 5.0}}), notes);
        std::vector<double> cents;
        for (const PitchFrame& f : h.frames)
            if (f.time > 0.6 && f.time < 1.9 && f.periodic())
                cents.push_back(centsBetween(f.f0, equalTemperedHz(74)));
        REQUIRE(cents.size() > 100);
        std::sort(cents.begin(), cents.end());
        const double median = cents[cents.size() / 2];
        const double swing = cents[cents.size() * 95 / 100] - cents[cents.size() * 5 / 100];
        CHECK(std::fabs(median) < 6.0);
        CHECK(swing > 60.0);  // +-40 c of vibrato, the 5-95 % range of a sine's samples is ~80 c
        CHECK(swing < 95.0);
    }
}

TEST_CASE("The tuning and the per-note cents table move the targets", "[intonation][listening]")
{
    const std::vector<PhraseNote> notes{{69, 90.0 / 127.0, 0.05, 1.0}, {62, 90.0 / 127.0, 1.3, 1.0}};
    const HeardPhrase h = playAndHear(shippedInstrument({{ParameterId::TuningA4, 415.0}, {ParameterId::CentsD, -14.0}}), notes);
    CHECK(h.notes[0].steady.cents == Approx(centsBetween(415.0, 440.0)).margin(5.0));
    CHECK(h.notes[1].steady.cents == Approx(centsBetween(415.0, 440.0) - 14.0).margin(5.0));
}
