// Listens to the instrument as the issue-17 checks do and prints what it hears: a chromatic scale
// G3-E6, velocity sweeps on G3, A4, D4, C5 and E5, a held note through bow changes, a four-string chord at
// velocity 127, the open strings' balance, the ring-down to -90 dBFS, held notes across the dynamics
// and a held crescendo and diminuendo (swell).
//
//   arco_listen [chromatic|sweep|bows|chord|open|tail|dynamics|swell|all|settling|presets|bowchanges|attack] [--preset NAME] [--set key=value]...
//   arco_listen bowchanges [--held-out] [--notes N,N,... --velocities V,V,...]   (a battery of one's own)
//   arco_listen bowtrace --note N --velocity V   (one held note around each of its bow changes)
//
// Numbers: cents against 12-TET (A4 = 440 Hz unless the preset tunes otherwise), the periodic
// share of the steady frames, the attack settling time (diagnostics/NoteListening.h), the tail's
// cents after note-off, levels in dBFS. Rendering at 48 kHz with the shipped controllers.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "../Listening.h"
#include "diagnostics/SpectralShape.h"
#include "instrument/Preset.h"

using namespace arco;
using namespace arco::testing;

namespace {

struct Options {
    std::string what = "all";
    int note = 55;
    int velocity = 64;
    bool rebow = false;  // attack: the note follows the same note, 0.3 s after its release
    int before = -1;     // the velocity of that note (default: the same)
    int beforeNote = -1; // and its pitch (default: the same)
    double until = 0.45; // attack: seconds of the note to print (the note lasts until + 0.75 s)
    bool heldOut = false;  // settling: other notes and velocities than the default battery's
    double gap = 0.35;     // attack --rebow: seconds between the first note's release and the attack
    std::string dump;      // attack: the rendered audio as raw 32-bit floats at the instrument's rate
    std::string preset = "default";
    std::vector<std::pair<std::string, double>> sets;
    std::vector<int> notes, velocities;  // bowchanges: a battery of one's own (--notes, --velocities)
};

std::vector<int> parseList(const std::string& text)
{
    std::vector<int> out;
    std::size_t from = 0;
    while (from <= text.size()) {
        const std::size_t comma = std::min(text.find(',', from), text.size());
        const std::string item = text.substr(from, comma - from);
        char* end = nullptr;
        const long v = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0')
            throw std::invalid_argument("not a list of integers: '" + text + "'");
        out.push_back(static_cast<int>(v));
        from = comma + 1;
    }
    return out;
}

// For looking at a render elsewhere (numpy.fromfile(path, numpy.float32)).
void dumpAudio(const std::vector<float>& audio, const std::string& path)
{
    if (path.empty())
        return;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    const bool written = f && std::fwrite(audio.data(), sizeof(float), audio.size(), f) == audio.size();
    if (f)
        std::fclose(f);
    if (!written)
        throw std::runtime_error("cannot write '" + path + "'");
}

// A settled frame is within 15 c of the steady pitch, plus the vibrato the preset asks for: a sine
// of the depth, whose cycles vary by up to 30 % x vibrato_variation (LeftHand.h).
double gSettleCents = 15.0;
// swell: the MIDI velocity of its notes (--velocity; 64 unless given).
int gSwellVelocity = 64;

// The phrase heard with that allowance.
HeardPhrase listenTo(Instrument& instrument, const std::vector<PhraseNote>& notes, std::vector<TimedEvent> extra = {})
{
    return playAndHear(instrument, notes, std::move(extra), 0.0, 440.0, gSettleCents);
}

void configure(Instrument& instrument, const Options& o)
{
    applyPreset(instrument, findFactoryPreset(o.preset, ARCO_TEST_RESOURCES));
    for (const auto& [key, value] : o.sets) {
        const ParameterInfo* p = findParameter(key);
        if (!p)
            throw std::invalid_argument("unknown parameter '" + key + "'");
        instrument.setParameter(p->id, value);
    }
    instrument.reset();
    const double depth = instrument.parameter(ParameterId::VibratoDepth);
    const double variation = instrument.parameter(ParameterId::VibratoVariation);
    gSettleCents = 15.0 + depth * (1.0 + 0.3 * variation);
    gSwellVelocity = o.velocity;
}

std::string noteName(int midi)
{
    static const char* names[] = {"C", "C#", "D", "D#", "E", "F", "F#", "G", "G#", "A", "A#", "B"};
    return std::string(names[midi % 12]) + std::to_string(midi / 12 - 1);
}

void printNotes(const HeardPhrase& h, const char* label)
{
    std::printf("%-6s %4s %8s %7s %6s %8s %8s %7s\n", label, "vel", "cents", "spread", "per.", "settle", "tail c", "dBFS");
    double sum = 0.0, worst = 0.0;
    for (const HeardNote& n : h.notes) {
        std::printf("%-6s %4d %+8.1f %7.1f %6.2f %7.0fms %+8.1f %7.1f\n", noteName(n.note.midi).c_str(),
                    static_cast<int>(std::lround(n.note.velocity * 127.0)), n.steady.cents, n.steady.spreadCents,
                    n.steady.periodicShare, 1e3 * n.steady.settlingSeconds, n.tail.cents, n.rmsDb);
        sum += n.steady.cents;
        worst = std::max(worst, std::fabs(n.steady.cents));
    }
    std::printf("mean %+.1f c, worst |%.1f| c over %zu notes\n\n", sum / static_cast<double>(h.notes.size()), worst,
                h.notes.size());
}

void chromatic(Instrument& instrument)
{
    std::vector<int> midi;
    for (int m = 55; m <= 88; ++m)
        midi.push_back(m);
    const HeardPhrase h = listenTo(instrument, sequence(midi, 90.0 / 127.0, 0.8, 0.3));
    if (const char* dump = std::getenv("ARCO_LISTEN_DUMP"))
        dumpAudio(h.audio, std::string(dump) + "-chromatic.f32");
    printNotes(h, "note");
}

void sweep(Instrument& instrument)
{
    const std::vector<int> velocities{10, 20, 30, 40, 50, 64, 80, 90, 100, 115, 127};
    for (int midi : {55, 69, 62, 72, 76}) {  // every string: G, A, D, A stopped, E
        std::vector<PhraseNote> notes;
        double t = 0.05;
        for (int v : velocities) {
            notes.push_back({midi, v / 127.0, t, 1.2});
            t += 1.5;
        }
        instrument.reset();  // the last sweep's strings would still ring under this one's first note
        const HeardPhrase h = listenTo(instrument, notes);
        if (const char* dump = std::getenv("ARCO_LISTEN_DUMP"))
            dumpAudio(h.audio, std::string(dump) + "-" + noteName(midi) + ".f32");
        printNotes(h, noteName(midi).c_str());
    }
}

void bows(Instrument& instrument)
{
    // A4 held 6 s at velocity 90 in alternating bows: the pitch every 250 ms.
    const std::vector<PhraseNote> notes{{69, 90.0 / 127.0, 0.05, 6.0}};
    const HeardPhrase h = listenTo(instrument, notes);
    std::printf("A4 held 6 s, cents per 250 ms:\n");
    for (double t = 0.3; t + 0.25 <= 6.0; t += 0.25) {
        NoteWindow w = steadyWindow(notes[0]);
        w.steadyFrom = t;
        w.steadyTo = t + 0.25;
        const NoteMeasure m = measureNote(h.frames, w);
        std::printf("  %.2f s %+6.1f c periodic %.2f\n", t, m.cents, m.periodicShare);
    }
    std::printf("\n");
}

// Long notes through their bow changes (tip about 2.6 s in, frog about 5.1 s at velocity 90) on
// every string: how long the note is aperiodic after its attack, and where. Held-out: a tone and
// a fourth above each open string at two other velocities (single notes move by +-50 % with any
// change, so a change is judged over both batteries).
void bowChanges(Instrument& instrument, bool heldOut, const Options& o)
{
    std::vector<int> midis = heldOut ? std::vector<int>{57, 60, 64, 67, 71, 74, 78, 81} : std::vector<int>{55, 62, 69, 76};
    std::vector<int> velocities = heldOut ? std::vector<int>{64, 110} : std::vector<int>{40, 90, 127};
    if (!o.notes.empty())
        midis = o.notes;
    if (!o.velocities.empty())
        velocities = o.velocities;
    std::printf("(%s battery)\nnote  vel  aperiodic after 0.35 s   stretches (s)\n",
                !o.notes.empty() || !o.velocities.empty() ? "own" : heldOut ? "held-out" : "default");
    for (int midi : midis)
        for (int v : velocities) {
            instrument.reset();
            const std::vector<PhraseNote> notes{{midi, v / 127.0, 0.05, 5.5}};
            const HeardPhrase h = listenTo(instrument, notes);
            double aperiodic = 0.0, from = -1.0, last = -1.0;
            std::string stretches;
            const double hop = 0.005;
            for (const PitchFrame& f : h.frames) {
                if (f.time < 0.4 || f.time > 5.5)
                    continue;
                if (f.periodic())
                    continue;
                aperiodic += hop;
                if (from < 0.0 || f.time - last > 0.05) {
                    if (from >= 0.0)
                        stretches += " " + std::to_string(from).substr(0, 4) + "-" + std::to_string(last).substr(0, 4);
                    from = f.time;
                }
                last = f.time;
            }
            if (from >= 0.0)
                stretches += " " + std::to_string(from).substr(0, 4) + "-" + std::to_string(last).substr(0, 4);
            std::printf("%-5s %3d  %6.0f ms             %s\n", noteName(midi).c_str(), v, 1e3 * aperiodic, stretches.c_str());
        }
    std::printf("\n");
}

void chord(Instrument& instrument)
{
    // The open strings, and chords of notes the body colours most (one per string).
    const std::vector<std::vector<int>> chords{{55, 62, 69, 76}, {61, 68, 73, 85}, {59, 66, 70, 88}, {57, 64, 71, 81}};
    for (const auto& c : chords)
        for (double velocity : {100.0, 127.0}) {
            std::vector<PhraseNote> notes;
            for (int m : c)
                notes.push_back({m, velocity / 127.0, 0.05, 2.5});
            instrument.reset();
            const HeardPhrase h = listenTo(instrument, notes);
            int over = 0;
            for (float v : h.audio)
                over += std::fabs(v) >= 1.0f ? 1 : 0;
            std::printf("chord %s %s %s %s v%.0f: peak %+.2f dBFS, true peak %+.2f dBFS, %d samples at or over full scale, RMS %.1f dBFS\n",
                        noteName(c[0]).c_str(), noteName(c[1]).c_str(), noteName(c[2]).c_str(), noteName(c[3]).c_str(), velocity,
                        decibels(peakOf(h.audio)), decibels(truePeakOf(h.audio)), over, decibels(rmsOf(h.audio)));
        }
    std::printf("\n");
}

void open(Instrument& instrument)
{
    for (int v : {30, 64, 90, 127}) {
        std::printf("open strings v%-3d:", v);
        for (int m : {55, 62, 69, 76}) {
            const std::vector<PhraseNote> notes{{m, v / 127.0, 0.05, 1.5}};
            instrument.reset();
            const HeardPhrase h = playAndHear(instrument, notes, {}, 1.6, 440.0, gSettleCents);
            std::printf(" %s %6.1f dB (peak %6.1f)", noteName(m).c_str(), h.notes[0].rmsDb,
                        decibels(peakOf(segment(h.audio, h.rate, 0.4, 1.5))));
        }
        std::printf("\n");
    }
    std::printf("\n");
}

void tail(Instrument& instrument)
{
    for (int m : {55, 69, 76}) {
        instrument.reset();
        const std::vector<PhraseNote> notes{{m, 100.0 / 127.0, 0.05, 1.0}};
        const HeardPhrase h = playAndHear(instrument, notes, {}, 30.0, 440.0, gSettleCents);
        std::printf("%s v100 1 s: falls below -60 dBFS %.2f s, -90 dBFS %.2f s after note-off; instrument tailSeconds %.1f\n",
                    noteName(m).c_str(), timeBelow(h.audio, h.rate, -60.0) - 1.05, timeBelow(h.audio, h.rate, -90.0) - 1.05,
                    instrument.tailSeconds());
    }
    std::printf("\n");
}

// The dynamic range as a player makes it: held notes at expression 0..1 (velocity 64) and at
// velocity 10..127 (full expression); per note its level, brightness (spectral centroid),
// periodic share, the noise floor between its harmonics and the pitch track's 10-90 % spread.
void dynamics(Instrument& instrument)
{
    std::printf("%-5s %5s %4s %8s %9s %6s %8s %9s %7s\n", "note", "expr", "vel", "dBFS", "centroid", "per.", "settle", "floor dB", "spread");
    auto one = [&](int midi, double expression, int velocity) {
        instrument.setParameter(ParameterId::Expression, expression);
        instrument.reset();
        const std::vector<PhraseNote> notes{{midi, velocity / 127.0, 0.05, 2.0}};
        const HeardPhrase h = playAndHear(instrument, notes, {}, 2.2, 440.0, gSettleCents);
        const SpectralShape shape = measureSpectralShape(segment(h.audio, h.rate, 0.6, 2.0), h.rate, h.notes[0].steady.f0);
        std::printf("%-5s %5.2f %4d %8.1f %8.0fHz %6.2f %6.0fms %9.1f %6.2fc\n", noteName(midi).c_str(), expression, velocity,
                    h.notes[0].rmsDb, shape.centroidHz, h.notes[0].steady.periodicShare,
                    1e3 * h.notes[0].steady.settlingSeconds, shape.interHarmonicFloorDb, h.notes[0].steady.spreadCents);
        return h.notes[0].rmsDb;
    };
    for (int midi : {55, 62, 69, 76, 81}) {
        const double pp = one(midi, 0.0, 64);
        for (double e : {0.25, 0.5, 0.75})
            one(midi, e, 64);
        const double ff = one(midi, 1.0, 64);
        const double soft = one(midi, 1.0, 10);
        const double loud = one(midi, 1.0, 127);
        const double softest = one(midi, 0.0, 10);
        std::printf("%s: expression 0 -> 1 %.1f dB, velocity 10 -> 127 %.1f dB, pp (expression 0, velocity 10) -> ff (1, 127) %.1f dB\n\n",
                    noteName(midi).c_str(), ff - pp, loud - soft, loud - softest);
    }
    instrument.setParameter(ParameterId::Expression, parameterInfo(ParameterId::Expression).defaultValue);
}

// A held crescendo and diminuendo, the commonest use of CC11 (docs/dynamics.md, "The bow glides"):
// each note held 9 s at velocity 64 (--velocity), expression 0 for 1 s, up to 1 by 5 s, held to 6 s, down to 0
// by 9 s, in steps of 0.1 s that its ramp smooths. Per note: the control steps' regimes from 0.4 s
// (Helmholtz, multiple slipping, raucous, other), the periodic share (YIN), the swell (RMS of
// 5.0-5.9 s over 0.5-1.0 s), the centroid soft (0.5-1.0 s) and loud (5.0-5.9 s), and the worst
// inter-harmonic floor of 0.5 s windows from 0.5 s (the bow changes in them included); then, away
// from the bow changes (from 0.4 s before one to 0.1 s after it), the Helmholtz share and the floor.
void swell(Instrument& instrument)
{
    std::printf("%-5s %5s %5s %5s %5s %6s %8s %9s %9s %9s %12s\n", "note", "helm", "mult", "rauc", "other", "per.", "swell dB",
                "soft Hz", "loud Hz", "floor dB", "away: helm floor");
    for (int midi : {55, 62, 69, 73, 76, 81}) {
        instrument.setParameter(ParameterId::Expression, 0.0);
        instrument.reset();
        const double velocity = gSwellVelocity / 127.0;
        std::vector<TimedEvent> events = phraseEvents({{midi, velocity, 0.05, 9.0}});
        for (int k = 0; k <= 40; ++k)
            events.push_back(parameter(1.0 + 0.1 * k, ParameterId::Expression, k / 40.0));
        for (int k = 0; k <= 30; ++k)
            events.push_back(parameter(6.0 + 0.1 * k, ParameterId::Expression, 1.0 - k / 30.0));
        std::stable_sort(events.begin(), events.end(), [](const TimedEvent& a, const TimedEvent& b) { return a.seconds < b.seconds; });
        std::vector<StepReport> reports;
        std::vector<float> audio = render(instrument, events, 9.3, 256, &reports);
        const double rate = instrument.sampleRate();
        // The bow changes (their own battery: arco_listen bowchanges): where the direction turns.
        std::vector<double> turns;
        for (std::size_t i = 1; i < reports.size(); ++i)
            if (reports[i].direction != reports[i - 1].direction)
                turns.push_back(reports[i].time);
        auto nearTurn = [&](double from, double to) {
            return std::any_of(turns.begin(), turns.end(), [&](double t) { return t > from - 0.4 && t < to + 0.1; });
        };
        int counts[4] = {}, steady = 0, steadyHelmholtz = 0;
        for (const StepReport& r : reports)
            if (r.time >= 0.4 && r.time <= 9.0) {
                ++counts[r.regime == Regime::Helmholtz ? 0 : r.regime == Regime::MultipleSlipping ? 1 : r.regime == Regime::Raucous ? 2 : 3];
                if (!nearTurn(r.time, r.time)) {
                    ++steady;
                    steadyHelmholtz += r.regime == Regime::Helmholtz;
                }
            }
        const HeardPhrase h = hear(audio, rate, {{midi, velocity, 0.05, 9.0}});
        const double f0 = h.notes[0].steady.f0;
        const SpectralShape soft = measureSpectralShape(segment(h.audio, rate, 0.5, 1.0), rate, f0);
        const SpectralShape loud = measureSpectralShape(segment(h.audio, rate, 5.0, 5.9), rate, f0);
        double floor = -300.0, steadyFloor = -300.0;
        for (double t = 0.5; t + 0.5 <= 9.0; t += 0.5) {
            const double f = measureSpectralShape(segment(h.audio, rate, t, t + 0.5), rate, f0).interHarmonicFloorDb;
            floor = std::max(floor, f);
            if (!nearTurn(t, t + 0.5))
                steadyFloor = std::max(steadyFloor, f);
        }
        const double range = decibels(rmsOf(segment(h.audio, rate, 5.0, 5.9))) - decibels(rmsOf(segment(h.audio, rate, 0.5, 1.0)));
        std::printf("%-5s %5d %5d %5d %5d %6.2f %8.1f %8.0fHz %8.0fHz %9.1f %6.2f %5.0f\n", noteName(midi).c_str(), counts[0], counts[1],
                    counts[2], counts[3], h.notes[0].steady.periodicShare, range, soft.centroidHz, loud.centroidHz, floor,
                    steady ? static_cast<double>(steadyHelmholtz) / steady : 0.0, steadyFloor);
        // The timeline, per 0.5 s: steps not in Helmholtz motion (of about 14), the floor, and "|" where the bow changed.
        std::printf("      ");
        for (double t = 0.5; t + 0.5 <= 9.0; t += 0.5) {
            int off = 0, turns = 0, last = 0;
            for (const StepReport& r : reports)
                if (r.time >= t && r.time < t + 0.5) {
                    off += r.regime != Regime::Helmholtz;
                    turns += last != 0 && r.direction != last;
                    last = r.direction;
                }
            const double f = measureSpectralShape(segment(h.audio, rate, t, t + 0.5), rate, f0).interHarmonicFloorDb;
            std::printf(" %d%s%.0f", off, turns ? "|" : ":", f);
        }
        std::printf("\n");
    }
    instrument.setParameter(ParameterId::Expression, parameterInfo(ParameterId::Expression).defaultValue);
}

// The settling battery on one string: each note at each velocity played twice, 0.3 s apart (an
// attack from rest, then a re-bow of the still-ringing string). Never settled counts as 1.2 s.
struct StringBattery {
    std::vector<double> rest, rebow;   // settling, s
    std::vector<double> cents, periodic;  // each note's steady pitch and periodic share (both attacks)
    std::string worstRest, worstRebow, slow;
};

StringBattery playBattery(Instrument& instrument, int open, const std::vector<int>& steps, const std::vector<int>& velocities)
{
    StringBattery b;
    double wr = 0.0, wb = 0.0;
    for (int step : steps)
        for (int v : velocities) {
            instrument.reset();
            const int midi = open + step;
            const std::vector<PhraseNote> notes{{midi, v / 127.0, 0.05, 1.2}, {midi, v / 127.0, 1.55, 1.2}};
            const HeardPhrase h = listenTo(instrument, notes);
            const double a = h.notes[0].steady.settlingSeconds, r = h.notes[1].steady.settlingSeconds;
            const double sa = std::isnan(a) ? 1.2 : a, sb = std::isnan(r) ? 1.2 : r;
            b.rest.push_back(sa);
            b.rebow.push_back(sb);
            for (const HeardNote& n : h.notes) {
                b.cents.push_back(n.steady.cents);
                b.periodic.push_back(n.steady.periodicShare);
            }
            if (sa > 0.1 || sb > 0.1)
                b.slow += " " + noteName(midi) + "v" + std::to_string(v) + ":" + std::to_string(std::lround(1e3 * sa)) + "/" +
                          std::to_string(std::lround(1e3 * sb));
            if (sa > wr) {
                wr = sa;
                b.worstRest = noteName(midi) + " v" + std::to_string(v);
            }
            if (sb > wb) {
                wb = sb;
                b.worstRebow = noteName(midi) + " v" + std::to_string(v);
            }
        }
    return b;
}

struct SettlingSummary {
    double mean = 0.0, worst = 0.0;
    int over = 0, never = 0;  // over 100 ms, never settled
};

SettlingSummary summarise(const std::vector<double>& t)
{
    SettlingSummary s;
    for (double x : t) {
        s.mean += x / static_cast<double>(t.size());
        s.worst = std::max(s.worst, x);
        s.over += x > 0.1 ? 1 : 0;
        s.never += x >= 1.2 ? 1 : 0;
    }
    return s;
}

const std::vector<int> kBatteryVelocities{10, 30, 50, 70, 90, 110, 127}, kHeldOutVelocities{20, 40, 60, 80, 100, 120};
// Under a fifth, so every note is on the string its row names (the instrument's auto choice).
const std::vector<int> kBatterySteps{0, 3, 6}, kHeldOutSteps{1, 2, 5};

// Attack settling over a battery: on each string three notes (the open string, a minor third and a
// tritone up; held out: a semitone, a tone and a fourth up) at
// seven velocities, each played twice, 0.3 s apart: an attack from rest, then a re-bow of the
// still-ringing string. Per string and kind: mean and worst settling time, and how many exceed
// 100 ms (the issue's "about 100 ms") or never settle.
void settling(Instrument& instrument, bool heldOut)
{
    const std::vector<int>& velocities = heldOut ? kHeldOutVelocities : kBatteryVelocities;
    const std::vector<int>& steps = heldOut ? kHeldOutSteps : kBatterySteps;
    std::printf("%-6s %-8s %7s %7s %6s %6s  worst notes\n", "string", "attack", "mean", "worst", ">100", "never");
    std::printf("(%s battery: notes %d, %d and %d semitones above each open string)\n", heldOut ? "held-out" : "default",
                steps[0], steps[1], steps[2]);
    for (int open : {55, 62, 69, 76}) {
        const StringBattery b = playBattery(instrument, open, steps, velocities);
        auto row = [&](const char* kind, const std::vector<double>& t, const std::string& worst) {
            const SettlingSummary s = summarise(t);
            std::printf("%-6s %-8s %5.0fms %5.0fms %3d/%zu %6d  %s\n", noteName(open).substr(0, 1).c_str(), kind, 1e3 * s.mean,
                        1e3 * s.worst, s.over, t.size(), s.never, worst.c_str());
        };
        row("rest", b.rest, b.worstRest);
        row("re-bow", b.rebow, b.worstRebow);
        if (!b.slow.empty())
            std::printf("       over 100 ms (rest/re-bow ms):%s\n", b.slow.c_str());
    }
    std::printf("\n");
}

// Every factory preset on every string through the settling battery (--held-out: the other one),
// one row each: the steady pitch (mean cents of its notes against 12-TET, and the worst), the
// lowest periodic share of any note, and the settling from rest and re-bowed (mean / worst ms, and
// how many of the 21 attacks took over 100 ms).
void presets(const Options& o, Instrument& instrument)
{
    std::printf("%-24s %-3s %7s %7s %6s %17s %17s\n", "preset", "", "cents", "worst", "per.", "rest mean/worst", "re-bow mean/worst");
    for (const std::filesystem::path& file : factoryPresetFiles(ARCO_TEST_RESOURCES)) {
        Options one = o;
        one.preset = file.stem().string();
        configure(instrument, one);
        for (int open : {55, 62, 69, 76}) {
            const StringBattery b = playBattery(instrument, open, o.heldOut ? kHeldOutSteps : kBatterySteps,
                                                o.heldOut ? kHeldOutVelocities : kBatteryVelocities);
            double cents = 0.0, worst = 0.0, periodic = 1.0;
            for (std::size_t k = 0; k < b.cents.size(); ++k) {
                cents += b.cents[k] / static_cast<double>(b.cents.size());
                worst = std::max(worst, std::fabs(b.cents[k]));
                periodic = std::min(periodic, b.periodic[k]);
            }
            const SettlingSummary rest = summarise(b.rest), rebow = summarise(b.rebow);
            std::printf("%-24s %-3s %+7.1f %7.1f %6.2f %5.0f/%4.0f ms %2d %5.0f/%4.0f ms %2d\n", one.preset.c_str(),
                        noteName(open).substr(0, 1).c_str(), cents, worst, periodic, 1e3 * rest.mean, 1e3 * rest.worst,
                        rest.over, 1e3 * rebow.mean, 1e3 * rebow.worst, rebow.over);
        }
    }
    std::printf("\n");
}

// One note's first 450 ms frame by frame (pitch in cents, aperiodicity, level) beside the
// controller's steps on its string (regime, stick fraction, force, speed): where an attack's
// settling time goes.
void attack(Instrument& instrument, const Options& o)
{
    std::vector<PhraseNote> notes{{o.note, o.velocity / 127.0, 0.05, o.until + 0.75}};
    if (o.rebow) {
        notes.insert(notes.begin(), {o.beforeNote > 0 ? o.beforeNote : o.note, (o.before > 0 ? o.before : o.velocity) / 127.0, 0.05, 1.2});
        notes.back().start = notes.front().start + notes.front().duration + o.gap;
    }
    const double onset = notes.back().start;
    std::vector<StepReport> reports;
    const std::vector<TimedEvent> events = phraseEvents(notes);
    std::vector<float> audio = render(instrument, events, onset + o.until + 1.0, 256, &reports);
    dumpAudio(audio, o.dump);
    const HeardPhrase h = hear(std::move(audio), instrument.sampleRate(), notes, 440.0, gSettleCents);
    const HeardNote& heard = h.notes.back();
    std::printf("%s v%d%s: settles %.0f ms, steady %+.1f c, periodic %.2f\n", noteName(o.note).c_str(), o.velocity,
                o.rebow ? " re-bowed" : "", 1e3 * heard.steady.settlingSeconds, heard.steady.cents, heard.steady.periodicShare);
    const double target = equalTemperedHz(o.note);
    std::size_t r = 0;
    for (const PitchFrame& f : h.frames) {
        if (f.time < onset || f.time > onset + o.until)
            continue;
        std::printf("  %5.0f ms %+7.1f c a=%.3f %6.1f dB", 1e3 * (f.time - onset), centsBetween(f.f0, target), f.aperiodicity,
                    decibels(f.rms));
        while (r < reports.size() && reports[r].time <= f.time) {
            const StepReport& s = reports[r++];
            if (s.note == o.note && s.time >= onset)
                std::printf("  | %s eta %.2f F %.3f v %.3f", std::string(regimeId(s.regime)).c_str(), s.stickFraction,
                            s.frogForce, s.bowSpeed);
        }
        std::printf("\n");
    }
}

// One held note (as bowchanges plays it) around each of its bow changes, from 0.1 s before the
// turn to 0.3 s after: frame by frame the pitch (cents), aperiodicity and level, beside the
// controller's steps (direction, regime, stick fraction, contact and frog force, bow speed).
void bowTrace(Instrument& instrument, const Options& o)
{
    const std::vector<PhraseNote> notes{{o.note, o.velocity / 127.0, 0.05, 5.5}};
    std::vector<StepReport> reports;
    std::vector<float> audio = render(instrument, phraseEvents(notes), 5.6, 256, &reports);
    const HeardPhrase h = hear(std::move(audio), instrument.sampleRate(), notes, 440.0, gSettleCents);
    std::vector<double> turns;
    for (std::size_t i = 1; i < reports.size(); ++i)
        if (reports[i].direction != reports[i - 1].direction)
            turns.push_back(reports[i].time);
    const double target = equalTemperedHz(o.note);
    for (double turn : turns) {
        std::printf("%s v%d: the bow turns by %.3f s\n", noteName(o.note).c_str(), o.velocity, turn);
        std::size_t r = 0;
        for (const PitchFrame& f : h.frames) {
            if (f.time < turn - 0.15 || f.time > turn + 0.25)
                continue;
            std::printf("  %6.3f s %+7.1f c a=%.3f %6.1f dB%s", f.time, centsBetween(f.f0, target), f.aperiodicity, decibels(f.rms),
                        f.periodic() ? "" : " *");
            while (r < reports.size() && reports[r].time <= f.time) {
                const StepReport& s = reports[r++];
                if (s.time >= turn - 0.15)
                    std::printf("  | %+d %s eta %.2f Fc %.3f F %.3f v %.3f s %.3f", s.direction, std::string(regimeId(s.regime)).c_str(),
                                s.stickFraction, s.step.contactForce, s.frogForce, s.bowSpeed, s.strokePosition);
            }
            std::printf("\n");
        }
    }
}

} // namespace

