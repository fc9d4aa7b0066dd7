// The finger lifts: a stopped note left ringing on one string while the bow plays another is damped
// finger_lift ms after the new note begins. Heard on the mix, as a listener hears a crossing.
#include <catch2/catch.hpp>

#include <cmath>

#include "InstrumentRendering.h"
#include "Listening.h"

using namespace arco;
using namespace arco::testing;

namespace {

// Stopped notes only, crossing between the A and D strings at every note: C5, F4, B4, E4.
const std::vector<PhraseNote> kCrossings{{72, 0.7, 0.0, 0.6}, {65, 0.8, 0.6, 0.6}, {71, 0.9, 1.2, 0.6}, {64, 0.7, 1.8, 0.6}};

HeardPhrase crossingsWithLift(double milliseconds)
{
    return playAndHear(shippedInstrument({{ParameterId::FingerLift, milliseconds}}), kCrossings, {}, 2.6);
}

double rmsDbOf(const std::vector<float>& x, double from, double to)
{
    return decibels(rmsOf(segment(x, 48000.0, from, to)));
}

} // namespace

TEST_CASE("crossings between stopped notes are heard clean in the mix, and ring on with finger_lift 0", "[clean][finger]")
{
    const HeardPhrase lifted = crossingsWithLift(parameterInfo(ParameterId::FingerLift).defaultValue);
    for (const HeardNote& n : lifted.notes) {
        INFO("note " << n.note.midi << ": periodic " << n.steady.periodicShare << ", settles in " << n.steady.settlingSeconds
                     << " s, " << n.steady.cents << " c");
        CHECK(n.steady.periodicShare >= 0.95);
        CHECK(n.steady.settlingSeconds <= 0.12);
        CHECK(std::fabs(n.steady.cents) < 3.0);
    }
    // The finger left down: the last note rings under the next one, at another pitch, for seconds.
    const HeardPhrase ringing = crossingsWithLift(0.0);
    double worst = 1.0;
    for (std::size_t i = 1; i < ringing.notes.size(); ++i)
        worst = std::min(worst, ringing.notes[i].steady.periodicShare);
    INFO("finger_lift 0: the least periodic note after a crossing " << worst);
    CHECK(worst < 0.8);
}

TEST_CASE("the lifted finger damps only a stopped note's ring: an open string and the last note ring on", "[finger]")
{
    // A stopped note (C5 on A), then a note on D: A's ring falls by far more than its own decay.
    // An open A, then the same: no finger to lift.
    auto ringAfterCrossing = [](int first) {
        std::vector<std::vector<float>> stems;
        const std::vector<PhraseNote> notes{{first, 0.7, 0.0, 0.5}, {62, 0.7, 0.6, 0.5}};
        render(shippedInstrument({{ParameterId::Sympathetic, 0.0}}), phraseEvents(notes), 1.0, 256, nullptr, &stems);
        // The A string's ring just before the D string's note and 150 ms into it.
        return rmsDbOf(stems[2], 0.55, 0.6) - rmsDbOf(stems[2], 0.75, 0.8);
    };
    const double stoppedDrop = ringAfterCrossing(72);
    const double openDrop = ringAfterCrossing(69);
    INFO("ring's fall over 200 ms: stopped C5 " << stoppedDrop << " dB, open A " << openDrop << " dB");
    CHECK(stoppedDrop > 30.0);
    CHECK(openDrop < 15.0);

    // Alone, a stopped note rings down with its finger down (in tune through the ring-down).
    const HeardPhrase alone = playAndHear(shippedInstrument(), {{72, 0.7, 0.05, 0.6}}, {}, 1.3);
    INFO("C5's ring-down: " << alone.notes.front().tail.cents << " c, periodic " << alone.notes.front().tail.periodicShare);
    CHECK(alone.notes.front().tail.periodicShare >= 0.95);
    CHECK(std::fabs(alone.notes.front().tail.cents) < 3.0);
}
