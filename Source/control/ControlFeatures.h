#pragma once
// The controller's view of one control step (paper eq. "features"):
//   z = [s, r, eta, Delta f, Delta A, F_frog(prev), v_b(prev)]
// and its answer, the increments [Delta F_frog, Delta v_b].

#include <array>

#include "diagnostics/Regime.h"

namespace arco {

enum FeatureIndex : int {
    kStroke = 0,        // s, stroke position at the start of the step just analysed
    kRegimeLabel = 1,   // r, 1..6 (regimeLabel)
    kStick = 2,         // eta
    kFrequencyError = 3,  // Delta f = f0* - f_slip, Hz
    kAmplitudeError = 4,  // Delta A = log10(A* / A)
    kFrogForce = 5,     // F_frog during the step just analysed, N
    kBowSpeed = 6,      // v_b during that step, m/s
    kFeatureCount = 7
};

using ControlFeatures = std::array<double, kFeatureCount>;

struct ControlIncrement {
    double frogForce = 0.0;  // N
    double bowSpeed = 0.0;   // m/s
};

// The regime as the feature r: Helmholtz 1, multiple 2, raucous 3, subharmonic 4, sticking 5,
// slipping 6 (the order of the Regime enum).
inline double regimeLabel(Regime r) { return static_cast<double>(static_cast<int>(r) + 1); }

} // namespace arco
