#pragma once
// A bench-only comparison: STK's waveguide Bowed (Debian libstk-dev), timed in the same run as the
// finite-difference string, so that their ratio is measured rather than quoted. Built only when the
// CMake configuration found STK (ARCO_HAVE_STK); the engine never links it.

namespace arco::cli {

struct StkBench {
    bool available = false;          // false: built without STK
    double samplesPerCpuSecond = 0.0;
    double noteHz = 0.0;
    double sampleRate = 0.0;
};

// STK Bowed at `noteHz`, `sampleRate`, bowed continuously for `samples` ticks; best of `repeats`.
StkBench benchStkBowed(double noteHz, double sampleRate, double samples, int repeats);

} // namespace arco::cli
