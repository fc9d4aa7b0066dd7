// The soft attack bites (docs/instrument.md, "The soft attack bites"): at velocity 10-20 a stroke's
// force and speed are both scaled down, but friction's Stribeck part is not, and the attack
// multiply slips for 2-3 control steps on G and D. Pressing a little harder for its first steps
// (attack_bite) settles it in about half the time.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "Listening.h"

using namespace arco;
using namespace arco::testing;

namespace {

// The settling time (s) of one note from rest, held 1 s; a note that never settles counts as 1 s.
double settlesFromRest(double bite, int midi, int velocity)
{
    Instrument& instrument = shippedInstrument({{ParameterId::AttackBite, bite}});
    const std::vector<PhraseNote> notes{{midi, velocity / 127.0, 0.05, 1.0}};
    const HeardPhrase h = playAndHear(instrument, notes, {}, 1.1);
    const double s = h.notes[0].steady.settlingSeconds;
    return std::isnan(s) ? 1.0 : s;
}

} // namespace

TEST_CASE("soft attacks on G and D settle within about 100 ms", "[attack][sound]")
{
    // Measured (arco_listen attack, G3, B3, D#4, F#4 at velocity 10 and 20): mean 54 ms, worst 82 ms;
    // with attack_bite 0, mean 82 ms, G3 v10 122 ms and v20 108 ms.
    double sum = 0.0, worst = 0.0;
    int count = 0;
    for (int midi : {55, 59, 63, 66})
        for (int velocity : {10, 20}) {
            const double s = settlesFromRest(parameterInfo(ParameterId::AttackBite).defaultValue, midi, velocity);
            INFO("note " << midi << " velocity " << velocity << " settles in " << s << " s");
            CHECK(s <= 0.1);
            sum += s;
            worst = std::max(worst, s);
            ++count;
        }
    INFO("mean " << sum / count << " s, worst " << worst << " s");
    CHECK(sum / count <= 0.07);
}

TEST_CASE("attack_bite 0 is the attack mapping's force", "[attack]")
{
    // Off, the soft attack is the one the mapping gives: slower (G3 v10 0.12 s against 0.08 s).
    CHECK(settlesFromRest(0.0, 55, 10) > settlesFromRest(parameterInfo(ParameterId::AttackBite).defaultValue, 55, 10));
}