int main(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--preset" && i + 1 < argc) {
            o.preset = argv[++i];
        } else if (a == "--set" && i + 1 < argc) {
            const std::string kv = argv[++i];
            const auto eq = kv.find('=');
            if (eq == std::string::npos) {
                std::fprintf(stderr, "--set needs key=value, got '%s'\n", kv.c_str());
                return 2;
            }
            o.sets.emplace_back(kv.substr(0, eq), std::atof(kv.c_str() + eq + 1));
        } else if (a == "--note" && i + 1 < argc) {
            o.note = std::atoi(argv[++i]);
        } else if (a == "--velocity" && i + 1 < argc) {
            o.velocity = std::atoi(argv[++i]);
        } else if (a == "--before-note" && i + 1 < argc) {
            o.beforeNote = std::atoi(argv[++i]);
        } else if (a == "--before" && i + 1 < argc) {
            o.before = std::atoi(argv[++i]);
        } else if (a == "--gap" && i + 1 < argc) {
            o.gap = std::atof(argv[++i]);
        } else if (a == "--dump" && i + 1 < argc) {
            o.dump = argv[++i];
        } else if ((a == "--notes" || a == "--velocities") && i + 1 < argc) {
            try {
                (a == "--notes" ? o.notes : o.velocities) = parseList(argv[++i]);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "%s: %s\n", a.c_str(), e.what());
                return 2;
            }
        } else if (a == "--held-out") {
            o.heldOut = true;
        } else if (a == "--until" && i + 1 < argc) {
            o.until = std::atof(argv[++i]);
        } else if (a == "--rebow") {
            o.rebow = true;
        } else if (a == "--help" || a == "-h") {
            std::printf("arco_listen [chromatic|sweep|bows|chord|open|tail|dynamics|swell|all|bowchanges [--held-out] [--notes N,N.. --velocities V,V..]|settling [--held-out]|presets [--held-out]|attack|bowtrace] [--note N --velocity V [--rebow [--before V] [--before-note N]] [--gap SECONDS] [--until SECONDS] [--dump FILE.f32]] [--preset NAME] [--set key=value]...\n");
            return 0;
        } else if (a.rfind("--", 0) == 0) {
            std::fprintf(stderr, "unknown option '%s'\n", a.c_str());
            return 2;
        } else {
            o.what = a;
        }
    }
    try {
        InstrumentSetup setup;
        setup.resources = ARCO_TEST_RESOURCES;
        Instrument instrument(setup);
        instrument.prepare(48000.0, 256);
        const std::map<std::string, void (*)(Instrument&)> parts{{"chromatic", chromatic}, {"sweep", sweep}, {"bows", bows}, {"bowchanges", [](Instrument& i) { bowChanges(i, false, Options{}); }},
                                                                {"chord", chord},         {"open", open},   {"tail", tail},
                                                                {"dynamics", dynamics}, {"swell", swell}};
        if (o.what == "presets") {
            presets(o, instrument);
            return 0;
        }
        if (o.what == "settling") {
            configure(instrument, o);
            settling(instrument, o.heldOut);
            return 0;
        }
        if (o.what == "bowchanges") {
            configure(instrument, o);
            bowChanges(instrument, o.heldOut, o);
            return 0;
        }
        if (o.what == "bowtrace") {
            configure(instrument, o);
            bowTrace(instrument, o);
            return 0;
        }
        if (o.what == "attack") {
            configure(instrument, o);
            attack(instrument, o);
            return 0;
        }
        bool any = false;
        for (const auto& [name, run] : parts)
            if (o.what == "all" || o.what == name) {
                configure(instrument, o);
                run(instrument);
                any = true;
            }
        if (!any) {
            std::fprintf(stderr, "unknown part '%s'\n", o.what.c_str());
            return 2;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "arco_listen: %s\n", e.what());
        return 1;
    }
    return 0;
}
