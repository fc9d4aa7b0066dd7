// A note heard an octave up is pressed until it speaks: E5 re-bowed softly near the bridge
// (sul-ponticello, velocity 10) settles into two equal slips a period, heard +1200 c, and holds it
// for the whole note under the learned bow alone. The soft attack's bite (attack_bite) keeps this
// note out of the octave by another means, so it is off here: the press is the player's answer to an
// octave from any cause, and this is the one measured.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "InstrumentRendering.h"
#include "Listening.h"
#include "instrument/Preset.h"

using namespace arco;
using namespace arco::testing;

namespace {

HeardNote rebowedSoftE5(double press)
{
    Instrument& instrument = shippedInstrument({{ParameterId::OctavePress, press}});
    applyPreset(instrument, loadPreset(std::string(ARCO_TEST_RESOURCES) + "/../presets/sul-ponticello.json"));
    instrument.setParameter(ParameterId::OctavePress, press);
    instrument.setParameter(ParameterId::AttackBite, 0.0);
    (void)render(instrument, {}, 0.5, 256);  // the preset's ramps arrive before the notes
    const double v = 10.0 / 127.0;
    const std::vector<PhraseNote> notes{{76, v, 0.05, 1.2}, {76, v, 1.6, 0.9}};
    return playAndHear(instrument, notes, {}, 2.8).notes.back();
}

} // namespace

TEST_CASE("a soft re-bowed E5 near the bridge heard an octave up is pressed until it sounds its note", "[clean][octave]")
{
    const HeardNote pressed = rebowedSoftE5(parameterInfo(ParameterId::OctavePress).defaultValue);
    INFO("octave_press default: " << pressed.steady.cents << " c, settles in " << pressed.steady.settlingSeconds
                                  << " s, periodic " << pressed.steady.periodicShare);
    CHECK(std::fabs(pressed.steady.cents) < 5.0);
    CHECK(pressed.steady.settlingSeconds <= 0.15);
    CHECK(pressed.steady.periodicShare >= 0.95);

    // Without the press the learned bow holds the octave through the note.
    const HeardNote held = rebowedSoftE5(0.0);
    INFO("octave_press 0: " << held.steady.cents << " c");
    CHECK(std::fabs(held.steady.cents - 1200.0) < 20.0);
}
