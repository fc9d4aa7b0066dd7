#pragma once
// The pitch a note is meant to sound at: 12-TET from A4 (415-466 Hz), plus a cents offset per
// pitch class (a temperament, from the preset's cents table). The defaults add exactly 0.

#include <array>
#include <cmath>

#include "physics/StringTable.h"

namespace arco {

struct NoteTuning {
    double a4 = 440.0;                  // Hz
    std::array<double, 12> cents{};     // C, C#, ... B

    // Semitones from the 12-TET, A4 = 440 Hz pitch of `midiNote` to its target.
    double semitones(int midiNote) const
    {
        const double offset = cents[static_cast<std::size_t>(((midiNote % 12) + 12) % 12)] / 100.0;
        return a4 == 440.0 ? offset : offset + 12.0 * std::log2(a4 / 440.0);
    }
    bool operator==(const NoteTuning&) const = default;
};

// Cents from the string table's open pitch (196, 294, 440, 660 Hz) to the same note in 12-TET at
// A4 = 440 Hz: 0 on G and A, -2.0 on D and E. The intonation makes this move too, so that at 1 the
// open D and E sound at 293.66 and 659.26 Hz; at 0 they keep the paper's pitches.
inline double equalTemperedOffsetCents(const OpenString& open)
{
    return 1200.0 * std::log2(440.0 * std::exp2((open.midiNote - 69) / 12.0) / open.f0);
}

} // namespace arco
