#pragma once
// Loudness as broadcasters and DAWs measure it: EBU R128 integrated loudness (LUFS) and true peak
// (dBTP, the peak of the 4x oversampled signal), through libebur128. `arco render --loudness`
// normalises to a target with a true-peak ceiling (docs/render-tests.md).

#include <cstddef>
#include <memory>

namespace arco::cli {

class LoudnessMeter {
public:
    // Mono, at `sampleRate`. Throws std::runtime_error if libebur128 cannot start.
    explicit LoudnessMeter(int sampleRate);
    ~LoudnessMeter();
    LoudnessMeter(const LoudnessMeter&) = delete;
    LoudnessMeter& operator=(const LoudnessMeter&) = delete;

    void add(const float* samples, std::size_t count);
    // LUFS; -inf for silence or a signal shorter than one 400 ms gating block.
    double integratedLufs() const;
    // dBTP; -inf for silence.
    double truePeakDb() const;

private:
    struct State;  // libebur128's state (its type is an anonymous struct: it cannot be declared here)
    std::unique_ptr<State> state_;
};

struct LoudnessGain {
    double gainDb = 0.0;
    bool limitedByCeiling = false;  // the ceiling, not the target, set the gain
};

// The gain that brings `measuredLufs` to `targetLufs`, lowered where needed so the true peak stays at
// or below `ceilingDbtp`. A silent or too-short signal (measured -inf) gets no gain.
LoudnessGain normalisationGain(double measuredLufs, double truePeakDbtp, double targetLufs, double ceilingDbtp);

} // namespace arco::cli
