// Loud bow changes on G and D, heard (docs/instrument.md, "Loud bow changes on G and D"). A loud
// stroke's bow that stops at its full force pins the string as its speed falls through
// Schelleng's maximum, and the restart rings on, aperiodic, for 100-250 ms; lightened with its
// speed as it stops (StringVoice.cpp, kTurnForceShare), the change settles in about 50 ms.

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "Listening.h"

using namespace arco;
using namespace arco::testing;

namespace {

// Seconds of aperiodic frames, or frames more than 15 c from the steady pitch, in a note held
// 5.5 s (the tip about 2.3 s in, the frog about 4.6 s), from 0.4 s on: its two bow changes.
double unsettledThroughBowChanges(int midi, int velocity)
{
    Instrument& instrument = shippedInstrument({});
    const std::vector<PhraseNote> notes{{midi, velocity / 127.0, 0.05, 5.5}};
    const HeardPhrase h = playAndHear(instrument, notes, {}, 5.6);
    const double steady = h.notes[0].steady.f0;
    REQUIRE(steady > 0.0);
    int unsettled = 0, counted = 0;
    for (const PitchFrame& f : h.frames)
        if (f.time >= 0.4 && f.time <= 5.5) {
            ++counted;
            unsettled += f.periodic() && std::fabs(centsBetween(f.f0, steady)) <= 15.0 ? 0 : 1;
        }
    REQUIRE(counted > 900);
    return 5.1 * unsettled / counted;
}

} // namespace

TEST_CASE("loud bow changes on G and D settle within about 50 ms a change", "[bowchange][sound]")
{
    // Measured (arco_listen bowchanges, --held-out): D4 v127 0.055 s, A3 v110 0.025 s, C4 v110
    // 0.035 s over both changes; with the bow stopping at its full force, as before, 0.155, 0.200
    // and 0.210 s. Single notes move by +-50 % with any change of the bow's path, so the bound is
    // on the three together, at about twice what they measure.
    const double d4 = unsettledThroughBowChanges(62, 127);
    const double a3 = unsettledThroughBowChanges(57, 110);
    const double c4 = unsettledThroughBowChanges(60, 110);
    INFO("unsettled through the bow changes: D4 v127 " << d4 << " s, A3 v110 " << a3 << " s, C4 v110 " << c4 << " s");
    CHECK(d4 + a3 + c4 <= 0.25);
}
