// The one bowing loop: the instrument's string, bowed the paper's way, keeps the same step records as
// an offline episode, bit for bit; and what the instrument's own way (commands ramped over the step)
// changes.

#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "control/Episode.h"
#include "instrument/AttackMapping.h"
#include "instrument/ControllerBank.h"
#include "instrument/StringVoice.h"

using namespace arco;

namespace {

constexpr int kA = 2;          // the A string
constexpr int kA4 = 69;        // its open note
constexpr double kVelocity = 2.0 / 3.0;

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool sameRecord(const ControlStepRecord& a, const ControlStepRecord& b)
{
    return a.step == b.step && same(a.strokePosition, b.strokePosition) && same(a.frogForce, b.frogForce) &&
           same(a.contactForce, b.contactForce) && same(a.bowSpeed, b.bowSpeed) && a.overridden == b.overridden &&
           a.regime == b.regime && same(a.stickFraction, b.stickFraction) && same(a.slipFrequency, b.slipFrequency) &&
           same(a.amplitude, b.amplitude) && same(a.frogForceIncrement, b.frogForceIncrement) &&
           same(a.bowSpeedIncrement, b.bowSpeedIncrement) && a.nonFiniteDecision == b.nonFiniteDecision;
}

VoiceControls lookupControls()
{
    VoiceControls c;
    c.controller = ControllerKind::Lookup;
    return c;
}

struct VoiceRun {
    std::vector<ControlStepRecord> steps;
    std::vector<double> contactForce;  // at the contact, once per host sample
};

// One held A4 on the A string alone (no body, no other string), for `seconds` of host time.
VoiceRun playA4(const VoiceBowing& bowing, const ControllerBank& bank, double seconds)
{
    StepReportQueue reports;
    StringVoice voice;
    voice.prepare(kA, 48000.0, bank.forString(kA), &reports, bowing);
    voice.noteOn(kA4, kVelocity, lookupControls());
    VoiceRun run;
    const int n = static_cast<int>(seconds * 48000.0);
    for (int i = 0; i < n; ++i) {
        float sample = 0.0f;
        voice.render(&sample, 1);
        run.contactForce.push_back(voice.meter().contactForce);
        StepReport r;
        while (reports.pop(r))
            run.steps.push_back(r.step);
    }
    return run;
}

// The episode the paper runs from the same start: the attack's contact force at the frog, 0.30 m/s.
EpisodeRecord episodeFromTheAttack(const ControllerBank& bank)
{
    BowedStringSetup setup;
    setup.geometry.string = kOpenStrings[kA];
    setup.geometry.beta = VoiceControls{}.beta;
    const Attack attack = attackFor(kVelocity, kOpenStrings[kA], 1.0);
    return runEpisodeFrom(setup, *bank.forString(kA).lookup, {attack.contactForce, 0.30}, /*disturbance=*/false);
}

double largestJump(const std::vector<double>& x, std::size_t from)
{
    double jump = 0.0;
    for (std::size_t i = from + 1; i < x.size(); ++i)
        jump = std::max(jump, std::fabs(x[i] - x[i - 1]));
    return jump;
}

} // namespace

TEST_CASE("the instrument's string bowed the paper's way keeps the episode's step records bit for bit", "[loop]")
{
    const ControllerBank bank(ARCO_TEST_RESOURCES, false);
    const EpisodeRecord episode = episodeFromTheAttack(bank);
    REQUIRE(episode.summary.completed);
    const double seconds = (episode.steps.size() + 2) * ControlSettings{}.stepSeconds;
    const VoiceRun voice = playA4(VoiceBowing::paper(), bank, seconds);
    REQUIRE(voice.steps.size() >= episode.steps.size());
    int differing = 0;
    for (std::size_t k = 0; k < episode.steps.size(); ++k)
        differing += !sameRecord(voice.steps[k], episode.steps[k]);
    INFO(episode.steps.size() << " steps, helmholtz " << episode.summary.helmholtzPercent << " %");
    CHECK(differing == 0);
    // The lookup steered: a test of a loop that never moved its commands would prove little.
    CHECK(std::any_of(episode.steps.begin(), episode.steps.end(),
                      [](const ControlStepRecord& r) { return r.frogForceIncrement != 0.0; }));
}

TEST_CASE("ramped commands remove the steps at the string and leave the control law as it was", "[loop]")
{
    const ControllerBank bank(ARCO_TEST_RESOURCES, false);
    const EpisodeRecord episode = episodeFromTheAttack(bank);
    const double seconds = (episode.steps.size() - 2) * ControlSettings{}.stepSeconds;
    VoiceBowing ramped;  // the instrument's loop, without the attack ramp so that only the shape differs
    ramped.attackRamp = false;
    ramped.velocityDynamic = false;  // and at the paper's bow speed, whatever the velocity
    const VoiceRun held = playA4(VoiceBowing::paper(), bank, seconds);
    const VoiceRun smooth = playA4(ramped, bank, seconds);
    REQUIRE(held.steps.size() == smooth.steps.size());
    REQUIRE(held.steps.size() > 10);

    // Held, the contact force jumps by a whole increment at each step boundary (the increment as
    // alpha(s) carries it, times the dynamic 1); ramped, it moves a little every sample. Skip the
    // first host sample (the note's onset from zero).
    const double heldJump = largestJump(held.contactForce, 1);
    const double smoothJump = largestJump(smooth.contactForce, 1);
    INFO("largest sample-to-sample change of the contact force: held " << heldJump << " N, ramped " << smoothJump << " N");
    CHECK(heldJump > 0.5 * ControlSettings{}.maxFrogForceStep * 0.5);
    CHECK(smoothJump < heldJump / 100.0);

    // The control law is the same: every increment within the rate limits, the bow moved by the
    // same distance per step to within the rounding of the step to whole samples, and the stroke
    // still Helmholtz for most of it.
    const ControlSettings limits;
    int helmholtz = 0;
    for (std::size_t k = 0; k < smooth.steps.size(); ++k) {
        const ControlStepRecord& r = smooth.steps[k];
        // (new - old) of two commands: the limit itself, give or take the rounding of the sum
        CHECK(std::fabs(r.frogForceIncrement) <= limits.maxFrogForceStep * (1.0 + 1e-12));
        CHECK(std::fabs(r.bowSpeedIncrement) <= limits.maxBowSpeedStep * (1.0 + 1e-12));
        helmholtz += r.regime == Regime::Helmholtz;
    }
    const ControlStepRecord& lastHeld = held.steps.back();
    const ControlStepRecord& lastSmooth = smooth.steps.back();
    CHECK(std::fabs(lastSmooth.strokePosition - lastHeld.strokePosition) < 0.02);
    CHECK(helmholtz > static_cast<int>(smooth.steps.size()) / 2);
    // ... but the records are not the same records: that is what the choice is for.
    int differing = 0;
    for (std::size_t k = 0; k < held.steps.size(); ++k)
        differing += !sameRecord(held.steps[k], smooth.steps[k]);
    CHECK(differing > 0);
}
