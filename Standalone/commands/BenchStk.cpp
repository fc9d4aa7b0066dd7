#include "commands/BenchStk.h"

#include <cmath>

#include "instrument/InstrumentBench.h"

#ifdef ARCO_HAVE_STK
#include <stk/Bowed.h>
#endif

namespace arco::cli {

StkBench benchStkBowed(double noteHz, double sampleRate, double samples, int repeats)
{
    StkBench b;
    b.noteHz = noteHz;
    b.sampleRate = sampleRate;
#ifdef ARCO_HAVE_STK
    b.available = true;
    stk::Stk::setSampleRate(sampleRate);
    const auto n = static_cast<long>(samples);
    for (int r = 0; r < repeats; ++r) {
        stk::Bowed bowed(noteHz * 0.5);
        bowed.noteOn(noteHz, 0.8);  // bow pressure and velocity from the amplitude, as STK's demos play it
        double sink = 0.0;
        const double start = threadCpuNow();
        for (long i = 0; i < n; ++i)
            sink += bowed.tick();
        const double cpu = threadCpuNow() - start;
        if (std::isfinite(sink) && cpu > 0.0)
            b.samplesPerCpuSecond = std::fmax(b.samplesPerCpuSecond, static_cast<double>(n) / cpu);
    }
#else
    (void)samples;
    (void)repeats;
#endif
    return b;
}

} // namespace arco::cli
