#pragma once
// What one control step of a bow stroke did and saw: the record an episode keeps, plots and writes.

#include <vector>

#include "diagnostics/Regime.h"

namespace arco {

struct ControlStepRecord {
    int step = 0;                 // m, from 0
    double strokePosition = 0.0;  // s at the start of the step
    double frogForce = 0.0;       // N, commanded during the step
    double contactForce = 0.0;    // N, alpha(s) * frog force
    double bowSpeed = 0.0;        // m/s, during the step (after any disturbance override)
    bool overridden = false;      // bow speed was forced by the disturbance protocol
    Regime regime = Regime::Slipping;
    double stickFraction = 0.0;
    double slipFrequency = 0.0;   // Hz, NaN when not measurable
    double amplitude = 0.0;       // m, bow-point displacement peak to peak over the analysis window
    double frogForceIncrement = 0.0;  // N, applied after the step (rate-limited and clamped)
    double bowSpeedIncrement = 0.0;   // m/s
    // The controller answered NaN or an infinity. The loop then holds that command (a zero
    // increment) and says so here, rather than letting a broken controller pass for a quiet one.
    bool nonFiniteDecision = false;
};

struct EpisodeSummary {
    int steps = 0;
    double helmholtzPercent = 0.0;
    double meanStickFraction = 0.0;
    bool completed = false;       // the stroke reached s >= 0.98 within the step limit
    double finalPosition = 0.0;   // s at the end
    int nonFiniteDecisions = 0;   // steps whose controller answer was not finite (commands held)
};

struct EpisodeRecord {
    char string = 'A';
    double nominalF0 = 440.0;
    double beta = 0.1;
    std::vector<ControlStepRecord> steps;
    EpisodeSummary summary;
};

} // namespace arco
