#pragma once
// Rendering the instrument offline for tests, and measuring what was rendered: pitch from the
// audio, loudness, the step reports.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "instrument/Instrument.h"
#include "instrument/MeterReader.h"

namespace arco::testing {

struct TimedEvent {
    double seconds;
    InstrumentEvent event;  // offset ignored
};

// The paper's reference point held by hand: 1.5 N at the contact all along the bow (alpha_tip = 1),
// 0.30 m/s, full expression.
inline void referencePoint(Instrument& instrument)
{
    instrument.setParameter(ParameterId::Controller, static_cast<double>(ControllerKind::Manual));
    instrument.setParameter(ParameterId::ManualFrogForce, 1.5);
    instrument.setParameter(ParameterId::ManualBowSpeed, 0.30);
    instrument.setParameter(ParameterId::AlphaTip, 1.0);
    instrument.reset();  // settles the ramps: the note starts at these values
}

#ifdef ARCO_TEST_RESOURCES
// The instrument with the shipped controllers and maps.
inline InstrumentSetup shippedSetup()
{
    InstrumentSetup s;
    s.resources = ARCO_TEST_RESOURCES;
    return s;
}
#endif

inline TimedEvent noteOn(double t, int note, double velocity = 0.7) { return {t, {0, EventType::NoteOn, note, velocity}}; }
inline TimedEvent noteOff(double t, int note) { return {t, {0, EventType::NoteOff, note, 0.0}}; }
inline TimedEvent cc(double t, int number, double value) { return {t, {0, EventType::ControlChange, number, value}}; }
inline TimedEvent bend(double t, double value) { return {t, {0, EventType::PitchBend, 0, value}}; }
inline TimedEvent parameter(double t, ParameterId id, double value)
{
    return {t, {0, EventType::Parameter, static_cast<int>(id), value}};
}

// The events (sorted by time) of the block [start, start + n), from `next` on, with their offsets:
// into `block` (cleared first). Does not allocate when `block` has the room.
inline void eventsInBlock(std::span<const TimedEvent> events, std::size_t& next, long start, int n, double rate,
                          std::vector<InstrumentEvent>& block)
{
    block.clear();
    while (next < events.size() && std::lround(events[next].seconds * rate) < start + n) {
        InstrumentEvent e = events[next].event;
        e.offset = static_cast<int>(std::max<long>(0, std::lround(events[next].seconds * rate) - start));
        block.push_back(e);
        ++next;
    }
}

// Renders `seconds` of output in blocks of `blockSize`, events at their exact sample (sorted by time).
inline std::vector<float> render(Instrument& instrument, std::span<const TimedEvent> events, double seconds, int blockSize,
                                 std::vector<StepReport>* reports = nullptr, std::vector<std::vector<float>>* stems = nullptr,
                                 std::vector<float>* right = nullptr)
{
    const double rate = instrument.sampleRate();
    const auto total = static_cast<long>(std::lround(seconds * rate));
    std::vector<float> out(static_cast<std::size_t>(total), 0.0f);
    if (right)  // the stereo pair: `out` is the left channel
        right->assign(static_cast<std::size_t>(total), 0.0f);
    if (stems)
        stems->assign(4, std::vector<float>(static_cast<std::size_t>(total), 0.0f));
    std::vector<InstrumentEvent> block;
    MeterReader meters(instrument);
    std::size_t next = 0;
    for (long start = 0; start < total; start += blockSize) {
        const int n = static_cast<int>(std::min<long>(blockSize, total - start));
        eventsInBlock(events, next, start, n, rate, block);
        float* stemPointers[4] = {};
        if (stems)
            for (int k = 0; k < 4; ++k)
                stemPointers[k] = (*stems)[static_cast<std::size_t>(k)].data() + start;
        instrument.process(out.data() + start, n, block,
                           stems ? std::span<float* const>(stemPointers, 4) : std::span<float* const>{},
                           right ? right->data() + start : nullptr);
        // Popped even when nobody asked for them: the instrument's queue outlives this render (the
        // tests share one instrument), and a later render asking for reports would get these first.
        StepReport r;
        while (meters.pop(r))
            if (reports)
                reports->push_back(r);
        meters.drain();
    }
    return out;
}

// |DTFT| of a Hann-windowed segment at frequency f (Hz).
inline double spectralMagnitude(std::span<const float> x, double rate, double f)
{
    double re = 0.0, im = 0.0;
    const double n = static_cast<double>(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * (i + 0.5) / n);
        const double phase = 2.0 * std::numbers::pi * f * i / rate;
        re += w * x[i] * std::cos(phase);
        im -= w * x[i] * std::sin(phase);
    }
    return std::hypot(re, im);
}

// The fundamental of a segment: the strongest spectral peak within [lo, hi] Hz, refined by
// golden-section search on the continuous spectrum.
inline double measurePitch(std::span<const float> x, double rate, double lo, double hi)
{
    double best = lo, bestValue = -1.0;
    const int scan = 400;
    for (int i = 0; i <= scan; ++i) {
        const double f = lo + (hi - lo) * i / scan;
        const double v = spectralMagnitude(x, rate, f);
        if (v > bestValue) {
            bestValue = v;
            best = f;
        }
    }
    double a = best - (hi - lo) / scan, b = best + (hi - lo) / scan;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int i = 0; i < 40; ++i) {
        const double c = b - g * (b - a), d = a + g * (b - a);
        if (spectralMagnitude(x, rate, c) > spectralMagnitude(x, rate, d))
            b = d;
        else
            a = c;
    }
    return 0.5 * (a + b);
}

inline std::span<const float> segment(const std::vector<float>& x, double rate, double from, double to)
{
    const auto a = static_cast<std::size_t>(from * rate), b = static_cast<std::size_t>(to * rate);
    // A window past the end is a test's mistake: say so rather than read beyond the signal.
    if (!(from >= 0.0) || a > b || b > x.size())
        throw std::out_of_range("segment " + std::to_string(from) + "-" + std::to_string(to) + " s of a " +
                                std::to_string(static_cast<double>(x.size()) / rate) + " s signal");
    return std::span<const float>(x).subspan(a, b - a);
}

inline double rms(std::span<const float> x)
{
    double s = 0.0;
    for (float v : x)
        s += static_cast<double>(v) * v;
    return x.empty() ? 0.0 : std::sqrt(s / static_cast<double>(x.size()));
}

inline double cents(double f, double reference) { return 1200.0 * std::log2(f / reference); }

} // namespace arco::testing
